// The Modern Robotics facade against the examples documented in the textbook library's own
// docstrings (core.py of the Python package) and, for the trajectories, the C++ port's tests.
#include <doctest/doctest.h>

#include <cmath>

#include "eomgen/modern_robotics.hpp"
#include "support/checks.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace mr = eomgen::mr;

namespace {
VectorXd vec(std::initializer_list<double> x) {
  VectorXd v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double e : x) v[i++] = e;
  return v;
}
MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> x) {
  MatrixXd m(rows, cols);
  Eigen::Index i = 0;
  for (double e : x) m(i / cols, i % cols) = e, ++i;
  return m;
}
MatrixXd diag6(double a, double b, double c, double m) { return vec({a, b, c, m, m, m}).asDiagonal(); }

/// The three-link arm (the first three joints of a UR5) that every dynamics docstring uses.
struct Arm {
  std::vector<MatrixXd> Mlist{mat(4, 4, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.089159, 0, 0, 0, 1}),
                              mat(4, 4, {0, 0, 1, 0.28, 0, 1, 0, 0.13585, -1, 0, 0, 0, 0, 0, 0, 1}),
                              mat(4, 4, {1, 0, 0, 0, 0, 1, 0, -0.1197, 0, 0, 1, 0.395, 0, 0, 0, 1}),
                              mat(4, 4, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.14225, 0, 0, 0, 1})};
  std::vector<MatrixXd> Glist{diag6(0.010267, 0.010267, 0.00666, 3.7), diag6(0.22689, 0.22689, 0.0151074, 8.393),
                              diag6(0.0494433, 0.0494433, 0.004095, 2.275)};
  MatrixXd Slist = mat(3, 6, {1, 0, 1, 0, 1, 0, 0, 1, 0, -0.089, 0, 0, 0, 1, 0, -0.089, 0, 0.425}).transpose();
  VectorXd theta = vec({0.1, 0.1, 0.1}), dtheta = vec({0.1, 0.2, 0.3}), ddtheta = vec({2, 1.5, 1});
  VectorXd g = vec({0, 0, -9.8}), Ftip = vec({1, 1, 1, 1, 1, 1});
};
}  // namespace

TEST_CASE("ad and Adjoint") {
  CHECK_CLOSE(mr::ad(vec({1, 2, 3, 4, 5, 6})),
              mat(6, 6, {0, -3, 2, 0, 0, 0, 3, 0, -1, 0, 0, 0, -2, 1, 0, 0, 0, 0,  //
                         0, -6, 5, 0, -3, 2, 6, 0, -4, 3, 0, -1, -5, 4, 0, -2, 1, 0}),
              1e-15);
  CHECK_CLOSE(mr::Adjoint(mat(4, 4, {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 3, 0, 0, 0, 1})),
              mat(6, 6, {1, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0,  //
                         0, 0, 3, 1, 0, 0, 3, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0}),
              1e-15);
}

TEST_CASE("MatrixExp6") {
  // The docstring's input is pi/2 truncated to 1.57079632, so its "exact" output holds to ~1e-8.
  CHECK_CLOSE(mr::MatrixExp6(mat(4, 4, {0, 0, 0, 0, 0, 0, -1.57079632, 2.35619449, 0, 1.57079632, 0, 2.35619449, 0, 0, 0, 0})),
              mat(4, 4, {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 3, 0, 0, 0, 1}), 1e-7);
}

TEST_CASE("FKinBody and FKinSpace") {
  const MatrixXd M = mat(4, 4, {-1, 0, 0, 0, 0, 1, 0, 6, 0, 0, -1, 2, 0, 0, 0, 1});
  const VectorXd theta = vec({M_PI / 2, 3, M_PI});
  const MatrixXd expected = mat(4, 4, {0, 1, 0, -5, 1, 0, 0, 4, 0, 0, -1, 1.68584073, 0, 0, 0, 1});
  const MatrixXd Blist = mat(3, 6, {0, 0, -1, 2, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0.1}).transpose();
  const MatrixXd Slist = mat(3, 6, {0, 0, 1, 4, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1, -6, 0, -0.1}).transpose();
  CHECK_CLOSE(mr::FKinBody(M, Blist, theta), expected, 1e-8);
  CHECK_CLOSE(mr::FKinSpace(M, Slist, theta), expected, 1e-8);
}

