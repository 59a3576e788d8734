# Staubli RX-90 in modified Denavit-Hartenberg parameters (Khalil and Kleinfinger's frames, as
# W. Khalil and E. Dombre, "Modeling, Identification and Control of Robots", 2002, table 3.1 and
# its dynamic model in chapter 9: D3 = RL4 = 0.45 m), every link's ten standard inertial
# parameters symbolic: the inertia J about the link frame's origin (XX, XY, XZ, YY, YZ, ZZ), the
# first moments MS = m c (MX, MY, MZ) and the mass M, in the link's frame, as Khalil's customized
# Newton-Euler takes them. The defaults are generic: each link a physical body with a full inertia
# tensor and its centre of mass off every axis (seeded numbers, not a real arm's). Its centre of
# mass and its inertia about it, which the format takes, are written over the 60 parameters.
name: rx90
description: Staubli RX-90 (modified DH), its 60 standard inertial parameters symbolic, generic defaults
parameters:
  XX1: {value: 0.184206, unit: kg m^2}
  XY1: {value: 0.00519388, unit: kg m^2}
  XZ1: {value: 0.00244405, unit: kg m^2}
  YY1: {value: 0.226416, unit: kg m^2}
  YZ1: {value: -0.0139793, unit: kg m^2}
  ZZ1: {value: 0.196704, unit: kg m^2}
  MX1: {value: -0.346193, unit: kg m}
  MY1: {value: 0.135417, unit: kg m}
  MZ1: {value: 0.0730914, unit: kg m}
  M1: {value: 2.833, unit: kg}
  XX2: {value: 0.11632, unit: kg m^2}
  XY2: {value: 0.046752, unit: kg m^2}
  XZ2: {value: -0.0308758, unit: kg m^2}
  YY2: {value: 0.111624, unit: kg m^2}
  YZ2: {value: 0.0281013, unit: kg m^2}
  ZZ2: {value: 0.117544, unit: kg m^2}
  MX2: {value: 0.403616, unit: kg m}
  MY2: {value: -0.481552, unit: kg m}
  MZ2: {value: 0.352239, unit: kg m}
  M2: {value: 4.354, unit: kg}
  XX3: {value: 0.227159, unit: kg m^2}
  XY3: {value: -0.119412, unit: kg m^2}
  XZ3: {value: -0.00329623, unit: kg m^2}
  YY3: {value: 0.28146, unit: kg m^2}
  YZ3: {value: 0.0171994, unit: kg m^2}
  ZZ3: {value: 0.436294, unit: kg m^2}
  MX3: {value: 1.39745, unit: kg m}
  MY3: {value: 0.917166, unit: kg m}
  MZ3: {value: -0.192309, unit: kg m}
  M3: {value: 9.862, unit: kg}
  XX4: {value: 0.197579, unit: kg m^2}
  XY4: {value: -0.0658398, unit: kg m^2}
  XZ4: {value: 0.085004, unit: kg m^2}
  YY4: {value: 0.23831, unit: kg m^2}
  YZ4: {value: 0.0876153, unit: kg m^2}
  ZZ4: {value: 0.197605, unit: kg m^2}
  MX4: {value: 0.665776, unit: kg m}
  MY4: {value: 0.556498, unit: kg m}
  MZ4: {value: -0.640262, unit: kg m}
  M4: {value: 4.814, unit: kg}
  XX5: {value: 0.150613, unit: kg m^2}
  XY5: {value: -0.0555503, unit: kg m^2}
  XZ5: {value: -0.0355327, unit: kg m^2}
  YY5: {value: 0.189036, unit: kg m^2}
  YZ5: {value: -0.0270961, unit: kg m^2}
  ZZ5: {value: 0.184016, unit: kg m^2}
  MX5: {value: 0.483767, unit: kg m}
  MY5: {value: 0.106501, unit: kg m}
  MZ5: {value: 0.373656, unit: kg m}
  M5: {value: 6.017, unit: kg}
  XX6: {value: 0.159154, unit: kg m^2}
  XY6: {value: -0.114027, unit: kg m^2}
  XZ6: {value: 0.0210591, unit: kg m^2}
  YY6: {value: 0.225336, unit: kg m^2}
  YZ6: {value: -0.00533956, unit: kg m^2}
  ZZ6: {value: 0.285699, unit: kg m^2}
  MX6: {value: -0.999999, unit: kg m}
  MY6: {value: -0.764982, unit: kg m}
  MZ6: {value: -0.0195286, unit: kg m}
  M6: {value: 6.734, unit: kg}
