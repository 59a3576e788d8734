# A singular mass matrix for every parameter value: the notes' planar 2R with nothing on link 2,
# so M_22 = 0. The header has no forward_dynamics (a call fails to compile); the rest is defined.
name: planar_2r_massless_link2
description: The planar 2R with a massless link 2.
parameters:
  m1: {value: 1.0, unit: kg, description: point mass at the end of link 1}
  L1: {value: 1.0, unit: m, description: length of link 1}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
gravity: [0, -g, 0]
kinematics: frames
joints:
  - name: joint1
    type: revolute
    coordinate: theta1
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link1, mass: m1, com: [L1, 0, 0], inertia: point}
  - name: joint2
    type: revolute
    coordinate: theta2
    origin: {xyz: [L1, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link2, mass: 0, com: [0, 0, 0], inertia: point}
tip:
  name: end_effector
  xyz: [1, 0, 0]
  rpy: [0, 0, 0]
