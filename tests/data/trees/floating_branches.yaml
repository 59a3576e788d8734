# A floating base carrying a two-joint branch and a prismatic one, with offset and rotated
# frames and a base body off its frame's origin: the floating-base header's test robot.
name: floating_branches
base:
  type: floating
  link: {name: trunk, mass: 5, com: [0.01, 0.02, -0.03], inertia: {ixx: 0.1, iyy: 0.2, izz: 0.15, ixy: 0.01}}
kinematics: frames
joints:
  - name: a1
    type: revolute
    origin: {xyz: [0.2, 0.1, 0], rpy: [0.3, 0, 0]}
    axis: [0, 1, 0]
    link: {mass: 1, com: [0, 0, -0.1], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.002}}
  - name: a2
    type: revolute
    origin: {xyz: [0, 0, -0.2]}
    axis: [1, 0, 0]
    link: {mass: 0.5, com: [0, 0, -0.1], inertia: {ixx: 0.004, iyy: 0.004, izz: 0.001}}
  - name: b1
    parent: base
    type: prismatic
    origin: {xyz: [-0.2, 0.1, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.7, com: [0.05, 0, 0], inertia: {ixx: 0.003, iyy: 0.004, izz: 0.005}}
