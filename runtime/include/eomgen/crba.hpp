// The mass matrix M(q) by the composite-rigid-body algorithm: one backward pass accumulates the
// composite inertia Ic_i of links i..n in {i}; column i of M is Ic_i A_i carried down the chain.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

/// M(q), symmetric, both triangles filled, armature on the diagonal. Returns data.Mq.
/// Column k's wrench Ic_k A_k is carried from {k} down to {1}; all columns that have reached {i}
/// move to {i-1} together, so the transforms of one step are independent of each other.
template <class S> const MatrixX<S>& crba(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  const int n = model.dof();
  update_transforms(model, data, q);
  for (int i = 0; i < n; ++i) data.Ic[i] = model.G[i];
  for (int i = n - 1; i >= 0; --i) {
    data.Fc.col(i) = data.Ic[i] * model.A[i];
    for (int k = i; k < n; ++k) data.Mq(i, k) = data.Mq(k, i) = model.A[i].dot(data.Fc.col(k));
    data.Mq(i, i) += model.armature[i];
    if (i > 0) {
      for (int k = i; k < n; ++k) data.Fc.col(k) = data.T[i].act_transpose(data.Fc.col(k));
      data.Ic[i - 1] += data.Ic[i].transformed_by(data.T[i]);
    }
  }
  return data.Mq;
}

}  // namespace eomgen
