// Run-time parameters (eomgen generate --param): the UR5's header generated at build time with
// its payload and gravity in Params (tests/CMakeLists.txt: urdf_ur5_payload), against the runtime
// on the URDF with that payload written in as a link fixed to the tip link, which the URDF reader
// merges by its own path. At random payloads and gravities, M, h, tau, qdd and the derivatives;
// and d tau/d payload_mass through an autodiff Params against differences.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/scratch.hpp"
#include "urdf_ur5_payload.hpp"

namespace {

namespace robot = urdf_ur5_payload;
using eomgen::testing::rel_error;

struct Payload {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
};

/// A physical payload: principal moments that satisfy the triangle inequality, turned by a random
/// rotation; gravity of about 9.81 m/s^2 in a random direction.
Payload random_payload(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), moment(1e-3, 2e-2);
  Payload p;
  p.mass = 0.2 + 2.4 * (u(rng) + 1);
  p.com = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const double a = moment(rng), b = moment(rng);
  const double c = std::abs(a - b) + (a + b - std::abs(a - b)) * 0.5 * (u(rng) + 1);
  const Eigen::Matrix3d R = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  p.inertia = R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose();
  p.gravity = 9.81 * Eigen::Vector3d(u(rng), u(rng), u(rng) - 2).normalized();
  return p;
}

robot::Params params_of(const Payload& p) {
  robot::Params out;
  out.payload_mass = p.mass;
  out.payload_com_x = p.com.x();
  out.payload_com_y = p.com.y();
  out.payload_com_z = p.com.z();
  out.payload_ixx = p.inertia(0, 0);
  out.payload_ixy = p.inertia(0, 1);
  out.payload_ixz = p.inertia(0, 2);
  out.payload_iyy = p.inertia(1, 1);
  out.payload_iyz = p.inertia(1, 2);
  out.payload_izz = p.inertia(2, 2);
  out.gravity_x = p.gravity.x();
  out.gravity_y = p.gravity.y();
  out.gravity_z = p.gravity.z();
  return out;
}

std::string ur5_text() {
  std::ifstream in(EOMGEN_URDF_DIR "/ur5.urdf");
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The runtime model of the UR5 with the payload as a link fixed to tool0 (the header's tip frame),
/// its centre of mass at the joint's origin.
eomgen::Model<double> merged(const eomgen::testing::Scratch& scratch, const std::string& ur5, const Payload& p) {
  std::string text = ur5;
  const auto end = text.rfind("</robot>");
  REQUIRE(end != std::string::npos);
  const Eigen::Matrix3d& I = p.inertia;
  char payload[1024];
  std::snprintf(payload, sizeof payload,
                "<joint name=\"payload_joint\" type=\"fixed\"><parent link=\"tool0\"/><child link=\"payload\"/>"
                "<origin xyz=\"%.17g %.17g %.17g\" rpy=\"0 0 0\"/></joint>\n"
                "<link name=\"payload\"><inertial><mass value=\"%.17g\"/><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>"
                "<inertia ixx=\"%.17g\" ixy=\"%.17g\" ixz=\"%.17g\" iyy=\"%.17g\" iyz=\"%.17g\" izz=\"%.17g\"/></inertial></link>\n",
                p.com.x(), p.com.y(), p.com.z(), p.mass, I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2));
  text.insert(end, payload);
  eomgen::Model<double> rt = eomgen::model::to_runtime(eomgen::description::load(scratch.write("ur5_payload.urdf", text)));
  rt.gravity = p.gravity;
  return rt;
}

}  // namespace

