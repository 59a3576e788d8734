// How many seeded random states each numeric proof of a header or a regressor runs, set by
// tests/CMakeLists.txt: 1,000 in the build without the sanitizers, whose runs prove the numbers;
// 100 under the sanitizers, which look for memory errors and undefined behaviour along the code's
// paths. A header is straight-line code, the same operations at every state, so the states past
// the first add nothing to what the sanitizers see, and at -O0 under them each costs 50-400 times
// what it costs in the other build.
#pragma once

#ifndef EOMGEN_PROOF_STATES
#error "EOMGEN_PROOF_STATES is set by tests/CMakeLists.txt"
#endif

namespace eomgen::testing {

constexpr int proof_states = EOMGEN_PROOF_STATES;

}  // namespace eomgen::testing
