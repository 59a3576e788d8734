// Bad descriptions: every one is an error (never silently accepted), reported once as
// "file:line:column: field.path: message" at the offending key or value, with what was expected,
// what was found and, for a misspelt name, a "did you mean" hint. And the CLI: exit status 2, one
// line on stderr, no output file left behind.
//
// The YAML of each case is a raw string whose first line is line 1, so the expected line:column
// can be read off the literal.
#include <doctest/doctest.h>

#include "support/robot_files.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "error.hpp"
#include "description/yaml_description.hpp"

using eomgen::DescriptionError;
using eomgen::description::parse_yaml;

namespace {

struct BadCase {
  const char* what;      // a short name for the report
  const char* yaml;      // the description
  const char* where;     // "line:column" of the offending key or value
  const char* field;     // the field path in the message ("" when none)
  const char* fragment;  // part of the expected-vs-found text
};

const char* const bad_file = "bad_robot.yaml";

void check_bad(const BadCase& c) {
  CAPTURE(std::string(c.what));
  std::string message;
  bool threw = false;
  try {
    parse_yaml(c.yaml, bad_file);
  } catch (const DescriptionError& e) {
    threw = true;
    message = e.what();
  } catch (const std::exception& e) {
    FAIL_CHECK("threw something other than a DescriptionError: " << e.what());
    return;
  }
  CAPTURE(message);
  if (!threw) {
    FAIL_CHECK("accepted a bad description");
    return;
  }
  const std::string prefix = std::string(bad_file) + ":" + c.where + ": ";
  CHECK(message.compare(0, prefix.size(), prefix) == 0);
  if (*c.field) CHECK(message.find(std::string(c.field) + ": ") != std::string::npos);
  CHECK(message.find(c.fragment) != std::string::npos);
  CHECK(message.find('\n') == std::string::npos);
}

void check_all(const std::vector<BadCase>& cases) {
  for (const auto& c : cases) check_bad(c);
}

}  // namespace

TEST_CASE("bad input: malformed YAML is reported where the parser stopped") {
  check_all({
      {"unclosed bracket", R"(name: r
kinematics: frames
joints: [{name: a, type: revolute, axis: [0, 0, 1]}
)",
       "4:1", "", "malformed YAML: end of sequence flow not found"},
      {"unclosed brace", R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, axis: [0, 0, 1]
)",
       "5:1", "", "malformed YAML: end of map flow not found"},
      {"bad indentation", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
   axis: [0, 0, 1]
)",
       "6:4", "", "malformed YAML"},
      {"a tab in the indentation",
       "name: r\n"
       "kinematics: frames\n"
       "joints:\n"
       "\t- {name: a, type: revolute, axis: [0, 0, 1]}\n",
       "4:2", "", "malformed YAML"},
      {"an undefined alias", R"(name: *robot
kinematics: frames
)",
       "1:7", "", "malformed YAML: the referenced anchor is not defined"},
      {"a second document", R"(name: r
kinematics: frames
joints: [{name: a, type: revolute, axis: [0, 0, 1]}]
---
name: s
)",
       "5:1", "", "expected one YAML document, found a second one"},
  });
}

TEST_CASE("bad input: the top level must be a map") {
  check_all({
      {"empty file", "", "1:1", "", "empty file"},
      {"only a comment", "# nothing here\n", "1:1", "", "empty file"},
      {"a scalar", R"(planar_2r
)",
       "1:1", "", "found 'planar_2r'"},
      {"a list", R"(- name: r
- kinematics: frames
)",
       "1:1", "", "found a list"},
  });
}

