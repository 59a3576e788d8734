// The whole robot's mass, the Jacobian of its centre of mass, and its centroidal momentum
// (D. E. Orin, A. Goswami and S.-H. Lee, "Centroidal dynamics of a humanoid robot", Autonomous
// Robots 35, 2013).
//
// Frames: c = center_of_mass(q) in {0}, M = total_mass; {G} is the frame at c with axes parallel
// to {0}. The centroidal momentum h_G = (k_G, l) is the robot's spatial momentum in {G}: k_G the
// angular momentum about c, l = M cdot the linear momentum, both in {0}'s axes, angular first as
// every wrench here. Each body's momentum G_i V_i (in {i}, V_i its body twist) is a wrench, moved
// to {G} by X_{G,i}^* = [Ad_{T_{i,G}}]^T, T_{G,i} = (R_{0i}, p_{0i} - c):
//   h_G = sum_i X_{G,i}^* G_i V_i = A_G(q) qd,  X^*_{G,a} (n, f) = (R n + (p - c) x R f, R f)
// for T_{0a} = (R, p). A_G's linear rows are M J_com.
#pragma once

#include "eomgen/kinematics.hpp"
#include "eomgen/model.hpp"
#include "eomgen/rnea.hpp"

namespace eomgen {

namespace detail {
/// A wrench F = (n, f) of a frame {a} (about its origin, in its axes) in {G}: about c, in {0}'s
/// axes, for T_0a = (R, p): (R n + (p - c) x R f, R f).
template <class S> Vec6<S> wrench_at_com(const Transform<S>& T_0a, const Vec3<S>& c, const Vec6<S>& F) {
  const Vec3<S> f = T_0a.R * F.template tail<3>();
  Vec6<S> out;
  out << T_0a.R * F.template head<3>() + (T_0a.p - c).cross(f), f;
  return out;
}
}  // namespace detail

/// M: the mass of every body, a floating base's too.
template <class S> S total_mass(const Model<S>& model) {
  S mass = model.floating ? model.G_base.m : S(0);
  for (const SpatialInertia<S>& G : model.G) mass += G.m;
  return mass;
}

/// J_com (3 x nv): d/dt center_of_mass(q) = J_com qd, in {0}. Joint i moves its subtree along its
/// screw in {0}, (w, v) = [Ad_{T_0i}] A_i (v: the velocity of the point at {0}'s origin), so its
/// column is (m_sub v + w x h_sub) / M, with m_sub and h_sub = sum_k m_k p_k the mass and the first
/// moment (in {0}) of the bodies of the subtree. A floating base moves every body: for
/// qd = (omega_b, v_b) and T_0b = (R, p), its six columns are (-[c - p] R, R). Zero for a robot
/// without mass. A coupled model's is J_joints G, as body_jacobian's. Writes data.T, T_0i and the
/// mass and first moment of data.Ic (the subtrees', in {0}).
template <class S>
void center_of_mass_jacobian(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix3X<S>& J) {
  detail::check_q("center_of_mass_jacobian", model, q);
  detail::check_size("center_of_mass_jacobian", "J", J.cols(), "nv", model.nv(), "columns");
  update_transforms(model, data, q);
  detail::link_poses(model, data);
  J.setZero();
  const S mass = total_mass(model);
  if (mass == S(0)) return;
  const int n = model.joints(), ov = model.v_offset();
  Vec3<S> first = Vec3<S>::Zero();  // the whole robot's first moment
  for (int i = 0; i < n; ++i) {
    const SpatialInertia<S>& G = model.G[i];
    data.Ic[i].m = G.m;
    data.Ic[i].h = data.T_0i[i].R * G.h + G.m * data.T_0i[i].p;
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    if (p >= 0) data.Ic[p].m += data.Ic[i].m, data.Ic[p].h += data.Ic[i].h;
    else first += data.Ic[i].h;
  }
  for (int i = 0; i < n; ++i) {
    const Vec6<S> screw = data.T_0i[i].act(model.A[i]);
    const Vec3<S> w = screw.template head<3>();
    const Vec3<S> column = (data.Ic[i].m * screw.template tail<3>() + w.cross(data.Ic[i].h)) / mass;
    detail::add_joint_column(model, ov + i, J, column);
  }
  if (model.floating) {
    const Transform<S>& T_0b = data.T_0b;
    first += T_0b.R * model.G_base.h + model.G_base.m * T_0b.p;
    const Vec3<S> c = first / mass;
    J.template leftCols<3>() = -skew<S>(Vec3<S>(c - T_0b.p)) * T_0b.R;
    J.template middleCols<3>(3) = T_0b.R;
  }
}

/// The centroidal momentum matrix A_G (6 x nv): h_G = A_G qd, the spatial momentum in {G} (about
/// the centre of mass c, in {0}'s axes, angular first; see the top of this file). By composite
/// inertias, as Orin, Goswami and Lee compute it: with Ic_i the composite inertia of joint i's
/// subtree in {i} (CRBA's backward pass), joint i's column is X_{G,i}^* Ic_i A_i, and a floating
/// base's six columns are X_{G,b}^* Ic_b, Ic_b the whole robot's composite inertia in {b}. Zero
/// for a robot without mass. A coupled model's is A_joints G. Writes data.T, T_0i, Ic and Ic_b.
template <class S>
void centroidal_momentum_matrix(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix6X<S>& A_G) {
  detail::check_q("centroidal_momentum_matrix", model, q);
  detail::check_size("centroidal_momentum_matrix", "A_G", A_G.cols(), "nv", model.nv(), "columns");
  update_transforms(model, data, q);
  detail::link_poses(model, data);
  const int n = model.joints(), ov = model.v_offset();
  for (int i = 0; i < n; ++i) data.Ic[i] = model.G[i];
  // The base's composite: in {b} for a floating base, in {0} = {b} for a fixed one (which adds
  // no body of its own).
  data.Ic_b = model.floating ? model.G_base : SpatialInertia<S>();
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    (p >= 0 ? data.Ic[p] : data.Ic_b) += data.Ic[i].transformed_by(data.T[i]);
  }
  const Transform<S>& T_0b = data.T_0b;  // the identity for a fixed base
  const S mass = data.Ic_b.m;
  const Vec3<S> c = mass == S(0) ? Vec3<S>::Zero() : Vec3<S>(T_0b.R * data.Ic_b.com() + T_0b.p);
  A_G.setZero();
  for (int i = 0; i < n; ++i)
    detail::add_joint_column(model, ov + i, A_G, detail::wrench_at_com(data.T_0i[i], c, data.Ic[i] * model.A[i]));
  if (model.floating) {
    const Mat6<S> Ic_b = data.Ic_b.matrix();
    for (int k = 0; k < 6; ++k) A_G.col(k) = detail::wrench_at_com(T_0b, c, Vec6<S>(Ic_b.col(k)));
  }
}

