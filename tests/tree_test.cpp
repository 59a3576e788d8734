// The runtime on kinematic trees and floating bases: its algorithms against each other, against a
// rigid body's Newton-Euler equations in closed form, against chains computed separately, and
// against the conservation laws of a free system.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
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

std::vector<Model<double>> tree_robots() {
  const std::vector<int> branches = {-1, 0, 1, 0, 3, 4, -1, 6, 7};  // two branches, the first forked
  std::mt19937 rng(5);
  auto floating_tree = with_floating_base(random_tree(branches, 4), random_inertia(rng));
  floating_tree.name = "tree9_floating";
  return {quadruped(false), quadruped(true), two_arm(), floating_ur5(), random_tree(branches, 3), floating_tree};
}


/// The pose of every link in {0}, walked from data.T independently of the algorithms.
std::vector<Transform<double>> link_poses(const Model<double>& model, const Data<double>& data) {
  std::vector<Transform<double>> T_0i;
  for (int i = 0; i < model.joints(); ++i) {
    const int p = model.parent[static_cast<std::size_t>(i)];
    T_0i.push_back((p >= 0 ? T_0i[static_cast<std::size_t>(p)] : data.T_0b) * data.T[static_cast<std::size_t>(i)].inverse());
  }
  return T_0i;
}

/// d q / d t for q = (p, quat, theta) and v = (omega_b, v_b, thetad): p' = R v_b,
/// quat' = 1/2 quat (0, omega_b), theta' = thetad.
VecX configuration_rate(const Model<double>& model, const VecX& q, const VecX& v) {
  VecX qdot(model.nq());
  qdot.tail(model.joints()) = v.tail(model.joints());
  if (model.floating) {
    const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
    qdot.head<3>() = quat.toRotationMatrix() * v.segment<3>(3);
    const Eigen::Quaterniond w(0, v[0], v[1], v[2]);
    const Eigen::Quaterniond rate = quat * w;
    qdot.segment<4>(3) << 0.5 * rate.x(), 0.5 * rate.y(), 0.5 * rate.z(), 0.5 * rate.w();
  }
  return qdot;
}

}  // namespace

TEST_CASE("trees and floating bases: RNEA, CRBA, ABA, LDLT and LTL agree, c = C v, Mdot - 2C skew") {
  for (const auto& model : tree_robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    std::mt19937 rng(91);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), v = random_state(rng, n, 2.0), a = random_state(rng, n, 5.0);
      const VecX tau = rnea(model, data, q, v, a);
      const MatX M = crba(model, data, q);
      CHECK_CLOSE(M, M.transpose(), 1e-15);
      CHECK(Eigen::SelfAdjointEigenSolver<MatX>(M).eigenvalues().minCoeff() > 0);
      const VecX g = gravity_vector(model, data, q);
      MatX M_by_columns(n, n);
      for (int j = 0; j < n; ++j) M_by_columns.col(j) = rnea(model, data, q, data.zero, VecX::Unit(n, j)) - g;
      CHECK_CLOSE(M, M_by_columns, 1e-12);
      const VecX h = nonlinear_effects(model, data, q, v);
      CHECK_CLOSE(VecX(M * a + h), tau, 1e-12);
      CHECK_CLOSE(VecX(coriolis_vector(model, data, q, v) + g), h, 1e-12);
      CHECK_CLOSE(aba(model, data, q, v, tau), a, 1e-9);
      CHECK_CLOSE(forward_dynamics(model, data, q, v, tau), a, 1e-9);
      CHECK_CLOSE(forward_dynamics_ltl(model, data, q, v, tau), a, 1e-9);
      // L^T D L rebuilt from the factors' ancestor entries alone is M: nothing else was needed.
      MatX L = MatX::Identity(n, n), D = MatX::Zero(n, n);
      for (int i = 0; i < n; ++i) {
        D(i, i) = data.L(i, i);
        for (int j = model.v_parent[static_cast<std::size_t>(i)]; j >= 0; j = model.v_parent[static_cast<std::size_t>(j)])
          L(i, j) = data.L(i, j);
      }
      CHECK_CLOSE(MatX(L.transpose() * D * L), M, 1e-12);
      const MatX C = coriolis_matrix(model, data, q, v);
      CHECK_CLOSE(VecX(C * v), coriolis_vector(model, data, q, v), 1e-12);
      const double dt = 1e-6;
      // Each call returns a reference into data: copy the first result before the second call.
      const MatX M_p = crba(model, data, moved(model, q, v, dt)), M_m = crba(model, data, moved(model, q, v, -dt));
      const MatX Mdot = (M_p - M_m) / (2 * dt);
      const MatX N = Mdot - 2 * C;
      CHECK((N + N.transpose()).norm() < 1e-7 * std::max(1.0, C.norm()));
      CHECK(std::abs(kinetic_energy(model, data, q, v) - 0.5 * v.dot(M * v)) < 1e-12 * (1 + v.dot(M * v)));
      // g_j = dP along velocity direction j.
      VecX dP(n);
      for (int j = 0; j < n; ++j)
        dP[j] = (potential_energy(model, data, moved(model, q, VecX::Unit(n, j), dt)) -
                 potential_energy(model, data, moved(model, q, VecX::Unit(n, j), -dt))) / (2 * dt);
      CHECK_CLOSE(dP, g, 1e-7);
    }
  }
}

