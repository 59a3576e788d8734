// The checks of the generated headers (support/header_check.hpp), compiled once for every
// header's test.
#include "support/header_check.hpp"

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
#include "support/proof_states.hpp"
#include "support/regressor_check.hpp"

namespace eomgen::testing {

namespace {

using detail::load;
using detail::relative;

/// True if M is singular: a pivot of its LDL^T below 1e-12 of its largest diagonal entry (as the
/// generator decides it; M is positive semi-definite, so a vanishing pivot's column is dropped).
bool is_singular(Mat A) {
  const Eigen::Index n = A.rows();
  const double scale = A.diagonal().cwiseAbs().maxCoeff();
  bool singular = false;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = A(j, j);
    if (!(std::abs(d) > 1e-12 * scale)) {
      singular = true;
      continue;
    }
    for (Eigen::Index i = j + 1; i < n; ++i)
      for (Eigen::Index k = j + 1; k <= i; ++k) A(i, k) -= A(i, j) * A(k, j) / d;
  }
  return singular;
}

/// A random configuration of nq entries: angles for every entry, a floating base's quaternion
/// made unit.
Vec random_configuration(std::mt19937& rng, int nq, bool floating) {
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  Vec q(nq);
  for (int k = 0; k < nq; ++k) q[k] = angle(rng);
  if (floating) q.segment<4>(3).normalize();
  return q;
}

}  // namespace

void check_header_against_runtime(const HeaderFacts& facts, const HeaderFunctions& h) {
  const int N = facts.nv;
  const model::Model m = load(facts);
  REQUIRE(m.nq() == facts.nq);
  REQUIRE(m.nv() == N);
  REQUIRE(m.floating_base == facts.floating_base);
  const bool floating_base = facts.floating_base;
  // The header defines what it must: every function, but C on a floating base and qdd where M is
  // singular for any Params.
  REQUIRE(h.mass_matrix);
  REQUIRE(h.coriolis_vector);
  REQUIRE(static_cast<bool>(h.coriolis_matrix) == !floating_base);
  REQUIRE(h.gravity_vector);
  REQUIRE(h.inverse_dynamics);
  REQUIRE(static_cast<bool>(h.forward_dynamics) == facts.has_forward_dynamics);
  REQUIRE(h.kinetic_energy);
  REQUIRE(h.potential_energy);
  REQUIRE(h.friction_torque);
  REQUIRE(h.center_of_mass);
  const Model<double> rt = model::to_runtime(m);
  Data<double> data(rt);
  const detail::Friction friction_at = detail::friction_of(m);
  const auto nonzero = [](const std::vector<double>& x) { return std::any_of(x.begin(), x.end(), [](double v) { return v != 0; }); };
  CHECK(facts.has_friction == (nonzero(friction_at.viscous) || nonzero(friction_at.coulomb)));
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> rate(-2, 2), accel(-5, 5), wrench(-10, 10);
  double worst[11] = {};
  int singular_states = 0;
  const char* names[11] = {"M", "c", "C", "g", "tau", "qdd", "K", "P", "friction", "J^T F_tip", "center of mass"};
  for (int s = 0; s < proof_states; ++s) {
    const Vec q = random_configuration(rng, facts.nq, floating_base);
    Vec qd(N), qdd(N), tau(N);
    Vec F_tip(6);
    for (int k = 0; k < N; ++k) qd[k] = rate(rng), qdd[k] = accel(rng), tau[k] = 10 * accel(rng);
    for (int k = 0; k < 6; ++k) F_tip[k] = wrench(rng);
    const Vec friction = friction_at(qd);
    const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
    const Mat M = crba(rt, data, q);
    at(0, relative(h.mass_matrix(q), M));
    at(1, relative(h.coriolis_vector(q, qd), coriolis_vector(rt, data, q, qd)));
    if (!floating_base) at(2, relative(h.coriolis_matrix(q, qd), coriolis_matrix(rt, data, q, qd)));
    at(3, relative(h.gravity_vector(q), gravity_vector(rt, data, q)));
    at(4, relative(h.inverse_dynamics(q, qd, qdd), rnea(rt, data, q, qd, qdd) + friction));
    const bool singular = is_singular(M);
    singular_states += singular ? 1 : 0;
    if (facts.has_forward_dynamics && !singular) {
      const Vec driving = tau - friction;
      at(5, relative(h.forward_dynamics(q, qd, tau), aba(rt, data, q, qd, driving)));
    }
    const double K = kinetic_energy(rt, data, q, qd), P = potential_energy(rt, data, q);
    at(6, std::abs(h.kinetic_energy(q, qd) - K) / std::max(std::abs(K), 1e-9));
    at(7, std::abs(h.potential_energy(q) - P) / std::max(std::abs(P), 1e-9));
    at(8, relative(h.friction_torque(qd), friction));
    at(10, relative(h.center_of_mass(q), Vec(center_of_mass(rt, data, q))));
    REQUIRE(h.tip_wrench_torque.size() == m.tips.size());
    for (std::size_t t = 0; t < h.tip_wrench_torque.size(); ++t)
      at(9, relative(h.tip_wrench_torque[t](q, F_tip), tip_wrench_torque(rt, data, q, F_tip, static_cast<int>(t))));
  }
  // The header's word on M against the runtime's M: regular everywhere, or singular everywhere.
  CHECK(singular_states == (facts.mass_matrix_singular ? proof_states : 0));
  if (!facts.has_forward_dynamics) CHECK(facts.mass_matrix_singular);
  for (int i = 0; i < 11; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    CHECK(worst[i] < 1e-10);
  }
}

