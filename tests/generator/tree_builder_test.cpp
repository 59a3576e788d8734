// The tree builder the readers share (description/tree.hpp), through the URDF and YAML readers:
// mimic joints resolved (chains, cycles, unknown and fixed joints, a multiplier of 0, all problems
// in one run), links without inertials said aloud, frames kept through the fixed-link merge and
// usable as tips, and the default tips of a tree.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "error.hpp"
#include "support/scratch.hpp"
#include "support/robot_files.hpp"

namespace {

using eomgen::DescriptionError;
using eomgen::description::LoadOptions;
using eomgen::description::MimicPolicy;
using eomgen::model::evaluate;
using eomgen::model::Model;
using eomgen::testing::Scratch;

const char* const body = R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";

std::string urdf_link(const std::string& name, const std::string& inside = body) {
  return "  <link name=\"" + name + "\">" + inside + "</link>\n";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child, const std::string& type = "revolute",
                  const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>" +
         extra + "</joint>\n";
}

std::string robot(const std::string& inside) { return "<robot name=\"r\">\n" + inside + "</robot>\n"; }

/// A chain a -> b -> c on a base, with `mimics` in the joints' bodies.
std::string three(const std::string& ja = "", const std::string& jb = "", const std::string& jc = "") {
  return robot(urdf_link("base") + urdf_link("la") + urdf_link("lb") + urdf_link("lc") + joint("a", "base", "la", "revolute", ja) +
               joint("b", "la", "lb", "revolute", jb) + joint("c", "lb", "lc", "revolute", jc));
}

LoadOptions coupled() {
  LoadOptions o;
  o.mimic = MimicPolicy::coupled;
  return o;
}

struct Refusal {
  std::string message;
  std::vector<std::string> details;
};

Refusal refusal(const std::string& path, const LoadOptions& options) {
  try {
    eomgen::description::load(path, options);
  } catch (const DescriptionError& e) {
    return {e.what(), e.details()};
  }
  FAIL("no DescriptionError for " << path);
  return {};
}

using eomgen::testing::contains;

}  // namespace

TEST_CASE("tree builder: a mimic of a mimic is followed to its source, multipliers and offsets composed") {
  Scratch scratch;
  // b = 3 a + 0.2, c = 2 b + 0.1 = 6 a + 0.5.
  const std::string path =
      scratch.write("chain.urdf", three("", R"(<mimic joint="a" multiplier="3" offset="0.2"/>)", R"(<mimic joint="b" multiplier="2" offset="0.1"/>)"));
  const Model m = eomgen::description::load(path, coupled());
  REQUIRE(m.dof() == 3);
  CHECK(!m.joints[0].mimic);
  REQUIRE(m.joints[1].mimic);
  CHECK(m.joints[1].mimic->source == 0);
  CHECK(evaluate(m.joints[1].mimic->multiplier, {}) == 3);
  CHECK(evaluate(m.joints[1].mimic->offset, {}) == doctest::Approx(0.2).epsilon(1e-15));
  REQUIRE(m.joints[2].mimic);
  CHECK(m.joints[2].mimic->source == 0);
  CHECK(evaluate(m.joints[2].mimic->multiplier, {}) == 6);
  CHECK(evaluate(m.joints[2].mimic->offset, {}) == doctest::Approx(0.5).epsilon(1e-15));
  // Independent on request: no ties, one warning naming both.
  LoadOptions independent;
  independent.mimic = MimicPolicy::independent;
  const Model free = eomgen::description::load(path, independent);
  CHECK(!free.joints[1].mimic);
  CHECK(!free.joints[2].mimic);
  REQUIRE(free.warnings.size() == 1);
  CHECK(contains(free.warnings[0], ": warning: joint[b].mimic: modelled as independent joints, each with its own coordinate: "
                                   "b (mimics a), c (mimics b)"));
}

TEST_CASE("tree builder: a YAML joint's mimic: key ties it the same way") {
  const std::string yaml = R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, axis: [0, 0, 1], link: {mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}}}
  - {name: b, type: revolute, axis: [0, 0, 1], origin: {xyz: [0, 0, 1]}, link: {mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}},
     mimic: {joint: a, multiplier: -0.5, offset: pi/6}}
)";
  const Model m = eomgen::description::parse_yaml(yaml, "r.yaml", coupled());
  REQUIRE(m.joints[1].mimic);
  CHECK(m.joints[1].mimic->source == 0);
  CHECK(evaluate(m.joints[1].mimic->multiplier, {}) == -0.5);
  CHECK(evaluate(m.joints[1].mimic->offset, {}) == doctest::Approx(3.14159265358979 / 6).epsilon(1e-12));
  CHECK(m.joints[1].mimic->where.line == 6);
  CHECK(contains(
      [&] {
        try {
          eomgen::description::parse_yaml(R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, axis: [0, 0, 1], link: {mass: 1}}
  - {name: f, type: fixed, mimic: {joint: a}}
)",
                                          "r.yaml", coupled());
        } catch (const DescriptionError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      "r.yaml:5:35: joints[1].mimic: a fixed joint has no mimic"));
}

