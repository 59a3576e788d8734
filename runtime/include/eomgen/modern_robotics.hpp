// The Modern Robotics library's dynamics API (Lynch and Park), with its names, argument orders and
// dynamic-size Eigen types, as a thin layer over eomgen's runtime:
//   Mlist = {M_01, M_12, ..., M_n,n+1} (n+1 poses), Glist = {G_1, ..., G_n} (6x6 spatial inertias
//   in the link frames), Slist = the space screw axes as the columns of a 6 x n matrix.
// These functions build a runtime Model on every call, so they allocate; a controller uses the
// runtime's Model/Data API (or a generated header) instead.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "eomgen/runtime.hpp"

namespace eomgen::mr {

namespace detail {
inline Model<double> model(const std::vector<Eigen::MatrixXd>& Mlist, const std::vector<Eigen::MatrixXd>& Glist,
                           const Eigen::MatrixXd& Slist, const Eigen::Vector3d& g) {
  std::vector<Mat4<double>> M(Mlist.begin(), Mlist.end());
  std::vector<Mat6<double>> G(Glist.begin(), Glist.end());
  return make_model_from_mr<double>(M, G, Slist, g);
}
inline Eigen::Vector3d gravity_of(const Eigen::VectorXd& g) { return g.head<3>(); }
inline Vec6<double> wrench_of(const Eigen::VectorXd& F) { return F.head<6>(); }
}  // namespace detail

/// [ad_V], 6x6.
inline Eigen::MatrixXd ad(const Eigen::VectorXd& V) { return ad_matrix<double>(V.head<6>()); }

/// [Ad_T], 6x6, for a 4x4 transform T.
inline Eigen::MatrixXd Adjoint(const Eigen::MatrixXd& T) { return Transform<double>::from_matrix(T).adjoint(); }

/// exp of an se(3) matrix [[ [w] theta, v theta ], [0, 0]].
inline Eigen::MatrixXd MatrixExp6(const Eigen::MatrixXd& se3mat) {
  Vec6<double> S;
  S << unskew<double>(se3mat.topLeftCorner<3, 3>()), se3mat.topRightCorner<3, 1>();
  return exp_se3<double>(S, 1.0).matrix();
}

/// T = M e^{[B_1] theta_1} ... e^{[B_n] theta_n}, body screw axes as columns of Blist.
inline Eigen::MatrixXd FKinBody(const Eigen::MatrixXd& M, const Eigen::MatrixXd& Blist, const Eigen::VectorXd& thetalist) {
  Transform<double> T = Transform<double>::from_matrix(M);
  for (Eigen::Index i = 0; i < thetalist.size(); ++i) T = T * exp_se3<double>(Blist.col(i), thetalist[i]);
  return T.matrix();
}

/// T = e^{[S_1] theta_1} ... e^{[S_n] theta_n} M, space screw axes as columns of Slist.
inline Eigen::MatrixXd FKinSpace(const Eigen::MatrixXd& M, const Eigen::MatrixXd& Slist, const Eigen::VectorXd& thetalist) {
  Transform<double> T = Transform<double>::from_matrix(M);
  for (Eigen::Index i = thetalist.size() - 1; i >= 0; --i) T = exp_se3<double>(Slist.col(i), thetalist[i]) * T;
  return T.matrix();
}

/// Column i: [Ad_{e^{-[B_n] theta_n} ... e^{-[B_{i+1}] theta_{i+1}}}] B_i.
inline Eigen::MatrixXd JacobianBody(const Eigen::MatrixXd& Blist, const Eigen::VectorXd& thetalist) {
  Eigen::MatrixXd Jb = Blist;
  Transform<double> T;
  for (Eigen::Index i = thetalist.size() - 2; i >= 0; --i) {
    T = T * exp_se3<double>(Blist.col(i + 1), -thetalist[i + 1]);
    Jb.col(i) = T.act(Blist.col(i));
  }
  return Jb;
}

/// Column i: [Ad_{e^{[S_1] theta_1} ... e^{[S_{i-1}] theta_{i-1}}}] S_i.
inline Eigen::MatrixXd JacobianSpace(const Eigen::MatrixXd& Slist, const Eigen::VectorXd& thetalist) {
  Eigen::MatrixXd Js = Slist;
  Transform<double> T;
  for (Eigen::Index i = 1; i < thetalist.size(); ++i) {
    T = T * exp_se3<double>(Slist.col(i - 1), thetalist[i - 1]);
    Js.col(i) = T.act(Slist.col(i));
  }
  return Js;
}

inline Eigen::VectorXd InverseDynamics(const Eigen::VectorXd& thetalist, const Eigen::VectorXd& dthetalist,
                                       const Eigen::VectorXd& ddthetalist, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& Ftip, const std::vector<Eigen::MatrixXd>& Mlist,
                                       const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, detail::gravity_of(g));
  Data<double> data(model);
  return rnea(model, data, thetalist, dthetalist, ddthetalist, detail::wrench_of(Ftip));
}

