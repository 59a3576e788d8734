// Uses the installed runtime: the Modern Robotics facade on a one-link pendulum, checked against
// its closed form tau = (I + m l^2) qdd + m g l sin(q) for a point mass m at l below the joint.
#include <cmath>
#include <cstdio>
#include <eomgen/modern_robotics.hpp>

int main() {
  const double m = 2.0, l = 0.5, g = 9.81, q = 0.4, qdd = 1.5;
  Eigen::MatrixXd M01 = Eigen::MatrixXd::Identity(4, 4), M12 = Eigen::MatrixXd::Identity(4, 4);
  M01(2, 3) = -l;  // the mass hangs l below the joint at the origin
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6, 6);
  G.bottomRightCorner(3, 3) = m * Eigen::Matrix3d::Identity();
  Eigen::MatrixXd S(6, 1);
  S << 1, 0, 0, 0, 0, 0;  // about x through the origin
  const Eigen::VectorXd tau = eomgen::mr::InverseDynamics(
      Eigen::VectorXd::Constant(1, q), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, qdd),
      Eigen::Vector3d(0, 0, -g), Eigen::VectorXd::Zero(6), {M01, M12}, {G}, S);
  const double expected = m * l * l * qdd + m * g * l * std::sin(q);
  std::printf("tau = %.12f, expected %.12f\n", tau[0], expected);
  return std::abs(tau[0] - expected) < 1e-12 ? 0 : 1;
}
