// Forward kinematics of the links and the tip, the tip Jacobians, and the energies.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

namespace detail {
/// T_{0,n+1} from the link transforms already in data.T.
template <class S> Transform<S> tip_pose_of(const Model<S>& model, const Data<S>& data) {
  Transform<S> T_0i;
  for (int i = 0; i < model.dof(); ++i) T_0i = T_0i * data.T[i].inverse();
  return T_0i * model.M_tip.inverse();
}
}  // namespace detail

/// T_{0,n+1}(q): the pose of the tip frame in the base.
template <class S> Transform<S> tip_pose(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  update_transforms(model, data, q);
  return detail::tip_pose_of(model, data);
}

/// The body Jacobian of the tip, in {n+1}: column i is [Ad_{T_{n+1,i}}] A_i.
template <class S>
void body_jacobian(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix6X<S>& J_b) {
  update_transforms(model, data, q);
  Transform<S> T_tip_i = model.M_tip;  // T_{n+1,i}, starting at i = n
  for (int i = model.dof() - 1; i >= 0; --i) {
    J_b.col(i) = T_tip_i.act(model.A[i]);
    T_tip_i = T_tip_i * data.T[i];
  }
}

/// The space Jacobian of the tip, in {0}: [Ad_{T_{0,n+1}}] J_b.
template <class S>
void space_jacobian(const Model<S>& model, Data<S>& data, const VecRef<S>& q, Matrix6X<S>& J_s) {
  body_jacobian(model, data, q, J_s);
  const Transform<S> T_0tip = detail::tip_pose_of(model, data);
  for (int i = 0; i < model.dof(); ++i) J_s.col(i) = T_0tip.act(Vec6<S>(J_s.col(i)));
}

/// K = 1/2 sum_i V_i^T G_i V_i + 1/2 sum_i armature_i qd_i^2.
template <class S>
S kinetic_energy(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd) {
  update_transforms(model, data, q);
  Vec6<S> V = Vec6<S>::Zero();
  S K = S(0);
  for (int i = 0; i < model.dof(); ++i) {
    V = data.T[i].act(V) + model.A[i] * qd[i];
    K += S(0.5) * (V.dot(model.G[i] * V) + model.armature[i] * qd[i] * qd[i]);
  }
  return K;
}

/// P = -sum_i m_i g^T p_i, p_i the centre of mass of link i in {0}.
template <class S> S potential_energy(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  update_transforms(model, data, q);
  Transform<S> T_0i;
  S P = S(0);
  for (int i = 0; i < model.dof(); ++i) {
    T_0i = T_0i * data.T[i].inverse();
    const SpatialInertia<S>& G = model.G[i];
    P -= model.gravity.dot(T_0i.R * G.h + G.m * T_0i.p);
  }
  return P;
}

}  // namespace eomgen
