// What a legged robot's controller asks of the runtime: the total mass, the centre of mass's
// Jacobian, the centroidal momentum matrix and its bias, and a contact point's Jacobian and its
// Jdot qd. Each against central differences of the quantity it differentiates, against the
// momentum summed body by body, against a free body's closed form, and against Newton and Euler:
// the centroidal momentum changes by the external wrenches alone.
#include <doctest/doctest.h>

#include <cmath>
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

/// `model` with joint `follower` driven by joint `leader`'s coordinate (a URDF mimic), for each
/// (follower, leader) pair, theta_follower = multiplier theta_leader + offset.
Model<double> mimic(Model<double> model, const std::vector<std::pair<int, int>>& pairs, double multiplier, double offset) {
  const auto n = static_cast<std::size_t>(model.joints());
  std::vector<int> coordinate(n);
  std::vector<double> mult(n, 1.0), off(n, 0.0);
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int leader = -1;
    for (const auto& [f, l] : pairs)
      if (static_cast<std::size_t>(f) == i) leader = l;
    if (leader < 0) {
      coordinate[i] = next++;
    } else {
      coordinate[i] = coordinate[static_cast<std::size_t>(leader)];
      mult[i] = multiplier;
      off[i] = offset;
    }
  }
  const std::string name = model.name;
  model = with_coupling(std::move(model), coordinate, mult, off);
  model.name = name + "_coupled";
  return model;
}

/// Fixed chains and trees, floating bases, and coupled models of both kinds.
std::vector<Model<double>> robots() {
  std::mt19937 rng(7);
  auto floating_tree = with_floating_base(random_tree({-1, 0, 1, 0, 3, 4, -1, 6, 7}, 4), random_inertia(rng));
  floating_tree.name = "tree9_floating";
  return {planar_2r(1.3, 0.7, 0.9, 0.6, 9.81),
          ur5(),
          panda(),
          random_chain(7, 11),
          two_arm(),
          quadruped(false),
          random_tree({-1, 0, 1, 0, 3, -1, 5}, 7),
          free_body(),
          floating_ur5(),
          quadruped(true),
          floating_tree,
          // The wrists follow the elbows; each knee follows its hip's flexion.
          mimic(two_arm(), {{3, 2}, {6, 5}}, 0.5, 0.1),
          mimic(quadruped(true), {{2, 1}, {5, 4}, {8, 7}, {11, 10}}, -1.6, 0.4)};
}


/// h_G summed body by body, apart from A_G's composite inertias: each body's linear momentum
/// m v_com and its angular momentum about c, R I_c omega + (p_com - c) x m v_com, in {0}, from the
/// body twists kinetic_energy leaves in data (V_i = (omega, v) in {i}) and the link poses walked
/// from data.T.
Vec6d momentum_by_bodies(const Model<double>& model, Data<double>& data, const VecX& q, const VecX& qd) {
  const Vec3d c = center_of_mass(model, data, q);
  kinetic_energy(model, data, q, qd);
  Vec6d h = Vec6d::Zero();
  const auto add = [&](const SpatialInertia<double>& G, const Transform<double>& T_0i, const Vec6d& V) {
    if (G.m == 0) return;
    const Vec3d c_i = G.h / G.m;
    const Mat3d C = skew<double>(c_i);
    const Mat3d I_c = G.I + G.m * C * C;  // from_com's Steiner's theorem, undone
    const Vec3d omega = V.head<3>();
    const Vec3d v_com = T_0i.R * (V.tail<3>() + omega.cross(c_i));
    const Vec3d p_com = T_0i.p + T_0i.R * c_i;
    h.head<3>() += T_0i.R * (I_c * omega) + (p_com - c).cross(G.m * v_com);
    h.tail<3>() += G.m * v_com;
  };
  if (model.floating) add(model.G_base, data.T_0b, data.V_b);
  std::vector<Transform<double>> T_0i;
  for (int i = 0; i < model.joints(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int p = model.parent[u];
    T_0i.push_back((p >= 0 ? T_0i[static_cast<std::size_t>(p)] : data.T_0b) * data.T[u].inverse());
    add(model.G[u], T_0i[u], data.V[u]);
  }
  return h;
}

}  // namespace

TEST_CASE("total_mass: every body's, a floating base's too") {
  CHECK(total_mass(planar_2r(1.3, 0.7, 0.9, 0.6, 9.81)) == doctest::Approx(2.0).epsilon(1e-15));
  // robots.hpp's quadruped: four legs of 0.6 + 0.9 + 0.3 kg, and a 6 kg trunk when it floats.
  CHECK(total_mass(quadruped(false)) == doctest::Approx(7.2).epsilon(1e-15));
  CHECK(total_mass(quadruped(true)) == doctest::Approx(13.2).epsilon(1e-15));
  const Model<double> body = free_body();
  CHECK(total_mass(body) == body.G_base.m);
  CHECK(body.G_base.m > 0);
  // A coupled model has the same bodies.
  CHECK(total_mass(mimic(quadruped(true), {{2, 1}}, 2.0, 0.0)) == total_mass(quadruped(true)));
}

