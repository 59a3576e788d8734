// Synthetic serial chains of any length, for tests and for the generation benchmarks: a
// description in eomgen's YAML (frames form), deterministic for a given length.
#pragma once

#include <string>

namespace eomgen::description {

/// An n-joint chain: revolute axes cycling z, y, x in their joint frames (every fifth joint
/// prismatic along z when `with_prismatic`), joint origins offset along z and x and slightly
/// rotated, each link a solid cylinder with its centre of mass off the joint axis. The numbers are
/// made up; the chain exercises general geometry (no two consecutive frames aligned).
std::string synthetic_chain_yaml(int n, bool with_prismatic = false);

/// An n-joint chain as a CAD export writes one: every joint axis a random unit vector, every
/// joint origin a random offset and rotation (rpy), every link's centre of mass off its axes
/// and its inertia a random rotation of a random diagonal (all six entries non-zero). The
/// numbers come from a fixed pseudo-random sequence (`seed`): the same chain on every run.
std::string synthetic_generic_chain_yaml(int n, unsigned seed = 1);

}  // namespace eomgen::description
