// The checks of a header's contact functions (templates/cpp/header_contact.hpp):
// contact_forward_dynamics and impulse_dynamics at several lists of frames, and each tip's
// operational-space inertia and its inverse, against the runtime's own algorithms
// (eomgen/contact.hpp) and against the equations they solve (tests/generated/header_test.cpp.in,
// CONTACT). Compiled once (support/contact_check.cpp).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "support/header_check.hpp"

namespace eomgen::testing {

/// A header's contact functions at double, over dynamic sizes, at its default Params.
struct ContactFunctions {
  /// The functions at one list of frames (a frame possibly twice, or none).
  struct Frames {
    std::vector<int> frames;
    /// contact_forward_dynamics<frames...>(q, qd, tau, baumgarte): {qdd, lambda}.
    std::function<std::pair<Vec, Vec>(const Vec& q, const Vec& qd, const Vec& tau, double baumgarte)> forward;
    /// impulse_dynamics<frames...>(q, qd_minus, restitution): {qd_plus, impulse}.
    std::function<std::pair<Vec, Vec>(const Vec& q, const Vec& qd_minus, double restitution)> impulse;
  };
  std::vector<Frames> lists;
  /// Per tip frame (frame_names' order): operational_space_inertia_inverse and _inertia.
  std::vector<std::function<Mat(const Vec& q)>> inertia_inverse, inertia;
  /// The header's contact_jacobian and its bias per tip frame, for the constraint's residual.
  std::vector<std::function<Mat(const Vec& q)>> jacobian;
  std::vector<std::function<Vec(const Vec& q, const Vec& qd)>> jacobian_dot_times_qd;
  std::function<Mat(const Vec& q)> mass_matrix;
  std::function<Vec(const Vec& q, const Vec& qd)> nonlinear_effects;
};

/// On proof_states seeded random states (1,000; 100 under the sanitizers), at every list of
/// frames and with Baumgarte's term off and on, relative errors:
/// - qdd and lambda against the runtime's contact_forward_dynamics, qd_plus and impulse against its
///   impulse_dynamics (restitution 0 and 0.5), below 1e-8 (a leg near a singularity makes K's
///   condition number 1e6 or more); a frame listed twice compared by its listings' sum;
/// - the equations themselves with the header's own M, h, J and Jdot qd: M qdd + h - tau - J^T
///   lambda, J qdd + Jdot qd + 2 alpha J qd (relative to |J| |qdd| + |Jdot qd|), M (qd_plus -
///   qd_minus) - J^T impulse and J qd_plus + e J qd_minus, below 1e-8;
/// - per tip, Lambda^-1 and Lambda against the runtime's, below 1e-10 and 1e-8, and Lambda Lambda^-1
///   = I where Lambda^-1's condition number is below 1e6.
void check_contact_functions(const HeaderFacts& facts, const ContactFunctions& header);

}  // namespace eomgen::testing