TEST_CASE("JacobianBody and JacobianSpace") {
  const MatrixXd list = mat(4, 6, {0, 0, 1, 0, 0.2, 0.2, 1, 0, 0, 2, 0, 3, 0, 1, 0, 0, 2, 1, 1, 0, 0, 0.2, 0.3, 0.4}).transpose();
  const VectorXd theta = vec({0.2, 1.1, 0.1, 1.2});
  CHECK_CLOSE(mr::JacobianBody(list, theta),
              mat(6, 4, {-0.04528405, 0.99500417, 0, 1, 0.74359313, 0.09304865, 0.36235775, 0,
                         -0.66709716, 0.03617541, -0.93203909, 0, 2.32586047, 1.66809, 0.56410831, 0.2,
                         -1.44321167, 2.94561275, 1.43306521, 0.3, -2.06639565, 1.82881722, -1.58868628, 0.4}),
              1e-8);
  CHECK_CLOSE(mr::JacobianSpace(list, theta),
              mat(6, 4, {0, 0.98006658, -0.09011564, 0.95749426, 0, 0.19866933, 0.4445544, 0.28487557,
                         1, 0, 0.89120736, -0.04528405, 0, 1.95218638, -2.21635216, -0.51161537,
                         0.2, 0.43654132, -2.43712573, 2.77535713, 0.2, 2.96026613, 3.23573065, 2.22512443}),
              1e-8);
}

TEST_CASE("InverseDynamics, MassMatrix, VelQuadraticForces, GravityForces, EndEffectorForces, ForwardDynamics") {
  const Arm a;
  CHECK_CLOSE(mr::InverseDynamics(a.theta, a.dtheta, a.ddtheta, a.g, a.Ftip, a.Mlist, a.Glist, a.Slist),
              vec({74.69616155, -33.06766016, -3.23057314}), 1e-9);
  CHECK_CLOSE(mr::MassMatrix(a.theta, a.Mlist, a.Glist, a.Slist),
              mat(3, 3, {2.25433380e+01, -3.07146754e-01, -7.18426391e-03, -3.07146754e-01, 1.96850717e+00,
                         4.32157368e-01, -7.18426391e-03, 4.32157368e-01, 1.91630858e-01}),
              1e-8);
  CHECK_CLOSE(mr::VelQuadraticForces(a.theta, a.dtheta, a.Mlist, a.Glist, a.Slist),
              vec({0.26453118, -0.05505157, -0.00689132}), 1e-8);
  CHECK_CLOSE(mr::GravityForces(a.theta, a.g, a.Mlist, a.Glist, a.Slist), vec({28.40331262, -37.64094817, -5.4415892}),
              1e-9);
  CHECK_CLOSE(mr::EndEffectorForces(a.theta, a.Ftip, a.Mlist, a.Glist, a.Slist), vec({1.40954608, 1.85771497, 1.392409}),
              1e-8);
  CHECK_CLOSE(mr::ForwardDynamics(a.theta, a.dtheta, vec({0.5, 0.6, 0.7}), a.g, a.Ftip, a.Mlist, a.Glist, a.Slist),
              vec({-0.97392907, 25.58466784, -32.91499212}), 1e-9);
}

TEST_CASE("EulerStep updates in place") {
  VectorXd q = vec({0.1, 0.1, 0.1}), qd = vec({0.1, 0.2, 0.3});
  mr::EulerStep(q, qd, vec({2, 1.5, 1}), 0.1);
  CHECK_CLOSE(q, vec({0.11, 0.12, 0.13}), 1e-15);
  CHECK_CLOSE(qd, vec({0.3, 0.35, 0.4}), 1e-15);
}

