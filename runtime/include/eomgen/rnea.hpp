// Recursive Newton-Euler inverse dynamics, exactly as the notes state it:
//   T_{i,i-1} = exp(-[A_i] theta_i) M_{i,i-1}
//   V_i    = [Ad_{T_{i,i-1}}] V_{i-1} + A_i thetad_i
//   Vd_i   = [Ad_{T_{i,i-1}}] Vd_{i-1} + [ad_{V_i}] A_i thetad_i + A_i thetadd_i,  Vd_0 = (0, -g)
//   F_i    = [Ad_{T_{i+1,i}}]^T F_{i+1} + G_i Vd_i - [ad_{V_i}]^T G_i V_i,    F_{n+1} = F_tip
//   tau_i  = F_i^T A_i
// F_tip is the wrench the end-effector applies to the environment, in {n+1}.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

namespace detail {
/// One RNEA pass with the given gravity; writes data.T, V, Vd, F and returns tau in out.
template <class S>
void rnea_pass(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd, const VecRef<S>& qdd,
               const typename non_deduced<Vec3<S>>::type& gravity, const WrenchArg<S>& F_tip,
               VectorX<S>& out) {
  const int n = model.dof();
  Vec6<S> V_prev = Vec6<S>::Zero();
  Vec6<S> Vd_prev;
  Vd_prev << S(0), S(0), S(0), -gravity;
  for (int i = 0; i < n; ++i) {
    model.motion[i].transform(q[i], data.T[i]);
    const Vec6<S>& A = model.A[i];
    data.V[i] = data.T[i].act(V_prev) + A * qd[i];
    data.Vd[i] = data.T[i].act(Vd_prev) + ad<S>(data.V[i], A) * qd[i] + A * qdd[i];
    V_prev = data.V[i];
    Vd_prev = data.Vd[i];
  }
  Vec6<S> F_next = model.M_tip.act_transpose(F_tip);
  for (int i = n - 1; i >= 0; --i) {
    const SpatialInertia<S>& G = model.G[i];
    data.F[i] = F_next + G * data.Vd[i] - ad_transpose<S>(data.V[i], G * data.V[i]);
    out[i] = data.F[i].dot(model.A[i]) + model.armature[i] * qdd[i];
    if (i > 0) F_next = data.T[i].act_transpose(data.F[i]);
  }
}
}  // namespace detail

/// tau = M(q) qdd + c(q, qd) + g(q) + J_b(q)^T F_tip. Returns data.tau.
template <class S>
const VectorX<S>& rnea(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                       const VecRef<S>& qdd, const WrenchArg<S>& F_tip = Vec6<S>::Zero()) {
  detail::rnea_pass(model, data, q, qd, qdd, model.gravity, F_tip, data.tau);
  return data.tau;
}

/// h(q, qd) = c(q, qd) + g(q): RNEA with qdd = 0. Returns data.h.
template <class S>
const VectorX<S>& nonlinear_effects(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd) {
  detail::rnea_pass(model, data, q, qd, data.zero, model.gravity, Vec6<S>::Zero(), data.h);
  return data.h;
}

/// g(q): RNEA with qd = qdd = 0. Returns data.g.
template <class S> const VectorX<S>& gravity_vector(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  detail::rnea_pass(model, data, q, data.zero, data.zero, model.gravity, Vec6<S>::Zero(), data.g);
  return data.g;
}

/// c(q, qd): RNEA with qdd = 0 and no gravity. Returns data.c.
template <class S>
const VectorX<S>& coriolis_vector(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd) {
  detail::rnea_pass(model, data, q, qd, data.zero, Vec3<S>::Zero(), Vec6<S>::Zero(), data.c);
  return data.c;
}

/// J_b(q)^T F_tip: the joint torques that hold the tip wrench F_tip (in {n+1}) against the
/// environment. Returns data.rhs.
template <class S>
const VectorX<S>& tip_wrench_torque(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const WrenchArg<S>& F_tip) {
  detail::rnea_pass(model, data, q, data.zero, data.zero, Vec3<S>::Zero(), F_tip, data.rhs);
  return data.rhs;
}

}  // namespace eomgen
