// The checks of a header's momentum and contact functions: the centre of mass's Jacobian, the
// centroidal momentum matrix and its bias, and each tip's contact Jacobian and its bias, against
// the runtime's own algorithms and against central differences (tests/generated/header_test.cpp.in).
// Compiled once (support/momentum_check.cpp).
#pragma once

#include <functional>
#include <vector>

#include "support/header_check.hpp"

namespace eomgen::testing {

/// A header's momentum and contact functions at double, over dynamic sizes, at its default Params.
struct MomentumFunctions {
  std::function<Mat(const Vec& q)> center_of_mass_jacobian, centroidal_momentum_matrix;
  std::function<Vec(const Vec& q, const Vec& qd)> centroidal_momentum_bias;
  std::function<double()> total_mass;
  /// Per tip frame (frame_names' order): the point at its origin.
  struct Contact {
    std::function<Mat(const Vec& q)> jacobian;
    std::function<Vec(const Vec& q, const Vec& qd)> jacobian_dot_times_qd;
  };
  std::vector<Contact> contacts;
};

/// total_mass against the runtime's, to 1e-14 relatively; then on proof_states seeded random
/// states (1,000; 100 under the sanitizers), relative errors:
/// - J_com, A_G, Adot_G qd, and per tip J_c and Jdot_c qd against the runtime's
///   center_of_mass_jacobian, centroidal_momentum_matrix, centroidal_momentum_bias,
///   contact_jacobian and contact_jacobian_dot_times_qd, below 1e-10;
/// - A_G's linear rows against the runtime's total mass times the header's J_com, and J_c against
///   R_{0,tip} times the linear rows of the runtime's body Jacobian, below 1e-12 and 1e-10;
/// - J_com qd against central differences of the runtime's center_of_mass along qd, Adot_G qd
///   and Jdot_c qd against central differences of the header's A_G qd and J_c qd along qd (a
///   floating base moved by the runtime's integrate), below 1e-6.
/// A bias's error is relative to |J| |qd|^2 where that is larger than the bias: its terms may
/// cancel to zero (a Cartesian robot's Adot_G qd).
void check_momentum_functions(const HeaderFacts& facts, const MomentumFunctions& header);

}  // namespace eomgen::testing
