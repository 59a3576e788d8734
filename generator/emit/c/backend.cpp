// NAME.h: C99 over plain arrays, one static inline function per routine, NAME_ prefixed, from the
// same routines as every language. The code here computes the file's values; its fixed text is in
// templates/c/.
#include <fmt/format.h>

#include <cctype>

#include "emit/backend.hpp"
#include "emit/escape.hpp"
#include "emit/template.hpp"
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
      case ir::Statement::Kind::value: {
        const ir::Assignment& v = r.prepared[s.index];
        out += fmt::format("{}const double {} = {};\n", indent, v.target.get_name(), print(v.value, v.target.get_name()));
        break;
      }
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
/// the regressors: templates/c/regressor_parameters.h around the entries of pi and beta.
std::string c_parameters(const RegressorRoutines& r, const std::string& name, const std::string& upper, const CodePrinter& printer,
                         const CodePrinter& pi) {
  std::string pi_entries, beta_entries;
  for (std::size_t c = 0; c < r.pi.size(); ++c) {
    const GiNaC::ex& value = r.regressor.parameters[c].value;
    pi_entries += fmt::format("pi[{}] = {};\n", c, value.is_zero() ? std::string("0.0") : printer.print(value));
  }
  for (std::size_t k = 0; k < r.beta.size(); ++k) beta_entries += fmt::format("beta[{}] = {};\n", k, pi.print(r.beta[k]));
  return render("c/regressor_parameters.h", embedded_template("c/regressor_parameters.h"),
                {{"name", name}, {"upper", upper}, {"pi", template_lines(pi_entries)}, {"beta", template_lines(beta_entries)}});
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
  // The banner's lines after the template's " ": "* line", or "*" alone for an empty one.
  std::string banner_lines;
  for (const std::string& line : banner(unit, "C99", Indexing::zero_based, escape::c_comment))
    banner_lines += (line.empty() ? "*" : "* " + line) + "\n";
  std::string regressor_note, regressor_constants;
  if (unit.regressor) {
    regressor_note = render("c/regressor_note.h", embedded_template("c/regressor_note.h"), {});
    const auto [standard, base] = parameter_name_lists(*unit.regressor, escape::c_string);
    regressor_constants = render("c/regressor_constants.h", embedded_template("c/regressor_constants.h"),
                                 {{"name", name}, {"upper", upper}, {"num_parameters", std::to_string(unit.regressor->pi.size())},
                                  {"num_base_parameters", std::to_string(unit.regressor->beta.size())},
                                  {"parameter_names", standard}, {"base_parameter_names", base}});
  }
  std::string fields, defaults;
  for (const model::Parameter& par : model.parameters) {
    const model::Text comment = parameter_comment(par);
    fields += fmt::format("double {};{}\n", par.name, comment.empty() ? "" : " /* " + escape::c_comment(comment) + " */");
    defaults += (defaults.empty() ? "" : ", ") + cpp_double(par.value);
  }
  // C has no empty struct.
  if (fields.empty()) fields = "int none; /* the model has no parameters */\n", defaults = "0";
  std::string out;
  // Each function: templates/c/function.h around its signature's parts and its body, a per-frame
  // one's frames dispatched by an if chain that templates/c/frames.h ends.
  for (const ir::HeaderFunction& f : unit.functions) {
    if (f.routines.empty()) {
      out += render("c/undefined.h", embedded_template("c/undefined.h"), {{"function", f.signature->name}, {"reason", escape::c_comment(f.reason)}});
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
    std::string prologue = sig.params ? render("c/params.h", embedded_template("c/params.h"), {{"name", name}}) : "";
    for (const ir::Input in : sig.inputs) prologue += fmt::format("  (void){};\n", ir::name(in));
    std::string code;
    if (!sig.per_frame) {
      code = body(first, is_regressor(f) ? regressor : printer, "  ");
    } else {
      for (std::size_t k = 0; k < f.routines.size(); ++k)
        code += fmt::format("  {}if (frame == {}) {{\n", k == 0 ? "" : "} else ", k) + body(*f.routines[k], printer, "    ");
      code += render("c/frames.h", embedded_template("c/frames.h"), {});
    }
    out += render("c/function.h", embedded_template("c/function.h"),
                  {{"doc", sig.doc + (f.routines.size() == 1 ? " " + operations_with_values_text(first) + "." : "")},
                   {"result", scalar ? "double" : sig.per_frame ? "int" : "void"},
                   {"name", name},
                   {"function", f.signature->name},
                   {"args", args},
                   {"prologue", template_lines(prologue)},
                   {"body", template_lines(code)}});
  }
  if (unit.regressor) out += c_parameters(*unit.regressor, name, upper, printer, pi_printer(unit, index));
  return render("c/header.h", embedded_template("c/header.h"),
                {{"banner", template_lines(banner_lines)},
                 {"regressor_note", template_lines(regressor_note)},
                 {"upper", upper},
                 {"name", name},
                 {"nq", std::to_string(model.nq())},
                 {"nv", std::to_string(model.nv())},
                 {"num_joints", std::to_string(model.coordinates())},
                 {"num_frames", std::to_string(model.tips.size())},
                 {"floating_base", model.floating_base ? "1" : "0"},
                 {"has_friction", model.has_friction() ? "1" : "0"},
                 {"regressor_constants", template_lines(regressor_constants)},
                 {"fields", template_lines(fields)},
                 {"defaults", defaults},
                 {"functions", template_lines(out)}});
}

}  // namespace

const Backend& c_backend() {
  static const CBackend b;
  return b;
}

}  // namespace eomgen::emit
