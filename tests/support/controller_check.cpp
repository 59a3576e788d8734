// The checks of a header's functions for a controller (support/controller_check.hpp).
#include "support/controller_check.hpp"

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/autodiff_model.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
#include "support/proof_states.hpp"

namespace eomgen::testing {

namespace {

using detail::relative;

constexpr double step = 1e-6;  // central differences

/// (omega, v) of the 4 x 4 twist matrix X = [omega]_x, v.
Vec twist_of(const Mat& X) {
  Vec V(6);
  V << X(2, 1), X(0, 2), X(1, 0), X(0, 3), X(1, 3), X(2, 3);
  return V;
}

}  // namespace

void check_controller_functions(const HeaderFacts& facts, const HeaderFunctions& header, const ControllerFunctions& h) {
  const int N = facts.nv;
  const model::Model m = detail::load(facts);
  REQUIRE(m.nv() == N);
  REQUIRE(h.nonlinear_effects);
  REQUIRE(h.dynamics_terms);
  REQUIRE(h.inverse_dynamics_derivatives);
  REQUIRE(static_cast<bool>(h.forward_dynamics_derivatives) == facts.has_forward_dynamics);
  REQUIRE(h.tips.size() == m.tips.size());
  REQUIRE(h.inverse_dynamics_float);
  const Model<double> rt = model::to_runtime(m);
  Data<double> data(rt);
  const detail::Friction friction = detail::friction_of(m);
  const Vec viscous = friction.viscous_rates();
  const auto tau_of = [&](const Vec& q, const Vec& qd, const Vec& qdd) { return Vec(rnea(rt, data, q, qd, qdd) + friction(qd)); };
  const auto qdd_of = [&](const Vec& q, const Vec& qd, const Vec& tau) { return Vec(aba(rt, data, q, qd, Vec(tau - friction(qd)))); };
  // {d tau/d q, d tau/d qd} at (q, qd, qdd), from the runtime's rnea alone. In q, by the
  // fourth-order central difference with a step of 1e-3 (truncation and rounding both about
  // 1e-12); in qd, by a central difference with a step of 1, exact but for rounding because tau
  // is quadratic in qd, plus the viscous friction (the sign term's derivative is zero, and a
  // step of 1 would cross its jump).
  const auto differences = [&](const Vec& q, const Vec& qd, const Vec& qdd) {
    const auto f = [&](const Vec& q_at, const Vec& qd_at) { return Vec(rnea(rt, data, q_at, qd_at, qdd)); };
    Mat dq(N, N), dqd(N, N);
    const double dx = 1e-3;
    for (int k = 0; k < N; ++k) {
      const Vec e = dx * Vec::Unit(N, k);
      dq.col(k) = (8 * (f(detail::moved(rt, q, e), qd) - f(detail::moved(rt, q, -e), qd)) - (f(detail::moved(rt, q, 2 * e), qd) - f(detail::moved(rt, q, -2 * e), qd))) / (12 * dx);
      const Vec unit = Vec::Unit(N, k);
      dqd.col(k) = (f(q, Vec(qd + unit)) - f(q, Vec(qd - unit))) / 2;
      dqd(k, k) += viscous[k];
    }
    return std::pair{dq, dqd};
  };

  // The runtime at an autodiff scalar, for a fixed base of at most max_ad_joints joints (q and qd
  // seeded together; a floating base's quaternion is not its tangent space, which the differences
  // above take).
  constexpr int max_ad_joints = 16;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2 * max_ad_joints, 1>>;
  std::optional<Model<AD>> model_ad;
  std::optional<Data<AD>> data_ad;
  if (!facts.floating_base && N <= max_ad_joints) {
    model_ad = cast_model<AD>(rt);
    data_ad.emplace(*model_ad);
  }
  int autodiff_states = 0;
  std::mt19937 rng(2028);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2, 2), accel(-5, 5), wrench(-10, 10);
  const char* names[] = {"nonlinear_effects", "dynamics_terms",   "dtau_dq",         "dtau_dqd",      "dqdd_dq",
                         "dqdd_dqd",          "dqdd_dtau",        "tip_pose",        "body_jacobian", "J_b^T F",
                         "space_jacobian",    "J_s = Ad_T J_b",   "J_b qd (d/dt T)", "Jdot_b qd",     "float tau",
                         "dqdd_dtau (aba)",   "dtau (autodiff rnea)"};
  constexpr int count = sizeof(names) / sizeof(names[0]);
  double worst[count] = {};
  const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
  for (int s = 0; s < proof_states; ++s) {
    Vec q(facts.nq), qd(N), qdd(N), tau(N), F(6);
    for (int k = 0; k < facts.nq; ++k) q[k] = angle(rng);
    if (facts.floating_base) q.segment<4>(3).normalize();
    for (int k = 0; k < N; ++k) qd[k] = rate(rng), qdd[k] = accel(rng), tau[k] = 10 * accel(rng);
    for (int k = 0; k < 6; ++k) F[k] = wrench(rng);

    // float: q's rounding moves tau by about |dtau/dq| 1e-7, so the comparison is against double
    // at q rounded to float too.
    const Vec q_float = q.cast<float>().cast<double>(), qd_float = qd.cast<float>().cast<double>(),
              qdd_float = qdd.cast<float>().cast<double>();
    at(14, relative(h.inverse_dynamics_float(q, qd, qdd), header.inverse_dynamics(q_float, qd_float, qdd_float)));
    const Vec h_q = h.nonlinear_effects(q, qd);
    at(0, relative(h_q, tau_of(q, qd, Vec::Zero(N))));
    const auto [M, h_terms] = h.dynamics_terms(q, qd);
    at(1, std::max(rel_error(M, header.mass_matrix(q), 1e-9), rel_error(h_terms, h_q, 1e-9)));

    const auto [dtau_dq, dtau_dqd] = h.inverse_dynamics_derivatives(q, qd, qdd);
    const auto [tq, tqd] = differences(q, qd, qdd);
    at(2, relative(dtau_dq, tq));
    at(3, relative(dtau_dqd, tqd));
    // And against the runtime's rnea at an autodiff scalar (exact), on every 20th state.
    if (model_ad && s % 20 == 0) {
      VectorX<AD> q_ad(N), qd_ad(N);
      for (int k = 0; k < N; ++k) q_ad[k] = AD(q[k], AD::DerType::Unit(k)), qd_ad[k] = AD(qd[k], AD::DerType::Unit(N + k));
      const VectorX<AD> tau_ad = rnea(*model_ad, *data_ad, q_ad, qd_ad, qdd.cast<AD>());
      Mat ad_q(N, N), ad_qd(N, N);
      for (int r = 0; r < N; ++r)
        for (int k = 0; k < N; ++k) ad_q(r, k) = tau_ad[r].derivatives()[k], ad_qd(r, k) = tau_ad[r].derivatives()[N + k];
      ad_qd.diagonal() += viscous;
      at(16, std::max(relative(dtau_dq, ad_q), relative(dtau_dqd, ad_qd)));
      ++autodiff_states;
    }
    if (facts.has_forward_dynamics && !facts.mass_matrix_singular) {
      // d qdd/d x = -M^-1 d tau/d x at qdd = aba(q, qd, tau), with rnea's differences there: aba's
      // own central differences divide the rounding of qdd, large where M is ill-conditioned
      // (the Jaco's light wrist), by the step.
      const auto [dqdd_dq, dqdd_dqd, dqdd_dtau] = h.forward_dynamics_derivatives(q, qd, tau);
      const Mat M_inv = crba(rt, data, q).inverse();
      const Vec qdd_aba = qdd_of(q, qd, tau);
      const auto [rq, rqd] = differences(q, qd, qdd_aba);
      at(4, relative(dqdd_dq, Mat(-M_inv * rq)));
      at(5, relative(dqdd_dqd, Mat(-M_inv * rqd)));
      at(6, relative(dqdd_dtau, M_inv));
      // And against aba's central differences in tau (qdd is linear in tau: exact but for rounding).
      Mat aba_tau(N, N);
      for (int k = 0; k < N; ++k) {
        const Vec e = step * Vec::Unit(N, k);
        aba_tau.col(k) = (qdd_of(q, qd, Vec(tau + e)) - qdd_of(q, qd, Vec(tau - e))) / (2 * step);
      }
      at(15, relative(dqdd_dtau, aba_tau));
    }

    for (std::size_t t = 0; t < h.tips.size(); ++t) {
      const ControllerFunctions::Tip& tip = h.tips[t];
      const int frame = static_cast<int>(t);
      const Mat T = tip.pose(q), J_b = tip.body_jacobian(q), J_s = tip.space_jacobian(q);
      at(7, relative(T, tip_pose(rt, data, q, frame).matrix()));
      Matrix6X<double> J(6, N);
      body_jacobian(rt, data, q, J, frame);
      at(8, relative(J_b, J));
      at(9, relative(Vec(J_b.transpose() * F), tip.wrench_torque(q, F)));
      space_jacobian(rt, data, q, J, frame);
      at(10, relative(J_s, J));
      const Transform<double> T_0tip{T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
      at(11, relative(J_s, Mat(T_0tip.adjoint() * J_b)));
      // Along qd: T^-1 dT/dt is the body twist J_b qd; d/dt J_b(q) qd is Jdot_b qd.
      const Vec q_plus = detail::moved(rt, q, step * qd), q_minus = detail::moved(rt, q, -step * qd);
      const Mat dT = (tip.pose(q_plus) - tip.pose(q_minus)) / (2 * step);
      at(12, relative(Vec(J_b * qd), twist_of(T.inverse() * dT)));
      const Vec Jdot_qd = (tip.body_jacobian(q_plus) - tip.body_jacobian(q_minus)) * qd / (2 * step);
      at(13, relative(tip.body_jacobian_dot_times_qd(q, qd), Jdot_qd));
    }
  }
  const double tolerance[count] = {1e-10, 1e-12, 1e-6, 1e-6, 1e-6, 1e-6, 1e-10, 1e-10, 1e-10, 1e-10, 1e-10, 1e-10, 1e-6, 1e-6, 1e-3, 1e-6, 1e-10};
  CHECK(autodiff_states == (model_ad ? (proof_states + 19) / 20 : 0));  // every 20th state
  for (int i = 0; i < count; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    CHECK(worst[i] < tolerance[i]);
  }
  MESSAGE("worst relative errors: dtau_dq " << worst[2] << ", dtau_dqd " << worst[3] << ", dqdd_dq " << worst[4] << ", dqdd_dqd "
                                             << worst[5] << ", dqdd_dtau " << worst[6] << ", Jdot_b qd " << worst[13]
                                             << ", dtau against autodiff rnea " << worst[16]);

  // The limits as the description gives them, infinite where it does not: the independent joints'.
  const double infinity = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) REQUIRE(h.limits[i].size() == static_cast<std::size_t>(m.coordinates()));
  for (int k = 0; k < m.coordinates(); ++k) {
    const model::Limits& l = m.joints[static_cast<std::size_t>(m.independent_joint(k))].limits;
    const std::optional<GiNaC::ex>* given[4] = {&l.lower, &l.upper, &l.velocity, &l.effort};
    for (int i = 0; i < 4; ++i) {
      CAPTURE(k);
      CAPTURE(i);
      const double expected = *given[i] ? model::evaluate(**given[i], m.defaults()) : (i == 0 ? -infinity : infinity);
      CHECK(h.limits[i][static_cast<std::size_t>(k)] == expected);
    }
  }
}

}  // namespace eomgen::testing
