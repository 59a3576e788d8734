// The YAML description of trees and floating bases (parent:, tips:, base:): what the reader
// builds, that the structured form derived from it equals the runtime's RNEA and CRBA on the same
// tree, and the errors a tree description can hold.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <string>

#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/properties.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/verify.hpp"

using eomgen::DescriptionError;
using eomgen::description::parse_yaml;

namespace {

const std::string robots = std::string(EOMGEN_SOURCE_DIR) + "/robots/";
const std::string trees = std::string(EOMGEN_SOURCE_DIR) + "/tests/data/trees/";

void check_verified(const eomgen::model::Model& m) {
  const eomgen::symbolic::VerifyResult r = eomgen::symbolic::verify(m, 200);
  CAPTURE(r.text(m.name));
  REQUIRE(!r.rows.empty());
  CHECK(r.passed());
}

/// The error parse_yaml gives for `text`, as "line:column field: message".
std::string error_of(const std::string& text) {
  try {
    parse_yaml(text, "tree.yaml");
  } catch (const DescriptionError& e) {
    return e.what();
  }
  return "no error";
}

const std::string header = "name: t\nkinematics: frames\njoints:\n";
const std::string joint_a =
    "  - {name: a, type: revolute, axis: [0, 0, 1], link: {name: la, mass: 1, inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}}\n";
const std::string joint_b =
    "  - {name: b, type: revolute, axis: [0, 1, 0], origin: {xyz: [0.3, 0, 0]}, link: {name: lb, mass: 1, com: [0.1, 0, 0]}}\n";

}  // namespace

TEST_CASE("yaml trees: parent: and tips: make the tree, the structured form equals the runtime on it") {
  const auto m = eomgen::description::load(robots + "torso_two_arms.yaml");
  REQUIRE(m.dof() == 7);
  std::vector<int> parents;
  for (const auto& j : m.joints) parents.push_back(j.parent);
  CHECK(parents == std::vector<int>{-1, 0, 1, 2, 0, 4, 5});
  CHECK(m.depth_first());
  CHECK(!m.is_chain());
  REQUIRE(m.tips.size() == 2);
  CHECK(m.tips[0].name == "left_tool");
  CHECK(m.tips[0].link == 3);
  CHECK(m.tips[1].name == "right_tool");
  CHECK(m.tips[1].link == 6);
  check_verified(m);

  // The arms are on different branches: M couples them only through the torso joint.
  const auto rt = eomgen::model::to_runtime(m);
  eomgen::Data<double> data(rt);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(7, -1.2, 0.9);
  const Eigen::MatrixXd M = eomgen::crba(rt, data, q);
  CHECK(M.block(1, 4, 3, 3).norm() == 0);
  CHECK(M.block(1, 1, 3, 3).norm() > 0.01);
}

TEST_CASE("yaml trees: a joint on a fixed joint hangs where the fixed joint's frame is, and its body joins the parent's link") {
  // mount: fixed on a at (0, 0.1, 0) turned pi/2 about z; b on mount at (0.2, 0, 0): b's frame is
  // at (0, 0.3, 0) in a's, turned pi/2, and the mount's 0.5 kg is a's.
  const std::string tree = header + joint_a +
                           "  - {name: mount, type: fixed, origin: {xyz: [0, 0.1, 0], rpy: [0, 0, pi/2]}, link: {name: lm, mass: 0.5, com: [0, 0, 0.05]}}\n"
                           "  - {name: c, type: prismatic, parent: a, axis: [1, 0, 0], origin: {xyz: [0, 0, 0.2]}, link: {name: lc, mass: 0.3}}\n"
                           "  - {name: b, type: revolute, parent: mount, axis: [0, 1, 0], origin: {xyz: [0.2, 0, 0]}, link: {name: lb, mass: 1, com: [0.1, 0, 0]}}\n";
  const std::string by_hand = header +
                              "  - {name: a, type: revolute, axis: [0, 0, 1], link: {name: la, bodies: [{mass: 1, inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}, "
                              "{mass: 0.5, origin: {xyz: [0, 0.1, 0.05]}}]}}\n"
                              "  - {name: c, type: prismatic, axis: [1, 0, 0], origin: {xyz: [0, 0, 0.2]}, link: {name: lc, mass: 0.3}}\n"
                              "  - {name: b, type: revolute, parent: a, axis: [0, 1, 0], origin: {xyz: [0, 0.3, 0], rpy: [0, 0, pi/2]}, link: {name: lb, mass: 1, com: [0.1, 0, 0]}}\n";
  const auto m = parse_yaml(tree, "tree.yaml"), expected = parse_yaml(by_hand, "by_hand.yaml");
  REQUIRE(m.dof() == 3);
  CHECK(m.joints[1].parent == 0);
  CHECK(m.joints[2].parent == 0);
  // Default tips of a tree: one per leaf joint, named after its link.
  REQUIRE(m.tips.size() == 2);
  CHECK(m.tips[0].name == "lc");
  CHECK(m.tips[1].name == "lb");
  eomgen::testing::check_same_dynamics(eomgen::model::to_runtime(m), eomgen::model::to_runtime(expected), 1e-12);
  check_verified(m);
}

