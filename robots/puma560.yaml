# Unimation PUMA 560, standard DH, with dynamics.
#
# Sources
# - Kinematics, masses, centres of mass, inertias, motor inertias Jm, gear ratios G, motor
#   viscous friction B, motor Coulomb friction Tc, joint limits: P. Corke, Robotics Toolbox for
#   MATLAB, models/mdl_puma560.m ("params of 8/95"; the same numbers are in Robotics Toolbox for
#   Python, roboticstoolbox/models/DH/Puma560.py). Corke cites P. Corke and B. Armstrong-Helouvry,
#   "A search for consensus among model parameters reported for the PUMA 560 robot", Proc. IEEE
#   ICRA 1994, pp. 1608-1613, whose inertial data are those of B. Armstrong, O. Khatib and
#   J. Burdick, "The explicit dynamic model and inertial parameters of the PUMA 560 arm", Proc.
#   IEEE ICRA 1986, pp. 510-518 (re-expressed by Corke in standard DH frames: COMs offset by the
#   DH a_i, d_i; y and z swapped for links 3-5). Joint limits in mdl_puma560 are from Wang & Chen,
#   IEEE Trans. Robotics and Automation 7(4), 1991.
# - Conventions as in the toolbox: COM r_i and inertia I_i (about the COM) in DH frame {i};
#   d1 = 0 (the Python model adds a 0.672 m pedestal as d1; the MATLAB model, used here, does
#   not). Gravity 9.81 along -z0.
#
# Deviations from mdl_puma560 (needed because eomgen checks that inertias are physical):
# - Link 1: mdl_puma560 (and AKB86) give m1 = 0 and only I_yy = 0.35 (Ixx = Izz = 0), which
#   violates the triangle inequality Ixx + Izz >= Iyy. Link 1 only ever turns about joint 1's
#   axis z0 = y1 and has no mass, so Ixx and Izz of link 1 never enter the joint torques; they
#   are set to 0.35 here (any values satisfying the inequality give the same tau).
# - Link 3: mdl_puma560 gives I = [0.066, 0.086, 0.0125]; 0.066 + 0.0125 < 0.086 violates the
#   triangle inequality. AKB86 (Corke's mdl_puma560akb, modified DH) give Izz = 0.066 about
#   joint 3's axis, which is y3 in these standard frames (and Iyy = 0.0125 along the forearm,
#   z3 here); Iyy = 0.066 from AKB86 is used. This changes M22, M23, M33 by 0.02 kg m^2 relative
#   to the toolbox's model.
#
# Actuators and friction (joint-referred, as the toolbox's Link.friction and rne do it):
#   armature = Jm G^2; viscous = B G^2; Coulomb: the toolbox's Tc is asymmetric (Tc(1) for
#   qd > 0, Tc(2) for qd < 0, both motor-referred, scaled by |G|); this format has one symmetric
#   Coulomb coefficient, so the mean |G| (|Tc(1)| + |Tc(2)|)/2 is used -- an approximation.
#   (Jm here is mdl_puma560's 200e-6 / 33e-6 kg m^2; AKB86's measured 291e-6, 409e-6, 299e-6,
#   35e-6 x 3 are in mdl_puma560akb and are not used.)
name: puma560
description: Unimation PUMA 560, standard DH, Corke's mdl_puma560 (Armstrong, Khatib & Burdick 1986 inertias)
gravity: [0, 0, -9.81]
kinematics: dh
convention: standard
joints:
  - name: joint1
    type: revolute
    d: 0
    a: 0
    alpha: pi/2
    armature: 0.0002 * 62.6111^2          # Jm = 200e-6, G = -62.6111
    friction: {viscous: 0.00148 * 62.6111^2, coulomb: 62.6111 * (0.395 + 0.435) / 2}   # B = 1.48e-3, Tc = [0.395, -0.435]
    limits: {lower: -160*pi/180, upper: 160*pi/180}
    link:
      name: link1
      mass: 0
      com: [0, 0, 0]
      inertia: {ixx: 0.35, iyy: 0.35, izz: 0.35}   # published: [0, 0.35, 0], see above
  - name: joint2
    type: revolute
    d: 0
    a: 0.4318
    alpha: 0
    armature: 0.0002 * 107.815^2          # Jm = 200e-6, G = 107.815
    friction: {viscous: 0.000817 * 107.815^2, coulomb: 107.815 * (0.126 + 0.071) / 2}  # B = .817e-3, Tc = [0.126, -0.071]
    limits: {lower: -45*pi/180, upper: 225*pi/180}
    link:
      name: link2
      mass: 17.4
      com: [-0.3638, 0.006, 0.2275]
      inertia: {ixx: 0.13, iyy: 0.524, izz: 0.539}
  - name: joint3
    type: revolute
    d: 0.15005
    a: 0.0203
    alpha: -pi/2
    armature: 0.0002 * 53.7063^2          # Jm = 200e-6, G = -53.7063
    friction: {viscous: 0.00138 * 53.7063^2, coulomb: 53.7063 * (0.132 + 0.105) / 2}   # B = 1.38e-3, Tc = [0.132, -0.105]
    limits: {lower: -225*pi/180, upper: 45*pi/180}
    link:
      name: link3
      mass: 4.8
      com: [-0.0203, -0.0141, 0.070]
      inertia: {ixx: 0.066, iyy: 0.066, izz: 0.0125}   # mdl_puma560: iyy 0.086, see above
  - name: joint4
    type: revolute
    d: 0.4318
    a: 0
    alpha: pi/2
    armature: 0.000033 * 76.0364^2        # Jm = 33e-6, G = 76.0364
    friction: {viscous: 0.0000712 * 76.0364^2, coulomb: 76.0364 * (0.0112 + 0.0169) / 2}   # B = 71.2e-6, Tc = [11.2e-3, -16.9e-3]
    limits: {lower: -110*pi/180, upper: 170*pi/180}
    link:
      name: link4
      mass: 0.82
      com: [0, 0.019, 0]
      inertia: {ixx: 0.0018, iyy: 0.0013, izz: 0.0018}
  - name: joint5
    type: revolute
    d: 0
    a: 0
    alpha: -pi/2
    armature: 0.000033 * 71.923^2         # Jm = 33e-6, G = 71.923
    friction: {viscous: 0.0000826 * 71.923^2, coulomb: 71.923 * (0.00926 + 0.0145) / 2}    # B = 82.6e-6, Tc = [9.26e-3, -14.5e-3]
    limits: {lower: -100*pi/180, upper: 100*pi/180}
    link:
      name: link5
      mass: 0.34
      com: [0, 0, 0]
      inertia: {ixx: 0.0003, iyy: 0.0004, izz: 0.0003}
  - name: joint6
    type: revolute
    d: 0
    a: 0
    alpha: 0
    armature: 0.000033 * 76.686^2         # Jm = 33e-6, G = 76.686
    friction: {viscous: 0.0000367 * 76.686^2, coulomb: 76.686 * (0.00396 + 0.0105) / 2}    # B = 36.7e-6, Tc = [3.96e-3, -10.5e-3]
    limits: {lower: -266*pi/180, upper: 266*pi/180}
    link:
      name: link6
      mass: 0.09
      com: [0, 0, 0.032]
      inertia: {ixx: 0.00015, iyy: 0.00015, izz: 0.00004}
