// What each routine of the generated header takes and returns, in one table: the C++ header
// (emit/cpp_header.cpp), the C, Python and MATLAB files (emit/languages.cpp), the docs' table of
// functions and the tests' instantiation of every function (emit/signature_text.hpp) are all
// written from it, so that a new function is one entry here (and its routine).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace eomgen::ir {

/// A struct that functions return: one member per output of the routine, in its order.
struct ResultStruct {
  std::string name;  // DynamicsTerms (templated on S: DynamicsTerms<S>)
  std::string doc;   // one line
  std::vector<std::pair<std::string, std::string>> members;  // (C++ type, name): ("Matrix<S>", "M")
};

/// What a function takes, besides the Params. Each has one name in every language ("q") and a
/// size: nq, nv or 6 (Size).
enum class Input { q, qd, qdd, tau, F_tip };
enum class Size { nq, nv, six };
/// "q", "qd", "qdd", "tau" or "F_tip": the argument's name in every emitted file.
const char* name(Input in);
/// nq for q, 6 for F_tip, nv for the others.
Size size(Input in);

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
  std::string result;               // the C++ return type: "S" a scalar, "Vector<S>", "DynamicsTerms<S>"
  std::vector<Input> inputs;        // in order
  bool params = true;               // takes the Params last
  bool per_frame = false;           // one function for all tip frames, the frame a template argument
  /// Where the function is defined; elsewhere a call fails to compile and says why.
  Defined defined_if = Defined::always;
};

/// The header's functions, in the header's order.
const std::vector<Signature>& header_signatures();
/// The functions `--regressor` adds to every output, after the table's: regressor and
/// base_regressor. They take no Params: the description's geometry is in them as numbers, at which
/// the base parameters group the standard ones (symbolic/regressor.hpp).
const std::vector<Signature>& regressor_signatures();
/// The signature of the header's function `name`; throws std::logic_error if there is none.
const Signature& signature(const std::string& name);
/// The structs the header's functions return, in the header's order.
const std::vector<ResultStruct>& result_structs();
/// The struct a signature returns, or nullptr for a matrix, vector or scalar.
const ResultStruct* result_struct(const Signature& s);

}  // namespace eomgen::ir