TEST_CASE("bad input: unknown fields, with a hint where a close name exists") {
  check_all({
      {"top level: kinematic", R"(name: r
kinematic: frames
joints: []
)",
       "2:1", "kinematic", "unknown field (did you mean 'kinematics'?)"},
      {"top level: joitns", R"(name: r
kinematics: frames
joitns: []
)",
       "3:1", "joitns", "(did you mean 'joints'?)"},
      {"in a joint: axes", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axes: [0, 0, 1]
)",
       "6:5", "joints[0].axes", "(did you mean 'axis'?)"},
      {"in a link: mas", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link: {mas: 1}
)",
       "7:12", "joints[0].link.mas", "(did you mean 'mass'?)"},
      {"in an inertia: Ixx", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        Ixx: 1
)",
       "10:9", "joints[0].link.inertia.Ixx", "(did you mean 'ixx'?)"},
      {"in an origin: xzy", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    origin:
      xzy: [0, 0, 1]
)",
       "8:7", "joints[0].origin.xzy", "(did you mean 'xyz'?)"},
      {"in a link, no close name", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      colour: red
)",
       "8:7", "joints[0].link.colour", "unknown field; expected one of name, mass, com, inertia, bodies"},
      {"a dh field in the frames form", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    alpha: 0
)",
       "7:5", "joints[0].alpha", "unknown field"},
      {"in a parameter: units", R"(name: r
parameters:
  m:
    value: 1
    units: kg
kinematics: frames
)",
       "5:5", "parameters.m.units", "(did you mean 'unit'?)"},
      {"in friction: viscos", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    friction:
      viscos: 0.1
)",
       "8:7", "joints[0].friction.viscos", "(did you mean 'viscous'?)"},
      {"in limits: lowr", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    limits:
      lowr: -1
)",
       "8:7", "joints[0].limits.lowr", "(did you mean 'lower'?)"},
      {"in a poe joint: scew", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    scew: [0, 0, 1, 0, 0, 0]
)",
       "6:5", "joints[0].scew", "(did you mean 'screw'?)"},
      {"in a primitive: lenght", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        rod:
          lenght: 1
)",
       "11:11", "joints[0].link.inertia.rod.lenght", "(did you mean 'length'?)"},
  });
}

TEST_CASE("bad input: missing fields") {
  check_all({
      {"name", R"(kinematics: frames
joints: []
)",
       "1:1", "name", "missing field"},
      {"kinematics", R"(name: r
joints: []
)",
       "1:1", "kinematics", "missing field"},
      {"joints", R"(name: r
kinematics: frames
)",
       "1:1", "joints", "missing field"},
      {"a joint's name", R"(name: r
kinematics: frames
joints:
  - type: revolute
    axis: [0, 0, 1]
)",
       "4:5", "joints[0].name", "missing field"},
      {"a joint's type", R"(name: r
kinematics: frames
joints:
  - name: a
    axis: [0, 0, 1]
)",
       "4:5", "joints[0].type", "missing field"},
      {"a joint's axis (frames)", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
)",
       "4:5", "joints[0].axis", "missing field"},
      {"the dh convention", R"(name: r
kinematics: dh
joints:
  - {name: a, type: revolute}
)",
       "1:1", "convention", "missing field"},
      {"a poe home", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    screw: [0, 0, 1, 0, 0, 0]
)",
       "4:5", "joints[0].home", "missing field"},
      {"a poe axis (no screw)", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    home: {xyz: [0, 0, 0]}
)",
       "4:5", "joints[0].axis", "missing field"},
      {"a composite body's mass", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      bodies:
        - {inertia: point}
)",
       "9:11", "joints[0].link.bodies[0].mass", "missing field"},
      {"a parameter's value", R"(name: r
parameters:
  m: {unit: kg}
)",
       "3:6", "parameters.m.value", "missing field"},
  });
}

TEST_CASE("bad input: wrong types") {
  check_all({
      {"joints a map", R"(name: r
kinematics: frames
joints: {name: a}
)",
       "3:9", "joints", "expected a list of joints, found a map"},
      {"mass a list", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: [1, 2]
)",
       "8:13", "joints[0].link.mass", "expected a single value, found a list"},
      {"xyz of 2 numbers", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    origin:
      xyz: [0, 1]
)",
       "8:12", "joints[0].origin.xyz", "expected a list of 3 numbers, found a list of 2"},
      {"rpy a string", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    origin:
      rpy: up
)",
       "8:12", "joints[0].origin.rpy", "expected a list of 3 numbers, found 'up'"},
      {"name a list", R"(name: [a, b]
kinematics: frames
joints: []
)",
       "1:7", "name", "expected a single value, found a list"},
      {"a joint a scalar", R"(name: r
kinematics: frames
joints:
  - a
)",
       "4:5", "joints[0]", "expected a map, found 'a'"},
      {"inertia an unknown word", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia: solid
)",
       "9:16", "joints[0].link.inertia", "expected point or a map (a tensor or a primitive), found 'solid'"},
      {"gravity a word", R"(name: r
gravity: down
kinematics: frames
joints: []
)",
       "2:10", "gravity", "expected a list of 3 numbers, found 'down'"},
      {"parameters a list", R"(name: r
parameters: [m, 1]
kinematics: frames
joints: []
)",
       "2:13", "parameters", "expected a map of name: default value, found a list"},
      {"a box size of 2", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        box: {size: [1, 2]}
)",
       "10:21", "joints[0].link.inertia.box.size", "expected a list of 3 numbers, found a list of 2"},
  });
}

