# The notes' Example 1 (Ch2 Robot Dynamics, Part 1: docs/notes/robot-dynamics-part1.md):
# a 1-DOF mechanism, one rigid link formed by two parts of lengths l1 and l2 whose masses m1, m2
# are concentrated at their ends; the angle phi between them is constant; the only motion is a
# rotation theta about z0; gravity present.
# The notes' figure is missing from the text. ASSUMED geometry (stated here because the result
# depends on it): z0 is vertical (gravity [0, 0, -g]); part 1 leaves the axis horizontally along
# x of the joint frame, length l1, m1 at its end [l1, 0, 0]; part 2 starts at the end of part 1
# and rises at the angle phi above the horizontal (in the x-z plane of the joint frame), length
# l2, m2 at its end [l1 + l2 cos(phi), 0, l2 sin(phi)].
# Modelled as one composite link of two point bodies.
# Expected (with this geometry): tau = (m1 l1^2 + m2 (l1 + l2 cos phi)^2) theta''; the heights
# of both masses do not change with theta, so gravity gives no torque (g(theta) = 0).
# The parameter defaults are arbitrary (the notes give none).
name: example1_1dof
description: "The notes' Example 1, a 1-DOF link of two parts at a constant angle phi, turning by theta about z0. The notes' figure is missing; the geometry assumed here: z0 vertical (gravity along -z0); part 1 leaves the axis horizontally along x of the joint frame, m1 at its end (l1, 0, 0); part 2 rises from the end of part 1 at phi above the horizontal, m2 at its end (l1 + l2 cos phi, 0, l2 sin phi). Neither height changes with theta, so gravity gives no torque."
parameters:
  m1: {value: 1.0, unit: kg, description: point mass at the end of part 1}
  m2: {value: 1.0, unit: kg, description: point mass at the end of part 2}
  l1: {value: 1.0, unit: m, description: length of part 1 (horizontal)}
  l2: {value: 1.0, unit: m, description: length of part 2}
  phi: {value: 0.5235987755982988, unit: rad, description: constant angle of part 2 above the horizontal (default pi/6)}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
gravity: [0, 0, -g]
kinematics: frames
joints:
  - name: joint1
    type: revolute
    coordinate: theta
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link:
      name: bent_link
      bodies:
        - {name: part1_mass, mass: m1, origin: {xyz: [l1, 0, 0]}, inertia: point}
        - {name: part2_mass, mass: m2, origin: {xyz: [l1 + l2*cos(phi), 0, l2*sin(phi)]}, inertia: point}
