// The URDF importer: every vendor URDF of robots/urdf loads; the UR5 and the Panda agree with the runtime's
// hand-written models; fixed joints merge as the notes say; the YAML writer is deterministic and
// reads back; every kind of bad input is one clear error at the element it is about.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "error.hpp"
#include "description/urdf.hpp"
#include "description/yaml_description.hpp"
#include "emit/yaml_writer.hpp"
#include "eomgen/runtime.hpp"
#include "support/properties.hpp"
#include "support/scratch.hpp"
#include "model/to_runtime.hpp"

namespace fs = std::filesystem;
using eomgen::DescriptionError;
using eomgen::description::load_urdf;
using eomgen::emit::write_yaml;

namespace {

const std::string urdf_dir = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/";

using eomgen::testing::Scratch;

/// "line:column" of the first occurrence of `needle` in `text` (1-based, column of its first char).
std::string position_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') ++line, line_start = i + 1;
  return std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

std::string error_of(const std::string& path, const std::optional<std::string>& tip = std::nullopt) {
  try {
    load_urdf(path, tip);
  } catch (const DescriptionError& e) {
    std::string message = e.what();
    for (const std::string& line : e.details()) message += "\n" + line;
    return message;
  }
  FAIL("no DescriptionError for " << path);
  return "";
}

/// Loads `text` as a URDF and checks the error: at the element `element` (a prefix of its start
/// tag as written), naming `field`, and containing each of `words`.
void check_error(const Scratch& scratch, const std::string& name, const std::string& text, const std::string& element,
                 const std::string& field, const std::vector<std::string>& words,
                 const std::optional<std::string>& tip = std::nullopt) {
  CAPTURE(name);
  const std::string path = scratch.write(name + ".urdf", text);
  const std::string message = error_of(path, tip);
  CAPTURE(message);
  if (!element.empty()) CHECK(message.rfind(path + ":" + position_of(text, element) + ": ", 0) == 0);
  if (!field.empty()) CHECK(message.find(field + ": ") != std::string::npos);
  for (const std::string& w : words) {
    CAPTURE(w);
    CHECK(message.find(w) != std::string::npos);
  }
}

/// A two-joint arm; the pieces in braces are replaced to make it wrong.
std::string two_link(const std::string& j1_type = "revolute", const std::string& j1_extra = "",
                     const std::string& l1_inertial = "", const std::string& j2_extra = "",
                     const std::string& j1_origin = "<origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/>",
                     const std::string& j1_axis = "<axis xyz=\"0 0 1\"/>") {
  const std::string inertial =
      l1_inertial.empty() ? R"(<inertial><mass value="1"/><origin xyz="0 0 0.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>)"
                          : l1_inertial;
  return R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <joint name="j1" type=")" +
         j1_type + R"(">
    <parent link="base"/>
    <child link="l1"/>
    )" + j1_origin +
         "\n    " + j1_axis + R"(
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
    )" + j1_extra +
         R"(
  </joint>
  <link name="l1">
    )" + inertial +
         R"(
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
    )" + j2_extra +
         R"(
  </joint>
  <link name="l2">
    <inertial><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)";
}

}  // namespace

