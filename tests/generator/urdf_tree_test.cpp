// The URDF importer on kinematic trees: the whole tree by default, the sub-tree to a --tip list,
// the root link as a floating base; checked against chains loaded separately (through the
// runtime), against the masses written in the file, and for the errors a tree can hold.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <random>
#include <string>

#include "description/load.hpp"
#include "description/urdf.hpp"
#include "description/yaml_description.hpp"
#include "emit/yaml_writer.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/properties.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

namespace fs = std::filesystem;
using eomgen::DescriptionError;
using eomgen::description::LoadOptions;
using eomgen::description::load_urdf;
using eomgen::model::evaluate;
using eomgen::model::evaluate_mat3;
using eomgen::model::evaluate_vec3;
using eomgen::testing::Scratch;

namespace {

const std::string urdf_dir = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/";
const std::string solo12 = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/solo12.urdf";
const GiNaC::exmap no_values;

eomgen::model::Model load(const std::string& path, const std::optional<std::string>& tip = std::nullopt,
                          bool floating_base = false) {
  LoadOptions options;
  options.tip = tip;
  options.floating_base = floating_base;
  // The Panda's mimic finger a joint of its own: these tests compare its tree and chains joint by
  // joint (its coupling is tests/generator/mimic_test.cpp's).
  options.mimic = eomgen::description::MimicPolicy::independent;
  return load_urdf(path, options);
}

std::string error_of(const std::string& path, const std::optional<std::string>& tip = std::nullopt) {
  try {
    load(path, tip);
  } catch (const DescriptionError& e) {
    return e.what();
  }
  FAIL("no DescriptionError for " << path);
  return "";
}

std::vector<int> parents(const eomgen::model::Model& m) {
  std::vector<int> out;
  for (const auto& j : m.joints) out.push_back(j.parent);
  return out;
}
using eomgen::testing::tip_names;
std::vector<int> tip_links(const eomgen::model::Model& m) {
  std::vector<int> out;
  for (const auto& t : m.tips) out.push_back(t.link);
  return out;
}

/// Body b, placed in a's frame by X_ab, welded to body a (numerically, Steiner's theorem).
eomgen::model::Body welded(const eomgen::model::Body& a, const eomgen::model::Body& b, const eomgen::model::Pose& X_ab) {
  const double ma = evaluate(a.mass, no_values), mb = evaluate(b.mass, no_values);
  const Eigen::Matrix3d R = evaluate_mat3(X_ab.R, no_values);
  const Eigen::Vector3d ca = evaluate_vec3(a.com, no_values);
  const Eigen::Vector3d cb = R * evaluate_vec3(b.com, no_values) + evaluate_vec3(X_ab.p, no_values);
  const Eigen::Vector3d c = (ma * ca + mb * cb) / (ma + mb);
  const auto steiner = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d I = evaluate_mat3(a.inertia, no_values) + steiner(ma, ca - c) +
                            R * evaluate_mat3(b.inertia, no_values) * R.transpose() + steiner(mb, cb - c);
  eomgen::model::Body out;
  out.mass = GiNaC::numeric(ma + mb);
  out.com = eomgen::model::vec3(GiNaC::numeric(c[0]), GiNaC::numeric(c[1]), GiNaC::numeric(c[2]));
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned k = 0; k < 3; ++k) out.inertia(r, k) = GiNaC::numeric(I(static_cast<int>(r), static_cast<int>(k)));
  return out;
}

/// The total mass of a model: its links and, with a floating base, the base.
double total_mass(const eomgen::model::Model& m) {
  double sum = m.floating_base ? evaluate(m.base.mass, no_values) : 0.0;
  for (const auto& j : m.joints) sum += evaluate(j.link.mass, no_values);
  return sum;
}

/// A URDF tree: base carries j1 -> l1 -> j2 -> l2 and, on a second branch, j3 (of type `j3_type`)
/// -> l3, then `extra` before </robot>.
std::string tree(const std::string& j3_type = "revolute", const std::string& extra = "") {
  const std::string inertial = R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
  const std::string limit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
  return R"(<?xml version="1.0"?>
<robot name="forked">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>)" + limit + R"(</joint>
  <link name="l1">)" + inertial + R"(</link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>)" +
         limit + R"(</joint>
  <link name="l2">)" + inertial + R"(</link>
  <joint name="j3" type=")" + j3_type + R"("><parent link="base"/><child link="l3"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>)" +
         limit + R"(</joint>
  <link name="l3">)" + inertial + R"(</link>
)" + extra + "</robot>\n";
}

}  // namespace

