// The robot model in the notes' terms, and the workspace the algorithms write into.
//
// Frames: {0} is the world, {b} the base ({b} = {0} for a fixed base), {i} (i = 1..n) is attached
// to the link that joint i moves (the notes put it at the link's centre of mass, but any frame
// fixed in the link works). The links form a tree: joint i's parent lambda(i) is the joint whose
// link carries it, or the base. Joints are numbered depth first, so lambda(i) < i and every
// subtree is a contiguous range of joints; a serial chain is the tree with lambda(i) = i - 1.
//   parent[i-1] = lambda(i) - 1, -1 for the base;
//   M[i-1]  = M_{i,lambda(i)}: the pose of {lambda(i)} in {i} at the home configuration;
//   A[i-1]  = A_i: the screw axis of joint i in {i};
//   G[i-1]  = G_i: the spatial inertia of link i in {i};
//   tips[k] = a frame fixed in a link (or the base), with M_{tip,link}; tips[0] is the tip {n+1}
//             of a chain, the frame F_tip acts at;
//   gravity: the vector g in {0} (Vdot_0 = (0, -g)).
// A floating base is a free rigid body {b} with inertia G_base in {b}, and coordinates
//   q = (p_x, p_y, p_z, quat_x, quat_y, quat_z, quat_w, theta_1..theta_n): T_0b = (R(quat), p),
//   v = (omega_b, v_b, thetad_1..thetad_n): the base twist in {b}, angular first,
//   tau = (m_b, f_b, tau_1..tau_n): the wrench applied to the base, in {b},
// so nq = nv + 1 = n + 7. A fixed base has nq = nv = n. The functions below name joint space
// (q, qd, qdd) as for chains: qd and qdd have nv entries, q has nq.
// Coupled joints (a URDF's mimic, see with_coupling): joint i's coordinate is then
//   theta_i = multiplier_i q[coordinate_i] + offset_i,  thetad_i = multiplier_i qd[coordinate_i], ...
// so q, qd, qdd and tau have entries for the independent coordinates alone (nv counts those), and
// with G = d theta / d q, the constant coupling Jacobian: M = G^T M_joints G, tau = G^T tau_joints,
// J = J_joints G. Inside, every algorithm works on the joints' own vectors (joint space: the base's
// entries, then one per joint, joint_nv() of them) and contracts its result by G.
// A Model is constant once made by make_model() or make_tree_model(); all algorithms write into a
// Data made from it, which holds every buffer they need, so no algorithm call allocates. An
// algorithm returns a const reference into its Data (data.tau, data.Mq, ...): copy it before the
// next call on the same Data. Each checks its arguments on entry: a vector of the wrong size, or a
// tip index out of range, throws std::invalid_argument naming the function and the argument.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "eomgen/spatial.hpp"

