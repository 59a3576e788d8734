# The notes' Example 4 (Ch2 Robot Dynamics, Part 1: docs/notes/robot-dynamics-part1.md):
# a 3-DOF Cartesian manipulator of three mutually orthogonal rigid links and three prismatic
# joints, in the presence of gravity. The figure is missing from the text; ASSUMED here: joint 1
# slides along z0 (vertical), joint 2 along x, joint 3 along y, all three frames aligned with
# {0} at q = 0; the links are point masses m1, m2, m3 (their rotational inertia never matters:
# nothing rotates); gravity along -z0.
# Expected: f1 = (m1 + m2 + m3) (d1'' + g), f2 = (m2 + m3) d2'', f3 = m3 d3''.
# The parameter defaults are arbitrary (the notes give none).
name: cartesian_ppp
description: "The notes' Example 4, a Cartesian PPP robot (z, x, y) with point masses. The notes' figure is missing; the geometry assumed here: joint 1 slides along the vertical z0, joint 2 along x, joint 3 along y, all frames aligned with {0} at q = 0; gravity along -z0."
parameters:
  m1: {value: 3.0, unit: kg, description: mass of link 1 (moves along z)}
  m2: {value: 2.0, unit: kg, description: "mass of link 2 (moves along z and x)"}
  m3: {value: 1.0, unit: kg, description: "mass of link 3 (moves along z, x and y)"}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
gravity: [0, 0, -g]
kinematics: frames
joints:
  - name: joint1
    type: prismatic
    coordinate: d1
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link1, mass: m1, com: [0, 0, 0], inertia: point}
  - name: joint2
    type: prismatic
    coordinate: d2
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [1, 0, 0]
    link: {name: link2, mass: m2, com: [0, 0, 0], inertia: point}
  - name: joint3
    type: prismatic
    coordinate: d3
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link: {name: link3, mass: m3, com: [0, 0, 0], inertia: point}
