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
#include "ir/schedule.hpp"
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
  /// Only these functions of the header's table (--functions; ir::parse_functions); none: all.
  std::optional<std::set<std::string>> functions = {};
};

struct RoutineStats {
  std::string name;
  ir::OpCount ops;
};

struct Header {
  std::string name;  // NAME of NAME.hpp
  std::string text;
  std::vector<RoutineStats> stats;  // in the header's order
  std::optional<symbolic::Singularity> singular;
  /// What the user should know (a singular M), one line each, for the command line to print.
  std::vector<std::string> warnings;
};

/// A parameter's comment in every emitted file: its unit and description ("kg: point mass at the
/// end of link 1"), empty if it has neither.
model::Text parameter_comment(const model::Parameter& p);

/// The banner's "regenerate with" command: every option that changes the output (`arguments`),
/// each quoted for the shell where it must be, -o left as DIR.
std::string regenerate_command(const HeaderOptions& options, const std::string& name);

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