void check_header_autodiff(const HeaderFacts& facts, const InverseDynamicsJacobian& dtau_dq,
                           const std::function<Vec(const Vec& q, const Vec& qd, const Vec& qdd)>& tau) {
  const int NQ = facts.nq, N = facts.nv;
  REQUIRE(dtau_dq);
  REQUIRE(tau);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int s = 0; s < 5; ++s) {
    Vec q(NQ), qd(N), qdd(N);
    for (int k = 0; k < NQ; ++k) q[k] = u(rng);
    for (int k = 0; k < N; ++k) qd[k] = u(rng), qdd[k] = u(rng);
    const Mat J = dtau_dq(q, qd, qdd);
    REQUIRE(J.rows() == N);
    REQUIRE(J.cols() == NQ);
    Mat J_fd(N, NQ);
    const double h = 1e-6;
    for (int k = 0; k < NQ; ++k) {
      Vec qp = q, qm = q;
      qp[k] += h, qm[k] -= h;
      J_fd.col(k) = (tau(qp, qd, qdd) - tau(qm, qd, qdd)) / (2 * h);
    }
    CHECK(relative(J, J_fd) < 1e-6);
  }
}

void check_regressor_against_runtime(const HeaderFacts& facts, const RegressorFunctions& h) {
  const model::Model m = load(facts);
  REQUIRE(m.nq() == facts.nq);
  REQUIRE(m.nv() == facts.nv);
  const int N = facts.nv, P = h.num_parameters, B = h.num_base_parameters;
  REQUIRE(h.parameter_names != nullptr);
  REQUIRE(h.standard_parameters.size() == P);
  REQUIRE(h.base_parameters);
  REQUIRE(h.regressor);
  REQUIRE(h.base_regressor);
  std::mt19937 rng(2027);
  std::normal_distribution<double> normal;
  Vec pi_random(P);
  for (int k = 0; k < P; ++k) pi_random[k] = normal(rng);
  // The description's pi against the model as loaded (this checks standard_parameters), and a
  // random pi against the runtime model made from it.
  const Vec& pi0 = h.standard_parameters;
  RuntimeWithPi as_loaded{model::to_runtime(m), Vec::Zero(m.dof()), Vec::Zero(m.dof()), {}, {}};
  set_coupling(as_loaded, m);
  for (int k = 0; k < m.dof(); ++k) {
    as_loaded.viscous[k] = model::evaluate(m.joints[static_cast<std::size_t>(k)].viscous, m.defaults());
    as_loaded.coulomb[k] = model::evaluate(m.joints[static_cast<std::size_t>(k)].coulomb, m.defaults());
  }
  RuntimeWithPi random = runtime_with(m, h.parameter_names, P, pi_random);
  Data<double> data_loaded(as_loaded.rt), data_random(random.rt);
  const Vec beta0 = h.base_parameters(pi0), beta_random = h.base_parameters(pi_random);
  REQUIRE(beta0.size() == B);
  REQUIRE(beta_random.size() == B);
  std::uniform_real_distribution<double> rate(-2, 2), accel(-5, 5);
  double worst[4] = {};
  for (int s = 0; s < proof_states; ++s) {
    const Vec q = random_configuration(rng, facts.nq, m.floating_base);
    Vec qd(N), qdd(N);
    for (int k = 0; k < N; ++k) qd[k] = rate(rng), qdd[k] = accel(rng);
    const Mat Y = h.regressor(q, qd, qdd), Yb = h.base_regressor(q, qd, qdd);
    REQUIRE(Y.rows() == N);
    REQUIRE(Y.cols() == P);
    REQUIRE(Yb.rows() == N);
    REQUIRE(Yb.cols() == B);
    const Vec tau0 = runtime_torque(as_loaded, data_loaded, q, qd, qdd);
    const Vec tau_random = runtime_torque(random, data_random, q, qd, qdd);
    worst[0] = std::max(worst[0], rel_error(Vec(Y * pi0), tau0, 1e-9));
    worst[1] = std::max(worst[1], rel_error(Vec(Yb * beta0), tau0, 1e-9));
    worst[2] = std::max(worst[2], rel_error(Vec(Y * pi_random), tau_random, 1e-9));
    worst[3] = std::max(worst[3], rel_error(Vec(Yb * beta_random), tau_random, 1e-9));
  }
  const char* what[4] = {"Y pi0", "Y_b beta0", "Y pi_random", "Y_b beta_random"};
  for (int i = 0; i < 4; ++i) {
    const std::string quantity = what[i];  // a string: CAPTURE of a const char* shows the pointer
    CAPTURE(quantity);
    CHECK(worst[i] < 1e-10);
  }
}

}  // namespace eomgen::testing