TEST_CASE("trees: every tip's wrench enters as J_b^T F, and its Jacobians differentiate its pose") {
  for (const auto& model : tree_robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix6X<double> Jb(6, n), Js(6, n);
    std::mt19937 rng(92);
    for (int tip = 0; tip < static_cast<int>(model.tips.size()); ++tip) {
      CAPTURE(tip);
      const VecX q = random_configuration(rng, model, M_PI), v = random_state(rng, n, 2.0), a = random_state(rng, n, 5.0);
      Vec6d F;
      F << random_vector(rng, 2), random_vector(rng, 10);
      body_jacobian(model, data, q, Jb, tip);
      space_jacobian(model, data, q, Js, tip);
      const VecX tau_free = rnea(model, data, q, v, a);
      CHECK_CLOSE(VecX(rnea(model, data, q, v, a, F, tip) - tau_free), VecX(Jb.transpose() * F), 1e-12);
      CHECK_CLOSE(tip_wrench_torque(model, data, q, F, tip), VecX(Jb.transpose() * F), 1e-12);
      CHECK_CLOSE(aba(model, data, q, v, rnea(model, data, q, v, a, F, tip), F, tip), a, 1e-9);
      const double dt = 1e-6;
      const Mat4<double> Tdot = (tip_pose(model, data, moved(model, q, v, dt), tip).matrix() -
                                 tip_pose(model, data, moved(model, q, v, -dt), tip).matrix()) / (2 * dt);
      const Mat4<double> Vs = Tdot * tip_pose(model, data, q, tip).inverse().matrix();
      Vec6d V_fd;
      V_fd << unskew<double>(Mat3d(Vs.topLeftCorner<3, 3>())), Vs.topRightCorner<3, 1>();
      CHECK_CLOSE(VecX(Js * v), VecX(V_fd), 1e-7);
      // Joints on other branches do not move this tip.
      const Tip<double>& t = model.tips[static_cast<std::size_t>(tip)];
      for (int i = 0; i < model.joints(); ++i) {
        bool ancestor = false;
        for (int j = t.body; j >= 0; j = model.parent[static_cast<std::size_t>(j)]) ancestor = ancestor || j == i;
        if (!ancestor) CHECK(Jb.col(model.v_offset() + i).norm() == 0);
      }
    }
  }
}

