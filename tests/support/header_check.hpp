// The checks every generated header goes through (tests/generated/header_test.cpp.in): its
// functions against the runtime (RNEA, CRBA, ABA, ...) on the model loaded from the same
// description, its autodiff instantiation against central differences, and its regressor.
// The checks are compiled once (support/header_check.cpp); a header's test passes its functions
// in as callbacks over dynamic sizes, each a thin conversion to and from the header's fixed-size
// types, so that each header's test compiles the header and little else.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace eomgen::testing {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

/// What a generated header says of itself, and the description it was generated from.
struct HeaderFacts {
  std::string robot;                  // the description's path
  bool floating_base_option = false;  // loaded with --floating-base (a URDF)
  int nq = 0, nv = 0;                 // the sizes of q and of qd (nv = nq but with a floating base)
  bool floating_base = false, has_friction = false, has_forward_dynamics = false, mass_matrix_singular = false;
};

/// A header's functions at double, over dynamic sizes, at its default Params. An empty member is
/// a function the header does not define (coriolis_matrix on a floating base, forward_dynamics
/// where M is singular for any Params); the checks require each to be there when it must.
struct HeaderFunctions {
  std::function<Mat(const Vec& q)> mass_matrix;
  std::function<Vec(const Vec& q, const Vec& qd)> coriolis_vector;
  std::function<Mat(const Vec& q, const Vec& qd)> coriolis_matrix;
  std::function<Vec(const Vec& q)> gravity_vector;
  std::function<Vec(const Vec& q, const Vec& qd, const Vec& qdd)> inverse_dynamics;
  std::function<Vec(const Vec& q, const Vec& qd, const Vec& tau)> forward_dynamics;
  std::function<double(const Vec& q, const Vec& qd)> kinetic_energy;
  std::function<double(const Vec& q)> potential_energy;
  std::function<Vec(const Vec& qd)> friction_torque;
  std::function<Vec(const Vec& q)> center_of_mass;
  /// J_b^T F_tip, one function per tip frame (frame_names' order).
  std::vector<std::function<Vec(const Vec& q, const Vec& F_tip)>> tip_wrench_torque;
};

/// Compares the header's functions with the runtime on proof_states seeded random states (1,000;
/// 100 under the sanitizers: support/proof_states.hpp), the model loaded from facts.robot (with
/// --floating-base when facts.floating_base_option).
/// Where M is singular, forward dynamics is not defined: a header without forward_dynamics
/// (has_forward_dynamics false) must have M singular at every state, and qdd is compared only
/// where M is regular -- at every state when the header says nothing about a singular M.
void check_header_against_runtime(const HeaderFacts& facts, const HeaderFunctions& header);

/// d tau/d q (nv x nq) by the header's inverse_dynamics instantiated with an autodiff scalar (q's
/// derivatives seeded with the identity, qd's and qdd's with zero), at (q, qd, qdd).
using InverseDynamicsJacobian = std::function<Mat(const Vec& q, const Vec& qd, const Vec& qdd)>;

/// The autodiff Jacobian against central differences of the double inverse_dynamics on 5 seeded
/// random states (a floating base's quaternion is differentiated as four free numbers).
void check_header_autodiff(const HeaderFacts& facts, const InverseDynamicsJacobian& dtau_dq,
                           const std::function<Vec(const Vec& q, const Vec& qd, const Vec& qdd)>& inverse_dynamics);

/// A header made with --regressor: its parameters and regressor functions over dynamic sizes.
struct RegressorFunctions {
  const char* const* parameter_names = nullptr;
  int num_parameters = 0, num_base_parameters = 0;
  Vec standard_parameters;                           // standard_parameters(), the description's pi
  std::function<Vec(const Vec& pi)> base_parameters;  // beta = base_parameters(pi)
  std::function<Mat(const Vec& q, const Vec& qd, const Vec& qdd)> regressor, base_regressor;
};

/// regressor(q, qd, qdd) pi and base_regressor(q, qd, qdd) base_parameters(pi) against the
/// runtime's Newton-Euler torque plus friction on proof_states seeded random states (1,000; 100
/// under the sanitizers: support/proof_states.hpp), for the description's pi (against the model
/// as loaded) and for a random, non-physical pi (against the runtime model given that pi,
/// support/regressor_check.hpp).
void check_regressor_against_runtime(const HeaderFacts& facts, const RegressorFunctions& header);

}  // namespace eomgen::testing
