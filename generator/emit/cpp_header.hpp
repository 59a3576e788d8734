// `eomgen generate`: the C++ header of a robot, from its structured form through the IR
// (ir/routine.hpp), templates/header.hpp and the support code of templates/header_support.hpp.
// The header depends only on Eigen and the standard library; its routines are straight-line code
// without allocation or exceptions, templated on the scalar.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ir/routine.hpp"
#include "model/model.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/structured.hpp"

namespace eomgen::emit {

struct HeaderOptions {
  std::string name;         // the namespace and file name; empty: the model's name
  std::string source;       // the description's path as the banner shows it
  std::string source_text;  // its bytes, for the banner's sha256
  /// The command-line options besides --name that change the header ({"--tip", "tool0"}), so
  /// the banner's "regenerate with" command gives the same header.
  std::vector<std::string> arguments;
  /// Also the regressor, the base parameters and their names (--regressor).
  bool regressor = false;
  /// Called at each stage with its name and counts ("routine mass_matrix (1203 nodes)").
  std::function<void(const std::string&)> progress;
  /// Only these functions of the header's table (--functions; parse_functions); none: all.
  std::optional<std::set<std::string>> functions = {};
};

/// Where M(q) is singular at the parameters' defaults: a massless distal link, a massless subtree,
/// a joint that moves no inertia about its axis. forward_dynamics is undefined there.
struct Singularity {
  std::vector<int> joints;       // 0-based: the joints whose pivot in M's LDL^T vanishes
  bool every_parameter = false;  // singular for any Params too (structural), not only at the defaults
  model::Text text;              // "joint joint2 (link2 has no mass)": names the description's
};

struct RoutineStats {
  std::string name;
  ir::OpCount ops;
};

struct Header {
  std::string name;  // NAME of NAME.hpp
  std::string text;
  std::vector<RoutineStats> stats;  // in the header's order
  std::optional<Singularity> singular;
  /// What the user should know (a singular M), one line each, for the command line to print.
  std::vector<std::string> warnings;
};

/// A parameter's comment in every emitted file: its unit and description ("kg: point mass at the
/// end of link 1"), empty if it has neither.
model::Text parameter_comment(const model::Parameter& p);

/// Why the header does not define `function` (forward_dynamics and its derivatives where M is
/// singular for any Params, coriolis_matrix on a floating base), as every emitter says it.
model::Text undefined_reason(const std::string& function, const std::optional<Singularity>& singular);

/// The banner's "regenerate with" command: every option that changes the output (`arguments`),
/// each quoted for the shell where it must be, -o left as DIR.
std::string regenerate_command(const HeaderOptions& options, const std::string& name);

/// The names of `eomgen generate --functions mass_matrix,inverse_dynamics`: each one of the
/// header's table (ir::header_signatures); UsageError (--functions) for an empty list or an
/// unknown name, with the names there are.
std::set<std::string> parse_functions(const std::string& text);

/// One function of the header, in the header's order: its routines (one per tip frame for a
/// function templated on the frame), or none and the reason the model does not define it.
struct HeaderFunction {
  const ir::Signature* signature;
  std::vector<const ir::Routine*> routines;
  model::Text reason;  // where `routines` is empty (it may name joints and links)
};

/// The functions of the table that `routines` define and, in their places, those the model does
/// not define (a signature's defined_if false: coriolis_matrix on a floating base, forward
/// dynamics where M is singular for any Params) with undefined_reason(); only those of
/// `selection` where it is given.
std::vector<HeaderFunction> header_functions(const std::vector<ir::Routine>& routines, const std::optional<Singularity>& singular,
                                             const std::optional<std::set<std::string>>& selection);

/// Checked numerically: M(q) at a few seeded random q, a pivot below 1e-12 of M's largest
/// diagonal entry at every one of them.
std::optional<Singularity> find_singularity(const model::Model& model, const symbolic::StructuredEquations& eq);

/// The routines of the header, in the header's order: mass_matrix, coriolis_vector,
/// coriolis_matrix, gravity_vector, inverse_dynamics, forward_dynamics, kinetic_energy,
/// potential_energy, friction_torque (zero when the model has no friction), tip_wrench_torque.
/// forward_dynamics's input torques are the symbols `tau_in` it makes. forward_dynamics is left
/// out when `forward_dynamics` is false or a pivot of M's LDL^T is zero for every parameter value.
/// `tangent_rows`: a fixed base's derivatives as rows of lanes (ir::Rows), for the C++ header;
/// otherwise every entry is an expression. `selection`: only these functions are derived.
std::vector<ir::Routine> header_routines(const model::Model& model, symbolic::StructuredEquations& eq,
                                        std::vector<GiNaC::symbol>& tau_in,
                                        const std::function<void(const std::string&)>& progress = {},
                                        bool forward_dynamics = true, bool tangent_rows = false,
                                        const std::optional<std::set<std::string>>& selection = std::nullopt);

/// `--regressor`'s part of every output (the C++ header's and the languages'): the regressor Y
/// and the base regressor Y_b as routines on the regressor's own DAG, with the signatures of
/// ir::regressor_signatures() (no Params: an emitter spells the model's parameters in them as
/// their defaults, the geometry at which K holds), and what standard_parameters and
/// base_parameters compute. Every number is checked finite here, named by function and entry.
struct RegressorRoutines {
  symbolic::Regressor regressor;      // Y's DAG and its q, qd, qdd; the standard parameters: names, values over the Params
  symbolic::BaseParameters base;      // the base parameters' names
  std::vector<ir::Routine> routines;  // regressor (output Y, nv x P) and base_regressor (output Y, nv x B)
  std::vector<GiNaC::symbol> pi;      // P symbols: base_parameters' input, entry by entry
  std::vector<GiNaC::ex> beta;        // B: beta = K pi over `pi`, K at the description's defaults
};
RegressorRoutines regressor_routines(const model::Model& model);

Header generate_header(const model::Model& model, const HeaderOptions& options);

/// The text of `eomgen generate --stats`: one line per routine.
std::string stats_text(const Header& header);

}  // namespace eomgen::emit
