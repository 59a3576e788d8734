# The Stanford (Scheinman) arm, RRPRRR, standard DH, with dynamics.
#
# Sources
# - P. Corke, Robotics Toolbox for MATLAB, models/mdl_stanford.m (also Robotics Toolbox for
#   Python, roboticstoolbox/models/DH/Stanford.py), which cites:
#   kinematics: R. Paul, "Modelling, trajectory calculation and servoing of a computer
#   controlled arm", Stanford AI Memo AIM-177, 1972, Figure 2.3;
#   dynamics: R. P. Paul, "Robot Manipulators: Mathematics, Programming, and Control", MIT Press
#   1981, Tables 6.5 and 6.6 (the 2002 toolbox says 6.4 and 6.6): masses, centres of mass and
#   inertias about the COM in DH frame {i}; the toolbox gives reflected armature inertias Jm
#   with gear ratio G = 1, so armature = Jm;
#   joint limits: B. Dobrotin and V. Scheinman, "Design of a computer controlled manipulator for
#   robot research", IJCAI 1973 (joint 3 stroke 12 in to 12 + 38 in, Corke's estimate).
# - Link 5: mdl_stanford.m (2017) gives r5 = [0, 0.566, 0.003], I5 = [0.003, 0.0004, 0]; the
#   older toolbox table stanford.m (RTB rev 1.2, 2002; also the old Python port
#   robotics-toolbox-python/robot/stanford.py) gives r5 = [0, 0, 0.566], I5 = [0.003, 0.003,
#   0.0004]. The 2017 row is the 2002 row shifted by one column (the 0.003 in r5 is I5's Ixx), and
#   its inertia violates the triangle inequality (0.0004 + 0 < 0.003), so the 2002 values are
#   used here.
# - The Python model writes a = 0.0203 for joint 3; the MATLAB model (and the 2002 table) have
#   a = 0, used here.
#
# UNCERTAIN: the published centres of mass of links 2, 3, 5, 6 (1.054, 6.447, 0.566, 1.554 m)
# are an order of magnitude larger than the arm (the rack is 38 in = 0.97 m); they look like
# decimetres (or cm read as dm) rather than metres. They are kept exactly as the toolbox
# publishes them (Paul's tables themselves could not be consulted), as are the inertias.
name: stanford_arm
description: Stanford arm (RRPRRR), standard DH, Corke's mdl_stanford (Paul 1981 dynamics)
gravity: [0, 0, -9.81]
kinematics: dh
convention: standard
joints:
  - name: joint1
    type: revolute
    d: 0.412
    a: 0
    alpha: -pi/2
    armature: 0.953
    limits: {lower: -170*pi/180, upper: 170*pi/180}
    link:
      name: link1
      mass: 9.29
      com: [0, 0.0175, -0.1105]
      inertia: {ixx: 0.276, iyy: 0.255, izz: 0.071}
  - name: joint2
    type: revolute
    d: 0.154
    a: 0
    alpha: pi/2
    armature: 2.193
    limits: {lower: -170*pi/180, upper: 170*pi/180}
    link:
      name: link2
      mass: 5.01
      com: [0, -1.054, 0]
      inertia: {ixx: 0.108, iyy: 0.018, izz: 0.100}
  - name: joint3
    type: prismatic
    theta: -pi/2
    a: 0
    alpha: 0
    armature: 0.782
    limits: {lower: 12*0.0254, upper: 50*0.0254}
    link:
      name: link3
      mass: 4.25
      com: [0, 0, -6.447]
      inertia: {ixx: 2.51, iyy: 2.51, izz: 0.006}
  - name: joint4
    type: revolute
    d: 0
    a: 0
    alpha: -pi/2
    armature: 0.106
    limits: {lower: -170*pi/180, upper: 170*pi/180}
    link:
      name: link4
      mass: 1.08
      com: [0, 0.092, -0.054]
      inertia: {ixx: 0.002, iyy: 0.001, izz: 0.001}
  - name: joint5
    type: revolute
    d: 0
    a: 0
    alpha: pi/2
    armature: 0.097
    limits: {lower: -90*pi/180, upper: 90*pi/180}
    link:
      name: link5
      mass: 0.63
      com: [0, 0, 0.566]
      inertia: {ixx: 0.003, iyy: 0.003, izz: 0.0004}
  - name: joint6
    type: revolute
    d: 0.263
    a: 0
    alpha: 0
    armature: 0.020
    limits: {lower: -170*pi/180, upper: 170*pi/180}
    link:
      name: link6
      mass: 0.51
      com: [0, 0, 1.554]
      inertia: {ixx: 0.013, iyy: 0.013, izz: 0.0003}
