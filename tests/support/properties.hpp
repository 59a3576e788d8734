// Properties every rigid-body model has, checked through the runtime: used on hand-built
// models and on every robot description. Compiled once (properties.cpp) at the build's level,
// not the suites' low one: the checks integrate and decompose at many states, and their
// Eigen code, instantiated in each suite's file, was most of those files' compile time.
#pragma once

#include "eomgen/runtime.hpp"
#include "support/checks.hpp"
#include "support/robots.hpp"

namespace eomgen::testing {

using VecX = VectorX<double>;
using MatX = MatrixX<double>;

/// d/dt (K + P) = qd^T tau along an RK4 simulation, driven and free, to the integrator's order.
void check_power_balance(const Model<double>& model);

/// M symmetric positive definite and equal to the closed form; RNEA equals the closed form; ABA inverts RNEA.
void check_mass_matrix_and_inverse(const Model<double>& model);

/// Two models are the same robot: M, c, g and the tip pose agree on random states.
void check_same_dynamics(const Model<double>& a, const Model<double>& b, double tol = 1e-12, unsigned seed = 5);

}  // namespace eomgen::testing
