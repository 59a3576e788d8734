// The dynamic regressor and the base parameters, for identification.
//
// tau (inverse dynamics with friction, as the header's inverse_dynamics) is linear in the standard
// parameters pi: tau = Y(q, qd, qdd) pi. Per body, in Pinocchio's order,
//   pi_i = (m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz),
// mass, first moments and the inertia about the origin of the body's frame, in that frame: the
// floating base's body first (in {b}), then each joint's link in joint order (in {j_i}, the frame
// in which the description states the link: the joint frame, DH frame {i}, poe's {i}). Then, per
// joint and only where the description gives them, armature, viscous and Coulomb friction.
//
// Y is derived on its own DAG from the Newton-Euler schedule: the wrench of body j is
// A_j(V_j, Vd_j) pi_j (A_j 6 x 10, linear in pi_j), and column block j of row i is
// (X_{j,i} S_i)^T A_j for i on the path to j: joint i's axis carried into {j_j} once per pair.
//
// The base parameters beta = K pi are the fewest combinations of pi that determine tau: the
// columns of Y are taken in order and kept where independent of the ones kept before (Gautier's
// method, on exact rational values of Y at random states whose sines and cosines are rational),
// the others written as combinations of those; then tau = Y_b beta with Y_b = the kept columns.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model/model.hpp"
#include "symbolic/dag.hpp"
#include "symbolic/newton_euler.hpp"

namespace eomgen::symbolic {

struct StandardParameter {
  /// offset: a constant torque of the joint's coordinate (a sensor's bias), which only
  /// identification fits (identify --friction ...,offset); no description or header has it.
  enum class Kind { mass, first_moment_x, first_moment_y, first_moment_z, Ixx, Ixy, Iyy, Ixz, Iyz, Izz, armature, viscous, coulomb, offset };
  Kind kind = Kind::mass;
  int body = 0;             // -1 the floating base, else the joint whose link (or whose friction) it is
  model::Text name;         // "link2.m", "link2.mcx", "link2.Ixx", "joint3.viscous" (link and joint names)
  GiNaC::symbol symbol;     // for printing base parameters: m_2, mc_{x,2}, I_{xx,2}, ...
  GiNaC::ex value;          // its value over the model's parameters (evaluate at model.defaults())
};

struct RegressorOptions {
  /// Viscous, and Coulomb, columns for every joint, not only where the description gives friction.
  bool viscous = false, coulomb = false;
  /// An armature column for every joint.
  bool armature = false;
};

struct Regressor {
  Dag dag;                                 // owns Y's nodes
  std::vector<GiNaC::symbol> q, qd, qdd;   // as StructuredEquations: nq, nv, nv (the model's joint symbols)
  std::vector<StandardParameter> parameters;  // P
  GiNaC::matrix Y;                         // nv x P: tau + friction = Y pi
  std::vector<detail::Frame> frames;       // the joint frames on `dag`, for dynamics_of_parameters
  detail::BaseMotion base;
};

/// tau = Y pi by Newton-Euler on the regressor's DAG (the structured form's schedule, O(n), where
/// Y pi sums a product per pair of joints), for pi given entry by entry as any expressions: each
/// body's ten from pi, each joint's armature, viscous and Coulomb friction where Y has their
/// columns. With the base parameters beta at Y_b's columns and zero at the others, it is
/// Y_b beta: the dynamics over the base parameters (Khalil and Kleinfinger's form).
GiNaC::matrix dynamics_of_parameters(Regressor& regressor, const model::Model& model, const std::vector<GiNaC::ex>& pi);

/// The torque offset of coordinate `coordinate` (0-based), which joint `joint` drives: named
/// "<joint>.offset", its symbol off<coordinate + 1>, zero in the description.
StandardParameter offset_parameter(const model::Model& model, int joint, int coordinate);

/// Y of `model` on a new DAG. Throws a ModelError as derive_structured does.
Regressor derive_regressor(const model::Model& model, const RegressorOptions& options = {});

struct BaseParameters {
  /// The columns of Y kept, ascending: Y_b = Y(:, independent), beta_k has pi(independent[k]) with
  /// coefficient 1.
  std::vector<int> independent;
  std::vector<model::Text> names;  // "link1.Izz" where beta_k is that parameter alone, "link1.IzzR" where regrouped
  /// B x P, beta = K pi: numbers (exact where the description's are), or expressions over the
  /// description's parameters where it has them (see geometry_symbols).
  GiNaC::matrix K;
  /// K at the description's defaults: numbers, exact where the description's are (the header's).
  GiNaC::matrix K_numbers;
  /// The standard parameters in no base parameter (their columns of Y are zero).
  std::vector<int> unidentifiable;
  /// True if every value of Y was an exact rational; else high-precision floats with a tolerance.
  bool exact = true;
  /// True if K holds the description's parameters (a symbolic description's lengths) as symbols,
  /// checked at other values of them too; else K's numbers are at the defaults.
  bool geometry_symbols = false;
};

/// The base parameters of `regressor`, checked: Y pi = Y_b K pi for symbolic pi, exactly at fresh
/// random states (rational ones when `exact`). Throws a ModelError if the check fails.
BaseParameters base_parameters(const Regressor& regressor, const model::Model& model);

/// K_numbers as doubles (B x P).
Eigen::MatrixXd numeric_K(const BaseParameters& base, const model::Model& model);

}  // namespace eomgen::symbolic
