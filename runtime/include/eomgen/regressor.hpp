// The dynamic regressor: inverse dynamics is linear in the bodies' standard inertial parameters,
//   rnea(q, qd, qdd) = Y(q, qd, qdd) pi + armature .* qdd_joints   (no tip wrench),
// for every pi, physical or not. Per body, in Pinocchio's order, about the origin of the body's
// frame and in that frame:
//   pi_k = (m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz),
// the compact form (m, h = m c, I) of SpatialInertia, I about the origin, not the centre of mass.
// The bodies (Model::bodies() of them): a floating base's {b} first (G_base), then link i in joint
// order (G[i], in {i}); Y is nv x 10 bodies, column block k for body k. The armature is not a
// column: Y covers the bodies only.
//
// Newton-Euler in pi: a body with twist V = (w, v) and acceleration Vd = (wd, vd) in its frame
// (gravity folded into the base's acceleration, as rnea does), and a = vd + w x v, feels
//   F = G Vd - [ad_V]^T G V = (I wd + w x I w + h x a,  m a + wd x h + w x (w x h)) = A(V, Vd) pi_k,
// the body regressor A (6 x 10): columns m: (0, a); h: (-[a], [wd] + [w]^2); I: (I wd + w x I w
// by I's six entries, 0). Joint i carries the wrenches of its subtree, so with p the path from
// the base to link j (j included):
//   Y(i, block j) = (Ad_{T_{j,i}} A_i)^T A(V_j, Vd_j)   for i on p (joint i's axis in {j}),
//   Y(i, block j) = 0                                    for i off it;
// on a floating base, the base's six rows are wrenches in {b}: Ad_{T_{j,b}}^T A(V_j, Vd_j) for
// link j, and A(V_b, Vd_b) for the base's own block.
#pragma once

#include "eomgen/rnea.hpp"