TEST_CASE("urdf: every vendor arm of robots/urdf loads with the DOF of SOURCES.md") {
  struct Case {
    const char* file;
    std::optional<std::string> tip;
    int dof;
  };
  // panda_with_fingers branches at the hand: the whole tree has the 7 arm joints and both
  // fingers' (as SOURCES.md counts), the chain to one finger the 7 arm joints and that finger's.
  const Case cases[] = {
      {"ur3.urdf", std::nullopt, 6},           {"ur5.urdf", std::nullopt, 6},
      {"ur10.urdf", std::nullopt, 6},          {"panda_arm.urdf", std::nullopt, 7},
      {"panda_with_fingers.urdf", "panda_leftfinger", 8}, {"panda_with_fingers.urdf", std::nullopt, 9},
      {"iiwa14.urdf", std::nullopt, 7},        {"kinova_j2s6s200.urdf", std::nullopt, 6},
      {"jaco_j2s7s300_arm.urdf", std::nullopt, 7}, {"z1.urdf", std::nullopt, 7},
      {"bravo7_no_ee.urdf", std::nullopt, 6},  {"double_pendulum.urdf", std::nullopt, 2},
      {"finger_edu.urdf", std::nullopt, 3},
  };
  std::mt19937 rng(7);
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const std::string path = urdf_dir + c.file;
    eomgen::model::Model m;
    REQUIRE_NOTHROW(m = load_urdf(path, c.tip));
    CHECK(m.dof() == c.dof);
    CHECK(m.source == path);
    CHECK(!m.name.empty());
    for (int i = 0; i < m.dof(); ++i) {
      const auto& j = m.joints[static_cast<std::size_t>(i)];
      CHECK(j.q.get_name() == "q" + std::to_string(i + 1));
      CHECK(j.where.line > 0);
      CHECK(j.where.file == path);
    }
    const auto runtime = eomgen::model::to_runtime(m);
    const Eigen::VectorXd q = eomgen::testing::random_state(rng, m.nq(), 3.0);
    eomgen::Data<double> data(runtime);
    const Eigen::MatrixXd M = eomgen::crba(runtime, data, q);
    CHECK((M - M.transpose()).norm() <= 1e-12 * M.norm());
    CHECK(Eigen::LLT<Eigen::MatrixXd>(M).info() == Eigen::Success);
    // The frames form is deterministic and reads back to the same dynamics.
    const std::string yaml = write_yaml(m);
    CHECK(yaml == write_yaml(load_urdf(path, c.tip)));
  }
  // Continuous joints are revolute without position limits.
  const auto kinova = load_urdf(urdf_dir + "kinova_j2s6s200.urdf", std::nullopt);
  CHECK(kinova.joints[0].type == eomgen::model::JointType::revolute);
  CHECK(!kinova.joints[0].limits.lower);
  CHECK(!kinova.joints[0].limits.upper);
  CHECK(kinova.joints[1].limits.lower);
  // The mimic finger is off the chain to the left finger; the prismatic joint is there.
  const auto panda = load_urdf(urdf_dir + "panda_with_fingers.urdf", std::string("panda_leftfinger"));
  CHECK(panda.joints.back().name == "panda_finger_joint1");
  CHECK(panda.joints.back().type == eomgen::model::JointType::prismatic);
  CHECK(panda.tip().name == "panda_leftfinger");
}

TEST_CASE("urdf: the UR5 has the dynamics and tip of the hand-written model") {
  const auto m = load_urdf(urdf_dir + "ur5.urdf", std::string("ee_link"));
  CHECK(m.name == "ur5");
  CHECK(m.tip().name == "ee_link");
  REQUIRE(m.dof() == 6);
  CHECK(m.joints[0].name == "shoulder_pan_joint");
  CHECK(m.joints[0].link_name == "shoulder_link");
  // The importer takes the URDF\'s 1.57079632679 as pi/2 (model::snap_right_angle); the hand-written
  // model keeps the decimal, 5e-12 rad away.
  eomgen::testing::check_same_dynamics(eomgen::model::to_runtime(m), eomgen::testing::ur5(), 1e-10, 1);
  // Without a tip the chain ends at its leaf frame: tool0, not ee_link (a collision box of no mass).
  CHECK(load_urdf(urdf_dir + "ur5.urdf", std::nullopt).tip().name == "tool0");
  CHECK(load_urdf(urdf_dir + "ur5.urdf", std::nullopt).tips.size() == 1);
}

TEST_CASE("urdf: the Panda has the dynamics and tip of the hand-written model") {
  const auto m = load_urdf(urdf_dir + "panda_arm.urdf", std::nullopt);
  CHECK(m.name == "panda");
  CHECK(m.tip().name == "panda_link8");
  // As for the UR5: pi/2 exact here, 1.57079632679 in the hand-written model.
  eomgen::testing::check_same_dynamics(eomgen::model::to_runtime(m), eomgen::testing::panda(), 1e-10, 2);
}