TEST_CASE("fixed-base trees: the notes' closed form equals RNEA and CRBA") {
  for (const auto& model : {quadruped(false), two_arm(), random_tree({-1, 0, 1, 0, 3, -1, 5}, 7)}) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    ClosedForm<double> cf(model);
    std::vector<Transform<double>> T(static_cast<std::size_t>(n));
    std::mt19937 rng(93);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_state(rng, n, M_PI), v = random_state(rng, n, 2.0), a = random_state(rng, n, 5.0);
      Vec6d F;
      F << random_vector(rng, 2), random_vector(rng, 10);
      const int tip = k % static_cast<int>(model.tips.size());
      CHECK_CLOSE(cf.inverse_dynamics(model, q, v, a, T, F, tip), rnea(model, data, q, v, a, F, tip), 1e-12);
      CHECK_CLOSE(cf.mass_matrix(model, q, T), crba(model, data, q), 1e-12);
    }
  }
}

TEST_CASE("fixed-base trees: branches from the base are independent, M is block diagonal on them") {
  const auto model = quadruped(false);
  Data<double> data(model);
  std::mt19937 rng(94);
  for (int k = 0; k < 5; ++k) {
    const MatX M = crba(model, data, random_state(rng, 12, M_PI));
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c)
        if (r / 3 != c / 3) CHECK(M(r, c) == 0);
    // A leg's block depends on its own angles alone: moving the first leg changes no other block.
    const VecX q = random_state(rng, 12, M_PI);
    VecX q_moved = q;
    q_moved.head(3) += random_state(rng, 3, 1.0);
    const MatX M_q = crba(model, data, q), M_moved = crba(model, data, q_moved);
    CHECK((M_q.block<3, 3>(0, 0) - M_moved.block<3, 3>(0, 0)).norm() > 1e-3);
    CHECK(M_q.bottomRightCorner(9, 9) == M_moved.bottomRightCorner(9, 9));
  }
}

TEST_CASE("a tree built as two chains on one base equals the two chains computed separately") {
  auto a = random_chain(3, 41), b = random_chain(4, 42);
  b.gravity = a.gravity;
  std::vector<Transform<double>> M = a.M;
  std::vector<Vec6d> A = a.A;
  std::vector<SpatialInertia<double>> G = a.G;
  M.insert(M.end(), b.M.begin(), b.M.end());
  A.insert(A.end(), b.A.begin(), b.A.end());
  G.insert(G.end(), b.G.begin(), b.G.end());
  const auto tree = make_tree_model<double>({-1, 0, 1, -1, 3, 4, 5}, M, A, G, {{"a", 2, a.tips[0].M}, {"b", 6, b.tips[0].M}},
                                            a.gravity);
  Data<double> dt(tree), da(a), db(b);
  Matrix6X<double> Jt(6, 7), Ja(6, 3), Jb(6, 4);
  std::mt19937 rng(95);
  for (int k = 0; k < 10; ++k) {
    const VecX q = random_state(rng, 7, M_PI), v = random_state(rng, 7, 2.0), acc = random_state(rng, 7, 5.0);
    const VecX qa = q.head(3), qb = q.tail(4), va = v.head(3), vb = v.tail(4), aa = acc.head(3), ab = acc.tail(4);
    Vec6d F;
    F << random_vector(rng, 2), random_vector(rng, 10);
    const VecX tau = rnea(tree, dt, q, v, acc, F, 1);
    CHECK_CLOSE(VecX(tau.head(3)), rnea(a, da, qa, va, aa), 1e-13);
    CHECK_CLOSE(VecX(tau.tail(4)), rnea(b, db, qb, vb, ab, F), 1e-13);
    const MatX Mt = crba(tree, dt, q);
    CHECK_CLOSE(MatX(Mt.topLeftCorner(3, 3)), crba(a, da, qa), 1e-13);
    CHECK_CLOSE(MatX(Mt.bottomRightCorner(4, 4)), crba(b, db, qb), 1e-13);
    CHECK(Mt.topRightCorner(3, 4).norm() == 0);
    const MatX Ct = coriolis_matrix(tree, dt, q, v);
    CHECK_CLOSE(MatX(Ct.topLeftCorner(3, 3)), coriolis_matrix(a, da, qa, va), 1e-13);
    CHECK_CLOSE(MatX(Ct.bottomRightCorner(4, 4)), coriolis_matrix(b, db, qb, vb), 1e-13);
    CHECK(Ct.topRightCorner(3, 4).norm() == 0);
    const VecX qdd = aba(tree, dt, q, v, tau, F, 1);
    CHECK_CLOSE(VecX(qdd.head(3)), aba(a, da, qa, va, VecX(tau.head(3))), 1e-9);
    CHECK_CLOSE(VecX(qdd.tail(4)), aba(b, db, qb, vb, VecX(tau.tail(4)), F), 1e-9);
    CHECK(std::abs(kinetic_energy(tree, dt, q, v) - kinetic_energy(a, da, qa, va) - kinetic_energy(b, db, qb, vb)) < 1e-12);
    CHECK(std::abs(potential_energy(tree, dt, q) - potential_energy(a, da, qa) - potential_energy(b, db, qb)) < 1e-12);
    CHECK_CLOSE(tip_pose(tree, dt, q, 0).matrix(), tip_pose(a, da, qa).matrix(), 1e-14);
    CHECK_CLOSE(tip_pose(tree, dt, q, 1).matrix(), tip_pose(b, db, qb).matrix(), 1e-14);
    body_jacobian(tree, dt, q, Jt, 1);
    body_jacobian(b, db, qb, Jb);
    CHECK_CLOSE(Matrix6X<double>(Jt.rightCols(4)), Jb, 1e-14);
    CHECK(Jt.leftCols(3).norm() == 0);
  }
}

