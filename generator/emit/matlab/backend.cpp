// NAME.m: MATLAB / GNU Octave, one classdef whose static methods are the functions (indices
// 1-based), from the same routines as every language.
#include <fmt/format.h>

#include "emit/backend.hpp"
#include "emit/escape.hpp"
#include "error.hpp"

namespace eomgen::emit {

namespace {

using GiNaC::ex;

/// A batch of sines and cosines: one pair as two calls, several as sin and cos of the row of
/// their angles (each call's overhead once), then picked; on N states, of the N x k matrix of the
/// k columns of angles, picked by column.
std::string sin_cos(const std::vector<std::array<std::string, 3>>& pairs, const std::string& indent, const char* pick) {
  if (pairs.size() == 1) return fmt::format("{0}{1} = sin({3});\n{0}{2} = cos({3});\n", indent, pairs[0][0], pairs[0][1], pairs[0][2]);
  std::string angles, picks;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    angles += (angles.empty() ? "" : ", ") + pairs[k][2];
    picks += fmt::format("{0}{1} = sines({3}{4});\n{0}{2} = cosines({3}{4});\n", indent, pairs[k][0], pairs[k][1], pick, k + 1);
  }
  return fmt::format("{0}angles = [{1}];\n{0}sines = sin(angles);\n{0}cosines = cos(angles);\n", indent, angles) + picks;
}

// One state: the vectors' entries q(k), results zeros(rows, cols) (a column for a vector).
const ArraySyntax matlab_syntax{
    ";", [](const ir::Output& o) { return fmt::format("zeros({}, {})", o.rows, o.cols); },
    [](const ir::Output& o, unsigned i, unsigned k) {
      return o.cols == 1 ? fmt::format("{}({})", o.name, i + 1) : fmt::format("{}({}, {})", o.name, i + 1, k + 1);
    },
    [](const ir::Output& o, const std::string& value, const std::string& indent) { return fmt::format("{}{} = {};\n", indent, o.name, value); },
    [](const std::vector<std::array<std::string, 3>>& pairs, const std::string& indent) { return sin_cos(pairs, indent, ""); }};

// N states: the inputs' columns q(:, k) (N x n, a row a state), each statement on the N of them; a
// vector result N x rows (a column per entry, as the inputs), a matrix rows x cols x N (a page a
// state), a scalar N x 1.
const ArraySyntax matlab_rows_syntax{
    ";",
    [](const ir::Output& o) { return o.cols == 1 ? fmt::format("zeros(N, {})", o.rows) : fmt::format("zeros({}, {}, N)", o.rows, o.cols); },
    [](const ir::Output& o, unsigned i, unsigned k) {
      return o.cols == 1 ? fmt::format("{}(:, {})", o.name, i + 1) : fmt::format("{}({}, {}, :)", o.name, i + 1, k + 1);
    },
    [](const ir::Output& o, const std::string& value, const std::string& indent) {
      return fmt::format("{0}{1} = {2};\n{0}if isscalar({1}), {1} = repmat({1}, N, 1); end\n", indent, o.name, value);
    },
    [](const std::vector<std::array<std::string, 3>>& pairs, const std::string& indent) { return sin_cos(pairs, indent, ":, "); }};

class MatlabBackend : public Backend {
 public:
  std::string name() const override { return "matlab"; }
  std::string description() const override { return "NAME.m: MATLAB / GNU Octave"; }
  std::string file(const std::string& name) const override { return name + ".m"; }
  std::string undefined_call() const override { return "raises an error, saying why"; }
  std::string text(const Unit& unit) const override;
};

/// --regressor's standard_parameters(p) and base_parameters(pi), after the regressors.
std::string matlab_parameters(const RegressorRoutines& r, const std::string& name, const CodePrinter& printer, const CodePrinter& pi) {
  std::string out = fmt::format("\n    function pi = standard_parameters(p)\n"
                                "      % pi of the description at the Params: the bodies' standard parameters, then friction.\n"
                                "      if nargin < 1 || isempty(p), p = {}.default_params(); end\n      pi = zeros({}, 1);\n",
                                name, r.pi.size());
  for (std::size_t c = 0; c < r.pi.size(); ++c)
    if (!r.regressor.parameters[c].value.is_zero()) out += fmt::format("      pi({}) = {};\n", c + 1, printer.print(r.regressor.parameters[c].value));
  out += fmt::format("    end\n\n    function beta = base_parameters(pi)\n"
                     "      % beta = K pi: the base parameters of any pi (physical or not), base_parameter_names' order.\n"
                     "      % pi omitted or []: the description's, standard_parameters().\n"
                     "      if nargin < 1 || isempty(pi), pi = {0}.standard_parameters(); end\n"
                     "      {0}.check_size('base_parameters', 'pi', pi, {0}.num_parameters);\n      beta = zeros({1}, 1);\n",
                     name, r.beta.size());
  for (std::size_t k = 0; k < r.beta.size(); ++k) out += fmt::format("      beta({}) = {};\n", k + 1, pi.print(r.beta[k]));
  return out + "    end\n";
}

std::string MatlabBackend::text(const Unit& unit) const {
  const model::Model& model = unit.model;
  const std::string& name = unit.name;
  const auto index = [](const char* v, std::size_t k) { return fmt::format("{}({})", v, k + 1); };
  CodePrinter printer(spellings(unit, index, "p."));
  printer.rename_function("csgn", "sign");
  printer.rename_function("pow", "power");
  const CodePrinter regressor = regressor_printer(printer, unit, index);
  // N states: entry k of an input is its column, q(:, k).
  const auto column = [](const char* v, std::size_t k) { return fmt::format("{}(:, {})", v, k + 1); };
  CodePrinter rows_printer(spellings(unit, column, "p."));
  rows_printer.rename_function("csgn", "sign");
  rows_printer.rename_function("pow", "power");
  const CodePrinter rows_regressor = regressor_printer(rows_printer, unit, column);
  // A routine on one state, as ever (its entries q(k), M(i, k)), or on N (N > 1): the inputs as N
  // x n (a vector as its one row, for every state), every product, quotient and power elementwise.
  const auto routine = [&](const ir::HeaderFunction& f, const ir::Routine& r, const std::string& indent) {
    const bool reg = is_regressor(f);
    std::string rows = array_body(r, reg ? rows_regressor : rows_printer, indent + "  ", matlab_rows_syntax, model.parameters);
    for (const auto& [from, to] : {std::pair{" * ", " .* "}, std::pair{" / ", " ./ "}})
      for (std::size_t at = rows.find(from); at != std::string::npos; at = rows.find(from, at + 4)) rows.replace(at, 3, to);
    std::string reshape;
    for (const ir::Input in : f.signature->inputs)
      reshape += fmt::format("{}  {} = reshape({}, [], {});\n", indent, ir::name(in), ir::name(in), input_size(in, name + ".nq", name + ".nv"));
    return fmt::format("{0}if N == 1\n{1}{0}else\n{2}{3}{0}end\n", indent,
                       array_body(r, reg ? regressor : printer, indent + "  ", matlab_syntax, model.parameters), reshape, rows);
  };
  std::string out = fmt::format("classdef {}\n", name);
  for (const std::string& line : banner(unit, "MATLAB / GNU Octave", Indexing::one_based, escape::matlab_comment)) out += (line.empty() ? "  %" : "  % " + line) + "\n";
  out += "  %\n"
         "  % Every function is a static method, NAME.function(q, qd, ..., p): vectors (rows or columns) of\n"
         "  % nq and nv entries in, column vectors and matrices out, several results as several outputs.\n"
         "  % p is a struct like NAME.default_params(), which it defaults to. A per-frame function takes the\n"
         "  % frame 1..num_frames after the vectors. Straight-line code, no toolbox.\n"
         "  % N states at once: N x nq and N x nv matrices, a row a state (a vector among them holds for\n"
         "  % every row), give N results in one call: N x 1 for a scalar, N x rows for a vector (row k state\n"
         "  % k's) and rows x cols x N for a matrix (page k state k's, M(:, :, k)). A matrix of one row is\n"
         "  % one state (a vector).\n";
  if (unit.regressor)
    out += "  % The regressors take no p (the description's geometry is in them, at which the base parameters\n"
           "  % hold): tau = NAME.base_regressor(q, qd, qdd) * NAME.base_parameters().\n";
  out += "\n";
  const auto [joints, frames] = name_lists(unit.model, escape::matlab_string);
  out += fmt::format("  properties (Constant)\n    nq = {};\n    nv = {};\n    dof = {};\n    num_joints = {};\n    num_frames = {};\n"
                     "    floating_base = {};\n    has_friction = {};\n    joint_names = {{{}}};\n    frame_names = {{{}}};\n",
                     model.nq(), model.nv(), model.nv(), model.coordinates(), model.tips.size(), model.floating_base ? "true" : "false",
                     model.has_friction() ? "true" : "false", joints, frames);
  if (unit.regressor) {
    const auto [standard, base] = parameter_name_lists(*unit.regressor, escape::matlab_string);
    out += fmt::format("    % --regressor: the standard parameters pi (regressor, standard_parameters) and the base\n"
                       "    % parameters beta (base_regressor, base_parameters), in these orders.\n"
                       "    num_parameters = {};\n    parameter_names = {{{}}};\n    num_base_parameters = {};\n    base_parameter_names = {{{}}};\n",
                       unit.regressor->pi.size(), standard, unit.regressor->beta.size(), base);
  }
  out += "  end\n\n";
  out += "  methods (Static)\n";
  out += "    function p = default_params()\n      % The model's parameters, with the description's defaults.\n";
  if (model.parameters.empty()) {
    out += "      p = struct();\n";
  } else {
    for (const model::Parameter& par : model.parameters) {
      const model::Text comment = parameter_comment(par);
      out += fmt::format("      p.{} = {};{}\n", par.name, cpp_double(par.value), comment.empty() ? "" : "  % " + escape::matlab_comment(comment));
    }
  }
  out += "    end\n";
  for (const ir::HeaderFunction& f : unit.functions) {
    const ir::Signature& sig = *f.signature;
    std::string args;
    for (const ir::Input in : sig.inputs) args += (args.empty() ? "" : ", ") + std::string(ir::name(in));
    if (sig.per_frame) args += ", frame";
    if (sig.params) args += ", p";
    std::string results;
    if (f.routines.empty() || sig.scalar()) {
      results = f.routines.empty() ? "varargout" : f.routines[0]->outputs[0].name;
    } else {
      for (const ir::Output& o : f.routines[0]->outputs) results += (results.empty() ? "" : ", ") + o.name;
      if (f.routines[0]->outputs.size() > 1) results = "[" + results + "]";
    }
    out += fmt::format("\n    function {} = {}({})\n      % {}\n", results, f.signature->name, args, sig.doc);
    if (f.routines.empty()) {
      out += fmt::format("      % Not defined: {}.\n      error('{}:undefined', '%s', {});\n    end\n", escape::matlab_comment(f.reason), name,
                         escape::matlab_string(f.signature->name + ": " + f.reason));
      continue;
    }
    if (f.routines.size() == 1) out += fmt::format("      % {}.\n", f.routines[0]->ops().text());
    for (std::size_t k = 0; k < sig.inputs.size(); ++k)
      out += fmt::format("      N = {}.states('{}', '{}', {}, {}, {});\n", name, f.signature->name, ir::name(sig.inputs[k]), ir::name(sig.inputs[k]),
                         input_size(sig.inputs[k], name + ".nq", name + ".nv"), k == 0 ? "1" : "N");
    const std::size_t given = sig.inputs.size() + (sig.per_frame ? 1 : 0);
    if (sig.per_frame) out += fmt::format("      if nargin < {}, frame = 1; end\n", given);
    if (sig.params) out += fmt::format("      if nargin < {} || isempty(p), p = {}.default_params(); end\n", given + 1, name);
    if (!sig.per_frame) {
      out += routine(f, *f.routines[0], "      ") + "    end\n";
      continue;
    }
    for (std::size_t k = 0; k < f.routines.size(); ++k) {
      out += fmt::format("      {} frame == {}\n", k == 0 ? "if" : "elseif", k + 1);
      out += routine(f, *f.routines[k], "        ");
    }
    out += fmt::format("      else\n        error('{}:frame', '{}: frame %g is not one of 1..%d', frame, {}.num_frames);\n      end\n    end\n",
                       name, f.signature->name, name);
  }
  if (unit.regressor) out += matlab_parameters(*unit.regressor, name, printer, pi_printer(unit, index));
  out += "  end\n\n  methods (Static, Access = private)\n";
  out += "    function check_size(function_name, input, x, n)\n"
         "      if numel(x) ~= n\n"
         "        error('eomgen:size', '%s: %s has %d entries, expected %d', function_name, input, numel(x), n);\n"
         "      end\n    end\n\n"
         "    function N = states(function_name, input, x, n, N)\n"
         "      % The states of x, given N of the inputs before it: one for a vector of n entries (a row or\n"
         "      % a column), size(x, 1) for an N x n matrix (a row a state), which the others match.\n"
         "      if isvector(x) && numel(x) == n\n"
         "        return;\n"
         "      elseif isvector(x) || isempty(x)\n"
         "        error('eomgen:size', '%s: %s has %d entries, expected %d', function_name, input, numel(x), n);\n"
         "      elseif ndims(x) > 2\n"
         "        error('eomgen:size', '%s: %s has %d dimensions, expected a vector of %d entries or an N x %d matrix', ...\n"
         "              function_name, input, ndims(x), n, n);\n"
         "      elseif size(x, 2) ~= n\n"
         "        error('eomgen:size', '%s: %s is %d x %d, expected %d columns (an N x %d matrix: N states, one a row)', ...\n"
         "              function_name, input, size(x, 1), size(x, 2), n, n);\n"
         "      elseif N > 1 && size(x, 1) ~= N\n"
         "        error('eomgen:size', '%s: %s has %d rows (states), the inputs before it %d', function_name, input, size(x, 1), N);\n"
         "      end\n"
         "      N = size(x, 1);\n"
         "    end\n  end\nend\n";
  return out;
}

}  // namespace

const Backend& matlab_backend() {
  static const MatlabBackend b;
  return b;
}

}  // namespace eomgen::emit