TEST_CASE("--param payload and gravity: the header at random payloads equals the URDF with the payload as a fixed link") {
  const eomgen::testing::Scratch scratch;
  const std::string ur5 = ur5_text();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.14, 3.14), rate(-2, 2), accel(-5, 5);
  double worst[6] = {};
  const char* names[6] = {"M", "h", "tau", "qdd", "dtau/dq", "dtau/dqd"};
  using V = robot::Vector<double>;
  for (int k = 0; k < 10; ++k) {
    const Payload payload = random_payload(rng);
    const robot::Params p = params_of(payload);
    const eomgen::Model<double> rt = merged(scratch, ur5, payload);
    eomgen::Data<double> data(rt);
    const auto rnea = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) -> Eigen::VectorXd {
      return eomgen::rnea(rt, data, q, qd, qdd);
    };
    for (int s = 0; s < 50; ++s) {
      V q, qd, qdd, tau;
      for (int i = 0; i < robot::dof; ++i) q[i] = angle(rng), qd[i] = rate(rng), qdd[i] = accel(rng), tau[i] = 20 * accel(rng);
      const auto at = [&](int i, double e) { worst[i] = std::max(worst[i], e); };
      const Eigen::MatrixXd M = eomgen::crba(rt, data, q);
      const robot::DynamicsTerms<double> terms = robot::dynamics_terms(q, qd, p);
      at(0, rel_error(robot::mass_matrix(q, p), M));
      at(0, rel_error(terms.M, M));
      const Eigen::VectorXd h = rnea(q, qd, V::Zero());
      at(1, rel_error(terms.h, h));
      at(2, rel_error(robot::inverse_dynamics(q, qd, qdd, p), rnea(q, qd, qdd)));
      at(3, rel_error(robot::forward_dynamics(q, qd, tau, p), eomgen::aba(rt, data, q, qd, tau)));
      // The derivatives against fourth-order central differences of the runtime.
      const robot::InverseDynamicsDerivatives<double> d = robot::inverse_dynamics_derivatives(q, qd, qdd, p);
      Eigen::MatrixXd dq(robot::dof, robot::dof), dqd(robot::dof, robot::dof);
      const double e = 1e-3;
      for (int j = 0; j < robot::dof; ++j) {
        const V u = V::Unit(j);
        dq.col(j) = (8 * (rnea(q + e * u, qd, qdd) - rnea(q - e * u, qd, qdd)) - rnea(q + 2 * e * u, qd, qdd) + rnea(q - 2 * e * u, qd, qdd)) / (12 * e);
        dqd.col(j) = (8 * (rnea(q, qd + e * u, qdd) - rnea(q, qd - e * u, qdd)) - rnea(q, qd + 2 * e * u, qdd) + rnea(q, qd - 2 * e * u, qdd)) / (12 * e);
      }
      at(4, rel_error(d.dtau_dq, dq));
      at(5, rel_error(d.dtau_dqd, dqd));
    }
  }
  for (int i = 0; i < 6; ++i) {
    const std::string quantity = names[i];
    CAPTURE(quantity);
    MESSAGE(quantity << ": worst relative error " << worst[i]);
    CHECK(worst[i] < (i == 4 || i == 5 ? 1e-7 : 1e-10));
  }
}

TEST_CASE("--param payload: d tau/d payload_mass through an autodiff Params equals the runtime's difference") {
  // tau is affine in the payload's mass (its centre and its inertia about it held), so the
  // runtime's difference over a unit of mass is its derivative exactly, up to rounding.
  const eomgen::testing::Scratch scratch;
  const std::string ur5 = ur5_text();
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-3.14, 3.14), rate(-2, 2), accel(-5, 5);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  for (int k = 0; k < 3; ++k) {
    Payload payload = random_payload(rng);
    robot::ParamsOf<AD> p;
    const robot::Params values = params_of(payload);
    p.payload_mass = AD(values.payload_mass, 1, 0);
    p.payload_com_x = values.payload_com_x, p.payload_com_y = values.payload_com_y, p.payload_com_z = values.payload_com_z;
    p.payload_ixx = values.payload_ixx, p.payload_ixy = values.payload_ixy, p.payload_ixz = values.payload_ixz;
    p.payload_iyy = values.payload_iyy, p.payload_iyz = values.payload_iyz, p.payload_izz = values.payload_izz;
    p.gravity_x = values.gravity_x, p.gravity_y = values.gravity_y, p.gravity_z = values.gravity_z;
    const eomgen::Model<double> rt0 = merged(scratch, ur5, payload);
    payload.mass += 1;
    const eomgen::Model<double> rt1 = merged(scratch, ur5, payload);
    eomgen::Data<double> data0(rt0), data1(rt1);
    for (int s = 0; s < 20; ++s) {
      robot::Vector<double> q, qd, qdd;
      for (int i = 0; i < robot::dof; ++i) q[i] = angle(rng), qd[i] = rate(rng), qdd[i] = accel(rng);
      const robot::Vector<AD> tau = robot::inverse_dynamics(q.cast<AD>(), qd.cast<AD>(), qdd.cast<AD>(), p);
      Eigen::VectorXd dtau_dm(robot::dof), value(robot::dof);
      for (int i = 0; i < robot::dof; ++i) dtau_dm[i] = tau[i].derivatives()[0], value[i] = tau[i].value();
      const Eigen::VectorXd tau0 = eomgen::rnea(rt0, data0, q, qd, qdd);
      CHECK(rel_error(value, tau0) < 1e-10);
      CHECK(rel_error(dtau_dm, eomgen::rnea(rt1, data1, q, qd, qdd) - tau0) < 1e-8);
    }
  }
}
