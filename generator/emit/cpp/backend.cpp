#include "emit/cpp/backend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <set>
#include <tuple>

#include "error.hpp"
#include "description/names.hpp"
#include "emit/code_printer.hpp"
#include "emit/escape.hpp"
#include "emit/sha256.hpp"
#include "emit/template.hpp"
#include "ir/program.hpp"
#include "symbolic/newton_euler.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/solve.hpp"


namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::matrix;

namespace {


/// An input's template parameter, its fixed-size type and its number of entries.
struct Input {
  const char* parameter;
  const char* type;
  const char* size;
};
Input input_kind(ir::Input in) {
  switch (in) {
    case ir::Input::q: return {"Q", "Configuration<S>", "nq"};
    case ir::Input::qd: return {"Qd", "Vector<S>", "nv"};
    case ir::Input::qdd: return {"Qdd", "Vector<S>", "nv"};
    case ir::Input::tau: return {"Tau", "Vector<S>", "nv"};
    case ir::Input::F_tip: return {"W", "Wrench<S>", "6"};
    case ir::Input::beta: return {"B", "BaseParameterVector<S>", "num_base_parameters"};
  }
  throw std::logic_error("input_kind: not an ir::Input");
}

/// A size as the header spells it: nq, dof, 6, 4, 1, num_parameters, num_base_parameters.
const char* size_text(ir::Size z) {
  switch (z) {
    case ir::Size::nq: return "nq";
    case ir::Size::nv: return "dof";
    case ir::Size::six: return "6";
    case ir::Size::four: return "4";
    case ir::Size::three: return "3";
    case ir::Size::one: return "1";
    case ir::Size::parameters: return "num_parameters";
    case ir::Size::base_parameters: return "num_base_parameters";
  }
  throw std::logic_error("size_text: not an ir::Size");
}

/// A result's C++ type: the header's aliases (S, Vector<S>, Matrix<S>, Pose<S>, Jacobian<S>,
/// Twist<S>), else an Eigen::Matrix of its sizes.
std::string cpp_type(const ir::Result& r) {
  using Z = ir::Size;
  const std::pair<Z, Z> shape{r.rows, r.cols};
  if (shape == std::pair{Z::one, Z::one}) return "S";
  if (shape == std::pair{Z::nv, Z::one}) return "Vector<S>";
  if (shape == std::pair{Z::nv, Z::nv}) return "Matrix<S>";
  if (shape == std::pair{Z::four, Z::four}) return "Pose<S>";
  if (shape == std::pair{Z::six, Z::nv}) return "Jacobian<S>";
  if (shape == std::pair{Z::six, Z::one}) return "Twist<S>";
  return fmt::format("Eigen::Matrix<S, {}, {}>", size_text(r.rows), size_text(r.cols));
}

/// What a function returns: its one result's type, or its struct's.
std::string result_type(const ir::Signature& s) {
  return s.results.size() == 1 ? cpp_type(s.results[0]) : s.result_struct + "<S>";
}

/// template <class Q, class Qd, class S = typename Q::Scalar> Vector<S> name(const
/// Eigen::MatrixBase<Q>& q, ...): any Eigen expression of the right size (a VectorXd, a Map, a
/// segment), S its scalar; `definition`'s parameters are the arguments the prologue copies.
std::string signature(const std::string& name, const ir::Signature& spec, bool definition) {
  std::string parameters = spec.per_frame ? (definition ? "int Frame, " : "int Frame = 0, ") : "";
  std::string args;
  for (const ir::Input in : spec.inputs) {
    const Input kind = input_kind(in);
    parameters += fmt::format("class {}, ", kind.parameter);
    // [[maybe_unused]]: a function the model does not define has a body that only fails to compile.
    args += fmt::format("{}const Eigen::MatrixBase<{}>& {}{}, ", definition ? "[[maybe_unused]] " : "", kind.parameter, ir::name(in),
                        definition ? "_arg" : "");
  }
  // P: Params, or ParamsOf<T> of another scalar (autodiff, to differentiate by a parameter).
  if (spec.params) parameters += definition ? "class P, " : "class P = Params, ";
  parameters += definition ? "class S" : fmt::format("class S = typename {}::Scalar", input_kind(spec.inputs.at(0)).parameter);
  if (spec.params) args += std::string(definition ? "[[maybe_unused]] " : "") + "const P& p" + (definition ? "" : " = P{}");
  else if (!args.empty()) args.resize(args.size() - 2);
  return fmt::format("template <{}>\n{} {}({})", parameters, result_type(spec), name, args);
}

/// A definition's first lines: each input's size checked (at compile time where it is known), and
/// the input evaluated once: a plain vector is read in place (a copy would be stored and read back
/// at once, and the loads that straddle its stores stall: g++'s Panda inverse_dynamics took 85 ns
/// with copies, 68 without), an expression (a Map, a segment, a sum) into a plain vector.
std::string prologue(const std::string& name, const ir::Signature& spec) {
  std::string out;
  for (const ir::Input in : spec.inputs) {
    const Input kind = input_kind(in);
    out += fmt::format("  static_assert({0}::ColsAtCompileTime == 1 && ({0}::RowsAtCompileTime == {1} || {0}::RowsAtCompileTime == Eigen::Dynamic),\n"
                       "                \"{2}: {3} is a vector of {1} entries\");\n",
                       kind.parameter, kind.size, name, ir::name(in));
  }
  for (const ir::Input in : spec.inputs)
    out += fmt::format("  [[maybe_unused]] const auto& {0} = {0}_arg.eval();\n  eigen_assert({0}.size() == {1});\n", ir::name(in),
                       input_kind(in).size);
  return out;
}

/// `text` with every non-empty line indented by two more spaces.
std::string indented(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char ch : text) {
    if (line_start && ch != '\n') out += "  ";
    out += ch;
    line_start = ch == '\n';
  }
  return out;
}

