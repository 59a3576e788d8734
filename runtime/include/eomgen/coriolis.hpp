// The Coriolis matrix C(q, qd) with c = C qd and Mdot - 2C skew-symmetric.
//
// With the body Jacobian J_i of link i (V_i = J_i qd), M = sum_i J_i^T G_i J_i, and
//   C = sum_i J_i^T (G_i Jd_i + B(V_i) J_i),
//   B(V) = 1/2 (-[ad_V]^T G + G [ad_V] + [(G V) bar]),   [(n, f) bar] = [[-[n], -[f]], [-[f], 0]],
// B(V) is skew and B(V) V = -[ad_V]^T G V, which makes c = C qd the RNEA's velocity term and
// Mdot - 2C = sum_i (Jd_i^T G_i J_i - J_i^T G_i Jd_i) - 2 sum_i J_i^T B J_i skew.
// The Jacobians follow the tree: J_i = Ad J_p + A_i e_i^T, Jd_i = Ad Jd_p - [ad_{A_i qd_i}] Ad J_p
// (p = lambda(i)); only the columns of i's ancestors are nonzero, and only those are visited. A
// floating base is one more body with J_b = [I6 0] and Jd_b = 0.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

namespace detail {
/// C += J^T (G Jd + B(V) J) for one body, over the velocity entries k, k = v_parent[k], ... from
/// `last` to the root: the only columns of J and Jd that are not zero.
template <class S>
void add_body_coriolis(const Model<S>& model, const SpatialInertia<S>& G, const Vec6<S>& V,
                       const Matrix6X<S>& J, const Matrix6X<S>& Jd, int last, MatrixX<S>& C) {
  const Vec6<S> GV = G * V;
  for (int k = last; k >= 0; k = model.v_parent[k]) {
    const Vec6<S> x = J.col(k);
    // Y = G Jd e_k + B(V) x, with [(G V) bar] x = -[ad_x]^T G V.
    const Vec6<S> y = G * Vec6<S>(Jd.col(k)) +
                      S(0.5) * (-ad_transpose<S>(V, G * x) + G * ad<S>(V, x) - ad_transpose<S>(x, GV));
    for (int r = last; r >= 0; r = model.v_parent[r]) C(r, k) += J.col(r).dot(y);
  }
}
}  // namespace detail

/// C(q, qd); a coupled model's G^T C_joints G. Returns data.C.
template <class S>
const MatrixX<S>& coriolis_matrix(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd_in) {
  detail::check_q("coriolis_matrix", model, q);
  detail::check_v("coriolis_matrix", "qd", model, qd_in);
  const int n = model.joints(), ov = model.v_offset();
  update_transforms(model, data, q);
  const VecRef<S> qd = detail::joint_v(model, data.qd_j, qd_in);
  MatrixX<S>& C = model.coupled() ? data.C_j : data.C;
  C.setZero();
  data.V_b.setZero();
  if (model.floating) {
    data.V_b = qd.template head<6>();
    detail::add_body_coriolis(model, model.G_base, data.V_b, data.J_b, data.Jd_b, ov - 1, C);
  }
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    const Vec6<S>& A = model.A[i];
    const Vec6<S> Aqd = A * qd[ov + i];
    const Matrix6X<S>& J_p = p >= 0 ? data.J[p] : data.J_b;
    const Matrix6X<S>& Jd_p = p >= 0 ? data.Jd[p] : data.Jd_b;
    Matrix6X<S>& J = data.J[i];
    Matrix6X<S>& Jd = data.Jd[i];
    for (int k = model.v_parent[ov + i]; k >= 0; k = model.v_parent[k]) {
      const Vec6<S> x = data.T[i].act(J_p.col(k));
      J.col(k) = x;
      Jd.col(k) = data.T[i].act(Jd_p.col(k)) - ad<S>(Aqd, x);
    }
    J.col(ov + i) = A;
    Jd.col(ov + i).setZero();
    data.V[i] = data.T[i].act(p >= 0 ? data.V[p] : data.V_b) + Aqd;
    detail::add_body_coriolis(model, model.G[i], data.V[i], J, Jd, ov + i, C);
  }
  if (model.coupled()) detail::contract_both(model, data.C_j, data.C);
  return data.C;
}

}  // namespace eomgen
