// NAME.m: MATLAB / GNU Octave, one classdef whose static methods are the functions (indices
// 1-based), from the same routines as every language. The code here computes the class's values;
// its fixed text is in templates/matlab/.
#include <fmt/format.h>

#include "emit/backend.hpp"
#include "emit/escape.hpp"
#include "emit/template.hpp"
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

/// --regressor's standard_parameters(p) and base_parameters(pi), after the regressors:
/// templates/matlab/regressor_parameters.m around the entries of pi and beta.
std::string matlab_parameters(const RegressorRoutines& r, const std::string& name, const CodePrinter& printer, const CodePrinter& pi) {
  std::string pi_entries, beta_entries;
  for (std::size_t c = 0; c < r.pi.size(); ++c)
    if (!r.regressor.parameters[c].value.is_zero()) pi_entries += fmt::format("pi({}) = {};\n", c + 1, printer.print(r.regressor.parameters[c].value));
  for (std::size_t k = 0; k < r.beta.size(); ++k) beta_entries += fmt::format("beta({}) = {};\n", k + 1, pi.print(r.beta[k]));
  return render("matlab/regressor_parameters.m", embedded_template("matlab/regressor_parameters.m"),
                {{"name", name}, {"num_parameters", std::to_string(r.pi.size())}, {"num_base_parameters", std::to_string(r.beta.size())},
                 {"pi", template_lines(pi_entries)}, {"beta", template_lines(beta_entries)}});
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
  // The banner's lines after the template's "  ": "% line", or "%" alone for an empty one.
  std::string banner_lines;
  for (const std::string& line : banner(unit, "MATLAB / GNU Octave", Indexing::one_based, escape::matlab_comment))
    banner_lines += (line.empty() ? "%" : "% " + line) + "\n";
  const auto [joints, frames] = name_lists(unit.model, escape::matlab_string);
  std::string regressor_note, regressor_constants;
  if (unit.regressor) {
    regressor_note = render("matlab/regressor_note.m", embedded_template("matlab/regressor_note.m"), {});
    const auto [standard, base] = parameter_name_lists(*unit.regressor, escape::matlab_string);
    regressor_constants = render("matlab/regressor_constants.m", embedded_template("matlab/regressor_constants.m"),
                                 {{"num_parameters", std::to_string(unit.regressor->pi.size())}, {"parameter_names", standard},
                                  {"num_base_parameters", std::to_string(unit.regressor->beta.size())}, {"base_parameter_names", base}});
  }
  // default_params: an empty struct for a model without parameters.
  std::string params = model.parameters.empty() ? "p = struct();\n" : "";
  for (const model::Parameter& par : model.parameters) {
    const model::Text comment = parameter_comment(par);
    params += fmt::format("p.{} = {};{}\n", par.name, cpp_double(par.value), comment.empty() ? "" : "  % " + escape::matlab_comment(comment));
  }
  std::string out;
  // Each function: templates/matlab/function.m around its signature's parts and its body, a
  // per-frame one's frames dispatched by an if chain that templates/matlab/frames.m ends.
  for (const ir::HeaderFunction& f : unit.functions) {
    const ir::Signature& sig = *f.signature;
    std::string args;
    for (const ir::Input in : sig.inputs) args += (args.empty() ? "" : ", ") + std::string(ir::name(in));
    if (sig.per_frame) args += ", frame";
    if (sig.params) args += ", p";
    if (f.routines.empty()) {
      out += render("matlab/undefined.m", embedded_template("matlab/undefined.m"),
                    {{"name", name}, {"function", f.signature->name}, {"args", args}, {"doc", sig.doc},
                     {"reason", escape::matlab_comment(f.reason)}, {"message", escape::matlab_string(f.signature->name + ": " + f.reason)}});
      continue;
    }
    std::string results;
    if (sig.scalar()) {
      results = f.routines[0]->outputs[0].name;
    } else {
      for (const ir::Output& o : f.routines[0]->outputs) results += (results.empty() ? "" : ", ") + o.name;
      if (f.routines[0]->outputs.size() > 1) results = "[" + results + "]";
    }
    std::string prologue;
    for (std::size_t k = 0; k < sig.inputs.size(); ++k)
      prologue += fmt::format("      N = {}.states('{}', '{}', {}, {}, {});\n", name, f.signature->name, ir::name(sig.inputs[k]), ir::name(sig.inputs[k]),
                              input_size(sig.inputs[k], name + ".nq", name + ".nv"), k == 0 ? "1" : "N");
    const std::size_t given = sig.inputs.size() + (sig.per_frame ? 1 : 0);
    if (sig.per_frame) prologue += fmt::format("      if nargin < {}, frame = 1; end\n", given);
    if (sig.params)
      prologue += render("matlab/params.m", embedded_template("matlab/params.m"), {{"given", std::to_string(given + 1)}, {"name", name}});
    std::string code;
    if (!sig.per_frame) {
      code = routine(f, *f.routines[0], "      ");
    } else {
      for (std::size_t k = 0; k < f.routines.size(); ++k)
        code += fmt::format("      {} frame == {}\n", k == 0 ? "if" : "elseif", k + 1) + routine(f, *f.routines[k], "        ");
      code += render("matlab/frames.m", embedded_template("matlab/frames.m"), {{"name", name}, {"function", f.signature->name}});
    }
    out += render("matlab/function.m", embedded_template("matlab/function.m"),
                  {{"results", results},
                   {"function", f.signature->name},
                   {"args", args},
                   {"doc", sig.doc},
                   {"ops", f.routines.size() == 1 ? "% " + operations_with_values_text(*f.routines[0]) + "." : ""},
                   {"prologue", template_lines(prologue)},
                   {"body", template_lines(code)}});
  }
  if (unit.regressor) out += matlab_parameters(*unit.regressor, name, printer, pi_printer(unit, index));
  return render("matlab/class.m", embedded_template("matlab/class.m"),
                {{"name", name},
                 {"banner", template_lines(banner_lines)},
                 {"regressor_note", template_lines(regressor_note)},
                 {"nq", std::to_string(model.nq())},
                 {"nv", std::to_string(model.nv())},
                 {"num_joints", std::to_string(model.coordinates())},
                 {"num_frames", std::to_string(model.tips.size())},
                 {"floating_base", model.floating_base ? "true" : "false"},
                 {"has_friction", model.has_friction() ? "true" : "false"},
                 {"joint_names", joints},
                 {"frame_names", frames},
                 {"regressor_constants", template_lines(regressor_constants)},
                 {"params", template_lines(params)},
                 {"functions", template_lines(out)}});
}

}  // namespace

const Backend& matlab_backend() {
  static const MatlabBackend b;
  return b;
}

}  // namespace eomgen::emit