TEST_CASE("bad input: duplicates") {
  check_all({
      {"a top-level key", R"(name: r
kinematics: frames
name: s
joints: []
)",
       "3:1", "name", "duplicate key"},
      {"a joint's key", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    type: prismatic
    axis: [0, 0, 1]
)",
       "6:5", "joints[0].type", "duplicate key"},
      {"joint names", R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, axis: [0, 0, 1]}
  - {name: a, type: revolute, axis: [0, 0, 1]}
)",
       "5:12", "joints[1].name", "duplicate joint name 'a'"},
      {"link names", R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, axis: [0, 0, 1], link: {name: arm}}
  - {name: b, type: revolute, axis: [0, 0, 1], link: {name: arm}}
)",
       "5:61", "joints[1].link.name", "duplicate link name 'arm'"},
      {"parameters", R"(name: r
parameters:
  m: 1
  m: 2
kinematics: frames
)",
       "4:3", "parameters.m", "duplicate parameter"},
      {"coordinates", R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, coordinate: q, axis: [0, 0, 1]}
  - {name: b, type: revolute, coordinate: q, axis: [0, 0, 1]}
)",
       "5:43", "joints[1].coordinate", "'q' is already a parameter or another joint's coordinate"},
  });
}

TEST_CASE("bad input: masses and inertias") {
  check_all({
      {"negative mass", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: -1
)",
       "8:13", "joints[0].link.mass", "expected a mass >= 0, found -1"},
      {"negative mass from a parameter", R"(name: r
parameters: {m: 2}
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1 - m
)",
       "9:13", "joints[0].link.mass", "expected a mass >= 0, found -1"},
      {"not symmetric (matrix form)", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        matrix: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]
)",
       "10:9", "joints[0].link.inertia", "not symmetric"},
      {"not positive semi-definite", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 2}
)",
       "9:16", "joints[0].link.inertia", "not positive semi-definite"},
      // (Off the triangle inequality at any margin is a warning: load_checks_test.cpp.)
      {"inertia rotation not orthonormal", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        sphere: {radius: 0.1}
        rotation:
          matrix: [[1, 0, 0], [0, 2, 0], [0, 0, 1]]
)",
       "12:19", "joints[0].link.inertia.rotation.matrix", "expected a rotation (orthonormal, determinant +1)"},
      {"inertia rotation a reflection", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        sphere: {radius: 0.1}
        rotation:
          matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]
)",
       "12:19", "joints[0].link.inertia.rotation.matrix", "determinant -1"},
      {"two inertia forms", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia: {ixx: 1, iyy: 1, izz: 1, sphere: {radius: 1}}
)",
       "9:16", "joints[0].link.inertia", "give one inertia"},
      {"negative rod length", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        rod: {length: -1, axis: x}
)",
       "10:23", "joints[0].link.inertia.rod.length", "expected a length >= 0"},
      {"unknown primitive axis", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      inertia:
        cylinder: {radius: 0.1, length: 1, axis: w}
)",
       "10:50", "joints[0].link.inertia.cylinder.axis", "expected x, y or z, found 'w'"},
      {"composite link with a mass", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: 1
      bodies:
        - {mass: 1}
)",
       "8:13", "joints[0].link.mass", "a composite link states each body's mass and inertia under bodies"},
      {"empty bodies", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      bodies: []
)",
       "8:15", "joints[0].link.bodies", "expected a non-empty list of bodies"},
      {"a composite body's negative mass", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      bodies:
        - {mass: 1}
        - {mass: -2}
)",
       "10:18", "joints[0].link.bodies[1].mass", "expected a mass >= 0, found -2"},
  });
}

