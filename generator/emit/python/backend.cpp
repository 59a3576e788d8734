// NAME.py: a module of functions of NumPy arrays (Python 3, NumPy only), from the same routines as
// every language. The code here computes the module's values; its fixed text is in
// templates/python/.
#include <fmt/format.h>

#include "emit/backend.hpp"
#include "emit/escape.hpp"
#include "emit/template.hpp"
#include "error.hpp"

namespace eomgen::emit {

namespace {

using GiNaC::ex;

/// A batch of sines and cosines: three pairs or more as NumPy's sin and cos of their angles,
/// unpacked (each call's overhead once: the PUMA 560's mass_matrix took 17.4 us, 18.7 us a call per
/// sine), fewer as a call each (two angles took 2.5 us as one call each for sines and cosines, 1.5
/// us as four).
std::string python_sin_cos(const std::vector<std::array<std::string, 3>>& pairs, const std::string& indent) {
  if (pairs.size() < 3) {
    std::string out;
    for (const auto& [s, c, a] : pairs) out += fmt::format("{0}{1} = sin({3})\n{0}{2} = cos({3})\n", indent, s, c, a);
    return out;
  }
  std::string sines, cosines, angles;
  for (const auto& [s, c, a] : pairs) {
    sines += (sines.empty() ? "" : ", ") + s;
    cosines += (cosines.empty() ? "" : ", ") + c;
    angles += (angles.empty() ? "" : ", ") + a;
  }
  return fmt::format("{0}angles = ({3})\n{0}{1} = sin(angles)\n{0}{2} = cos(angles)\n", indent, sines, cosines, angles);
}

/// An output's entries on one state or N: n is () or (N,), the N states' last index (each entry
/// a row of N, as the inputs' transposed rows are); the results are turned to N first on return.
const ArraySyntax python_syntax{
    "",
    [](const ir::Output& o) {
      return o.cols == 1 ? fmt::format("np.zeros(({},) + n)", o.rows) : fmt::format("np.zeros(({}, {}) + n)", o.rows, o.cols);
    },
    [](const ir::Output& o, unsigned i, unsigned k) { return o.cols == 1 ? fmt::format("{}[{}]", o.name, i) : fmt::format("{}[{}, {}]", o.name, i, k); },
    [](const ir::Output& o, const std::string& value, const std::string& indent) {
      return fmt::format("{0}{1} = {2}\n{0}if n:\n{0}    return np.full(n, {1})\n{0}return {1}\n", indent, o.name, value);
    },
    python_sin_cos};

/// An output as returned for N states: (N, rows) or (N, rows, cols), views of the routine's arrays.
std::string batched(const ir::Output& o) { return o.cols == 1 ? o.name + ".T" : o.name + ".transpose(2, 0, 1)"; }

/// A routine's body, returning its outputs (a tuple of several).
std::string body(const ir::Routine& r, const CodePrinter& printer, const std::string& indent, const std::vector<model::Parameter>& parameters) {
  std::string out = array_body(r, printer, indent, python_syntax, parameters);
  if (r.signature->scalar()) return out;
  std::string names, rows;
  for (const ir::Output& o : r.outputs) {
    names += (names.empty() ? "" : ", ") + o.name;
    rows += (rows.empty() ? "" : ", ") + batched(o);
  }
  return out + fmt::format("{0}if n:\n{0}    return {1}\n{0}return {2}\n", indent, rows, names);
}

/// Python's tuple of `items`: (), (q,), (q, qd).
std::string tuple(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return "(" + out + (items.size() == 1 ? ",)" : ")");
}

/// The inputs' names, "q, qd, qdd".
std::string args_of(const ir::Signature& sig) {
  std::string out;
  for (const ir::Input in : sig.inputs) out += (out.empty() ? "" : ", ") + std::string(ir::name(in));
  return out;
}

class PythonBackend : public Backend {
 public:
  std::string name() const override { return "python"; }
  std::string description() const override { return "NAME.py: NumPy"; }
  std::string file(const std::string& name) const override { return name + ".py"; }
  std::string undefined_call() const override { return "raises NotImplementedError, saying why"; }
  std::string text(const Unit& unit) const override;
};

/// --regressor's standard_parameters(p) and base_parameters(pi), after the regressors:
/// templates/python/regressor_parameters.py around the entries of pi and beta.
std::string python_parameters(const RegressorRoutines& r, const CodePrinter& printer, const CodePrinter& pi) {
  std::string pi_entries, beta_entries;
  for (std::size_t c = 0; c < r.pi.size(); ++c)
    if (!r.regressor.parameters[c].value.is_zero()) pi_entries += fmt::format("pi[{}] = {}\n", c, printer.print(r.regressor.parameters[c].value));
  for (std::size_t k = 0; k < r.beta.size(); ++k) beta_entries += fmt::format("beta[{}] = {}\n", k, pi.print(r.beta[k]));
  return render("python/regressor_parameters.py", embedded_template("python/regressor_parameters.py"),
                {{"num_parameters", std::to_string(r.pi.size())}, {"num_base_parameters", std::to_string(r.beta.size())},
                 {"pi", template_lines(pi_entries)}, {"beta", template_lines(beta_entries)}});
}

std::string PythonBackend::text(const Unit& unit) const {
  const model::Model& model = unit.model;
  const auto index = [](const char* v, std::size_t k) { return fmt::format("{}[{}]", v, k); };
  CodePrinter printer(spellings(unit, index, "p."));
  printer.rename_function("csgn", "sign");
  const CodePrinter regressor = regressor_printer(printer, unit, index);
  std::string banner_lines;
  for (const std::string& line : banner(unit, "Python with NumPy", Indexing::zero_based, escape::python_docstring)) banner_lines += line + "\n";
  const auto [joints, frames] = name_lists(unit.model, escape::python_string);
  // base_parameters' pi is one vector, not a state: _check reads it so.
  std::string regressor_note, regressor_constants, regressor_check;
  if (unit.regressor) {
    regressor_note = render("python/regressor_note.py", embedded_template("python/regressor_note.py"), {});
    const auto [standard, base] = parameter_name_lists(*unit.regressor, escape::python_string);
    regressor_constants = render("python/regressor_constants.py", embedded_template("python/regressor_constants.py"),
                                 {{"num_parameters", std::to_string(unit.regressor->pi.size())}, {"parameter_names", standard},
                                  {"num_base_parameters", std::to_string(unit.regressor->beta.size())}, {"base_parameter_names", base}});
    regressor_check = render("python/regressor_check.py", embedded_template("python/regressor_check.py"), {});
  }
  // Params: a class without fields has only `pass`.
  std::string params = "pass\n";
  if (!model.parameters.empty()) {
    std::string args, body;
    for (const model::Parameter& par : model.parameters) {
      args += fmt::format(", {}={}", par.name, cpp_double(par.value));
      const model::Text comment = parameter_comment(par);
      body += fmt::format("    self.{} = {}{}\n", par.name, par.name, comment.empty() ? "" : "  # " + escape::python_comment(comment));
    }
    params = fmt::format("def __init__(self{}):\n{}", args, body);
  }
  // One state: each input as given, read entry by entry. N states: the module's _states reads
  // each (N, size) input transposed, so that x[k] is entry k of the N states (a row of N,
  // contiguous), and each function computes every statement once on N values.
  // Blocks: each statement on 100,000 states made and freed arrays of 800 kB, which glibc maps
  // afresh each time (above its 128 kB threshold) and the kernel clears page by page: the 2R's
  // mass_matrix took 19 ms, 0.4 ms with the allocator told to keep its memory. The module's
  // _blocks of 8,192 states (64 kB arrays) stay in the memory it reuses, and in the cache.
  std::string out;
  // Each function: templates/python/function.py around its signature's parts and its body, a
  // per-frame one's frames dispatched by an if chain that templates/python/frames.py ends.
  for (const ir::HeaderFunction& f : unit.functions) {
    const ir::Signature& sig = *f.signature;
    std::string args;
    for (const ir::Input in : sig.inputs) args += (args.empty() ? "" : ", ") + std::string(ir::name(in));
    if (sig.per_frame) args += ", frame=0";
    if (sig.params) args += ", p=None";
    if (f.routines.empty()) {
      out += render("python/undefined.py", embedded_template("python/undefined.py"),
                    {{"function", f.signature->name}, {"args", args}, {"doc", sig.doc}, {"reason", escape::python_docstring(f.reason)},
                     {"message", escape::python_string(f.signature->name + ": " + f.reason)}});
      continue;
    }
    std::string vectors, names, sizes;
    for (const ir::Input in : sig.inputs) {
      vectors += fmt::format("{}_vector({}, {})", vectors.empty() ? "" : " and ", ir::name(in), input_size(in, "nq", "nv"));
      names += fmt::format("\"{}\", ", ir::name(in));
      sizes += input_size(in, "nq", "nv") + ", ";
    }
    names.pop_back(), sizes.pop_back();  // ("q",) for one
    if (sig.inputs.size() > 1) names.pop_back(), sizes.pop_back();
    if (sig.inputs.size() > 1) vectors = "(" + vectors + ")";
    std::vector<std::string> inputs, extra;
    for (const ir::Input in : sig.inputs) inputs.emplace_back(ir::name(in));
    if (sig.per_frame) extra.emplace_back("frame");
    if (sig.params) extra.emplace_back("p");
    std::string code;
    if (!sig.per_frame) {
      code = body(*f.routines[0], is_regressor(f) ? regressor : printer, "    ", model.parameters);
    } else {
      for (std::size_t k = 0; k < f.routines.size(); ++k)
        code += fmt::format("    {} frame == {}:\n", k == 0 ? "if" : "elif", k) + body(*f.routines[k], printer, "        ", model.parameters);
      code += render("python/frames.py", embedded_template("python/frames.py"), {{"function", f.signature->name}});
    }
    // The operations after a blank line of the docstring, for a function of one routine.
    out += render("python/function.py", embedded_template("python/function.py"),
                  {{"function", f.signature->name},
                   {"args", args},
                   {"doc", sig.doc},
                   {"ops", f.routines.size() == 1 ? "\n" + operations_with_values_text(*f.routines[0]) + "." : ""},
                   {"vectors", vectors},
                   {"inputs", args_of(sig)},
                   {"names", names},
                   {"sizes", sizes},
                   {"input_tuple", tuple(inputs)},
                   {"extra_tuple", tuple(extra)},
                   {"prologue", sig.params ? template_lines(render("python/params.py", embedded_template("python/params.py"), {})) : ""},
                   {"body", template_lines(code)}});
  }
  if (unit.regressor) out += python_parameters(*unit.regressor, printer, pi_printer(unit, index));
  return render("python/module.py", embedded_template("python/module.py"),
                {{"banner", template_lines(banner_lines)},
                 {"regressor_note", template_lines(regressor_note)},
                 {"nq", std::to_string(model.nq())},
                 {"nv", std::to_string(model.nv())},
                 {"num_joints", std::to_string(model.coordinates())},
                 {"floating_base", model.floating_base ? "True" : "False"},
                 {"has_friction", model.has_friction() ? "True" : "False"},
                 {"joint_names", joints},
                 {"frame_names", frames},
                 {"regressor_constants", template_lines(regressor_constants)},
                 {"params", template_lines(params)},
                 {"regressor_check", template_lines(regressor_check)},
                 {"functions", template_lines(out)}});
}

}  // namespace

const Backend& python_backend() {
  static const PythonBackend b;
  return b;
}

}  // namespace eomgen::emit