TEST_CASE("yaml trees: a floating base: q has the base's 7 entries and v its 6, and the structured form equals the runtime") {
  const auto m = eomgen::description::load(trees + "floating_branches.yaml");
  CHECK(m.floating_base);
  CHECK(m.nq() == 10);
  CHECK(m.nv() == 9);
  check_verified(m);
  // The base rows of M are the whole robot's composite inertia: its translational block is the
  // total mass times the identity, whatever the joints.
  const auto rt = eomgen::model::to_runtime(m);
  eomgen::Data<double> data(rt);
  Eigen::VectorXd q(10);
  q << 0.3, -0.2, 1.0, 0.1, 0.2, 0.3, 0.9, 0.7, -1.1, 0.05;
  q.segment<4>(3).normalize();
  const Eigen::MatrixXd M = eomgen::crba(rt, data, q);
  const double total = 5 + 1 + 0.5 + 0.7;
  CHECK((M.block<3, 3>(3, 3) - total * Eigen::Matrix3d::Identity()).norm() < 1e-12);
}

TEST_CASE("yaml trees: errors name the field and where it is") {
  struct Case {
    std::string text, field, says;
  };
  const Case cases[] = {
      {header + joint_a + "  - {name: b, type: revolute, parent: x, axis: [0, 1, 0]}\n", "joints[1].parent",
       "expected base or the name of a joint listed above, found 'x'"},
      {header + joint_a + "  - {name: b, type: revolute, parent: b, axis: [0, 1, 0]}\n", "joints[1].parent", "listed above"},
      {header + joint_a + joint_b + "  - {name: c, type: revolute, parent: base, axis: [0, 1, 0]}\n" +
           "  - {name: d, type: revolute, parent: b, axis: [0, 1, 0]}\n",
       "joints[3].parent", "depth first"},
      {"name: t\nkinematics: dh\nconvention: standard\njoints:\n  - {name: a, type: revolute}\n  - {name: b, type: revolute, parent: base}\n",
       "joints[1].parent", "dh describes a chain"},
      {header + joint_a + "tip: {xyz: [0, 0, 0]}\ntips: [{link: la}]\n", "tips", "not both"},
      {header + joint_a + "tips: [{link: lz}]\n", "tips[0].link", "expected base or the name of a link, found 'lz'"},
      {header + "  - {name: base, type: revolute, axis: [0, 0, 1]}\n", "joints[0].name", "'base' names the base"},
      {"name: t\nbase: {type: free}\n" + header.substr(8) + joint_a, "base.type", "expected fixed or floating"},
      {"name: t\nbase: {type: fixed, link: {mass: 1}}\n" + header.substr(8) + joint_a, "base.link", "welded to the world"},
      {"name: t\nbase: {type: floating, link: {mass: -1}}\n" + header.substr(8) + joint_a, "base.link.mass", "expected a mass >= 0"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string e = error_of(c.text);
    CHECK(e.find("tree.yaml:") == 0);
    CHECK(e.find(c.field) != std::string::npos);
    CHECK(e.find(c.says) != std::string::npos);
  }
}

TEST_CASE("yaml trees: the closed form of a planar tree, branches uncoupled in M exactly, equals the runtime") {
  // Link 1 carries two branches, joint 2 and joint 3.
  const std::string text =
      "name: tree3\nparameters: {m1: 1.5, m2: 1, m3: 0.7, L: 0.8, g: 9.81}\ngravity: [0, -g, 0]\nkinematics: frames\njoints:\n"
      "  - {name: j1, type: revolute, axis: [0, 0, 1], link: {mass: m1, com: [L, 0, 0]}}\n"
      "  - {name: j2, type: revolute, axis: [0, 0, 1], origin: {xyz: [L, 0, 0]}, link: {mass: m2, com: [L, 0, 0]}}\n"
      "  - {name: j3, type: revolute, parent: j1, axis: [0, 0, 1], origin: {xyz: [L, 0, 0]}, link: {mass: m3, com: [0, L, 0]}}\n";
  const auto m = parse_yaml(text, "tree3.yaml");
  const eomgen::symbolic::Equations eq = eomgen::symbolic::derive_closed_form(m);
  CHECK(eq.M(1, 2).is_zero());
  CHECK(eq.M(2, 1).is_zero());
  CHECK(!eq.M(0, 2).is_zero());
  const eomgen::symbolic::VerifyResult r = eomgen::symbolic::verify(m, eq, 200);
  CAPTURE(r.text(m.name));
  CHECK(r.passed());
}
