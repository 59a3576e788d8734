// A generated header from an MJCF robot against MuJoCo's own dynamics of the same file
// (description/mjcf_oracle.hpp): M, c + g and tau less the friction torque on 1,000 seeded
// random states, relative error at most 1e-9, with constraints and passive forces off in MuJoCo.
#pragma once

#include "support/header_check.hpp"

namespace eomgen::testing {

void check_header_against_mujoco(const HeaderFacts& facts, const HeaderFunctions& header);

}  // namespace eomgen::testing
