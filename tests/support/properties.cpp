// The properties of support/properties.hpp.
#include "support/properties.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace eomgen::testing {

namespace {

/// Classical RK4 on x = (q, qd, W) with qdd = ABA(q, qd, tau(t)) and Wdot = qd^T tau(t): the work
/// done by tau is integrated to the same order as the motion.
template <class Torque>
void rk4_step(const Model<double>& model, Data<double>& data, VecX& q, VecX& qd, double& work, double t, double dt,
              Torque tau) {
  const auto acc = [&](const VecX& qq, const VecX& vv, double tt) -> VecX { return aba(model, data, qq, vv, tau(tt)); };
  const double h = 0.5 * dt;
  const VecX k1q = qd, k1v = acc(q, qd, t);
  const double k1w = qd.dot(tau(t));
  const VecX k2q = qd + h * k1v, k2v = acc(q + h * k1q, k2q, t + h);
  const double k2w = k2q.dot(tau(t + h));
  const VecX k3q = qd + h * k2v, k3v = acc(q + h * k2q, k3q, t + h);
  const double k3w = k3q.dot(tau(t + h));
  const VecX k4q = qd + dt * k3v, k4v = acc(q + dt * k3q, k4q, t + dt);
  const double k4w = k4q.dot(tau(t + dt));
  q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
  qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  work += dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
}

}  // namespace

/// d/dt (K + P) = qd^T tau along an RK4 simulation, driven and free, to the integrator's order.
void check_power_balance(const Model<double>& model) {
  CAPTURE(model.name);
  const int n = model.dof();
  Data<double> data(model);
  std::mt19937 rng(81);
  const VecX q0 = random_state(rng, n, 1.0), qd0 = random_state(rng, n, 1.0);
  // Torques that give accelerations of order one on every joint, whatever its inertia.
  const VecX amp = crba(model, data, q0) * random_state(rng, n, 2.0);
  const auto energy = [&](const VecX& q, const VecX& qd) {
    return kinetic_energy(model, data, q, qd) + potential_energy(model, data, q);
  };
  for (const bool driven : {false, true}) {
    CAPTURE(driven);
    const auto tau = [&](double t) -> VecX { return driven ? VecX(amp * std::sin(3 * t)) : VecX::Zero(n); };
    // The balance error of RK4 must be small and shrink 16x when the step halves: an error in the
    // dynamics (a wrong c, a missing term) would leave a residue that does not converge.
    double error[2] = {0, 0}, scale = 1;
    for (int refine = 0; refine < 2; ++refine) {
      const int steps = 500 << refine;
      const double dt = 0.5 / steps;
      VecX q = q0, qd = qd0;
      const double E0 = energy(q, qd);
      double work = 0;
      for (int s = 0; s < steps; ++s) {
        rk4_step(model, data, q, qd, work, s * dt, dt, tau);
        scale = std::max({scale, kinetic_energy(model, data, q, qd), std::abs(work)});
      }
      error[refine] = std::abs(energy(q, qd) - E0 - work);
    }
    CAPTURE(scale);
    CAPTURE(error[0]);
    CAPTURE(error[1]);
    CHECK(error[1] < 1e-7 * scale);
    CHECK((error[1] < error[0] / 8 || error[1] < 1e-12 * scale));
  }
}

/// M symmetric positive definite and equal to the closed form; RNEA equals the closed form; ABA inverts RNEA.
void check_mass_matrix_and_inverse(const Model<double>& model) {
  CAPTURE(model.name);
  const int n = model.dof();
  Data<double> data(model);
  ClosedForm<double> cf(model);
  std::vector<Transform<double>> T(static_cast<std::size_t>(n));
  std::mt19937 rng(17);
  for (int k = 0; k < 5; ++k) {
    const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 3.0);
    const MatX M = crba(model, data, q);
    CHECK_CLOSE(M, M.transpose(), 1e-15);
    CHECK(Eigen::SelfAdjointEigenSolver<MatX>(M).eigenvalues().minCoeff() > 0);
    CHECK_CLOSE(cf.mass_matrix(model, q, T), M, 1e-12);
    const VecX tau = rnea(model, data, q, qd, qdd);
    CHECK_CLOSE(cf.inverse_dynamics(model, q, qd, qdd, T), tau, 1e-12);
    CHECK_CLOSE(aba(model, data, q, qd, tau), qdd, 1e-8);
  }
}

/// Two models are the same robot: M, c, g and the tip pose agree on random states.
void check_same_dynamics(const Model<double>& a, const Model<double>& b, double tol, unsigned seed) {
  REQUIRE(a.dof() == b.dof());
  const int n = a.dof();
  Data<double> da(a), db(b);
  std::mt19937 rng(seed);
  for (int k = 0; k < 20; ++k) {
    const VecX q = random_state(rng, n, M_PI), qd = random_state(rng, n, 2.0);
    const MatX Ma = crba(a, da, q), Mb = crba(b, db, q);
    CHECK_CLOSE(Ma, Mb, tol);
    const VecX ca = coriolis_vector(a, da, q, qd), cb = coriolis_vector(b, db, q, qd);
    CHECK_CLOSE(ca, cb, tol);
    const VecX ga = gravity_vector(a, da, q), gb = gravity_vector(b, db, q);
    CHECK_CLOSE(ga, gb, tol);
    CHECK_CLOSE(tip_pose(a, da, q).matrix(), tip_pose(b, db, q).matrix(), tol);
  }
}

}  // namespace eomgen::testing
