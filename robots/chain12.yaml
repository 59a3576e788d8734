# chain12: a SYNTHETIC 12-joint serial chain for tests and benchmarks (not a real robot).
#
# Every number here is made up (no source): 12 revolute joints whose axes alternate z, y, z, y,
# ... (in each joint frame); each link i is a straight uniform solid cylinder along its joint
# frame's z axis, from the joint to the next joint, of length L_i (0.3 m down to 0.1 m), radius
# r_i (0.05 m down to 0.02 m) and mass m_i (3 kg down to 0.5 kg, decreasing); so joint i+1's
# origin is [0, 0, L_i] in joint i's frame, link i's COM is [0, 0, L_i/2], and its inertia is the
# cylinder primitive about z. At q = 0 the chain is straight up along z0. The tip {13} is at the
# far end of link 12.
#   i :     1     2     3     4     5     6     7     8     9    10    11    12
#   L :  0.30  0.28  0.26  0.25  0.23  0.21  0.20  0.18  0.16  0.14  0.12  0.10
#   m :  3.00  2.70  2.40  2.10  1.90  1.70  1.50  1.30  1.10  0.90  0.70  0.50
#   r : 0.050 0.050 0.045 0.045 0.040 0.040 0.035 0.035 0.030 0.030 0.025 0.020
name: chain12
description: Synthetic 12-joint chain (alternating z/y revolute axes, cylinder links), for tests
gravity: [0, 0, -9.81]
kinematics: frames
joints:
  - name: joint1
    type: revolute
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: link1
      mass: 3
      com: [0, 0, 0.15]
      inertia: {cylinder: {radius: 0.05, length: 0.3, axis: z}}
  - name: joint2
    type: revolute
    origin: {xyz: [0, 0, 0.3], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link:
      name: link2
      mass: 2.7
      com: [0, 0, 0.14]
      inertia: {cylinder: {radius: 0.05, length: 0.28, axis: z}}
  - name: joint3
    type: revolute
    origin: {xyz: [0, 0, 0.28], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: link3
      mass: 2.4
      com: [0, 0, 0.13]
      inertia: {cylinder: {radius: 0.045, length: 0.26, axis: z}}
  - name: joint4
    type: revolute
    origin: {xyz: [0, 0, 0.26], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link:
      name: link4
      mass: 2.1
      com: [0, 0, 0.125]
      inertia: {cylinder: {radius: 0.045, length: 0.25, axis: z}}
  - name: joint5
    type: revolute
    origin: {xyz: [0, 0, 0.25], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: link5
      mass: 1.9
      com: [0, 0, 0.115]
      inertia: {cylinder: {radius: 0.04, length: 0.23, axis: z}}
  - name: joint6
    type: revolute
    origin: {xyz: [0, 0, 0.23], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link:
      name: link6
      mass: 1.7
      com: [0, 0, 0.105]
      inertia: {cylinder: {radius: 0.04, length: 0.21, axis: z}}
  - name: joint7
    type: revolute
    origin: {xyz: [0, 0, 0.21], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: link7
      mass: 1.5
      com: [0, 0, 0.1]
      inertia: {cylinder: {radius: 0.035, length: 0.2, axis: z}}
  - name: joint8
    type: revolute
    origin: {xyz: [0, 0, 0.2], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link:
      name: link8
      mass: 1.3
      com: [0, 0, 0.09]
      inertia: {cylinder: {radius: 0.035, length: 0.18, axis: z}}
  - name: joint9
    type: revolute
    origin: {xyz: [0, 0, 0.18], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: link9
      mass: 1.1
      com: [0, 0, 0.08]
      inertia: {cylinder: {radius: 0.03, length: 0.16, axis: z}}
  - name: joint10
    type: revolute
    origin: {xyz: [0, 0, 0.16], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link:
      name: link10
      mass: 0.9
      com: [0, 0, 0.07]
      inertia: {cylinder: {radius: 0.03, length: 0.14, axis: z}}
  - name: joint11
    type: revolute
    origin: {xyz: [0, 0, 0.14], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: link11
      mass: 0.7
      com: [0, 0, 0.06]
      inertia: {cylinder: {radius: 0.025, length: 0.12, axis: z}}
  - name: joint12
    type: revolute
    origin: {xyz: [0, 0, 0.12], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    link:
      name: link12
      mass: 0.5
      com: [0, 0, 0.05]
      inertia: {cylinder: {radius: 0.02, length: 0.1, axis: z}}
tip:
  name: tip
  xyz: [0, 0, 0.1]
  rpy: [0, 0, 0]
