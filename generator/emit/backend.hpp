// One interface for every output language. A language is a folder of emit/ (cpp/, c/, python/,
// matlab/) whose backend.cpp defines `const Backend& NAME_backend()` and computes the file's
// values, with the file's fixed text in templates/NAME/ (emit/template.hpp); the build lists the
// folders (generator/CMakeLists.txt writes backends.inc), so that no list of the back-ends is
// written by hand (what else a language needs: docs/architecture.md). Every back-end prints the
// same prepared Unit: each function's routine chosen among its schedules (ir/schedule.hpp),
// paired with the signatures' table, and lowered to its statements (ir/program.hpp) as it prints
// it.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "emit/code_printer.hpp"
#include "ir/prepared.hpp"
#include "ir/routine.hpp"
#include "ir/schedule.hpp"
#include "model/model.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/schedules.hpp"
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

/// `--regressor`'s part of every output: the regressor Y and the base regressor Y_b as routines on
/// the regressor's own DAG, with the signatures of ir::regressor_signatures() (no Params: a
/// back-end spells the model's parameters in them as their defaults, the geometry at which K
/// holds), and what standard_parameters and base_parameters compute. Every number is checked
/// finite here, named by function and entry.
struct RegressorRoutines {
  symbolic::Regressor regressor;      // Y's DAG and its q, qd, qdd; the standard parameters: names, values over the Params
  symbolic::BaseParameters base;      // the base parameters' names
  std::vector<ir::Routine> routines;  // regressor (output Y, nv x P) and base_regressor (output Y, nv x B)
  std::vector<GiNaC::symbol> pi;      // P symbols: base_parameters' input, entry by entry
  std::vector<GiNaC::ex> beta;        // B: beta = K pi over `pi`, K at the description's defaults
  /// The C++ header's inverse_dynamics_base (ir::inverse_dynamics_base_signature): Y_b beta by
  /// Newton-Euler (symbolic::dynamics_of_parameters) over `beta_in`, the B entries of its input.
  ir::Routine base_dynamics;
  std::vector<GiNaC::symbol> beta_in;
};
RegressorRoutines regressor_routines(const model::Model& model);

/// What every back-end prints.
struct Unit {
  const model::Model& model;
  const HeaderOptions& options;
  std::string name;  // the namespace, module or class, and the file's stem
  symbolic::StructuredEquations eq;
  std::vector<GiNaC::symbol> tau_in;  // forward dynamics' torques
  std::vector<ir::Routine> routines;
  /// The values of the Params alone that the routines read (ir/prepared.hpp): the C++ header's Prepared.
  ir::ParameterValues values;
  /// The table's functions in its order (ir::header_functions), then --regressor's.
  std::vector<ir::HeaderFunction> functions;
  std::optional<symbolic::Singularity> singular;
  bool has_forward_dynamics = false;
  std::optional<RegressorRoutines> regressor;
};

struct RoutineStats {
  std::string name;
  ir::OpCount ops;       // a call's, with the Params' values prepared
  ir::OpCount prepared;  // what those values cost (a call given the Params computes them)
};

/// A generated file.
struct Generated {
  std::string name;  // NAME
  std::string file;  // NAME.hpp, NAME.h, NAME.py, NAME.m
  std::string text;
  std::vector<RoutineStats> stats;  // in the file's order
  std::optional<symbolic::Singularity> singular;
  /// What the user should know (a singular M), one line each, for the command line to print.
  std::vector<std::string> warnings;
};

class Backend {
 public:
  virtual ~Backend() = default;
  /// --lang's word for it, its folder's name: "cpp".
  virtual std::string name() const = 0;
  /// What it writes, for --lang's help: "NAME.hpp: C++17, Eigen".
  virtual std::string description() const = 0;
  /// The file's name: NAME.hpp.
  virtual std::string file(const std::string& name) const = 0;
  /// Whether its routines keep tangent rows (ir::Rows) for it to print as such.
  virtual bool tangent_rows() const { return false; }
  /// What a call of a function the model does not define does, for the warning: "fails to compile".
  virtual std::string undefined_call() const = 0;
  virtual std::string text(const Unit& unit) const = 0;
};

/// Every back-end, by name.
const std::vector<const Backend*>& backends();
/// The back-end `name`; UsageError (--lang), listing the names, for anything else.
const Backend& backend(const std::string& name);

/// The unit of `model` for `backend`: its structured form, the routines chosen, the functions of
/// the table (options.functions'), the regressor's with options.regressor.
Unit prepare(const model::Model& model, const HeaderOptions& options, const Backend& backend);
/// The file of `model` in `backend`'s language.
Generated generate(const model::Model& model, const HeaderOptions& options, const Backend& backend);

