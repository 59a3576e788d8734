// The checks of what a controller and an optimizer call besides the dynamics: the derivatives,
// {M, h}, the tips' kinematics and the joints' limits, each against an independent computation
// with the runtime (tests/generated/header_test.cpp.in). Compiled once (support/controller_check.cpp).
#pragma once

#include <functional>
#include <tuple>
#include <utility>
#include <vector>

#include "support/header_check.hpp"

namespace eomgen::testing {

/// A header's functions for a controller at double, over dynamic sizes, at its default Params.
struct ControllerFunctions {
  std::function<Vec(const Vec& q, const Vec& qd)> nonlinear_effects;
  std::function<std::pair<Mat, Vec>(const Vec& q, const Vec& qd)> dynamics_terms;
  std::function<std::pair<Mat, Mat>(const Vec& q, const Vec& qd, const Vec& qdd)> inverse_dynamics_derivatives;
  /// Empty where M is singular for any Params.
  std::function<std::tuple<Mat, Mat, Mat>(const Vec& q, const Vec& qd, const Vec& tau)> forward_dynamics_derivatives;
  /// Per tip frame (frame_names' order).
  struct Tip {
    std::function<Mat(const Vec& q)> pose, body_jacobian, space_jacobian;
    std::function<Vec(const Vec& q, const Vec& qd)> body_jacobian_dot_times_qd;
    std::function<Vec(const Vec& q, const Vec& F_tip)> wrench_torque;
  };
  std::vector<Tip> tips;
  /// lower, upper, velocity and effort limits, num_joints each.
  std::vector<double> limits[4];
  /// inverse_dynamics instantiated with float (the inputs rounded to float, the result widened).
  std::function<Vec(const Vec& q, const Vec& qd, const Vec& qdd)> inverse_dynamics_float;
};

/// On proof_states seeded random states (1,000; 100 under the sanitizers), relative errors:
/// - the derivatives against central differences of the runtime's rnea (plus the description's
///   friction; a floating base moved in its tangent space by the runtime's integrate), below 1e-6:
///   d tau/d q, d tau/d qd, and d qdd/d x = -M^-1 d tau/d x at qdd = aba(q, qd, tau) with the
///   runtime's M; d qdd/d tau against M^-1 (1e-10) and aba's central differences in tau (1e-6);
/// - nonlinear_effects against rnea at qdd = 0 plus friction, and dynamics_terms against the
///   header's mass_matrix and nonlinear_effects, below 1e-10 and 1e-12;
/// - per tip, tip_pose, body_jacobian and space_jacobian against the runtime's, J_b^T F against
///   tip_wrench_torque, J_s against Ad_T J_b, below 1e-10; J_b qd against the body twist of
///   central differences of tip_pose along qd, and Jdot_b qd against central differences of
///   J_b along qd, below 1e-6;
/// - the limits equal the description's (infinite where it gives none);
/// - inverse_dynamics in float against double, below 1e-3 (float's rounding, not a wrong constant).
void check_controller_functions(const HeaderFacts& facts, const HeaderFunctions& header, const ControllerFunctions& controller);

}  // namespace eomgen::testing
