# The notes' Example 3 (Ch2 Robot Dynamics, Part 1: docs/notes/robot-dynamics-part1.md):
# a planar RP open chain moving in the presence of gravity. The notes' figure is missing from
# the text; the geometry used here (ASSUMED, the usual textbook RP arm):
# - joint 1 revolute about z, coordinate theta1 measured from x; link 1 a point mass m1 at
#   distance L1 from joint 1 along the arm (x of joint 1's frame);
# - joint 2 prismatic along the arm (x of joint 1's frame), coordinate d2, its frame at the
#   origin of link 1's frame (joint 1's axis); the slider is a point mass m2 at its origin, i.e.
#   at distance d2 from joint 1;
# - gravity along -y (as in Example 2), so the heights are L1 sin th1 and d2 sin th1.
# Expected: tau1 = (m1 L1^2 + m2 d2^2) th1'' + 2 m2 d2 d2' th1' + (m1 L1 + m2 d2) g cos th1,
#           f2 = m2 d2'' - m2 d2 th1'^2 + m2 g sin th1.
# The parameter defaults are arbitrary (the notes give none).
name: planar_rp
description: "The notes' Example 3, a planar RP chain with point masses. The notes' figure is missing; the geometry assumed here: joint 1 turns about z, theta1 from x, m1 at L1 along the arm; joint 2 slides along the arm, the slider m2 at d2 from joint 1; gravity along -y, so the heights are L1 sin theta1 and d2 sin theta1."
parameters:
  m1: {value: 1.0, unit: kg, description: point mass of link 1}
  m2: {value: 1.0, unit: kg, description: point mass of the slider (link 2)}
  L1: {value: 0.5, unit: m, description: distance of m1 from joint 1}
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
    type: prismatic
    coordinate: d2
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [1, 0, 0]
    link: {name: slider, mass: m2, com: [0, 0, 0], inertia: point}
tip:
  name: slider_end
  xyz: [0, 0, 0]
  rpy: [0, 0, 0]
