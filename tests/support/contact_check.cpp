// The checks of a header's contact functions (support/contact_check.hpp).
#include "support/contact_check.hpp"

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

#include "eomgen/contact.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
#include "support/proof_states.hpp"

namespace eomgen::testing {

namespace {

/// The matrix that sums a force of 3 rows per listed frame into 3 rows per tip frame.
Mat summed(const std::vector<int>& frames, std::size_t tips) {
  Mat S = Mat::Zero(3 * static_cast<Eigen::Index>(tips), 3 * static_cast<Eigen::Index>(frames.size()));
  for (std::size_t k = 0; k < frames.size(); ++k)
    S.block(3 * frames[k], 3 * static_cast<Eigen::Index>(k), 3, 3).setIdentity();
  return S;
}

}  // namespace

void check_contact_functions(const HeaderFacts& facts, const ContactFunctions& h) {
  using detail::relative;
  const int N = facts.nv;
  const model::Model m = detail::load(facts);
  REQUIRE(m.nv() == N);
  REQUIRE(h.inertia.size() == m.tips.size());
  REQUIRE(h.inertia_inverse.size() == m.tips.size());
  REQUIRE(!h.lists.empty());
  const Model<double> rt = model::to_runtime(m);
  Data<double> data(rt);
  const detail::Friction friction = detail::friction_of(m);
  std::mt19937 rng(2033);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2, 2), torque(-20, 20);
  const char* names[] = {"qdd",        "lambda",      "M qdd + h - tau - J^T lambda", "J qdd + Jdot qd + 2 alpha J qd",
                         "qd_plus",    "impulse",     "M dqd - J^T impulse",          "J qd_plus + e J qd_minus",
                         "Lambda^-1",  "Lambda",      "Lambda Lambda^-1 - I"};
  constexpr int count = sizeof(names) / sizeof(names[0]);
  double worst[count] = {};
  const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
  int regular = 0;
  for (int s = 0; s < proof_states; ++s) {
    Vec q(facts.nq), qd(N), tau(N);
    for (int k = 0; k < facts.nq; ++k) q[k] = angle(rng);
    if (facts.floating_base) q.segment<4>(3).normalize();
    for (int k = 0; k < N; ++k) qd[k] = rate(rng), tau[k] = torque(rng);
    const Mat M = h.mass_matrix(q);
    const Vec nle = h.nonlinear_effects(q, qd);
    const double alpha = s % 2 ? 5.0 : 0.0, e = s % 2 ? 0.5 : 0.0;
    for (const ContactFunctions::Frames& list : h.lists) {
      const Eigen::Index nc = 3 * static_cast<Eigen::Index>(list.frames.size());
      Mat J(nc, N);
      Vec gamma(nc);
      for (std::size_t k = 0; k < list.frames.size(); ++k) {
        const auto f = static_cast<std::size_t>(list.frames[k]);
        J.middleRows(3 * static_cast<Eigen::Index>(k), 3) = h.jacobian[f](q);
        gamma.segment(3 * static_cast<Eigen::Index>(k), 3) = h.jacobian_dot_times_qd[f](q, qd);
      }
      const Eigen::VectorXi frames = Eigen::Map<const Eigen::VectorXi>(list.frames.data(), static_cast<Eigen::Index>(list.frames.size()));
      const auto [qdd, lambda] = list.forward(q, qd, tau, alpha);
      Vec qdd_rt(N), lambda_rt(nc);
      // The runtime's h has no friction: the header's takes it from tau.
      contact_forward_dynamics(rt, data, q, qd, Vec(tau - friction(qd)), frames, qdd_rt, lambda_rt, alpha);
      // A frame listed twice: how its force splits between the two listings carries roundoff over
      // the damping (1e-4 relatively); their sum is the force.
      const Mat per_frame = summed(list.frames, m.tips.size());
      at(0, relative(qdd, qdd_rt));
      at(1, relative(Vec(per_frame * lambda), Vec(per_frame * lambda_rt)));
      at(2, rel_error(Vec(M * qdd + nle - tau - J.transpose() * lambda), Vec::Zero(N), M.norm() * qdd.norm() + tau.norm() + nle.norm()));
      if (nc) {
        const Vec residual = J * qdd + gamma + 2 * alpha * (J * qd);
        at(3, rel_error(residual, Vec::Zero(nc), J.norm() * qdd.norm() + gamma.norm() + 2 * alpha * J.norm() * qd.norm()));
      }
      const auto [qd_plus, impulse] = list.impulse(q, qd, e);
      Vec qd_plus_rt(N), impulse_rt(nc);
      impulse_dynamics(rt, data, q, qd, e, frames, qd_plus_rt, impulse_rt);
      at(4, relative(qd_plus, qd_plus_rt));
      at(5, relative(Vec(per_frame * impulse), Vec(per_frame * impulse_rt)));
      at(6, rel_error(Vec(M * (qd_plus - qd) - J.transpose() * impulse), Vec::Zero(N), M.norm() * qd.norm()));
      if (nc) at(7, rel_error(Vec(J * qd_plus + e * (J * qd)), Vec::Zero(nc), J.norm() * qd.norm()));
    }
    for (std::size_t t = 0; t < m.tips.size(); ++t) {
      Mat6<double> Linv_rt, Lambda_rt;
      operational_space_inertia_inverse(rt, data, q, static_cast<int>(t), Linv_rt);
      operational_space_inertia(rt, data, q, static_cast<int>(t), Lambda_rt);
      const Mat Linv = h.inertia_inverse[t](q), Lambda = h.inertia[t](q);
      at(8, relative(Linv, Linv_rt));
      at(9, relative(Lambda, Lambda_rt));
      const Eigen::SelfAdjointEigenSolver<Mat6<double>> eigen(Linv_rt, Eigen::EigenvaluesOnly);
      if (eigen.eigenvalues()[0] > 1e-6 * eigen.eigenvalues()[5]) {
        ++regular;
        at(10, rel_error(Mat(Lambda * Linv), Mat(Mat::Identity(6, 6)), 1.0));
      }
    }
  }
  MESSAGE(regular << " of " << proof_states * static_cast<int>(m.tips.size()) << " tip states with a regular Lambda^-1");
  const double tolerance[count] = {1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-10, 1e-8, 1e-8};
  std::string figures;
  for (int i = 0; i < count; ++i) {
    char text[32];
    std::snprintf(text, sizeof text, " %.1e", worst[i]);
    figures += std::string(i ? ", " : "") + names[i] + text;
  }
  MESSAGE("worst relative errors: " << figures);
  for (int i = 0; i < count; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    CHECK(worst[i] < tolerance[i]);
  }
}

}  // namespace eomgen::testing