namespace eomgen {

template <class S> using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S> using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <class S> using Matrix6X = Eigen::Matrix<S, 6, Eigen::Dynamic>;
template <class S> using Matrix3X = Eigen::Matrix<S, 3, Eigen::Dynamic>;

/// s = sin(x), c = cos(x) in one call where the C library has one (clang does not fuse the two
/// calls itself; g++ does).
template <class S> inline void sin_cos(const S& x, S& s, S& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}
#if defined(__GLIBC__)
template <> inline void sin_cos<double>(const double& x, double& s, double& c) { ::sincos(x, &s, &c); }
#endif

/// T_{i,i-1}(theta) = exp(-[A_i] theta) M_{i,i-1}, expanded once per joint so that evaluating it
/// costs one sin/cos pair and a few multiply-adds:
///   R = R0 + s K1 + (1 - c) K2,  p = a0 + s a1 + (1 - c) a2 + phi a3,
/// with phi = -scale * theta, s = sin(phi), c = cos(phi), and the unit screw A_i / scale.
template <class S> struct JointMotion {
  bool revolute = true;  // false: |omega| = 0, a prismatic joint (no sin/cos needed)
  S scale = S(1);
  Mat3<S> R0, K1, K2;
  Vec3<S> a0, a1, a2, a3;

  static JointMotion make(const Vec6<S>& A, const Transform<S>& M) {
    using std::sqrt;
    JointMotion j;
    const Vec3<S> w = A.template head<3>();
    const Vec3<S> v = A.template tail<3>();
    const S wn = w.norm();
    j.revolute = wn != S(0);
    j.scale = j.revolute ? wn : v.norm();
    const Vec3<S> wu = j.revolute ? Vec3<S>(w / wn) : Vec3<S>::Zero();
    const Vec3<S> vu = v / j.scale;
    const Mat3<S> W = skew<S>(wu);
    const Mat3<S> W2 = W * W;
    j.R0 = M.R;
    j.K1 = W * M.R;
    j.K2 = W2 * M.R;
    j.a0 = M.p;
    j.a1 = W * M.p - W2 * vu;
    j.a2 = W2 * M.p + W * vu;
    j.a3 = vu + W2 * vu;
    return j;
  }

  /// T_{i,i-1} at joint coordinate theta.
  EOMGEN_INLINE void transform(const S& theta, Transform<S>& T) const {
    const S phi = -scale * theta;
    if (revolute) {
      S s, c;
      sin_cos(phi, s, c);
      const S omc = S(1) - c;
      T.R = R0 + s * K1 + omc * K2;
      T.p = a0 + s * a1 + omc * a2 + phi * a3;
    } else {
      T.R = R0;
      T.p = a0 + phi * a3;
    }
  }
};

/// A frame fixed in a link: M = M_{tip,body}, the pose of the link frame {body} in the tip frame
/// (body = -1: the base).
template <class S> struct Tip {
  std::string name;
  int body = -1;
  Transform<S> M;
};

template <class S> struct Model {
  std::string name;
  std::vector<std::string> joint_names;
  std::vector<int> parent;      // lambda(i) - 1, -1 for the base
  std::vector<Transform<S>> M;  // M_{i,lambda(i)}
  std::vector<Vec6<S>> A;       // A_i in {i}
  std::vector<SpatialInertia<S>> G;
  std::vector<Tip<S>> tips;     // tips[0] is the model's tip {n+1}
  Vec3<S> gravity = Vec3<S>(S(0), S(0), S(-9.81));
  VectorX<S> armature;          // rotor inertia reflected to each joint, added to M_ii
  bool floating = false;        // a free base {b} with inertia G_base, see above
  SpatialInertia<S> G_base;
  /// Coupled joints (with_coupling): per joint, the entry of the independent coordinates
  /// (after the base's) that drives it, and theta_i = multiplier[i] q[coordinate[i]] + offset[i].
  /// Empty: every joint is a coordinate of its own.
  std::vector<int> coordinate;
  std::vector<S> multiplier, offset;
  // Derived by make_tree_model:
  std::vector<JointMotion<S>> motion;
  std::vector<int> subtree_end;  // joints i .. subtree_end[i] - 1 are the subtree of joint i
  std::vector<int> v_parent;     // lambda over the joint_nv() joint-space velocities (the base's six form a chain)

  /// The number of joints n; dof() = nv() counts the base's six velocities too.
  int joints() const { return static_cast<int>(A.size()); }
  bool coupled() const { return !coordinate.empty(); }
  /// The independent joint coordinates: joints() less the coupled ones.
  int coordinates() const { return coupled() ? *std::max_element(coordinate.begin(), coordinate.end()) + 1 : joints(); }
  int nv() const { return coordinates() + (floating ? 6 : 0); }
  /// The rigid bodies that carry inertia: the links, and a floating base.
  int bodies() const { return joints() + (floating ? 1 : 0); }
  int nq() const { return coordinates() + (floating ? 7 : 0); }
  int dof() const { return nv(); }
  /// The size of the joint-space velocities the algorithms work in: nv() unless coupled.
  int joint_nv() const { return joints() + (floating ? 6 : 0); }
  /// Where joint i's entries start in q and in v (0 for a fixed base).
  int q_offset() const { return floating ? 7 : 0; }
  int v_offset() const { return floating ? 6 : 0; }
  bool is_chain() const {
    for (int i = 0; i < joints(); ++i)
      if (parent[static_cast<std::size_t>(i)] != i - 1) return false;
    return true;
  }
};

namespace detail {
/// v_parent: the base's six velocities in a chain (entry k hangs from k - 1), then each joint's
/// entry from its parent's (the base's last entry for a root joint).
template <class S> void set_v_parent(Model<S>& model) {
  const int o = model.v_offset();
  model.v_parent.assign(static_cast<std::size_t>(model.joint_nv()), -1);
  for (int k = 1; k < o; ++k) model.v_parent[static_cast<std::size_t>(k)] = k - 1;
  for (int i = 0; i < model.joints(); ++i) {
    const int p = model.parent[static_cast<std::size_t>(i)];
    model.v_parent[static_cast<std::size_t>(o + i)] = p >= 0 ? o + p : o - 1;
  }
}
}  // namespace detail

/// Makes a tree Model from the notes' quantities, with parent[i] the index of joint i's parent
/// (-1: the base) in depth-first order. Throws std::invalid_argument on sizes that do not match,
/// a parent out of depth-first order, a tip on no link, or a zero screw axis (descriptions are
/// validated before they get here).
template <class S>
Model<S> make_tree_model(std::vector<int> parent, std::vector<Transform<S>> M, std::vector<Vec6<S>> A,
                         std::vector<SpatialInertia<S>> G, std::vector<Tip<S>> tips, const Vec3<S>& gravity,
                         VectorX<S> armature = VectorX<S>()) {
  const std::size_t n = A.size();
  const int ni = static_cast<int>(n);
  if (M.size() != n || G.size() != n || parent.size() != n)
    throw std::invalid_argument("make_tree_model: parent, M, A and G must have one entry per joint");
  if (armature.size() == 0) armature = VectorX<S>::Zero(static_cast<Eigen::Index>(n));
  if (static_cast<std::size_t>(armature.size()) != n)
    throw std::invalid_argument("make_tree_model: armature must have one entry per joint");
  if (tips.empty()) throw std::invalid_argument("make_tree_model: a model needs at least one tip");
  for (const Tip<S>& tip : tips)
    if (tip.body < -1 || tip.body >= ni) throw std::invalid_argument("make_tree_model: tip on no link");
  // Depth first: joint i hangs from i - 1 or from one of its ancestors (or the base).
  for (int i = 0; i < ni; ++i) {
    int a = i - 1;
    while (a >= 0 && a != parent[static_cast<std::size_t>(i)]) a = parent[static_cast<std::size_t>(a)];
    if (parent[static_cast<std::size_t>(i)] < -1 || a != parent[static_cast<std::size_t>(i)])
      throw std::invalid_argument("make_tree_model: joints are not in depth-first order (joint " +
                                  std::to_string(i + 1) + ")");
  }
  Model<S> model;
  model.parent = std::move(parent);
  model.M = std::move(M);
  model.A = std::move(A);
  model.G = std::move(G);
  model.tips = std::move(tips);
  model.gravity = gravity;
  model.armature = std::move(armature);
  for (std::size_t i = 0; i < n; ++i) {
    if (model.A[i].norm() == S(0)) throw std::invalid_argument("make_tree_model: screw axis of zero length");
    model.motion.push_back(JointMotion<S>::make(model.A[i], model.M[i]));
    model.joint_names.push_back("joint" + std::to_string(i + 1));
  }
  model.subtree_end.assign(n, 0);
  for (int i = ni - 1; i >= 0; --i) {
    int& end = model.subtree_end[static_cast<std::size_t>(i)];
    end = std::max(end, i + 1);
    const int p = model.parent[static_cast<std::size_t>(i)];
    if (p >= 0) model.subtree_end[static_cast<std::size_t>(p)] = std::max(model.subtree_end[static_cast<std::size_t>(p)], end);
  }
  detail::set_v_parent(model);
  return model;
}

/// Makes a serial-chain Model: the tree with lambda(i) = i - 1 and one tip {n+1} on the last link.
template <class S>
Model<S> make_model(std::vector<Transform<S>> M_i_im1, std::vector<Vec6<S>> A, std::vector<SpatialInertia<S>> G,
                    const Transform<S>& M_tip, const Vec3<S>& gravity, VectorX<S> armature = VectorX<S>()) {
  const int n = static_cast<int>(A.size());
  std::vector<int> parent(A.size());
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i - 1;
  return make_tree_model<S>(std::move(parent), std::move(M_i_im1), std::move(A), std::move(G),
                            {Tip<S>{"tip", n - 1, M_tip}}, gravity, std::move(armature));
}

/// The same robot on a free base: the base {0} of `model` becomes the floating body {b}, with
/// spatial inertia G_base in {b}; q and v gain the base's 7 and 6 leading entries.
template <class S> Model<S> with_floating_base(Model<S> model, const SpatialInertia<S>& G_base) {
  model.floating = true;
  model.G_base = G_base;
  detail::set_v_parent(model);
  return model;
}

/// The same robot with coupled joints: joint i is driven by the independent coordinate
/// coordinate[i] (0-based, after a floating base's entries) as theta_i = multiplier[i] q + offset[i].
/// The coordinates are numbered 0, 1, ... without a gap, and an independent joint is the one
/// coordinate of its own with multiplier 1 and offset 0. Throws std::invalid_argument on sizes
/// that do not match or coordinates with a gap.
template <class S>
Model<S> with_coupling(Model<S> model, std::vector<int> coordinate, std::vector<S> multiplier, std::vector<S> offset) {
  const auto n = static_cast<std::size_t>(model.joints());
  if (coordinate.size() != n || multiplier.size() != n || offset.size() != n)
    throw std::invalid_argument("with_coupling: coordinate, multiplier and offset must have one entry per joint");
  std::vector<bool> used(n, false);
  for (const int k : coordinate) {
    if (k < 0 || static_cast<std::size_t>(k) >= n) throw std::invalid_argument("with_coupling: a coordinate out of range");
    used[static_cast<std::size_t>(k)] = true;
  }
  const auto count = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  for (std::size_t k = 0; k < count; ++k)
    if (!used[k]) throw std::invalid_argument("with_coupling: the coordinates must be numbered without a gap");
  model.coordinate = std::move(coordinate);
  model.multiplier = std::move(multiplier);
  model.offset = std::move(offset);
  return model;
}

/// Makes a Model from the Modern Robotics inputs: Mlist = {M_01, M_12, ..., M_n,n+1} (the pose of
/// {i} in {i-1} at home), Glist = {G_1, ..., G_n} and the space screw axes S_i as columns of Slist.
/// A_i = [Ad_{M_0i^-1}] S_i.
template <class S>
Model<S> make_model_from_mr(const std::vector<Mat4<S>>& Mlist, const std::vector<Mat6<S>>& Glist,
                            const Matrix6X<S>& Slist, const Vec3<S>& gravity) {
  const std::size_t n = static_cast<std::size_t>(Slist.cols());
  if (Mlist.size() != n + 1 || Glist.size() != n)
    throw std::invalid_argument("make_model_from_mr: Mlist needs n+1 entries and Glist n for n screw axes");
  std::vector<Transform<S>> M_i_im1;
  std::vector<Vec6<S>> A;
  std::vector<SpatialInertia<S>> G;
  Transform<S> M_0i;
  for (std::size_t i = 0; i < n; ++i) {
    const Transform<S> M_im1_i = Transform<S>::from_matrix(Mlist[i]);
    M_0i = M_0i * M_im1_i;
    M_i_im1.push_back(M_im1_i.inverse());
    A.push_back(M_0i.inverse().act(Slist.col(static_cast<Eigen::Index>(i))));
    G.push_back(SpatialInertia<S>::from_matrix(Glist[i]));
  }
  const Transform<S> M_tip = Transform<S>::from_matrix(Mlist[n]).inverse();
  return make_model<S>(std::move(M_i_im1), std::move(A), std::move(G), M_tip, gravity);
}

/// Every buffer the algorithms use, sized once for a model. Per joint i: T[i] = T_{i,lambda(i)},
/// the link's twist V, acceleration Vd and wrench F in {i}; the base's in {b}. With a fixed base,
/// V_b = 0, Vd_b = (0, -g), and after an RNEA F_b is the wrench the base applies to the robot
/// through its root joints, in {0}.
template <class S> struct Data {
  std::vector<Transform<S>> T;  // T_{i,lambda(i)} at the last q
  std::vector<Transform<S>> T_0i;  // the pose of {i} in {0} (energies)
  Transform<S> T_0b;               // the base pose (identity for a fixed base)
  std::vector<Vec6<S>> V, Vd, F;
  Vec6<S> V_b, Vd_b, F_b;
  std::vector<SpatialInertia<S>> Ic;  // composite inertias (CRBA, the centroidal momentum)
  SpatialInertia<S> Ic_b;
  std::vector<Mat6<S>> Ia;            // articulated-body inertias (ABA)
  Mat6<S> Ia_b;
  std::vector<Vec6<S>> pa, c_bias, U;
  Vec6<S> pa_b;
  std::vector<S> D, u;
  std::vector<Matrix6X<S>> J, Jd;  // body Jacobians of each link and their time derivatives (joint space)
  Matrix6X<S> J_b, Jd_b;           // the base's: [I6 0] for a floating base, 0 for a fixed one
  Matrix6X<S> Fc;                  // CRBA: the column wrenches Ic_k A_k, carried towards the base
  VectorX<S> tau, qdd, h, g, c, rhs, zero;
  MatrixX<S> Mq, C, L;             // L: the LTL factors of Mq
  MatrixX<S> Y;                    // the regressor, nv x 10 bodies
  Eigen::LDLT<MatrixX<S>> ldlt;
  /// A coupled model's joint space (empty otherwise): the arguments expanded, q_j = (base,
  /// multiplier q + offset), and the results before they are contracted by G.
  VectorX<S> q_j, qd_j, qdd_j, tau_j;
  MatrixX<S> M_j, C_j, Y_j;
  Matrix6X<S> J_tip_j;
  /// Point contacts (contact.hpp), with room for contact_capacity frames of 3 rows each (the
  /// model's tips, each once; a longer list grows them): the stacked contact Jacobians Jc (in
  /// {0}), their Jdot qd (gamma), M^-1 Jc^T, the Schur complement Kc = Jc M^-1 Jc^T (then its
  /// damped Cholesky factor), the forces solved for, a residual (r_c) and M^-1 Jc^T of it (v_c);
  /// the damping mu of the last solve. And one
  /// tip's contact Jacobian J3, its body Jacobian J6 and M^-1 J6^T (the operational space).
  Eigen::Index contact_capacity = 0;
  MatrixX<S> Jc, MinvJt, Kc;
  VectorX<S> gamma, lambda_c, r_c, v_c;
  S contact_mu = S(0);
  Matrix3X<S> J3;
  Matrix6X<S> J6;
  Eigen::Matrix<S, Eigen::Dynamic, 6> MinvJ6t;

  explicit Data(const Model<S>& model) : ldlt(model.nv()) {
    const int n = model.nv(), nj = model.joint_nv();
    const auto un = static_cast<std::size_t>(model.joints());
    T.resize(un);
    T_0i.resize(un);
    V.assign(un, Vec6<S>::Zero());
    Vd.assign(un, Vec6<S>::Zero());
    F.assign(un, Vec6<S>::Zero());
    V_b = Vd_b = F_b = pa_b = Vec6<S>::Zero();
    Ic.resize(un);
    Ia.assign(un, Mat6<S>::Zero());
    Ia_b = Mat6<S>::Zero();
    pa.assign(un, Vec6<S>::Zero());
    c_bias.assign(un, Vec6<S>::Zero());
    U.assign(un, Vec6<S>::Zero());
    D.assign(un, S(0));
    u.assign(un, S(0));
    J.assign(un, Matrix6X<S>::Zero(6, nj));
    Jd.assign(un, Matrix6X<S>::Zero(6, nj));
    J_b = Jd_b = Matrix6X<S>::Zero(6, nj);
    if (model.floating) J_b.template leftCols<6>().setIdentity();
    Fc = Matrix6X<S>::Zero(6, nj);
    tau = qdd = h = g = c = rhs = zero = VectorX<S>::Zero(n);
    // Entries of M between joints on different branches are zero, and no algorithm writes them.
    Mq = C = L = MatrixX<S>::Zero(n, n);
    // Likewise Y's entries of a joint against a body off its subtree.
    Y = MatrixX<S>::Zero(n, 10 * model.bodies());
    if (model.coupled()) {
      q_j = VectorX<S>::Zero(model.joints() + (model.floating ? 7 : 0));
      qd_j = qdd_j = tau_j = VectorX<S>::Zero(nj);
      M_j = C_j = MatrixX<S>::Zero(nj, nj);
      Y_j = MatrixX<S>::Zero(nj, 10 * model.bodies());
      J_tip_j = Matrix6X<S>::Zero(6, nj);
    }
    contact_capacity = static_cast<Eigen::Index>(model.tips.size());
    const Eigen::Index nc = 3 * contact_capacity;
    Jc = MatrixX<S>::Zero(nc, n);
    MinvJt = MatrixX<S>::Zero(n, nc);
    Kc = MatrixX<S>::Zero(nc, nc);
    gamma = lambda_c = r_c = VectorX<S>::Zero(nc);
    v_c = VectorX<S>::Zero(n);
    J3 = Matrix3X<S>::Zero(3, n);
    J6 = Matrix6X<S>::Zero(6, n);
    MinvJ6t = Eigen::Matrix<S, Eigen::Dynamic, 6>::Zero(n, 6);
  }
};

namespace detail {
/// The failures of check_size and check_tip below, out of line of the checks: the message, and
/// the allocations that building it takes, exist on the failure path only.
[[noreturn]] inline void throw_wrong_size(const char* function, const char* argument, Eigen::Index size,
                                          const char* expected_name, Eigen::Index expected, const char* unit) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has " + std::to_string(size) + " " + unit +
                              ", expected " + expected_name + " = " + std::to_string(expected));
}
[[noreturn]] inline void throw_wrong_tip(const char* function, int tip, std::size_t tips) {
  throw std::invalid_argument(std::string(function) + ": tip is " + std::to_string(tip) + ", expected 0 <= tip < " +
                              std::to_string(tips) + " (the model's tips)");
}