std::string statements(const ir::Routine& r, const ir::Signature& spec, const CodePrinter& printer, const ir::ParameterValues& values);

/// The routine's code, after `using std::cos;` (and sin, sqrt, abs) where it calls them, so that a
/// float or autodiff argument finds its overload and not the C library's double one.
std::string body(const ir::Routine& r, const ir::Signature& spec, const CodePrinter& printer, const ir::ParameterValues& values) {
  CodePrinter with_values = printer;
  for (const ir::Assignment& v : r.prepared) with_values.spell(v.target, fmt::format("S(pv[{}])", values.index_of(v.target)));
  const std::string code = statements(r, spec, with_values, values);
  const auto calls = [&](const char* f) {
    for (std::size_t at = code.find(f); at != std::string::npos; at = code.find(f, at + 1))
      if (at == 0 || !(std::isalnum(static_cast<unsigned char>(code[at - 1])) || code[at - 1] == '_' || code[at - 1] == ':')) return true;
    return false;
  };
  std::string out;
  if (calls("sin(") || calls("cos(") || code.find("detail::sin_cos(") != std::string::npos) out += "  using std::cos;\n  using std::sin;\n";
  if (calls("sqrt(")) out += "  using std::sqrt;\n";
  if (calls("abs(")) out += "  using std::abs;\n";
  return out + code;
}

/// Tangent row k of r as a detail::Row of its width, made from its terms and lanes: the first
/// term sets it (its widest, so that fewer lanes are zeroed), the others add.
template <class Print>
std::string row_code(const ir::Routine& r, std::size_t k, const Print& print) {
  const auto& row = r.rows.rows[k];
  const std::string name = fmt::format("row{}", k);
  // An S: a positive number prints as one (S(0.5)); anything else is made one.
  const auto as_scalar = [&](const ex& c) {
    const std::string text = print(c, name);
    return GiNaC::is_a<GiNaC::numeric>(c) && c.info(GiNaC::info_flags::positive) ? text : "S(" + text + ")";
  };
  std::size_t first = 0;
  for (std::size_t t = 0; t < row.terms.size(); ++t)
    if (r.rows.rows[static_cast<std::size_t>(row.terms[t].second)].width > r.rows.rows[static_cast<std::size_t>(row.terms[first].second)].width)
      first = t;
  std::string code = fmt::format("  detail::Row<S, {}> {};\n", row.width, name);
  if (row.terms.empty()) code += fmt::format("  detail::row_zero({});\n", name);
  // The first lane added goes with the first term (row_set_lane), the others on their own.
  for (std::size_t t = 0; t < row.terms.size(); ++t) {
    const std::size_t at = t == 0 ? first : (t <= first ? t - 1 : t);
    const auto& [c, source] = row.terms[at];
    const std::string coefficient = c.is_equal(1) ? "S(1)" : c.is_equal(-1) ? "S(-1)" : as_scalar(c);
    if (t == 0 && !row.lanes.empty())
      code += fmt::format("  detail::row_set_lane<{}>({}, {}, row{}, {});\n", row.lanes[0].second, name, coefficient, source,
                          as_scalar(row.lanes[0].first));
    else
      code += fmt::format("  detail::{}({}, {}, row{});\n", t == 0 ? "row_set" : "row_add", name, coefficient, source);
  }
  for (std::size_t l = row.terms.empty() ? 0 : 1; l < row.lanes.size(); ++l)
    code += fmt::format("  detail::row_lane_add<{}>({}, {});\n", row.lanes[l].second, name, as_scalar(row.lanes[l].first));
  return code;
}

/// The values of the Params alone that r reads (ir/prepared.hpp), before anything else: a Prepared's
/// own, read where they are used (read into locals first, g++ kept sixty of them live and spilled
/// them: the RX-90's inverse_dynamics took 99 ns, 80 at numeric values), or computed from the
/// Params into a local array. `printer` spells value k S(pv[k]).
std::string prepared_code(const ir::Routine& r, const CodePrinter& printer, const ir::ParameterValues& values) {
  std::string computed;
  for (const ir::Assignment& v : r.prepared) {
    require_finite(v.value, fmt::format("generate: {}: {}", r.name, v.target.get_name()));
    computed += fmt::format("    pv_local[{}] = {};\n", values.index_of(v.target), printer.print(v.value));
  }
  return "  [[maybe_unused]] S pv_local[num_prepared_storage];\n  const auto* const pv = detail::prepared_values(p, pv_local);\n"
         "  if constexpr (!detail::is_prepared<P>::value) {\n" + computed + "  }\n";
}