TEST_CASE("bad input: axes, screws and transforms") {
  check_all({
      {"zero-length axis", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 0]
)",
       "6:11", "joints[0].axis", "expected an axis of non-zero length (a direction), found 0 0 0"},
      {"zero-length poe axis from a parameter", R"(name: r
parameters: {k: 0}
kinematics: poe
joints:
  - name: a
    type: prismatic
    axis: [k, 0, 0]
    home: {xyz: [0, 0, 0]}
)",
       "7:11", "joints[0].axis", "zero length"},
      {"poe home matrix not a rotation", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    screw: [0, 0, 1, 0, 0, 0]
    home:
      matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]
)",
       "8:15", "joints[0].home.matrix", "expected a rigid transform"},
      {"poe home matrix last row", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    screw: [0, 0, 1, 0, 0, 0]
    home:
      matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 2]]
)",
       "8:58", "joints[0].home.matrix[3]", "expected the last row [0, 0, 0, 1]"},
      {"poe screw with |omega| = 2", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    screw: [0, 0, 2, 0, 0, 0]
    home: {xyz: [0, 0, 0]}
)",
       "6:12", "joints[0].screw", "expected a revolute screw with |omega| = 1, found |omega| = 2"},
      {"poe prismatic screw that turns", R"(name: r
kinematics: poe
joints:
  - name: a
    type: prismatic
    screw: [0, 0, 1, 0, 0, 0]
    home: {xyz: [0, 0, 0]}
)",
       "6:12", "joints[0].screw", "expected a prismatic screw (0, v) with |v| = 1"},
      {"poe screw and axis both", R"(name: r
kinematics: poe
joints:
  - name: a
    type: revolute
    screw: [0, 0, 1, 0, 0, 0]
    axis: [0, 0, 1]
    home: {xyz: [0, 0, 0]}
)",
       "7:11", "joints[0].axis", "give either screw or axis/point, not both"},
  });
}