TEST_CASE("urdf trees: panda_with_fingers is a 9-joint tree whose arm and left finger are the chain to that finger") {
  const auto tree = load(urdf_dir + "panda_with_fingers.urdf");
  REQUIRE(tree.dof() == 9);
  CHECK(tree.joints[7].name == "panda_finger_joint1");
  CHECK(tree.joints[8].name == "panda_finger_joint2");
  CHECK(parents(tree) == std::vector<int>{-1, 0, 1, 2, 3, 4, 5, 6, 6});
  CHECK(tip_names(tree) == std::vector<std::string>{"panda_leftfinger", "panda_rightfinger"});
  CHECK(tip_links(tree) == std::vector<int>{7, 8});
  CHECK(!tree.floating_base);
  CHECK(tree.description.raw().find("the tree from link panda_link0 to links panda_leftfinger, panda_rightfinger") !=
        std::string::npos);
  CHECK(tree.description.raw().find("Not modelled") == std::string::npos);
  // The mimic finger is an independent joint, and one warning says so.
  int mimic_warnings = 0;
  for (const std::string& w : tree.warnings)
    if (w.find("mimic") != std::string::npos) {
      ++mimic_warnings;
      CHECK(w.find("panda_finger_joint2 (mimics panda_finger_joint1)") != std::string::npos);
      CHECK(w.find(": warning: joint[panda_finger_joint2].mimic: ") != std::string::npos);
    }
  CHECK(mimic_warnings == 1);

  // The chain to the left finger leaves the right finger out; welded to the hand at q = 0 it is
  // the tree with the right finger held at q = qd = qdd = 0.
  auto chain = load(urdf_dir + "panda_with_fingers.urdf", std::string("panda_leftfinger"));
  REQUIRE(chain.dof() == 8);
  CHECK(chain.is_chain());
  CHECK(chain.description.raw().find("the chain from link panda_link0 to link panda_leftfinger. Not modelled (off the chain): "
                               "panda_finger_joint2.") != std::string::npos);
  const double right_finger = evaluate(tree.joints[8].link.mass, no_values);
  CHECK(right_finger > 0);
  chain.joints[6].link = welded(chain.joints[6].link, tree.joints[8].link, tree.joints[8].origin);

  const auto tree_rt = eomgen::model::to_runtime(tree), chain_rt = eomgen::model::to_runtime(chain);
  eomgen::Data<double> tree_data(tree_rt), chain_data(chain_rt);
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = eomgen::testing::random_state(rng, 8, M_PI), qd = eomgen::testing::random_state(rng, 8, 2.0),
                          qdd = eomgen::testing::random_state(rng, 8, 3.0);
    Eigen::VectorXd q9 = Eigen::VectorXd::Zero(9), qd9 = Eigen::VectorXd::Zero(9), qdd9 = Eigen::VectorXd::Zero(9);
    q9.head(8) = q, qd9.head(8) = qd, qdd9.head(8) = qdd;
    const Eigen::VectorXd tau_tree = eomgen::rnea(tree_rt, tree_data, q9, qd9, qdd9);
    const Eigen::VectorXd tau_chain = eomgen::rnea(chain_rt, chain_data, q, qd, qdd);
    CHECK((tau_tree.head(8) - tau_chain).norm() <= 1e-12 * (1 + tau_chain.norm()));
    // The right finger is felt: without it welded the arm's torques differ.
    const Eigen::MatrixXd M = eomgen::crba(tree_rt, tree_data, q9);
    CHECK(M(7, 8) == 0.0);
    CHECK(M(8, 7) == 0.0);
    CHECK(M(8, 8) > 0);
    const Eigen::MatrixXd M_chain = eomgen::crba(chain_rt, chain_data, q);
    CHECK((M.topLeftCorner(8, 8) - M_chain).norm() <= 1e-12 * M_chain.norm());
  }
  // Both tips are where the chain puts its one.
  Eigen::VectorXd q9 = Eigen::VectorXd::Zero(9);
  q9.head(8) = eomgen::testing::random_state(rng, 8, 1.0);
  const Eigen::VectorXd q8 = q9.head(8);
  CHECK((eomgen::tip_pose(tree_rt, tree_data, q9, 0).matrix() - eomgen::tip_pose(chain_rt, chain_data, q8).matrix())
            .norm() < 1e-12);
}

