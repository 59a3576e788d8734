// The runtime's dynamics against the notes' closed forms, against each other, and against the
// properties every rigid-body model has.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "support/checks.hpp"
#include "support/properties.hpp"
#include "support/robots.hpp"

using namespace eomgen;
using namespace eomgen::testing;

namespace {

/// M, c, g of a model at a state, by the runtime's recursive algorithms.
struct Equations {
  MatX M;
  VecX c, g;
};
Equations equations(const Model<double>& model, const VecX& q, const VecX& qd) {
  Data<double> data(model);
  return {crba(model, data, q), coriolis_vector(model, data, q, qd), gravity_vector(model, data, q)};
}

std::vector<Model<double>> test_robots() {
  return {planar_2r(1.3, 0.7, 0.9, 0.6, 9.81), planar_rp(1.1, 0.8, 0.5, 9.81), cartesian_ppp(2, 1.5, 1, 9.81),
          ur5(), panda(), random_chain(7, 11), random_chain(12, 12)};
}

}  // namespace

TEST_CASE("planar 2R (notes, example 2): M, c, g equal the printed closed forms") {
  std::mt19937 rng(21);
  for (int k = 0; k < 50; ++k) {
    std::uniform_real_distribution<double> pos(0.2, 3.0);
    const double m1 = pos(rng), m2 = pos(rng), L1 = pos(rng), L2 = pos(rng), g = 9.81;
    const VecX q = random_state(rng, 2, M_PI), qd = random_state(rng, 2, 3.0);
    const auto e = equations(planar_2r(m1, m2, L1, L2, g), q, qd);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    MatX M(2, 2);
    M << m1 * L1 * L1 + m2 * (L1 * L1 + 2 * L1 * L2 * c2 + L2 * L2), m2 * (L1 * L2 * c2 + L2 * L2),
        m2 * (L1 * L2 * c2 + L2 * L2), m2 * L2 * L2;
    VecX c(2), gv(2);
    c << -m2 * L1 * L2 * s2 * (2 * qd[0] * qd[1] + qd[1] * qd[1]), m2 * L1 * L2 * qd[0] * qd[0] * s2;
    gv << (m1 + m2) * L1 * g * std::cos(q[0]) + m2 * g * L2 * std::cos(q[0] + q[1]), m2 * g * L2 * std::cos(q[0] + q[1]);
    CHECK_CLOSE(e.M, M, 1e-13);
    CHECK_CLOSE(e.c, c, 1e-13);
    CHECK_CLOSE(e.g, gv, 1e-13);
  }
}

TEST_CASE("planar RP (notes, example 3): M, c, g equal the hand derivation") {
  // p1 = L1 (cos t, sin t), p2 = d (cos t, sin t); K = 1/2 m1 L1^2 td^2 + 1/2 m2 (dd^2 + d^2 td^2),
  // P = (m1 L1 + m2 d) g sin t. Lagrange:
  //   tau = (m1 L1^2 + m2 d^2) tdd + 2 m2 d dd td + (m1 L1 + m2 d) g cos t
  //   f   = m2 ddd - m2 d td^2 + m2 g sin t
  std::mt19937 rng(22);
  for (int k = 0; k < 50; ++k) {
    std::uniform_real_distribution<double> pos(0.2, 3.0);
    const double m1 = pos(rng), m2 = pos(rng), L1 = pos(rng), g = 9.81;
    const VecX q = random_state(rng, 2, 2.0), qd = random_state(rng, 2, 3.0);
    const double t = q[0], d = q[1], td = qd[0], dd = qd[1];
    const auto e = equations(planar_rp(m1, m2, L1, g), q, qd);
    MatX M(2, 2);
    M << m1 * L1 * L1 + m2 * d * d, 0, 0, m2;
    VecX c(2), gv(2);
    c << 2 * m2 * d * dd * td, -m2 * d * td * td;
    gv << (m1 * L1 + m2 * d) * g * std::cos(t), m2 * g * std::sin(t);
    CHECK_CLOSE(e.M, M, 1e-13);
    CHECK_CLOSE(e.c, c, 1e-13);
    CHECK_CLOSE(e.g, gv, 1e-13);
  }
}