TEST_CASE("a floating single body obeys the Newton-Euler equations of one rigid body") {
  // Body twist (w, v) at the frame's origin, centre of mass c, mass m, inertia I_c about the
  // centre of mass. The centre of mass accelerates by a_c = vd + wd x c + w x (v + w x c) (in the
  // body's axes); the applied force is f = m a_c - m R^T g, the applied moment about the origin
  // n = I_c wd + w x I_c w + c x f.
  std::mt19937 rng(96);
  for (int k = 0; k < 10; ++k) {
    const SpatialInertia<double> G = random_inertia(rng);
    const double m = G.m;
    const Vec3d c = G.com();
    const Mat3d I_c = G.I + m * skew<double>(c) * skew<double>(c);
    auto body = with_floating_base(make_tree_model<double>({}, {}, {}, {}, {{"body", -1, {}}}, 9.81 * random_vector(rng, 1)),
                                   G);
    Data<double> data(body);
    REQUIRE(body.nq() == 7);
    REQUIRE(body.nv() == 6);
    const VecX q = random_configuration(rng, body, 1.0), v = random_state(rng, 6, 2.0), a = random_state(rng, 6, 5.0);
    const Mat3d R = base_pose<double>(q).R;
    const Vec3d w = v.head<3>(), vo = v.tail<3>(), wd = a.head<3>(), vd = a.tail<3>();
    const Vec3d a_c = vd + wd.cross(c) + w.cross(vo + w.cross(c));
    const Vec3d f = m * a_c - m * R.transpose() * body.gravity;
    const Vec3d n = I_c * wd + w.cross(I_c * w) + c.cross(f);
    VecX tau(6);
    tau << n, f;
    CHECK_CLOSE(rnea(body, data, q, v, a), tau, 1e-12);
    CHECK_CLOSE(aba(body, data, q, v, tau), a, 1e-10);
    CHECK_CLOSE(crba(body, data, q), MatX(G.matrix()), 1e-15);
    // Unforced and not turning, it falls: the origin accelerates by R^T g.
    VecX fall(6);
    fall << Vec3d::Zero(), R.transpose() * body.gravity;
    CHECK_CLOSE(aba(body, data, q, VecX::Zero(6), VecX::Zero(6)), fall, 1e-12);
  }
}