TEST_CASE("bad input: parameters and expressions") {
  check_all({
      {"undefined parameter, with a hint", R"(name: r
parameters: {m1: 1}
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: m2
)",
       "9:13", "joints[0].link.mass", "undefined parameter 'm2' (did you mean 'm1'?)"},
      {"undefined parameter, none defined", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    offset: theta0
)",
       "7:13", "joints[0].offset", "undefined parameter 'theta0'; no parameters are defined"},
      {"a parameter's default uses a later one", R"(name: r
parameters:
  a: 2 * b
  b: 1
)",
       "3:6", "parameters.a", "undefined parameter 'b'"},
      {"parameter named class", R"(name: r
parameters:
  class: 1
)",
       "3:3", "parameters.class", "C++ keyword"},
      {"parameter named int", R"(name: r
parameters:
  m: 1
  int: 2
)",
       "4:3", "parameters.int", "C++ keyword"},
      {"parameter named 2m", R"(name: r
parameters:
  2m: 1
)",
       "3:3", "parameters.2m", "expected an identifier of every output language (ASCII letters, digits and '_', a letter first, no '__', at most 63 characters), found '2m'"},
      {"parameter named m-1", R"(name: r
parameters:
  m-1: 1
)",
       "3:3", "parameters.m-1", "expected an identifier of every output language (ASCII letters, digits and '_', a letter first, no '__', at most 63 characters), found 'm-1'"},
      // One policy for every output language (description/names.hpp): what any of them takes already.
      {"parameter named as a Python keyword", "name: r\nparameters:\n  lambda: 1\n", "3:3", "parameters.lambda",
       "found 'lambda', a Python keyword"},
      {"parameter named as a MATLAB keyword", "name: r\nparameters:\n  end: 1\n", "3:3", "parameters.end",
       "found 'end', a MATLAB keyword"},
      {"parameter named as a C macro", "name: r\nparameters:\n  errno: 1\n", "3:3", "parameters.errno",
       "found 'errno', a macro of the C and C++ headers that the emitted code includes"},
      {"parameter named as M_PI", "name: r\nparameters:\n  M_PI: 1\n", "3:3", "parameters.M_PI", "found 'M_PI', a macro"},
      {"parameter named as ParamsOf's scalar", "name: r\nparameters:\n  S: 1\n", "3:3", "parameters.S",
       "found 'S', a name the emitted Params already takes"},
      {"parameter named self", "name: r\nparameters:\n  self: 1\n", "3:3", "parameters.self", "already takes"},
      {"parameter with a double underscore", "name: r\nparameters:\n  m__1: 1\n", "3:3", "parameters.m__1", "no '__'"},
      {"parameter with a leading underscore", "name: r\nparameters:\n  _m: 1\n", "3:3", "parameters._m", "a letter first"},
      {"parameter of 64 characters",
       "name: r\nparameters:\n  m123456789012345678901234567890123456789012345678901234567890123: 1\n", "3:3",
       "parameters.m123456789012345678901234567890123456789012345678901234567890123",
       "(64 characters)"},
      {"robot named Eigen", "name: Eigen\nkinematics: frames\njoints: []\n", "1:7", "name",
       "found 'Eigen', a name the emitted code already uses beside the robot's"},
      {"robot named std", "name: std\nkinematics: frames\njoints: []\n", "1:7", "name", "found 'std', a name the emitted code"},
      {"robot named as a C function", "name: time\nkinematics: frames\njoints: []\n", "1:7", "name",
       "found 'time', a name of the global namespace of the C++ header's includes"},
      {"robot named as a Python keyword", "name: None\nkinematics: frames\njoints: []\n", "1:7", "name", "Python keyword"},
      {"joint name with a newline", "name: r\nkinematics: frames\njoints:\n  - {name: \"a\\nb\", type: revolute, axis: [0, 0, 1]}\n",
       "4:12", "joints[0].name", "expected a name without control, format or separator characters (it would print as another), found U+000A at offset 1"},
      {"joint name with a bidi override", "name: r\nkinematics: frames\njoints:\n  - {name: \"a\u202eb\", type: revolute, axis: [0, 0, 1]}\n",
       "4:12", "joints[0].name", "found U+202E at offset 1"},
      {"joint name with NUL", "name: r\nkinematics: frames\njoints:\n  - {name: \"a\\0\", type: revolute, axis: [0, 0, 1]}\n",
       "4:12", "joints[0].name", "found U+0000 at offset 1"},
      {"description not UTF-8", "name: r\ndescription: \"caf\xe9\"\nkinematics: frames\njoints: []\n", "2:14", "description",
       "expected text in UTF-8, found the byte 0xe9 at offset 3, which is not"},
      {"tip name with a line separator", "name: r\nkinematics: frames\njoints:\n  - {name: a, type: revolute, axis: [0, 0, 1]}\ntip: {name: \"t\u2028\"}\n",
       "5:13", "tip.name", "found U+2028 at offset 1"},
      {"a sign after / that the parser would stretch", "name: r\nparameters:\n  a: 1/-2+3\n", "3:6", "parameters.a",
       "expected parentheses around a signed operand after '/' (the expression parser would apply the sign to all that follows"},
      {"a sign after ^ (an exponent of all that follows)", "name: r\nparameters:\n  a: 3^+2+1\n", "3:6", "parameters.a",
       "a signed operand after '^'"},
      {"a decimal exponent no double has", "name: r\nparameters:\n  a: 1e-666666666\n", "3:6", "parameters.a",
       "expected a decimal exponent of at most 400 in magnitude (beyond, a double overflows or underflows)"},
      {"pi redefined", R"(name: r
parameters:
  pi: 3.14
)",
       "3:3", "parameters.pi", "'pi' is predefined"},
      {"an incomplete expression", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    offset: 1 +
)",
       "7:13", "joints[0].offset", "expected a number or an expression over the parameters, found '1 +'"},
  });
}