TEST_CASE("InverseDynamicsTrajectory on the docstring's quintic trajectory") {
  const Arm a;
  const int N = 1000;
  const double Tf = 3, dt = Tf / (N - 1.0);
  MatrixXd thetamat(N, 3), dthetamat = MatrixXd::Zero(N, 3), ddthetamat = MatrixXd::Zero(N, 3);
  for (int i = 0; i < N; ++i) {
    const double s = i * dt / Tf, scale = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    thetamat.row(i).setConstant(scale * M_PI / 2);
  }
  for (int i = 0; i + 1 < N; ++i) {
    dthetamat.row(i + 1) = (thetamat.row(i + 1) - thetamat.row(i)) / dt;
    ddthetamat.row(i + 1) = (dthetamat.row(i + 1) - dthetamat.row(i)) / dt;
  }
  const MatrixXd taumat = mr::InverseDynamicsTrajectory(thetamat, dthetamat, ddthetamat, a.g, MatrixXd::Ones(N, 6),
                                                         a.Mlist, a.Glist, a.Slist);
  REQUIRE(taumat.rows() == N);
  CHECK_CLOSE(VectorXd(taumat.row(0).transpose()), vec({13.22970794, -36.262108, -4.181341}), 1e-7);
  CHECK_CLOSE(VectorXd(taumat.row(499).transpose()), vec({115.55863434, -22.05129215, 1.00916115}), 1e-7);
  CHECK_CLOSE(VectorXd(taumat.row(999).transpose()), vec({81.12700926, -23.20753925, 2.48432708}), 1e-7);
}

TEST_CASE("ForwardDynamicsTrajectory") {
  const Arm a;
  const MatrixXd taumat = mat(10, 3, {3.63, -6.58, -5.57, 3.74, -5.55, -5.5, 4.31, -0.68, -5.19, 5.18, 5.63, -4.31,
                                      5.85, 8.17, -2.59, 5.78, 2.79, -1.7, 4.99, -5.3, -1.19, 4.08, -9.41, 0.07,
                                      3.56, -10.1, 0.97, 3.49, -9.41, 1.23});
  const auto traj = mr::ForwardDynamicsTrajectory(a.theta, a.dtheta, taumat, a.g, MatrixXd::Ones(10, 6), a.Mlist,
                                                  a.Glist, a.Slist, 0.1, 8);
  REQUIRE(traj.size() == 2);
  const MatrixXd theta = mat(10, 3, {0.1, 0.1, 0.1, 0.10643138, 0.2625997, -0.22664947, 0.10197954, 0.71581297,
                                     -1.22521632, 0.0801044, 1.33930884, -2.28074132, 0.0282165, 2.11957376,
                                     -3.07544297, -0.07123855, 2.87726666, -3.83289684, -0.20136466, 3.397858,
                                     -4.83821609, -0.32380092, 3.73338535, -5.98695747, -0.41523262, 3.85883317,
                                     -7.01130559, -0.4638099, 3.63178793, -7.63190052});
  const MatrixXd dtheta = mat(10, 3, {0.1, 0.2, 0.3, 0.01212502, 3.42975773, -7.74792602, -0.13052771, 5.55997471,
                                      -11.22722784, -0.35521041, 7.11775879, -9.18173035, -0.77358795, 8.17307573,
                                      -7.05744594, -1.2350231, 6.35907497, -8.99784746, -1.31426299, 4.07685875,
                                      -11.18480509, -1.06794821, 2.49227786, -11.69748583, -0.70264871, -0.55925705,
                                      -8.16067131, -0.1455669, -4.57149985, -3.43135114});
  CHECK_CLOSE(traj[0], theta, 1e-7);
  CHECK_CLOSE(traj[1], dtheta, 1e-7);
}