TEST_CASE("center_of_mass_jacobian: central differences of center_of_mass along qd; M J_com is A_G's linear rows") {
  for (const auto& model : robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix3Xd J(3, n);
    Matrix6Xd A_G(6, n);
    std::mt19937 rng(101);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
      center_of_mass_jacobian(model, data, q, J);
      const double dt = 1e-6;
      const Vec3d c_p = center_of_mass(model, data, moved(model, q, qd, dt));
      const Vec3d c_m = center_of_mass(model, data, moved(model, q, qd, -dt));
      const Vec3d cdot = (c_p - c_m) / (2 * dt);
      CHECK(cdot.norm() > 1e-3);  // the robot does move its centre of mass
      CHECK_CLOSE(Vec3d(J * qd), cdot, 1e-7);
      centroidal_momentum_matrix(model, data, q, A_G);
      CHECK(rel_error(MatX(total_mass(model) * J), MatX(A_G.bottomRows<3>()), 0.0) < 1e-12);
    }
  }
}

TEST_CASE("centroidal_momentum_matrix: A_G qd is the momentum summed body by body about the centre of mass") {
  for (const auto& model : robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix6Xd A_G(6, n);
    std::mt19937 rng(102);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
      centroidal_momentum_matrix(model, data, q, A_G);
      const Vec6d h = momentum_by_bodies(model, data, q, qd);
      CHECK(h.norm() > 1e-3);
      CHECK(rel_error(Vec6d(A_G * qd), h, 0.0) < 1e-12);
      // And it is the momentum's column per velocity: A_G e_j for each j.
      for (int j = 0; j < n; ++j)
        CHECK(rel_error(Vec6d(A_G.col(j)), momentum_by_bodies(model, data, q, VecX::Unit(n, j)), 1e-12) < 1e-12);
    }
  }
}

TEST_CASE("centroidal_momentum_matrix of a single free body: R I_c R^T on omega in {0}, m on the centre's velocity") {
  // One body with mass m, centre of mass r in {b} and inertia I_c about it; qd = (omega_b, v_b) in
  // {b}, T_0b = (R, p). Its centre moves at v_G = R (v_b + omega_b x r) and it spins at
  // omega_0 = R omega_b, so h_G = (R I_c R^T omega_0, m v_G) = (R I_c omega_b, m R v_b - m R [r] omega_b):
  //   A_G = [[R I_c, 0], [-m R [r], m R]].
  const Model<double> body = free_body();
  const SpatialInertia<double>& G = body.G_base;
  const double m = G.m;
  const Vec3d r = G.h / m;
  const Mat3d I_c = G.I + m * skew<double>(r) * skew<double>(r);
  REQUIRE(r.norm() > 1e-3);  // the body's frame is off its centre of mass
  Data<double> data(body);
  Matrix6Xd A_G(6, 6);
  std::mt19937 rng(103);
  for (int k = 0; k < 10; ++k) {
    const VecX q = random_configuration(rng, body, 2.0);
    const Mat3d R = base_pose<double>(q).R;
    centroidal_momentum_matrix(body, data, q, A_G);
    CHECK_CLOSE(Mat3d(A_G.topLeftCorner<3, 3>()), Mat3d(R * I_c), 1e-13);
    CHECK(A_G.topRightCorner<3, 3>().norm() < 1e-13);
    CHECK_CLOSE(Mat3d(A_G.bottomLeftCorner<3, 3>()), Mat3d(-m * R * skew<double>(r)), 1e-13);
    CHECK_CLOSE(Mat3d(A_G.bottomRightCorner<3, 3>()), Mat3d(m * R), 1e-13);
    // In {0}'s terms: omega_0 and v_G map to R I_c R^T omega_0 and m v_G.
    const Vec3d omega_0 = random_vector(rng, 2), v_G = random_vector(rng, 2);
    VecX qd(6);
    qd << R.transpose() * omega_0, R.transpose() * v_G - (R.transpose() * omega_0).cross(r);
    CHECK_CLOSE(Vec3d((A_G * qd).head<3>()), Vec3d(R * I_c * R.transpose() * omega_0), 1e-13);
    CHECK_CLOSE(Vec3d((A_G * qd).tail<3>()), Vec3d(m * v_G), 1e-13);
  }
}

