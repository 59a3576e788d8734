// The check of a header made with --regressor (tests/generated/header_test.cpp.in): regressor(q,
// qd, qdd) pi and base_regressor(q, qd, qdd) base_parameters(pi) against the runtime's
// Newton-Euler torque plus friction, for the description's pi (standard_parameters(), against
// the model as loaded) and for a random, non-physical pi (against the runtime model given that pi).
#pragma once

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check.hpp"

namespace eomgen::testing {

/// The runtime model of `m` with the standard parameters pi in the header's order: ten per body
/// (a floating base's first) about the origin of the description's link frame {j_i}, then the
/// joints' friction, named "joint.armature", "joint.viscous", "joint.coulomb". The runtime's link
/// frame is {j_i} moved to the description's centre of mass (SpatialInertia::transformed_by).
struct RuntimeWithPi {
  Model<double> rt;
  Eigen::VectorXd viscous, coulomb;  // per joint
};

inline RuntimeWithPi runtime_with(const model::Model& m, const char* const* names, int P, const Eigen::VectorXd& pi) {
  RuntimeWithPi out{model::to_runtime(m), Eigen::VectorXd::Zero(m.dof()), Eigen::VectorXd::Zero(m.dof())};
  out.rt.armature.setZero();
  const int bodies = m.dof() + (m.floating_base ? 1 : 0);
  REQUIRE(P >= 10 * bodies);
  for (int b = 0; b < bodies; ++b) {
    const int joint = m.floating_base ? b - 1 : b;
    const SpatialInertia<double> G = spatial_inertia_from_parameters<double>(pi.segment<10>(10 * b));
    if (joint >= 0) {
      const Eigen::Vector3d d = model::evaluate_vec3(m.joints[static_cast<std::size_t>(joint)].link.com, m.defaults());
      out.rt.G[static_cast<std::size_t>(joint)] = G.transformed_by({Eigen::Matrix3d::Identity(), d});
    } else {
      out.rt.G_base = G;
    }
  }
  for (int c = 10 * bodies; c < P; ++c) {
    const std::string name = names[c];
    const std::size_t dot = name.rfind('.');
    int joint = -1;
    for (int j = 0; j < m.dof(); ++j)
      if (m.joints[static_cast<std::size_t>(j)].name == name.substr(0, dot)) joint = j;
    REQUIRE_MESSAGE(joint >= 0, name);
    const std::string kind = name.substr(dot + 1);
    if (kind == "armature") out.rt.armature[joint] = pi[c];
    else if (kind == "viscous") out.viscous[joint] = pi[c];
    else if (kind == "coulomb") out.coulomb[joint] = pi[c];
    else FAIL("unknown parameter " << name);
  }
  return out;
}

/// tau of the runtime model with friction, at one state.
template <class Q, class V>
Eigen::VectorXd runtime_torque(RuntimeWithPi& r, Data<double>& data, const Q& q, const V& qd, const V& qdd) {
  Eigen::VectorXd tau = rnea(r.rt, data, q, qd, qdd);
  const auto ov = tau.size() - r.viscous.size();
  for (Eigen::Index k = 0; k < r.viscous.size(); ++k) {
    const double v = qd[ov + k];
    tau[ov + k] += r.viscous[k] * v + r.coulomb[k] * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
  }
  return tau;
}

/// `evaluate(q, qd, qdd)` gives {Y, Y_b}; pi0 = standard_parameters(); `base(pi)` = base_parameters(pi).
template <int NQ, int N, int P, int B, class F, class G>
void check_regressor_against_runtime(const std::string& robot, bool floating_base_option, const char* const* names,
                                     const Eigen::Matrix<double, P, 1>& pi0, G base, F evaluate) {
  description::LoadOptions options;
  options.floating_base = floating_base_option;
  const model::Model m = description::load(robot, options);
  REQUIRE(m.nq() == NQ);
  REQUIRE(m.nv() == N);
  std::mt19937 rng(2027);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, P, 1> pi_random;
  for (int k = 0; k < P; ++k) pi_random[k] = normal(rng);
  // The description's pi against the model as loaded (this checks standard_parameters), and a
  // random pi against the runtime model made from it.
  RuntimeWithPi as_loaded{model::to_runtime(m), Eigen::VectorXd::Zero(m.dof()), Eigen::VectorXd::Zero(m.dof())};
  for (int k = 0; k < m.dof(); ++k) {
    as_loaded.viscous[k] = model::evaluate(m.joints[static_cast<std::size_t>(k)].viscous, m.defaults());
    as_loaded.coulomb[k] = model::evaluate(m.joints[static_cast<std::size_t>(k)].coulomb, m.defaults());
  }
  RuntimeWithPi random = runtime_with(m, names, P, Eigen::VectorXd(pi_random));
  Data<double> data_loaded(as_loaded.rt), data_random(random.rt);
  const Eigen::Matrix<double, B, 1> beta0 = base(pi0), beta_random = base(pi_random);
  std::uniform_real_distribution<double> rate(-2, 2), accel(-5, 5);
  double worst[4] = {};
  for (int s = 0; s < 1000; ++s) {
    const Eigen::Matrix<double, NQ, 1> q = random_configuration<NQ>(rng, m.floating_base);
    Eigen::Matrix<double, N, 1> qd, qdd;
    for (int k = 0; k < N; ++k) qd[k] = rate(rng), qdd[k] = accel(rng);
    const auto [Y, Yb] = evaluate(q, qd, qdd);
    const Eigen::VectorXd tau0 = runtime_torque(as_loaded, data_loaded, q, qd, qdd);
    const Eigen::VectorXd tau_random = runtime_torque(random, data_random, q, qd, qdd);
    worst[0] = std::max(worst[0], rel_error(Eigen::VectorXd(Y * pi0), tau0, 1e-9));
    worst[1] = std::max(worst[1], rel_error(Eigen::VectorXd(Yb * beta0), tau0, 1e-9));
    worst[2] = std::max(worst[2], rel_error(Eigen::VectorXd(Y * pi_random), tau_random, 1e-9));
    worst[3] = std::max(worst[3], rel_error(Eigen::VectorXd(Yb * beta_random), tau_random, 1e-9));
  }
  const char* what[4] = {"Y pi0", "Y_b beta0", "Y pi_random", "Y_b beta_random"};
  for (int i = 0; i < 4; ++i) {
    CAPTURE(what[i]);
    CHECK(worst[i] < 1e-10);
  }
}

}  // namespace eomgen::testing
