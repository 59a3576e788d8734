// The runtime's contact dynamics (contact.hpp): forward dynamics under rigid point contacts, the
// impulse at an impact, and a tip's operational-space inertia. Each against the equations it
// solves (the contacts' accelerations, the equations of motion, the momentum), against the KKT
// system solved apart by Eigen's FullPivLU, against Newton and Euler (a standing quadruped's feet
// carry its weight; the centroidal momentum changes by the contact forces and gravity alone), and
// on redundant contacts, which must come out finite, meeting their constraints, without a throw.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/checks.hpp"
#include "support/properties.hpp"
#include "support/robots.hpp"

using namespace eomgen;
using namespace eomgen::testing;

namespace {

using Matrix3Xd = Matrix3X<double>;
using Matrix6Xd = Matrix6X<double>;
using Mat6d = Mat6<double>;
using Frames = Eigen::VectorXi;

/// Every tip of the model, each once.
Frames all_tips(const Model<double>& model) {
  return Eigen::VectorXi::LinSpaced(static_cast<Eigen::Index>(model.tips.size()), 0,
                                    static_cast<int>(model.tips.size()) - 1);
}

/// A robot and the tips it stands or leans on.
struct Robot {
  Model<double> model;
  Frames frames;
};

/// Fixed chains and trees, floating bases, a coupled model; each with contacts at its tips, as
/// many as keep J of full row rank (the redundant ones are a test case of their own).
std::vector<Robot> robots() {
  std::mt19937 rng(7);
  auto floating_tree = with_floating_base(random_tree({-1, 0, 1, 0, 3, 4, -1, 6, 7}, 4), random_inertia(rng));
  floating_tree.name = "tree9_floating";
  // The two-armed torso with each wrist following its elbow (theta = 0.5 theta_elbow + 0.1).
  auto coupled = with_coupling(two_arm(), {0, 1, 2, 2, 3, 4, 4}, {1, 1, 1, 0.5, 1, 1, 0.5}, {0, 0, 0, 0.1, 0, 0, 0.1});
  coupled.name = "two_arm_coupled";
  std::vector<Robot> out;
  for (Model<double>& model : std::vector<Model<double>>{ur5(), panda(), random_chain(7, 11), two_arm(), quadruped(false),
                                                         free_body(), floating_ur5(), quadruped(true), floating_tree}) {
    const Frames frames = all_tips(model);
    out.push_back({std::move(model), frames});
  }
  // The tree's tip 0 hangs from three joints (the others share them, or have two); the coupled
  // torso's left hand from three coordinates (both hands: six rows, five coordinates).
  out.push_back({random_tree({-1, 0, 1, 0, 3, -1, 5}, 7), Frames::Constant(1, 0)});
  out.push_back({coupled, Frames::Constant(1, 0)});
  return out;
}

/// J and Jdot qd stacked over the frames, from contact_jacobian and contact_jacobian_dot_times_qd.
struct Stacked {
  MatX J;
  VecX gamma;
};
Stacked stacked(const Model<double>& model, Data<double>& data, const VecX& q, const VecX& qd, const Frames& frames) {
  const int n = model.nv();
  Stacked s{MatX(3 * frames.size(), n), VecX(3 * frames.size())};
  Matrix3Xd J(3, n);
  for (Eigen::Index k = 0; k < frames.size(); ++k) {
    contact_jacobian(model, data, q, J, frames[k]);
    s.J.middleRows(3 * k, 3) = J;
    s.gamma.segment<3>(3 * k) = contact_jacobian_dot_times_qd(model, data, q, qd, frames[k]);
  }
  return s;
}

/// [[M, -J^T], [J, mu I]] (x, lambda) = (top, bottom), by FullPivLU; and the rank of the matrix.
struct Kkt {
  VecX x, lambda;
  Eigen::Index rank;
};
Kkt kkt(const MatX& M, const MatX& J, double mu, const VecX& top, const VecX& bottom) {
  const Eigen::Index n = M.rows(), nc = J.rows();
  MatX A = MatX::Zero(n + nc, n + nc);
  A.topLeftCorner(n, n) = M;
  A.topRightCorner(n, nc) = -J.transpose();
  A.bottomLeftCorner(nc, n) = J;
  A.bottomRightCorner(nc, nc) = mu * MatX::Identity(nc, nc);
  VecX b(n + nc);
  b << top, bottom;
  const Eigen::FullPivLU<MatX> lu(A);
  const VecX x = lu.solve(b);
  return {x.head(n), x.tail(nc), lu.rank()};
}

/// The damped KKT system solved twice, as contact.hpp refines: the second time with mu lambda_1
/// added to the bottom.
Kkt kkt_refined(const MatX& M, const MatX& J, double mu, const VecX& top, const VecX& bottom) {
  const Kkt first = kkt(M, J, mu, top, bottom);
  return kkt(M, J, mu, top, VecX(bottom + mu * first.lambda));
}

/// The condition number of a symmetric positive semidefinite matrix (infinite where singular).
double condition(const MatX& K) {
  const Eigen::SelfAdjointEigenSolver<MatX> eigen(K);
  const double lo = eigen.eigenvalues().minCoeff(), hi = eigen.eigenvalues().maxCoeff();
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

/// The contacts' wrench about the centre of mass c, in {0}: sum_k ((p_k - c) x lambda_k, lambda_k).
Vec6d contact_wrench_at_com(const Model<double>& model, Data<double>& data, const VecX& q, const Frames& frames,
                            const VecX& lambda) {
  const Vec3d c = center_of_mass(model, data, q);
  Vec6d w = Vec6d::Zero();
  for (Eigen::Index k = 0; k < frames.size(); ++k) {
    const Vec3d p = tip_pose(model, data, q, frames[k]).p, f = lambda.segment<3>(3 * k);
    w.head<3>() += (p - c).cross(f);
    w.tail<3>() += f;
  }
  return w;
}

bool finite(const VecX& v) { return v.allFinite(); }

}  // namespace

TEST_CASE("contact_forward_dynamics: the contacts do not accelerate, the equations of motion hold, the KKT system agrees") {
  for (const Robot& robot : robots()) {
    const Model<double>& model = robot.model;
    const Frames& frames = robot.frames;
    CAPTURE(model.name);
    const int n = model.nv();
    const auto nc = 3 * frames.size();
    Data<double> data(model);
    VecX qdd(n), lambda(nc);
    std::mt19937 rng(201);
    for (int k = 0; k < 4; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), tau = random_state(rng, n, 5.0);
      contact_forward_dynamics(model, data, q, qd, tau, frames, qdd, lambda);
      const double mu = data.contact_mu;
      const Stacked s = stacked(model, data, q, qd, frames);
      const MatX M = crba(model, data, q);
      const VecX h = nonlinear_effects(model, data, q, qd);
      const VecX qdd_free = M.fullPivLu().solve(VecX(tau - h));
      CHECK(lambda.norm() > 1e-3);  // the contacts do push
      // The constraint: J qdd + Jdot qd = 0, to the damping's square.
      const VecX residual = s.J * qdd + s.gamma;
      const double scale = std::max({s.gamma.norm(), VecX(s.J * qdd_free).norm(), 1.0});
      CHECK(residual.norm() / scale < 1e-11);
      CHECK(mu > 0);
      // M qdd + h = tau + J^T lambda.
      CHECK(rel_error(VecX(M * qdd + h), VecX(tau + s.J.transpose() * lambda), tau.norm()) < 1e-11);
      // The rigid KKT system [[M, -J^T], [J, 0]], solved apart: the same qdd and lambda (the
      // damping, refined, moves them by (mu / sigma_min(K))^2, below the roundoff here).
      const MatX K = s.J * M.fullPivLu().inverse() * s.J.transpose();
      CAPTURE(condition(K));
      CHECK(condition(K) < 1e5);
      const Kkt rigid = kkt(M, s.J, 0.0, tau - h, -s.gamma);
      REQUIRE(rigid.rank == n + nc);
      CHECK(rel_error(qdd, rigid.x) < 1e-10);
      CHECK(rel_error(lambda, rigid.lambda) < 1e-10);
      // And the damped one, twice, as the header refines: the same to the last digits.
      const Kkt damped = kkt_refined(M, s.J, mu, tau - h, -s.gamma);
      CHECK(rel_error(qdd, damped.x) < 1e-12);
      CHECK(rel_error(lambda, damped.lambda) < 1e-12);
      // A floating robot's centroidal momentum changes by the contact forces and gravity alone.
      if (model.floating) {
        Matrix6Xd A_G(6, n);
        centroidal_momentum_matrix(model, data, q, A_G);
        const Vec6d rate = A_G * qdd + centroidal_momentum_bias(model, data, q, qd);
        Vec6d wrench = contact_wrench_at_com(model, data, q, frames, lambda);
        // tau's base rows are a wrench on the base, in {b}: about c in {0}'s axes as well.
        const Transform<double> T_0b = base_pose<double>(q);
        wrench += detail::wrench_at_com(T_0b, center_of_mass(model, data, q), Vec6d(tau.head<6>()));
        wrench.tail<3>() += total_mass(model) * model.gravity;
        CHECK(rel_error(rate, wrench) < 1e-9);
      }
    }
  }
}

