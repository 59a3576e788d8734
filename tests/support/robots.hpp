// Robots for the runtime's tests and benchmarks: the notes' examples with point masses, two real
// arms transcribed from their URDF files, and seeded random chains.
#pragma once

#include <random>

#include "eomgen/runtime.hpp"

namespace eomgen::testing {

using Vec3d = Vec3<double>;
using Vec6d = Vec6<double>;
using Mat3d = Mat3<double>;

inline Vec6d screw(double wx, double wy, double wz, double vx, double vy, double vz) {
  Vec6d S;
  S << wx, wy, wz, vx, vy, vz;
  return S;
}

inline SpatialInertia<double> point_mass(double m) { return {m, Vec3d::Zero(), Mat3d::Zero()}; }

/// The notes' example 2: a planar 2R arm in the x-y plane, joints about z, point masses m1, m2 at
/// the ends of links of length L1, L2, gravity g along -y. Frames {i} sit at the masses.
inline Model<double> planar_2r(double m1, double m2, double L1, double L2, double g) {
  return make_model<double>({{Mat3d::Identity(), Vec3d(-L1, 0, 0)}, {Mat3d::Identity(), Vec3d(-L2, 0, 0)}},
                            {screw(0, 0, 1, 0, L1, 0), screw(0, 0, 1, 0, L2, 0)}, {point_mass(m1), point_mass(m2)},
                            Transform<double>::identity(), Vec3d(0, -g, 0));
}

/// The notes' example 3: a planar RP arm. Joint 1 turns about z; joint 2 slides along the arm
/// (the rotated x axis). Point mass m1 fixed at distance L1 on the arm; point mass m2 on the
/// slider, at distance d = q2 from joint 1. Gravity g along -y.
inline Model<double> planar_rp(double m1, double m2, double L1, double g) {
  return make_model<double>({{Mat3d::Identity(), Vec3d(-L1, 0, 0)}, {Mat3d::Identity(), Vec3d(L1, 0, 0)}},
                            {screw(0, 0, 1, 0, L1, 0), screw(0, 0, 0, 1, 0, 0)}, {point_mass(m1), point_mass(m2)},
                            Transform<double>::identity(), Vec3d(0, -g, 0));
}

/// The notes' example 4: a Cartesian PPP robot, joint 1 along z (up), joint 2 along x, joint 3
/// along y; each link a box with mass m_i and rotational inertia (which must not matter).
inline Model<double> cartesian_ppp(double m1, double m2, double m3, double g) {
  const auto box = [](double m, double a, double b, double c) {
    Mat3d I = Mat3d::Zero();
    I.diagonal() << m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12;
    return SpatialInertia<double>{m, Vec3d::Zero(), I};
  };
  const Transform<double> I3 = Transform<double>::identity();
  return make_model<double>({{Mat3d::Identity(), Vec3d(0, 0, -0.5)}, {Mat3d::Identity(), Vec3d(-0.3, 0, 0)}, I3},
                            {screw(0, 0, 0, 0, 0, 1), screw(0, 0, 0, 1, 0, 0), screw(0, 0, 0, 0, 1, 0)},
                            {box(m1, 0.1, 0.1, 1.0), box(m2, 0.6, 0.1, 0.1), box(m3, 0.1, 0.8, 0.1)}, I3,
                            Vec3d(0, 0, -g));
}

inline Mat3d inertia_tensor(double ixx, double ixy, double ixz, double iyy, double iyz, double izz) {
  Mat3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return I;
}

inline JointFrame<double> joint(const char* name, Vec3d xyz, Vec3d rpy, Vec3d axis, double m, Vec3d com, Mat3d I) {
  JointFrame<double> j;
  j.name = name;
  j.origin = transform_xyz_rpy<double>(xyz, rpy);
  j.screw = revolute_screw<double>(axis);
  j.mass = m;
  j.com = com;
  j.inertia = I;
  return j;
}

/// UR5, from robots/urdf/ur5.urdf (Gepetto/example-robot-data): joint origins, axes and
/// link inertials as written there; the tip is ee_link.
inline Model<double> ur5() {
  constexpr double h = 1.57079632679;
  const auto diag = [](double a, double b, double c) { return inertia_tensor(a, 0, 0, b, 0, c); };
  std::vector<JointFrame<double>> j = {
      joint("shoulder_pan_joint", {0, 0, 0.089159}, {0, 0, 0}, {0, 0, 1}, 3.7, {0, 0, 0},
            diag(0.010267495893, 0.010267495893, 0.00666)),
      joint("shoulder_lift_joint", {0, 0.13585, 0}, {0, h, 0}, {0, 1, 0}, 8.393, {0, 0, 0.28},
            diag(0.22689067591, 0.22689067591, 0.0151074)),
      joint("elbow_joint", {0, -0.1197, 0.425}, {0, 0, 0}, {0, 1, 0}, 2.275, {0, 0, 0.25},
            diag(0.049443313556, 0.049443313556, 0.004095)),
      joint("wrist_1_joint", {0, 0, 0.39225}, {0, h, 0}, {0, 1, 0}, 1.219, {0, 0, 0},
            diag(0.111172755531, 0.111172755531, 0.21942)),
      joint("wrist_2_joint", {0, 0.093, 0}, {0, 0, 0}, {0, 0, 1}, 1.219, {0, 0, 0},
            diag(0.111172755531, 0.111172755531, 0.21942)),
      joint("wrist_3_joint", {0, 0, 0.09465}, {0, 0, 0}, {0, 1, 0}, 0.1879, {0, 0, 0},
            diag(0.0171364731454, 0.0171364731454, 0.033822)),
  };
  auto model = make_model_from_frames<double>(j, transform_xyz_rpy<double>({0, 0.0823, 0}, {0, 0, h}), {0, 0, -9.81});
  model.name = "ur5";
  return model;
}

/// Franka Panda arm, from robots/urdf/panda_arm.urdf (Drake): 7 joints, tip panda_link8.
inline Model<double> panda() {
  constexpr double h = 1.57079632679;
  std::vector<JointFrame<double>> j = {
      joint("panda_joint1", {0, 0, 0.333}, {0, 0, 0}, {0, 0, 1}, 2.74, {0, -0.0324958, -0.0675818},
            inertia_tensor(0.0180416958283, 0.0, 0.0, 0.0159136071891, 0.0046758424612, 0.00620690827127)),
      joint("panda_joint2", {0, 0, 0}, {-h, 0, 0}, {0, 0, 1}, 2.74, {0, -0.06861, 0.0322285},
            inertia_tensor(0.0182856182281, 0.0, 0.0, 0.00621358421175, -0.00472844221905, 0.0161514346309)),
      joint("panda_joint3", {0, -0.316, 0}, {h, 0, 0}, {0, 0, 1}, 2.38, {0.0469893, 0.0316374, -0.031704},
            inertia_tensor(0.00771376630908, -0.00248490625138, -0.00332147581033, 0.00989108008727,
                           -0.00217796151484, 0.00811723558464)),
      joint("panda_joint4", {0.0825, 0, 0}, {h, 0, 0}, {0, 0, 1}, 2.38, {-0.0360446, 0.0336853, 0.031882},
            inertia_tensor(0.00799663881132, 0.00347095570217, -0.00241222942995, 0.00825390705278,
                           0.00235774044121, 0.0102515004345)),
      joint("panda_joint5", {-0.0825, 0.384, 0}, {-h, 0, 0}, {0, 0, 1}, 2.74, {0, 0.0610427, -0.104176},
            inertia_tensor(0.030371374513, 6.50283587108e-07, -1.05129179916e-05, 0.0288752887402,
                           -0.00775653445787, 0.00444134056164)),
      joint("panda_joint6", {0, 0, 0}, {h, 0, 0}, {0, 0, 1}, 1.55, {0.0510509, 0.009108, 0.0106343},
            inertia_tensor(0.00303336450376, -0.000437276865508, 0.000629257294877, 0.00404479911567,
                           0.000130472021025, 0.00558234286039)),
      joint("panda_joint7", {0.088, 0, 0}, {h, 0, 0}, {0, 0, 1}, 0.54, {0.0109695, 0.0107965, 0.0650411},
            inertia_tensor(0.000888868887021, -0.00012239074652, 3.98699829666e-05, 0.000888001373233,
                           -9.33825115206e-05, 0.0007176834609)),
  };
  auto model = make_model_from_frames<double>(j, transform_xyz_rpy<double>({0, 0, 0.107}, {0, 0, 0}), {0, 0, -9.81});
  model.name = "panda";
  return model;
}

/// A random rotation (uniform in SO(3), from a random unit quaternion).
inline Mat3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

inline Vec3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

/// A random, physically valid rigid body: principal moments of a solid ellipsoid (so the triangle
/// inequality holds), turned by a random rotation, with the centre of mass off the frame origin.
inline SpatialInertia<double> random_inertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> mass(0.5, 5.0), axis(0.05, 0.4);
  const double m = mass(rng), a = axis(rng), b = axis(rng), c = axis(rng);
  const Mat3d R = random_rotation(rng);
  const Vec3d principal(m * (b * b + c * c) / 5, m * (a * a + c * c) / 5, m * (a * a + b * b) / 5);
  return SpatialInertia<double>::from_com(m, random_vector(rng, 0.1), R * principal.asDiagonal() * R.transpose());
}