std::string statements(const ir::Routine& r, const ir::Signature& spec, const CodePrinter& printer, const ir::ParameterValues& values) {
  // No inf or nan in a header: each entry is checked, named by function and entry.
  const auto print = [&](const ex& e, const std::string& entry) {
    require_finite(e, fmt::format("generate: {}: {}", r.name, entry));
    return printer.print(e);
  };
  const bool scalar = spec.scalar();
  std::string out, names;
  if (!scalar)
    for (const ir::Output& o : r.outputs) {
      const std::string& v = o.name;
      // A single output is the result type; several are the result's members, written in place
      // (returning {M, h} copied them).
      const std::string type = result_type(spec);
      if (r.outputs.size() == 1)
        out += fmt::format("  {} {} = {}::Zero();\n", type, v, type);
      else
        out += fmt::format("{}  auto& {} = result.{};\n  {}.setZero();\n", out.empty() ? "  " + type + " result;\n" : "", v, v, v);
      names += (names.empty() ? "" : ", ") + v;
    }
  const auto target = [&](std::size_t k) { return r.assignments[k].target.get_name(); };
  const auto angle = [&](std::size_t k) {
    require_finite(r.assignments[k].value, fmt::format("generate: {}: {}", r.name, target(k)));
    return printer.print(r.assignments[k].value.op(0));
  };
  const ir::Program program = ir::lower(r);
  for (const ir::Statement& s : program.statements) {
    switch (s.kind) {
      case ir::Statement::Kind::store: {
        if (scalar) break;  // returned at the end
        const ir::Output& o = r.outputs[s.output];
        const std::string index = o.cols == 1 ? fmt::format("{}", s.r) : fmt::format("{}, {}", s.r, s.k);
        out += fmt::format("  {}({}) = {};\n", o.name, index, print(o.at(s.r, s.k), fmt::format("{}({})", o.name, index)));
        break;
      }
      case ir::Statement::Kind::value:
        if (s.index == 0) out += prepared_code(r, printer, values);
        break;
      case ir::Statement::Kind::row: out += row_code(r, s.index, print); break;
      case ir::Statement::Kind::row_entry: {
        const ir::Rows::Entry& e = r.rows.entries[s.index];
        const ir::Output& o = r.outputs.at(e.output);
        // A symmetric output's entry and its mirror, the upper one first.
        const unsigned i = o.symmetric ? std::min(e.r, e.k) : e.r, j = o.symmetric ? std::max(e.r, e.k) : e.k;
        const ex& plus = o.at(i, j);
        out += fmt::format("  {}({}, {}) = row{}.v[{}]{};\n", o.name, i, j, e.row, e.lane,
                           plus.is_zero() ? "" : " + " + print(plus, fmt::format("{}({}, {})", o.name, i, j)));
        if (o.symmetric && i != j) out += fmt::format("  {}({}, {}) = row{}.v[{}];\n", o.name, j, i, e.row, e.lane);
        break;
      }
      // Two or more pairs are one call that computes them side by side, one pair one call
      // (clang++ does not fuse sin and cos itself).
      case ir::Statement::Kind::sin_cos:
        if (s.pairs.size() == 1) {
          const std::size_t k = s.pairs[0];
          const std::string a = angle(k);
          out += fmt::format("  S {0}, {1};\n  detail::sin_cos(S({2}), {0}, {1});\n", target(k), target(k + 1), a);
        } else {
          std::string angles;
          for (const std::size_t k : s.pairs) angles += (angles.empty() ? "S(" : ", S(") + angle(k) + ")";
          out += fmt::format("  const S angles[{0}] = {{{1}}};\n  S sines[{0}], cosines[{0}];\n  detail::sin_cos(angles, sines, cosines);\n",
                             s.pairs.size(), angles);
          for (std::size_t j = 0; j < s.pairs.size(); ++j)
            out += fmt::format("  const S {} = sines[{}], {} = cosines[{}];\n", target(s.pairs[j]), j, target(s.pairs[j] + 1), j);
        }
        break;
      case ir::Statement::Kind::assign:
        out += fmt::format("  const S {} = {};\n", target(s.index), print(r.assignments[s.index].value, target(s.index)));
        break;
    }
  }
  if (scalar) return out + fmt::format("  return S({});\n", print(r.outputs.at(0).at(0, 0), r.outputs.at(0).name));
  for (const auto& [n, i, k] : program.mirrors) {
    const std::string& v = r.outputs[n].name;
    out += fmt::format("  {}({}, {}) = {}({}, {});\n", v, i, k, v, k, i);
  }
  return out + (r.outputs.size() == 1 ? fmt::format("  return {};\n", names) : std::string("  return result;\n"));
}


std::string vector3_text(const model::Model& model, const model::Vec3& v) {
  std::string out = "(";
  for (unsigned k = 0; k < 3; ++k) {
    double x = 0;
    try {
      x = model::evaluate(v(k, 0), model.defaults());
    } catch (const std::domain_error& e) {
      throw EmitError(fmt::format("generate: gravity[{}]", k), e.what());
    }
    out += (k ? ", " : "") + model::shortest_decimal(x);
  }
  const bool symbolic = !GiNaC::is_a<GiNaC::numeric>(v(0, 0)) || !GiNaC::is_a<GiNaC::numeric>(v(1, 0)) ||
                        !GiNaC::is_a<GiNaC::numeric>(v(2, 0));
  return out + ")" + (symbolic ? " at the default Params" : "");
}

}  // namespace

