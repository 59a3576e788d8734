// The notes' planar 2R arm (example 2): point masses m1, m2 at the ends of links L1, L2, gravity g
// along -y. Prints M, c and g from the runtime's recursive algorithms at one state, next to the
// closed forms printed in the notes.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "eomgen/runtime.hpp"

int main(int argc, char** argv) {
  using namespace eomgen;
  const double m1 = 1.0, m2 = 2.0, L1 = 1.0, L2 = 0.5, g = 9.81;
  VectorX<double> q(2), qd(2), qdd(2);
  q << 0.3, -0.7;
  qd << 1.2, -0.4;
  qdd << 0.5, 2.0;
  if (argc == 7) {  // planar_2r_demo theta1 theta2 thetad1 thetad2 thetadd1 thetadd2
    for (int i = 0; i < 2; ++i) {
      q[i] = std::atof(argv[1 + i]);
      qd[i] = std::atof(argv[3 + i]);
      qdd[i] = std::atof(argv[5 + i]);
    }
  }

  // {i} at mass i; joint i turns about z through the previous mass (the origin for joint 1).
  Vec6<double> A1, A2;
  A1 << 0, 0, 1, 0, L1, 0;
  A2 << 0, 0, 1, 0, L2, 0;
  const auto point = [](double m) { return SpatialInertia<double>{m, Vec3<double>::Zero(), Mat3<double>::Zero()}; };
  const Model<double> model = make_model<double>(
      {{Mat3<double>::Identity(), Vec3<double>(-L1, 0, 0)}, {Mat3<double>::Identity(), Vec3<double>(-L2, 0, 0)}},
      {A1, A2}, {point(m1), point(m2)}, Transform<double>::identity(), Vec3<double>(0, -g, 0));
  Data<double> data(model);

  const MatrixX<double> M = crba(model, data, q);
  const VectorX<double> c = coriolis_vector(model, data, q, qd);
  const VectorX<double> gv = gravity_vector(model, data, q);
  const VectorX<double> tau = rnea(model, data, q, qd, qdd);

  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]), c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
  const double M11 = m1 * L1 * L1 + m2 * (L1 * L1 + 2 * L1 * L2 * c2 + L2 * L2), M12 = m2 * (L1 * L2 * c2 + L2 * L2);
  const double M22 = m2 * L2 * L2;
  const double cn1 = -m2 * L1 * L2 * s2 * (2 * qd[0] * qd[1] + qd[1] * qd[1]), cn2 = m2 * L1 * L2 * qd[0] * qd[0] * s2;
  const double g1 = (m1 + m2) * L1 * g * c1 + m2 * g * L2 * c12, g2 = m2 * g * L2 * c12;

  std::printf("planar 2R arm (notes, example 2): m1 = %g, m2 = %g, L1 = %g, L2 = %g, g = %g\n", m1, m2, L1, L2, g);
  std::printf("theta = (%g, %g), thetad = (%g, %g), thetadd = (%g, %g)\n\n", q[0], q[1], qd[0], qd[1], qdd[0], qdd[1]);
  std::printf("            runtime (CRBA, RNEA)          notes' closed form\n");
  std::printf("M      = [ %10.6f %10.6f ]      [ %10.6f %10.6f ]\n", M(0, 0), M(0, 1), M11, M12);
  std::printf("         [ %10.6f %10.6f ]      [ %10.6f %10.6f ]\n", M(1, 0), M(1, 1), M12, M22);
  std::printf("c      = [ %10.6f %10.6f ]      [ %10.6f %10.6f ]\n", c[0], c[1], cn1, cn2);
  std::printf("g      = [ %10.6f %10.6f ]      [ %10.6f %10.6f ]\n", gv[0], gv[1], g1, g2);
  std::printf("tau    = [ %10.6f %10.6f ]      [ %10.6f %10.6f ]\n", tau[0], tau[1],
              M11 * qdd[0] + M12 * qdd[1] + cn1 + g1, M12 * qdd[0] + M22 * qdd[1] + cn2 + g2);
  const double err = (M - (MatrixX<double>(2, 2) << M11, M12, M12, M22).finished()).norm() +
                     (c - Eigen::Vector2d(cn1, cn2)).norm() + (gv - Eigen::Vector2d(g1, g2)).norm();
  std::printf("\n|runtime - closed form| = %.3g\n", err);
  return err < 1e-10 ? 0 : 1;
}
