// YAML descriptions: the three kinematic forms, inertia primitives and composites, symbolic
// parameters, and the numeric model they give the runtime.
#include <doctest/doctest.h>

#include <cmath>

#include "error.hpp"
#include "description/inertia.hpp"
#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "support/checks.hpp"
#include "support/properties.hpp"
#include "model/to_runtime.hpp"

using namespace eomgen;
using namespace eomgen::testing;
using description::parse_yaml;

namespace {

const char* planar_2r_yaml = R"(
name: planar_2r
parameters: {m1: 1.3, m2: 0.7, L1: 0.9, L2: 0.6, g: 9.81}
gravity: [0, -g, 0]
kinematics: frames
joints:
  - {name: joint1, type: revolute, coordinate: theta1, axis: [0, 0, 1], link: {mass: m1, com: [L1, 0, 0]}}
  - {name: joint2, type: revolute, coordinate: theta2, origin: {xyz: [L1, 0, 0]}, axis: [0, 0, 1],
     link: {mass: m2, com: [L2, 0, 0]}}
tip: {xyz: [L2, 0, 0]}
)";

}  // namespace

TEST_CASE("the notes' 2R arm in YAML gives the runtime's hand-built model, with symbols kept") {
  const model::Model m = parse_yaml(planar_2r_yaml, "planar_2r.yaml");
  CHECK(m.name == "planar_2r");
  REQUIRE(m.dof() == 2);
  CHECK(m.joints[0].q.get_name() == "theta1");
  CHECK(m.joints[1].qd.get_name() == "thetad2");
  CHECK(m.parameters.size() == 5);
  // Symbolic: link 2's mass is the symbol m2 and its centre of mass is (L2, 0, 0).
  CHECK((m.joints[1].link.mass - m.parameter("m2")->symbol).is_zero());
  CHECK((m.joints[1].link.com(0, 0) - m.parameter("L2")->symbol).is_zero());
  check_same_dynamics(model::to_runtime(m), planar_2r(1.3, 0.7, 0.9, 0.6, 9.81));
  // Other parameter values, without reparsing.
  GiNaC::exmap values = m.defaults();
  values[m.parameter("m2")->symbol] = 2.5;
  check_same_dynamics(model::to_runtime(m, values), planar_2r(1.3, 2.5, 0.9, 0.6, 9.81));
}

TEST_CASE("the same arm in poe, dh (standard and modified) and frames form gives the same dynamics") {
  // A spatial 3R arm: base yaw about z, then two pitch joints about y; links 0.4 and 0.3 long.
  const char* frames = R"(
name: arm3
kinematics: frames
joints:
  - {name: j1, type: revolute, origin: {xyz: [0, 0, 0.5]}, axis: [0, 0, 1],
     link: {mass: 2, com: [0, 0, 0.1], inertia: {cylinder: {radius: 0.05, length: 0.2, axis: z}}}}
  - {name: j2, type: revolute, origin: {xyz: [0, 0, 0.2]}, axis: [0, 1, 0],
     link: {mass: 1.5, com: [0.2, 0, 0], inertia: {box: {size: [0.4, 0.05, 0.05]}}}}
  - {name: j3, type: revolute, origin: {xyz: [0.4, 0, 0]}, axis: [0, 1, 0],
     link: {mass: 1, com: [0.15, 0, 0], inertia: {rod: {length: 0.3, axis: x}}}}
tip: {xyz: [0.3, 0, 0]}
)";
  // poe: link frames {i} at the joints, home poses in {0}, screws in {0}.
  const char* poe = R"(
name: arm3
kinematics: poe
joints:
  - {name: j1, type: revolute, axis: [0, 0, 1], point: [0, 0, 0], home: {xyz: [0, 0, 0.5]},
     link: {mass: 2, com: [0, 0, 0.1], inertia: {cylinder: {radius: 0.05, length: 0.2, axis: z}}}}
  - {name: j2, type: revolute, screw: [0, 1, 0, -0.7, 0, 0], home: {xyz: [0, 0, 0.7]},
     link: {mass: 1.5, com: [0.2, 0, 0], inertia: {box: {size: [0.4, 0.05, 0.05]}}}}
  - {name: j3, type: revolute, axis: [0, 1, 0], point: [0.4, 0, 0.7], home: {matrix: [[1, 0, 0, 0.4], [0, 1, 0, 0], [0, 0, 1, 0.7], [0, 0, 0, 1]]},
     link: {mass: 1, com: [0.15, 0, 0], inertia: {rod: {length: 0.3, axis: x}}}}
tip: {xyz: [0.7, 0, 0.7]}
)";
  // Modified DH (Craig): {i} on joint axis i. {1} at (0, 0, 0.7) where axes 1 and 2 meet;
  // alpha_1 = -pi/2 turns z onto y, so in {2} and {3}: x = x_0, y = -z_0, z = y_0.
  const char* modified = R"(
name: arm3
kinematics: dh
convention: modified
joints:
  - {name: j1, type: revolute, d: 0.7,
     link: {mass: 2, com: [0, 0, -0.1], inertia: {cylinder: {radius: 0.05, length: 0.2, axis: z}}}}
  - {name: j2, type: revolute, alpha: -pi/2,
     link: {mass: 1.5, com: [0.2, 0, 0], inertia: {box: {size: [0.4, 0.05, 0.05]}}}}
  - {name: j3, type: revolute, a: 0.4,
     link: {mass: 1, com: [0.15, 0, 0], inertia: {rod: {length: 0.3, axis: x}}}}
tip: {xyz: [0.3, 0, 0], rpy: [pi/2, 0, 0]}
)";
  // Standard DH: {i} at the far end of link i with z_i along joint axis i+1; the same twist.
  const char* standard = R"(
name: arm3
kinematics: dh
convention: standard
joints:
  - {name: j1, type: revolute, d: 0.7, alpha: -pi/2,
     link: {mass: 2, com: [0, 0.1, 0], inertia: {cylinder: {radius: 0.05, length: 0.2, axis: y}}}}
  - {name: j2, type: revolute, a: 0.4,
     link: {mass: 1.5, com: [-0.2, 0, 0], inertia: {box: {size: [0.4, 0.05, 0.05]}}}}
  - {name: j3, type: revolute, a: 0.3,
     link: {mass: 1, com: [-0.15, 0, 0], inertia: {rod: {length: 0.3, axis: x}}}}
tip: {rpy: [pi/2, 0, 0]}
)";
  const auto base = model::to_runtime(parse_yaml(frames, "frames.yaml"));
  check_same_dynamics(model::to_runtime(parse_yaml(poe, "poe.yaml")), base);
  check_same_dynamics(model::to_runtime(parse_yaml(modified, "modified.yaml")), base);
  check_same_dynamics(model::to_runtime(parse_yaml(standard, "standard.yaml")), base);
}