TEST_CASE("bad input: names, forms and joint types") {
  check_all({
      {"robot name not an identifier", R"(name: 2r
kinematics: frames
joints: []
)",
       "1:7", "name", "expected an identifier of every output language (ASCII letters, digits and '_', a letter first, no '__', at most 63 characters), found '2r'"},
      {"robot name with a dash", R"(name: my-robot
kinematics: frames
joints: []
)",
       "1:7", "name", "found 'my-robot'"},
      {"robot name a keyword", R"(name: class
kinematics: frames
joints: []
)",
       "1:7", "name", "found 'class'"},
      {"unknown kinematics form", R"(name: r
kinematics: frame
joints: []
)",
       "2:13", "kinematics", "expected frames, dh or poe, found 'frame' (did you mean 'frames'?)"},
      {"convention for frames", R"(name: r
kinematics: frames
convention: standard
joints: []
)",
       "3:13", "convention", "applies to kinematics: dh only"},
      {"bad convention", R"(name: r
kinematics: dh
convention: standart
joints: []
)",
       "3:13", "convention", "expected standard or modified, found 'standart' (did you mean 'standard'?)"},
      {"unknown joint type", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolut
    axis: [0, 0, 1]
)",
       "5:11", "joints[0].type", "found 'revolut' (did you mean 'revolute'?)"},
      {"fixed joint in dh", R"(name: r
kinematics: dh
convention: standard
joints:
  - name: a
    type: fixed
)",
       "6:11", "joints[0].type", "expected revolute or prismatic, found 'fixed'"},
      {"fixed joint with an axis", R"(name: r
kinematics: frames
joints:
  - {name: a, type: revolute, axis: [0, 0, 1]}
  - name: b
    type: fixed
    axis: [0, 0, 1]
)",
       "7:11", "joints[1].axis", "a fixed joint has no axis"},
      {"coordinate not an identifier", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    coordinate: 1q
    axis: [0, 0, 1]
)",
       "6:17", "joints[0].coordinate", "expected an identifier of every output language (ASCII letters, digits and '_', a letter first, no '__', at most 63 characters), found '1q'"},
      {"coordinate a keyword", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    coordinate: int
    axis: [0, 0, 1]
)",
       "6:17", "joints[0].coordinate", "found 'int'"},
      {"coordinate clashes with a parameter", R"(name: r
parameters: {theta: 1}
kinematics: frames
joints:
  - name: a
    type: revolute
    coordinate: theta
    axis: [0, 0, 1]
)",
       "7:17", "joints[0].coordinate", "'theta' is already a parameter"},
      {"default coordinate clashes with a parameter", R"(name: r
parameters: {q1: 1}
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
)",
       "5:5", "joints[0].coordinate", "'q1' is already a parameter"},
      {"only fixed joints", R"(name: r
kinematics: frames
joints:
  - name: a
    type: fixed
    link: {mass: 1}
)",
       "4:3", "joints", "expected at least one moving joint"},
      {"no joints", R"(name: r
kinematics: frames
joints: []
)",
       "3:9", "joints", "expected at least one moving joint"},
  });
}

TEST_CASE("bad input: numbers that are not finite") {
  check_all({
      {".nan", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mass: .nan
)",
       "8:13", "joints[0].link.mass", "found '.nan'"},
      {".inf", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    origin:
      xyz: [0, .inf, 0]
)",
       "8:16", "joints[0].origin.xyz[1]", "found '.inf'"},
      {"-.inf parameter", R"(name: r
parameters:
  L: -.inf
)",
       "3:6", "parameters.L", "found '-.inf'"},
      {"1/0", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    offset: 1/0
)",
       "7:13", "joints[0].offset", "found '1/0'"},
      {"1/(L - L) over a parameter", R"(name: r
parameters: {L: 1}
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    offset: 1/(L - L)
)",
       "8:13", "joints[0].offset", "found '1/(L - L)'"},
      {"1e400 overflows", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    armature: 1e400
)",
       "7:15", "joints[0].armature", "expected a finite real number, found '1e400'"},
      {"sqrt(-1) is not real", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    offset: sqrt(-1)
)",
       "7:13", "joints[0].offset", "expected a finite real number, found 'sqrt(-1)'"},
  });
}

