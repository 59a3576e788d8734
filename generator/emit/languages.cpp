#include "emit/languages.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "description/names.hpp"
#include "emit/cpp_printer.hpp"
#include "emit/escape.hpp"
#include "emit/sha256.hpp"
#include "error.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/structured.hpp"

namespace eomgen::emit {

Language parse_language(const std::string& text) {
  if (text == "cpp") return Language::cpp;
  if (text == "c") return Language::c;
  if (text == "python") return Language::python;
  if (text == "matlab") return Language::matlab;
  throw UsageError("--lang", "expected cpp, c, python or matlab, found '" + text + "'");
}

namespace {

using GiNaC::ex;

struct Prepared {
  symbolic::StructuredEquations eq;
  std::vector<GiNaC::symbol> tau_in;
  std::vector<ir::Routine> routines;
  std::vector<ir::HeaderFunction> functions;  // in the header's order (ir::header_functions), then the regressor's
  std::vector<std::string> warnings;
  std::optional<RegressorRoutines> regressor;  // --regressor
};

Prepared prepare(const model::Model& model, const std::optional<std::set<std::string>>& selection, bool regressor) {
  if (model.dof() == 0) throw EmitError("generate: " + model.name, "expected at least one moving joint, found none");
  for (const model::Parameter& par : model.parameters)
    if (!std::isfinite(par.value)) throw EmitError("generate: Params." + par.name, "the default is not finite");
  Prepared out{symbolic::derive_structured(model), {}, {}, {}, {}, {}};
  const std::optional<symbolic::Singularity> singular = symbolic::find_singularity(model, out.eq);
  const bool structural = singular && singular->every_parameter;
  if (singular)
    out.warnings.push_back(structural ? fmt::format("M is singular in {} for any parameter values: forward_dynamics is not defined", escape::terminal(singular->text))
                                      : fmt::format("M is singular at the default parameters in {}: forward_dynamics gives inf or nan there",
                                                    escape::terminal(singular->text)));
  out.routines = ir::header_routines(model, out.eq, out.tau_in, {}, !structural, false, selection);
  // What the model does not define, in its place, with the reason (as the C++ header does).
  out.functions = ir::header_functions(out.routines, singular, selection);
  // The regressor's functions after the others, as in the C++ header (whatever --functions says).
  if (regressor) {
    out.regressor = regressor_routines(model);
    for (const ir::Routine& r : out.regressor->routines) out.functions.push_back({r.signature, {&r}, {}});
  }
  return out;
}

/// Whether `f` is one of the regressor's (ir::regressor_signatures), printed by regressor_printer.
bool is_regressor(const ir::HeaderFunction& f) {
  const std::vector<ir::Signature>& table = ir::regressor_signatures();
  return std::any_of(table.begin(), table.end(), [&](const ir::Signature& s) { return &s == f.signature; });
}

/// The printer of the regressor's routines: `printer`, with the regressor's q, qd and qdd spelled
/// by `index` and the model's parameters as their defaults (the geometry at which K holds: the
/// regressor takes no parameters), a negative one in parentheses.
CppPrinter regressor_printer(CppPrinter printer, const model::Model& model, const Prepared& p,
                             const std::function<std::string(const char*, std::size_t)>& index) {
  if (!p.regressor) return printer;
  const symbolic::Regressor& reg = p.regressor->regressor;
  for (std::size_t k = 0; k < reg.q.size(); ++k) printer.spell(reg.q[k], index("q", k));
  for (std::size_t k = 0; k < reg.qd.size(); ++k) {
    printer.spell(reg.qd[k], index("qd", k));
    printer.spell(reg.qdd[k], index("qdd", k));
  }
  for (const model::Parameter& par : model.parameters)
    printer.spell(par.symbol, par.value < 0 ? "(" + cpp_double(par.value) + ")" : cpp_double(par.value));
  return printer;
}

/// The printer of base_parameters: the symbols of pi spelled by `index` ("pi", c).
CppPrinter pi_printer(const Prepared& p, const std::function<std::string(const char*, std::size_t)>& index) {
  CppPrinter printer({});
  for (std::size_t c = 0; c < p.regressor->pi.size(); ++c) printer.spell(p.regressor->pi[c], index("pi", c));
  return printer;
}

/// The standard and the base parameters' names as a language's list items, each a string literal
/// by `quote`.
template <class Quote>
std::pair<std::string, std::string> parameter_name_lists(const RegressorRoutines& r, Quote quote) {
  std::string standard, base;
  for (const symbolic::StandardParameter& par : r.regressor.parameters) standard += (standard.empty() ? "" : ", ") + quote(par.name);
  for (const model::Text& name : r.base.names) base += (base.empty() ? "" : ", ") + quote(name);
  return {standard, base};
}

/// The size of an input as a language spells it: `nq`, `nv` or 6.
std::string input_size(ir::Input in, const std::string& nq, const std::string& nv) {
  const ir::Size z = ir::size(in);
  return z == ir::Size::nq ? nq : z == ir::Size::nv ? nv : std::to_string(ir::fixed_size(z));
}

/// The spellings of the inputs and parameters: `index(name, k)` for an input's entry k, `param`
/// for a parameter.
std::map<ex, std::string, GiNaC::ex_is_less> spellings(const model::Model& model, const Prepared& p,
                                                       const std::function<std::string(const char*, std::size_t)>& index,
                                                       const std::string& param_prefix) {
  std::map<ex, std::string, GiNaC::ex_is_less> s;
  for (std::size_t k = 0; k < p.eq.q.size(); ++k) s[p.eq.q[k]] = index("q", k);
  for (std::size_t k = 0; k < p.eq.qd.size(); ++k) {
    s[p.eq.qd[k]] = index("qd", k);
    s[p.eq.qdd[k]] = index("qdd", k);
  }
  for (std::size_t k = 0; k < p.tau_in.size(); ++k) s[p.tau_in[k]] = index("tau", k);
  for (std::size_t k = 0; k < p.eq.F_tip.size(); ++k) s[p.eq.F_tip[k]] = index("F_tip", k);
  for (const model::Parameter& par : model.parameters) s[par.symbol] = param_prefix + par.name;
  return s;
}

/// Tip frame k's name: its own, or n + 1 for a chain's unnamed tip.
model::Text frame_name(const model::Model& model, std::size_t k) {
  return model.tips[k].name.empty() ? std::to_string(model.dof() + 1) : model.tips[k].name;
}

/// The joints' and the frames' names as a language's list items, each a string literal by `quote`.
template <class Quote>
std::pair<std::string, std::string> name_lists(const model::Model& model, Quote quote) {
  std::string joints, frames;
  // The independent joints: a coupled one has no entry of its own.
  for (const model::Joint& j : model.joints)
    if (!j.mimic) joints += (joints.empty() ? "" : ", ") + quote(j.name);
  for (std::size_t k = 0; k < model.tips.size(); ++k) frames += (frames.empty() ? "" : ", ") + quote(frame_name(model, k));
  return {joints, frames};
}

/// How a language indexes: C's and Python's q[0], MATLAB's q(1).
enum class Indexing { zero_based, one_based };

/// The banner's lines (without comment markers): what the file is, from where, how to
/// regenerate it, the conventions, the joints and frames (as the language indexes them), each
/// function's operations. `text` escapes what the description and the command line give for the
/// banner's context (a docstring, a comment).
template <class Escape>
std::vector<std::string> banner(const model::Model& model, const HeaderOptions& options, const std::string& name,
                                const std::string& language, const Prepared& p, Indexing indexing, Escape text) {
  const bool one = indexing == Indexing::one_based;
  std::vector<std::string> out;
  out.push_back(fmt::format("{}: the equations of motion of {}, in {}.", name, model.name, language));
  if (!model.description.empty()) out.push_back(text(model.description));
  out.push_back(fmt::format("Generated by eomgen {} from {} (sha256 {}).", EOMGEN_VERSION, text(options.source),
                            sha256_hex(options.source_text)));
  out.push_back("DO NOT EDIT; regenerate with: " + text(regenerate_command(options, name)));
  out.push_back("");
  out.push_back(fmt::format("tau = M(q) qdd + c(q, qd) + g(q){}: SI units (m, kg, s, rad), gravity in the base frame {{0}}.",
                            model.has_friction() ? " + friction(qd)" : ""));
  if (model.floating_base)
    out.push_back("q = (base position in {0}, base unit quaternion x y z w, joints), qd = (base twist (omega, v) in {b}, joints).");
  out.push_back(one ? "Joints (q(k), 1-based):" : "Joints (q[k], 0-based):");
  const unsigned oq = static_cast<unsigned>(model.nq() - model.coordinates()) + (one ? 1 : 0);
  for (int k = 0; k < model.coordinates(); ++k) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(model.independent_joint(k))];
    out.push_back(fmt::format(one ? "  q({}) {} ({}, {})" : "  q[{}] {} ({}, {})", oq + static_cast<unsigned>(k), text(j.name),
                              model::traits(j.type).name, model::traits(j.type).unit));
  }
  for (const model::Joint& j : model.joints)
    if (j.mimic)
      out.push_back(fmt::format("  coupled: {} = {} ({}, {}, no entry of its own)", text(j.name),
                                model::affine_text(model::evaluate(j.mimic->multiplier, model.defaults()),
                                                   text(model.joints[static_cast<std::size_t>(j.mimic->source)].name),
                                                   model::evaluate(j.mimic->offset, model.defaults())),
                                model::traits(j.type).name, model::traits(j.type).unit));
  out.push_back("Tip frames:");
  for (std::size_t k = 0; k < model.tips.size(); ++k)
    out.push_back(fmt::format("  {} {}, fixed in {}", k + (one ? 1 : 0), text(frame_name(model, k)), text(model.link_name(model.tips[k].link))));
  out.push_back("Operations per call:");
  for (const ir::HeaderFunction& f : p.functions)
    for (std::size_t k = 0; k < f.routines.size(); ++k)
      out.push_back(fmt::format("  {:<30} {}", f.routines.size() > 1 ? fmt::format("{} (frame {})", f.signature->name, k) : f.signature->name,
                                f.routines[k]->ops().text()));
  return out;
}