/// Every public algorithm checks the sizes of its arguments on entry, as Pinocchio does: a vector
/// of the wrong size would otherwise be read or written past its end in a release build. Throws
/// std::invalid_argument naming the function, the argument, its size and the expected one
/// ("rnea: qd has 5 entries, expected nv = 6") unless size == expected; on success it is one
/// integer compare and allocates nothing.
inline void check_size(const char* function, const char* argument, Eigen::Index size, const char* expected_name,
                       Eigen::Index expected, const char* unit = "entries") {
  if (size != expected) throw_wrong_size(function, argument, size, expected_name, expected, unit);
}

/// check_size for a configuration (nq entries) and for a velocity, an acceleration or torques (nv).
template <class S, class V> void check_q(const char* function, const Model<S>& model, const V& q) {
  check_size(function, "q", q.size(), "nq", model.nq());
}
template <class S, class V> void check_v(const char* function, const char* argument, const Model<S>& model, const V& v) {
  check_size(function, argument, v.size(), "nv", model.nv());
}

/// Throws std::invalid_argument unless tip indexes one of model.tips.
template <class S> void check_tip(const char* function, const Model<S>& model, int tip) {
  if (tip < 0 || static_cast<std::size_t>(tip) >= model.tips.size()) throw_wrong_tip(function, tip, model.tips.size());
}
}  // namespace detail

