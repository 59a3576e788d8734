// Bases that move in a plane: a URDF planar joint and --planar-base, each three joints of the model
// (prismatic x and y, revolute about the plane's normal). Checked against the same robot written
// with the three joints by hand (through the runtime's M and inverse dynamics at random states),
// against the physics of a base on the floor (M's translation block is the total mass, gravity
// pushes no planar coordinate), and for what the options refuse.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using eomgen::DescriptionError;
using eomgen::description::LoadOptions;

namespace {

const std::string data = std::string(EOMGEN_SOURCE_DIR) + "/tests/data/";

eomgen::model::Model load(const std::string& path, bool planar_base = false, bool floating_base = false) {
  LoadOptions options;
  options.planar_base = planar_base;
  options.floating_base = floating_base;
  return eomgen::description::load(path, options);
}

std::vector<std::string> joint_names(const eomgen::model::Model& m) {
  std::vector<std::string> out;
  for (const auto& j : m.joints) out.push_back(j.name.raw());
  return out;
}

/// The largest relative difference of M and of inverse dynamics between two models of one robot,
/// over 50 random states.
double worst_difference(const eomgen::model::Model& a, const eomgen::model::Model& b) {
  const eomgen::Model<double> ra = eomgen::model::to_runtime(a), rb = eomgen::model::to_runtime(b);
  eomgen::Data<double> da(ra), db(rb);
  REQUIRE(a.nv() == b.nv());
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-2, 2);
  double worst = 0;
  for (int s = 0; s < 50; ++s) {
    Eigen::VectorXd q(a.nq()), qd(a.nv()), qdd(a.nv());
    for (int k = 0; k < a.nq(); ++k) q[k] = u(rng);
    for (int k = 0; k < a.nv(); ++k) qd[k] = u(rng), qdd[k] = u(rng);
    const Eigen::MatrixXd Ma = eomgen::crba(ra, da, q), Mb = eomgen::crba(rb, db, q);
    const Eigen::VectorXd ta = eomgen::rnea(ra, da, q, qd, qdd), tb = eomgen::rnea(rb, db, q, qd, qdd);
    worst = std::max({worst, (Ma - Mb).norm() / Mb.norm(), (ta - tb).norm() / std::max(tb.norm(), 1e-9)});
  }
  return worst;
}

}  // namespace

TEST_CASE("a URDF planar joint is three joints of the model, the same robot as the three written by hand") {
  const eomgen::model::Model planar = load(data + "planar/mobile_arm.urdf");
  const eomgen::model::Model explicit_joints = load(data + "planar_equivalent/mobile_arm_explicit.urdf");
  CHECK(joint_names(planar) == std::vector<std::string>{"base_joint_x", "base_joint_y", "base_joint_yaw", "shoulder", "elbow"});
  CHECK(planar.nq() == 5);
  CHECK(planar.nv() == 5);
  CHECK(!planar.floating_base);
  CHECK(worst_difference(planar, explicit_joints) < 1e-13);
  CHECK(!eomgen::testing::contains(planar.description.raw(), "Not modelled"));
  // No warning of massless links: the two links between the three joints are the builder's.
  for (const std::string& w : planar.warnings) CHECK_MESSAGE(!eomgen::testing::contains(w, "massless"), w);
}

TEST_CASE("--planar-base puts the root link on the floor: base_x, base_y, base_yaw first, M's translation block the total mass") {
  const eomgen::model::Model on_base = load(data + "planar_equivalent/arm_on_base.urdf", true);
  CHECK(joint_names(on_base) == std::vector<std::string>{"base_x", "base_y", "base_yaw", "shoulder", "elbow"});
  CHECK(on_base.nv() == 5);
  // The planar joint's robot, its joints renamed: the same dynamics.
  CHECK(worst_difference(on_base, load(data + "planar/mobile_arm.urdf")) < 1e-13);
  // A vendor arm on a planar base: the UR5 (nq = nv = 9).
  const eomgen::model::Model ur5 = load(std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/ur5.urdf", true);
  CHECK(ur5.nv() == 9);
  const eomgen::Model<double> rt = eomgen::model::to_runtime(ur5);
  eomgen::Data<double> d(rt);
  double mass = 0;
  for (const auto& j : ur5.joints) mass += eomgen::model::evaluate(j.link.mass, ur5.defaults());
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(9);
    for (int k = 0; k < 9; ++k) q[k] = u(rng);
    const Eigen::MatrixXd M = eomgen::crba(rt, d, q);
    CHECK((M.topLeftCorner(2, 2) - mass * Eigen::Matrix2d::Identity()).norm() < 1e-12 * mass);
    // Gravity along -z does no work on x, y or yaw.
    const Eigen::VectorXd g = eomgen::rnea(rt, d, q, Eigen::VectorXd::Zero(9), Eigen::VectorXd::Zero(9));
    CHECK(g.head<3>().norm() < 1e-12 * g.norm());
  }
}

TEST_CASE("--planar-base refused with a floating base, on a YAML description, and beside a joint named base_x") {
  const auto error = [](const auto& f) -> std::string {
    try {
      f();
    } catch (const DescriptionError& e) {
      return e.what();
    }
    return "";
  };
  const std::string arm = data + "planar_equivalent/arm_on_base.urdf";
  CHECK(eomgen::testing::contains(error([&] { load(arm, true, true); }), "--planar-base: expected a planar or a floating base, found both"));
  CHECK(eomgen::testing::contains(error([&] { load(std::string(EOMGEN_SOURCE_DIR) + "/robots/ur5.yaml", true); }),
                                  "--planar-base: applies to URDF, xacro, SDF and MJCF files only"));
  // The planar base's joint names taken by the file's own.
  std::string text = eomgen::testing::read_text(arm);
  const std::string shoulder = "<joint name=\"shoulder\"";
  REQUIRE(text.find(shoulder) != std::string::npos);
  text.replace(text.find(shoulder), shoulder.size(), "<joint name=\"base_yaw\"");
  const eomgen::testing::Scratch scratch;
  CHECK(eomgen::testing::contains(error([&] { load(scratch.write("taken.urdf", text), true); }),
                                  "the planar base's joints are base_x, base_y and base_yaw; the description has a joint base_yaw"));
}