/// The entries of an output to compute: (row, column), its upper triangle when symmetric.
std::vector<std::pair<unsigned, unsigned>> entries_of(const ir::Output& o) {
  std::vector<std::pair<unsigned, unsigned>> out;
  for (unsigned i = 0; i < o.rows; ++i)
    for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) out.emplace_back(i, k);
  return out;
}

// ---- Python ------------------------------------------------------------------------------------

/// How Python and MATLAB write arrays: the first index, the brackets, the statement's end, a
/// zero array, and what gives a scalar result ("return " or "e = ").
struct ArraySyntax {
  unsigned base;
  const char *open, *close, *end;
  std::string (*zeros)(const ir::Output&);
  std::string (*scalar)(const ir::Output&);
};

/// A routine's body in Python or MATLAB: its assignments, then each output as a zero array with
/// its nonzero entries set (a symmetric one's lower triangle copied), or a scalar result.
std::string array_body(const ir::Routine& r, const CppPrinter& printer, const std::string& indent, const ArraySyntax& syntax) {
  std::string out;
  const auto print = [&](const ex& e, const std::string& what) {
    require_finite(e, fmt::format("generate: {}: {}", r.name, what));
    return printer.print(e);
  };
  for (const ir::Assignment& a : r.assignments)
    out += fmt::format("{}{} = {}{}\n", indent, a.target.get_name(), print(a.value, a.target.get_name()), syntax.end);
  if (r.signature->scalar())
    return out + fmt::format("{}{}{}{}\n", indent, syntax.scalar(r.outputs[0]), print(r.outputs[0].at(0, 0), r.outputs[0].name), syntax.end);
  for (const ir::Output& o : r.outputs) {
    out += fmt::format("{}{} = {}{}\n", indent, o.name, syntax.zeros(o), syntax.end);
    const auto at = [&](unsigned i, unsigned k) {
      const std::string index = o.cols == 1 ? std::to_string(i + syntax.base) : fmt::format("{}, {}", i + syntax.base, k + syntax.base);
      return o.name + syntax.open + index + syntax.close;
    };
    for (const auto& [i, k] : entries_of(o))
      if (!o.at(i, k).is_zero()) out += fmt::format("{}{} = {}{}\n", indent, at(i, k), print(o.at(i, k), at(i, k)), syntax.end);
    if (o.symmetric)
      for (unsigned i = 0; i < o.rows; ++i)
        for (unsigned k = i + 1; k < o.cols; ++k)
          if (!o.at(i, k).is_zero()) out += fmt::format("{}{} = {}{}\n", indent, at(k, i), at(i, k), syntax.end);
  }
  return out;
}

