# Unimation PUMA 560 in modified Denavit-Hartenberg parameters (J. J. Craig, "Introduction to
# Robotics", 3rd ed., 2005, figure 3.18: a2 = 0.4318 m, d3 = 0.15005 m, a3 = 0.0203 m,
# d4 = 0.4318 m), every link's ten standard inertial parameters symbolic: the inertia J about the
# link frame's origin (XX, XY, XZ, YY, YZ, ZZ), the first moments MS = m c (MX, MY, MZ) and the
# mass M, in the link's frame, as Khalil's customized Newton-Euler takes them. The defaults are
# generic: each link a physical body with a full inertia tensor and its centre of mass off every
# axis (seeded numbers, not the real arm's). Its centre of mass and its inertia about it, which the
# format takes, are written over the 60 parameters.
name: puma560_mdh
description: PUMA 560 (modified DH, Craig's frames), its 60 standard inertial parameters symbolic, generic defaults
parameters:
  XX1: {value: 0.262666, unit: kg m^2}
  XY1: {value: 0.111288, unit: kg m^2}
  XZ1: {value: -0.16378, unit: kg m^2}
  YY1: {value: 0.431532, unit: kg m^2}
  YZ1: {value: 0.091347, unit: kg m^2}
  ZZ1: {value: 0.297459, unit: kg m^2}
  MX1: {value: -1.07268, unit: kg m}
  MY1: {value: 0.56263, unit: kg m}
  MZ1: {value: -1.16842, unit: kg m}
  M1: {value: 7.847, unit: kg}
  XX2: {value: 0.181974, unit: kg m^2}
  XY2: {value: 0.0257965, unit: kg m^2}
  XZ2: {value: -0.0497135, unit: kg m^2}
  YY2: {value: 0.127099, unit: kg m^2}
  YZ2: {value: 0.0423307, unit: kg m^2}
  ZZ2: {value: 0.176639, unit: kg m^2}
  MX2: {value: 0.298171, unit: kg m}
  MY2: {value: -0.324667, unit: kg m}
  MZ2: {value: 0.368605, unit: kg m}
  M2: {value: 3.354, unit: kg}
  XX3: {value: 0.148906, unit: kg m^2}
  XY3: {value: 0.0146213, unit: kg m^2}
  XZ3: {value: -0.000346311, unit: kg m^2}
  YY3: {value: 0.150968, unit: kg m^2}
  YZ3: {value: -0.00665968, unit: kg m^2}
  ZZ3: {value: 0.17819, unit: kg m^2}
  MX3: {value: -0.242376, unit: kg m}
  MY3: {value: 0.114947, unit: kg m}
  MZ3: {value: 0.011178, unit: kg m}
  M3: {value: 1.863, unit: kg}
  XX4: {value: 0.241486, unit: kg m^2}
  XY4: {value: 0.000540641, unit: kg m^2}
  XZ4: {value: -0.00782812, unit: kg m^2}
  YY4: {value: 0.149188, unit: kg m^2}
  YZ4: {value: 0.111399, unit: kg m^2}
  ZZ4: {value: 0.139482, unit: kg m^2}
  MX4: {value: -0.0422025, unit: kg m}
  MY4: {value: 0.914388, unit: kg m}
  MZ4: {value: -0.849015, unit: kg m}
  M4: {value: 8.275, unit: kg}
  XX5: {value: 0.148653, unit: kg m^2}
  XY5: {value: -0.0414606, unit: kg m^2}
  XZ5: {value: -0.0125118, unit: kg m^2}
  YY5: {value: 0.153047, unit: kg m^2}
  YZ5: {value: -0.0118883, unit: kg m^2}
  ZZ5: {value: 0.185043, unit: kg m^2}
  MX5: {value: 0.142313, unit: kg m}
  MY5: {value: 0.0888552, unit: kg m}
  MZ5: {value: 0.0895776, unit: kg m}
  M5: {value: 1.032, unit: kg}
  XX6: {value: 0.0800352, unit: kg m^2}
  XY6: {value: 0.0324772, unit: kg m^2}
  XZ6: {value: -0.00824675, unit: kg m^2}
  YY6: {value: 0.0678349, unit: kg m^2}
  YZ6: {value: 0.00586051, unit: kg m^2}
  ZZ6: {value: 0.113475, unit: kg m^2}
  MX6: {value: -0.25855, unit: kg m}
  MY6: {value: 0.408237, unit: kg m}
  MZ6: {value: -0.0391642, unit: kg m}
  M6: {value: 3.319, unit: kg}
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
    a: 0.4318
    d: 0.15005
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
    alpha: -pi/2
    a: 0.0203
    d: 0.4318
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
    alpha: pi/2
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
    alpha: -pi/2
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