TEST_CASE("urdf trees: without the welded finger the chain is a different robot") {
  // The comparison above can fail: the right finger's mass changes the arm's torques.
  const auto tree = load(urdf_dir + "panda_with_fingers.urdf");
  const auto chain = load(urdf_dir + "panda_with_fingers.urdf", std::string("panda_leftfinger"));
  const auto tree_rt = eomgen::model::to_runtime(tree), chain_rt = eomgen::model::to_runtime(chain);
  eomgen::Data<double> tree_data(tree_rt), chain_data(chain_rt);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(8, 0.3), zero = Eigen::VectorXd::Zero(8);
  Eigen::VectorXd q9 = Eigen::VectorXd::Zero(9);
  q9.head(8) = q;
  const Eigen::VectorXd g_tree = eomgen::rnea(tree_rt, tree_data, q9, Eigen::VectorXd::Zero(9).eval(),
                                                          Eigen::VectorXd::Zero(9).eval());
  const Eigen::VectorXd g_chain = eomgen::rnea(chain_rt, chain_data, q, zero, zero);
  CHECK((g_tree.head(8) - g_chain).norm() > 1e-3);
}

TEST_CASE("urdf trees: --tip A,B models the paths to A and B, tips in the given order") {
  // Solo-12: four legs from the trunk; the front left and hind right legs.
  const auto two = load(solo12, std::string("HR_FOOT,FL_FOOT"));
  REQUIRE(two.dof() == 6);
  std::vector<std::string> names;
  for (const auto& j : two.joints) names.push_back(j.name.raw());
  CHECK(names == std::vector<std::string>{"FL_HAA", "FL_HFE", "FL_KFE", "HR_HAA", "HR_HFE", "HR_KFE"});  // document order
  CHECK(parents(two) == std::vector<int>{-1, 0, 1, -1, 3, 4});
  CHECK(tip_names(two) == std::vector<std::string>{"HR_FOOT", "FL_FOOT"});
  CHECK(tip_links(two) == std::vector<int>{5, 2});
  CHECK(two.description.raw().find("the tree from link base_link to links HR_FOOT, FL_FOOT. Not modelled (off the tree): "
                             "FR_HAA, FR_HFE, FR_KFE, HL_HAA, HL_HFE, HL_KFE.") != std::string::npos);
  // Its dynamics are the whole robot's on those joints: the legs are independent on a fixed base.
  const auto all = load(solo12);
  const auto two_rt = eomgen::model::to_runtime(two), all_rt = eomgen::model::to_runtime(all);
  eomgen::Data<double> two_data(two_rt), all_data(all_rt);
  std::mt19937 rng(3);
  const Eigen::VectorXd q12 = eomgen::testing::random_state(rng, 12, M_PI);
  Eigen::VectorXd q6(6);
  q6 << q12.segment(0, 3), q12.segment(9, 3);
  const Eigen::MatrixXd M12 = eomgen::crba(all_rt, all_data, q12);
  const Eigen::MatrixXd M6 = eomgen::crba(two_rt, two_data, q6);
  CHECK((M6.topLeftCorner(3, 3) - M12.topLeftCorner(3, 3)).norm() <= 1e-14 * M12.norm());
  CHECK((M6.bottomRightCorner(3, 3) - M12.bottomRightCorner(3, 3)).norm() <= 1e-14 * M12.norm());
  CHECK(M6.topRightCorner(3, 3).isZero(0));
  // The foot of the sub-tree is the foot of the whole tree.
  CHECK((eomgen::tip_pose(two_rt, two_data, q6, 0).matrix() - eomgen::tip_pose(all_rt, all_data, q12, 3).matrix()).norm() <
        1e-14);

  // A tip may sit on a link other tips pass through.
  const auto leg = load(solo12, std::string("FL_UPPER_LEG,FL_FOOT"));
  CHECK(leg.dof() == 3);
  CHECK(leg.is_chain());
  CHECK(tip_links(leg) == std::vector<int>{1, 2});
  CHECK(leg.description.raw().find("the tree from link base_link to links FL_UPPER_LEG, FL_FOOT.") != std::string::npos);
  // One tip is today's chain.
  const auto one = load(solo12, std::string("FL_FOOT"));
  CHECK(one.dof() == 3);
  CHECK(tip_names(one) == std::vector<std::string>{"FL_FOOT"});
  CHECK(one.description.raw().find("the chain from link base_link to link FL_FOOT. Not modelled (off the chain): ") !=
        std::string::npos);

  // A name that is not a link, an empty name, a name twice: one error naming it.
  // (No structured bindings: clang 14 cannot capture one in CAPTURE's lambda.)
  for (const auto& entry : std::vector<std::pair<std::string, std::string>>{
           {"FL_FOOT,nope", "found 'nope'; the 17 links and frames are:"},
           {"FL_FOOT,,HR_FOOT", "expected link or frame names separated by commas, found 'FL_FOOT,,HR_FOOT'"},
           {"FL_FOOT, FL_FOOT", "found 'FL_FOOT' twice"}}) {
    const std::string& list = entry.first;
    const std::string& words = entry.second;
    CAPTURE(list);
    const std::string message = error_of(solo12, list);
    CHECK(message.rfind(solo12 + ":6:1: --tip: ", 0) == 0);
    CHECK(message.find(words) != std::string::npos);
  }
}

