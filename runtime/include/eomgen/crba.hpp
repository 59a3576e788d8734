// The mass matrix M(q) by the composite-rigid-body algorithm: one backward pass accumulates the
// composite inertia Ic_i of joint i's subtree in {i}; column i of M is Ic_i A_i carried down the
// tree towards the base. With a floating base, the base's 6x6 block is Ic_b, the composite inertia
// of the whole robot in {b}, and its rows against joint k are Ic_k A_k carried to {b}.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

/// M(q), symmetric, both triangles filled, armature on the diagonal. Returns data.Mq.
/// Column k's wrench Ic_k A_k is carried from {k} towards the base; all columns of joint i's
/// subtree (joints i .. subtree_end[i] - 1, contiguous in depth-first order) have reached {i}
/// when joint i is done, and move to its parent together, so the transforms of one step are
/// independent of each other. Entries between joints on different branches are never written.
/// A coupled model's M is G^T M_joints G, the joints' M by the same passes.
template <class S> const MatrixX<S>& crba(const Model<S>& model, Data<S>& data, const VecRef<S>& q) {
  detail::check_q("crba", model, q);
  const int n = model.joints(), o = model.v_offset();
  update_transforms(model, data, q);
  MatrixX<S>& Mq = model.coupled() ? data.M_j : data.Mq;
  for (int i = 0; i < n; ++i) data.Ic[i] = model.G[i];
  data.Ic_b = model.G_base;
  for (int i = n - 1; i >= 0; --i) {
    const int end = model.subtree_end[i], p = model.parent[i];
    data.Fc.col(o + i) = data.Ic[i] * model.A[i];
    for (int k = i; k < end; ++k) Mq(o + i, o + k) = Mq(o + k, o + i) = model.A[i].dot(data.Fc.col(o + k));
    Mq(o + i, o + i) += model.armature[i];
    if (p >= 0 || model.floating) {
      for (int k = i; k < end; ++k) data.Fc.col(o + k) = data.T[i].act_transpose(data.Fc.col(o + k));
      (p >= 0 ? data.Ic[p] : data.Ic_b) += data.Ic[i].transformed_by(data.T[i]);
    }
  }
  if (model.floating) {
    Mq.template topLeftCorner<6, 6>() = data.Ic_b.matrix();
    Mq.topRightCorner(6, n) = data.Fc.rightCols(n);
    Mq.bottomLeftCorner(n, 6) = data.Fc.rightCols(n).transpose();
  }
  if (model.coupled()) detail::contract_both(model, data.M_j, data.Mq);
  return data.Mq;
}

}  // namespace eomgen
