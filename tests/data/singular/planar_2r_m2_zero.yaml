# A mass matrix singular at the default parameters only: the notes' planar 2R with the point mass
# of link 2 a parameter whose default is 0. forward_dynamics is emitted (right for m2 > 0) and says so.
name: planar_2r_m2_zero
description: The planar 2R with m2 = 0 by default.
parameters:
  m1: {value: 1.0, unit: kg, description: point mass at the end of link 1}
  m2: {value: 0, unit: kg, description: point mass at the end of link 2}
  L1: {value: 1.0, unit: m, description: length of link 1}
  L2: {value: 1.0, unit: m, description: length of link 2}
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
    link: {name: link2, mass: m2, com: [L2, 0, 0], inertia: point}
tip:
  name: end_effector
  xyz: [L2, 0, 0]
  rpy: [0, 0, 0]