TEST_CASE("contact_forward_dynamics with Baumgarte's term: J qdd + Jdot qd + 2 alpha J qd = 0") {
  for (const Robot& robot : robots()) {
    const Model<double>& model = robot.model;
    const Frames& frames = robot.frames;
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    VecX qdd(n), lambda(3 * frames.size()), qdd0(n), lambda0(3 * frames.size());
    std::mt19937 rng(202);
    const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), tau = random_state(rng, n, 5.0);
    const double alpha = 7.5;
    contact_forward_dynamics(model, data, q, qd, tau, frames, qdd, lambda, alpha);
    const double mu = data.contact_mu;
    contact_forward_dynamics(model, data, q, qd, tau, frames, qdd0, lambda0);
    const Stacked s = stacked(model, data, q, qd, frames);
    const VecX drift = s.J * qd;
    REQUIRE(drift.norm() > 0.1);
    const VecX residual = s.J * qdd + s.gamma + 2 * alpha * drift;
    CHECK(residual.norm() / std::max(s.gamma.norm() + 2 * alpha * drift.norm(), 1.0) < 1e-11);
    const MatX M = crba(model, data, q);
    const VecX h = nonlinear_effects(model, data, q, qd);
    const Kkt rigid = kkt(M, s.J, 0.0, tau - h, -s.gamma - 2 * alpha * drift);
    CHECK(rel_error(qdd, rigid.x) < 1e-10);
    CHECK(rel_error(lambda, rigid.lambda) < 1e-10);
    const Kkt damped = kkt_refined(M, s.J, mu, tau - h, -s.gamma - 2 * alpha * drift);
    CHECK(rel_error(qdd, damped.x) < 1e-12);
    CHECK(rel_error(lambda, damped.lambda) < 1e-12);
    // The term changes the answer (the drift is not zero), and alpha = 0 is the default.
    CHECK(rel_error(qdd, qdd0) > 1e-3);
    contact_forward_dynamics(model, data, q, qd, tau, frames, qdd, lambda, 0.0);
    CHECK(qdd == qdd0);
    CHECK(lambda == lambda0);
  }
}

