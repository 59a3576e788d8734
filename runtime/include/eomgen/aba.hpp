// Forward dynamics, three ways: the articulated-body algorithm (O(n)), M^-1 (tau - h) with a
// dense LDLT factorization of the mass matrix, and the same with Featherstone's LTL factorization,
// which follows the tree: M = L^T D L with L_ij nonzero only where j is an ancestor of i, so the
// zeros between branches stay zeros (no fill-in) and a tree costs less than a chain of its size.
#pragma once

#include <Eigen/Cholesky>

#include "eomgen/crba.hpp"
#include "eomgen/rnea.hpp"

namespace eomgen {

/// qdd = M(q)^-1 (tau - h(q, qd) - J_b^T F_tip), with M factored by a dense LDLT. Returns data.qdd.
template <class S>
const VectorX<S>& forward_dynamics(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                                   const VecRef<S>& tau, const WrenchArg<S>& F_tip = Vec6<S>::Zero(), int tip = 0) {
  detail::check_q("forward_dynamics", model, q);
  detail::check_v("forward_dynamics", "qd", model, qd);
  detail::check_v("forward_dynamics", "tau", model, tau);
  detail::check_tip("forward_dynamics", model, tip);
  detail::rnea_coupled(model, data, q, qd, data.zero, model.gravity, F_tip, tip, data.rhs);
  data.rhs = tau - data.rhs;
  data.ldlt.compute(crba(model, data, q));
  data.qdd = data.ldlt.solve(data.rhs);
  return data.qdd;
}

/// qdd from tau by the articulated-body algorithm, in the notes' frames and sign conventions
/// (F_tip in the frame of tips[tip], the wrench the tip applies to the environment). With a
/// floating base, the base's articulated inertia Ia_b is solved for its acceleration first.
/// A coupled model's joints move together, which the articulated-body recursion does not take:
/// there it is forward_dynamics. Returns data.qdd.
template <class S>
const VectorX<S>& aba(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                      const VecRef<S>& tau, const WrenchArg<S>& F_tip = Vec6<S>::Zero(), int tip = 0) {
  detail::check_q("aba", model, q);
  detail::check_v("aba", "qd", model, qd);
  detail::check_v("aba", "tau", model, tau);
  detail::check_tip("aba", model, tip);
  if (model.coupled()) return forward_dynamics(model, data, q, qd, tau, F_tip, tip);
  const int n = model.joints(), oq = model.q_offset(), ov = model.v_offset();
  detail::base_motion(model, data, q, qd, data.zero, model.gravity);
  data.Ia_b = model.G_base.matrix();
  data.pa_b = -ad_transpose<S>(data.V_b, model.G_base * data.V_b);
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    model.motion[i].transform(q[oq + i], data.T[i]);
    const Vec6<S>& A = model.A[i];
    const Vec6<S> V = data.T[i].act(p >= 0 ? data.V[p] : data.V_b) + A * qd[ov + i];
    data.V[i] = V;
    data.c_bias[i] = ad<S>(V, A) * qd[ov + i];
    data.Ia[i] = model.G[i].matrix();
    data.pa[i] = -ad_transpose<S>(V, model.G[i] * V);
  }
  detail::add_tip_wrench(model, F_tip, tip, data.pa, data.pa_b);
  for (int i = n - 1; i >= 0; --i) {
    const Vec6<S>& A = model.A[i];
    const int p = model.parent[i];
    data.U[i].noalias() = data.Ia[i] * A;
    data.D[i] = A.dot(data.U[i]) + model.armature[i];
    data.u[i] = tau[ov + i] - A.dot(data.pa[i]);
    if (p >= 0 || model.floating) {
      const Mat6<S> Ia = data.Ia[i] - data.U[i] * (data.U[i].transpose() / data.D[i]);
      const Vec6<S> pa = data.pa[i] + Ia * data.c_bias[i] + data.U[i] * (data.u[i] / data.D[i]);
      (p >= 0 ? data.Ia[p] : data.Ia_b) += congruence_ad<S>(data.T[i], Ia);
      (p >= 0 ? data.pa[p] : data.pa_b) += data.T[i].act_transpose(pa);
    }
  }
  if (model.floating) {
    // tau_b = Ia_b Vd_b + pa_b, with Vd_b the base's acceleration with gravity in it.
    const Vec6<S> rhs = tau.template head<6>() - data.pa_b;
    const Vec6<S> Vd_b = Eigen::LLT<Mat6<S>>(data.Ia_b).solve(rhs);
    data.qdd.template head<6>() = Vd_b - data.Vd_b;  // data.Vd_b holds gravity's part alone here
    data.Vd_b = Vd_b;
  }
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    const Vec6<S> a = data.T[i].act(p >= 0 ? data.Vd[p] : data.Vd_b) + data.c_bias[i];
    data.qdd[ov + i] = (data.u[i] - data.U[i].dot(a)) / data.D[i];
    data.Vd[i] = a + model.A[i] * data.qdd[ov + i];
  }
  return data.qdd;
}

