#include "emit/cpp_header.hpp"

#include <fmt/format.h>

#include <cctype>
#include <map>
#include <optional>
#include <sstream>

#include "error.hpp"
#include "emit/cpp_printer.hpp"
#include "emit/sha256.hpp"
#include "emit/template.hpp"

#ifndef EOMGEN_VERSION
#define EOMGEN_VERSION "unknown"
#endif

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

/// qdd = M^-1 b by a straight-line LDL^T of M on the DAG: the structural zeros of M fold away.
matrix solve_ldlt(symbolic::Dag& dag, const matrix& M, const matrix& b) {
  const unsigned n = M.rows();
  matrix L(n, n), D_inv(n, 1);
  std::vector<ex> D(n);
  for (unsigned j = 0; j < n; ++j) {
    ex d = M(j, j);
    for (unsigned k = 0; k < j; ++k) d -= L(j, k) * L(j, k) * D[k];
    D[j] = dag.node(d);
    D_inv(j, 0) = dag.node(1 / D[j]);
    for (unsigned i = j + 1; i < n; ++i) {
      ex a = M(i, j);
      for (unsigned k = 0; k < j; ++k) a -= L(i, k) * L(j, k) * D[k];
      L(i, j) = dag.node(dag.node(a) * D_inv(j, 0));
    }
  }
  matrix z(n, 1), x(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    ex s = b(i, 0);
    for (unsigned k = 0; k < i; ++k) s -= L(i, k) * z(k, 0);
    z(i, 0) = dag.node(s);
  }
  for (unsigned ii = n; ii-- > 0;) {
    ex s = z(ii, 0) * D_inv(ii, 0);
    for (unsigned k = ii + 1; k < n; ++k) s -= L(k, ii) * x(k, 0);
    x(ii, 0) = dag.node(s);
  }
  return x;
}

struct RoutineSpec {
  std::string doc;                  // one line
  std::string result;               // the C++ return type
  std::vector<std::string> inputs;  // "q", "qd", "qdd", "tau", "F_tip"
};

const std::map<std::string, RoutineSpec>& specs() {
  static const std::map<std::string, RoutineSpec> s{
      {"mass_matrix", {"M(q): the mass matrix, symmetric positive definite.", "Matrix<S>", {"q"}}},
      {"coriolis_vector", {"c(q, qd) = C(q, qd) qd: Coriolis and centripetal torques.", "Vector<S>", {"q", "qd"}}},
      {"coriolis_matrix", {"C(q, qd), from the Christoffel symbols of M (Mdot - 2C skew).", "Matrix<S>", {"q", "qd"}}},
      {"gravity_vector", {"g(q) = dP/dq: the torques that hold the robot against gravity.", "Vector<S>", {"q"}}},
      {"inverse_dynamics", {"tau = M qdd + c + g + friction.", "Vector<S>", {"q", "qd", "qdd"}}},
      {"forward_dynamics", {"qdd = M^-1 (tau - c - g - friction), by a straight-line LDL^T of M.", "Vector<S>", {"q", "qd", "tau"}}},
      {"kinetic_energy", {"K(q, qd) = 1/2 qd^T M qd.", "S", {"q", "qd"}}},
      {"potential_energy", {"P(q): gravity's potential energy, zero at the base origin.", "S", {"q"}}},
      {"friction_torque", {"Viscous and Coulomb friction: viscous qd + coulomb sign(qd).", "Vector<S>", {"qd"}}},
      {"tip_wrench_torque", {"J_b(q)^T F_tip: the torques that hold the tip wrench F_tip.", "Vector<S>", {"q", "F_tip"}}},
  };
  return s;
}

std::string signature(const std::string& name, const RoutineSpec& spec, bool definition) {
  std::string args;
  const std::string unused = definition ? "[[maybe_unused]] " : "";
  for (const std::string& in : spec.inputs)
    args += unused + (in == "F_tip" ? "const Wrench<S>& " : "const Vector<S>& ") + in + ", ";
  args += unused + "const Params& p" + (definition ? "" : " = {}");
  return fmt::format("template <class S>\n{} {}({})", spec.result, name, args);
}

std::string body(const ir::Routine& r, const RoutineSpec& spec, const CppPrinter& printer) {
  std::string out;
  bool trig = false;
  for (const auto& a : r.assignments)
    if (GiNaC::is_a<GiNaC::function>(a.value)) trig = true;
  if (trig) out += "  using std::cos;\n  using std::sin;\n";
  for (const auto& a : r.assignments)
    out += fmt::format("  const S {} = {};\n", a.target.get_name(), printer.print(a.value));
  const ir::Output& o = r.outputs.at(0);
  if (spec.result == "S") return out + fmt::format("  return S({});\n", printer.print(o.at(0, 0)));
  const std::string v = o.name;
  out += fmt::format("  {} {} = {}::Zero();\n", spec.result, v, spec.result);
  for (unsigned i = 0; i < o.rows; ++i)
    for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) {
      if (o.at(i, k).is_zero()) continue;
      const std::string index = o.cols == 1 ? fmt::format("{}", i) : fmt::format("{}, {}", i, k);
      out += fmt::format("  {}({}) = {};\n", v, index, printer.print(o.at(i, k)));
    }
  if (o.symmetric)
    for (unsigned i = 0; i < o.rows; ++i)
      for (unsigned k = i + 1; k < o.cols; ++k)
        if (!o.at(i, k).is_zero()) out += fmt::format("  {}({}, {}) = {}({}, {});\n", v, k, i, v, i, k);
  return out + fmt::format("  return {};\n", v);
}

