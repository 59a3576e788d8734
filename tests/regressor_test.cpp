// The dynamic regressor against RNEA: Y pi = rnea - armature qdd at random states, for the model's
// own parameters and for random non-physical ones, on a chain, trees and floating bases; the
// order of pi and its round trips; Y's zeros on a tree, and the one parameter of a first link
// that turns about the vertical.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "support/checks.hpp"
#include "support/properties.hpp"
#include "support/robots.hpp"

using namespace eomgen;
using namespace eomgen::testing;

namespace {

using Vec10d = Vec10<double>;

const std::vector<int> branches = {-1, 0, 1, 0, 3, 4, -1, 6, 7};  // two branches, the first forked

Model<double> floating_tree() {
  std::mt19937 rng(5);
  auto model = with_floating_base(random_tree(branches, 4), random_inertia(rng));
  model.name = "tree9_floating";
  return model;
}

/// The robots of the Y pi test, each with a random armature, which Y must leave out.
std::vector<Model<double>> regressor_robots() {
  std::vector<Model<double>> robots = {random_chain(7, 11), ur5(),         random_tree(branches, 3), two_arm(),
                                       floating_tree(),     quadruped(true), floating_ur5(),          free_body()};
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> armature(0.01, 0.5);
  for (auto& model : robots)
    for (int i = 0; i < model.joints(); ++i) model.armature[i] = armature(rng);
  return robots;
}

/// armature .* qdd over the joints (zero in a floating base's six rows).
VecX armature_torque(const Model<double>& model, const VecX& qdd) {
  VecX tau = VecX::Zero(model.nv());
  tau.tail(model.joints()) = model.armature.cwiseProduct(qdd.tail(model.joints()));
  return tau;
}

}  // namespace

TEST_CASE("body regressor: A(V, Vd) pi = G Vd - ad_V^T G V for any pi") {
  std::mt19937 rng(1);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec10d pi = random_state(rng, 10, 2.0);
    const SpatialInertia<double> G = spatial_inertia_from_parameters(pi);
    const Vec6d V = random_state(rng, 6, 2.0), Vd = random_state(rng, 6, 5.0);
    const Vec6d F = G * Vd - ad_transpose<double>(V, G * V);
    worst = std::max(worst, rel_error(body_regressor<double>(V, Vd) * pi, F));
  }
  CHECK(worst < 1e-14);
}

TEST_CASE("Y pi = rnea - armature qdd for the model's pi and for random non-physical pi") {
  for (const auto& model : regressor_robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Model<double> other = model;  // the same robot, its parameters drawn anew at every state
    Data<double> other_data(other);
    const VecX pi = inertial_parameters(model);
    std::mt19937 rng(101);
    double worst_own = 0, worst_random = 0;
    for (int k = 0; k < 250; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 5.0);
      const MatX Y = regressor(model, data, q, qd, qdd);
      REQUIRE(Y.rows() == n);
      REQUIRE(Y.cols() == 10 * model.bodies());
      const VecX tau = rnea(model, data, q, qd, qdd) - armature_torque(model, qdd);
      worst_own = std::max(worst_own, rel_error(Y * pi, tau));
      // Entries of either sign and any size: masses below zero, inertias that break the triangle
      // inequality, first moments far outside any body.
      const VecX pi_random = random_state(rng, 10 * model.bodies(), 2.0);
      set_inertial_parameters(other, pi_random);
      const VecX tau_random = rnea(other, other_data, q, qd, qdd) - armature_torque(other, qdd);
      worst_random = std::max(worst_random, rel_error(Y * pi_random, tau_random));
    }
    CHECK(worst_own < 1e-12);
    CHECK(worst_random < 1e-12);
  }
}

TEST_CASE("inertial parameters: Pinocchio's order, and round trips through SpatialInertia and the Model") {
  const SpatialInertia<double> G{2.5, Vec3d(0.1, -0.2, 0.3), inertia_tensor(1, 2, 4, 3, 5, 6)};
  Vec10d expected;
  expected << 2.5, 0.1, -0.2, 0.3, 1, 2, 3, 4, 5, 6;  // m, h, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz
  CHECK(inertial_parameters(G) == expected);
  const SpatialInertia<double> back = spatial_inertia_from_parameters(expected);
  CHECK(back.m == G.m);
  CHECK(back.h == G.h);
  CHECK(back.I == G.I);

  std::mt19937 rng(2);
  const Vec10d pi = random_state(rng, 10, 3.0);
  CHECK(inertial_parameters(spatial_inertia_from_parameters(pi)) == pi);
  const SpatialInertia<double> from_pi = spatial_inertia_from_parameters(pi);
  CHECK(from_pi.I == from_pi.I.transpose());

  // The floating base's block first, then the links in joint order.
  Model<double> model = quadruped(true);
  const VecX pi_model = inertial_parameters(model);
  REQUIRE(pi_model.size() == 10 * 13);
  CHECK(pi_model.head<10>() == inertial_parameters(model.G_base));
  for (int i = 0; i < model.joints(); ++i) CHECK(pi_model.segment<10>(10 + 10 * i) == inertial_parameters(model.G[i]));
  CHECK(pi_model[0] == 6.0);   // the trunk
  CHECK(pi_model[10] == 0.6);  // the front left hip

  const VecX pi_random = random_state(rng, 10 * model.bodies(), 3.0);
  set_inertial_parameters(model, pi_random);
  CHECK(inertial_parameters(model) == pi_random);
  CHECK(model.G_base.m == pi_random[0]);
  CHECK(model.G[11].I(2, 2) == pi_random[10 * 13 - 1]);

  CHECK_THROWS_WITH_AS(set_inertial_parameters(model, VecX::Zero(10 * 12)),  // no base block
                       "set_inertial_parameters: pi has 120 entries, expected 10 per body = 130", std::invalid_argument);
  CHECK_THROWS_WITH_AS(set_inertial_parameters(model, VecX::Zero(10 * 13 + 1)),
                       "set_inertial_parameters: pi has 131 entries, expected 10 per body = 130", std::invalid_argument);
  CHECK(inertial_parameters(model) == pi_random);  // left as it was
}