template <class T> struct non_deduced { using type = T; };
/// A read-only view of any contiguous vector (no copy). Not deduced: the scalar comes from the Model.
template <class S> using VecRef = typename non_deduced<Eigen::Ref<const VectorX<S>>>::type;
/// A wrench argument; not deduced either, so expressions convert.
template <class S> using WrenchArg = typename non_deduced<Vec6<S>>::type;

/// T_0b from a floating base's q = (p, quat_x, quat_y, quat_z, quat_w, ...); the quaternion is
/// taken as unit (see normalize).
template <class S> Transform<S> base_pose(const VecRef<S>& q) {
  const Eigen::Quaternion<S> quat(q[6], q[3], q[4], q[5]);
  return {quat.toRotationMatrix(), q.template head<3>()};
}

namespace detail {
/// q in joint space: q itself, or a coupled model's data.q_j, every joint's coordinate
/// multiplier q[coordinate] + offset after the base's entries.
template <class S> VecRef<S> joint_q(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  if (!model.coupled()) return q;
  const int o = model.q_offset();
  data.q_j.head(o) = q.head(o);
  for (int i = 0; i < model.joints(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    data.q_j[o + i] = model.multiplier[u] * q[o + model.coordinate[u]] + model.offset[u];
  }
  return data.q_j;
}

/// A velocity or acceleration v in joint space: v itself, or G v in `buffer` (joint_nv entries).
template <class S> VecRef<S> joint_v(const Model<S>& model, VectorX<S>& buffer, const VecRef<S>& v) {
  if (!model.coupled()) return v;
  const int o = model.v_offset();
  buffer.head(o) = v.head(o);
  for (int i = 0; i < model.joints(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    buffer[o + i] = model.multiplier[u] * v[o + model.coordinate[u]];
  }
  return buffer;
}

/// The entry of the independent velocities that joint-space entry k (a base's or a joint's) is
/// driven by, and dv_joints[k] / dv[entry].
template <class S> int v_coordinate(const Model<S>& model, int k) {
  const int o = model.v_offset();
  return k < o ? k : o + model.coordinate[static_cast<std::size_t>(k - o)];
}
template <class S> S v_multiplier(const Model<S>& model, int k) {
  const int o = model.v_offset();
  return k < o ? S(1) : model.multiplier[static_cast<std::size_t>(k - o)];
}

/// x = G^T x_j: each joint's generalized force added to its coordinate's, times the multiplier.
template <class S> void contract(const Model<S>& model, const VectorX<S>& x_j, VectorX<S>& x) {
  x.setZero();
  for (int k = 0; k < model.joint_nv(); ++k) x[v_coordinate(model, k)] += v_multiplier(model, k) * x_j[k];
}

/// The rows of Y = G^T Y_j.
template <class S> void contract_rows(const Model<S>& model, const MatrixX<S>& Y_j, MatrixX<S>& Y) {
  Y.setZero();
  for (int k = 0; k < model.joint_nv(); ++k) Y.row(v_coordinate(model, k)) += v_multiplier(model, k) * Y_j.row(k);
}

/// M = G^T M_j G (a matrix of joint space on both sides: M, C).
template <class S> void contract_both(const Model<S>& model, const MatrixX<S>& M_j, MatrixX<S>& M) {
  M.setZero();
  const int nj = model.joint_nv();
  for (int r = 0; r < nj; ++r)
    for (int k = 0; k < nj; ++k)
      M(v_coordinate(model, r), v_coordinate(model, k)) += v_multiplier(model, r) * v_multiplier(model, k) * M_j(r, k);
}

/// The columns of J = J_j G.
template <class S> void contract_columns(const Model<S>& model, const Matrix6X<S>& J_j, Matrix6X<S>& J) {
  J.setZero();
  for (int k = 0; k < model.joint_nv(); ++k) J.col(v_coordinate(model, k)) += v_multiplier(model, k) * J_j.col(k);
}

/// Adds the column of joint-space entry k to J (of any row count): to column k, or a coupled
/// model's to its coordinate's column, times the multiplier, as contract_columns does.
template <class S, class Matrix, class Column>
EOMGEN_INLINE void add_joint_column(const Model<S>& model, int k, Matrix& J, const Column& column) {
  if (!model.coupled()) J.col(k) += column;
  else J.col(v_coordinate(model, k)) += v_multiplier(model, k) * column;
}

/// update_transforms at a configuration of joint space.
template <class S> void joint_transforms(const Model<S>& model, Data<S>& data, const VecRef<S>& q_j) {
  const int o = model.q_offset();
  if (model.floating) data.T_0b = base_pose<S>(q_j);
  for (int i = 0; i < model.joints(); ++i) model.motion[i].transform(q_j[o + i], data.T[i]);
}
}  // namespace detail

/// data.T[i] = T_{i,lambda(i)}(q): the link transforms at q; data.T_0b the base pose.
template <class S> void update_transforms(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  detail::check_q("update_transforms", model, q);
  detail::joint_transforms(model, data, detail::joint_q(model, data, q));
}

/// q_next = q (+) v dt: the base moves along the exponential of its body twist, T_0b exp([V_b] dt),
/// the joints by v dt. q_next has nq entries; its quaternion is unit if q's was.
template <class S>
void integrate(const Model<S>& model, const VecRef<S>& q, const VecRef<S>& v, const S& dt, VectorX<S>& q_next) {
  using std::cos;
  using std::sin;
  detail::check_q("integrate", model, q);
  detail::check_v("integrate", "v", model, v);
  detail::check_size("integrate", "q_next", q_next.size(), "nq", model.nq());
  const int oq = model.q_offset(), ov = model.v_offset();
  for (int i = 0; i < model.coordinates(); ++i) q_next[oq + i] = q[oq + i] + v[ov + i] * dt;
  if (!model.floating) return;
  const Vec6<S> V_b = v.template head<6>();
  const Transform<S> T = base_pose<S>(q);
  const Transform<S> step = exp_se3<S>(V_b, dt);
  q_next.template head<3>() = T.p + T.R * step.p;
  // The rotation's half of the step as a quaternion, so that q's quaternion is carried exactly.
  const Vec3<S> w = V_b.template head<3>();
  const S wn = w.norm();
  const S half = S(0.5) * wn * dt;
  Eigen::Quaternion<S> dquat(S(1), S(0), S(0), S(0));
  if (wn != S(0)) {
    const Vec3<S> axis = w / wn;
    dquat = Eigen::Quaternion<S>(cos(half), sin(half) * axis.x(), sin(half) * axis.y(), sin(half) * axis.z());
  }
  const Eigen::Quaternion<S> quat = Eigen::Quaternion<S>(q[6], q[3], q[4], q[5]) * dquat;
  q_next[3] = quat.x();
  q_next[4] = quat.y();
  q_next[5] = quat.z();
  q_next[6] = quat.w();
}

/// Scales a floating base's quaternion in q to unit length (after integration in coordinates).
template <class S> void normalize(const Model<S>& model, VectorX<S>& q) {
  detail::check_q("normalize", model, q);
  if (model.floating) q.template segment<4>(3).normalize();
}

}  // namespace eomgen
