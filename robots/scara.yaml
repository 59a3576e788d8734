# A SCARA arm (RRPR): the Adept Cobra 600 kinematics, standard DH, with ASSUMED dynamics.
#
# Sources
# - Kinematics and joint limits (hard stops): P. Corke, Robotics Toolbox for MATLAB,
#   models/mdl_cobra600.m (also Robotics Toolbox for Python, roboticstoolbox/models/DH/
#   Cobra600.py): joint 1 d = 0.387, a = 0.325, limits +-50 deg; joint 2 a = 0.275,
#   alpha = pi, limits +-88 deg; joint 3 prismatic, stroke 0 .. 0.210 m; joint 4 revolute, all
#   other DH parameters 0.
# - Dynamics: the toolbox model is kinematic only and no published link masses or inertias of the
#   Cobra 600 were found, so they are NOT published values. They are symbolic parameters with
#   assumed defaults, chosen only to be plausible for a ~40 kg table-top SCARA:
#     links 1 and 2: uniform thin rods along the arm (the DH frame {i} is at the distal end of
#       link i, so the COM is at x = -a_i/2);
#     link 3 (the quill / ball-screw spline): a uniform rod of assumed length l3 along z; DH frame
#       {3} is at its lower end and z3 points down (alpha2 = pi), so its COM is at z = -l3/2;
#     link 4 (tool flange): a uniform cylinder about z4 of assumed radius r4 and length h4.
name: scara
description: SCARA (RRPR), Adept Cobra 600 kinematics from Corke's mdl_cobra600; assumed dynamics
parameters:
  m1: {value: 8.0, unit: kg, description: "ASSUMED mass of link 1 (inner arm)"}
  m2: {value: 5.0, unit: kg, description: "ASSUMED mass of link 2 (outer arm)"}
  m3: {value: 1.0, unit: kg, description: "ASSUMED mass of link 3 (quill)"}
  m4: {value: 0.5, unit: kg, description: "ASSUMED mass of link 4 (tool flange)"}
  l3: {value: 0.4, unit: m, description: "ASSUMED length of the quill"}
  r4: {value: 0.04, unit: m, description: "ASSUMED radius of the tool flange"}
  h4: {value: 0.03, unit: m, description: "ASSUMED length of the tool flange"}
gravity: [0, 0, -9.81]
kinematics: dh
convention: standard
joints:
  - name: joint1
    type: revolute
    d: 0.387
    a: 0.325
    alpha: 0
    limits: {lower: -50*pi/180, upper: 50*pi/180}
    link:
      name: inner_arm
      mass: m1
      com: [-0.325/2, 0, 0]
      inertia: {rod: {length: 0.325, axis: x}}
  - name: joint2
    type: revolute
    d: 0
    a: 0.275
    alpha: pi
    limits: {lower: -88*pi/180, upper: 88*pi/180}
    link:
      name: outer_arm
      mass: m2
      com: [-0.275/2, 0, 0]
      inertia: {rod: {length: 0.275, axis: x}}
  - name: joint3
    type: prismatic
    theta: 0
    a: 0
    alpha: 0
    limits: {lower: 0, upper: 0.210}
    link:
      name: quill
      mass: m3
      com: [0, 0, -l3/2]
      inertia: {rod: {length: l3, axis: z}}
  - name: joint4
    type: revolute
    d: 0
    a: 0
    alpha: 0
    link:
      name: tool_flange
      mass: m4
      com: [0, 0, 0]
      inertia: {cylinder: {radius: r4, length: h4, axis: z}}
