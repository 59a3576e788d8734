#include "support/mujoco_check.hpp"

#include <doctest/doctest.h>

#include "description/load.hpp"
#include "description/mjcf_oracle.hpp"

namespace eomgen::testing {

void check_header_against_mujoco(const HeaderFacts& facts, const HeaderFunctions& header) {
  const model::Model model = description::load(facts.robot);
  description::DynamicsFunctions functions;
  functions.mass_matrix = header.mass_matrix;
  functions.bias = [&](const Vec& q, const Vec& v) -> Vec { return header.coriolis_vector(q, v) + header.gravity_vector(q); };
  // The header's inverse dynamics has the joints' friction, MuJoCo's (passive forces and
  // frictionloss off) has none.
  functions.inverse_dynamics = [&](const Vec& q, const Vec& v, const Vec& vd) -> Vec {
    return header.inverse_dynamics(q, v, vd) - header.friction_torque(v);
  };
  const description::MujocoComparison result = description::compare_with_mujoco(model, functions, 1000);
  REQUIRE_MESSAGE(result.compared, result.why_not);
  CHECK(result.M <= 1e-9);
  CHECK(result.bias <= 1e-9);
  CHECK(result.inverse <= 1e-9);
}

}  // namespace eomgen::testing
