# A spatial 3R arm as a course sets it (the "elbow" or anthropomorphic arm): a base turning about
# the vertical z, a shoulder and an elbow turning about horizontal axes, links 2 and 3 uniform
# thin rods of lengths L2 and L3 along their x axes (centres of mass at mid-length), link 1 a
# column of height L1 turning about its own axis. Every parameter symbolic, as a student's own
# derivation would keep them; the defaults are arbitrary. At q = 0 the upper arm and the forearm
# point along x; theta2 and theta3 are measured downwards about -y so that positive angles lift
# the arm (a rotation about y by -theta).
name: elbow_3r
description: A spatial 3R elbow arm (waist, shoulder, elbow) with thin-rod links, every parameter symbolic.
parameters:
  m1: {value: 4.0, unit: kg, description: mass of the column (link 1)}
  m2: {value: 2.0, unit: kg, description: mass of the upper arm (link 2)}
  m3: {value: 1.0, unit: kg, description: mass of the forearm (link 3)}
  L1: {value: 0.4, unit: m, description: height of the shoulder above the base}
  L2: {value: 0.5, unit: m, description: length of the upper arm}
  L3: {value: 0.4, unit: m, description: length of the forearm}
  r1: {value: 0.05, unit: m, description: radius of the column}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
gravity: [0, 0, -g]
kinematics: frames
joints:
  - name: waist
    type: revolute
    coordinate: theta1
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: column, mass: m1, com: [0, 0, L1/2], inertia: {cylinder: {radius: r1, length: L1, axis: z}}}
  - name: shoulder
    type: revolute
    coordinate: theta2
    origin: {xyz: [0, 0, L1], rpy: [0, 0, 0]}
    axis: [0, -1, 0]
    link: {name: upper_arm, mass: m2, com: [L2/2, 0, 0], inertia: {rod: {length: L2, axis: x}}}
  - name: elbow
    type: revolute
    coordinate: theta3
    origin: {xyz: [L2, 0, 0], rpy: [0, 0, 0]}
    axis: [0, -1, 0]
    link: {name: forearm, mass: m3, com: [L3/2, 0, 0], inertia: {rod: {length: L3, axis: x}}}
tip:
  name: hand
  xyz: [L3, 0, 0]
  rpy: [0, 0, 0]