TEST_CASE("centroidal_momentum_bias: central differences of A_G(q(t)) qd along qd, qd held") {
  for (const auto& model : robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix6Xd A_p(6, n), A_m(6, n);
    std::mt19937 rng(104);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
      const double dt = 1e-6;
      centroidal_momentum_matrix(model, data, moved(model, q, qd, dt), A_p);
      centroidal_momentum_matrix(model, data, moved(model, q, qd, -dt), A_m);
      const Vec6d rate = (A_p - A_m) * qd / (2 * dt);
      const Vec6d bias = centroidal_momentum_bias(model, data, q, qd);
      CHECK(rate.norm() > 1e-2);
      CHECK_CLOSE(bias, rate, 1e-7);
      // Quadratic in qd: twice the rates, four times the bias.
      CHECK_CLOSE(centroidal_momentum_bias(model, data, q, VecX(2 * qd)), Vec6d(4 * bias), 1e-12);
    }
  }
}

TEST_CASE("the centroidal momentum changes by the external wrenches alone: gravity's, and the fixed base's") {
  for (const auto& model : robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix6Xd A_G(6, n);
    const double M = total_mass(model);
    std::mt19937 rng(105);
    for (int k = 0; k < 5; ++k) {
      const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
      // A floating robot with no joint torque and no wrench on its base only falls: d/dt h_G =
      // (0, M g). A fixed one is also held by its base, through its root joints, and moved by tau.
      const VecX tau = model.floating ? VecX(VecX::Zero(n)) : random_state(rng, n, 5.0);
      const VecX qdd = aba(model, data, q, qd, tau);
      centroidal_momentum_matrix(model, data, q, A_G);
      const Vec6d h_rate = A_G * qdd + centroidal_momentum_bias(model, data, q, qd);
      const Vec3d c = center_of_mass(model, data, q);
      Vec6d wrench;
      wrench << Vec3d::Zero(), M * model.gravity;
      if (!model.floating) {
        rnea(model, data, q, qd, qdd);
        const Vec6d F_0 = data.F_b;  // the base's wrench on the robot, about {0}'s origin
        wrench.head<3>() += F_0.head<3>() - c.cross(Vec3d(F_0.tail<3>()));
        wrench.tail<3>() += F_0.tail<3>();
      }
      CHECK(h_rate.norm() > 1);
      CHECK_CLOSE(h_rate, wrench, 1e-9);
    }
  }
}

TEST_CASE("contact_jacobian: R_0tip times J_b's linear rows, central differences of the tip's position") {
  for (const auto& model : robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix3Xd J(3, n);
    Matrix6Xd Jb(6, n);
    std::mt19937 rng(106);
    for (int tip = 0; tip < static_cast<int>(model.tips.size()); ++tip) {
      CAPTURE(tip);
      for (int k = 0; k < 3; ++k) {
        const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
        contact_jacobian(model, data, q, J, tip);
        body_jacobian(model, data, q, Jb, tip);
        const Mat3d R = tip_pose(model, data, q, tip).R;
        CHECK(rel_error(MatX(J), MatX(R * Jb.bottomRows<3>()), 1e-12) < 1e-12);
        const double dt = 1e-6;
        const Vec3d p_p = tip_pose(model, data, moved(model, q, qd, dt), tip).p;
        const Vec3d p_m = tip_pose(model, data, moved(model, q, qd, -dt), tip).p;
        const Vec3d pdot = (p_p - p_m) / (2 * dt);
        CHECK(pdot.norm() > 1e-3);
        CHECK_CLOSE(Vec3d(J * qd), pdot, 1e-7);
      }
    }
  }
}

TEST_CASE("contact_jacobian_dot_times_qd: central differences of J(q(t)) qd along qd, and the point's acceleration") {
  for (const auto& model : robots()) {
    CAPTURE(model.name);
    const int n = model.nv();
    Data<double> data(model);
    Matrix3Xd J_p(3, n), J_m(3, n), J(3, n);
    std::mt19937 rng(107);
    for (int tip = 0; tip < static_cast<int>(model.tips.size()); ++tip) {
      CAPTURE(tip);
      for (int k = 0; k < 3; ++k) {
        const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
        const double dt = 1e-6;
        contact_jacobian(model, data, moved(model, q, qd, dt), J_p, tip);
        contact_jacobian(model, data, moved(model, q, qd, -dt), J_m, tip);
        const Vec3d rate = (J_p - J_m) * qd / (2 * dt);
        const Vec3d Jdot_qd = contact_jacobian_dot_times_qd(model, data, q, qd, tip);
        CHECK(rate.norm() > 1e-2);
        CHECK_CLOSE(Jdot_qd, rate, 1e-7);
        // With qdd as well: the point's acceleration J qdd + Jdot qd is the second central
        // difference of its position along q(t) = q + qd t + qdd t^2 / 2 (a fixed base's
        // coordinates; a floating base's q is not a vector space).
        if (model.floating) continue;
        const VecX qdd = random_state(rng, n, 3.0);
        const double h = 1e-4;
        const auto p_at = [&](double t) { return tip_pose(model, data, VecX(q + qd * t + qdd * (t * t / 2)), tip).p; };
        const Vec3d pddot = (p_at(h) - 2 * p_at(0) + p_at(-h)) / (h * h);
        contact_jacobian(model, data, q, J, tip);
        CHECK_CLOSE(Vec3d(J * qdd + Jdot_qd), pddot, 1e-5);
      }
    }
  }
}

