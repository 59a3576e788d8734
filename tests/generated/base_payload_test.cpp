// Run-time parameters of a floating base and of a payload at a named frame (eomgen generate
// --param base.*,payload@FRAME.*): Solo-12's header generated at build time with its trunk's body
// and a payload at its hind right foot in Params (tests/CMakeLists.txt: urdf_solo12_params),
// against the runtime model of the plain URDF with the trunk's inertia replaced and the payload's
// added to the foot's link by the runtime's own spatial algebra. At random trunks and payloads
// and at the defaults: M, h, tau, qdd, the centre of mass and the centroidal momentum.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "urdf_solo12_params.hpp"

namespace {

namespace robot = urdf_solo12_params;
using eomgen::testing::rel_error;

struct Body {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// A physical body of about `mass`: principal moments that satisfy the triangle inequality,
/// turned by a random rotation, its centre within `reach` of the frame's origin.
Body random_body(std::mt19937& rng, double mass, double reach) {
  std::uniform_real_distribution<double> u(-1, 1), moment(1e-3, 2e-2);
  Body b;
  b.mass = mass * (1 + 0.5 * u(rng));
  b.com = reach * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const double x = moment(rng), y = moment(rng);
  const double z = std::abs(x - y) + (x + y - std::abs(x - y)) * 0.5 * (u(rng) + 1);
  const Eigen::Matrix3d R = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  b.inertia = R * Eigen::Vector3d(x, y, z).asDiagonal() * R.transpose();
  return b;
}

robot::Params params_of(const Body& base, const Body& payload) {
  robot::Params p;
  p.base_mass = base.mass;
  p.base_com_x = base.com.x(), p.base_com_y = base.com.y(), p.base_com_z = base.com.z();
  p.base_ixx = base.inertia(0, 0), p.base_ixy = base.inertia(0, 1), p.base_ixz = base.inertia(0, 2);
  p.base_iyy = base.inertia(1, 1), p.base_iyz = base.inertia(1, 2), p.base_izz = base.inertia(2, 2);
  p.payload_HR_FOOT_mass = payload.mass;
  p.payload_HR_FOOT_com_x = payload.com.x(), p.payload_HR_FOOT_com_y = payload.com.y(), p.payload_HR_FOOT_com_z = payload.com.z();
  p.payload_HR_FOOT_ixx = payload.inertia(0, 0), p.payload_HR_FOOT_ixy = payload.inertia(0, 1);
  p.payload_HR_FOOT_ixz = payload.inertia(0, 2), p.payload_HR_FOOT_iyy = payload.inertia(1, 1);
  p.payload_HR_FOOT_iyz = payload.inertia(1, 2), p.payload_HR_FOOT_izz = payload.inertia(2, 2);
  return p;
}

eomgen::Model<double> plain_solo12() {
  eomgen::description::LoadOptions options;
  options.floating_base = true;
  return eomgen::model::to_runtime(eomgen::description::load(EOMGEN_URDF_DIR "/solo12.urdf", options));
}

/// The plain model with the trunk's body replaced and the payload, given in the foot's frame,
/// added to the body that frame is fixed in: M_{tip,body} carries it into the body's frame.
eomgen::Model<double> with_bodies(eomgen::Model<double> rt, const Body& base, const Body& payload) {
  using G = eomgen::SpatialInertia<double>;
  rt.G_base = G::from_com(base.mass, base.com, base.inertia);
  const auto foot = std::find_if(rt.tips.begin(), rt.tips.end(), [](const auto& t) { return t.name == "HR_FOOT"; });
  REQUIRE(foot != rt.tips.end());
  REQUIRE(foot->body >= 0);
  rt.G[static_cast<std::size_t>(foot->body)] += G::from_com(payload.mass, payload.com, payload.inertia).transformed_by(foot->M);
  return rt;
}

}  // namespace

TEST_CASE("--param base.* and payload@FRAME.*: Solo-12's header at random trunks and foot payloads equals the runtime") {
  static_assert(robot::floating_base && robot::nv == 18);
  const eomgen::Model<double> plain = plain_solo12();
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1), angle(-3.14, 3.14), rate(-2, 2), accel(-5, 5);
  double worst[6] = {};
  const char* names[6] = {"M", "h", "tau", "qdd", "center_of_mass", "A_G"};
  using V = robot::Vector<double>;
  for (int k = 0; k <= 10; ++k) {
    // k = 0: the defaults, the URDF's trunk and no payload.
    const Body base = k == 0 ? Body{plain.G_base.m, plain.G_base.com(),
                                    plain.G_base.I + plain.G_base.m * eomgen::skew<double>(plain.G_base.com()) *
                                                         eomgen::skew<double>(plain.G_base.com())}
                             : random_body(rng, 1.2, 0.05);
    const Body payload = k == 0 ? Body{} : random_body(rng, 0.3, 0.02);
    const robot::Params p = k == 0 ? robot::Params{} : params_of(base, payload);
    if (k == 0) CHECK(rel_error(robot::mass_matrix(robot::Configuration<double>::Unit(6), p),
                                robot::mass_matrix(robot::Configuration<double>::Unit(6), params_of(base, payload))) < 1e-14);
    const eomgen::Model<double> rt = with_bodies(plain, base, payload);
    eomgen::Data<double> data(rt);
    CHECK(std::abs(robot::total_mass(p) - eomgen::total_mass(rt)) <= 1e-14 * eomgen::total_mass(rt));
    for (int s = 0; s < 30; ++s) {
      robot::Configuration<double> q;
      V qd, qdd, tau;
      q.head<3>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
      q.segment<4>(3) = Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized();
      for (int i = 7; i < robot::nq; ++i) q[i] = angle(rng);
      for (int i = 0; i < robot::nv; ++i) qd[i] = rate(rng), qdd[i] = accel(rng), tau[i] = accel(rng);
      const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
      at(0, rel_error(robot::mass_matrix(q, p), eomgen::crba(rt, data, q)));
      at(1, rel_error(robot::nonlinear_effects(q, qd, p), eomgen::rnea(rt, data, q, qd, V::Zero())));
      at(2, rel_error(robot::inverse_dynamics(q, qd, qdd, p), eomgen::rnea(rt, data, q, qd, qdd)));
      at(3, rel_error(robot::forward_dynamics(q, qd, tau, p), eomgen::aba(rt, data, q, qd, tau)));
      at(4, rel_error(robot::center_of_mass(q, p), eomgen::center_of_mass(rt, data, q)));
      eomgen::Matrix6X<double> A_G(6, robot::nv);
      eomgen::centroidal_momentum_matrix(rt, data, q, A_G);
      at(5, rel_error(robot::centroidal_momentum_matrix(q, p), A_G));
    }
  }
  for (int i = 0; i < 6; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    MESSAGE(quantity << ": worst relative error " << worst[i]);
    CHECK(worst[i] < 1e-10);
  }
}