TEST_CASE("urdf trees: Solo-12 is four root chains, or with --floating-base a 12-joint tree on its trunk") {
  const auto fixed = load(solo12);
  REQUIRE(fixed.dof() == 12);
  CHECK(!fixed.floating_base);
  CHECK(fixed.nv() == 12);
  CHECK(parents(fixed) == std::vector<int>{-1, 0, 1, -1, 3, 4, -1, 6, 7, -1, 9, 10});
  CHECK(tip_names(fixed) == std::vector<std::string>{"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"});
  CHECK(tip_links(fixed) == std::vector<int>{2, 5, 8, 11});
  // The foot (0.00693606 kg) is merged into the lower leg (0.03070001 kg).
  CHECK(evaluate(fixed.joints[2].link.mass, no_values) == doctest::Approx(0.03070001 + 0.00693606).epsilon(1e-15));

  const auto floating = load(solo12, std::nullopt, true);
  REQUIRE(floating.dof() == 12);
  CHECK(floating.floating_base);
  CHECK(floating.nv() == 18);
  CHECK(floating.nq() == 19);
  CHECK(parents(floating) == parents(fixed));
  CHECK(tip_names(floating) == tip_names(fixed));
  CHECK(evaluate(floating.base.mass, no_values) == 1.16115091);  // base_link's, as written
  CHECK((evaluate_mat3(floating.base.inertia, no_values) -
         Eigen::Vector3d(0.00578574, 0.01938108, 0.02476124).asDiagonal().toDenseMatrix())
            .norm() == 0.0);
  CHECK(floating.description.raw().find(", on link base_link as a floating base.") != std::string::npos);
  // The total mass is the file's: the 17 <mass> values of solo12.urdf add up to 2.50000279 kg.
  CHECK(total_mass(floating) == doctest::Approx(2.50000279).epsilon(1e-14));
  CHECK(total_mass(fixed) == doctest::Approx(2.50000279 - 1.16115091).epsilon(1e-14));

  // The runtime agrees: a free robot's M has the total mass in its translational block.
  const auto rt = eomgen::model::to_runtime(floating);
  CHECK(rt.nq() == 19);
  eomgen::Data<double> data(rt);
  std::mt19937 rng(8);
  Eigen::VectorXd q = eomgen::testing::random_state(rng, 19, 1.0);
  q.segment(3, 4).normalize();
  const Eigen::MatrixXd M = eomgen::crba(rt, data, q);
  CHECK((M.block(3, 3, 3, 3) - 2.50000279 * Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success);
}

TEST_CASE("urdf trees: --floating-base makes the root link and its fixed children the base body") {
  Scratch scratch;
  const std::string path = scratch.write("mounted.urdf", R"(<robot name="mounted">
  <link name="world"><inertial><origin xyz="0 0 1"/><mass value="2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="mount" type="fixed"><parent link="world"/><child link="plate"/><origin xyz="0 0 -1"/></joint>
  <link name="plate"><inertial><mass value="6"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="continuous"><parent link="plate"/><child link="arm"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/></joint>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
)");
  const auto m = load(path, std::nullopt, true);
  REQUIRE(m.dof() == 1);
  CHECK(m.floating_base);
  // 2 kg at z = 1 and 6 kg at z = -1: 8 kg at z = -0.5; Steiner: 2 + 2 * 1.5^2 + 6 * 0.5^2 about x.
  CHECK(evaluate(m.base.mass, no_values) == 8.0);
  CHECK((evaluate_vec3(m.base.com, no_values) - Eigen::Vector3d(0, 0, -0.5)).norm() < 1e-15);
  CHECK(evaluate_mat3(m.base.inertia, no_values)(0, 0) == doctest::Approx(2 + 2 * 2.25 + 6 * 0.25).epsilon(1e-12));
  CHECK(evaluate_mat3(m.base.inertia, no_values)(2, 2) == doctest::Approx(2).epsilon(1e-12));
  // The joint hangs from the base at its origin in the root link's frame.
  CHECK((evaluate_vec3(m.joints[0].origin.p, no_values) - Eigen::Vector3d(0, 0, -0.5)).norm() < 1e-15);
  CHECK(m.joints[0].parent == -1);
  // Without the flag the same file is welded to the world: the root's body is dropped.
  const auto welded_down = load(path);
  CHECK(!welded_down.floating_base);
  CHECK(total_mass(welded_down) == 1.0);
  // A YAML description states its base itself.
  LoadOptions options;
  options.floating_base = true;
  const std::string yaml = std::string(EOMGEN_SOURCE_DIR) + "/robots/planar_2r.yaml";
  try {
    eomgen::description::load(yaml, options);
    FAIL("no DescriptionError for --floating-base on a YAML file");
  } catch (const DescriptionError& e) {
    const std::string message = e.what();
    CHECK(message.rfind(yaml + ": --floating-base: ", 0) == 0);
    CHECK(message.find("base: {type: floating") != std::string::npos);
  }
}

TEST_CASE("urdf trees: a branching tree loads whole; a floating joint in it, and two roots, are errors; a planar joint is three") {
  Scratch scratch;
  const auto m = load(scratch.write("forked.urdf", tree()));
  CHECK(m.dof() == 3);
  CHECK(parents(m) == std::vector<int>{-1, 0, -1});
  CHECK(tip_names(m) == std::vector<std::string>{"l2", "l3"});
  {
    const std::string path = scratch.write("floating.urdf", tree("floating"));
    const std::string message = error_of(path);
    CAPTURE(message);
    CHECK(message.rfind(path + ":8:3: joint[j3].type: expected revolute, continuous, prismatic, planar or fixed", 0) == 0);
    CHECK(message.find("found floating (a floating base is the root link's, with --floating-base)") != std::string::npos);
    // Off the modelled sub-tree it is left out, and said so.
    const auto without = load(path, std::string("l2"));
    CHECK(without.dof() == 2);
    CHECK(without.description.raw().find("Not modelled (off the chain): j3.") != std::string::npos);
  }
  // A planar joint in the tree: three joints of the model on the same parent.
  const auto planar = load(scratch.write("planar.urdf", tree("planar")));
  CHECK(planar.dof() == 5);
  CHECK(parents(planar) == std::vector<int>{-1, 0, -1, 2, 3});
  CHECK(planar.joints[4].name.raw() == "j3_yaw");
  const std::string two_roots = scratch.write("two_roots.urdf", tree("revolute", "  <link name=\"stray\"/>\n"));
  const std::string message = error_of(two_roots);
  CHECK(message.rfind(two_roots + ":10:3: link[stray]: expected one root link", 0) == 0);
  CHECK(message.find("found a second: 'stray' besides 'base' (line 3)") != std::string::npos);
}

TEST_CASE("urdf trees: the CLI refuses what a tree cannot hold with one line at the element, status 2") {
  Scratch scratch;
  struct Case {
    std::string file, text, args, start;
  };
  const Case cases[] = {
      {"floating.urdf", tree("floating"), "", ":8:3: joint[j3].type: "},
      {"both_bases.urdf", tree(), " --planar-base --floating-base", ":2:1: --planar-base: "},
      {"two_roots.urdf", tree("revolute", "  <link name=\"stray\"/>\n"), "", ":10:3: link[stray]: "},
      {"forked.urdf", tree(), " --tip l2,nope", ":2:1: --tip: "},
      {"planar_2r.yaml", eomgen::testing::read_text(fs::path(EOMGEN_SOURCE_DIR) / "robots/planar_2r.yaml"),
       " --floating-base", ": --floating-base: "},
  };
  for (const Case& c : cases)
    for (const char* command : {"info", "convert"}) {
      CAPTURE(c.file);
      CAPTURE(command);
      const std::string path = scratch.write(c.file, c.text);
      const std::string err = (scratch.dir / "err.txt").string(), out = (scratch.dir / "out.yaml").string();
      const std::string output = std::string(command) == "convert" ? " -o '" + out + "'" : "";
      CHECK(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' " + command + " '" + path + "'" + c.args + output +
                                 " >/dev/null 2>'" + err + "'") == 2);
      const std::string message = eomgen::testing::read_text(err);
      CAPTURE(message);
      CHECK(message.rfind(path + c.start, 0) == 0);
      // One line; a list of names too long for it follows on lines of its own, indented.
      const std::size_t first_end = message.find('\n');
      CHECK(first_end != std::string::npos);
      for (std::size_t at = first_end + 1; at < message.size(); at = message.find('\n', at) + 1) CHECK(message.compare(at, 2, "  ") == 0);
      CHECK(message.back() == '\n');
      CHECK(!fs::exists(out));
    }
}