TEST_CASE("a quadruped standing on its four feet: their forces carry its weight, Newton and Euler hold") {
  const Model<double> model = quadruped(true);  // Solo-12's layout: a floating trunk, four legs of three joints
  const int n = model.nv();
  Data<double> data(model);
  const Frames feet = all_tips(model);
  REQUIRE(feet.size() == 4);
  VecX q = VecX::Zero(model.nq());
  q.head<3>() << 0.0, 0.0, 0.3;
  q.segment<4>(3) << 0, 0, 0, 1;  // upright
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(7 + 3 * leg) << (leg % 2 == 0 ? 0.05 : -0.05), 0.7, -1.4;
  const VecX qd = VecX::Zero(n);
  const double m = total_mass(model);
  const Vec3d weight = -m * model.gravity;  // (0, 0, m g)
  VecX qdd(n), lambda(12);

  SUBCASE("joint torques that hold the pose: qdd = 0, and the feet's forces sum to m g") {
    // The forces the base's six rows need (the least-norm ones of 12), and the joint torques that
    // then leave every acceleration zero: tau = h - J^T lambda, zero on the unactuated base.
    const Stacked s = stacked(model, data, q, qd, feet);
    const VecX h = gravity_vector(model, data, q);
    const VecX held = s.J.leftCols(6).transpose().completeOrthogonalDecomposition().solve(VecX(h.head(6)));
    VecX tau = h - s.J.transpose() * held;
    CHECK(tau.head(6).norm() < 1e-12 * h.norm());
    tau.head(6).setZero();
    contact_forward_dynamics(model, data, q, qd, tau, feet, qdd, lambda);
    CHECK(qdd.norm() < 1e-12);
    CHECK(rel_error(lambda, held) < 1e-9);
    Vec3d total = Vec3d::Zero();
    for (int k = 0; k < 4; ++k) total += lambda.segment<3>(3 * k);
    CHECK(rel_error(total, weight) < 1e-10);
    CHECK(total.z() == doctest::Approx(m * 9.81).epsilon(1e-10));
  }
  SUBCASE("limp joints (tau = 0): the legs fold, and the momentum changes by the feet's forces and gravity") {
    contact_forward_dynamics(model, data, q, qd, VecX::Zero(n), feet, qdd, lambda);
    CHECK(qdd.norm() > 1);  // it does sag
    Matrix6Xd A_G(6, n);
    centroidal_momentum_matrix(model, data, q, A_G);
    const Vec6d rate = A_G * qdd + centroidal_momentum_bias(model, data, q, qd);  // the bias is zero at rest
    Vec6d wrench = contact_wrench_at_com(model, data, q, feet, lambda);
    wrench.tail<3>() += m * model.gravity;
    CHECK(rel_error(rate, wrench) < 1e-10);
    // m cddot = sum lambda + m g: the feet carry less than the weight while the trunk drops.
    Matrix3Xd J_com(3, n);
    center_of_mass_jacobian(model, data, q, J_com);
    const Vec3d cddot = J_com * qdd;  // qd = 0: no bias term
    CHECK(rel_error(Vec3d(m * cddot), Vec3d(wrench.tail<3>())) < 1e-10);
    CHECK(cddot.z() < 0);
    CHECK(wrench.tail<3>().z() + m * 9.81 < m * 9.81);
  }
}