/// A random tree: parent[i] as make_tree_model takes it; random home transforms, screw axes
/// (mostly revolute, some prismatic, some with pitch), inertias, gravity direction, and a random
/// tip frame on every leaf link.
inline Model<double> random_tree(const std::vector<int>& parent, unsigned seed) {
  const int n = static_cast<int>(parent.size());
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> kind(0, 5);
  std::vector<Transform<double>> M;
  std::vector<Vec6d> A;
  std::vector<SpatialInertia<double>> G;
  for (int i = 0; i < n; ++i) {
    M.push_back({random_rotation(rng), random_vector(rng, 0.3)});
    const Vec3d w = random_vector(rng, 1).normalized();
    const Vec3d r = random_vector(rng, 0.2);
    Vec6d S;
    switch (kind(rng)) {
      case 0: S << Vec3d::Zero(), w; break;             // prismatic
      case 1: S << w, -w.cross(r) + 0.05 * w; break;    // screw with pitch 0.05
      default: S << w, -w.cross(r); break;              // revolute
    }
    A.push_back(S);
    G.push_back(random_inertia(rng));
  }
  std::vector<Tip<double>> tips;
  for (int i = 0; i < n; ++i)
    if (i + 1 == n || parent[static_cast<std::size_t>(i + 1)] != i)
      tips.push_back({"tip" + std::to_string(tips.size()), i, {random_rotation(rng), random_vector(rng, 0.2)}});
  if (tips.empty()) tips.push_back({"base", -1, {}});
  auto model = make_tree_model<double>(parent, M, A, G, tips, 9.81 * random_vector(rng, 1).normalized());
  model.name = "tree" + std::to_string(n);
  return model;
}

