// Forward kinematics of the links and the tips, the tip Jacobians (a contact point's too), and the
// energies.
#pragma once

#include "eomgen/model.hpp"
#include "eomgen/rnea.hpp"

namespace eomgen {

namespace detail {
/// T_{tip,0}^-1 = T_{0,tip} from the link transforms already in data.T (and data.T_0b).
template <class S> Transform<S> tip_pose_of(const Model<S>& model, const Data<S>& data, int tip) {
  const Tip<S>& t = model.tips[static_cast<std::size_t>(tip)];
  Transform<S> T_tip_j = t.M;  // T_{tip,j}, walking j from the tip's link to the base
  for (int j = t.body; j >= 0; j = model.parent[j]) T_tip_j = T_tip_j * data.T[j];
  if (model.floating) T_tip_j = T_tip_j * data.T_0b.inverse();
  return T_tip_j.inverse();
}

/// data.T_0i[i] = T_{0i}, the pose of every link in {0}, from data.T and data.T_0b.
template <class S> void link_poses(const Model<S>& model, Data<S>& data) {
  for (int i = 0; i < model.joints(); ++i) {
    const int p = model.parent[i];
    data.T_0i[i] = (p >= 0 ? data.T_0i[p] : data.T_0b) * data.T[i].inverse();
  }
}
}  // namespace detail

/// T_{0,tip}(q): the pose of tips[tip] in {0} (tip 0 is a chain's {n+1}).
template <class S> Transform<S> tip_pose(const Model<S>& model, Data<S>& data, const VecRef<S>& q, int tip = 0) {
  detail::check_q("tip_pose", model, q);
  detail::check_tip("tip_pose", model, tip);
  update_transforms(model, data, q);
  return detail::tip_pose_of(model, data, tip);
}

/// The body Jacobian of tips[tip], in the tip's frame (6 x nv): column i is [Ad_{T_{tip,i}}] A_i
/// for joint i between the tip and the base, zero for the joints on other branches; a floating
/// base's six columns are [Ad_{T_{tip,b}}]. A coupled model's is J_joints G: a coupled joint's
/// column added to its coordinate's, times the multiplier.
template <class S>
void body_jacobian(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix6X<S>& J_out, int tip = 0) {
  detail::check_q("body_jacobian", model, q);
  detail::check_size("body_jacobian", "J_b", J_out.cols(), "nv", model.nv(), "columns");
  detail::check_tip("body_jacobian", model, tip);
  update_transforms(model, data, q);
  const Tip<S>& t = model.tips[static_cast<std::size_t>(tip)];
  const int ov = model.v_offset();
  Matrix6X<S>& J_b = model.coupled() ? data.J_tip_j : J_out;
  J_b.setZero();
  Transform<S> T_tip_i = t.M;  // T_{tip,i}, starting at the tip's link
  for (int i = t.body; i >= 0; i = model.parent[i]) {
    J_b.col(ov + i) = T_tip_i.act(model.A[i]);
    T_tip_i = T_tip_i * data.T[i];
  }
  if (model.floating) J_b.template leftCols<6>() = T_tip_i.adjoint();
  if (model.coupled()) detail::contract_columns(model, data.J_tip_j, J_out);
}

/// The space Jacobian of tips[tip], in {0}: [Ad_{T_{0,tip}}] J_b.
template <class S>
void space_jacobian(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix6X<S>& J_s, int tip = 0) {
  detail::check_q("space_jacobian", model, q);
  detail::check_size("space_jacobian", "J_s", J_s.cols(), "nv", model.nv(), "columns");
  detail::check_tip("space_jacobian", model, tip);
  body_jacobian(model, data, q, J_s, tip);
  const Transform<S> T_0tip = detail::tip_pose_of(model, data, tip);
  for (int i = 0; i < model.nv(); ++i) J_s.col(i) = T_0tip.act(Vec6<S>(J_s.col(i)));
}

/// The contact Jacobian of tips[tip] (3 x nv): J qd is the velocity in {0} of the point at the
/// tip frame's origin, J = R_{0,tip} times the linear rows of body_jacobian's J_b (the origin's
/// velocity in the tip's axes). Column i is R_{0,tip} times the linear part of [Ad_{T_{tip,i}}] A_i,
/// zero off the tip's branch; a floating base's six are R_{0,tip} ([p] R, R) for T_{tip,b} =
/// (R, p), that is (-[p_{0,tip} - p_{0,b}] R_{0,b}, R_{0,b}). A coupled model's is J_joints G.
template <class S>
void contact_jacobian(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix3X<S>& J, int tip = 0) {
  detail::check_q("contact_jacobian", model, q);
  detail::check_size("contact_jacobian", "J", J.cols(), "nv", model.nv(), "columns");
  detail::check_tip("contact_jacobian", model, tip);
  update_transforms(model, data, q);
  const Tip<S>& t = model.tips[static_cast<std::size_t>(tip)];
  const Mat3<S> R_0tip = detail::tip_pose_of(model, data, tip).R;
  const int ov = model.v_offset();
  J.setZero();
  Transform<S> T_tip_i = t.M;  // T_{tip,i}, starting at the tip's link
  for (int i = t.body; i >= 0; i = model.parent[i]) {
    const Vec6<S> column = T_tip_i.act(model.A[i]);  // in the tip's frame
    detail::add_joint_column(model, ov + i, J, Vec3<S>(R_0tip * column.template tail<3>()));
    T_tip_i = T_tip_i * data.T[i];
  }
  if (model.floating) {
    J.template leftCols<3>() = R_0tip * skew<S>(T_tip_i.p) * T_tip_i.R;
    J.template middleCols<3>(3) = R_0tip * T_tip_i.R;
  }
}

/// Jdot qd for contact_jacobian's J: the acceleration in {0} of the point at tips[tip]'s origin
/// at qdd = 0, so that the point's acceleration is J qdd + Jdot qd. The classical acceleration,
/// not the spatial one: with the tip's body twist V = (omega, v) and its rate Vd = (omegad, vd) at
/// qdd = 0 without gravity (the RNEA's forward pass, carried from the link to the tip by the
/// constant [Ad_{M_tip}]), the origin's velocity is R_{0,tip} v and its acceleration
/// R_{0,tip} (vd + omega x v).
template <class S>
Vec3<S> contact_jacobian_dot_times_qd(const Model<S>& model, Data<S>& data, const VecRef<S>& q_in,
                                      const VecRef<S>& qd_in, int tip = 0) {
  detail::check_q("contact_jacobian_dot_times_qd", model, q_in);
  detail::check_v("contact_jacobian_dot_times_qd", "qd", model, qd_in);
  detail::check_tip("contact_jacobian_dot_times_qd", model, tip);
  const VecRef<S> q = detail::joint_q(model, data, q_in);
  const VecRef<S> qd = detail::joint_v(model, data.qd_j, qd_in);
  const VecRef<S> qdd = detail::joint_v(model, data.qdd_j, data.zero);
  const Vec3<S> no_gravity = Vec3<S>::Zero();
  detail::base_motion(model, data, q, qd, qdd, no_gravity);
  for (int i = 0; i < model.joints(); ++i) detail::link_motion(model, data, q, qd, qdd, i);
  const Tip<S>& t = model.tips[static_cast<std::size_t>(tip)];
  const Vec6<S> V = t.M.act(t.body >= 0 ? data.V[t.body] : data.V_b);
  const Vec6<S> Vd = t.M.act(t.body >= 0 ? data.Vd[t.body] : data.Vd_b);
  const Vec3<S> omega = V.template head<3>(), v = V.template tail<3>();
  return detail::tip_pose_of(model, data, tip).R * Vec3<S>(Vd.template tail<3>() + omega.cross(v));
}

/// K = 1/2 sum_i V_i^T G_i V_i + 1/2 sum_i armature_i qd_i^2 (+ 1/2 V_b^T G_base V_b).
template <class S>
S kinetic_energy(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd_in) {
  detail::check_q("kinetic_energy", model, q);
  detail::check_v("kinetic_energy", "qd", model, qd_in);
  update_transforms(model, data, q);
  const VecRef<S> qd = detail::joint_v(model, data.qd_j, qd_in);
  const int ov = model.v_offset();
  data.V_b.setZero();
  S K = S(0);
  if (model.floating) {
    data.V_b = qd.template head<6>();
    K += S(0.5) * data.V_b.dot(model.G_base * data.V_b);
  }
  for (int i = 0; i < model.joints(); ++i) {
    const int p = model.parent[i];
    const Vec6<S> V = data.T[i].act(p >= 0 ? data.V[p] : data.V_b) + model.A[i] * qd[ov + i];
    data.V[i] = V;
    K += S(0.5) * (V.dot(model.G[i] * V) + model.armature[i] * qd[ov + i] * qd[ov + i]);
  }
  return K;
}

/// P = -sum_i m_i g^T p_i, p_i the centre of mass of link i (and of a floating base) in {0}.
template <class S> S potential_energy(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  detail::check_q("potential_energy", model, q);
  update_transforms(model, data, q);
  const Transform<S>& T_0b = data.T_0b;  // the identity for a fixed base
  S P = S(0);
  if (model.floating) P -= model.gravity.dot(T_0b.R * model.G_base.h + model.G_base.m * T_0b.p);
  detail::link_poses(model, data);
  for (int i = 0; i < model.joints(); ++i) {
    const SpatialInertia<S>& G = model.G[i];
    P -= model.gravity.dot(data.T_0i[i].R * G.h + G.m * data.T_0i[i].p);
  }
  return P;
}

/// The centre of mass of the whole robot (every body, a floating base's too) in {0}: the bodies'
/// first moments R_0i h_i + m_i p_0i summed, over their total mass; the origin for a robot
/// without mass.
template <class S> Vec3<S> center_of_mass(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  detail::check_q("center_of_mass", model, q);
  update_transforms(model, data, q);
  const Transform<S>& T_0b = data.T_0b;
  Vec3<S> first = Vec3<S>::Zero();
  S mass = S(0);
  if (model.floating) first += T_0b.R * model.G_base.h + model.G_base.m * T_0b.p, mass += model.G_base.m;
  detail::link_poses(model, data);
  for (int i = 0; i < model.joints(); ++i) {
    const SpatialInertia<S>& G = model.G[i];
    first += data.T_0i[i].R * G.h + G.m * data.T_0i[i].p;
    mass += G.m;
  }
  return mass == S(0) ? first : Vec3<S>(first / mass);
}

}  // namespace eomgen