TEST_CASE("tree builder: bad mimics are refused, all of one description in one error") {
  Scratch scratch;
  SUBCASE("a cycle") {
    const std::string path = scratch.write("cycle.urdf", three("", R"(<mimic joint="c"/>)", R"(<mimic joint="b"/>)"));
    const Refusal r = refusal(path, coupled());
    CHECK(contains(r.message, ": joint[b].mimic: expected mimic joints that end at an independent joint, found a cycle: b -> c -> b"));
  }
  SUBCASE("a joint that mimics itself") {
    const std::string path = scratch.write("self.urdf", three("", R"(<mimic joint="b"/>)"));
    CHECK(contains(refusal(path, coupled()).message, "joint[b].mimic: expected another joint, found the joint itself"));
  }
  SUBCASE("an unknown joint, a multiplier of 0 and a fixed joint, together") {
    std::string text = three("", R"(<mimic joint="aa"/>)", R"(<mimic joint="a" multiplier="0"/>)");
    text.insert(text.find("</robot>"), urdf_link("ld") + joint("d", "lc", "ld", "revolute", R"(<mimic joint="weld"/>)") + urdf_link("lw") +
                                           joint("weld", "lc", "lw", "fixed"));
    const std::string path = scratch.write("three.urdf", text);
    const Refusal r = refusal(path, coupled());
    CAPTURE(r.message);
    CHECK(contains(r.message, "joint[b].mimic: expected the name of a joint, found 'aa' (did you mean 'a'?) (and 2 more errors, below)"));
    REQUIRE(r.details.size() == 2);
    CHECK(contains(r.details[0], ": error: joint[c].mimic.multiplier: expected a finite multiplier other than 0, found 0"));
    CHECK(contains(r.details[1], ": error: joint[d].mimic: expected a moving joint of the model, found 'weld', which is fixed"));
    // Independent, the same file loads: the ties are not read.
    LoadOptions independent;
    independent.mimic = MimicPolicy::independent;
    CHECK(eomgen::description::load(path, independent).dof() == 4);
  }
  SUBCASE("a multiplier that is not a number") {
    const std::string path = scratch.write("inf.urdf", three("", R"(<mimic joint="a" multiplier="inf"/>)"));
    CHECK(contains(refusal(path, coupled()).message, "joint[b].mimic.multiplier: expected a finite number, found 'inf'"));
  }
}

TEST_CASE("tree builder: links without an inertial are named in one warning; a joint that moves only such links too") {
  Scratch scratch;
  const std::string text = robot(urdf_link("base") + urdf_link("la", "") + urdf_link("lb", "<visual><geometry><box size=\"1 1 1\"/></geometry></visual>") +
                                 urdf_link("lc") + joint("a", "base", "la") + joint("b", "la", "lb") + joint("c", "lb", "lc"));
  const std::string path = scratch.write("massless.urdf", text);
  const Model m = eomgen::description::load(path);
  CHECK(!m.joints[0].inertial_given);
  CHECK(!m.joints[1].inertial_given);
  CHECK(m.joints[2].inertial_given);
  REQUIRE(m.warnings.size() == 1);
  CHECK(m.warnings[0] == path + ":3:3: warning: link[la]: 2 of the 3 moving links have no inertial and are massless in the "
                                "model (its mass, 1 kg, is the other links'): la, lb");
  // The last joint moving a link with no inertial: M is singular at every q, said at load.
  const std::string last = scratch.write(
      "last.urdf", robot(urdf_link("base") + urdf_link("la") + urdf_link("lb", "") + joint("a", "base", "la") + joint("b", "la", "lb")));
  const Model singular = eomgen::description::load(last);
  REQUIRE(singular.warnings.size() == 2);
  CHECK(contains(singular.warnings[1], ": warning: M is singular at every q: 1 joint moves only massless links (inertials left "
                                       "out), without armature: b (lb)"));
}

TEST_CASE("tree builder: every link merged through a fixed joint stays a frame, a tip on request or by default") {
  Scratch scratch;
  // la carries a tool (an empty frame) and a collision shape of no mass; lb a foot with mass and
  // a shape: the default tips are the frames that are not shapes.
  const std::string shape = "<collision><geometry><sphere radius=\"0.01\"/></geometry></collision>";
  std::string text = robot(urdf_link("base") + urdf_link("la") + urdf_link("tool", "") + urdf_link("cover", shape) + urdf_link("lb") + urdf_link("foot") +
                           urdf_link("capsule", shape) + joint("a", "base", "la") + joint("t", "la", "tool", "fixed") +
                           joint("s", "la", "cover", "fixed") + joint("b", "base", "lb") + joint("f", "lb", "foot", "fixed") +
                           joint("cap", "lb", "capsule", "fixed"));
  const std::string path = scratch.write("frames.urdf", text);
  const Model m = eomgen::description::load(path);
  REQUIRE(m.tips.size() == 2);
  CHECK(m.tips[0].name == "tool");
  CHECK(m.tips[0].link == 0);
  CHECK(m.tips[1].name == "foot");
  CHECK(m.tips[1].link == 1);
  CHECK(evaluate(m.tips[1].pose.p(2, 0), {}) == doctest::Approx(0.1).epsilon(1e-12));  // the fixed joint's origin
  // The foot's mass is merged into lb: 2 kg.
  CHECK(evaluate(m.joints[1].link.mass, {}) == 2);
  // A shape is a frame on request.
  LoadOptions options;
  options.tip = "cover,capsule";
  const Model shapes = eomgen::description::load(path, options);
  REQUIRE(shapes.tips.size() == 2);
  CHECK(shapes.tips[0].name == "cover");
  CHECK(shapes.tips[1].name == "capsule");
  // A wrong name: the nearest, and every link and frame on lines of their own.
  options.tip = "fot";
  const Refusal r = refusal(path, options);
  CHECK(contains(r.message, ": --tip: expected the name of a link or frame, found 'fot' (did you mean 'foot'?); the 7 links and "
                            "frames are:"));
  REQUIRE(r.details.size() == 1);
  CHECK(r.details[0] == "  base, la, tool, cover, lb, foot, capsule");  // in the file's order
}