TEST_CASE("redundant contacts: finite, meeting the constraints to the damping's size, never throwing") {
  SUBCASE("a foot listed twice: each listing carries half of the one force") {
    const Model<double> model = quadruped(true);
    const int n = model.nv();
    Data<double> data(model);  // room for four frames: five grow it
    std::mt19937 rng(203);
    const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), tau = random_state(rng, n, 5.0);
    Frames twice(5), once(4);
    twice << 0, 1, 0, 2, 3;
    once << 0, 1, 2, 3;
    VecX qdd(n), lambda(15), qdd1(n), lambda1(12);
    CHECK_NOTHROW(contact_forward_dynamics(model, data, q, qd, tau, twice, qdd, lambda));
    CHECK(data.contact_capacity == 5);
    CHECK(finite(qdd));
    CHECK(finite(lambda));
    const Stacked s = stacked(model, data, q, qd, twice);
    CHECK(VecX(s.J * qdd + s.gamma).norm() < 1e-10 * std::max(s.gamma.norm(), 1.0));
    contact_forward_dynamics(model, data, q, qd, tau, once, qdd1, lambda1);
    CHECK(rel_error(qdd, qdd1) < 1e-9);
    const Vec3d f0 = lambda.segment<3>(0), f0_again = lambda.segment<3>(6);
    CHECK(rel_error(Vec3d(f0 + f0_again), Vec3d(lambda1.segment<3>(0))) < 1e-9);
    CHECK(rel_error(f0, f0_again) < 1e-3);  // the split: the damping's null direction, to 1e-4 or so
    CHECK(rel_error(VecX(lambda.tail<6>()), VecX(lambda1.tail<6>())) < 1e-9);
    CHECK(rel_error(VecX(lambda.segment<3>(3)), VecX(lambda1.segment<3>(3))) < 1e-9);
    // An impulse on the same list, likewise.
    VecX qd_plus(n), impulse(15);
    CHECK_NOTHROW(impulse_dynamics(model, data, q, qd, 0.0, twice, qd_plus, impulse));
    CHECK(finite(impulse));
    CHECK(VecX(s.J * qd_plus).norm() < 1e-10 * VecX(s.J * qd).norm());
  }
  SUBCASE("more constraints than joints") {
    // The planar 2R's tip held in three directions by two joints (it cannot leave its plane
    // anyway); the Panda's tip listed three times (9 rows, 7 joints); the UR5's flange held at
    // three points off a line (9 rows, 6 joints), at rest: the arm is then welded, qdd = 0.
    Model<double> ur5_three = ur5();
    const Transform<double> flange = ur5_three.tips[0].M;
    const int last = ur5_three.tips[0].body;
    ur5_three.tips.push_back({"a", last, transform_xyz_rpy<double>({0.05, 0, 0}, {0, 0, 0}) * flange});
    ur5_three.tips.push_back({"b", last, transform_xyz_rpy<double>({0, 0.05, 0}, {0, 0, 0}) * flange});
    Frames ur5_frames(3), panda_frames(3), planar_frames(1);
    ur5_frames << 0, 1, 2;
    panda_frames << 0, 0, 0;
    planar_frames << 0;
    struct Case {
      Model<double> model;
      Frames frames;
      bool at_rest;
    };
    const std::vector<Case> cases = {{planar_2r(1.3, 0.7, 0.9, 0.6, 9.81), planar_frames, false},
                                     {panda(), panda_frames, false},
                                     {ur5_three, ur5_frames, true}};
    for (const Case& c : cases) {
      const Model<double>& model = c.model;
      const Frames& frames = c.frames;
      const bool at_rest = c.at_rest;
      CAPTURE(model.name);
      const int n = model.nv();
      const auto nc = 3 * frames.size();
      REQUIRE(nc > n);
      Data<double> data(model);
      std::mt19937 rng(204);
      for (int k = 0; k < 4; ++k) {
        const VecX q = random_configuration(rng, model, M_PI), tau = random_state(rng, n, 5.0);
        const VecX qd = at_rest ? VecX(VecX::Zero(n)) : random_state(rng, n, 2.0);
        VecX qdd(n), lambda(nc);
        CHECK_NOTHROW(contact_forward_dynamics(model, data, q, qd, tau, frames, qdd, lambda));
        CHECK(finite(qdd));
        CHECK(finite(lambda));
        const Stacked s = stacked(model, data, q, qd, frames);
        const MatX M = crba(model, data, q);
        const VecX h = nonlinear_effects(model, data, q, qd);
        // Met to 1e-10 of the accelerations at stake; the forces balance the equations of motion.
        // lambda itself carries the null direction's roundoff over mu (see contact.hpp): J^T
        // lambda is what acts.
        const VecX residual = s.J * qdd + s.gamma;
        CHECK(residual.norm() < 1e-10 * std::max({s.gamma.norm(), VecX(s.J * M.fullPivLu().solve(VecX(tau - h))).norm(), 1.0}));
        CHECK(rel_error(VecX(M * qdd + h), VecX(tau + s.J.transpose() * lambda), tau.norm()) < 1e-11);
        // The same as the damped KKT system solved apart (the rigid one is singular here).
        const Kkt damped = kkt_refined(M, s.J, data.contact_mu, tau - h, -s.gamma);
        CHECK(kkt(M, s.J, 0.0, tau - h, -s.gamma).rank < n + nc);
        CHECK(rel_error(qdd, damped.x) < 1e-9);
        CHECK(rel_error(VecX(s.J.transpose() * lambda), VecX(s.J.transpose() * damped.lambda)) < 1e-9);
        CHECK(rel_error(lambda, damped.lambda) < 1e-3);
        if (at_rest) CHECK(qdd.norm() < 1e-9 * M.fullPivLu().solve(VecX(tau - h)).norm());
        if (n == 2) CHECK(std::abs(lambda[2]) < 1e-9 * lambda.norm());  // nothing pushes out of the plane
      }
    }
  }
}

