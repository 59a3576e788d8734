// The chain model in the notes' terms, and the workspace the algorithms write into.
//
// Frames: {0} is the base, {i} (i = 1..n) is attached to link i (the notes put it at the link's
// centre of mass, but any frame fixed in the link works), {n+1} is the tip, fixed in {n}.
//   M[i-1]  = M_{i,i-1}: the pose of {i-1} in {i} at the home configuration (theta = 0);
//   A[i-1]  = A_i: the screw axis of joint i in {i};
//   G[i-1]  = G_i: the spatial inertia of link i in {i};
//   M_tip   = M_{n+1,n}; gravity: the vector g in {0} (Vdot_0 = (0, -g)).
// A Model is constant once made by make_model(); all algorithms write into a Data made from it,
// which holds every buffer they need, so no algorithm call allocates. An algorithm returns a const
// reference into its Data (data.tau, data.Mq, ...): copy it before the next call on the same Data.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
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

template <class S> struct Model {
  std::string name;
  std::vector<std::string> joint_names;
  std::vector<Transform<S>> M;  // M_{i,i-1}
  std::vector<Vec6<S>> A;       // A_i in {i}
  std::vector<SpatialInertia<S>> G;
  Transform<S> M_tip;           // M_{n+1,n}
  Vec3<S> gravity = Vec3<S>(S(0), S(0), S(-9.81));
  VectorX<S> armature;          // rotor inertia reflected to each joint, added to M_ii
  std::vector<JointMotion<S>> motion;  // derived from M and A by make_model

  int dof() const { return static_cast<int>(A.size()); }
};

/// Makes a Model from the notes' quantities. Throws std::invalid_argument on sizes that do not
/// match or a zero screw axis (descriptions are validated before they get here).
template <class S>
Model<S> make_model(std::vector<Transform<S>> M_i_im1, std::vector<Vec6<S>> A, std::vector<SpatialInertia<S>> G,
                    const Transform<S>& M_tip, const Vec3<S>& gravity, VectorX<S> armature = VectorX<S>()) {
  const std::size_t n = A.size();
  if (M_i_im1.size() != n || G.size() != n)
    throw std::invalid_argument("make_model: M, A and G must have one entry per joint");
  if (armature.size() == 0) armature = VectorX<S>::Zero(static_cast<Eigen::Index>(n));
  if (static_cast<std::size_t>(armature.size()) != n)
    throw std::invalid_argument("make_model: armature must have one entry per joint");
  Model<S> model;
  model.M = std::move(M_i_im1);
  model.A = std::move(A);
  model.G = std::move(G);
  model.M_tip = M_tip;
  model.gravity = gravity;
  model.armature = std::move(armature);
  for (std::size_t i = 0; i < n; ++i) {
    if (model.A[i].norm() == S(0)) throw std::invalid_argument("make_model: screw axis of zero length");
    model.motion.push_back(JointMotion<S>::make(model.A[i], model.M[i]));
    model.joint_names.push_back("joint" + std::to_string(i + 1));
  }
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

/// Every buffer the algorithms use, sized once for a model.
template <class S> struct Data {
  std::vector<Transform<S>> T;  // T_{i,i-1} at the last q
  std::vector<Vec6<S>> V, Vd, F;
  std::vector<SpatialInertia<S>> Ic;  // composite inertias (CRBA)
  std::vector<Mat6<S>> Ia;            // articulated-body inertias (ABA)
  std::vector<Vec6<S>> pa, c_bias, U;
  std::vector<S> D, u;
  std::vector<Matrix6X<S>> J, Jd;  // body Jacobians of each link and their time derivatives
  Matrix6X<S> Fc;                  // CRBA: the column wrenches Ic_k A_k, carried down the chain
  VectorX<S> tau, qdd, h, g, c, rhs, zero;
  MatrixX<S> Mq, C;
  Eigen::LDLT<MatrixX<S>> ldlt;

  explicit Data(const Model<S>& model) : ldlt(model.dof()) {
    const int n = model.dof();
    const auto un = static_cast<std::size_t>(n);
    T.resize(un);
    V.assign(un, Vec6<S>::Zero());
    Vd.assign(un, Vec6<S>::Zero());
    F.assign(un, Vec6<S>::Zero());
    Ic.resize(un);
    Ia.assign(un, Mat6<S>::Zero());
    pa.assign(un, Vec6<S>::Zero());
    c_bias.assign(un, Vec6<S>::Zero());
    U.assign(un, Vec6<S>::Zero());
    D.assign(un, S(0));
    u.assign(un, S(0));
    J.assign(un, Matrix6X<S>::Zero(6, n));
    Jd.assign(un, Matrix6X<S>::Zero(6, n));
    Fc = Matrix6X<S>::Zero(6, n);
    tau = qdd = h = g = c = rhs = zero = VectorX<S>::Zero(n);
    Mq = C = MatrixX<S>::Zero(n, n);
  }
};

template <class T> struct non_deduced { using type = T; };
/// A read-only view of any contiguous vector (no copy). Not deduced: the scalar comes from the Model.
template <class S> using VecRef = typename non_deduced<Eigen::Ref<const VectorX<S>>>::type;
/// A wrench argument; not deduced either, so expressions convert.
template <class S> using WrenchArg = typename non_deduced<Vec6<S>>::type;

/// data.T[i] = T_{i+1,i}(q): the link transforms at q.
template <class S> void update_transforms(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  assert(q.size() == model.dof());
  for (int i = 0; i < model.dof(); ++i) model.motion[i].transform(q[i], data.T[i]);
}

}  // namespace eomgen