TEST_CASE("urdf: the frames form written for a URDF reads back to the same model") {
  for (const char* file : {"ur5.urdf", "panda_arm.urdf", "finger_edu.urdf", "kinova_j2s6s200.urdf"}) {
    CAPTURE(file);
    const auto m = load_urdf(urdf_dir + file, std::nullopt);
    const std::string yaml = write_yaml(m);
    CHECK(yaml.find("kinematics: frames") != std::string::npos);
    CHECK(yaml.find("name: " + m.name) != std::string::npos);
    eomgen::model::Model back;
    REQUIRE_NOTHROW(back = eomgen::description::parse_yaml(yaml, std::string(file) + ".yaml"));
    CHECK(back.dof() == m.dof());
    CHECK(back.tip().name == m.tip().name);
    eomgen::testing::check_same_dynamics(eomgen::model::to_runtime(back), eomgen::model::to_runtime(m), 1e-12, 3);
  }
}

TEST_CASE("urdf: fixed joints merge their links and compose their origins") {
  Scratch scratch;
  const std::string text = R"(<robot name="2-link arm">
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/><origin xyz="1 0 0"/></joint>
  <link name="base"><inertial><mass value="100"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="a"/><origin xyz="0 0 0.5"/><axis xyz="0 0 2"/>
    <dynamics damping="0.5" friction="0.25"/></joint>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="weld" type="fixed"><parent link="a"/><child link="a2"/><origin xyz="0 0 1" rpy="0 0 1.5707963267948966"/></joint>
  <link name="a2"><inertial><mass value="1"/><inertia ixx="0.2" iyy="0.3" izz="0.4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j2" type="prismatic"><parent link="a2"/><child link="b"/><origin xyz="0 0.5 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="5" velocity="1"/></joint>
  <link name="b"/>
  <joint name="flange" type="fixed"><parent link="b"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
  <link name="tool"/>
</robot>
)";
  const auto m = load_urdf(scratch.write("merge.urdf", text), std::nullopt);
  CHECK(m.name == "robot_2_link_arm");
  REQUIRE(m.dof() == 2);
  const GiNaC::exmap none;
  using eomgen::model::evaluate;
  using eomgen::model::evaluate_mat3;
  using eomgen::model::evaluate_vec3;
  const auto& j1 = m.joints[0];
  CHECK((evaluate_vec3(j1.origin.p, none) - Eigen::Vector3d(1, 0, 0.5)).norm() < 1e-15);  // mount composed in
  CHECK(evaluate(j1.screw(2, 0), none) == 1.0);                                             // axis normalized
  CHECK(evaluate(j1.viscous, none) == 0.5);
  CHECK(evaluate(j1.coulomb, none) == 0.25);
  CHECK(!j1.limits.lower);
  // a (at 0) and a2 (at z = 1, turned a quarter about z): 2 kg at z = 0.5; the inertia about it.
  CHECK(evaluate(j1.link.mass, none) == 2.0);
  CHECK((evaluate_vec3(j1.link.com, none) - Eigen::Vector3d(0, 0, 0.5)).norm() < 1e-15);
  CHECK((evaluate_mat3(j1.link.inertia, none) - Eigen::Vector3d(0.9, 0.8, 0.5).asDiagonal().toDenseMatrix()).norm() <
        1e-14);
  const auto& j2 = m.joints[1];
  CHECK(j2.type == eomgen::model::JointType::prismatic);
  CHECK(evaluate(j2.screw(3, 0), none) == 1.0);
  CHECK(evaluate(j2.screw(0, 0), none) == 0.0);
  // weld's origin composed into j2's: (0, 0, 1) + Rz(pi/2) (0, 0.5, 0).
  CHECK((evaluate_vec3(j2.origin.p, none) - Eigen::Vector3d(-0.5, 0, 1)).norm() < 1e-15);
  CHECK(evaluate(j2.link.mass, none) == 0.0);
  CHECK(eomgen::model::evaluate(*j2.limits.upper, {}) == 0.3);
  CHECK(m.tip().name == "tool");
  CHECK((evaluate_vec3(m.tip().pose.p, none) - Eigen::Vector3d(0, 0, 0.1)).norm() < 1e-15);
  // A keyword as a robot name becomes an identifier.
  CHECK(load_urdf(scratch.write("kw.urdf", std::string(text).replace(text.find("2-link arm"), 10, "class")),
                  std::nullopt)
            .name == "class_robot");
}