TEST_CASE("Cartesian PPP (notes, example 4): M = diag of carried masses, c = 0, g lifts all three") {
  std::mt19937 rng(23);
  const double m1 = 2, m2 = 1.5, m3 = 1, g = 9.81;
  const auto model = cartesian_ppp(m1, m2, m3, g);
  for (int k = 0; k < 20; ++k) {
    const VecX q = random_state(rng, 3, 1.0), qd = random_state(rng, 3, 2.0);
    const auto e = equations(model, q, qd);
    MatX M = MatX::Zero(3, 3);
    M.diagonal() << m1 + m2 + m3, m2 + m3, m3;
    VecX gv(3);
    gv << (m1 + m2 + m3) * g, 0, 0;
    CHECK_CLOSE(e.M, M, 1e-14);
    CHECK(e.c.norm() < 1e-14);
    CHECK_CLOSE(e.g, gv, 1e-14);
  }
}

TEST_CASE("RNEA equals the notes' closed form, and CRBA equals RNEA by columns") {
  for (const int n : {1, 2, 7, 12}) {
    CAPTURE(n);
    const auto model = random_chain(n, 100 + static_cast<unsigned>(n));
    Data<double> data(model);
    ClosedForm<double> cf(model);
    std::vector<Transform<double>> T(static_cast<std::size_t>(n));
    std::mt19937 rng(31);
    for (int k = 0; k < 20; ++k) {
      const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 5.0);
      Vec6d F_tip;
      F_tip << random_vector(rng, 2), random_vector(rng, 10);
      const VecX tau = rnea(model, data, q, qd, qdd, F_tip);
      CHECK_CLOSE(cf.inverse_dynamics(model, q, qd, qdd, T, F_tip), tau, 1e-12);
      const MatX M = crba(model, data, q);
      CHECK_CLOSE(cf.mass_matrix(model, q, T), M, 1e-12);
      const VecX g = gravity_vector(model, data, q);
      MatX M_by_columns(n, n);
      for (int j = 0; j < n; ++j) M_by_columns.col(j) = rnea(model, data, q, data.zero, VecX::Unit(n, j)) - g;
      CHECK_CLOSE(M, M_by_columns, 1e-12);
      CHECK_CLOSE(M * qdd + coriolis_vector(model, data, q, qd) + g + tip_wrench_torque(model, data, q, F_tip), tau,
                  1e-12);
    }
    // L = (I - W)^-1, and W is nilpotent of order n.
    cf.update(model, random_state(rng, n, M_PI), T);
    const MatX I = MatX::Identity(6 * n, 6 * n);
    CHECK_CLOSE(cf.L * (I - cf.W), I, 1e-12);
    MatX Wn = I;
    for (int j = 0; j < n; ++j) Wn = Wn * cf.W;
    CHECK(Wn.norm() < 1e-12);
  }
}

TEST_CASE("M is symmetric positive definite and K = 1/2 qd^T M qd; g = dP/dq") {
  for (const auto& model : test_robots()) {
    CAPTURE(model.name);
    const int n = model.dof();
    Data<double> data(model);
    std::mt19937 rng(41);
    for (int k = 0; k < 10; ++k) {
      const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0);
      const MatX M = crba(model, data, q);
      CHECK_CLOSE(M, M.transpose(), 1e-15);
      CHECK(Eigen::SelfAdjointEigenSolver<MatX>(M).eigenvalues().minCoeff() > 0);
      CHECK(std::abs(kinetic_energy(model, data, q, qd) - 0.5 * qd.dot(M * qd)) < 1e-12 * (1 + qd.dot(M * qd)));
      VecX dP(n);
      const double h = 1e-6;
      for (int j = 0; j < n; ++j) {
        const VecX e = VecX::Unit(n, j) * h;
        dP[j] = (potential_energy(model, data, VecX(q + e)) - potential_energy(model, data, VecX(q - e))) / (2 * h);
      }
      CHECK_CLOSE(dP, gravity_vector(model, data, q), 1e-7);
    }
  }
}