TEST_CASE("urdf trees: convert writes parent where a joint does not hang from the one above, tips and a floating base") {
  const std::string panda = eomgen::emit::write_yaml(load(urdf_dir + "panda_with_fingers.urdf"));
  CAPTURE(panda);
  CHECK(panda.find("  - name: panda_finger_joint2\n    parent: panda_joint7\n    type: prismatic\n") != std::string::npos);
  CHECK(panda.find("parent:") == panda.rfind("parent:"));  // finger 1 hangs from the joint above it
  CHECK(panda.find("\ntip:") == std::string::npos);
  CHECK(panda.find("tips:\n  - {name: panda_leftfinger, link: panda_leftfinger, xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"
                   "  - {name: panda_rightfinger, link: panda_rightfinger, xyz: [0, 0, 0], rpy: [0, 0, 0]}\n") !=
        std::string::npos);
  CHECK(panda.find("base:") == std::string::npos);

  const std::string solo = eomgen::emit::write_yaml(load(solo12, std::nullopt, true));
  CAPTURE(solo);
  // The base's link by the URDF's name for it.
  CHECK(solo.find("kinematics: frames\nbase:\n  type: floating\n  link:\n    name: base_link\n    mass: 1.16115091\n") !=
        std::string::npos);
  std::size_t roots = 0;
  for (std::size_t at = solo.find("parent: base"); at != std::string::npos; at = solo.find("parent: base", at + 1)) ++roots;
  CHECK(roots == 3);  // FR_HAA, HL_HAA, HR_HAA; FL_HAA is first
  CHECK(solo.find("  - {name: HR_FOOT, link: HR_LOWER_LEG, xyz: [0, -0.008, -0.16], rpy: [0, 0, 0]}\n") != std::string::npos);

  // A revolute axis off its frame's origin: the frame moves onto the axis, and every joint and tip
  // on its link moves back, not only the joint listed next.
  using namespace eomgen::model;
  Model m;
  m.name = "offset_tree";
  const GiNaC::symbol L = make_symbol("L");
  m.parameters.push_back(Parameter{"L", L, 0.5, "m", "", {}});
  Joint a;
  a.name = "a";
  a.screw = GiNaC::matrix(6, 1);
  a.screw(2, 0) = 1;
  a.screw(4, 0) = -L;  // about z through (L, 0, 0)
  a.link.mass = 1;
  make_joint_symbols(a, "q1");
  Joint b = a, c = a;
  b.name = "b", c.name = "c";
  b.parent = c.parent = 0;
  b.screw(4, 0) = c.screw(4, 0) = 0;
  b.origin.p = vec3(0, 0, 1);
  c.origin.p = vec3(0, 1, 0);
  make_joint_symbols(b, "q2");
  make_joint_symbols(c, "q3");
  m.joints = {a, b, c};
  m.tips = {Frame{"on_a", 0, Pose{}}, Frame{"on_b", 1, Pose{}}};
  const std::string yaml = eomgen::emit::write_yaml(m);
  CAPTURE(yaml);
  CHECK(yaml.find("  - name: a\n    type: revolute\n    origin: {xyz: [L, 0, 0], rpy: [0, 0, 0]}") != std::string::npos);
  CHECK(yaml.find("  - name: b\n    type: revolute\n    origin: {xyz: [-L, 0, 1], rpy: [0, 0, 0]}") != std::string::npos);
  CHECK(yaml.find("  - name: c\n    parent: a\n    type: revolute\n    origin: {xyz: [-L, 1, 0], rpy: [0, 0, 0]}") !=
        std::string::npos);
  CHECK(yaml.find("  - {name: on_a, link: a_link, xyz: [-L, 0, 0], rpy: [0, 0, 0]}") != std::string::npos);
  CHECK(yaml.find("  - {name: on_b, link: b_link, xyz: [0, 0, 0], rpy: [0, 0, 0]}") != std::string::npos);
}

