// The mass matrix M(q) by the composite-rigid-body algorithm: one backward pass accumulates the
// composite inertia Ic_i of links i..n in {i}; column i of M is Ic_i A_i carried down the chain.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

/// M(q), symmetric, both triangles filled, armature on the diagonal. Returns data.Mq.
template <class S> const MatrixX<S>& crba(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  const int n = model.dof();
  update_transforms(model, data, q);
  for (int i = 0; i < n; ++i) data.Ic[i] = model.G[i];
  for (int i = n - 1; i >= 0; --i) {
    Vec6<S> F = data.Ic[i] * model.A[i];
    data.Mq(i, i) = model.A[i].dot(F) + model.armature[i];
    for (int j = i; j > 0; --j) {
      F = data.T[j].act_transpose(F);
      data.Mq(i, j - 1) = data.Mq(j - 1, i) = model.A[j - 1].dot(F);
    }
    if (i > 0) data.Ic[i - 1] += data.Ic[i].transformed_by(data.T[i]);
  }
  return data.Mq;
}

}  // namespace eomgen