TEST_CASE("center_of_mass: the 2R's two point masses by hand, and P = -m g . c for every robot, a floating one too") {
  // The notes' 2R: m1 at L1 (cos th1, sin th1), m2 at that plus L2 (cos(th1 + th2), sin(th1 + th2)).
  const double m1 = 1.3, m2 = 0.7, L1 = 0.9, L2 = 0.6;
  const Model<double> arm = planar_2r(m1, m2, L1, L2, 9.81);
  Data<double> data(arm);
  const VecX q = (VecX(2) << 0.4, -1.1).finished();
  const Vec3d p1(L1 * std::cos(q[0]), L1 * std::sin(q[0]), 0);
  const Vec3d p2 = p1 + Vec3d(L2 * std::cos(q[0] + q[1]), L2 * std::sin(q[0] + q[1]), 0);
  CHECK_CLOSE(center_of_mass(arm, data, q), Vec3d((m1 * p1 + m2 * p2) / (m1 + m2)), 1e-15);
  std::vector<Model<double>> robots = test_robots();
  robots.push_back(floating_ur5());
  std::mt19937 rng(43);
  for (const Model<double>& model : robots) {
    Data<double> d(model);
    double mass = model.floating ? model.G_base.m : 0;
    for (const SpatialInertia<double>& G : model.G) mass += G.m;
    for (int k = 0; k < 5; ++k) {
      const VecX x = random_configuration(rng, model, M_PI);
      // P is gravity's potential of the bodies' first moments, which are m c.
      CHECK(std::abs(potential_energy(model, d, x) + mass * model.gravity.dot(center_of_mass(model, d, x))) <
            1e-12 * (1 + std::abs(potential_energy(model, d, x))));
    }
  }
}

TEST_CASE("forward dynamics inverts inverse dynamics: ABA and LDLT agree") {
  for (const auto& model : test_robots()) {
    CAPTURE(model.name);
    const int n = model.dof();
    Data<double> data(model);
    std::mt19937 rng(51);
    for (int k = 0; k < 20; ++k) {
      const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 5.0);
      Vec6d F_tip;
      F_tip << random_vector(rng, 2), random_vector(rng, 10);
      const VecX tau = rnea(model, data, q, qd, qdd, F_tip);
      CHECK_CLOSE(aba(model, data, q, qd, tau, F_tip), qdd, 1e-9);
      CHECK_CLOSE(forward_dynamics(model, data, q, qd, tau, F_tip), qdd, 1e-9);
    }
  }
}

TEST_CASE("Coriolis matrix: c = C qd and Mdot - 2C is skew-symmetric") {
  for (const auto& model : test_robots()) {
    CAPTURE(model.name);
    const int n = model.dof();
    Data<double> data(model);
    std::mt19937 rng(61);
    for (int k = 0; k < 10; ++k) {
      const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0);
      const MatX C = coriolis_matrix(model, data, q, qd);
      CHECK_CLOSE(C * qd, coriolis_vector(model, data, q, qd), 1e-12);
      // Mdot = dM/dq . qd, by central differences along qd.
      const double h = 1e-6;
      const MatX Mp = crba(model, data, VecX(q + h * qd));
      const MatX Mm = crba(model, data, VecX(q - h * qd));
      const MatX N = (Mp - Mm) / (2 * h) - 2 * C;
      CHECK((N + N.transpose()).norm() < 1e-7 * std::max(1.0, C.norm()));
    }
  }
}