TEST_CASE("redundant contacts the velocity already breaks: finite, never throwing") {
  // The tree's three tips: six joints, nine rows, and a random qd no force makes consistent.
  const Model<double> model = random_tree({-1, 0, 1, 0, 3, -1, 5}, 7);
  const int n = model.nv();
  const Frames frames = all_tips(model);
  REQUIRE(frames.size() == 3);
  Data<double> data(model);
  std::mt19937 rng(208);
  VecX qdd(n), lambda(9), qd_plus(n), impulse(9);
  for (int k = 0; k < 4; ++k) {
    const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0), tau = random_state(rng, n, 5.0);
    CHECK_NOTHROW(contact_forward_dynamics(model, data, q, qd, tau, frames, qdd, lambda));
    CHECK(finite(qdd));
    CHECK(finite(lambda));
    CHECK_NOTHROW(impulse_dynamics(model, data, q, qd, 0.5, frames, qd_plus, impulse));
    CHECK(finite(qd_plus));
    CHECK(finite(impulse));
    // The least-squares accelerations all the same: qdd's part along the constraints is what the
    // damped KKT system (refined) gives, to the digits the large null-space forces leave.
    const Stacked s = stacked(model, data, q, qd, frames);
    const MatX M = crba(model, data, q);
    const VecX h = nonlinear_effects(model, data, q, qd);
    const Kkt damped = kkt_refined(M, s.J, data.contact_mu, tau - h, -s.gamma);
    CHECK(rel_error(qdd, damped.x) < 1e-3);
  }
}