TEST_CASE("bad input: limits, friction and armature") {
  check_all({
      {"lower > upper", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    limits: {lower: 1, upper: -1}
)",
       "7:13", "joints[0].limits", "expected lower <= upper, found lower 1 > upper -1"},
      {"negative viscous friction", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    friction: {viscous: -0.1}
)",
       "7:25", "joints[0].friction.viscous", "expected a value >= 0, found -0.1"},
      {"negative Coulomb friction", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    friction: {viscous: 0.1, coulomb: -0.2}
)",
       "7:39", "joints[0].friction.coulomb", "expected a value >= 0, found -0.2"},
      {"negative armature", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    armature: -0.01
)",
       "7:15", "joints[0].armature", "expected a value >= 0, found '-0.01'"},
      {"negative velocity limit", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    limits: {velocity: -1}
)",
       "7:24", "joints[0].limits.velocity", "expected a value >= 0, found -1"},
      {"negative effort limit", R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    limits: {effort: -5}
)",
       "7:22", "joints[0].limits.effort", "expected a value >= 0, found -5"},
  });
}

// Known gaps, not fixed because the fix is not small:
// - yaml-cpp 0.7 takes an unterminated quoted scalar as running to the end of the input, so a
//   last line `description: "oops` is accepted (earlier in the file, the swallowed keys give some
//   other error instead). Catching it needs a check of the raw text or another YAML parser.
// - A key with no value (`name:` then a new line) is a null node whose mark yaml-cpp puts at the
//   next token (2:1 here), not at the key (1:1); the field path is right, the location is not.
TEST_CASE("bad input: known gaps" * doctest::skip()) {
  check_all({
      {"an unterminated quote at the end of the file", R"(name: r
kinematics: frames
joints: [{name: a, type: revolute, axis: [0, 0, 1]}]
description: "oops
)",
       "4:14", "", "malformed YAML"},
      {"a key with no value", R"(name:
kinematics: frames
joints: [{name: a, type: revolute, axis: [0, 0, 1]}]
)",
       "1:1", "name", "expected a single value, found nothing"},
  });
}

#ifdef EOMGEN_CLI
using eomgen::testing::read_text;
using eomgen::testing::run;

namespace {


bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}


}  // namespace

TEST_CASE("bad input: the CLI exits with status 2, one line on stderr, and writes no output") {
  char dir_template[] = "/tmp/eomgen_bad_input_XXXXXX";
  const char* made = ::mkdtemp(dir_template);
  REQUIRE(made != nullptr);
  const std::string dir = made;
  const std::string cli = EOMGEN_CLI;
  REQUIRE(exists(cli));

  const std::string bad = dir + "/bad.yaml";
  {
    std::ofstream out(bad, std::ios::binary);
    out << R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    axis: [0, 0, 1]
    link:
      mas: 1
)";
  }
  const std::string out_file = dir + "/out.txt", err_file = dir + "/err.txt";

  SUBCASE("info") {
    const int code = run("'" + cli + "' info '" + bad + "' >'" + out_file + "' 2>'" + err_file + "'");
    CHECK(code == 2);
    const std::string err = read_text(err_file);
    CAPTURE(err);
    REQUIRE(!err.empty());
    CHECK(err.back() == '\n');
    CHECK(err.find('\n') == err.size() - 1);  // exactly one line
    CHECK(err.compare(0, bad.size() + 6, bad + ":8:7: ") == 0);
    CHECK(err.find("joints[0].link.mas") != std::string::npos);
    CHECK(err.find("did you mean 'mass'") != std::string::npos);
  }

  SUBCASE("convert leaves no output file") {
    const std::string converted = dir + "/converted.yaml";
    const int code =
        run("'" + cli + "' convert '" + bad + "' -o '" + converted + "' >'" + out_file + "' 2>'" + err_file + "'");
    CHECK(code == 2);
    CHECK(!exists(converted));
    const std::string err = read_text(err_file);
    CAPTURE(err);
    CHECK(err.find('\n') == err.size() - 1);
    CHECK(err.compare(0, bad.size() + 1, bad + ":") == 0);
    // No temporary file is left behind either: the directory holds only what this test wrote.
    CHECK(run("test $(ls -A '" + dir + "' | wc -l) -eq 3") == 0);
  }

  std::remove(out_file.c_str());
  std::remove(err_file.c_str());
  std::remove(bad.c_str());
  ::rmdir(dir.c_str());
}
#endif