TEST_CASE("the tip wrench enters as J_b^T F_tip, and the Jacobians differentiate the tip pose") {
  for (const auto& model : test_robots()) {
    CAPTURE(model.name);
    const int n = model.dof();
    Data<double> data(model);
    Matrix6X<double> Jb(6, n), Js(6, n);
    std::mt19937 rng(71);
    for (int k = 0; k < 10; ++k) {
      const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 5.0);
      Vec6d F_tip;
      F_tip << random_vector(rng, 2), random_vector(rng, 10);
      body_jacobian(model, data, q, Jb);
      space_jacobian(model, data, q, Js);
      const VecX tau_free = rnea(model, data, q, qd, qdd);
      CHECK_CLOSE(VecX(rnea(model, data, q, qd, qdd, F_tip) - tau_free), VecX(Jb.transpose() * F_tip), 1e-12);
      // Spatial twist of the tip: [V_s] = Tdot T^-1, by central differences.
      const double h = 1e-6;
      const Mat4<double> Tdot =
          (tip_pose(model, data, VecX(q + h * qd)).matrix() - tip_pose(model, data, VecX(q - h * qd)).matrix()) / (2 * h);
      const Mat4<double> Vs = Tdot * tip_pose(model, data, q).inverse().matrix();
      Vec6d V_fd;
      V_fd << unskew<double>(Mat3d(Vs.topLeftCorner<3, 3>())), Vs.topRightCorner<3, 1>();
      CHECK_CLOSE(VecX(Js * qd), VecX(V_fd), 1e-7);
      CHECK_CLOSE(VecX(tip_pose(model, data, q).act(Jb * qd)), VecX(Js * qd), 1e-12);
    }
  }
}

TEST_CASE("power balance: d/dt (K + P) = qd^T tau along a simulated trajectory, and energy is conserved at tau = 0") {
  for (const auto& model : test_robots()) check_power_balance(model);
}