const ArraySyntax python_syntax{
    0, "[", "]", "",
    [](const ir::Output& o) { return o.cols == 1 ? fmt::format("np.zeros({})", o.rows) : fmt::format("np.zeros(({}, {}))", o.rows, o.cols); },
    [](const ir::Output&) { return std::string("return "); }};

std::string python_body(const ir::Routine& r, const CppPrinter& printer, const std::string& indent) {
  std::string out = array_body(r, printer, indent, python_syntax);
  if (r.signature->scalar()) return out;
  std::string names;
  for (const ir::Output& o : r.outputs) names += (names.empty() ? "" : ", ") + o.name;
  return out + fmt::format("{}return {}\n", indent, names);
}

/// --regressor's standard_parameters(p) and base_parameters(pi), after the regressors.
std::string python_parameters(const RegressorRoutines& r, const CppPrinter& printer, const CppPrinter& pi) {
  std::string out = "\n\ndef standard_parameters(p=None):\n"
                    "    \"\"\"pi of the description at the Params: the bodies' standard parameters, then friction.\"\"\"\n"
                    "    p = _DEFAULT if p is None else p\n";
  out += fmt::format("    pi = np.zeros({})\n", r.pi.size());
  for (std::size_t c = 0; c < r.pi.size(); ++c)
    if (!r.regressor.parameters[c].value.is_zero()) out += fmt::format("    pi[{}] = {}\n", c, printer.print(r.regressor.parameters[c].value));
  out += "    return pi\n\n\ndef base_parameters(pi=None):\n"
         "    \"\"\"beta = K pi: the base parameters of any pi (physical or not), base_parameter_names' order.\n\n"
         "    pi None: the description's, standard_parameters().\n    \"\"\"\n"
         "    pi = standard_parameters() if pi is None else pi\n"
         "    _check(\"base_parameters\", \"pi\", pi, num_parameters)\n";
  out += fmt::format("    beta = np.zeros({})\n", r.beta.size());
  for (std::size_t k = 0; k < r.beta.size(); ++k) out += fmt::format("    beta[{}] = {}\n", k, pi.print(r.beta[k]));
  return out + "    return beta\n";
}