/// A random n-joint chain: random_tree with lambda(i) = i - 1 (one tip, on the last link).
inline Model<double> random_chain(int n, unsigned seed) {
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i - 1;
  auto model = random_tree(parent, seed);
  model.name = "chain" + std::to_string(n);
  return model;
}

/// A box of mass m and sides a, b, c, its centre of mass at c_m.
inline SpatialInertia<double> box(double m, double a, double b, double c, Vec3d c_m = Vec3d::Zero()) {
  return SpatialInertia<double>::from_com(
      m, c_m, inertia_tensor(m * (b * b + c * c) / 12, 0, 0, m * (a * a + c * c) / 12, 0, m * (a * a + b * b) / 12));
}

/// A quadruped-like tree: a trunk and four legs of three joints each (hip abduction about x, hip
/// and knee flexion about y), legs in the order front left, front right, hind left, hind right;
/// one tip per foot. On a fixed trunk unless floating, then with the trunk's inertia.
inline Model<double> quadruped(bool floating) {
  std::vector<JointFrame<double>> j;
  std::vector<int> parent;
  std::vector<TipFrame<double>> feet;
  const char* legs[4] = {"fl", "fr", "hl", "hr"};
  for (int leg = 0; leg < 4; ++leg) {
    const double x = leg < 2 ? 0.2 : -0.2, y = leg % 2 == 0 ? 0.1 : -0.1;
    const std::string l = legs[leg];
    const auto add = [&](const std::string& name, Vec3d xyz, Vec3d axis, double m, Vec3d com, int p) {
      JointFrame<double> f = joint("", xyz, {0, 0, 0}, axis, m, com, inertia_tensor(2e-3 * m, 0, 0, 2e-3 * m, 0, 1e-3 * m));
      f.name = l + "_" + name;
      j.push_back(f);
      parent.push_back(p);
    };
    const int first = 3 * leg;
    add("haa", {x, y, 0}, {1, 0, 0}, 0.6, {0, y / 3, 0}, -1);
    add("hfe", {0, y / 2, 0}, {0, 1, 0}, 0.9, {0, 0, -0.1}, first);
    add("kfe", {0, 0, -0.2}, {0, 1, 0}, 0.3, {0, 0, -0.1}, first + 1);
    feet.push_back({l + "_foot", first + 2, transform_xyz_rpy<double>({0, 0, -0.2}, {0, 0, 0})});
  }
  auto model = make_tree_from_frames<double>(j, parent, feet, {0, 0, -9.81});
  model.name = floating ? "quadruped_floating" : "quadruped";
  return floating ? with_floating_base(model, box(6.0, 0.5, 0.25, 0.1, {0.01, 0, 0.02})) : model;
}

