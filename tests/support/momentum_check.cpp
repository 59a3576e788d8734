// The checks of a header's momentum and contact functions (support/momentum_check.hpp).
#include "support/momentum_check.hpp"

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
#include "support/proof_states.hpp"

namespace eomgen::testing {

void check_momentum_functions(const HeaderFacts& facts, const MomentumFunctions& h) {
  using detail::relative;
  const int N = facts.nv;
  const model::Model m = detail::load(facts);
  REQUIRE(m.nv() == N);
  REQUIRE(h.center_of_mass_jacobian);
  REQUIRE(h.centroidal_momentum_matrix);
  REQUIRE(h.centroidal_momentum_bias);
  REQUIRE(h.contacts.size() == m.tips.size());
  const Model<double> rt = model::to_runtime(m);
  Data<double> data(rt);
  const double mass = total_mass(rt);
  REQUIRE(h.total_mass);
  CHECK(std::abs(h.total_mass() - mass) <= 1e-14 * std::max(mass, 1.0));
  constexpr double step = 1e-6;
  std::mt19937 rng(2031);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2, 2);
  const char* names[] = {"J_com",          "A_G",        "Adot_G qd",           "A_G linear = mass J_com",
                         "J_com qd (d/dt com)", "Adot_G qd (d/dt A_G qd)", "J_c", "J_c = R J_b",
                         "Jdot_c qd",      "Jdot_c qd (d/dt J_c qd)"};
  constexpr int count = sizeof(names) / sizeof(names[0]);
  double worst[count] = {};
  const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
  for (int s = 0; s < proof_states; ++s) {
    Vec q(facts.nq), qd(N);
    for (int k = 0; k < facts.nq; ++k) q[k] = angle(rng);
    if (facts.floating_base) q.segment<4>(3).normalize();
    for (int k = 0; k < N; ++k) qd[k] = rate(rng);
    const Vec q_plus = detail::moved(rt, q, step * qd), q_minus = detail::moved(rt, q, -step * qd);

    const Mat J_com = h.center_of_mass_jacobian(q), A_G = h.centroidal_momentum_matrix(q);
    const Vec bias = h.centroidal_momentum_bias(q, qd);
    Matrix3X<double> J3(3, N);
    Matrix6X<double> J6(6, N);
    center_of_mass_jacobian(rt, data, q, J3);
    at(0, relative(J_com, J3));
    centroidal_momentum_matrix(rt, data, q, J6);
    at(1, relative(A_G, J6));
    // A bias is a sum of terms of about |A| |qd|^2 that may cancel to zero (a Cartesian robot's
    // Adot_G qd is v_G x m v_G = 0): its error is relative to that size where it is larger.
    const auto bias_error = [&](const Vec& a, const Vec& b, const Mat& A) { return rel_error(a, b, std::max(1e-9, A.norm() * qd.squaredNorm())); };
    at(2, bias_error(bias, centroidal_momentum_bias(rt, data, q, qd), A_G));
    at(3, relative(A_G.bottomRows(3), Mat(mass * J_com)));
    const Vec com_rate = (center_of_mass(rt, data, q_plus) - center_of_mass(rt, data, q_minus)) / (2 * step);
    at(4, relative(Vec(J_com * qd), com_rate));
    at(5, bias_error(bias, Vec((h.centroidal_momentum_matrix(q_plus) - h.centroidal_momentum_matrix(q_minus)) * qd / (2 * step)), A_G));

    for (std::size_t t = 0; t < h.contacts.size(); ++t) {
      const MomentumFunctions::Contact& c = h.contacts[t];
      const int frame = static_cast<int>(t);
      const Mat J_c = c.jacobian(q);
      contact_jacobian(rt, data, q, J3, frame);
      at(6, relative(J_c, J3));
      body_jacobian(rt, data, q, J6, frame);
      at(7, relative(J_c, Mat(tip_pose(rt, data, q, frame).R * J6.bottomRows(3))));
      const Vec Jdot_qd = c.jacobian_dot_times_qd(q, qd);
      at(8, bias_error(Jdot_qd, contact_jacobian_dot_times_qd(rt, data, q, qd, frame), J_c));
      at(9, bias_error(Jdot_qd, Vec((c.jacobian(q_plus) - c.jacobian(q_minus)) * qd / (2 * step)), J_c));
    }
  }
  const double tolerance[count] = {1e-10, 1e-10, 1e-10, 1e-12, 1e-6, 1e-6, 1e-10, 1e-10, 1e-10, 1e-6};
  for (int i = 0; i < count; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    CHECK(worst[i] < tolerance[i]);
  }
}

}  // namespace eomgen::testing