TEST_CASE("on a tree, link j's block is zero in the rows of joints off its path to the base, not on it") {
  for (const auto& model : {random_tree(branches, 3), two_arm(), floating_tree()}) {
    CAPTURE(model.name);
    const int n = model.nv(), ov = model.v_offset(), ob = model.floating ? 10 : 0;
    Data<double> data(model);
    std::mt19937 rng(31);
    for (int k = 0; k < 20; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 5.0);
      const MatX Y = regressor(model, data, q, qd, qdd);
      for (int j = 0; j < model.joints(); ++j) {
        std::vector<bool> on_path(static_cast<std::size_t>(model.joints()), false);
        for (int i = j; i >= 0; i = model.parent[static_cast<std::size_t>(i)]) on_path[static_cast<std::size_t>(i)] = true;
        for (int i = 0; i < model.joints(); ++i) {
          CAPTURE(i);
          CAPTURE(j);
          const double block = Y.block(ov + i, ob + 10 * j, 1, 10).norm();
          if (on_path[static_cast<std::size_t>(i)])
            CHECK(block > 1e-6);
          else
            CHECK(block == 0.0);
        }
        if (model.floating) CHECK(Y.block(0, ob + 10 * j, 6, 10).norm() > 1e-6);
      }
      if (model.floating) CHECK(Y.block(6, 0, model.joints(), 10).norm() == 0.0);  // the base's block
    }
  }
}

TEST_CASE("a first link turning about the vertical through its frame's origin shows only I_zz, times qdd_1") {
  // A random chain whose first joint is replaced: it turns about z of {0}, along gravity, and
  // {1} sits on that axis, turned about it at home. Then V_1 = (0, 0, qd_1, 0, 0, 0), the linear
  // acceleration is gravity's, along the axis, and joint 1 feels only I_zz qdd_1 of link 1.
  const Model<double> random = random_chain(5, 21);
  std::vector<Transform<double>> M = random.M;
  std::vector<Vec6d> A = random.A;
  M[0] = {exp_so3<double>(Vec3d::UnitZ(), 0.7), Vec3d(0, 0, -0.3)};
  A[0] = screw(0, 0, 1, 0, 0, 0);
  const Model<double> model = make_model<double>(M, A, random.G, random.tips[0].M, Vec3d(0, 0, -9.81));
  const int n = model.nv();
  Data<double> data(model);
  std::mt19937 rng(41);
  double worst_zero = 0, worst_izz = 0;
  for (int k = 0; k < 200; ++k) {
    const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), qdd = random_state(rng, n, 5.0);
    const MatX Y = regressor(model, data, q, qd, qdd);
    worst_zero = std::max(worst_zero, Y.block(0, 0, n, 9).norm() / Y.norm());
    worst_izz = std::max(worst_izz, std::abs(Y(0, 9) - qdd[0]) + Y.block(1, 9, n - 1, 1).norm());
    // The other links' masses do matter at joint 1.
    for (int j = 1; j < model.joints(); ++j) CHECK(Y.block(0, 10 * j, 1, 10).norm() > 1e-6);
  }
  CHECK(worst_zero < 1e-15);
  CHECK(worst_izz < 1e-14);
}

TEST_CASE("the regressor in float: Y pi = rnea within float's precision") {
  using Vec3f = Vec3<float>;
  const auto link = [](float m) { return SpatialInertia<float>::from_com(m, Vec3f(0.1f, 0.0f, 0.05f), Mat3<float>::Identity() * 0.02f * m); };
  Vec6<float> A1, A2;
  A1 << 0, 0, 1, 0, 0, 0;
  A2 << 0, 1, 0, 0, 0, 0.1f;
  const Model<float> model =
      make_model<float>({{Mat3<float>::Identity(), Vec3f(0, 0, -0.3f)}, {Mat3<float>::Identity(), Vec3f(-0.4f, 0, 0)}},
                        {A1, A2}, {link(2.0f), link(1.0f)}, Transform<float>::identity(), Vec3f(0, 0, -9.81f));
  Data<float> data(model);
  VectorX<float> q(2), qd(2), qdd(2);
  q << 0.3f, -0.7f;
  qd << 1.1f, -0.4f;
  qdd << -2.0f, 0.5f;
  const MatrixX<float> Y = regressor(model, data, q, qd, qdd);
  const VectorX<float> tau = rnea(model, data, q, qd, qdd);
  CHECK((Y * inertial_parameters(model) - tau).norm() < 1e-5f * std::max(tau.norm(), 1.0f));
}
