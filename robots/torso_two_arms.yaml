# A kinematic tree: a torso turning about the vertical, carrying two 3-joint arms (shoulder yaw,
# shoulder pitch, elbow pitch) mounted left and right, with symbolic masses and lengths and
# uniform-rod links. Each arm ends in a tool frame. Written for the tree form of the description
# (parent:, tips:); the numbers are ASSUMED, chosen to be plausible for a small service robot.
name: torso_two_arms
description: A torso with two 3R arms (a kinematic tree); assumed dynamics
parameters:
  m0: {value: 8.0, unit: kg, description: "ASSUMED mass of the torso"}
  m1: {value: 2.0, unit: kg, description: "ASSUMED mass of each upper arm"}
  m2: {value: 1.2, unit: kg, description: "ASSUMED mass of each forearm"}
  h0: {value: 0.5, unit: m, description: "height of the shoulders above the torso joint"}
  w0: {value: 0.2, unit: m, description: "half the shoulder width"}
  L1: {value: 0.3, unit: m, description: "upper arm length"}
  L2: {value: 0.25, unit: m, description: "forearm length"}
gravity: [0, 0, -9.81]
kinematics: frames
joints:
  - name: torso
    type: revolute
    origin: {xyz: [0, 0, 0.8]}
    axis: [0, 0, 1]
    link: {name: torso_link, mass: m0, com: [0, 0, h0/2], inertia: {rod: {length: h0, axis: z}}}
  - name: left_shoulder_yaw
    type: revolute
    origin: {xyz: [0, w0, h0]}
    axis: [0, 0, 1]
    link: {name: left_shoulder, mass: 0.5, inertia: {ixx: 0.001, iyy: 0.001, izz: 0.001}}
  - name: left_shoulder_pitch
    type: revolute
    axis: [0, 1, 0]
    link: {name: left_upper_arm, mass: m1, com: [L1/2, 0, 0], inertia: {rod: {length: L1, axis: x}}}
  - name: left_elbow
    type: revolute
    origin: {xyz: [L1, 0, 0]}
    axis: [0, 1, 0]
    link: {name: left_forearm, mass: m2, com: [L2/2, 0, 0], inertia: {rod: {length: L2, axis: x}}}
  - name: right_shoulder_yaw
    parent: torso
    type: revolute
    origin: {xyz: [0, -w0, h0]}
    axis: [0, 0, 1]
    link: {name: right_shoulder, mass: 0.5, inertia: {ixx: 0.001, iyy: 0.001, izz: 0.001}}
  - name: right_shoulder_pitch
    type: revolute
    axis: [0, 1, 0]
    link: {name: right_upper_arm, mass: m1, com: [L1/2, 0, 0], inertia: {rod: {length: L1, axis: x}}}
  - name: right_elbow
    type: revolute
    origin: {xyz: [L1, 0, 0]}
    axis: [0, 1, 0]
    link: {name: right_forearm, mass: m2, com: [L2/2, 0, 0], inertia: {rod: {length: L2, axis: x}}}
tips:
  - {name: left_tool, link: left_forearm, xyz: [L2, 0, 0]}
  - {name: right_tool, link: right_forearm, xyz: [L2, 0, 0]}