TEST_CASE("urdf: bad input is one error at the element it is about") {
  Scratch scratch;
  SUBCASE("malformed XML") {
    const std::string text = "<robot name=\"r\">\n  <link name=\"a\">\n  <link name=\"b\"/>\n</robot\n";
    const std::string path = scratch.write("malformed.urdf", text);
    const std::string message = error_of(path);
    CAPTURE(message);
    CHECK(message.rfind(path + ":", 0) == 0);
    CHECK(std::atoi(message.c_str() + path.size() + 1) > 0);
    CHECK(message.find("malformed XML") != std::string::npos);
  }
  SUBCASE("malformed XML at a tag: its line and column") {
    check_error(scratch, "mismatched", two_link("revolute", "<calibration rising=\"0\">"), "<calibration", "",
                {"malformed XML: expected the end tag of <calibration>, found another or none"});
  }
  SUBCASE("a name TinyXML reads otherwise than tinyxml2 (urdfdom reads the tree through TinyXML)") {
    check_error(scratch, "colon", two_link("revolute", "<:x/>"), "<:x", "",
                {"expected an element name that starts with a letter or '_', found ':x'"});
    check_error(scratch, "colon_attribute", two_link("revolute", "<x :y=\"1\"/>"), "<x :y", "",
                {"expected an attribute name that starts with a letter or '_', found ':y'"});
  }
  SUBCASE("empty file") {
    for (const std::string text : {"", "  \n\t\n"}) {
      const std::string path = scratch.write("empty.urdf", text);
      const std::string message = error_of(path);
      CHECK(message.rfind(path + ": ", 0) == 0);
      CHECK(message.find("empty file") != std::string::npos);
    }
  }
  SUBCASE("missing file") {
    const std::string message = error_of((scratch.dir / "nothing.urdf").string());
    CHECK(message.find("cannot open") != std::string::npos);
  }
  SUBCASE("floating joint") {
    check_error(scratch, "floating", two_link("floating"), "<joint name=\"j1\"", "joint[j1].type",
                {"expected revolute", "found floating"});
  }
  SUBCASE("a mimic joint is coupled to its source, or with --mimic independent a joint of its own with one warning") {
    const std::string text = two_link("revolute", "", "", "<mimic joint=\"j1\" multiplier=\"2\"/>");
    const std::string path = scratch.write("mimic.urdf", text);
    const auto coupled = load_urdf(path, std::nullopt);
    CHECK(coupled.dof() == 2);
    CHECK(coupled.nv() == 1);
    CHECK(coupled.warnings.empty());
    REQUIRE(coupled.joints[1].mimic);
    CHECK(coupled.joints[1].mimic->source == 0);
    CHECK(eomgen::model::evaluate(coupled.joints[1].mimic->multiplier, {}) == 2);
    eomgen::description::LoadOptions independent;
    independent.mimic = eomgen::description::MimicPolicy::independent;
    const auto m = load_urdf(path, independent);
    CHECK(m.dof() == 2);
    CHECK(m.nv() == 2);
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0] == path + ":" + position_of(text, "<mimic") +
                               ": warning: joint[j2].mimic: modelled as independent joints, each with its own "
                               "coordinate: j2 (mimics j1)");
    // The chain to the mimic finger, its source off the chain: a joint of its own.
    independent.tip = "panda_rightfinger";
    const auto panda = load_urdf(urdf_dir + "panda_with_fingers.urdf", independent);
    CHECK(panda.dof() == 8);
    CHECK(panda.joints.back().name == "panda_finger_joint2");
  }
  SUBCASE("a tree that branches loads whole, and a tip chooses a chain") {
    std::string text = two_link();
    text.insert(text.find("</robot>"), R"(  <joint name="j3" type="revolute"><parent link="base"/><child link="other"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="other"/>
)");
    const auto tree = load_urdf(scratch.write("branch.urdf", text), std::nullopt);
    CHECK(tree.dof() == 3);
    CHECK(tree.joints[2].name == "j3");
    CHECK(tree.joints[2].parent == -1);
    REQUIRE(tree.tips.size() == 2);
    CHECK(tree.tips[0].name == "l2");
    CHECK(tree.tips[1].name == "other");
    // With a tip it is the chain to it.
    CHECK(load_urdf(scratch.write("branch2.urdf", text), std::string("l2")).dof() == 2);
    CHECK(load_urdf(scratch.write("branch3.urdf", text), std::string("other")).dof() == 1);
  }
  SUBCASE("unknown tip link") {
    check_error(scratch, "tip", two_link(), "<robot", "--tip", {"found 'l3' (did you mean 'l1'?); the 3 links and frames are:\n  base, l1, l2"},
                std::string("l3"));
  }
  SUBCASE("loop") {
    std::string text = two_link();
    text.insert(text.find("</robot>"), R"(  <joint name="j3" type="revolute"><parent link="base"/><child link="l2"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
)");
    check_error(scratch, "loop", text, "<joint name=\"j3\"", "joint[j3].child",
                {"expected a tree, found a loop", "'l2' is the child of joint 'j2' and of joint 'j3'"});
  }
  SUBCASE("negative mass") {
    check_error(scratch, "mass", two_link("revolute", "", R"(<inertial><mass value="-1.5"/></inertial>)"),
                "<link name=\"l1\"", "link[l1].inertial.mass", {"expected a mass >= 0", "found -1.5"});
  }
  SUBCASE("inertia not positive semi-definite") {
    check_error(scratch, "psd",
                two_link("revolute", "",
                         R"(<inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)"),
                "<link name=\"l1\"", "link[l1].inertial.inertia",
                {"expected a physical inertia", "found mass 1 kg, ixx=1 iyy=1 izz=1 ixy=2", "not positive semi-definite",
                 "such a body can make M indefinite"});
  }
  SUBCASE("inertia violating the triangle inequality: loaded as written, one warning; refused by --strict") {
    const std::string text = two_link(
        "revolute", "", R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3"/></inertial>)");
    const std::string path = scratch.write("triangle.urdf", text);
    const auto m = load_urdf(path, std::nullopt);
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0].rfind(path + ":" + position_of(text, "<link name=\"l1\"") +
                                  ": warning: link[l1].inertial.inertia: the inertia violates the triangle inequality", 0) == 0);
    eomgen::description::LoadOptions strict;
    strict.strict = true;
    try {
      eomgen::description::load_urdf(path, strict);
      FAIL("no DescriptionError under --strict");
    } catch (const DescriptionError& e) {
      CHECK(std::string(e.what()).find("link[l1].inertial.inertia: expected a physical inertia (--strict), found mass 1 kg, "
                                       "ixx=1 iyy=1 izz=3") != std::string::npos);
    }
  }
  SUBCASE("zero axis") {
    check_error(scratch, "axis", two_link("revolute", "", "", "", "<origin xyz=\"0 0 0.1\"/>", "<axis xyz=\"0 0 0\"/>"),
                "<joint name=\"j1\"", "joint[j1].axis", {"expected an axis of non-zero length", "found 0 0 0"});
  }
  SUBCASE("NaN in an origin") {
    check_error(scratch, "nan", two_link("revolute", "", "", "", "<origin xyz=\"0 nan 0.1\" rpy=\"0 0 0\"/>"),
                "<origin xyz=\"0 nan", "joint[j1].origin.xyz", {"expected a finite number", "found '0 nan 0.1'"});
  }
  SUBCASE("a number that is not one") {
    check_error(scratch, "word", two_link("revolute", "", "", "", "<origin xyz=\"0 0\"/>"), "<origin xyz=\"0 0\"/>",
                "joint[j1].origin.xyz", {"expected 3 numbers", "found '0 0'"});
  }
  SUBCASE("what urdfdom rejects is placed at the joint it names") {
    std::string text = two_link();
    const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>";
    text.erase(text.find(limit), limit.size());  // a revolute joint needs limits
    check_error(scratch, "urdfdom", text, "<joint name=\"j1\"", "", {"urdfdom cannot read it", "j1"});
  }
}