// ---- What the back-ends share -------------------------------------------------------------------

/// eomgen's version as every banner names it.
const char* version_text();

/// A parameter's comment in every emitted file: its unit and description ("kg: point mass at the
/// end of link 1"), empty if it has neither.
model::Text parameter_comment(const model::Parameter& p);

/// The banner's "regenerate with" command: every option that changes the output (`arguments`),
/// each quoted for the shell where it must be, -o left as DIR.
std::string regenerate_command(const HeaderOptions& options, const std::string& name);

/// Tip frame k's name: its own, or n + 1 for a chain's unnamed tip.
model::Text frame_name(const model::Model& model, std::size_t k);

/// How a language indexes: C's and Python's q[0], MATLAB's q(1).
enum class Indexing { zero_based, one_based };

/// The banner's lines (without comment markers): what the file is, from where, how to
/// regenerate it, the conventions, the joints and frames (as the language indexes them), each
/// function's operations. `text` escapes what the description and the command line give for the
/// banner's context (a docstring, a comment).
std::vector<std::string> banner(const Unit& unit, const std::string& language, Indexing indexing,
                                const std::function<std::string(const model::Text&)>& text);

/// The spellings of the inputs and parameters: `index(name, k)` for an input's entry k, the
/// parameter's name after `param_prefix` for a parameter.
using IndexSpelling = std::function<std::string(const char*, std::size_t)>;
std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> spellings(const Unit& unit, const IndexSpelling& index, const std::string& param_prefix);

/// The printer of the regressor's routines: `printer`, with the regressor's q, qd and qdd spelled
/// by `index` and the model's parameters as their defaults (the geometry at which K holds: the
/// regressor takes no parameters), a negative one in parentheses.
CodePrinter regressor_printer(CodePrinter printer, const Unit& unit, const IndexSpelling& index);
/// The printer of base_parameters: the symbols of pi spelled by `index` ("pi", c).
CodePrinter pi_printer(const Unit& unit, const IndexSpelling& index);

/// Whether `f` is one of the regressor's (ir::regressor_signatures), printed by regressor_printer.
bool is_regressor(const ir::HeaderFunction& f);

/// The joints' and the frames' names, and the standard and base parameters' names, as a
/// language's list items, each a string literal by `quote`.
std::pair<std::string, std::string> name_lists(const model::Model& model, const std::function<std::string(const model::Text&)>& quote);
std::pair<std::string, std::string> parameter_name_lists(const RegressorRoutines& r, const std::function<std::string(const model::Text&)>& quote);

/// The size of an input as a language spells it: `nq`, `nv` or 6.
std::string input_size(ir::Input in, const std::string& nq, const std::string& nv);

/// An output's entries to compute: (row, column), its upper triangle when symmetric.
std::vector<std::pair<unsigned, unsigned>> entries_of(const ir::Output& o);

/// A routine's operations per call as every file states them: "276 add, 300 mul, 6 sin/cos pairs",
/// then what the Params' values add where it reads some that cost operations ("; given the
/// Params, also 15 div, 71 mul, 59 add of the Params alone").
std::string operations_text(const ir::Routine& r);
/// The operations of a call that computes the Params' values itself (C, Python, MATLAB, which have
/// no Prepared): the routine's and its values' together.
std::string operations_with_values_text(const ir::Routine& r);

/// The text of `eomgen generate --stats`: one line per routine.
std::string stats_text(const Generated& file);

/// How the array languages (Python, MATLAB) write a routine: the statement's end, a zero array,
/// an output's entry (M[0, 1], M(1, 2), the N states' M(1, 2, :)), the statements that give a
/// scalar result from its expression, and those that set a batch of sines and cosines, each
/// (sine, cosine, angle) as written.
struct ArraySyntax {
  const char* end;
  std::string (*zeros)(const ir::Output&);
  std::string (*entry)(const ir::Output&, unsigned row, unsigned col);
  std::string (*scalar)(const ir::Output&, const std::string& value, const std::string& indent);
  std::string (*sin_cos)(const std::vector<std::array<std::string, 3>>& pairs, const std::string& indent);
};
/// A routine's body in an array language, in the statements' order (ir::lower): each output a
/// zero array first, then the sines and cosines, the assignments and the entries, the symmetric
/// outputs' lower triangles copied at the end; or a scalar result. The sines and cosines of an
/// angle over `parameters` alone are set apart from the batch, which holds the angles of the
/// state: on N states at once, each of those is N angles, the others one.
std::string array_body(const ir::Routine& r, const CodePrinter& printer, const std::string& indent, const ArraySyntax& syntax,
                       const std::vector<model::Parameter>& parameters);

}  // namespace eomgen::emit
