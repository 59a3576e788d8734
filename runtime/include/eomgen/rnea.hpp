// Recursive Newton-Euler inverse dynamics, exactly as the notes state it, on a tree:
//   T_{i,p}  = exp(-[A_i] theta_i) M_{i,p},  p = lambda(i) (the base b for a root joint)
//   V_i    = [Ad_{T_{i,p}}] V_p + A_i thetad_i
//   Vd_i   = [Ad_{T_{i,p}}] Vd_p + [ad_{V_i}] A_i thetad_i + A_i thetadd_i
//   F_i    = G_i Vd_i - [ad_{V_i}]^T G_i V_i + sum over children c: [Ad_{T_{c,i}}]^T F_c (+ the tip's)
//   tau_i  = F_i^T A_i
// A fixed base has V_b = 0 and Vd_b = (0, -g); a floating base has V_b = v_b, Vd_b = vd_b +
// (0, -R_0b^T g), both in {b}, and its own row of tau is F_b (the base's A is the identity).
// F_tip is the wrench a tip applies to the environment, in the tip's frame (tips[0] unless told).
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

namespace detail {
/// V_b and Vd_b (gravity included) of the base; with a floating base also T_0b and F_b's own part.
template <class S>
void base_motion(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd, const VecRef<S>& qdd,
                 const Vec3<S>& gravity) {
  if (!model.floating) {
    data.V_b.setZero();
    data.Vd_b << S(0), S(0), S(0), -gravity;
    data.F_b.setZero();
    return;
  }
  data.T_0b = base_pose<S>(q);
  data.V_b = qd.template head<6>();
  data.Vd_b = qdd.template head<6>();
  data.Vd_b.template tail<3>().noalias() -= data.T_0b.R.transpose() * gravity;
  const SpatialInertia<S>& G = model.G_base;
  data.F_b = G * data.Vd_b - ad_transpose<S>(data.V_b, G * data.V_b);
}

/// The forward pass for link i, its parent's (or the base's) already done: data.T[i] = T_{i,p},
/// data.V[i] and data.Vd[i].
template <class S>
EOMGEN_INLINE void link_motion(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                               const VecRef<S>& qdd, int i) {
  const int p = model.parent[i], oq = model.q_offset(), ov = model.v_offset();
  model.motion[i].transform(q[oq + i], data.T[i]);
  const Vec6<S>& A = model.A[i];
  data.V[i] = data.T[i].act(p >= 0 ? data.V[p] : data.V_b) + A * qd[ov + i];
  data.Vd[i] = data.T[i].act(p >= 0 ? data.Vd[p] : data.Vd_b) + ad<S>(data.V[i], A) * qd[ov + i] + A * qdd[ov + i];
}

/// The wrench F_tip (in tips[tip]) that the tip's link applies: added to that link's entry of
/// per_link (or to base), in the link's frame.
template <class S>
void add_tip_wrench(const Model<S>& model, const Vec6<S>& F_tip, int tip, std::vector<Vec6<S>>& per_link, Vec6<S>& base) {
  const Tip<S>& t = model.tips[static_cast<std::size_t>(tip)];
  (t.body >= 0 ? per_link[static_cast<std::size_t>(t.body)] : base) += t.M.act_transpose(F_tip);
}

/// One RNEA pass with the given gravity; writes data.T, V, Vd, F and returns tau in out.
template <class S>
void rnea_pass(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd, const VecRef<S>& qdd,
               const typename non_deduced<Vec3<S>>::type& gravity, const WrenchArg<S>& F_tip, int tip,
               VectorX<S>& out) {
  const int n = model.joints(), ov = model.v_offset();
  base_motion(model, data, q, qd, qdd, gravity);
  for (int i = 0; i < n; ++i) {
    link_motion(model, data, q, qd, qdd, i);
    const SpatialInertia<S>& G = model.G[i];
    data.F[i] = G * data.Vd[i] - ad_transpose<S>(data.V[i], G * data.V[i]);
  }
  add_tip_wrench(model, F_tip, tip, data.F, data.F_b);
  for (int i = n - 1; i >= 0; --i) {
    out[ov + i] = data.F[i].dot(model.A[i]) + model.armature[i] * qdd[ov + i];
    const int p = model.parent[i];
    (p >= 0 ? data.F[p] : data.F_b) += data.T[i].act_transpose(data.F[i]);
  }
  if (model.floating) out.template head<6>() = data.F_b;
}

/// rnea_pass on the independent coordinates' q, qd, qdd: expanded to joint space, and tau
/// contracted by G^T, for a coupled model.
template <class S>
void rnea_coupled(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd, const VecRef<S>& qdd,
                  const typename non_deduced<Vec3<S>>::type& gravity, const WrenchArg<S>& F_tip, int tip,
                  VectorX<S>& out) {
  if (!model.coupled()) return rnea_pass(model, data, q, qd, qdd, gravity, F_tip, tip, out);
  rnea_pass(model, data, joint_q(model, data, q), joint_v(model, data.qd_j, qd), joint_v(model, data.qdd_j, qdd), gravity,
            F_tip, tip, data.tau_j);
  contract(model, data.tau_j, out);
}
}  // namespace detail

/// tau = M(q) qdd + c(q, qd) + g(q) + J_b(q)^T F_tip, F_tip at tips[tip]. Returns data.tau.
template <class S>
const VectorX<S>& rnea(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                       const VecRef<S>& qdd, const WrenchArg<S>& F_tip = Vec6<S>::Zero(), int tip = 0) {
  detail::check_q("rnea", model, q);
  detail::check_v("rnea", "qd", model, qd);
  detail::check_v("rnea", "qdd", model, qdd);
  detail::check_tip("rnea", model, tip);
  detail::rnea_coupled(model, data, q, qd, qdd, model.gravity, F_tip, tip, data.tau);
  return data.tau;
}

/// h(q, qd) = c(q, qd) + g(q): RNEA with qdd = 0. Returns data.h.
template <class S>
const VectorX<S>& nonlinear_effects(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd) {
  detail::check_q("nonlinear_effects", model, q);
  detail::check_v("nonlinear_effects", "qd", model, qd);
  detail::rnea_coupled(model, data, q, qd, data.zero, model.gravity, Vec6<S>::Zero(), 0, data.h);
  return data.h;
}

/// g(q): RNEA with qd = qdd = 0. Returns data.g.
template <class S> const VectorX<S>& gravity_vector(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  detail::check_q("gravity_vector", model, q);
  detail::rnea_coupled(model, data, q, data.zero, data.zero, model.gravity, Vec6<S>::Zero(), 0, data.g);
  return data.g;
}

/// c(q, qd): RNEA with qdd = 0 and no gravity. Returns data.c.
template <class S>
const VectorX<S>& coriolis_vector(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd) {
  detail::check_q("coriolis_vector", model, q);
  detail::check_v("coriolis_vector", "qd", model, qd);
  detail::rnea_coupled(model, data, q, qd, data.zero, Vec3<S>::Zero(), Vec6<S>::Zero(), 0, data.c);
  return data.c;
}

/// J_b(q)^T F_tip: the joint torques that hold the tip wrench F_tip (in the tip's frame) against
/// the environment. Returns data.rhs.
template <class S>
const VectorX<S>& tip_wrench_torque(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const WrenchArg<S>& F_tip,
                                    int tip = 0) {
  detail::check_q("tip_wrench_torque", model, q);
  detail::check_tip("tip_wrench_torque", model, tip);
  detail::rnea_coupled(model, data, q, data.zero, data.zero, Vec3<S>::Zero(), F_tip, tip, data.rhs);
  return data.rhs;
}

}  // namespace eomgen
