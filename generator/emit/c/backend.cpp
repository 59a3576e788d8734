// NAME.h: C99 over plain arrays, one static inline function per routine, NAME_ prefixed, from the
// same routines as every language.
#include <fmt/format.h>

#include <cctype>

#include "emit/backend.hpp"
#include "emit/escape.hpp"
#include "error.hpp"
#include "ir/program.hpp"

namespace eomgen::emit {

namespace {

using GiNaC::ex;

/// A routine's body in the statements' order (ir::lower): the outputs' zero entries first, then
/// the sines and cosines (a pair's two calls side by side, which compilers fuse into one sincos),
/// the assignments and the entries, the symmetric outputs' lower triangles copied at the end; or
/// a scalar's return.
std::string body(const ir::Routine& r, const CodePrinter& printer, const std::string& indent) {
  std::string out;
  const auto print = [&](const ex& e, const std::string& what) {
    require_finite(e, fmt::format("generate: {}: {}", r.name, what));
    return printer.print(e);
  };
  const auto at = [&](const ir::Output& o, unsigned i, unsigned k) { return fmt::format("{}[{}]", o.name, i * o.cols + k); };
  const bool scalar = r.signature->scalar();
  if (!scalar)
    for (const ir::Output& o : r.outputs)
      for (unsigned i = 0; i < o.rows; ++i)
        for (unsigned k = 0; k < o.cols; ++k)
          if (o.at(o.symmetric ? std::min(i, k) : i, o.symmetric ? std::max(i, k) : k).is_zero())
            out += fmt::format("{}{} = 0.0;\n", indent, at(o, i, k));
  const auto assign = [&](std::size_t k) {
    const ir::Assignment& a = r.assignments[k];
    return fmt::format("{}const double {} = {};\n", indent, a.target.get_name(), print(a.value, a.target.get_name()));
  };
  const ir::Program program = ir::lower(r);
  for (const ir::Statement& s : program.statements) {
    switch (s.kind) {
      case ir::Statement::Kind::sin_cos:
        for (const std::size_t k : s.pairs) out += assign(k) + assign(k + 1);
        break;
      case ir::Statement::Kind::assign: out += assign(s.index); break;
      case ir::Statement::Kind::store:
        if (scalar) break;  // returned at the end
        out += fmt::format("{}{} = {};\n", indent, at(r.outputs[s.output], s.r, s.k),
                           print(r.outputs[s.output].at(s.r, s.k), at(r.outputs[s.output], s.r, s.k)));
        break;
      case ir::Statement::Kind::row:
      case ir::Statement::Kind::row_entry: throw std::logic_error("C: tangent rows are the C++ header's");
    }
  }
  if (scalar) return out + fmt::format("{}return {};\n", indent, print(r.outputs[0].at(0, 0), r.outputs[0].name));
  for (const auto& [n, i, k] : program.mirrors)
    out += fmt::format("{}{} = {};\n", indent, at(r.outputs[n], i, k), at(r.outputs[n], k, i));
  return out;
}

class CBackend : public Backend {
 public:
  std::string name() const override { return "c"; }
  std::string description() const override { return "NAME.h: C99, plain arrays"; }
  std::string file(const std::string& name) const override { return name + ".h"; }
  std::string undefined_call() const override { return "is not declared; the file says why"; }
  std::string text(const Unit& unit) const override;
};

/// --regressor's NAME_standard_parameters(params, pi) and NAME_base_parameters(pi, beta), after
/// the regressors.
std::string c_parameters(const RegressorRoutines& r, const std::string& name, const std::string& upper, const CodePrinter& printer,
                         const CodePrinter& pi) {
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

std::string CBackend::text(const Unit& unit) const {
  const model::Model& model = unit.model;
  const std::string& name = unit.name;
  const auto index = [](const char* v, std::size_t k) { return fmt::format("{}[{}]", v, k); };
  CodePrinter printer(spellings(unit, index, "p->"));
  printer.rename_function("csgn", name + "_sign");
  printer.rename_function("abs", "fabs");
  const CodePrinter regressor = regressor_printer(printer, unit, index);
  std::string upper;
  for (const char ch : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  std::string out = "/*\n";
  for (const std::string& line : banner(unit, "C99", Indexing::zero_based, escape::c_comment)) out += (line.empty() ? " *" : " * " + line) + "\n";
  out += " *\n * Every function takes plain arrays (q: NQ entries, qd, qdd and tau: NV), the parameters (NULL: the\n"
         " * defaults) and writes its results to the arrays given last, matrices row-major. No allocation,\n"
         " * no loops; <math.h> only. A per-frame function returns -1 for a frame out of range, else 0.\n";
  if (unit.regressor)
    out += " * The regressors take no parameters (the description's geometry is in them, at which the base\n"
           " * parameters hold): tau = Y_b beta for Y_b of NAME_base_regressor (NV x NUM_BASE_PARAMETERS,\n"
           " * row-major) and beta of NAME_base_parameters.\n";
  out += " */\n";
  out += fmt::format("#ifndef EOMGEN_{0}_H\n#define EOMGEN_{0}_H\n\n#include <math.h>\n\n", upper);
  out += fmt::format("#define {0}_NQ {1}\n#define {0}_NV {2}\n#define {0}_NUM_JOINTS {3}\n#define {0}_NUM_FRAMES {4}\n"
                     "#define {0}_FLOATING_BASE {5}\n#define {0}_HAS_FRICTION {6}\n\n",
                     upper, model.nq(), model.nv(), model.coordinates(), model.tips.size(), model.floating_base ? 1 : 0, model.has_friction() ? 1 : 0);
  if (unit.regressor) {
    const auto [standard, base] = parameter_name_lists(*unit.regressor, escape::c_string);
    out += fmt::format("/* --regressor: the standard parameters pi (regressor, standard_parameters) and the base\n"
                       " * parameters beta (base_regressor, base_parameters), in these orders. */\n"
                       "#define {0}_NUM_PARAMETERS {1}\n#define {0}_NUM_BASE_PARAMETERS {2}\n"
                       "static const char* const {3}_parameter_names[{0}_NUM_PARAMETERS] = {{{4}}};\n"
                       "static const char* const {3}_base_parameter_names[{0}_NUM_BASE_PARAMETERS] = {{{5}}};\n\n",
                       upper, unit.regressor->pi.size(), unit.regressor->beta.size(), name, standard, base);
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
  for (const ir::HeaderFunction& f : unit.functions) {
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
      out += body(first, is_regressor(f) ? regressor : printer, "  ") + "}\n";
      continue;
    }
    for (std::size_t k = 0; k < f.routines.size(); ++k) {
      out += fmt::format("  {}if (frame == {}) {{\n", k == 0 ? "" : "} else ", k);
      out += body(*f.routines[k], printer, "    ");
    }
    out += "  } else {\n    return -1;\n  }\n  return 0;\n}\n";
  }
  if (unit.regressor) out += c_parameters(*unit.regressor, name, upper, printer, pi_printer(unit, index));
  out += fmt::format("\n#endif /* EOMGEN_{}_H */\n", upper);
  return out;
}

}  // namespace

const Backend& c_backend() {
  static const CBackend b;
  return b;
}

}  // namespace eomgen::emit