std::string vector3_text(const model::Model& model, const model::Vec3& v) {
  std::string out = "(";
  for (unsigned k = 0; k < 3; ++k)
    out += (k ? ", " : "") + model::shortest_decimal(model::evaluate(v(k, 0), model.defaults()));
  return out + ")";
}

}  // namespace

std::vector<ir::Routine> header_routines(const model::Model& model, symbolic::StructuredEquations& eq,
                                        std::vector<GiNaC::symbol>& tau_in,
                                        const std::function<void(const std::string&)>& progress) {
  const auto n = static_cast<unsigned>(model.dof());
  symbolic::Dag& dag = eq.dag;
  const bool friction = model.has_friction();
  matrix tau(n, 1), tau_ne(n, 1), h(n, 1), h_ne(n, 1), b(n, 1);
  tau_in.clear();
  for (unsigned k = 0; k < n; ++k) {
    tau_in.emplace_back("tau_in" + std::to_string(k + 1));
    const ex f = friction ? eq.friction(k, 0) : ex(0);
    tau(k, 0) = dag.node(eq.tau(k, 0) + f);
    tau_ne(k, 0) = dag.node(eq.tau_newton_euler(k, 0) + f);
    h(k, 0) = dag.node(eq.c(k, 0) + eq.g(k, 0) + f);
    h_ne(k, 0) = dag.node(eq.h_newton_euler(k, 0) + f);
  }
  // Two schedules of the same equations (Lagrange's on the DAG, and Newton-Euler): each function
  // takes the one with fewer operations.
  std::vector<ir::Routine> out;
  struct Candidate {
    ir::Output output;
    std::string schedule;
  };
  const auto add = [&](const std::string& name, std::vector<Candidate> candidates) {
    if (progress) progress(fmt::format("routine {} ({} DAG nodes)", name, dag.size()));
    std::optional<ir::Routine> best;
    for (auto& c : candidates) {
      ir::Routine r = ir::make_routine(dag, name, {std::move(c.output)});
      r.schedule = candidates.size() > 1 ? c.schedule : "";
      if (!best || r.ops().total() < best->ops().total()) best = std::move(r);
    }
    out.push_back(std::move(*best));
  };
  const std::string lagrange = "Lagrange's equations", newton_euler = "Newton-Euler";
  const auto solved = [&](const matrix& bias, const std::string& schedule) {
    for (unsigned k = 0; k < n; ++k) b(k, 0) = dag.node(tau_in[k] - bias(k, 0));
    return Candidate{ir::matrix_output("qdd", solve_ldlt(dag, eq.M, b)), "c + g: " + schedule};
  };
  add("mass_matrix", {{ir::matrix_output("M", eq.M, true), ""}});
  add("coriolis_vector", {{ir::matrix_output("c", eq.c), lagrange}, {ir::matrix_output("c", eq.c_newton_euler), newton_euler}});
  add("coriolis_matrix", {{ir::matrix_output("C", eq.C), ""}});
  add("gravity_vector", {{ir::matrix_output("g", eq.g), lagrange}, {ir::matrix_output("g", eq.g_newton_euler), newton_euler}});
  add("inverse_dynamics", {{ir::matrix_output("tau", tau), lagrange}, {ir::matrix_output("tau", tau_ne), newton_euler}});
  add("forward_dynamics", {solved(h, lagrange), solved(h_ne, newton_euler)});
  add("kinetic_energy", {{ir::scalar_output("K", eq.K), ""}});
  add("potential_energy", {{ir::scalar_output("P", eq.P), ""}});
  add("friction_torque", {{ir::matrix_output("tau_f", eq.friction), ""}});
  add("tip_wrench_torque", {{ir::matrix_output("tau_tip", eq.tip), ""}});
  return out;
}

namespace {

/// `s` with control characters as \xHH, so that it stays on its comment line.
std::string printable(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) out += fmt::format("\\x{:02x}", static_cast<unsigned char>(ch));
    else out += ch;
  }
  return out;
}

/// `s` as one word of a POSIX shell command: as is when it holds nothing the shell interprets,
/// else in single quotes ($'...' with \xHH escapes when it holds control characters).
std::string shell_word(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                       "0123456789_./:=+-,@%") == std::string::npos;
  if (plain) return s;
  if (printable(s) != s) {
    std::string out = "$'";
    for (const char ch : s) out += (ch == '\'' || ch == '\\') ? std::string("\\") + ch : printable(std::string(1, ch));
    return out + "'";
  }
  std::string out = "'";
  for (const char ch : s) out += (ch == '\'' ? std::string("'\\''") : std::string(1, ch));
  return out + "'";
}