TEST_CASE("floating base: the base block of M is the composite inertia of the whole robot in {b}, its rows the momentum") {
  for (const auto& model : tree_robots()) {
    if (!model.floating) continue;
    CAPTURE(model.name);
    Data<double> data(model);
    std::mt19937 rng(97);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), v = random_state(rng, model.nv(), 2.0);
      const MatX M = crba(model, data, q);
      const std::vector<Transform<double>> T_0i = link_poses(model, data);
      // Each link's inertia moved to {b}: Ad_{T_ib}^T G_i Ad_{T_ib}; its momentum G_i V_i likewise.
      Mat6<double> I_total = model.G_base.matrix();
      kinetic_energy(model, data, q, v);  // leaves each link's twist V_i in data.V
      Vec6d momentum = model.G_base * Vec6d(v.head<6>());
      for (int i = 0; i < model.joints(); ++i) {
        const Transform<double> T_ib = T_0i[static_cast<std::size_t>(i)].inverse() * data.T_0b;
        I_total += T_ib.adjoint().transpose() * model.G[static_cast<std::size_t>(i)].matrix() * T_ib.adjoint();
        momentum += T_ib.act_transpose(model.G[static_cast<std::size_t>(i)] * data.V[static_cast<std::size_t>(i)]);
      }
      CHECK_CLOSE(MatX(M.topLeftCorner<6, 6>()), MatX(I_total), 1e-12);
      CHECK_CLOSE(VecX(M.topRows<6>() * v), VecX(momentum), 1e-12);
    }
  }
}

TEST_CASE("floating base, no gravity, no joint torques: momentum and energy are conserved along an RK4 simulation") {
  for (auto model : tree_robots()) {
    if (!model.floating) continue;
    CAPTURE(model.name);
    model.gravity.setZero();
    const int nv = model.nv();
    Data<double> data(model);
    std::mt19937 rng(98);
    const VecX q0 = random_configuration(rng, model, 1.0);
    VecX q = q0, v = random_state(rng, nv, 1.0);
    const VecX tau = VecX::Zero(nv);
    // The total momentum in {0}: M's base rows give it in {b}.
    const auto momentum = [&](const VecX& qq, const VecX& vv) -> Vec6d {
      const Vec6d h_b = crba(model, data, qq).topRows<6>() * vv;
      return base_pose<double>(qq).inverse().act_transpose(h_b);
    };
    const Vec6d h0 = momentum(q, v);
    const double E0 = kinetic_energy(model, data, q, v);
    const auto acc = [&](const VecX& qq, const VecX& vv) -> VecX { return aba(model, data, qq, vv, tau); };
    const double dt = 1e-3;
    double drift_h = 0, drift_E = 0;
    for (int s = 0; s < 500; ++s) {
      const VecX k1q = configuration_rate(model, q, v), k1v = acc(q, v);
      const VecX q2 = q + 0.5 * dt * k1q, v2 = v + 0.5 * dt * k1v;
      const VecX k2q = configuration_rate(model, q2, v2), k2v = acc(q2, v2);
      const VecX q3 = q + 0.5 * dt * k2q, v3 = v + 0.5 * dt * k2v;
      const VecX k3q = configuration_rate(model, q3, v3), k3v = acc(q3, v3);
      const VecX q4 = q + dt * k3q, v4 = v + dt * k3v;
      const VecX k4q = configuration_rate(model, q4, v4), k4v = acc(q4, v4);
      q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      normalize(model, q);
      drift_h = std::max(drift_h, rel_error(momentum(q, v), h0));
      drift_E = std::max(drift_E, std::abs(kinetic_energy(model, data, q, v) - E0) / E0);
    }
    CAPTURE(drift_h);
    CAPTURE(drift_E);
    CHECK(drift_h < 1e-9);
    CHECK(drift_E < 1e-9);
    // The base moved and turned: the test saw motion, not a resting system.
    CHECK((q.head<3>() - q0.head<3>()).norm() > 1e-3);
  }
}