std::string python_module(const model::Model& model, const HeaderOptions& options, const std::string& name, const Prepared& p) {
  const auto index = [](const char* v, std::size_t k) { return fmt::format("{}[{}]", v, k); };
  CppPrinter printer(spellings(model, p, index, "p."));
  printer.rename_function("csgn", "sign");
  const CppPrinter regressor = regressor_printer(printer, model, p, index);
  std::string out = "\"\"\"";
  for (const std::string& line : banner(model, options, name, "Python with NumPy", p, Indexing::zero_based, escape::python_docstring)) out += line + "\n";
  out += "\nEvery function takes NumPy arrays (or sequences) of the sizes nq and nv and returns floats or\n"
         "NumPy arrays; several results come as a tuple, in the order the docstring names them.\n";
  if (p.regressor)
    out += "The regressors take no Params (the description's geometry is in them, at which the base\n"
           "parameters hold): tau = base_regressor(q, qd, qdd) @ base_parameters().\n";
  out += "\"\"\"\n\n";
  out += "import numpy as np\nfrom numpy import cos, sign, sin, sqrt\n\n";
  out += fmt::format("nq = {}\nnv = {}\ndof = nv\nnum_joints = {}\nfloating_base = {}\nhas_friction = {}\n", model.nq(), model.nv(),
                     model.coordinates(), model.floating_base ? "True" : "False", model.has_friction() ? "True" : "False");
  const auto [joints, frames] = name_lists(model, escape::python_string);
  out += fmt::format("joint_names = [{}]\nframe_names = [{}]\nnum_frames = len(frame_names)\n", joints, frames);
  if (p.regressor) {
    const auto [standard, base] = parameter_name_lists(*p.regressor, escape::python_string);
    out += fmt::format("# --regressor: the standard parameters pi (regressor, standard_parameters) and the base parameters\n"
                       "# beta (base_regressor, base_parameters), in these orders.\n"
                       "num_parameters = {}\nparameter_names = [{}]\nnum_base_parameters = {}\nbase_parameter_names = [{}]\n",
                       p.regressor->pi.size(), standard, p.regressor->beta.size(), base);
  }
  out += "\n\n";
  out += "class Params:\n    \"\"\"The model's parameters, with the description's defaults.\"\"\"\n\n";
  if (model.parameters.empty()) {
    out += "    pass\n";
  } else {
    std::string args, body;
    for (const model::Parameter& par : model.parameters) {
      args += fmt::format(", {}={}", par.name, cpp_double(par.value));
      const model::Text comment = parameter_comment(par);
      body += fmt::format("        self.{} = {}{}\n", par.name, par.name, comment.empty() ? "" : "  # " + escape::python_comment(comment));
    }
    out += fmt::format("    def __init__(self{}):\n{}", args, body);
  }
  out += "\n\n_DEFAULT = Params()\n\n\n";
  out += "def _check(function, name, x, size):\n"
         "    if len(x) != size:\n"
         "        raise ValueError(f\"{function}: {name} has {len(x)} entries, expected {size}\")\n";
  for (const ir::HeaderFunction& f : p.functions) {
    const ir::Signature& sig = *f.signature;
    std::string args;
    for (const ir::Input in : sig.inputs) args += (args.empty() ? "" : ", ") + std::string(ir::name(in));
    if (sig.per_frame) args += ", frame=0";
    if (sig.params) args += ", p=None";
    out += fmt::format("\n\ndef {}({}):\n    \"\"\"{}", f.signature->name, args, sig.doc);
    if (f.routines.empty()) {
      out += fmt::format("\n\n    Not defined: {}.\n    \"\"\"\n    raise NotImplementedError({})\n", escape::python_docstring(f.reason),
                         escape::python_string(f.signature->name + ": " + f.reason));
      continue;
    }
    if (f.routines.size() == 1) out += fmt::format("\n\n    {}.", f.routines[0]->ops().text());
    out += "\n    \"\"\"\n";
    for (const ir::Input in : sig.inputs)
      out += fmt::format("    _check(\"{}\", \"{}\", {}, {})\n", f.signature->name, ir::name(in), ir::name(in), input_size(in, "nq", "nv"));
    if (sig.params) out += "    p = _DEFAULT if p is None else p\n";
    if (!sig.per_frame) {
      out += python_body(*f.routines[0], is_regressor(f) ? regressor : printer, "    ");
      continue;
    }
    for (std::size_t k = 0; k < f.routines.size(); ++k) {
      out += fmt::format("    {} frame == {}:\n", k == 0 ? "if" : "elif", k);
      out += python_body(*f.routines[k], printer, "        ");
    }
    out += fmt::format("    raise ValueError(f\"{}: frame {{frame}} is not one of 0..{{num_frames - 1}}\")\n", f.signature->name);
  }
  if (p.regressor) out += python_parameters(*p.regressor, printer, pi_printer(p, index));
  return out;
}

