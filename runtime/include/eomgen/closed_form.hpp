// The dynamic equations in the closed (matrix) form of the notes, a second reference implemented
// independently of the recursive algorithms:
//   V   = L (A qd + V_base)
//   Vd  = L (A qdd - [ad_{A qd}] (W V + V_base) + Vd_base)
//   F   = L^T (G Vd - [ad_V]^T G V + Ftip_bar)
//   tau = A^T F,    M = A^T L^T G L A
// with W(q) the 6n x 6n matrix of [Ad_{T_{i,lambda(i)}}] at block (i, lambda(i)), L = (I - W)^-1
// (block (i, j) = [Ad_{T_ij}] for j = i or an ancestor of i, zero otherwise), and the stacked,
// block-diagonal A and G. V_base and Vd_base carry the base's motion into the root joints' rows.
// For fixed bases (chains and trees); a floating base is left to the recursive algorithms.
#pragma once

#include "eomgen/model.hpp"

namespace eomgen {

template <class S> struct ClosedForm {
  int n = 0;
  MatrixX<S> W, L, A, G, ad_Aqd, ad_V, LA, GLA;
  VectorX<S> V, Vd, F, V_base, Vd_base, Ftip_bar, x, y, tau;
  MatrixX<S> M;

  explicit ClosedForm(const Model<S>& model) : n(model.dof()) {
    assert(!model.floating);
    if (model.coupled()) throw std::invalid_argument("ClosedForm: a model with coupled joints is left to the recursive algorithms");
    const Eigen::Index N = 6 * n;
    W = L = G = ad_Aqd = ad_V = MatrixX<S>::Zero(N, N);
    A = LA = GLA = MatrixX<S>::Zero(N, n);
    V = Vd = F = V_base = Vd_base = Ftip_bar = x = y = VectorX<S>::Zero(N);
    tau = VectorX<S>::Zero(n);
    M = MatrixX<S>::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      A.template block<6, 1>(6 * i, i) = model.A[i];
      G.template block<6, 6>(6 * i, 6 * i) = model.G[i].matrix();
    }
  }

  /// W(q) and L(q).
  void update(const Model<S>& model, const VecRef<S>& q, std::vector<Transform<S>>& T) {
    for (int i = 0; i < n; ++i) model.motion[i].transform(q[i], T[i]);
    W.setZero();
    L.setIdentity();
    for (int i = 1; i < n; ++i) {
      const int p = model.parent[i];
      if (p < 0) continue;
      const Mat6<S> Ad = T[i].adjoint();
      W.template block<6, 6>(6 * i, 6 * p) = Ad;
      for (int j = 0; j <= p; ++j)
        L.template block<6, 6>(6 * i, 6 * j).noalias() = Ad * L.template block<6, 6>(6 * p, 6 * j);
    }
  }

  /// tau by the matrix equations above.
  const VectorX<S>& inverse_dynamics(const Model<S>& model, const VecRef<S>& q, const VecRef<S>& qd,
                                     const VecRef<S>& qdd, std::vector<Transform<S>>& T,
                                     const WrenchArg<S>& F_tip = Vec6<S>::Zero(), int tip = 0) {
    update(model, q, T);
    const Vec6<S> V0 = Vec6<S>::Zero();
    Vec6<S> Vd0;
    Vd0 << S(0), S(0), S(0), -model.gravity;
    V_base.setZero();
    Vd_base.setZero();
    Ftip_bar.setZero();
    if (n == 0) return tau;
    for (int i = 0; i < n; ++i) {
      if (model.parent[i] >= 0) continue;
      V_base.template segment<6>(6 * i) = T[i].act(V0);
      Vd_base.template segment<6>(6 * i) = T[i].act(Vd0);
    }
    const Tip<S>& t = model.tips[static_cast<std::size_t>(tip)];
    if (t.body >= 0) Ftip_bar.template segment<6>(6 * t.body) = t.M.act_transpose(F_tip);
    ad_Aqd.setZero();
    for (int i = 0; i < n; ++i) ad_Aqd.template block<6, 6>(6 * i, 6 * i) = ad_matrix<S>(Vec6<S>(model.A[i] * qd[i]));
    x.noalias() = A * qd;
    x += V_base;
    V.noalias() = L * x;
    y.noalias() = W * V;
    y += V_base;
    x.noalias() = A * qdd;
    x.noalias() -= ad_Aqd * y;
    x += Vd_base;
    Vd.noalias() = L * x;
    ad_V.setZero();
    for (int i = 0; i < n; ++i) ad_V.template block<6, 6>(6 * i, 6 * i) = ad_matrix<S>(Vec6<S>(V.template segment<6>(6 * i)));
    y.noalias() = G * V;
    x.noalias() = G * Vd;
    x.noalias() -= ad_V.transpose() * y;
    x += Ftip_bar;
    F.noalias() = L.transpose() * x;
    tau.noalias() = A.transpose() * F;
    tau += model.armature.cwiseProduct(qdd);
    return tau;
  }

  /// M(q) = A^T L^T G L A (+ armature).
  const MatrixX<S>& mass_matrix(const Model<S>& model, const VecRef<S>& q, std::vector<Transform<S>>& T) {
    update(model, q, T);
    LA.noalias() = L * A;
    GLA.noalias() = G * LA;  // apart: a product of three would be evaluated into a temporary
    M.noalias() = LA.transpose() * GLA;
    M.diagonal() += model.armature;
    return M;
  }
};

}  // namespace eomgen
