// Forward dynamics, two ways: the articulated-body algorithm (O(n)), and M^-1 (tau - h) with an
// LDLT factorization of the mass matrix.
#pragma once

#include "eomgen/crba.hpp"
#include "eomgen/rnea.hpp"

namespace eomgen {

/// qdd from tau by the articulated-body algorithm, in the notes' frames and sign conventions
/// (F_tip in {n+1}, the wrench the tip applies to the environment). Returns data.qdd.
template <class S>
const VectorX<S>& aba(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                      const VecRef<S>& tau, const WrenchArg<S>& F_tip = Vec6<S>::Zero()) {
  const int n = model.dof();
  Vec6<S> V = Vec6<S>::Zero();
  for (int i = 0; i < n; ++i) {
    model.motion[i].transform(q[i], data.T[i]);
    const Vec6<S>& A = model.A[i];
    V = data.T[i].act(V) + A * qd[i];
    data.V[i] = V;
    data.c_bias[i] = ad<S>(V, A) * qd[i];
    data.Ia[i] = model.G[i].matrix();
    data.pa[i] = -ad_transpose<S>(V, model.G[i] * V);
  }
  if (n > 0) data.pa[n - 1] += model.M_tip.act_transpose(F_tip);
  for (int i = n - 1; i >= 0; --i) {
    const Vec6<S>& A = model.A[i];
    data.U[i].noalias() = data.Ia[i] * A;
    data.D[i] = A.dot(data.U[i]) + model.armature[i];
    data.u[i] = tau[i] - A.dot(data.pa[i]);
    if (i > 0) {
      const Mat6<S> Ia = data.Ia[i] - data.U[i] * (data.U[i].transpose() / data.D[i]);
      const Vec6<S> pa = data.pa[i] + Ia * data.c_bias[i] + data.U[i] * (data.u[i] / data.D[i]);
      data.Ia[i - 1] += congruence_ad<S>(data.T[i], Ia);
      data.pa[i - 1] += data.T[i].act_transpose(pa);
    }
  }
  Vec6<S> Vd;
  Vd << S(0), S(0), S(0), -model.gravity;
  for (int i = 0; i < n; ++i) {
    const Vec6<S> a = data.T[i].act(Vd) + data.c_bias[i];
    data.qdd[i] = (data.u[i] - data.U[i].dot(a)) / data.D[i];
    Vd = a + model.A[i] * data.qdd[i];
    data.Vd[i] = Vd;
  }
  return data.qdd;
}

/// qdd = M(q)^-1 (tau - h(q, qd) - J_b^T F_tip), with M factored by LDLT. Returns data.qdd.
template <class S>
const VectorX<S>& forward_dynamics(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                                   const VecRef<S>& tau, const WrenchArg<S>& F_tip = Vec6<S>::Zero()) {
  detail::rnea_pass(model, data, q, qd, data.zero, model.gravity, F_tip, data.rhs);
  data.rhs = tau - data.rhs;
  data.ldlt.compute(crba(model, data, q));
  data.qdd = data.ldlt.solve(data.rhs);
  return data.qdd;
}

}  // namespace eomgen