// ---- C99 ---------------------------------------------------------------------------------------

std::string c_body(const ir::Routine& r, const CppPrinter& printer, const std::string& indent) {
  std::string out;
  const auto print = [&](const ex& e, const std::string& what) {
    require_finite(e, fmt::format("generate: {}: {}", r.name, what));
    return printer.print(e);
  };
  for (const ir::Assignment& a : r.assignments)
    out += fmt::format("{}const double {} = {};\n", indent, a.target.get_name(), print(a.value, a.target.get_name()));
  const ir::Signature& sig = *r.signature;
  if (sig.scalar()) return out + fmt::format("{}return {};\n", indent, print(r.outputs[0].at(0, 0), r.outputs[0].name));
  for (const ir::Output& o : r.outputs) {
    for (unsigned i = 0; i < o.rows; ++i)
      for (unsigned k = 0; k < o.cols; ++k) {
        const unsigned ii = o.symmetric && k < i ? k : i, kk = o.symmetric && k < i ? i : k;
        const std::string at = fmt::format("{}[{}]", o.name, i * o.cols + k);
        if (o.symmetric && k < i) {
          out += fmt::format("{}{} = {}[{}];\n", indent, at, o.name, ii * o.cols + kk);
          continue;
        }
        out += fmt::format("{}{} = {};\n", indent, at, o.at(i, k).is_zero() ? std::string("0.0") : print(o.at(i, k), at));
      }
  }
  return out;
}