TEST_CASE("urdf: the YAML writer keeps expressions and exact angles, and moves offset axes onto the frame") {
  using namespace eomgen::model;
  Model m;
  m.name = "written";
  m.description = "a test: with a colon";
  Parameter L, th, mass;
  L.name = "L1", L.symbol = make_symbol("L1"), L.value = 0.5, L.unit = "m";
  th.name = "th", th.symbol = make_symbol("th"), th.value = 0.3;
  mass.name = "m1", mass.symbol = make_symbol("m1"), mass.value = 2;
  m.parameters = {L, th, mass};
  m.gravity = vec3(0, -9.81, 0);
  Joint a;
  a.name = "a";
  a.origin.R = rotation_rpy(GiNaC::Pi / 2, 0, -GiNaC::Pi / 3);
  a.origin.p = vec3(L.symbol / 2, 0, -L.symbol);
  a.screw = GiNaC::matrix(6, 1);
  a.screw(2, 0) = 1;
  a.screw(4, 0) = -L.symbol;  // about z through (L1, 0, 0)
  a.link.mass = mass.symbol;
  a.link.com = vec3(L.symbol, 0, 0);
  a.link.inertia = zero3();
  a.link.inertia(0, 0) = a.link.inertia(1, 1) = mass.symbol * L.symbol * L.symbol / 12;
  a.viscous = GiNaC::numeric(0.1);
  a.limits.lower = -GiNaC::Pi;
  make_joint_symbols(a, "theta1");
  Joint b;
  b.name = "b";
  b.type = JointType::prismatic;
  b.origin.R = rotation_rpy(th.symbol, 0, 0);
  b.screw = GiNaC::matrix(6, 1);
  b.screw(5, 0) = 1;
  b.link.mass = 1;
  b.link.com = vec3(0, 0, GiNaC::numeric(0.1));
  make_joint_symbols(b, "q2");
  Joint c;  // a pitch of pi/2 with a float roll: the gimbal case
  c.name = "c";
  c.origin.R = rotation_rpy(GiNaC::numeric(0.4), GiNaC::Pi / 2, 0);
  c.screw = GiNaC::matrix(6, 1);
  c.screw(0, 0) = 1;
  c.link.mass = GiNaC::numeric(0.5);
  c.link.com = vec3(0, GiNaC::numeric(0.2), 0);
  c.link.inertia = identity3().mul_scalar(GiNaC::numeric(1, 100));
  make_joint_symbols(c, "q3");
  b.parent = 0, c.parent = 1;
  m.joints = {a, b, c};
  m.tip().name = "tool";
  m.tip().link = 2;
  m.tip().pose.p = vec3(0, 0, L.symbol);

  const std::string yaml = write_yaml(m);
  CAPTURE(yaml);
  CHECK(yaml == write_yaml(m));
  CHECK(yaml.find("origin: {xyz: [L1, ") != std::string::npos);
  CHECK(yaml.find(", -L1], rpy: [pi/2, 0, -pi/3]}") != std::string::npos);
  CHECK(yaml.find("rpy: [th, 0, 0]") != std::string::npos);
  CHECK(yaml.find("coordinate: theta1") != std::string::npos);
  CHECK(yaml.find("coordinate: q2") == std::string::npos);
  CHECK(yaml.find("friction: {viscous: 0.1}") != std::string::npos);
  CHECK(yaml.find("limits: {lower: -pi}") != std::string::npos);
  CHECK(yaml.find("L1: {value: 0.5, unit: m}") != std::string::npos);
  CHECK(yaml.find("armature") == std::string::npos);
  CHECK(yaml.find("gravity: [0, -9.81, 0]") != std::string::npos);
  eomgen::model::Model back;
  REQUIRE_NOTHROW(back = eomgen::description::parse_yaml(yaml, "written.yaml"));
  eomgen::testing::check_same_dynamics(to_runtime(back), to_runtime(m), 1e-12, 4);

  // A screw with a pitch has no frames form.
  Model pitched = m;
  pitched.joints[2].screw(3, 0) = GiNaC::numeric(1, 10);
  CHECK_THROWS_AS(write_yaml(pitched), eomgen::EmitError);
}