TEST_CASE("a floating base held still is the fixed-base robot; integrate follows a constant twist exactly") {
  const auto fixed = ur5(), free = floating_ur5();
  Data<double> df(fixed), dv(free);
  std::mt19937 rng(99);
  for (int k = 0; k < 5; ++k) {
    const VecX q = random_state(rng, 6, M_PI), v = random_state(rng, 6, 2.0), a = random_state(rng, 6, 5.0);
    VecX qf(13), vf = VecX::Zero(12), af = VecX::Zero(12);
    qf << 0, 0, 0, 0, 0, 0, 1, q;
    vf.tail(6) = v;
    af.tail(6) = a;
    CHECK_CLOSE(VecX(rnea(free, dv, qf, vf, af).tail(6)), rnea(fixed, df, q, v, a), 1e-12);
    CHECK_CLOSE(MatX(crba(free, dv, qf).bottomRightCorner(6, 6)), crba(fixed, df, q), 1e-12);
    CHECK_CLOSE(tip_pose(free, dv, qf).matrix(), tip_pose(fixed, df, q).matrix(), 1e-14);
  }
  // Ten steps of a constant twist are one step of ten times the length: T_0b exp([V] 10 dt).
  const VecX q0 = random_configuration(rng, free, 1.0), v = random_state(rng, 12, 2.0);
  VecX q = q0;
  for (int s = 0; s < 10; ++s) q = moved(free, q, v, 0.01);
  const VecX q1 = moved(free, q0, v, 0.1);
  CHECK_CLOSE(base_pose<double>(q).matrix(), base_pose<double>(q1).matrix(), 1e-13);
  CHECK_CLOSE((base_pose<double>(q0) * exp_se3<double>(Vec6d(v.head<6>()), 0.1)).matrix(), base_pose<double>(q1).matrix(),
              1e-13);
  CHECK(std::abs(q1.segment<4>(3).norm() - 1) < 1e-15);
  CHECK_CLOSE(VecX(q1.tail(6)), VecX(q0.tail(6) + 0.1 * v.tail(6)), 1e-15);
}

TEST_CASE("fixed-base trees: power balance along a simulated trajectory") {
  for (const auto& model : {quadruped(false), two_arm()}) check_power_balance(model);
}

TEST_CASE("make_tree_model refuses joints out of depth-first order and tips on no link") {
  const auto chain = random_chain(3, 1);
  const std::vector<Tip<double>> tip = {{"tip", 2, {}}};
  CHECK_THROWS_AS(make_tree_model<double>({-1, 1, 0}, chain.M, chain.A, chain.G, tip, chain.gravity), std::invalid_argument);
  CHECK_THROWS_AS(make_tree_model<double>({-1, 0, -2}, chain.M, chain.A, chain.G, tip, chain.gravity), std::invalid_argument);
  CHECK_THROWS_AS(make_tree_model<double>({-1, 0, 0}, chain.M, chain.A, chain.G, {{"tip", 3, {}}}, chain.gravity),
                  std::invalid_argument);
  // Preorder holds when a joint hangs from an ancestor of the joint before it, not from a sibling's child.
  CHECK_NOTHROW(make_tree_model<double>({-1, 0, 0}, chain.M, chain.A, chain.G, tip, chain.gravity));
  CHECK_THROWS_AS(make_tree_model<double>({-1, -1, 0}, chain.M, chain.A, chain.G, tip, chain.gravity), std::invalid_argument);
  const auto tree = make_tree_model<double>({-1, 0, 0}, chain.M, chain.A, chain.G, tip, chain.gravity);
  CHECK(tree.subtree_end == std::vector<int>{3, 2, 3});
  CHECK(!tree.is_chain());
  CHECK(chain.is_chain());
}

