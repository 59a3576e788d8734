// The checks every generated header goes through (tests/generated/header_test.cpp.in): its
// functions against the runtime (RNEA, CRBA, ABA, ...) on the model loaded from the same
// description, and its autodiff instantiation against central differences.
#pragma once

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"

namespace eomgen::testing {

template <int N>
struct HeaderValues {
  Eigen::Matrix<double, N, N> M, C;
  Eigen::Matrix<double, N, 1> c, g, tau, qdd, friction;
  std::vector<Eigen::Matrix<double, N, 1>> tip;  // J_b^T F_tip at each tip frame
  double K = 0, P = 0;
};

/// {f(0), f(1), ..., f(Frames - 1)}, each k an std::integral_constant, for a header function
/// templated on the tip frame.
template <class F, int... K>
auto each_frame(F f, std::integer_sequence<int, K...>) {
  using T = decltype(f(std::integral_constant<int, 0>{}));
  return std::vector<T>{T(f(std::integral_constant<int, K>{}))...};
}
template <int Frames, class F>
auto each_frame(F f) {
  return each_frame(f, std::make_integer_sequence<int, Frames>{});
}

/// ||a - b|| / ||b||, floored at 1e-9 so that an exact zero compares absolutely.
template <class A, class B>
double relative(const A& a, const B& b) {
  return rel_error(a, b, 1e-9);
}

/// True if M is singular: a pivot of its LDL^T below 1e-12 of its largest diagonal entry (as the
/// generator decides it; M is positive semi-definite, so a vanishing pivot's column is dropped).
template <int N>
bool is_singular(Eigen::Matrix<double, N, N> A) {
  const double scale = A.diagonal().cwiseAbs().maxCoeff();
  bool singular = false;
  for (int j = 0; j < N; ++j) {
    const double d = A(j, j);
    if (!(std::abs(d) > 1e-12 * scale)) {
      singular = true;
      continue;
    }
    for (int i = j + 1; i < N; ++i)
      for (int k = j + 1; k <= i; ++k) A(i, k) -= A(i, j) * A(k, j) / d;
  }
  return singular;
}

/// A random configuration: angles for every entry, a floating base's quaternion made unit.
template <int NQ, class Rng>
Eigen::Matrix<double, NQ, 1> random_configuration(Rng& rng, bool floating) {
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  Eigen::Matrix<double, NQ, 1> q;
  for (int k = 0; k < NQ; ++k) q[k] = angle(rng);
  if (floating) q.template segment<4>(3).normalize();
  return q;
}

/// Compares `evaluate` (the header's functions at one state) with the runtime on 1,000 seeded
/// random states; `robot` is the description the header came from, loaded with --floating-base
/// when `floating_base_option` (a URDF); `floating_base` is the header's word.
/// NQ and N: the sizes of q and of qd (N = NQ but with a floating base, which has no C).
/// Where M is singular, forward dynamics is not defined: a header without forward_dynamics
/// (`has_forward_dynamics` false) must have M singular at every state, and qdd is compared only
/// where M is regular -- at every state when the header says nothing about a singular M.
template <int NQ, int N, class F>
void check_header_against_runtime(const std::string& robot, bool floating_base_option, bool floating_base, bool has_friction,
                                  bool has_forward_dynamics, bool says_singular, F evaluate) {
  description::LoadOptions options;
  options.floating_base = floating_base_option;
  const model::Model m = description::load(robot, options);
  REQUIRE(m.nq() == NQ);
  REQUIRE(m.nv() == N);
  REQUIRE(m.floating_base == floating_base);
  const int ov = N - m.dof();
  const Model<double> rt = model::to_runtime(m);
  Data<double> data(rt);
  Eigen::Matrix<double, N, 1> viscous, coulomb;
  viscous.setZero(), coulomb.setZero();
  for (int k = 0; k < m.dof(); ++k) {
    viscous[ov + k] = model::evaluate(m.joints[k].viscous, m.defaults());
    coulomb[ov + k] = model::evaluate(m.joints[k].coulomb, m.defaults());
  }
  CHECK(has_friction == (viscous.norm() + coulomb.norm() > 0));
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> rate(-2, 2), accel(-5, 5), wrench(-10, 10);
  double worst[10] = {};
  int singular_states = 0;
  const char* names[10] = {"M", "c", "C", "g", "tau", "qdd", "K", "P", "friction", "J^T F_tip"};
  for (int s = 0; s < 1000; ++s) {
    const Eigen::Matrix<double, NQ, 1> q = random_configuration<NQ>(rng, floating_base);
    Eigen::Matrix<double, N, 1> qd, qdd, tau;
    Eigen::Matrix<double, 6, 1> F_tip;
    for (int k = 0; k < N; ++k) qd[k] = rate(rng), qdd[k] = accel(rng), tau[k] = 10 * accel(rng);
    for (int k = 0; k < 6; ++k) F_tip[k] = wrench(rng);
    const HeaderValues<N> v = evaluate(q, qd, qdd, tau, F_tip);
    Eigen::Matrix<double, N, 1> friction;
    for (int k = 0; k < N; ++k) friction[k] = viscous[k] * qd[k] + coulomb[k] * (qd[k] > 0 ? 1.0 : (qd[k] < 0 ? -1.0 : 0.0));
    const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
    const Eigen::Matrix<double, N, N> M = crba(rt, data, q);
    at(0, relative(v.M, M));
    at(1, relative(v.c, coriolis_vector(rt, data, q, qd)));
    if (!floating_base) at(2, relative(v.C, coriolis_matrix(rt, data, q, qd)));
    at(3, relative(v.g, gravity_vector(rt, data, q)));
    at(4, relative(v.tau, rnea(rt, data, q, qd, qdd) + friction));
    const bool singular = is_singular<N>(M);
    singular_states += singular ? 1 : 0;
    if (has_forward_dynamics && !singular) {
      const Eigen::Matrix<double, N, 1> driving = tau - friction;
      at(5, relative(v.qdd, aba(rt, data, q, qd, driving)));
    }
    const double K = kinetic_energy(rt, data, q, qd), P = potential_energy(rt, data, q);
    at(6, std::abs(v.K - K) / std::max(std::abs(K), 1e-9));
    at(7, std::abs(v.P - P) / std::max(std::abs(P), 1e-9));
    at(8, relative(v.friction, friction));
    REQUIRE(v.tip.size() == m.tips.size());
    for (std::size_t t = 0; t < v.tip.size(); ++t)
      at(9, relative(v.tip[t], tip_wrench_torque(rt, data, q, F_tip, static_cast<int>(t))));
  }
  // The header's word on M against the runtime's M: regular everywhere, or singular everywhere.
  CHECK(singular_states == (says_singular ? 1000 : 0));
  if (!has_forward_dynamics) CHECK(says_singular);
  for (int i = 0; i < 10; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    CHECK(worst[i] < 1e-10);
  }
}

/// d tau/d q by the autodiff instantiation against central differences of the double one (q has
/// NQ entries, tau N; a floating base's quaternion is differentiated as four free numbers).
template <int NQ, int N, class FAD, class F>
void check_header_autodiff(FAD tau_ad, F tau) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, NQ, 1>>;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int s = 0; s < 5; ++s) {
    Eigen::Matrix<double, NQ, 1> q;
    Eigen::Matrix<double, N, 1> qd, qdd;
    for (int k = 0; k < NQ; ++k) q[k] = u(rng);
    for (int k = 0; k < N; ++k) qd[k] = u(rng), qdd[k] = u(rng);
    Eigen::Matrix<AD, NQ, 1> q_ad;
    Eigen::Matrix<AD, N, 1> qd_ad, qdd_ad;
    for (int k = 0; k < NQ; ++k) q_ad[k] = AD(q[k], NQ, k);
    for (int k = 0; k < N; ++k) {
      qd_ad[k] = AD(qd[k], Eigen::Matrix<double, NQ, 1>::Zero());
      qdd_ad[k] = AD(qdd[k], Eigen::Matrix<double, NQ, 1>::Zero());
    }
    const Eigen::Matrix<AD, N, 1> t = tau_ad(q_ad, qd_ad, qdd_ad);
    Eigen::Matrix<double, N, NQ> J, J_fd;
    const double h = 1e-6;
    for (int k = 0; k < NQ; ++k) {
      for (int r = 0; r < N; ++r) J(r, k) = t[r].derivatives()[k];
      Eigen::Matrix<double, NQ, 1> qp = q, qm = q;
      qp[k] += h, qm[k] -= h;
      J_fd.col(k) = (tau(qp, qd, qdd) - tau(qm, qd, qdd)) / (2 * h);
    }
    CHECK(relative(J, J_fd) < 1e-6);
  }
}

}  // namespace eomgen::testing
