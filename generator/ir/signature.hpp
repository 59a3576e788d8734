// What each routine of the generated header takes and returns, typed, in one table: the
// declarations in every language (emit/), the docs' table of functions and the tests'
// instantiation of every function (emit/signature_text.hpp) are all written from it, and
// ir::choose checks each routine's outputs against its results, so that a new function is one
// entry here and its derivation (symbolic/schedules.cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace eomgen::ir {

/// What a function takes, besides the Params. Each has one name in every language ("q") and a
/// size (Size).
enum class Input { q, qd, qdd, tau, F_tip, beta };
/// The sizes of inputs and results: the configuration's nq entries, the velocities' nv, a twist's
/// or wrench's 6, a pose's 4, a point's 3, a scalar's 1, and the regressor's standard and base parameters.
enum class Size { nq, nv, six, four, three, one, parameters, base_parameters };
/// "q", "qd", "qdd", "tau", "F_tip" or "beta": the argument's name in every emitted file.
const char* name(Input in);
/// nq for q, 6 for F_tip, the base parameters' count for beta, nv for the others.
Size size(Input in);
/// The number of a size, or 0 where it is the robot's (nq, nv, parameters, base_parameters).
unsigned fixed_size(Size s);

/// One result of a function: its name in every language (a struct's member) and its shape.
struct Result {
  std::string name;  // "M", "tau", "dqdd_dq"
  Size rows, cols;   // M: nv x nv; tau: nv x 1; T: 4 x 4; K: 1 x 1
};

/// Where a function is defined: always; on a fixed base only (coriolis_matrix: a floating base's
/// velocities are quasi-velocities, which Christoffel symbols do not take); where M is regular for
/// some Params (forward dynamics and its derivatives).
enum class Defined { always, fixed_base, regular_mass_matrix };
/// The header's constant expression that holds where `d` says the function is defined
/// ("!floating_base", "has_forward_dynamics"); "" for always.
const char* header_condition(Defined d);

struct Signature {
  std::string name;
  std::string doc;                  // one line, in the header above the function
  std::string details;              // more for the docs' table, after the doc line; may be empty
  std::vector<Input> inputs;        // in order
  /// What it returns: one result, or several as the members of the struct `result_struct`.
  std::vector<Result> results;
  bool params = true;               // takes the Params last
  bool per_frame = false;           // one function for all tip frames, the frame a template argument
  /// Where the function is defined; elsewhere a call fails to compile and says why.
  Defined defined_if = Defined::always;
  /// With several results: the struct's name ("DynamicsTerms") and one line of documentation.
  std::string result_struct = {}, result_struct_doc = {};
  bool scalar() const { return results.size() == 1 && results[0].rows == Size::one && results[0].cols == Size::one; }
};

/// The header's functions, in the header's order.
const std::vector<Signature>& header_signatures();
/// The functions `--regressor` adds to every output, after the table's: regressor and
/// base_regressor. They take no Params: the description's geometry is in them as numbers, at which
/// the base parameters group the standard ones (symbolic/regressor.hpp).
const std::vector<Signature>& regressor_signatures();
/// --regressor's inverse dynamics over the base parameters, which the C++ header adds to the
/// regressor's functions (C++ only): inverse_dynamics_base(q, qd, qdd, beta).
const Signature& inverse_dynamics_base_signature();
/// The C++ header's functions besides the table's, each with its call as the docs show it and one
/// line of documentation; the C, Python and MATLAB files do not have them. The contact functions
/// (those with `uses`) are numeric algorithms over the table's functions `uses` (templates/cpp/
/// header_contact.hpp: the contact dynamics and the operational-space inertia, templated on a list
/// of tip frames), which a header then has too; total_mass is the model's masses summed.
struct Composite {
  std::string name, call, doc;
  std::vector<std::string> uses = {};
  bool contact() const { return !uses.empty(); }
};
const std::vector<Composite>& composite_functions();
/// The table's functions the contact functions call: a header has the contact functions where it
/// has these.
const std::vector<std::string>& composite_uses();
/// The signature of the header's function `name`; throws std::logic_error if there is none.
const Signature& signature(const std::string& name);
/// The signatures that return a struct (result_struct), in the header's order.
std::vector<const Signature*> result_structs();

}  // namespace eomgen::ir