TEST_CASE("a robot without mass: no centre of mass to move, no momentum") {
  Model<double> model = quadruped(true);
  model.G_base = SpatialInertia<double>();
  for (SpatialInertia<double>& G : model.G) G = SpatialInertia<double>();
  const int n = model.nv();
  Data<double> data(model);
  Matrix3Xd J = Matrix3Xd::Ones(3, n);
  Matrix6Xd A_G = Matrix6Xd::Ones(6, n);
  std::mt19937 rng(108);
  const VecX q = random_configuration(rng, model, M_PI), qd = random_state(rng, n, 2.0);
  CHECK(total_mass(model) == 0);
  center_of_mass_jacobian(model, data, q, J);
  centroidal_momentum_matrix(model, data, q, A_G);
  CHECK(J.isZero(0));
  CHECK(A_G.isZero(0));
  CHECK(centroidal_momentum_bias(model, data, q, qd).isZero(0));
  // The contact point still moves.
  Matrix3Xd Jc(3, n);
  contact_jacobian(model, data, q, Jc, 0);
  CHECK(Jc.norm() > 0.1);
}

TEST_CASE("the centroidal and contact functions refuse arguments of the wrong size or a tip out of range") {
  using E = std::invalid_argument;
  const auto model = quadruped(true);  // nq = 19, nv = 18, four tips
  Data<double> data(model);
  std::mt19937 rng(109);
  const VecX q = random_configuration(rng, model), qd = random_state(rng, 18), v17 = VecX::Zero(17), v18 = VecX::Zero(18);
  Matrix3Xd J(3, 18), J17(3, 17);
  Matrix6Xd A(6, 18), A19(6, 19);
  CHECK_THROWS_WITH_AS(center_of_mass_jacobian(model, data, v18, J),
                       "center_of_mass_jacobian: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(center_of_mass_jacobian(model, data, q, J17),
                       "center_of_mass_jacobian: J has 17 columns, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(centroidal_momentum_matrix(model, data, v18, A),
                       "centroidal_momentum_matrix: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(centroidal_momentum_matrix(model, data, q, A19),
                       "centroidal_momentum_matrix: A_G has 19 columns, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(centroidal_momentum_bias(model, data, v18, qd),
                       "centroidal_momentum_bias: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(centroidal_momentum_bias(model, data, q, v17),
                       "centroidal_momentum_bias: qd has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(contact_jacobian(model, data, v18, J), "contact_jacobian: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(contact_jacobian(model, data, q, J17), "contact_jacobian: J has 17 columns, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(contact_jacobian(model, data, q, J, 4),
                       "contact_jacobian: tip is 4, expected 0 <= tip < 4 (the model's tips)", E);
  CHECK_THROWS_WITH_AS(contact_jacobian_dot_times_qd(model, data, v18, qd),
                       "contact_jacobian_dot_times_qd: q has 18 entries, expected nq = 19", E);
  CHECK_THROWS_WITH_AS(contact_jacobian_dot_times_qd(model, data, q, v17),
                       "contact_jacobian_dot_times_qd: qd has 17 entries, expected nv = 18", E);
  CHECK_THROWS_WITH_AS(contact_jacobian_dot_times_qd(model, data, q, qd, -1),
                       "contact_jacobian_dot_times_qd: tip is -1, expected 0 <= tip < 4 (the model's tips)", E);
  // The checks come before any write: a refused call leaves its output as it was.
  J.setConstant(7);
  CHECK_THROWS_AS(contact_jacobian(model, data, q, J, 4), E);
  CHECK(J == Matrix3Xd::Constant(3, 18, 7));
  // The right sizes pass, at every tip.
  CHECK_NOTHROW(center_of_mass_jacobian(model, data, q, J));
  CHECK_NOTHROW(centroidal_momentum_matrix(model, data, q, A));
  CHECK_NOTHROW(centroidal_momentum_bias(model, data, q, qd));
  for (int tip = 0; tip < 4; ++tip) {
    CHECK_NOTHROW(contact_jacobian(model, data, q, J, tip));
    CHECK_NOTHROW(contact_jacobian_dot_times_qd(model, data, q, qd, tip));
  }
}