/// Two arms on a turning torso: joint 1 turns the torso about z; each arm has a shoulder about y,
/// an elbow about y and a wrist about x (7 joints); one tip per hand, the left one first.
inline Model<double> two_arm() {
  const auto I = [](double m) { return inertia_tensor(0.01 * m, 0.001 * m, 0, 0.012 * m, 0, 0.005 * m); };
  std::vector<JointFrame<double>> j = {
      joint("torso", {0, 0, 0.5}, {0, 0, 0}, {0, 0, 1}, 8, {0, 0, 0.2}, I(8)),
      joint("l_shoulder", {0, 0.2, 0.3}, {0.3, 0, 0}, {0, 1, 0}, 2, {0, 0.02, 0.15}, I(2)),
      joint("l_elbow", {0, 0, 0.3}, {0, 0, 0}, {0, 1, 0}, 1.2, {0.01, 0, 0.12}, I(1.2)),
      joint("l_wrist", {0, 0, 0.25}, {0, 0, 0}, {1, 0, 0}, 0.4, {0, 0, 0.04}, I(0.4)),
      joint("r_shoulder", {0, -0.2, 0.3}, {-0.3, 0, 0}, {0, 1, 0}, 2, {0, -0.02, 0.15}, I(2)),
      joint("r_elbow", {0, 0, 0.3}, {0, 0, 0}, {0, 1, 0}, 1.2, {0.01, 0, 0.12}, I(1.2)),
      joint("r_wrist", {0, 0, 0.25}, {0, 0, 0}, {1, 0, 0}, 0.4, {0, 0, 0.04}, I(0.4)),
  };
  const Transform<double> hand = transform_xyz_rpy<double>({0, 0, 0.08}, {0, 0, 0});
  auto model = make_tree_from_frames<double>(j, {-1, 0, 1, 2, 0, 4, 5}, {{"l_hand", 3, hand}, {"r_hand", 6, hand}},
                                             {0, 0, -9.81});
  model.name = "two_arm";
  return model;
}

/// A free rigid body: no joints, nq = 7, nv = 6, the base's six rows and its one block.
inline Model<double> free_body() {
  std::mt19937 rng(3);
  auto body = with_floating_base(make_tree_model<double>({}, {}, {}, {}, {{"body", -1, {}}}, Vec3d(0, 0, -9.81)),
                                 random_inertia(rng));
  body.name = "free_body";
  return body;
}

/// The UR5 on a free base (a 4 kg plate under its shoulder).
inline Model<double> floating_ur5() {
  auto model = with_floating_base(ur5(), box(4.0, 0.3, 0.3, 0.05, {0, 0, -0.03}));
  model.name = "ur5_floating";
  return model;
}

/// A random configuration: joints uniform in [-scale, scale]; a floating base anywhere within
/// `scale` of the origin with a uniformly random orientation.
inline VectorX<double> random_configuration(std::mt19937& rng, const Model<double>& model, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorX<double> q(model.nq());
  for (int i = 0; i < model.nq(); ++i) q[i] = u(rng);
  if (model.floating) {
    std::normal_distribution<double> n(0, 1);
    q.segment<4>(3) << n(rng), n(rng), n(rng), n(rng);
    q.segment<4>(3).normalize();
  }
  return q;
}

/// q moved by v dt (the exponential map on a floating base).
inline VectorX<double> moved(const Model<double>& model, const VectorX<double>& q, const VectorX<double>& v, double dt) {
  VectorX<double> out(model.nq());
  integrate(model, q, v, dt, out);
  return out;
}

/// A random state with entries uniform in [-scale, scale].
inline VectorX<double> random_state(std::mt19937& rng, int n, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorX<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

}  // namespace eomgen::testing
