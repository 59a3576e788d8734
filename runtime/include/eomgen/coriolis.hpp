// The Coriolis matrix C(q, qd) with c = C qd and Mdot - 2C skew-symmetric.
//
// With the body Jacobian J_i of link i (V_i = J_i qd), M = sum_i J_i^T G_i J_i, and
//   C = sum_i J_i^T (G_i Jd_i + B(V_i) J_i),
//   B(V) = 1/2 (-[ad_V]^T G + G [ad_V] + [(G V) bar]),   [(n, f) bar] = [[-[n], -[f]], [-[f], 0]],
// B(V) is skew and B(V) V = -[ad_V]^T G V, which makes c = C qd the RNEA's velocity term and
// Mdot - 2C = sum_i (Jd_i^T G_i J_i - J_i^T G_i Jd_i) - 2 sum_i J_i^T B J_i skew.
// The Jacobians follow the chain: J_i = Ad J_{i-1} + A_i e_i^T, Jd_i = Ad Jd_{i-1} - [ad_{A_i qd_i}] Ad J_{i-1}.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

/// C(q, qd). Returns data.C.
template <class S>
const MatrixX<S>& coriolis_matrix(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd) {
  const int n = model.dof();
  update_transforms(model, data, q);
  data.C.setZero();
  Vec6<S> V = Vec6<S>::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec6<S>& A = model.A[i];
    const Vec6<S> Aqd = A * qd[i];
    const SpatialInertia<S>& G = model.G[i];
    Matrix6X<S>& J = data.J[i];
    Matrix6X<S>& Jd = data.Jd[i];
    for (int k = 0; k < i; ++k) {
      const Vec6<S> x = data.T[i].act(data.J[i - 1].col(k));
      J.col(k) = x;
      Jd.col(k) = data.T[i].act(data.Jd[i - 1].col(k)) - ad<S>(Aqd, x);
    }
    J.col(i) = A;
    Jd.col(i).setZero();
    V = data.T[i].act(V) + Aqd;
    data.V[i] = V;
    const Vec6<S> GV = G * V;
    for (int k = 0; k <= i; ++k) {
      const Vec6<S> x = J.col(k);
      // Y = G Jd e_k + B(V) x, with [(G V) bar] x = -[ad_x]^T G V.
      const Vec6<S> y = G * Vec6<S>(Jd.col(k)) +
                        S(0.5) * (-ad_transpose<S>(V, G * x) + G * ad<S>(V, x) - ad_transpose<S>(x, GV));
      for (int r = 0; r <= i; ++r) data.C(r, k) += J.col(r).dot(y);
    }
  }
  return data.C;
}

}  // namespace eomgen