inline Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& thetalist, const std::vector<Eigen::MatrixXd>& Mlist,
                                  const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, Eigen::Vector3d::Zero());
  Data<double> data(model);
  return crba(model, data, thetalist);
}

inline Eigen::VectorXd VelQuadraticForces(const Eigen::VectorXd& thetalist, const Eigen::VectorXd& dthetalist,
                                          const std::vector<Eigen::MatrixXd>& Mlist,
                                          const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, Eigen::Vector3d::Zero());
  Data<double> data(model);
  return coriolis_vector(model, data, thetalist, dthetalist);
}

inline Eigen::VectorXd GravityForces(const Eigen::VectorXd& thetalist, const Eigen::VectorXd& g,
                                     const std::vector<Eigen::MatrixXd>& Mlist,
                                     const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, detail::gravity_of(g));
  Data<double> data(model);
  return gravity_vector(model, data, thetalist);
}

inline Eigen::VectorXd EndEffectorForces(const Eigen::VectorXd& thetalist, const Eigen::VectorXd& Ftip,
                                         const std::vector<Eigen::MatrixXd>& Mlist,
                                         const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, Eigen::Vector3d::Zero());
  Data<double> data(model);
  return tip_wrench_torque(model, data, thetalist, detail::wrench_of(Ftip));
}

inline Eigen::VectorXd ForwardDynamics(const Eigen::VectorXd& thetalist, const Eigen::VectorXd& dthetalist,
                                       const Eigen::VectorXd& taulist, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& Ftip, const std::vector<Eigen::MatrixXd>& Mlist,
                                       const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, detail::gravity_of(g));
  Data<double> data(model);
  return forward_dynamics(model, data, thetalist, dthetalist, taulist, detail::wrench_of(Ftip));
}

/// One first-order Euler step, in place: theta += dt thetad; thetad += dt thetadd.
inline void EulerStep(Eigen::VectorXd& thetalist, Eigen::VectorXd& dthetalist, const Eigen::VectorXd& ddthetalist,
                      double dt) {
  thetalist += dt * dthetalist;
  dthetalist += dt * ddthetalist;
}

/// Rows are time steps; returns the N x n matrix of joint torques.
inline Eigen::MatrixXd InverseDynamicsTrajectory(const Eigen::MatrixXd& thetamat, const Eigen::MatrixXd& dthetamat,
                                                 const Eigen::MatrixXd& ddthetamat, const Eigen::VectorXd& g,
                                                 const Eigen::MatrixXd& Ftipmat,
                                                 const std::vector<Eigen::MatrixXd>& Mlist,
                                                 const std::vector<Eigen::MatrixXd>& Glist,
                                                 const Eigen::MatrixXd& Slist) {
  const auto model = detail::model(Mlist, Glist, Slist, detail::gravity_of(g));
  Data<double> data(model);
  Eigen::MatrixXd taumat(thetamat.rows(), thetamat.cols());
  for (Eigen::Index k = 0; k < thetamat.rows(); ++k) {
    const Eigen::VectorXd q = thetamat.row(k).transpose(), qd = dthetamat.row(k).transpose(),
                          qdd = ddthetamat.row(k).transpose();
    const Vec6<double> F = Ftipmat.row(k).transpose();
    taumat.row(k) = rnea(model, data, q, qd, qdd, F).transpose();
  }
  return taumat;
}

/// Simulates N-1 intervals of dt, each with intRes Euler steps under torque row i and tip wrench
/// row i; returns {thetamat, dthetamat}, N x n, row 0 the initial state.
inline std::vector<Eigen::MatrixXd> ForwardDynamicsTrajectory(
    const Eigen::VectorXd& thetalist, const Eigen::VectorXd& dthetalist, const Eigen::MatrixXd& taumat,
    const Eigen::VectorXd& g, const Eigen::MatrixXd& Ftipmat, const std::vector<Eigen::MatrixXd>& Mlist,
    const std::vector<Eigen::MatrixXd>& Glist, const Eigen::MatrixXd& Slist, double dt, int intRes) {
  const auto model = detail::model(Mlist, Glist, Slist, detail::gravity_of(g));
  Data<double> data(model);
  const Eigen::Index N = taumat.rows();
  Eigen::MatrixXd thetamat(N, thetalist.size()), dthetamat(N, thetalist.size());
  Eigen::VectorXd q = thetalist, qd = dthetalist;
  thetamat.row(0) = q.transpose();
  dthetamat.row(0) = qd.transpose();
  for (Eigen::Index k = 0; k + 1 < N; ++k) {
    const Eigen::VectorXd tau = taumat.row(k).transpose();
    const Vec6<double> F = Ftipmat.row(k).transpose();
    for (int j = 0; j < intRes; ++j) {
      const Eigen::VectorXd qdd = forward_dynamics(model, data, q, qd, tau, F);
      EulerStep(q, qd, qdd, dt / intRes);
    }
    thetamat.row(k + 1) = q.transpose();
    dthetamat.row(k + 1) = qd.transpose();
  }
  return {thetamat, dthetamat};
}

}  // namespace eomgen::mr