/// Adot_G qd: the rate of h_G at qdd = 0 without gravity, in {G}, so that d/dt h_G = A_G qdd +
/// Adot_G qd. Each body's rate of momentum G_i Vd_i - [ad_{V_i}]^T G_i V_i (in {i}; V_i and Vd_i
/// from the RNEA's forward pass at qdd = 0, no gravity) is moved to {G} and summed. That sum is the
/// rate of the momentum about the point fixed in {0} where c is now; G itself moves, which adds
/// -cdot x l = -cdot x M cdot = 0 to the rate of k_G, nothing. Writes data.T, T_0i, V, Vd (and a
/// floating base's V_b, Vd_b, F_b).
template <class S>
Vec6<S> centroidal_momentum_bias(const Model<S>& model, Data<S>& data, const VecRef<S>& q_in, const VecRef<S>& qd_in) {
  detail::check_q("centroidal_momentum_bias", model, q_in);
  detail::check_v("centroidal_momentum_bias", "qd", model, qd_in);
  const VecRef<S> q = detail::joint_q(model, data, q_in);
  const VecRef<S> qd = detail::joint_v(model, data.qd_j, qd_in);
  const VecRef<S> qdd = detail::joint_v(model, data.qdd_j, data.zero);
  const Vec3<S> no_gravity = Vec3<S>::Zero();
  detail::base_motion(model, data, q, qd, qdd, no_gravity);
  const Transform<S>& T_0b = data.T_0b;  // the identity for a fixed base
  const Vec3<S> origin = Vec3<S>::Zero();
  // The momentum rate about {0}'s origin, and the first moment and mass that place c.
  Vec6<S> rate = Vec6<S>::Zero();
  Vec3<S> first = Vec3<S>::Zero();
  S mass = S(0);
  if (model.floating) {
    rate += detail::wrench_at_com(T_0b, origin, data.F_b);
    first += T_0b.R * model.G_base.h + model.G_base.m * T_0b.p;
    mass += model.G_base.m;
  }
  for (int i = 0; i < model.joints(); ++i) detail::link_motion(model, data, q, qd, qdd, i);
  detail::link_poses(model, data);
  for (int i = 0; i < model.joints(); ++i) {
    const SpatialInertia<S>& G = model.G[i];
    const Vec6<S> F = G * data.Vd[i] - ad_transpose<S>(data.V[i], G * data.V[i]);
    rate += detail::wrench_at_com(data.T_0i[i], origin, F);
    first += data.T_0i[i].R * G.h + G.m * data.T_0i[i].p;
    mass += G.m;
  }
  const Vec3<S> c = mass == S(0) ? Vec3<S>::Zero() : Vec3<S>(first / mass);
  rate.template head<3>() -= c.cross(Vec3<S>(rate.template tail<3>()));
  return rate;
}

}  // namespace eomgen