TEST_CASE("impulse_dynamics: M (qd+ - qd-) = J^T impulse, J qd+ = -e J qd-, the KKT system agrees") {
  for (const Robot& robot : robots()) {
    const Model<double>& model = robot.model;
    const Frames& frames = robot.frames;
    CAPTURE(model.name);
    const int n = model.nv();
    const auto nc = 3 * frames.size();
    Data<double> data(model);
    VecX qd_plus(n), impulse(nc);
    std::mt19937 rng(205);
    for (const double e : {0.0, 0.5}) {
      CAPTURE(e);
      for (int k = 0; k < 3; ++k) {
        const VecX q = random_configuration(rng, model, M_PI), qd_minus = random_state(rng, n, 2.0);
        impulse_dynamics(model, data, q, qd_minus, e, frames, qd_plus, impulse);
        const Stacked s = stacked(model, data, q, qd_minus, frames);
        const MatX M = crba(model, data, q);
        const VecX approach = s.J * qd_minus;
        CHECK(impulse.norm() > 1e-3);
        CHECK(rel_error(VecX(M * (qd_plus - qd_minus)), VecX(s.J.transpose() * impulse)) < 1e-11);
        CHECK(VecX(s.J * qd_plus + e * approach).norm() < 1e-10 * approach.norm());
        const Kkt rigid = kkt(M, s.J, 0.0, M * qd_minus, -e * approach);
        CHECK(rel_error(qd_plus, rigid.x) < 1e-10);
        CHECK(rel_error(impulse, rigid.lambda) < 1e-10);
        const Kkt damped = kkt_refined(M, s.J, data.contact_mu, M * qd_minus, -e * approach);
        CHECK(rel_error(qd_plus, damped.x) < 1e-12);
        CHECK(rel_error(impulse, damped.lambda) < 1e-12);
        // Plastic impact takes kinetic energy; none is made.
        CHECK(kinetic_energy(model, data, q, qd_plus) <= kinetic_energy(model, data, q, qd_minus) * (1 + 1e-12));
      }
    }
    // e = 1 on a plastic impact's result: nothing approaches, nothing changes.
    const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
    impulse_dynamics(model, data, q, qd, 0.0, frames, qd_plus, impulse);
    const VecX stopped = qd_plus;
    impulse_dynamics(model, data, q, stopped, 1.0, frames, qd_plus, impulse);
    CHECK(rel_error(qd_plus, stopped) < 1e-9);
  }
}