/// The banner's "regenerate with" command: every option that changes the header, -o left as DIR.
std::string regenerate_command(const HeaderOptions& options, const std::string& name) {
  std::string command = "eomgen generate " + shell_word(options.source);
  for (const std::string& a : options.arguments) command += " " + shell_word(a);
  return command + " --name " + name + " -o DIR";
}

}  // namespace

Header generate_header(const model::Model& model, const HeaderOptions& options) {
  Header header;
  header.name = options.name.empty() ? model.name : options.name;
  if (options.progress) options.progress(fmt::format("deriving the structured form ({} joints)", model.dof()));
  symbolic::StructuredEquations eq = symbolic::derive_structured(model);
  std::vector<GiNaC::symbol> tau_in;
  const std::vector<ir::Routine> routines = header_routines(model, eq, tau_in, options.progress);
  if (options.progress) options.progress("printing the header");
  const auto n = static_cast<unsigned>(model.dof());

  std::map<ex, std::string, GiNaC::ex_is_less> spellings;
  for (unsigned k = 0; k < n; ++k) {
    const auto& j = model.joints[k];
    spellings[j.q] = fmt::format("q[{}]", k);
    spellings[j.qd] = fmt::format("qd[{}]", k);
    spellings[j.qdd] = fmt::format("qdd[{}]", k);
  }
  for (const auto& p : model.parameters) spellings[p.symbol] = "p." + p.name;
  for (unsigned k = 0; k < 6; ++k) spellings[eq.F_tip[k]] = fmt::format("F_tip[{}]", k);
  for (unsigned k = 0; k < n; ++k) spellings[tau_in[k]] = fmt::format("tau[{}]", k);
  const CppPrinter printer(spellings);

  std::string declarations, definitions, op_table;
  for (const auto& r : routines) {
    const RoutineSpec& spec = specs().at(r.name);
    const ir::OpCount ops = r.ops();
    header.stats.push_back({r.name, ops});
    // "tau = M qdd + c + g + friction (Newton-Euler on the DAG)."
    std::string doc = spec.doc;
    if (!r.schedule.empty()) doc = doc.substr(0, doc.size() - 1) + " (" + r.schedule + " on the DAG).";
    declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", doc, ops.text(), signature(r.name, spec, false));
    definitions += fmt::format("{} {{\n{}}}\n\n", signature(r.name, spec, true), body(r, spec, printer));
    op_table += fmt::format("//   {:<18} {}\n", r.name, ops.text());
  }
  while (!declarations.empty() && declarations.back() == '\n') declarations.pop_back();

  std::string joint_list, joint_names, params;
  for (unsigned k = 0; k < n; ++k) {
    const auto& j = model.joints[k];
    joint_list += fmt::format("//   q[{}] {} ({}){}", k, j.name, j.type == model::JointType::revolute ? "revolute, rad" : "prismatic, m",
                              k + 1 < n ? "\n" : "");
    joint_names += fmt::format("{}\"{}\"", k ? ", " : "", j.name);
  }
  for (const auto& p : model.parameters) {
    std::string comment = p.unit;
    if (!p.description.empty()) comment += (comment.empty() ? "" : ": ") + p.description;
    params += fmt::format("  double {} = {};{}\n", p.name, cpp_double(p.value), comment.empty() ? "" : "  // " + comment);
  }
  if (!params.empty()) params.pop_back();
  while (!op_table.empty() && op_table.back() == '\n') op_table.pop_back();

  const std::map<std::string, std::string> variables{
      {"name", header.name},
      {"title", model.description.empty() ? model.name : model.name + " (" + model.description + ")"},
      {"version", EOMGEN_VERSION},
      {"source", printable(options.source)},
      {"sha256", sha256_hex(options.source_text)},
      {"command", regenerate_command(options, header.name)},
      {"friction_term", model.has_friction() ? " + friction(qd)" : ""},
      {"gravity", vector3_text(model, model.gravity)},
      {"tip_frame", model.tip_name.empty() ? fmt::format("{}", n + 1) : fmt::format("{}: {}", n + 1, model.tip_name)},
      {"joint_list", joint_list},
      {"op_table", op_table},
      {"dof", std::to_string(n)},
      {"has_friction", model.has_friction() ? "true" : "false"},
      {"joint_names", joint_names},
      {"params", params},
      {"declarations", declarations},
      {"definitions", definitions},
  };
  header.text = render("header.hpp", embedded_template("header.hpp"), variables);
  return header;
}

std::string stats_text(const Header& header) {
  std::string out = header.name + ": operations per call\n";
  for (const auto& s : header.stats) out += fmt::format("  {:<18} {:>6} ops  ({})\n", s.name, s.ops.total(), s.ops.text());
  return out;
}

}  // namespace eomgen::emit
