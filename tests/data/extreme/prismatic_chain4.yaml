# A chain of prismatic joints only, in general geometry: axes along z, x, y and a skew direction,
# joint frames rotated about two axes, links with off-axis centres of mass and full inertias. M is
# constant in q and c, C are zero; the header is proved against the runtime like every other.
name: prismatic_chain4
description: Four prismatic joints, no two axes parallel (made-up numbers).
parameters:
  m4: {value: 0.8, unit: kg, description: mass of the last slide}
gravity: [0, 0, -9.81]
kinematics: frames
joints:
  - name: slide1
    type: prismatic
    origin: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: carriage1
      mass: 4
      com: [0.05, 0, 0.02]
      inertia: {box: {size: [0.3, 0.2, 0.1]}}
  - name: slide2
    type: prismatic
    origin: {xyz: [0.1, 0.05, 0.2], rpy: [0.2, 0, 0.3]}
    axis: [1, 0, 0]
    link:
      name: carriage2
      mass: 2.5
      com: [0, 0.03, -0.01]
      inertia: {ixx: 0.02, iyy: 0.03, izz: 0.04, ixy: 0.001, ixz: -0.002, iyz: 0.0015}
  - name: slide3
    type: prismatic
    origin: {xyz: [0.2, 0, 0], rpy: [0, -0.4, 0.1]}
    axis: [0, 1, 0]
    link:
      name: carriage3
      mass: 1.2
      com: [0.02, 0.02, 0.02]
      inertia: {cylinder: {radius: 0.04, length: 0.25, axis: y}}
  - name: slide4
    type: prismatic
    origin: {xyz: [0, 0.15, 0.05], rpy: [0.3, 0.2, -0.1]}
    axis: [0.6, 0, 0.8]
    link:
      name: tool
      mass: m4
      com: [0, 0, 0.05]
      inertia: {sphere: {radius: 0.03}}
tip:
  name: tool_tip
  xyz: [0, 0, 0.1]
  rpy: [0, 0, 0]