/// --regressor's NAME_standard_parameters(params, pi) and NAME_base_parameters(pi, beta), after
/// the regressors.
std::string c_parameters(const RegressorRoutines& r, const std::string& name, const std::string& upper, const CppPrinter& printer,
                         const CppPrinter& pi) {
  std::string out = fmt::format("\n/* pi of the description at the parameters (NULL: the defaults): the bodies' standard parameters,\n"
                                " * then friction, in {1}_parameter_names' order. */\n"
                                "static inline void {1}_standard_parameters(const {1}_params* params, double pi[{0}_NUM_PARAMETERS]) {{\n"
                                "  const {1}_params* p = params ? params : &{1}_default_params;\n  (void)p;\n",
                                upper, name);
  for (std::size_t c = 0; c < r.pi.size(); ++c) {
    const GiNaC::ex& value = r.regressor.parameters[c].value;
    out += fmt::format("  pi[{}] = {};\n", c, value.is_zero() ? std::string("0.0") : printer.print(value));
  }
  out += fmt::format("}}\n\n/* beta = K pi: the base parameters of any pi (physical or not), in {1}_base_parameter_names' order;\n"
                     " * pi NULL: the description's, {1}_standard_parameters(NULL, pi). */\n"
                     "static inline void {1}_base_parameters(const double pi[{0}_NUM_PARAMETERS], double beta[{0}_NUM_BASE_PARAMETERS]) {{\n"
                     "  double defaults[{0}_NUM_PARAMETERS];\n"
                     "  if (!pi) {{\n    {1}_standard_parameters(&{1}_default_params, defaults);\n    pi = defaults;\n  }}\n",
                     upper, name);
  for (std::size_t k = 0; k < r.beta.size(); ++k) out += fmt::format("  beta[{}] = {};\n", k, pi.print(r.beta[k]));
  return out + "}\n";
}