TEST_CASE("on a floating base the checks tell nq from nv: q has nq entries, velocities and torques nv") {
  using E = std::invalid_argument;
  const auto model = floating_ur5();  // nq = 13, nv = 12
  Data<double> data(model);
  std::mt19937 rng(31);
  const VecX q = random_configuration(rng, model), v = random_state(rng, 12), a = random_state(rng, 12);
  const VecX tau = random_state(rng, 12);
  const VecX q_as_v = VecX::Zero(12), v_as_q = VecX::Zero(13);  // the sizes swapped, the likely mistake
  Matrix6X<double> J(6, 12), J13(6, 13);

  // A q of nv entries, to every algorithm that takes q.
  const std::vector<std::pair<std::string, std::function<void()>>> with_q_of_nv = {
      {"rnea", [&] { rnea(model, data, q_as_v, v, a); }},
      {"nonlinear_effects", [&] { nonlinear_effects(model, data, q_as_v, v); }},
      {"gravity_vector", [&] { gravity_vector(model, data, q_as_v); }},
      {"coriolis_vector", [&] { coriolis_vector(model, data, q_as_v, v); }},
      {"tip_wrench_torque", [&] { tip_wrench_torque(model, data, q_as_v, Vec6d::Ones()); }},
      {"crba", [&] { crba(model, data, q_as_v); }},
      {"aba", [&] { aba(model, data, q_as_v, v, tau); }},
      {"forward_dynamics", [&] { forward_dynamics(model, data, q_as_v, v, tau); }},
      {"forward_dynamics_ltl", [&] { forward_dynamics_ltl(model, data, q_as_v, v, tau); }},
      {"coriolis_matrix", [&] { coriolis_matrix(model, data, q_as_v, v); }},
      {"tip_pose", [&] { tip_pose(model, data, q_as_v); }},
      {"body_jacobian", [&] { body_jacobian(model, data, q_as_v, J); }},
      {"space_jacobian", [&] { space_jacobian(model, data, q_as_v, J); }},
      {"kinetic_energy", [&] { kinetic_energy(model, data, q_as_v, v); }},
      {"potential_energy", [&] { potential_energy(model, data, q_as_v); }},
      {"regressor", [&] { regressor(model, data, q_as_v, v, a); }},
      {"update_transforms", [&] { update_transforms(model, data, q_as_v); }},
      {"integrate", [&] {
         VecX q_next(13);
         integrate(model, q_as_v, v, 0.1, q_next);
       }},
      {"normalize", [&] {
         VecX q_short = q_as_v;
         normalize(model, q_short);
       }},
  };
  // Not a structured binding: C++17 does not let CAPTURE's lambda capture one.
  for (const auto& entry : with_q_of_nv) {
    const std::string& function = entry.first;
    CAPTURE(function);
    const std::string message = function + ": q has 12 entries, expected nq = 13";
    CHECK_THROWS_WITH_AS(entry.second(), message.c_str(), E);
  }

  // Velocities, accelerations and torques of nq entries.
  CHECK_THROWS_WITH_AS(rnea(model, data, q, v_as_q, a), "rnea: qd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(rnea(model, data, q, v, v_as_q), "rnea: qdd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(nonlinear_effects(model, data, q, v_as_q), "nonlinear_effects: qd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(coriolis_vector(model, data, q, v_as_q), "coriolis_vector: qd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(aba(model, data, q, v_as_q, tau), "aba: qd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(aba(model, data, q, v, v_as_q), "aba: tau has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(forward_dynamics(model, data, q, v, v_as_q), "forward_dynamics: tau has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(forward_dynamics_ltl(model, data, q, v_as_q, tau),
                       "forward_dynamics_ltl: qd has 13 entries, expected nv = 12", E);
  VecX x13 = v_as_q;
  CHECK_THROWS_WITH_AS(ltl_solve(model, data, x13), "ltl_solve: x has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(coriolis_matrix(model, data, q, v_as_q), "coriolis_matrix: qd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(body_jacobian(model, data, q, J13), "body_jacobian: J_b has 13 columns, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(space_jacobian(model, data, q, J13), "space_jacobian: J_s has 13 columns, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(kinetic_energy(model, data, q, v_as_q), "kinetic_energy: qd has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(regressor(model, data, q, v, v_as_q), "regressor: qdd has 13 entries, expected nv = 12", E);
  VecX q_next(13), q_next_short(12);
  CHECK_THROWS_WITH_AS(integrate(model, q, v_as_q, 0.1, q_next), "integrate: v has 13 entries, expected nv = 12", E);
  CHECK_THROWS_WITH_AS(integrate(model, q, v, 0.1, q_next_short), "integrate: q_next has 12 entries, expected nq = 13", E);

  // The right sizes pass, and agree with each other.
  CHECK_NOTHROW(integrate(model, q, v, 0.1, q_next));
  VecX q_moved = q_next;
  CHECK_NOTHROW(normalize(model, q_moved));
  CHECK_NOTHROW(update_transforms(model, data, q));
  CHECK_NOTHROW(coriolis_matrix(model, data, q, v));
  CHECK_NOTHROW(body_jacobian(model, data, q, J));
  CHECK_NOTHROW(space_jacobian(model, data, q, J));
  CHECK_NOTHROW(tip_pose(model, data, q));
  CHECK_NOTHROW(kinetic_energy(model, data, q, v));
  CHECK_NOTHROW(potential_energy(model, data, q));
  CHECK_NOTHROW(regressor(model, data, q, v, a));
  CHECK_NOTHROW(gravity_vector(model, data, q));
  CHECK_NOTHROW(coriolis_vector(model, data, q, v));
  CHECK_NOTHROW(nonlinear_effects(model, data, q, v));
  CHECK_NOTHROW(tip_wrench_torque(model, data, q, Vec6d::Ones()));
  const VecX tau_a = rnea(model, data, q, v, a);
  CHECK_CLOSE(aba(model, data, q, v, tau_a), a, 1e-9);
  CHECK_CLOSE(forward_dynamics(model, data, q, v, tau_a), a, 1e-9);
  CHECK_CLOSE(forward_dynamics_ltl(model, data, q, v, tau_a), a, 1e-9);
  VecX x = tau_a - nonlinear_effects(model, data, q, v);
  crba(model, data, q);
  ltl_factor(model, data);
  CHECK_NOTHROW(ltl_solve(model, data, x));
  CHECK_CLOSE(x, a, 1e-9);
}

TEST_CASE("on a tree every tip index is checked against the model's tips") {
  using E = std::invalid_argument;
  const auto model = two_arm();  // two tips: the left hand, then the right
  Data<double> data(model);
  std::mt19937 rng(32);
  const VecX q = random_configuration(rng, model), v = random_state(rng, 7), a = random_state(rng, 7);
  const Vec6d F = Vec6d::Ones();
  Matrix6X<double> J(6, 7);
  const char* const two_tips = "expected 0 <= tip < 2 (the model's tips)";
  CHECK_THROWS_WITH_AS(rnea(model, data, q, v, a, F, 2), (std::string("rnea: tip is 2, ") + two_tips).c_str(), E);
  CHECK_THROWS_WITH_AS(aba(model, data, q, v, a, F, 2), (std::string("aba: tip is 2, ") + two_tips).c_str(), E);
  CHECK_THROWS_WITH_AS(tip_pose(model, data, q, 2), (std::string("tip_pose: tip is 2, ") + two_tips).c_str(), E);
  CHECK_THROWS_WITH_AS(body_jacobian(model, data, q, J, 2), (std::string("body_jacobian: tip is 2, ") + two_tips).c_str(), E);
  CHECK_THROWS_WITH_AS(tip_wrench_torque(model, data, q, F, -1),
                       (std::string("tip_wrench_torque: tip is -1, ") + two_tips).c_str(), E);
  // The last tip is in range: its wrench enters as J_b^T F.
  CHECK_NOTHROW(body_jacobian(model, data, q, J, 1));
  CHECK_CLOSE(tip_wrench_torque(model, data, q, F, 1), VecX(J.transpose() * F), 1e-12);
  CHECK_NOTHROW(tip_pose(model, data, q, 1));
  const VecX with_wrench = rnea(model, data, q, v, a, F, 1);  // a copy: the next call overwrites data.tau
  CHECK_CLOSE(VecX(with_wrench - rnea(model, data, q, v, a)), VecX(J.transpose() * F), 1e-12);
}