namespace {

struct RegressorSection {
  std::string constants, declarations, definitions, op_table;
};

/// `eomgen generate --regressor`: the standard and base parameters' names, the regressor and the
/// base regressor (the description's geometry as numbers: K holds for it), pi of the Params, and
/// beta = K pi.
RegressorSection regressor_section(const model::Model& model, const RegressorRoutines& regressor, const CodePrinter& printer) {
  RegressorSection out;
  const symbolic::Regressor& reg = regressor.regressor;
  const unsigned P = reg.Y.cols();
  const auto B = static_cast<unsigned>(regressor.beta.size());
  CodePrinter numbers = printer;
  for (std::size_t k = 0; k < reg.q.size(); ++k) numbers.spell(reg.q[k], fmt::format("q[{}]", k));
  for (std::size_t k = 0; k < reg.qd.size(); ++k) {
    numbers.spell(reg.qd[k], fmt::format("qd[{}]", k));
    numbers.spell(reg.qdd[k], fmt::format("qdd[{}]", k));
  }
  for (const model::Parameter& p : model.parameters) numbers.spell(p.symbol, "S(" + cpp_double(p.value) + ")");
  for (std::size_t k = 0; k < regressor.beta_in.size(); ++k) numbers.spell(regressor.beta_in[k], fmt::format("beta[{}]", k));
  CodePrinter plain = printer;  // for standard_parameters, a function of doubles
  plain.set_scalar("");
  for (const model::Parameter& p : model.parameters) plain.spell(p.symbol, "p." + p.name);
  CodePrinter entries({});  // for base_parameters, of doubles
  for (unsigned c = 0; c < P; ++c) entries.spell(regressor.pi[c], fmt::format("pi[{}]", c));
  std::vector<const ir::Routine*> routines;
  for (const ir::Routine& r : regressor.routines) routines.push_back(&r);
  routines.push_back(&regressor.base_dynamics);
  for (const ir::Routine* each : routines) {
    const ir::Routine& r = *each;
    const ir::Signature& spec = *r.signature;
    const ir::OpCount ops = r.ops();
    out.op_table += fmt::format("//   {:<28} {}\n", r.name, ops.text());
    out.declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", spec.doc, ops.text(), signature(r.name, spec, false));
    out.definitions += fmt::format("{} {{\n{}{}}}\n\n", signature(r.name, spec, true), prologue(r.name, spec), body(r, spec, numbers, ir::ParameterValues{}));
  }
  std::string names, base_names, pi_code, beta_code;
  for (unsigned c = 0; c < P; ++c) {
    names += (c ? ", " : "") + escape::c_string(reg.parameters[c].name);
    pi_code += fmt::format("  pi[{}] = {};\n", c, plain.print(reg.parameters[c].value));
  }
  for (unsigned k = 0; k < B; ++k) {
    base_names += (k ? ", " : "") + escape::c_string(regressor.base.names[k]);
    beta_code += fmt::format("  beta[{}] = {};\n", k, entries.print(regressor.beta[k]));
  }
  out.constants = fmt::format(
      "\n\n// The regressor (eomgen generate --regressor): tau = regressor(q, qd, qdd) pi for the standard\n"
      "// parameters pi (per body, mass, first moments m c and the inertia about the body frame's origin,\n"
      "// in that frame, then the joints' friction), and tau = base_regressor(q, qd, qdd) beta for the\n"
      "// base parameters beta = base_parameters(pi): the fewest combinations of pi that determine tau.\n"
      "constexpr int num_parameters = {};\n"
      "inline constexpr const char* parameter_names[num_parameters] = {{{}}};\n"
      "constexpr int num_base_parameters = {};\n"
      "inline constexpr const char* base_parameter_names[num_base_parameters] = {{{}}};\n"
      "template <class S> using BaseParameterVector = Eigen::Matrix<S, num_base_parameters, 1>;",
      P, names, B, base_names);
  out.declarations += "/// pi of the description at the Params: the bodies' standard parameters, then friction.\n"
                      "Eigen::Matrix<double, num_parameters, 1> standard_parameters(const Params& p = {});\n\n"
                      "/// beta = K pi: the base parameters of any pi (physical or not), base_parameter_names' order.\n"
                      "Eigen::Matrix<double, num_base_parameters, 1> base_parameters(const Eigen::Matrix<double, num_parameters, 1>& pi);\n\n";
  out.definitions += fmt::format("inline Eigen::Matrix<double, num_parameters, 1> standard_parameters([[maybe_unused]] const Params& p) {{\n"
                                 "  using std::cos;\n  using std::sin;\n  using std::sqrt;\n"
                                 "  Eigen::Matrix<double, num_parameters, 1> pi;\n{}  return pi;\n}}\n\n"
                                 "inline Eigen::Matrix<double, num_base_parameters, 1> base_parameters(const Eigen::Matrix<double, num_parameters, 1>& pi) {{\n"
                                 "  Eigen::Matrix<double, num_base_parameters, 1> beta;\n{}  return beta;\n}}\n\n",
                                 pi_code, beta_code);
  return out;
}

/// templates/cpp/header_support.hpp from its line `namespace detail {` on, as every header carries
/// it (without its last newline, which the template's line has).
std::string support_text() {
  const std::string_view file = embedded_template("cpp/header_support.hpp");
  const std::size_t at = file.find("\nnamespace detail {\n");
  if (at == std::string_view::npos) throw std::logic_error("templates/cpp/header_support.hpp: no line `namespace detail {`");
  std::string text(file.substr(at + 1));
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

/// templates/cpp/header_contact.hpp, the contact functions (ir::composite_functions), where the
/// header has every function they call and --functions, if given, names one of them; else "".
std::string contact_text(const Unit& unit) {
  const std::optional<std::set<std::string>>& selection = unit.options.functions;
  const auto& composites = ir::composite_functions();
  if (selection && std::none_of(composites.begin(), composites.end(),
                                [&](const ir::Composite& c) { return c.contact() && selection->count(c.name) > 0; }))
    return "";
  for (const std::string& used : ir::composite_uses()) {
    const auto has = [&](const ir::HeaderFunction& f) { return f.signature->name == used && !f.routines.empty(); };
    if (std::none_of(unit.functions.begin(), unit.functions.end(), has)) return "";
  }
  const bool regular = !(unit.singular && unit.singular->every_parameter);
  return "\n" + render("cpp/header_contact.hpp", embedded_template("cpp/header_contact.hpp"),
                       {{"has_contact_dynamics", regular ? "true" : "false"}});
}

/// total_mass(p): the model's masses summed (a floating base's too), "" where --functions leaves it out.
std::string total_mass_text(const Unit& unit, const CodePrinter& printer) {
  if (unit.options.functions && !unit.options.functions->count("total_mass")) return "";
  const model::Model& model = unit.model;
  GiNaC::ex mass = model.floating_base ? model.base.mass : GiNaC::ex(0);
  for (const model::Joint& j : model.joints)
    for (const model::Body& b : j.bodies()) mass += b.mass;  // a payload (--param payload.*) too
  mass = mass.expand();
  require_finite(mass, "total_mass");
  const bool constant = GiNaC::is_a<GiNaC::numeric>(mass);
  // A Prepared's Params too.
  CodePrinter params_printer = printer;
  for (const model::Parameter& p : model.parameters) params_printer.spell(p.symbol, "S(detail::params_of(p)." + p.name + ")");
  return fmt::format("/// The robot's mass in kg: every body's, a floating base's too{}.\n"
                     "template <class P = Params, class S = typename P::Scalar>\n"
                     "S total_mass([[maybe_unused]] const P& p = P{{}}) {{\n  return {};\n}}\n\n",
                     constant ? " (a constant)" : ", a function of Params", params_printer.print(mass));
}

/// NAME_batch of a function: the function at many states, a state to each SIMD lane of
/// detail::Lanes (templates/cpp/header_support.hpp), the scalar function instantiated on them.
/// Input k's column j is state j; column j of the result is state j's results, each matrix column
/// by column, a struct's members in its order.
std::string batch_function(const ir::Signature& spec) {
  const std::string& name = spec.name;
  // Each result's entries ("dof * dof"), its first row in a column of the batch ("0", "dof * dof")
  // and the rows of all ("dof * dof + dof * dof").
  std::string rows, layout, scatters;
  for (const ir::Result& r : spec.results) {
    const std::string entries = r.cols == ir::Size::one ? size_text(r.rows) : fmt::format("{} * {}", size_text(r.rows), size_text(r.cols));
    if (!layout.empty()) layout += ", then ";
    layout += spec.results.size() > 1 ? r.name : (r.cols == ir::Size::one ? std::string("its entries") : "its entries column by column");
    layout += fmt::format(" ({})", entries);
    scatters += fmt::format("    detail::scatter(out, {}, first, m, r{});\n", rows.empty() ? "0" : rows,
                            spec.results.size() > 1 ? "." + r.name : "");
    rows += (rows.empty() ? "" : " + ") + entries;
  }
  std::string parameters = spec.per_frame ? "int Frame = 0, " : "";
  std::string args, gathers, call_args, inputs_doc, checks;
  for (const ir::Input in : spec.inputs) {
    const Input kind = input_kind(in);
    const std::string arg = ir::name(in);
    parameters += fmt::format("class {}, ", kind.parameter);
    args += fmt::format("const Eigen::MatrixBase<{}>& {}, ", kind.parameter, arg);
    std::string lane_type = kind.type;
    lane_type.replace(lane_type.find("<S>"), 3, "<L>");
    gathers += fmt::format("    {} {}_lanes;\n    detail::gather({}_lanes, {}, first, m);\n", lane_type, arg, arg, arg);
    call_args += (call_args.empty() ? "" : ", ") + arg + "_lanes";
    inputs_doc += fmt::format("{}{} ({} x N)", inputs_doc.empty() ? "" : ", ", arg, kind.size);
    checks += fmt::format("  eigen_assert({}.rows() == {} && {}.cols() == n);\n", arg, kind.size, arg);
  }
  if (spec.params) {
    parameters += "class P = Params, ";
    args += "const P& p = P{}";
    call_args += ", p";
  } else {
    args.resize(args.size() - 2);
  }
  const std::string first_input = ir::name(spec.inputs.at(0));
  parameters += fmt::format("class S = typename {}::Scalar", input_kind(spec.inputs.at(0)).parameter);
  return fmt::format(
      "/// {0} at N states at once: {1}, column j state j. Column j of the result is state j's:\n"
      "/// {2}. In SIMD lanes, detail::batch_lanes<S> states at a time; any N.\n"
      "template <{3}>\n"
      "Eigen::Matrix<S, {4}, Eigen::Dynamic> {0}_batch({5}) {{\n"
      "  static_assert(std::is_floating_point<S>::value, \"{0}_batch: of float or double\");\n"
      "  using L = detail::Lanes<S, detail::batch_lanes<S>>;\n"
      "  const std::ptrdiff_t n = {6}.cols();\n"
      "{7}"
      "  Eigen::Matrix<S, {4}, Eigen::Dynamic> out({4}, n);\n"
      "  for (std::ptrdiff_t first = 0; first < n; first += L::width) {{\n"
      "    const int m = detail::lanes_used<L>(n - first);\n"
      "{8}"
      "    const auto r = {0}{9}({10});\n"
      "{11}"
      "  }}\n"
      "  return out;\n"
      "}}\n\n",
      name, inputs_doc, layout, parameters, spec.results.size() > 1 ? "(" + rows + ")" : rows, args, first_input, checks, gathers,
      spec.per_frame ? "<Frame>" : "", call_args, scatters);
}

/// The batch forms (batch_function) of every function the header defines, after them.
std::string batch_text(const Unit& unit) {
  std::string out;
  for (const ir::HeaderFunction& f : unit.functions)
    if (!f.routines.empty()) out += batch_function(*f.signature);
  if (unit.regressor) out += batch_function(*unit.regressor->base_dynamics.signature);
  if (out.empty()) return "";
  return "// ---------------------------------------------------------------------------------------------\n"
         "// Batches: each function above at many states at once (detail::Lanes).\n\n" + out;
}

/// The structs the functions return (ir::result_structs), for the template's $result_structs$.
std::string result_structs_text() {
  std::string out;
  for (const ir::Signature* s : ir::result_structs()) {
    // Members of one type share a line: Matrix<S> dtau_dq, dtau_dqd;
    std::string members, type;
    for (const ir::Result& r : s->results) {
      const std::string t = cpp_type(r);
      if (t != type) members += (type.empty() ? "  " : ";\n  ") + t + " ";
      else members += ", ";
      members += r.name;
      type = t;
    }
    out += fmt::format("{}/// {}\ntemplate <class S> struct {} {{\n{};\n}};", out.empty() ? "" : "\n", s->result_struct_doc,
                       s->result_struct, members);
  }
  return out;
}


class CppBackend : public Backend {
 public:
  std::string name() const override { return "cpp"; }
  std::string description() const override { return "NAME.hpp: C++17 over Eigen, templated on the scalar (default)"; }
  std::string file(const std::string& name) const override { return name + ".hpp"; }
  bool tangent_rows() const override { return true; }
  std::string undefined_call() const override { return "fails to compile and says why"; }
  std::string text(const Unit& unit) const override;
};

std::string CppBackend::text(const Unit& unit) const {
  const model::Model& model = unit.model;
  const HeaderOptions& options = unit.options;
  const symbolic::StructuredEquations& eq = unit.eq;
  const std::vector<GiNaC::symbol>& tau_in = unit.tau_in;
  const std::optional<symbolic::Singularity>& singular = unit.singular;
  const bool has_forward_dynamics = unit.has_forward_dynamics;
  const auto n = static_cast<unsigned>(model.coordinates());  // the independent joints, in joint order
  const auto nv = static_cast<unsigned>(model.nv());
  const unsigned oq = model.nq() - n, ov = nv - n;  // a floating base's entries come first

  std::map<ex, std::string, GiNaC::ex_is_less> spellings;
  for (std::size_t k = 0; k < eq.q.size(); ++k) spellings[eq.q[k]] = fmt::format("q[{}]", k);
  for (std::size_t k = 0; k < eq.qd.size(); ++k) {
    spellings[eq.qd[k]] = fmt::format("qd[{}]", k);
    spellings[eq.qdd[k]] = fmt::format("qdd[{}]", k);
  }
  for (const auto& p : model.parameters) spellings[p.symbol] = "S(p." + p.name + ")";
  for (unsigned k = 0; k < 6; ++k) spellings[eq.F_tip[k]] = fmt::format("F_tip[{}]", k);
  for (unsigned k = 0; k < nv; ++k) spellings[tau_in[k]] = fmt::format("tau[{}]", k);
  const CodePrinter printer(spellings, "S");

  std::string declarations, definitions, op_table;
  // The functions templated on the tip frame (one routine per frame each) after the others, and
  // the regressor's in a section of their own.
  for (const ir::HeaderFunction& f : unit.functions) {
    const ir::Signature& spec = *f.signature;
    const std::string& name = spec.name;
    if (spec.per_frame || is_regressor(f)) continue;
    if (f.routines.empty()) {
      // In the place of a function the model does not define: a declaration whose use fails to
      // compile, saying why.
      declarations += fmt::format("/// Not defined: {}.\n/// A call fails to compile.\n{};\n\n", escape::c_comment(f.reason),
                                  signature(name, spec, false));
      definitions += fmt::format("{} {{\n  static_assert(sizeof(S) == 0, {});\n  return {{}};\n}}\n\n",
                                 signature(name, spec, true), escape::c_string(name + ": " + f.reason));
      op_table += fmt::format("//   {:<28} not defined: {}\n", name, spec.defined_if == ir::Defined::fixed_base ? "a floating base" : "M is singular");
      continue;
    }
    const ir::Routine& r = *f.routines.front();
    // "tau = M qdd + c + g + friction (Newton-Euler on the DAG)."
    std::string doc = spec.doc;
    if (!r.schedule.empty()) doc = doc.substr(0, doc.size() - 1) + " (" + r.schedule + " on the DAG).";
    if (r.name == "mass_matrix" && singular)
      doc = singular->every_parameter
                ? fmt::format("M(q): the mass matrix, symmetric positive semi-definite: singular in {}.", escape::c_comment(singular->text))
                : fmt::format("M(q): the mass matrix, symmetric positive definite, but singular at the default Params in {}.",
                              escape::c_comment(singular->text));
    if ((r.name == "forward_dynamics" || r.name == "forward_dynamics_derivatives") && singular)
      doc += fmt::format("\n/// M is singular at the default Params in {}: set them first (the result is inf or nan there).",
                         escape::c_comment(singular->text));
    declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", doc, operations_text(r), signature(r.name, spec, false));
    definitions += fmt::format("{} {{\n{}{}}}\n\n", signature(r.name, spec, true), prologue(r.name, spec), body(r, spec, printer, unit.values));
    op_table += fmt::format("//   {:<28} {}\n", r.name, operations_text(r));
  }
  for (const ir::HeaderFunction& f : unit.functions) {
    const ir::Signature& spec = *f.signature;
    const std::string& name = spec.name;
    if (!spec.per_frame) continue;
    const std::vector<const ir::Routine*>& frames = f.routines;
    std::string counts;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const std::string entry = k == 0 ? name : fmt::format("{}<{}>", name, k);
      op_table += fmt::format("//   {:<28} {}\n", entry, operations_text(*frames[k]));
      counts += fmt::format("{}{}: {}", k ? "; " : "", k, operations_text(*frames[k]));
    }
    declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", spec.doc, frames.size() == 1 ? operations_text(*frames[0]) : "Per frame, " + counts,
                                signature(name, spec, false));
    std::string code = fmt::format("  static_assert(Frame >= 0 && Frame < num_frames, \"{}: Frame indexes frame_names\");\n", name) +
                       prologue(name, spec);
    if (frames.size() == 1) {
      code += body(*frames[0], spec, printer, unit.values);
    } else {
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::string branch = k == 0 ? "  if constexpr (Frame == 0) {" : k + 1 < frames.size() ? fmt::format(" else if constexpr (Frame == {}) {{", k) : " else {";
        code += branch + "\n" + indented(body(*frames[k], spec, printer, unit.values)) + "  }";
      }
      code += "\n";
    }
    definitions += fmt::format("{} {{\n{}}}\n\n", signature(name, spec, true), code);
  }
  definitions += total_mass_text(unit, printer);
  std::string regressor_constants;
  if (unit.regressor) {
    const RegressorSection section = regressor_section(model, *unit.regressor, printer);
    declarations += section.declarations;
    definitions += section.definitions;
    op_table += section.op_table;
    regressor_constants = section.constants;
  }
  definitions += batch_text(unit);
  while (!declarations.empty() && declarations.back() == '\n') declarations.pop_back();

  std::string velocity_parent;
  for (const int k : model.velocity_parents()) velocity_parent += (velocity_parent.empty() ? "" : ", ") + std::to_string(k);
  std::string joint_list, joint_names, frame_list, frame_names, params;
  const bool chain = model.is_chain() && !model.floating_base;
  if (model.floating_base)
    joint_list += "//   q[0..2] the floating base's position in {0}, q[3..6] its unit quaternion (x, y, z, w);\n"
                  "//   qd[0..5] its twist (omega, v) in the base frame {b}, qdd[0..5] that twist's rate,\n"
                  "//   tau[0..5] the wrench (moment, force) applied to the base, in {b}. coriolis_matrix is not\n"
                  "//   defined: the base's velocities are quasi-velocities, which Christoffel symbols do not take.\n"
                  "//   Derivatives by q are in its tangent space (nv columns): the base's first, a rotation then a\n"
                  "//   translation in {b}, as its twist (q moved along integrate's exponential).\n";
  for (unsigned k = 0; k < n; ++k) {
    const auto& j = model.joints[static_cast<unsigned>(model.independent_joint(static_cast<int>(k)))];
    const std::string on = chain ? "" : j.parent < 0 ? ", on the base" : ", on " + escape::c_comment(model.joints[static_cast<unsigned>(j.parent)].name);
    const std::string index = ov ? fmt::format("q[{}], qd[{}]", oq + k, ov + k) : fmt::format("q[{}]", k);
    const model::JointTypeTraits& type = model::traits(j.type);
    joint_list += fmt::format("//   {} {} ({}, {}{}){}", index, escape::c_comment(j.name), type.name, type.unit, on, k + 1 < n ? "\n" : "");
    joint_names += (k ? ", " : "") + escape::c_string(j.name);
  }
  // A coupled joint has no entry: its coordinate follows its source's.
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& j = model.joints[static_cast<unsigned>(i)];
    if (!j.mimic) continue;
    const model::Joint& source = model.joints[static_cast<unsigned>(j.mimic->source)];
    joint_list += fmt::format("\n//   coupled: {} = {} ({}, {}, no entry of its own)", escape::c_comment(j.name),
                              model::affine_text(model::evaluate(j.mimic->multiplier, model.defaults()), escape::c_comment(source.name),
                                                 model::evaluate(j.mimic->offset, model.defaults())),
                              model::traits(j.type).name, model::traits(j.type).unit);
  }
  for (std::size_t k = 0; k < model.tips.size(); ++k) {
    const model::Frame& t = model.tips[k];
    const model::Text name = t.name.empty() ? std::to_string(model.dof() + 1) : t.name;
    frame_list += fmt::format("//   {} {}, fixed in {}{}{}", k, escape::c_comment(name), escape::c_comment(model.link_name(t.link)), k == 0 ? " (F_tip's frame)" : "",
                              k + 1 < model.tips.size() ? "\n" : "");
    frame_names += (k ? ", " : "") + escape::c_string(name);
  }
  // The joints' limits as the description gives them (at the default Params), the missing as
  // infinities: -inf and inf for a position, inf for a velocity or an effort.
  std::string limits[4];
  for (unsigned k = 0; k < n; ++k) {
    const auto joint = static_cast<unsigned>(model.independent_joint(static_cast<int>(k)));
    const model::Limits& l = model.joints[joint].limits;
    const std::optional<ex>* given[4] = {&l.lower, &l.upper, &l.velocity, &l.effort};
    for (int i = 0; i < 4; ++i) {
      std::string text = i == 0 ? "-infinity" : "infinity";
      if (*given[i]) {
        double x = 0;
        try {
          x = model::evaluate(**given[i], model.defaults());
        } catch (const std::domain_error& e) {
          throw EmitError(fmt::format("generate: {} limit of joint {}", i == 0 ? "lower" : i == 1 ? "upper" : i == 2 ? "velocity" : "effort",
                                      escape::terminal(model.joints[joint].name)), e.what());
        }
        if (std::isfinite(x)) text = cpp_double(x);
      }
      limits[i] += (k ? ", " : "") + text;
    }
  }
  for (const auto& p : model.parameters) {
    const model::Text comment = parameter_comment(p);
    params += fmt::format("  S {} = S({});{}\n", p.name, cpp_double(p.value), comment.empty() ? "" : "  // " + escape::c_comment(comment));
  }
  if (!params.empty()) params.pop_back();
  std::string params_for_each, prepare_code;
  for (const auto& p : model.parameters) params_for_each += fmt::format(" f({}, {});", escape::c_string(p.name), p.name);
  if (!params_for_each.empty()) params_for_each += " ";
  {
    // PreparedOf::set: each value over the Params and the values before it.
    CodePrinter values_printer = printer;
    for (std::size_t k = 0; k < unit.values.values.size(); ++k) values_printer.spell(unit.values.values[k].target, fmt::format("values_[{}]", k));
    for (std::size_t k = 0; k < unit.values.values.size(); ++k) {
      const ir::Assignment& v = unit.values.values[k];
      require_finite(v.value, fmt::format("generate: prepare: value {}", k));
      prepare_code += fmt::format("    values_[{}] = {};\n", k, values_printer.print(v.value));
    }
    if (!prepare_code.empty()) prepare_code.pop_back();
  }
  while (!op_table.empty() && op_table.back() == '\n') op_table.pop_back();

  // The banner's M, c, C and g: with a floating base, c and g come from Newton-Euler and there is no C.
  const char* fixed_terms =
      "//   M(q) is the mass matrix ({}); c(q, qd) = C(q, qd) qd holds the\n"
      "//   Coriolis and centripetal terms, with C from the Christoffel symbols of M, so that Mdot - 2C is\n"
      "//   skew-symmetric; g(q) = dP/dq for gravity {} m/s^2 in the base frame {{0}}.";
  const char* floating_terms =
      "//   M(q) is the mass matrix ({}); c(q, qd) holds the Coriolis and\n"
      "//   centripetal terms and g(q) the gravity terms, for gravity {} m/s^2 in {{0}}\n"
      "//   (their first six entries: the wrench the base needs); no C (see the joint order below).";
  const std::map<std::string, std::string> variables{
      {"name", unit.name},
      {"title", model.description.empty() ? model.name : model.name + " (" + escape::c_comment(model.description) + ")"},
      {"version", version_text()},
      {"source", escape::c_comment(options.source)},
      {"sha256", sha256_hex(options.source_text)},
      {"command", escape::c_comment(regenerate_command(options, unit.name))},
      {"friction_term", model.has_friction() ? " + friction(qd)" : ""},
      {"tip_frame", model.tip().name.empty() ? fmt::format("{}", n + 1) : fmt::format("{}: {}", n + 1, escape::c_comment(model.tip().name))},
      {"joint_list", joint_list},
      {"frame_list", frame_list},
      {"frame_names", frame_names},
      {"num_frames", std::to_string(model.tips.size())},
      {"nq", std::to_string(model.nq())},
      {"nv", std::to_string(model.nv())},
      {"op_table", op_table},
      {"num_joints", std::to_string(n)},
      {"floating_base", model.floating_base ? "true" : "false"},
      {"has_friction", model.has_friction() ? "true" : "false"},
      {"has_forward_dynamics", has_forward_dynamics ? "true" : "false"},
      {"mass_matrix_singular", singular ? "true" : "false"},
      {"terms", fmt::format(model.floating_base ? floating_terms : fixed_terms,
                            singular ? "symmetric, singular here: see mass_matrix" : "symmetric positive definite",
                            vector3_text(model, model.gravity))},
      {"joint_names", joint_names},
      {"lower_limits", limits[0]},
      {"upper_limits", limits[1]},
      {"velocity_limits", limits[2]},
      {"effort_limits", limits[3]},
      {"params", params},
      {"params_for_each", params_for_each},
      {"num_prepared", std::to_string(unit.values.values.size())},
      {"prepare_ops", unit.values.ops().text()},
      {"prepare", prepare_code},
      {"result_structs", result_structs_text()},
      {"support", support_text()},
      {"declarations", declarations},
      {"regressor_constants", regressor_constants},
      {"definitions", definitions},
      {"contact", contact_text(unit)},
      {"velocity_parent", velocity_parent},
  };
  return render("cpp/header.hpp", embedded_template("cpp/header.hpp"), variables);
}

}  // namespace

const Backend& cpp_backend() {
  static const CppBackend b;
  return b;
}

Header generate_header(const model::Model& model, const HeaderOptions& options) { return generate(model, options, cpp_backend()); }


}  // namespace eomgen::emit