namespace eomgen {

template <class S> using Vec10 = Eigen::Matrix<S, 10, 1>;
template <class S> using Matrix6x10 = Eigen::Matrix<S, 6, 10>;

/// pi = (m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz) of G (I read as symmetric: its
/// upper triangle).
template <class S> Vec10<S> inertial_parameters(const SpatialInertia<S>& G) {
  Vec10<S> pi;
  pi << G.m, G.h, G.I(0, 0), G.I(0, 1), G.I(1, 1), G.I(0, 2), G.I(1, 2), G.I(2, 2);
  return pi;
}

/// The SpatialInertia with parameters pi, I symmetric; any pi (no check that it is physical).
template <class S> SpatialInertia<S> spatial_inertia_from_parameters(const Vec10<S>& pi) {
  SpatialInertia<S> G;
  G.m = pi[0];
  G.h = pi.template segment<3>(1);
  G.I << pi[4], pi[5], pi[7],  //
      pi[5], pi[6], pi[8],     //
      pi[7], pi[8], pi[9];
  return G;
}

/// The model's pi, 10 bodies() entries: G_base first on a floating base, then G[i] in joint order.
template <class S> VectorX<S> inertial_parameters(const Model<S>& model) {
  VectorX<S> pi(10 * model.bodies());
  int k = 0;
  if (model.floating) pi.template segment<10>(10 * k++) = inertial_parameters(model.G_base);
  for (const SpatialInertia<S>& G : model.G) pi.template segment<10>(10 * k++) = inertial_parameters(G);
  return pi;
}

/// Sets the bodies' inertias from pi (the inverse of inertial_parameters(model)). Nothing else in
/// a Model depends on them; objects built from the model (ClosedForm) must be built again. Throws
/// std::invalid_argument if pi does not have 10 bodies() entries.
template <class S> void set_inertial_parameters(Model<S>& model, const VecRef<S>& pi) {
  detail::check_size("set_inertial_parameters", "pi", pi.size(), "10 per body", 10 * model.bodies());
  int k = 0;
  if (model.floating) model.G_base = spatial_inertia_from_parameters<S>(pi.template segment<10>(10 * k++));
  for (SpatialInertia<S>& G : model.G) G = spatial_inertia_from_parameters<S>(pi.template segment<10>(10 * k++));
}

/// A(V, Vd): the wrench G Vd - [ad_V]^T G V of a body with twist V and acceleration Vd (in its
/// frame) is A(V, Vd) pi for its parameters pi in that frame.
template <class S> Matrix6x10<S> body_regressor(const Vec6<S>& V, const Vec6<S>& Vd) {
  const Vec3<S> w = V.template head<3>(), wd = Vd.template head<3>();
  const Vec3<S> a = Vd.template tail<3>() + w.cross(V.template tail<3>());
  // I x = L(x) (I_xx, I_xy, I_yy, I_xz, I_yz, I_zz); the moment's inertia part is
  // L(wd) + [w] L(w).
  const auto L = [](const Vec3<S>& x) {
    Eigen::Matrix<S, 3, 6> out;
    out << x[0], x[1], S(0), x[2], S(0), S(0),  //
        S(0), x[0], x[1], S(0), x[2], S(0),     //
        S(0), S(0), S(0), x[0], x[1], x[2];
    return out;
  };
  const Mat3<S> W = skew<S>(w);
  Matrix6x10<S> Y = Matrix6x10<S>::Zero();
  Y.template block<3, 1>(3, 0) = a;
  Y.template block<3, 3>(0, 1) = -skew<S>(a);
  Y.template block<3, 3>(3, 1) = skew<S>(wd) + W * W;
  Y.template block<3, 6>(0, 4) = L(wd) + W * L(w);
  return Y;
}

/// Y(q, qd, qdd), nv x 10 bodies(): rnea(q, qd, qdd) = Y pi + armature .* qdd for the model's pi
/// and any other (a coupled model's: + G^T (armature .* G qdd)). Returns data.Y (its entries off
/// each joint's subtree stay zero); writes data.T, V, Vd as rnea does.
template <class S>
const MatrixX<S>& regressor(const Model<S>& model, Data<S>& data, const VecRef<S>& q_in, const VecRef<S>& qd_in,
                            const VecRef<S>& qdd_in) {
  detail::check_q("regressor", model, q_in);
  detail::check_v("regressor", "qd", model, qd_in);
  detail::check_v("regressor", "qdd", model, qdd_in);
  const int n = model.joints(), ov = model.v_offset(), ob = model.floating ? 10 : 0;
  // A coupled model's rows are G^T those of the joints (its columns are still per body).
  const VecRef<S> q = detail::joint_q(model, data, q_in), qd = detail::joint_v(model, data.qd_j, qd_in),
                  qdd = detail::joint_v(model, data.qdd_j, qdd_in);
  MatrixX<S>& Y = model.coupled() ? data.Y_j : data.Y;
  detail::base_motion(model, data, q, qd, qdd, model.gravity);
  if (model.floating) Y.template block<6, 10>(0, 0) = body_regressor<S>(data.V_b, data.Vd_b);
  for (int j = 0; j < n; ++j) {
    detail::link_motion(model, data, q, qd, qdd, j);  // the parent's is done: parents come first
    const Matrix6x10<S> A_j = body_regressor<S>(data.V[j], data.Vd[j]);
    const int col = ob + 10 * j;
    Transform<S> T_ji;  // T_{j,i}, walking i from j towards the base
    for (int i = j; i >= 0; i = model.parent[i]) {
      const Vec6<S> A_i_in_j = T_ji.act(model.A[i]);
      Y.template block<1, 10>(ov + i, col).noalias() = A_i_in_j.transpose() * A_j;
      T_ji = T_ji * data.T[i];
    }
    if (model.floating) Y.template block<6, 10>(0, col).noalias() = T_ji.adjoint().transpose() * A_j;
  }
  if (model.coupled()) detail::contract_rows(model, data.Y_j, data.Y);
  return data.Y;
}

}  // namespace eomgen