TEST_CASE("operational_space_inertia: J_b M^-1 J_b^T against an inverse of M apart, and its inverse") {
  std::vector<Model<double>> models;
  for (const Robot& robot : robots()) models.push_back(robot.model);
  models.push_back(planar_2r(1.3, 0.7, 0.9, 0.6, 9.81));  // two velocities: Lambda^-1 of rank 2
  for (const auto& model : models) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix6Xd Jb(6, n);
    Mat6d Linv, Lambda;
    std::mt19937 rng(206);
    for (int tip = 0; tip < static_cast<int>(model.tips.size()); ++tip) {
      CAPTURE(tip);
      for (int k = 0; k < 3; ++k) {
        const VecX q = random_configuration(rng, model, M_PI);
        operational_space_inertia_inverse(model, data, q, tip, Linv);
        body_jacobian(model, data, q, Jb, tip);
        const MatX Minv = crba(model, data, q).fullPivLu().inverse();
        const Mat6d expected = Jb * Minv * Jb.transpose();
        CHECK(rel_error(Linv, expected, 0.0) < 1e-12);
        CHECK(Linv == Linv.transpose());
        operational_space_inertia(model, data, q, tip, Lambda);
        CHECK(rel_error(Lambda, Mat6d(Lambda.transpose()), 0.0) < 1e-12);
        const Eigen::SelfAdjointEigenSolver<Mat6d> eigen(Linv);
        const double cond = eigen.eigenvalues()[5] / eigen.eigenvalues()[0];
        const Eigen::JacobiSVD<MatX> svd(MatX(Jb), Eigen::ComputeThinU | Eigen::ComputeThinV);
        if (svd.rank() == 6) {
          // Regular: the exact inverse, to the condition number's digits.
          CAPTURE(cond);
          CHECK(rel_error(Mat6d(Lambda * Linv), Mat6d::Identity(), 0.0) < 1e-14 * cond + 1e-13);
          CHECK(rel_error(Lambda, Mat6d(expected.inverse()), 0.0) < 1e-14 * cond + 1e-13);
        } else {
          // Singular (the tip moved by fewer than six velocities): the pseudo-inverse, Linv Lambda
          // Linv = Linv, Lambda Linv Lambda = Lambda, against one by SVD apart.
          CHECK(Lambda.allFinite());
          CHECK(rel_error(Mat6d(Linv * Lambda * Linv), Linv, 0.0) < 1e-9);
          CHECK(rel_error(Mat6d(Lambda * Linv * Lambda), Lambda, 0.0) < 1e-9);
          Eigen::JacobiSVD<MatX> pinv(MatX(expected), Eigen::ComputeFullU | Eigen::ComputeFullV);
          pinv.setThreshold(1e-8);
          CHECK(rel_error(Lambda, Mat6d(pinv.solve(MatX::Identity(6, 6))), 0.0) < 1e-9);
        }
      }
    }
  }
}