TEST_CASE("every algorithm refuses a vector of the wrong size or a tip out of range, naming the function and the argument") {
  using E = std::invalid_argument;
  const auto model = ur5();  // nq = nv = 6, one tip
  Data<double> data(model);
  std::mt19937 rng(21);
  const VecX q = random_configuration(rng, model), qd = random_state(rng, 6), qdd = random_state(rng, 6);
  const VecX tau = random_state(rng, 6), v5 = VecX::Zero(5), v7 = VecX::Zero(7);
  const Vec6d F = Vec6d::Ones();
  Matrix6X<double> J(6, 6), J5(6, 5);
  const VecX tau_before = rnea(model, data, q, qd, qdd, F);

  CHECK_THROWS_WITH_AS(rnea(model, data, v5, qd, qdd), "rnea: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(rnea(model, data, q, v5, qdd), "rnea: qd has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(rnea(model, data, q, qd, v7), "rnea: qdd has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(rnea(model, data, q, qd, qdd, F, 1), "rnea: tip is 1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(rnea(model, data, q, qd, qdd, F, -1), "rnea: tip is -1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(nonlinear_effects(model, data, v7, qd), "nonlinear_effects: q has 7 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(nonlinear_effects(model, data, q, v5), "nonlinear_effects: qd has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(gravity_vector(model, data, v5), "gravity_vector: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(coriolis_vector(model, data, v5, qd), "coriolis_vector: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(coriolis_vector(model, data, q, v7), "coriolis_vector: qd has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(tip_wrench_torque(model, data, v5, F), "tip_wrench_torque: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(tip_wrench_torque(model, data, q, F, 1),
                       "tip_wrench_torque: tip is 1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(crba(model, data, v7), "crba: q has 7 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(aba(model, data, v5, qd, tau), "aba: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(aba(model, data, q, v5, tau), "aba: qd has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(aba(model, data, q, qd, v7), "aba: tau has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(aba(model, data, q, qd, tau, F, 1), "aba: tip is 1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(forward_dynamics(model, data, v5, qd, tau), "forward_dynamics: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(forward_dynamics(model, data, q, v5, tau), "forward_dynamics: qd has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(forward_dynamics(model, data, q, qd, v5), "forward_dynamics: tau has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(forward_dynamics(model, data, q, qd, tau, F, 1),
                       "forward_dynamics: tip is 1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(forward_dynamics_ltl(model, data, v7, qd, tau),
                       "forward_dynamics_ltl: q has 7 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(forward_dynamics_ltl(model, data, q, v7, tau),
                       "forward_dynamics_ltl: qd has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(forward_dynamics_ltl(model, data, q, qd, v7),
                       "forward_dynamics_ltl: tau has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(forward_dynamics_ltl(model, data, q, qd, tau, F, 2),
                       "forward_dynamics_ltl: tip is 2, expected 0 <= tip < 1 (the model's tips)", E);
  VecX x5 = v5;
  CHECK_THROWS_WITH_AS(ltl_solve(model, data, x5), "ltl_solve: x has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(coriolis_matrix(model, data, v5, qd), "coriolis_matrix: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(coriolis_matrix(model, data, q, v5), "coriolis_matrix: qd has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(tip_pose(model, data, v5), "tip_pose: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(tip_pose(model, data, q, 1), "tip_pose: tip is 1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(body_jacobian(model, data, v7, J), "body_jacobian: q has 7 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(body_jacobian(model, data, q, J5), "body_jacobian: J_b has 5 columns, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(body_jacobian(model, data, q, J, 1), "body_jacobian: tip is 1, expected 0 <= tip < 1 (the model's tips)",
                       E);
  CHECK_THROWS_WITH_AS(space_jacobian(model, data, v7, J), "space_jacobian: q has 7 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(space_jacobian(model, data, q, J5), "space_jacobian: J_s has 5 columns, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(space_jacobian(model, data, q, J, -1),
                       "space_jacobian: tip is -1, expected 0 <= tip < 1 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(kinetic_energy(model, data, v5, qd), "kinetic_energy: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(kinetic_energy(model, data, q, v7), "kinetic_energy: qd has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(potential_energy(model, data, v5), "potential_energy: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(regressor(model, data, v5, qd, qdd), "regressor: q has 5 entries, expected nq = 6", E);
  CHECK_THROWS_WITH_AS(regressor(model, data, q, v5, qdd), "regressor: qd has 5 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(regressor(model, data, q, qd, v7), "regressor: qdd has 7 entries, expected nv = 6", E);
  CHECK_THROWS_WITH_AS(update_transforms(model, data, v5), "update_transforms: q has 5 entries, expected nq = 6", E);

  // The checks come before any write: the refused calls left data as it was.
  CHECK(data.tau == tau_before);

  // The right sizes still pass, and the results still agree with each other.
  CHECK_NOTHROW(rnea(model, data, q, qd, qdd, F, 0));
  CHECK_NOTHROW(nonlinear_effects(model, data, q, qd));
  CHECK_NOTHROW(gravity_vector(model, data, q));
  CHECK_NOTHROW(coriolis_vector(model, data, q, qd));
  CHECK_NOTHROW(tip_wrench_torque(model, data, q, F, 0));
  CHECK_NOTHROW(crba(model, data, q));
  CHECK_NOTHROW(aba(model, data, q, qd, tau, F, 0));
  CHECK_NOTHROW(forward_dynamics(model, data, q, qd, tau, F, 0));
  CHECK_NOTHROW(forward_dynamics_ltl(model, data, q, qd, tau, F, 0));
  VecX x = tau;
  CHECK_NOTHROW(ltl_solve(model, data, x));  // the factors of forward_dynamics_ltl's M(q)
  CHECK_NOTHROW(coriolis_matrix(model, data, q, qd));
  CHECK_NOTHROW(tip_pose(model, data, q, 0));
  CHECK_NOTHROW(body_jacobian(model, data, q, J, 0));
  CHECK_NOTHROW(space_jacobian(model, data, q, J, 0));
  CHECK_NOTHROW(kinetic_energy(model, data, q, qd));
  CHECK_NOTHROW(potential_energy(model, data, q));
  CHECK_NOTHROW(regressor(model, data, q, qd, qdd));
  CHECK_NOTHROW(update_transforms(model, data, q));
  CHECK(rnea(model, data, q, qd, qdd, F) == tau_before);
  CHECK_CLOSE(aba(model, data, q, qd, tau_before, F), qdd, 1e-10);
  CHECK_CLOSE(VecX(crba(model, data, q) * x), tau, 1e-10);
}