gravity: [0, 0, -9.81]
kinematics: dh
convention: modified
joints:
  - name: joint1
    type: revolute
    alpha: 0
    a: 0
    d: 0
    link:
      name: link1
      mass: M1
      com: [MX1/M1, MY1/M1, MZ1/M1]
      inertia:
        ixx: XX1 - (MY1^2 + MZ1^2)/M1
        iyy: YY1 - (MX1^2 + MZ1^2)/M1
        izz: ZZ1 - (MX1^2 + MY1^2)/M1
        ixy: XY1 + MX1*MY1/M1
        ixz: XZ1 + MX1*MZ1/M1
        iyz: YZ1 + MY1*MZ1/M1
  - name: joint2
    type: revolute
    alpha: -pi/2
    a: 0
    d: 0
    link:
      name: link2
      mass: M2
      com: [MX2/M2, MY2/M2, MZ2/M2]
      inertia:
        ixx: XX2 - (MY2^2 + MZ2^2)/M2
        iyy: YY2 - (MX2^2 + MZ2^2)/M2
        izz: ZZ2 - (MX2^2 + MY2^2)/M2
        ixy: XY2 + MX2*MY2/M2
        ixz: XZ2 + MX2*MZ2/M2
        iyz: YZ2 + MY2*MZ2/M2
  - name: joint3
    type: revolute
    alpha: 0
    a: 0.45
    d: 0
    link:
      name: link3
      mass: M3
      com: [MX3/M3, MY3/M3, MZ3/M3]
      inertia:
        ixx: XX3 - (MY3^2 + MZ3^2)/M3
        iyy: YY3 - (MX3^2 + MZ3^2)/M3
        izz: ZZ3 - (MX3^2 + MY3^2)/M3
        ixy: XY3 + MX3*MY3/M3
        ixz: XZ3 + MX3*MZ3/M3
        iyz: YZ3 + MY3*MZ3/M3
  - name: joint4
    type: revolute
    alpha: pi/2
    a: 0
    d: 0.45
    link:
      name: link4
      mass: M4
      com: [MX4/M4, MY4/M4, MZ4/M4]
      inertia:
        ixx: XX4 - (MY4^2 + MZ4^2)/M4
        iyy: YY4 - (MX4^2 + MZ4^2)/M4
        izz: ZZ4 - (MX4^2 + MY4^2)/M4
        ixy: XY4 + MX4*MY4/M4
        ixz: XZ4 + MX4*MZ4/M4
        iyz: YZ4 + MY4*MZ4/M4
  - name: joint5
    type: revolute
    alpha: -pi/2
    a: 0
    d: 0
    link:
      name: link5
      mass: M5
      com: [MX5/M5, MY5/M5, MZ5/M5]
      inertia:
        ixx: XX5 - (MY5^2 + MZ5^2)/M5
        iyy: YY5 - (MX5^2 + MZ5^2)/M5
        izz: ZZ5 - (MX5^2 + MY5^2)/M5
        ixy: XY5 + MX5*MY5/M5
        ixz: XZ5 + MX5*MZ5/M5
        iyz: YZ5 + MY5*MZ5/M5
  - name: joint6
    type: revolute
    alpha: pi/2
    a: 0
    d: 0
    link:
      name: link6
      mass: M6
      com: [MX6/M6, MY6/M6, MZ6/M6]
      inertia:
        ixx: XX6 - (MY6^2 + MZ6^2)/M6
        iyy: YY6 - (MX6^2 + MZ6^2)/M6
        izz: ZZ6 - (MX6^2 + MY6^2)/M6
        ixy: XY6 + MX6*MY6/M6
        ixz: XZ6 + MX6*MZ6/M6
        iyz: YZ6 + MY6*MZ6/M6