TEST_CASE("the contact functions refuse arguments of the wrong size or a frame out of range") {
  using E = std::invalid_argument;
  const auto model = quadruped(true);  // nq = 19, nv = 18, four tips
  Data<double> data(model);
  std::mt19937 rng(207);
  const VecX q = random_configuration(rng, model), qd = random_state(rng, 18), v17 = VecX::Zero(17), v18 = VecX::Zero(18);
  Frames feet(4), bad(2);
  feet << 0, 1, 2, 3;
  bad << 1, 4;
  VecX out18(18), out17(17), lambda12(12), lambda9(9);
  CHECK_THROWS_WITH_AS(contact_forward_dynamics(model, data, v18, qd, qd, feet, out18, lambda12),
                       "contact_forward_dynamics: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(contact_forward_dynamics(model, data, q, v17, qd, feet, out18, lambda12),
                       "contact_forward_dynamics: qd has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(contact_forward_dynamics(model, data, q, qd, v17, feet, out18, lambda12),
                       "contact_forward_dynamics: tau has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(contact_forward_dynamics(model, data, q, qd, qd, bad, out18, lambda12),
                       "contact_forward_dynamics: frames[1] is 4, expected 0 <= frame < 4 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(contact_forward_dynamics(model, data, q, qd, qd, feet, out17, lambda12),
                       "contact_forward_dynamics: qdd has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(contact_forward_dynamics(model, data, q, qd, qd, feet, out18, lambda9),
                       "contact_forward_dynamics: lambda has 9 entries, expected 3 x frames = 12", E);
  CHECK_THROWS_WITH_AS(impulse_dynamics(model, data, v18, qd, 0.5, feet, out18, lambda12),
                       "impulse_dynamics: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(impulse_dynamics(model, data, q, v17, 0.5, feet, out18, lambda12),
                       "impulse_dynamics: qd_minus has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(impulse_dynamics(model, data, q, qd, 0.5, bad, out18, lambda12),
                       "impulse_dynamics: frames[1] is 4, expected 0 <= frame < 4 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(impulse_dynamics(model, data, q, qd, 0.5, feet, out17, lambda12),
                       "impulse_dynamics: qd_plus has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(impulse_dynamics(model, data, q, qd, 0.5, feet, out18, lambda9),
                       "impulse_dynamics: impulse has 9 entries, expected 3 x frames = 12", E);
  Mat6d L;
  CHECK_THROWS_WITH_AS(operational_space_inertia_inverse(model, data, v18, 0, L),
                       "operational_space_inertia_inverse: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(operational_space_inertia_inverse(model, data, q, 4, L),
                       "operational_space_inertia_inverse: tip is 4, expected 0 <= tip < 4 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(operational_space_inertia(model, data, v18, 0, L),
                       "operational_space_inertia: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(operational_space_inertia(model, data, q, -1, L),
                       "operational_space_inertia: tip is -1, expected 0 <= tip < 4 (the model's tips)", E);
  // The checks come before any write: a refused call leaves its outputs as they were.
  out18.setConstant(7);
  lambda12.setConstant(7);
  CHECK_THROWS_AS(contact_forward_dynamics(model, data, q, qd, qd, bad, out18, lambda12), E);
  CHECK(out18 == VecX::Constant(18, 7));
  CHECK(lambda12 == VecX::Constant(12, 7));
  // The right sizes pass; no contact at all is forward_dynamics (and no impulse).
  CHECK_NOTHROW(contact_forward_dynamics(model, data, q, qd, qd, feet, out18, lambda12));
  CHECK_NOTHROW(impulse_dynamics(model, data, q, qd, 0.5, feet, out18, lambda12));
  const Frames none(0);
  VecX empty(0);
  contact_forward_dynamics(model, data, q, qd, qd, none, out18, empty);
  CHECK(rel_error(out18, VecX(forward_dynamics(model, data, q, qd, qd))) < 1e-14);
  impulse_dynamics(model, data, q, qd, 0.5, none, out18, empty);
  CHECK(out18 == qd);
}