/// Featherstone's LTL factorization of data.Mq into data.L: D on the diagonal, and below it the
/// unit lower-triangular L's entries (i, j) for j an ancestor of i in model.v_parent (a floating
/// base's six velocities form a chain at the root). Only those entries are read or written.
/// A coupled model's M does not follow the tree: throws std::invalid_argument.
template <class S> void ltl_factor(const Model<S>& model, Data<S>& data) {
  if (model.coupled()) throw std::invalid_argument("ltl_factor: a model with coupled joints has an M that does not follow the tree");
  MatrixX<S>& H = data.L;
  const std::vector<int>& lambda = model.v_parent;
  for (int k = model.nv() - 1; k >= 0; --k) {
    H(k, k) = data.Mq(k, k);
    for (int i = lambda[k]; i >= 0; i = lambda[i]) H(k, i) = data.Mq(k, i);
  }
  for (int k = model.nv() - 1; k >= 0; --k) {
    for (int i = lambda[k]; i >= 0; i = lambda[i]) {
      const S a = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = lambda[j]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

/// x = M^-1 x with the factors of ltl_factor: L^T y = x, then D z = y, then L x = z.
template <class S> void ltl_solve(const Model<S>& model, const Data<S>& data, VectorX<S>& x) {
  detail::check_v("ltl_solve", "x", model, x);
  const MatrixX<S>& H = data.L;
  const std::vector<int>& lambda = model.v_parent;
  const int n = model.nv();
  for (int i = n - 1; i >= 0; --i)
    for (int j = lambda[i]; j >= 0; j = lambda[j]) x[j] -= H(i, j) * x[i];
  for (int i = 0; i < n; ++i) x[i] /= H(i, i);
  for (int i = 0; i < n; ++i)
    for (int j = lambda[i]; j >= 0; j = lambda[j]) x[i] -= H(i, j) * x[j];
}

/// qdd = M(q)^-1 (tau - h(q, qd) - J_b^T F_tip), with M factored by LTL (see ltl_factor); a
/// coupled model's by forward_dynamics. Returns data.qdd.
template <class S>
const VectorX<S>& forward_dynamics_ltl(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                                       const VecRef<S>& tau, const WrenchArg<S>& F_tip = Vec6<S>::Zero(), int tip = 0) {
  detail::check_q("forward_dynamics_ltl", model, q);
  detail::check_v("forward_dynamics_ltl", "qd", model, qd);
  detail::check_v("forward_dynamics_ltl", "tau", model, tau);
  detail::check_tip("forward_dynamics_ltl", model, tip);
  if (model.coupled()) return forward_dynamics(model, data, q, qd, tau, F_tip, tip);
  detail::rnea_pass(model, data, q, qd, data.zero, model.gravity, F_tip, tip, data.rhs);
  data.qdd = tau - data.rhs;
  crba(model, data, q);
  ltl_factor(model, data);
  ltl_solve(model, data, data.qdd);
  return data.qdd;
}

}  // namespace eomgen