TEST_CASE("urdf trees: convert writes trees and floating bases that read back to the same dynamics") {
  for (const bool floating_base : {false, true})
    for (const std::string& path : {urdf_dir + "panda_with_fingers.urdf", solo12}) {
      CAPTURE(path);
      CAPTURE(floating_base);
      const auto m = load(path, std::nullopt, floating_base);
      const std::string yaml = eomgen::emit::write_yaml(m);
      CAPTURE(yaml);
      CHECK(yaml == eomgen::emit::write_yaml(load(path, std::nullopt, floating_base)));
      CHECK(yaml.find("tips:") != std::string::npos);
      CHECK((yaml.find("base:\n  type: floating") != std::string::npos) == floating_base);
      eomgen::model::Model back;
      REQUIRE_NOTHROW(back = eomgen::description::parse_yaml(yaml, "tree.yaml"));
      REQUIRE(back.dof() == m.dof());
      CHECK(parents(back) == parents(m));
      CHECK(tip_names(back) == tip_names(m));
      CHECK(tip_links(back) == tip_links(m));
      CHECK(back.floating_base == m.floating_base);
      const auto a = eomgen::model::to_runtime(back), b = eomgen::model::to_runtime(m);
      REQUIRE(a.nq() == b.nq());
      eomgen::Data<double> da(a), db(b);
      std::mt19937 rng(4);
      for (int k = 0; k < 10; ++k) {
        Eigen::VectorXd q = eomgen::testing::random_state(rng, b.nq(), M_PI);
        if (floating_base) q.segment(3, 4).normalize();
        const Eigen::VectorXd v = eomgen::testing::random_state(rng, b.nv(), 2.0),
                              vd = eomgen::testing::random_state(rng, b.nv(), 3.0);
        const Eigen::MatrixXd Ma = eomgen::crba(a, da, q), Mb = eomgen::crba(b, db, q);
        CHECK((Ma - Mb).norm() <= 1e-12 * Mb.norm());
        const Eigen::VectorXd ta = eomgen::rnea(a, da, q, v, vd), tb = eomgen::rnea(b, db, q, v, vd);
        CHECK((ta - tb).norm() <= 1e-12 * (1 + tb.norm()));
        for (int t = 0; t < static_cast<int>(m.tips.size()); ++t)
          CHECK((eomgen::tip_pose(a, da, q, t).matrix() - eomgen::tip_pose(b, db, q, t).matrix()).norm() < 1e-12);
      }
    }
}