std::string c_header(const model::Model& model, const HeaderOptions& options, const std::string& name, const Prepared& p) {
  const auto index = [](const char* v, std::size_t k) { return fmt::format("{}[{}]", v, k); };
  CppPrinter printer(spellings(model, p, index, "p->"));
  printer.rename_function("csgn", name + "_sign");
  printer.rename_function("abs", "fabs");
  const CppPrinter regressor = regressor_printer(printer, model, p, index);
  std::string upper;
  for (const char ch : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  std::string out = "/*\n";
  for (const std::string& line : banner(model, options, name, "C99", p, Indexing::zero_based, escape::c_comment)) out += (line.empty() ? " *" : " * " + line) + "\n";
  out += " *\n * Every function takes plain arrays (q: NQ entries, qd, qdd and tau: NV), the parameters (NULL: the\n"
         " * defaults) and writes its results to the arrays given last, matrices row-major. No allocation,\n"
         " * no loops; <math.h> only. A per-frame function returns -1 for a frame out of range, else 0.\n";
  if (p.regressor)
    out += " * The regressors take no parameters (the description's geometry is in them, at which the base\n"
           " * parameters hold): tau = Y_b beta for Y_b of NAME_base_regressor (NV x NUM_BASE_PARAMETERS,\n"
           " * row-major) and beta of NAME_base_parameters.\n";
  out += " */\n";
  out += fmt::format("#ifndef EOMGEN_{0}_H\n#define EOMGEN_{0}_H\n\n#include <math.h>\n\n", upper);
  out += fmt::format("#define {0}_NQ {1}\n#define {0}_NV {2}\n#define {0}_NUM_JOINTS {3}\n#define {0}_NUM_FRAMES {4}\n"
                     "#define {0}_FLOATING_BASE {5}\n#define {0}_HAS_FRICTION {6}\n\n",
                     upper, model.nq(), model.nv(), model.coordinates(), model.tips.size(), model.floating_base ? 1 : 0, model.has_friction() ? 1 : 0);
  if (p.regressor) {
    const auto [standard, base] = parameter_name_lists(*p.regressor, escape::c_string);
    out += fmt::format("/* --regressor: the standard parameters pi (regressor, standard_parameters) and the base\n"
                       " * parameters beta (base_regressor, base_parameters), in these orders. */\n"
                       "#define {0}_NUM_PARAMETERS {1}\n#define {0}_NUM_BASE_PARAMETERS {2}\n"
                       "static const char* const {3}_parameter_names[{0}_NUM_PARAMETERS] = {{{4}}};\n"
                       "static const char* const {3}_base_parameter_names[{0}_NUM_BASE_PARAMETERS] = {{{5}}};\n\n",
                       upper, p.regressor->pi.size(), p.regressor->beta.size(), name, standard, base);
  }
  std::string fields, defaults;
  for (const model::Parameter& par : model.parameters) {
    const model::Text comment = parameter_comment(par);
    fields += fmt::format("  double {};{}\n", par.name, comment.empty() ? "" : " /* " + escape::c_comment(comment) + " */");
    defaults += (defaults.empty() ? "" : ", ") + cpp_double(par.value);
  }
  if (fields.empty()) fields = "  int none; /* the model has no parameters */\n", defaults = "0";
  out += fmt::format("/* The model's parameters. */\ntypedef struct {{\n{}}} {}_params;\n\n", fields, name);
  out += fmt::format("/* The description's values. */\nstatic const {0}_params {0}_default_params = {{{1}}};\n\n", name, defaults);
  out += fmt::format("static inline double {}_sign(double x) {{ return (double)((x > 0) - (x < 0)); }}\n", name);
  for (const ir::HeaderFunction& f : p.functions) {
    if (f.routines.empty()) {
      out += fmt::format("\n/* {}: not defined: {}. */\n", f.signature->name, escape::c_comment(f.reason));
      continue;
    }
    const ir::Signature& sig = *f.signature;
    const ir::Routine& first = *f.routines[0];
    std::string args;
    for (const ir::Input in : sig.inputs)
      args += fmt::format("{}const double {}[{}]", args.empty() ? "" : ", ", ir::name(in), input_size(in, upper + "_NQ", upper + "_NV"));
    if (sig.per_frame) args += ", int frame";
    if (sig.params) args += fmt::format(", const {}_params* params", name);
    const bool scalar = sig.scalar();
    if (!scalar)
      for (const ir::Output& o : first.outputs) args += fmt::format(", double {}[{}]", o.name, o.rows * o.cols);
    out += fmt::format("\n/* {}{} */\nstatic inline {} {}_{}({}) {{\n", sig.doc, f.routines.size() == 1 ? " " + first.ops().text() + "." : "",
                       scalar ? "double" : sig.per_frame ? "int" : "void", name, f.signature->name, args);
    if (sig.params) out += fmt::format("  const {0}_params* p = params ? params : &{0}_default_params;\n  (void)p;\n", name);
    for (const ir::Input in : sig.inputs) out += fmt::format("  (void){};\n", ir::name(in));
    if (!sig.per_frame) {
      out += c_body(first, is_regressor(f) ? regressor : printer, "  ") + "}\n";
      continue;
    }
    for (std::size_t k = 0; k < f.routines.size(); ++k) {
      out += fmt::format("  {}if (frame == {}) {{\n", k == 0 ? "" : "} else ", k);
      out += c_body(*f.routines[k], printer, "    ");
    }
    out += "  } else {\n    return -1;\n  }\n  return 0;\n}\n";
  }
  if (p.regressor) out += c_parameters(*p.regressor, name, upper, printer, pi_printer(p, index));
  out += fmt::format("\n#endif /* EOMGEN_{}_H */\n", upper);
  return out;
}

// ---- MATLAB / GNU Octave -----------------------------------------------------------------------

const ArraySyntax matlab_syntax{
    1, "(", ")", ";", [](const ir::Output& o) { return fmt::format("zeros({}, {})", o.rows, o.cols); },
    [](const ir::Output& o) { return o.name + " = "; }};

/// --regressor's standard_parameters(p) and base_parameters(pi), after the regressors.
std::string matlab_parameters(const RegressorRoutines& r, const std::string& name, const CppPrinter& printer, const CppPrinter& pi) {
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

std::string matlab_class(const model::Model& model, const HeaderOptions& options, const std::string& name, const Prepared& p) {
  const auto index = [](const char* v, std::size_t k) { return fmt::format("{}({})", v, k + 1); };
  CppPrinter printer(spellings(model, p, index, "p."));
  printer.rename_function("csgn", "sign");
  printer.rename_function("pow", "power");
  const CppPrinter regressor = regressor_printer(printer, model, p, index);
  std::string out = fmt::format("classdef {}\n", name);
  for (const std::string& line : banner(model, options, name, "MATLAB / GNU Octave", p, Indexing::one_based, escape::matlab_comment)) out += (line.empty() ? "  %" : "  % " + line) + "\n";
  out += "  %\n"
         "  % Every function is a static method, NAME.function(q, qd, ..., p): vectors (rows or columns) of\n"
         "  % nq and nv entries in, column vectors and matrices out, several results as several outputs.\n"
         "  % p is a struct like NAME.default_params(), which it defaults to. A per-frame function takes the\n"
         "  % frame 1..num_frames after the vectors. Straight-line code, no toolbox.\n";
  if (p.regressor)
    out += "  % The regressors take no p (the description's geometry is in them, at which the base parameters\n"
           "  % hold): tau = NAME.base_regressor(q, qd, qdd) * NAME.base_parameters().\n";
  out += "\n";
  const auto [joints, frames] = name_lists(model, escape::matlab_string);
  out += fmt::format("  properties (Constant)\n    nq = {};\n    nv = {};\n    dof = {};\n    num_joints = {};\n    num_frames = {};\n"
                     "    floating_base = {};\n    has_friction = {};\n    joint_names = {{{}}};\n    frame_names = {{{}}};\n",
                     model.nq(), model.nv(), model.nv(), model.coordinates(), model.tips.size(), model.floating_base ? "true" : "false",
                     model.has_friction() ? "true" : "false", joints, frames);
  if (p.regressor) {
    const auto [standard, base] = parameter_name_lists(*p.regressor, escape::matlab_string);
    out += fmt::format("    % --regressor: the standard parameters pi (regressor, standard_parameters) and the base\n"
                       "    % parameters beta (base_regressor, base_parameters), in these orders.\n"
                       "    num_parameters = {};\n    parameter_names = {{{}}};\n    num_base_parameters = {};\n    base_parameter_names = {{{}}};\n",
                       p.regressor->pi.size(), standard, p.regressor->beta.size(), base);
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
  for (const ir::HeaderFunction& f : p.functions) {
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
    for (const ir::Input in : sig.inputs)
      out += fmt::format("      {}.check_size('{}', '{}', {}, {});\n", name, f.signature->name, ir::name(in), ir::name(in),
                         input_size(in, name + ".nq", name + ".nv"));
    const std::size_t given = sig.inputs.size() + (sig.per_frame ? 1 : 0);
    if (sig.per_frame) out += fmt::format("      if nargin < {}, frame = 1; end\n", given);
    if (sig.params) out += fmt::format("      if nargin < {} || isempty(p), p = {}.default_params(); end\n", given + 1, name);
    if (!sig.per_frame) {
      out += array_body(*f.routines[0], is_regressor(f) ? regressor : printer, "      ", matlab_syntax) + "    end\n";
      continue;
    }
    for (std::size_t k = 0; k < f.routines.size(); ++k) {
      out += fmt::format("      {} frame == {}\n", k == 0 ? "if" : "elseif", k + 1);
      out += array_body(*f.routines[k], printer, "        ", matlab_syntax);
    }
    out += fmt::format("      else\n        error('{}:frame', '{}: frame %g is not one of 1..%d', frame, {}.num_frames);\n      end\n    end\n",
                       name, f.signature->name, name);
  }
  if (p.regressor) out += matlab_parameters(*p.regressor, name, printer, pi_printer(p, index));
  out += "  end\n\n  methods (Static, Access = private)\n";
  out += "    function check_size(function_name, input, x, n)\n"
         "      if numel(x) ~= n\n"
         "        error('eomgen:size', '%s: %s has %d entries, expected %d', function_name, input, numel(x), n);\n"
         "      end\n    end\n  end\nend\n";
  return out;
}

}  // namespace

LanguageFile generate_language(const model::Model& model, const HeaderOptions& options, Language language) {
  const std::string name = options.name.empty() ? model.name : options.name;
  if (const auto problem = description::identifier_problem(name, description::IdentifierUse::robot)) throw UsageError("--name", *problem);
  const Prepared p = prepare(model, options.functions, options.regressor);
  if (language == Language::python) return {name + ".py", python_module(model, options, name, p), p.warnings};
  if (language == Language::c) return {name + ".h", c_header(model, options, name, p), p.warnings};
  if (language == Language::matlab) return {name + ".m", matlab_class(model, options, name, p), p.warnings};
  throw std::logic_error("generate_language: the C++ header is generate_header's");
}

}  // namespace eomgen::emit
