#include "emit/cpp_header.hpp"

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
#include "emit/cpp_printer.hpp"
#include "emit/escape.hpp"
#include "emit/sha256.hpp"
#include "emit/template.hpp"
#include "symbolic/newton_euler.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/solve.hpp"

#ifndef EOMGEN_VERSION
#define EOMGEN_VERSION "unknown"
#endif

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

/// Adds output `output`'s entries (r, k) as lane lanes[k] of row of[r], where that lane is within
/// the row (the others are zero); `lower`: only k <= r, a symmetric output's (mirrored as written).
void add_lane_entries(ir::Rows& rows, std::size_t output, const std::vector<int>& of, const std::vector<unsigned>& lanes,
                      bool lower = false) {
  for (unsigned r = 0; r < of.size(); ++r) {
    if (of[r] < 0) continue;
    const unsigned width = rows.rows[static_cast<std::size_t>(of[r])].width;
    for (unsigned k = 0; k < (lower ? r + 1 : lanes.size()); ++k)
      if (lanes[k] < width) rows.entries.push_back({output, r, k, of[r], lanes[k]});
  }
}

/// "joint joint2 (link2 has no mass)", "joints j5, j6 (wrist_3, tool have no mass)", or, where the
/// links have mass, "joint j3 (the links it moves have no inertia about its axis)".
model::Text singular_text(const model::Model& model, const std::vector<int>& joints) {
  model::Text massless;
  int n_massless = 0;
  model::Text names = joints.size() > 1 ? "joints " : "joint ";
  for (std::size_t k = 0; k < joints.size(); ++k) names += (k ? ", " : "") + model.joints[joints[k]].name;
  for (const int j : model.subtree(joints.front()))
    if (const auto bodies = model.joints[j].bodies();
        std::all_of(bodies.begin(), bodies.end(), [&](const model::Body& b) { return model::evaluate(b.mass, model.defaults()) == 0; }))
      massless += (n_massless++ ? ", " : "") + model.joints[j].link_name;
  if (n_massless == 0)
    return names + fmt::format(" (the links {} moves have no inertia about {} axis)", joints.size() > 1 ? "they" : "it",
                               joints.size() > 1 ? "their" : "its");
  return names + " (" + massless + (n_massless > 1 ? " have" : " has") + " no mass)";
}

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
  }
  throw std::logic_error("input_kind: not an ir::Input");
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
  return fmt::format("template <{}>\n{} {}({})", parameters, spec.result, name, args);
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

std::string statements(const ir::Routine& r, const ir::Signature& spec, const CppPrinter& printer);

/// The routine's code, after `using std::cos;` (and sin, sqrt, abs) where it calls them, so that a
/// float or autodiff argument finds its overload and not the C library's double one.
std::string body(const ir::Routine& r, const ir::Signature& spec, const CppPrinter& printer) {
  const std::string code = statements(r, spec, printer);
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

std::string statements(const ir::Routine& r, const ir::Signature& spec, const CppPrinter& printer) {
  std::string out;
  // No inf or nan in a header: each entry is checked, named by function and entry.
  const auto print = [&](const ex& e, const std::string& entry) {
    require_finite(e, fmt::format("generate: {}: {}", r.name, entry));
    return printer.print(e);
  };
  const auto trig_of = [](const ex& e, const char* name) {
    return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == name;
  };
  const bool scalar = spec.result == "S";
  const unsigned nv = r.outputs.at(0).rows;  // every routine's first output has nv rows (a tip pose's 4: unused)
  // In a routine of over 2000 operations, each output entry is written as soon as the last
  // assignment it reads is made, not all at the end: the temporaries then live no longer than
  // they are needed (clang++ kept hundreds of them live in the iiwa's derivatives: 770 ns, 322
  // written as they are ready). A small routine's entries stay at the end, where the stores of
  // its result are together (its mass_matrix was 2-7% slower interleaved). `after[k]`: the
  // entries that assignment k completes; those that read none are written first.
  const bool interleaved = r.ops().total() > 2000;
  std::unordered_map<ex, std::size_t> position;
  for (std::size_t k = 0; k < r.assignments.size(); ++k)
    position.emplace(r.assignments[k].target, interleaved ? k + 1 : r.assignments.size());
  std::vector<std::string> after(r.assignments.size() + 1);
  // The position after which everything e reads is assigned.
  const auto ready_after = [&](const ex& e) {
    std::size_t ready = 0;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it))
        if (const auto at = position.find(*it); at != position.end()) ready = std::max(ready, at->second);
    return ready;
  };
  std::string declarations, names, mirrors;
  // Entries a row's lane gives: that lane plus the entry's own expression, written with the row.
  std::set<std::tuple<std::size_t, unsigned, unsigned>> from_rows;
  for (const ir::Rows::Entry& e : r.rows.entries)
    if (r.outputs.at(e.output).symmetric)
      from_rows.insert({e.output, std::min(e.r, e.k), std::max(e.r, e.k)});
    else
      from_rows.insert({e.output, e.r, e.k});
  if (!scalar)
    for (const ir::Output& o : r.outputs) {
      const std::string& v = o.name;
      // A single output is the result type; a struct's members are nv x nv, nv x 1, or spelled out.
      const std::string type = r.outputs.size() == 1 ? spec.result
                               : o.cols == 1                ? "Vector<S>"
                               : o.rows == nv && o.cols == nv ? "Matrix<S>"
                                                              : fmt::format("Eigen::Matrix<S, {}, {}>", o.rows, o.cols);
      // Several outputs are the result's members, written in place (returning {M, h} copied them).
      if (r.outputs.size() == 1)
        declarations += fmt::format("  {} {} = {}::Zero();\n", type, v, type);
      else
        declarations += fmt::format("{}  auto& {} = result.{};\n  {}.setZero();\n", declarations.empty() ? "  " + spec.result + " result;\n" : "", v, v, v);
      for (unsigned i = 0; i < o.rows; ++i)
        for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) {
          const ex& e = o.at(i, k);
          if (e.is_zero() || from_rows.count({static_cast<std::size_t>(&o - r.outputs.data()), i, k})) continue;
          const std::size_t ready = ready_after(e);
          const std::string index = o.cols == 1 ? fmt::format("{}", i) : fmt::format("{}, {}", i, k);
          after[ready] += fmt::format("  {}({}) = {};\n", v, index, print(e, fmt::format("{}({})", v, index)));
        }
      if (o.symmetric)
        for (unsigned i = 0; i < o.rows; ++i)
          for (unsigned k = i + 1; k < o.cols; ++k)
            if (!o.at(i, k).is_zero()) mirrors += fmt::format("  {}({}, {}) = {}({}, {});\n", v, k, i, v, i, k);
      names += (names.empty() ? "" : ", ") + v;
    }
  // Tangent rows (ir::Rows): row k is a detail::Row of its width, made where its last
  // coefficient and source are ready; an entry that is one of its lanes is written after it.
  std::vector<std::size_t> row_ready(r.rows.rows.size(), 0);
  std::vector<std::vector<const ir::Rows::Entry*>> row_entries(r.rows.rows.size());
  for (const ir::Rows::Entry& e : r.rows.entries) row_entries[static_cast<std::size_t>(e.row)].push_back(&e);
  for (std::size_t k = 0; k < r.rows.rows.size(); ++k) {
    const auto& row = r.rows.rows[k];
    std::size_t ready = 0;
    for (const auto& [c, source] : row.terms) ready = std::max({ready, ready_after(c), row_ready[static_cast<std::size_t>(source)]});
    for (const auto& [c, lane] : row.lanes) ready = std::max(ready, ready_after(c));
    row_ready[k] = ready;
    for (const ir::Rows::Entry* e : row_entries[k]) ready = std::max(ready, ready_after(r.outputs.at(e->output).at(e->r, e->k)));
    const std::string name = fmt::format("row{}", k);
    // An S: a positive number prints as one (S(0.5)); anything else is made one.
    const auto as_scalar = [&](const ex& c) {
      const std::string text = print(c, name);
      return GiNaC::is_a<GiNaC::numeric>(c) && c.info(GiNaC::info_flags::positive) ? text : "S(" + text + ")";
    };
    // The first term sets the row (its widest, so that fewer lanes are zeroed), the others add.
    std::size_t first = 0;
    for (std::size_t t = 0; t < row.terms.size(); ++t)
      if (r.rows.rows[static_cast<std::size_t>(row.terms[t].second)].width >
          r.rows.rows[static_cast<std::size_t>(row.terms[first].second)].width)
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
    for (const ir::Rows::Entry* e : row_entries[k]) {
      const ir::Output& o = r.outputs.at(e->output);
      // A symmetric output's entry and its mirror, the upper one first.
      const unsigned i = o.symmetric ? std::min(e->r, e->k) : e->r, j = o.symmetric ? std::max(e->r, e->k) : e->k;
      const ex& plus = o.at(i, j);
      code += fmt::format("  {}({}, {}) = {}.v[{}]{};\n", o.name, i, j, name, e->lane,
                          plus.is_zero() ? "" : " + " + print(plus, fmt::format("{}({}, {})", o.name, i, j)));
      if (o.symmetric && i != j) code += fmt::format("  {}({}, {}) = {}.v[{}];\n", o.name, j, i, name, e->lane);
    }
    after[ready] += code;
  }
  out += declarations + after[0];
  // The sines and cosines come first (ir::make_routine). A joint's sin and cos, one after the
  // other, are a pair: two or more pairs are one call that computes them side by side, one pair
  // one call (clang++ does not fuse sin and cos itself); a lone sin or cos is a statement.
  std::size_t trig_end = 0;
  while (trig_end < r.assignments.size() &&
         (trig_of(r.assignments[trig_end].value, "sin") || trig_of(r.assignments[trig_end].value, "cos")))
    ++trig_end;
  std::vector<std::size_t> pairs;
  std::string lone;
  for (std::size_t k = 0; k < trig_end; ++k) {
    const auto& a = r.assignments[k];
    require_finite(a.value, fmt::format("generate: {}: {}", r.name, a.target.get_name()));
    if (k + 1 < trig_end && trig_of(a.value, "sin") && trig_of(r.assignments[k + 1].value, "cos") &&
        a.value.op(0).is_equal(r.assignments[k + 1].value.op(0))) {
      pairs.push_back(k++);
      continue;
    }
    lone += fmt::format("  const S {} = {};\n", a.target.get_name(), printer.print(a.value));
  }
  const auto sine = [&](std::size_t k) { return r.assignments[k].target.get_name(); };
  const auto cosine = [&](std::size_t k) { return r.assignments[k + 1].target.get_name(); };
  const auto angle = [&](std::size_t k) { return printer.print(r.assignments[k].value.op(0)); };
  if (pairs.size() == 1) {
    out += fmt::format("  S {0}, {1};\n  detail::sin_cos(S({2}), {0}, {1});\n", sine(pairs[0]), cosine(pairs[0]), angle(pairs[0]));
  } else if (!pairs.empty()) {
    std::string angles;
    for (const std::size_t k : pairs) angles += (angles.empty() ? "S(" : ", S(") + angle(k) + ")";
    out += fmt::format("  const S angles[{0}] = {{{1}}};\n  S sines[{0}], cosines[{0}];\n  detail::sin_cos(angles, sines, cosines);\n",
                       pairs.size(), angles);
    for (std::size_t j = 0; j < pairs.size(); ++j)
      out += fmt::format("  const S {} = sines[{}], {} = cosines[{}];\n", sine(pairs[j]), j, cosine(pairs[j]), j);
  }
  out += lone;
  for (std::size_t k = 1; k <= trig_end; ++k) out += after[k];
  for (std::size_t k = trig_end; k < r.assignments.size(); ++k) {
    const auto& a = r.assignments[k];
    out += fmt::format("  const S {} = {};\n", a.target.get_name(), print(a.value, a.target.get_name())) + after[k + 1];
  }
  if (scalar) return out + fmt::format("  return S({});\n", print(r.outputs.at(0).at(0, 0), r.outputs.at(0).name));
  out += mirrors;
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

model::Text parameter_comment(const model::Parameter& p) {
  if (p.description.empty()) return p.unit;
  return p.unit.empty() ? p.description : p.unit + ": " + p.description;
}

model::Text undefined_reason(const std::string& function, const std::optional<Singularity>& singular) {
  if (ir::signature(function).defined_if == ir::Defined::fixed_base)
    return "a floating base's velocities are quasi-velocities, for which M has no Christoffel symbols; coriolis_vector gives c";
  return "M is singular in " + (singular ? singular->text : model::Text("a joint whose pivot in its LDL^T is zero")) +
         " for any Params; give those links mass and inertia, or the joints an armature";
}

std::optional<Singularity> find_singularity(const model::Model& model, const symbolic::StructuredEquations& eq) {
  const auto n = static_cast<unsigned>(model.nv());
  const int ov = model.nv() - model.coordinates();
  if (model.dof() == 0) return std::nullopt;
  std::vector<ex> M_entries;
  for (unsigned r = 0; r < n; ++r)
    for (unsigned k = 0; k < n; ++k) M_entries.push_back(eq.M(r, k));
  Singularity s;
  // The pivots' velocity entries as joints: a floating base's six pivots vanish only for a robot
  // without mass, which the joints' entries then show too.
  for (const int k : symbolic::singular_pivots(eq.dag, M_entries, n, model, model.defaults()))
    if (k >= ov) s.joints.push_back(model.independent_joint(k - ov));
  if (s.joints.empty()) return std::nullopt;
  // Singular at other parameter values too (each moved off its default)? Then it is structural.
  GiNaC::exmap moved;
  for (const auto& p : model.parameters) moved[p.symbol] = p.value == 0 ? 0.71 : 1.37 * p.value;
  s.every_parameter = model.parameters.empty() || !singular_pivots(eq.dag, M_entries, n, model, moved).empty();
  s.text = singular_text(model, s.joints);
  return s;
}

std::set<std::string> parse_functions(const std::string& text) {
  const auto& table = ir::header_signatures();
  std::set<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (std::none_of(table.begin(), table.end(), [&](const ir::Signature& s) { return s.name == item; })) {
      std::string known;
      for (const ir::Signature& s : table) known += (known.empty() ? "" : ", ") + s.name;
      throw UsageError("--functions", fmt::format("expected names of the header's functions separated by commas ({}), found '{}'",
                                                  known, item));
    }
    out.insert(item);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::vector<HeaderFunction> header_functions(const std::vector<ir::Routine>& routines, const std::optional<Singularity>& singular,
                                             const std::optional<std::set<std::string>>& selection) {
  std::vector<HeaderFunction> out;
  for (const ir::Signature& s : ir::header_signatures()) {
    if (selection && !selection->count(s.name)) continue;
    HeaderFunction f{&s, {}, ""};
    for (const ir::Routine& r : routines)
      if (r.name == s.name) f.routines.push_back(&r);
    if (f.routines.empty()) {
      // Only a function defined under a condition can be missing: any other is a bug.
      if (s.defined_if == ir::Defined::always) throw std::logic_error("header_functions: no routine for " + s.name);
      f.reason = undefined_reason(s.name, singular);
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<ir::Routine> header_routines(const model::Model& model, symbolic::StructuredEquations& eq,
                                        std::vector<GiNaC::symbol>& tau_in,
                                        const std::function<void(const std::string&)>& progress,
                                        bool forward_dynamics, bool tangent_rows,
                                        const std::optional<std::set<std::string>>& selection) {
  const auto wanted = [&](std::initializer_list<const char*> names) {
    return !selection || std::any_of(names.begin(), names.end(), [&](const char* name) { return selection->count(name) > 0; });
  };
  const auto n = static_cast<unsigned>(model.nv());
  const unsigned ov = n - static_cast<unsigned>(model.coordinates());                   // a floating base's velocity entries
  const unsigned oq = static_cast<unsigned>(model.nq()) - static_cast<unsigned>(model.coordinates());  // and configuration entries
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
    std::vector<ir::Output> outputs;
    ir::Rows rows;
    std::string schedule;
    Candidate(ir::Output o, std::string s) : outputs{std::move(o)}, schedule(std::move(s)) {}
    Candidate(std::vector<ir::Output> o, std::string s) : outputs(std::move(o)), schedule(std::move(s)) {}
    Candidate(std::vector<ir::Output> o, ir::Rows r, std::string s) : outputs(std::move(o)), rows(std::move(r)), schedule(std::move(s)) {}
  };
  const auto add = [&](const std::string& name, std::vector<Candidate> candidates) {
    if (!wanted({name.c_str()})) return;
    if (progress) progress(fmt::format("routine {} ({} DAG nodes)", name, dag.size()));
    std::optional<ir::Routine> best;
    int best_ops = 0;
    for (auto& c : candidates) {
      ir::Routine r = ir::make_routine(dag, name, std::move(c.outputs), std::move(c.rows));
      r.schedule = candidates.size() > 1 ? c.schedule : "";
      const int ops = candidates.size() > 1 ? r.ops().total() : 0;
      if (!best || ops < best_ops) best = std::move(r), best_ops = ops;
    }
    best->signature = &ir::signature(name);
    out.push_back(std::move(*best));
  };
  const std::string lagrange = "Lagrange's equations", newton_euler = "Newton-Euler";
  // A floating base: Newton-Euler alone (see StructuredEquations).
  const auto schedules = [&](Candidate by_lagrange, Candidate by_newton_euler) {
    if (model.floating_base) return std::vector<Candidate>{std::move(by_newton_euler)};
    return std::vector<Candidate>{std::move(by_lagrange), std::move(by_newton_euler)};
  };
  // M twice: the Hessian of K in qd (Lagrange's), and d tau/d qdd of Newton-Euler's tau, which
  // shares the transforms with Newton-Euler's h (dynamics_terms, forward dynamics).
  matrix M_ne(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned k = r; k < n; ++k) M_ne(r, k) = M_ne(k, r) = dag.diff(eq.tau_newton_euler(r, 0), eq.qdd[k]);
  // x = M^-1 rhs by the straight-line factorization (a tree's without fill-in); nothing when a
  // pivot folds to zero, which depends on M alone.
  const auto solve = [&](const matrix& M, const matrix& rhs) {
    return model.is_chain() ? symbolic::solve_ldlt(dag, M, rhs) : symbolic::solve_tree(dag, M, rhs);
  };
  const matrix& M_crb = eq.M_composite;
  const std::string composite = "composite rigid bodies", crb_ne = "M: " + composite + ", c + g: " + newton_euler;
  const auto solved_by = [&](const matrix& M, const matrix& bias, const std::string& schedule) {
    for (unsigned k = 0; k < n; ++k) b(k, 0) = dag.node(tau_in[k] - bias(k, 0));
    std::optional<matrix> qdd = solve(M, b);
    return qdd ? std::optional<Candidate>(Candidate{ir::matrix_output("qdd", *qdd), schedule}) : std::nullopt;
  };
  const auto solved = [&](const matrix& bias, const std::string& schedule) {
    return solved_by(schedule == newton_euler ? M_ne : eq.M, bias, "M, c + g: " + schedule);
  };
  // Tangent programs are tried without elimination and with a few slacks (Dag::TangentOptions).
  const std::vector<symbolic::Dag::TangentOptions> tangent_options = {{false, 0, 1}, {true, 0, 1}, {true, 10, 1}, {true, 20, 1}};
  // M (and h) as rows, for the C++ header of a fixed base: Newton-Euler's tau = M qdd + h as rows
  // of lanes qdd_1, ..., qdd_n, column k of M in qdd_k's lane; with h, lanes (1, qdd_1, ...,
  // qdd_n), h in lane 0 (TangentOptions::affine). The velocities and the bias terms stay scalars;
  // the accelerations and forces, linear in qdd, are rows, h riding along in lane 0. Each tau_k's
  // row keeps only the lanes up to qdd_k's: h_k and M(r, k) for r <= k, the rest being M's
  // symmetry.
  const auto by_rows = [&](bool with_h) {
    std::vector<Candidate> candidates;
    if (!tangent_rows || model.floating_base) return candidates;
    // Friction is added to h's entries, not carried in lane 0: tau's rows are then the moments'
    // own rows, not copies of them with a lane added.
    std::vector<ex> ys;
    matrix friction_of(n, 1);
    for (unsigned k = 0; k < n; ++k) {
      ys.push_back(eq.tau_newton_euler(k, 0));
      if (friction) friction_of(k, 0) = eq.friction(k, 0);
    }
    for (symbolic::Dag::TangentOptions options : tangent_options) {
      options.group = 4, options.affine = with_h;
      symbolic::Dag::TangentProgram program = dag.tangent_program(ys, eq.qdd, options);
      std::vector<unsigned> lanes;
      for (unsigned k = 0; k < n; ++k) lanes.push_back(program.lane[k] + 1);
      program.narrow(lanes, options.group);
      ir::Rows rows{program.rows, {}};
      if (with_h) add_lane_entries(rows, 1, program.outputs, {0});
      add_lane_entries(rows, 0, program.outputs, program.lane, true);
      std::vector<ir::Output> outputs{ir::matrix_output("M", matrix(n, n), true)};
      if (with_h) outputs.push_back(ir::matrix_output("h", friction_of));
      const std::string schedule = (with_h ? "M, h: " : "M: ") + newton_euler + (with_h ? " as rows of (1, qdd)" : " as rows of qdd");
      candidates.emplace_back(std::move(outputs), std::move(rows), options.eliminate ? schedule : schedule + ", forward mode");
    }
    return candidates;
  };
  std::vector<Candidate> masses = {{ir::matrix_output("M", eq.M, true), lagrange},
                                   {ir::matrix_output("M", M_ne, true), newton_euler},
                                   {ir::matrix_output("M", M_crb, true), composite}};
  if (wanted({"mass_matrix"}))
    for (Candidate& c : by_rows(false)) masses.push_back(std::move(c));
  add("mass_matrix", std::move(masses));
  add("coriolis_vector", schedules({ir::matrix_output("c", eq.c), lagrange}, {ir::matrix_output("c", eq.c_newton_euler), newton_euler}));
  if (eq.has_coriolis_matrix && wanted({"coriolis_matrix"})) {
    // C twice: the Christoffel sum as 1/2 d c/d qd (Lagrange's c), and, the same matrix, from
    // C + C^T = Mdot and C - C^T = N - N^T with N = d (M qd)/d q: C = (Mdot + N - N^T) / 2, Mdot
    // one time derivative of the composite-rigid-body M and M qd Newton-Euler's tau at qd = 0,
    // qdd = qd less g (the momentum, O(n)), so O(n^2) operations for both (the UR5's 2084
    // against 3590 for the first, chain12's 12322 against 20869).
    GiNaC::exmap momentum_at;
    for (unsigned k = 0; k < n; ++k) momentum_at[eq.qd[k]] = 0, momentum_at[eq.qdd[k]] = eq.qd[k];
    std::vector<ex> tau_at;
    for (unsigned k = 0; k < n; ++k) tau_at.push_back(eq.tau_newton_euler(k, 0));
    const std::vector<ex> tau_momentum = dag.substitute(tau_at, momentum_at);
    std::vector<ex> momentum(n);
    for (unsigned k = 0; k < n; ++k) momentum[k] = dag.node(tau_momentum[k] - eq.g_newton_euler(k, 0));
    matrix N(n, n), C(n, n);
    for (unsigned r = 0; r < n; ++r)
      for (unsigned k = 0; k < n; ++k) N(r, k) = dag.diff(momentum[r], eq.q[k]);
    for (unsigned r = 0; r < n; ++r)
      for (unsigned k = 0; k < n; ++k)
        C(r, k) = dag.node((dag.time_derivative(M_crb(r, k)) + N(r, k) - N(k, r)) / 2);
    std::vector<Candidate> coriolis = {{ir::matrix_output("C", eq.C), "1/2 d c/d qd"},
                                       {ir::matrix_output("C", C), "(Mdot + N - N^T)/2, N = d (M qd)/d q"}};
    if (tangent_rows && !model.floating_base) {
      // And 1/2 d c/d qd of Newton-Euler's c as rows of lanes qd_1, ..., qd_n (as the derivatives).
      std::vector<ex> half;
      for (unsigned k = 0; k < n; ++k) half.push_back(dag.node(eq.c_newton_euler(k, 0) / 2));
      for (symbolic::Dag::TangentOptions options : tangent_options) {
        options.group = 4;
        const symbolic::Dag::TangentProgram program = dag.tangent_program(half, eq.qd, options);
        ir::Rows rows{program.rows, {}};
        add_lane_entries(rows, 0, program.outputs, program.lane);
        coriolis.emplace_back(std::vector<ir::Output>{ir::matrix_output("C", matrix(n, n))}, std::move(rows),
                              "1/2 d c/d qd of Newton-Euler's c, as rows" + std::string(options.eliminate ? "" : ", forward mode"));
      }
    }
    add("coriolis_matrix", std::move(coriolis));
  }
  add("gravity_vector", schedules({ir::matrix_output("g", eq.g), lagrange}, {ir::matrix_output("g", eq.g_newton_euler), newton_euler}));
  add("inverse_dynamics", schedules({ir::matrix_output("tau", tau), lagrange}, {ir::matrix_output("tau", tau_ne), newton_euler}));
  if (forward_dynamics && wanted({"forward_dynamics"})) {
    std::optional<Candidate> by_newton_euler = solved(h_ne, newton_euler);
    std::optional<Candidate> by_lagrange = model.floating_base ? by_newton_euler : solved(h, lagrange);
    std::optional<Candidate> by_composite = solved_by(M_crb, h_ne, crb_ne);
    if (by_lagrange && by_newton_euler && by_composite) {
      std::vector<Candidate> candidates = schedules(std::move(*by_lagrange), std::move(*by_newton_euler));
      candidates.push_back(std::move(*by_composite));
      add("forward_dynamics", std::move(candidates));
    }
  }
  add("kinetic_energy", {{ir::scalar_output("K", eq.K), ""}});
  add("potential_energy", {{ir::scalar_output("P", eq.P), ""}});
  add("friction_torque", {{ir::matrix_output("tau_f", eq.friction), ""}});
  for (const matrix& tip : eq.tip) add("tip_wrench_torque", {{ir::matrix_output("tau_tip", tip), ""}});

  // h = c + g (+ friction) alone, and with M from one routine (the kinematics shared).
  add("nonlinear_effects", schedules({ir::matrix_output("h", h), lagrange}, {ir::matrix_output("h", h_ne), newton_euler}));
  std::vector<Candidate> terms = {{{ir::matrix_output("M", eq.M, true), ir::matrix_output("h", h)}, lagrange},
                                  {{ir::matrix_output("M", eq.M, true), ir::matrix_output("h", h_ne)}, "M: " + lagrange + ", h: " + newton_euler},
                                  {{ir::matrix_output("M", M_ne, true), ir::matrix_output("h", h_ne)}, newton_euler},
                                  {{ir::matrix_output("M", M_crb, true), ir::matrix_output("h", h_ne)}, "M: " + composite + ", h: " + newton_euler}};
  if (wanted({"dynamics_terms"}))
    for (Candidate& c : by_rows(true)) terms.push_back(std::move(c));
  add("dynamics_terms", std::move(terms));
  const bool derivatives = wanted({"inverse_dynamics_derivatives", "forward_dynamics_derivatives"});

  // The derivatives of tau (without friction's sign term, whose derivative is zero where it is
  // defined) on the DAG: d tau/d q_k, d tau/d qd_k. A floating base's columns are in its tangent
  // space, (dtheta, dp) in {b} as its twist: tau depends on its pose only through gravity in {b},
  // g_b = R_0b^T g, whose rate for a rotation dtheta is g_b x dtheta, and enters tau as -g_b next
  // to the base's linear acceleration, so d tau/d theta = -dtau/dvd_b [g_b]_x.
  //
  // The joints' columns are the tangents of Dag::tangent_program (forward mode after vertex
  // elimination), tried with a few slacks and without elimination, the one with the fewest
  // operations kept. For the C++ header of a fixed base (`tangent_rows`) they stay rows of lanes,
  // computed four lanes at a time; otherwise the rows are expanded lane by lane into nodes.
  //
  // The viscous friction is differentiated with the rest: tau + viscous qd (its sign term left
  // out).
  const auto with_viscous = [&](const matrix& t) {
    std::vector<ex> ys;
    for (unsigned r = 0; r < n; ++r) ys.push_back(t(r, 0));
    for (int j = 0; j < model.dof(); ++j) {
      // A coupled joint's viscous torque a viscous (a qd) in its coordinate's row.
      const auto u = static_cast<unsigned>(model.coordinate(j)) + ov;
      const ex a = model.multiplier(j);
      ys[u] = dag.node(ys[u] + a * a * model.joints[static_cast<unsigned>(j)].viscous * eq.qd[u]);
    }
    return ys;
  };
  const std::vector<ex> ys_ne = with_viscous(eq.tau_newton_euler);
  std::vector<GiNaC::symbol> xs;
  for (unsigned k = 0; k < n; ++k) xs.push_back(eq.qd[k]);
  for (unsigned k = ov; k < n; ++k) xs.push_back(eq.q[k - ov + oq]);
  const auto tau_derivatives = [&](const matrix& t) {
    const std::vector<ex> ys = with_viscous(t);
    std::optional<std::pair<matrix, matrix>> best;
    int best_ops = 0;
    for (const symbolic::Dag::TangentOptions& options : tangent_options) {
      const std::vector<std::vector<ex>> J = dag.jacobian(ys, xs, options);
      matrix dq(n, n), dqd(n, n);
      for (unsigned r = 0; r < n; ++r) {
        for (unsigned k = 0; k < n; ++k) dqd(r, k) = J[r][k];
        for (unsigned k = ov; k < n; ++k) dq(r, k) = J[r][n + k - ov];
      }
      const int ops = ir::make_routine(dag, "derivatives", {ir::matrix_output("dq", dq), ir::matrix_output("dqd", dqd)}).ops().total();
      if (!best || ops < best_ops) best = std::pair{dq, dqd}, best_ops = ops;
    }
    auto [dq, dqd] = *best;
    for (unsigned r = 0; r < n; ++r) {
      if (model.floating_base) {
        const matrix& gb = eq.gravity_base;
        const matrix dvd = model::vec3(dag.diff(t(r, 0), eq.qdd[3]), dag.diff(t(r, 0), eq.qdd[4]), dag.diff(t(r, 0), eq.qdd[5]));
        // [g_b]_x e_k for k = x, y, z.
        const matrix columns[3] = {model::vec3(0, gb(2, 0), -gb(1, 0)), model::vec3(-gb(2, 0), 0, gb(0, 0)),
                                   model::vec3(gb(1, 0), -gb(0, 0), 0)};
        for (unsigned k = 0; k < 3; ++k) dq(r, k) = dag.node(-symbolic::detail::dot(dvd, columns[k]));
      }
    }
    return std::pair{dq, dqd};
  };
  // Newton-Euler's tau as rows: the program with the fewest operations.
  std::optional<symbolic::Dag::TangentProgram> tau_rows;
  // The rows with the entries (r, k) of d/d q (output 0) and d/d qd (output 1) as lanes of row
  // of[r]: those within its width (the others are zero).
  const auto as_rows = [&](const std::vector<symbolic::Dag::TangentProgram::Row>& rows, const std::vector<int>& of,
                           const std::vector<unsigned>& lane) {
    ir::Rows with{rows, {}};
    add_lane_entries(with, 1, of, {lane.begin(), lane.begin() + n});
    add_lane_entries(with, 0, of, {lane.begin() + n, lane.end()});
    return with;
  };
  if (tangent_rows && !model.floating_base && derivatives) {
    int best_ops = 0;
    for (symbolic::Dag::TangentOptions options : tangent_options) {
      options.group = 4;
      symbolic::Dag::TangentProgram candidate = dag.tangent_program(ys_ne, xs, options);
      const int ops = ir::make_routine(dag, "derivatives", {ir::matrix_output("dq", matrix(n, n)), ir::matrix_output("dqd", matrix(n, n))},
                                       as_rows(candidate.rows, candidate.outputs, candidate.lane))
                          .ops()
                          .total();
      if (!tau_rows || ops < best_ops) tau_rows = std::move(candidate), best_ops = ops;
    }
  }
  // The scalar path's d tau/d q and d tau/d qd, for both schedules' inverse_dynamics_derivatives
  // and for forward_dynamics_derivatives.
  std::optional<std::pair<matrix, matrix>> ne_derivatives;
  if (derivatives && tau_rows) {
    add("inverse_dynamics_derivatives", {{{ir::matrix_output("dtau_dq", matrix(n, n)), ir::matrix_output("dtau_dqd", matrix(n, n))},
                                          as_rows(tau_rows->rows, tau_rows->outputs, tau_rows->lane),
                                          newton_euler}});
  } else if (derivatives) {
    const auto [dq_lagrange, dqd_lagrange] = model.floating_base ? std::pair{matrix(n, n), matrix(n, n)} : tau_derivatives(eq.tau);
    ne_derivatives = tau_derivatives(eq.tau_newton_euler);
    const auto& [dq_ne, dqd_ne] = *ne_derivatives;
    add("inverse_dynamics_derivatives",
        schedules({{ir::matrix_output("dtau_dq", dq_lagrange), ir::matrix_output("dtau_dqd", dqd_lagrange)}, lagrange},
                  {{ir::matrix_output("dtau_dq", dq_ne), ir::matrix_output("dtau_dqd", dqd_ne)}, newton_euler}));
  }
  if (forward_dynamics && wanted({"forward_dynamics_derivatives"})) {
    // d qdd/d x = -M^-1 d tau/d x at qdd = forward_dynamics(q, qd, tau), and d qdd/d tau = M^-1:
    // the derivatives of tau with its qdd replaced by forward dynamics' nodes, through the same
    // LDL^T of M (as rows, -M^-1 of the rows).
    std::vector<Candidate> candidates;
    // Newton-Euler's tau with its M or with the composite-rigid-body M. Lagrange's M and tau are
    // not tried: each candidate costs 3n solves of generation time, and theirs was the cheaper
    // only for robots/planar_rp (54 operations against 72).
    for (const matrix* M_of : {static_cast<const matrix*>(&M_ne), &M_crb}) {
      const std::string schedule = M_of == &M_crb ? crb_ne : "M, c + g: " + newton_euler;
      const matrix& M = *M_of;
      for (unsigned k = 0; k < n; ++k) b(k, 0) = dag.node(tau_in[k] - h_ne(k, 0));
      const std::optional<matrix> qdd = solve(M, b);
      if (!qdd) continue;  // a zero pivot; with M's pivots nonzero, every solve below succeeds
      GiNaC::exmap at_qdd;
      for (unsigned k = 0; k < n; ++k) at_qdd[eq.qdd[k]] = (*qdd)(k, 0);
      matrix out_q(n, n), out_qd(n, n), out_tau(n, n);
      for (unsigned c = 0; c < n; ++c) {
        matrix unit(n, 1);
        unit(c, 0) = 1;
        const matrix x_tau = *solve(M, unit);
        for (unsigned r = 0; r < n; ++r) out_tau(r, c) = x_tau(r, 0);
      }
      if (tau_rows) {
        // The rows' coefficients at forward dynamics' qdd, then -M^-1 of the rows.
        symbolic::Dag::TangentProgram t = *tau_rows;
        std::vector<ex> coefficients;
        for (const auto& row : t.rows) {
          for (const auto& term : row.terms) coefficients.push_back(term.first);
          for (const auto& lane : row.lanes) coefficients.push_back(lane.first);
        }
        const std::vector<ex> at = dag.substitute(coefficients, at_qdd);
        std::size_t next = 0;
        for (auto& row : t.rows) {
          for (auto& term : row.terms) term.first = at[next++];
          for (auto& lane : row.lanes) lane.first = at[next++];
        }
        const std::optional<std::vector<int>> x = symbolic::solve_rows(dag, M, t.outputs, t.rows, !model.is_chain());
        if (!x) continue;
        candidates.push_back({{ir::matrix_output("dqdd_dq", out_q), ir::matrix_output("dqdd_dqd", out_qd),
                               ir::matrix_output("dqdd_dtau", out_tau)},
                              as_rows(t.rows, *x, t.lane),
                              schedule});
        continue;
      }
      const auto& [dq_ne, dqd_ne] = *ne_derivatives;
      for (unsigned c = 0; c < n; ++c) {
        std::vector<ex> column;
        for (unsigned r = 0; r < n; ++r) column.push_back(dq_ne(r, c));
        for (unsigned r = 0; r < n; ++r) column.push_back(dqd_ne(r, c));
        const std::vector<ex> at = dag.substitute(column, at_qdd);
        matrix rhs_q(n, 1), rhs_qd(n, 1);
        for (unsigned r = 0; r < n; ++r) rhs_q(r, 0) = -at[r], rhs_qd(r, 0) = -at[n + r];
        const matrix x_q = *solve(M, rhs_q), x_qd = *solve(M, rhs_qd);
        for (unsigned r = 0; r < n; ++r) out_q(r, c) = x_q(r, 0), out_qd(r, c) = x_qd(r, 0);
      }
      candidates.emplace_back(std::vector<ir::Output>{ir::matrix_output("dqdd_dq", out_q), ir::matrix_output("dqdd_dqd", out_qd),
                                                      ir::matrix_output("dqdd_dtau", out_tau)},
                              schedule);
    }
    if (!candidates.empty()) add("forward_dynamics_derivatives", std::move(candidates));
  }

  // Per tip frame: T_{0,tip}; J_b = dV_tip/dqd (V_tip linear in qd); J_s = Ad_{T_{0,tip}} J_b;
  // Jdot_b qd = sum_k dV_tip/dq_k qd_k over the joints (J_b does not depend on a base's pose).
  if (!wanted({"tip_pose", "body_jacobian", "space_jacobian", "body_jacobian_dot_times_qd"})) return out;
  for (const symbolic::StructuredEquations::TipKinematics& tip : eq.tip_kinematics) {
    matrix T(4, 4), J_b(6, n), J_s(6, n), bias(6, 1);
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned k = 0; k < 3; ++k) T(r, k) = tip.R(r, k);
      T(r, 3) = tip.p(r, 0);
    }
    T(3, 3) = 1;
    for (unsigned r = 0; r < 6; ++r) {
      for (unsigned k = 0; k < n; ++k) J_b(r, k) = dag.diff(tip.V(r, 0), eq.qd[k]);
      ex rate = 0;
      for (unsigned k = ov; k < n; ++k) rate += dag.diff(tip.V(r, 0), eq.q[k - ov + oq]) * eq.qd[k];
      bias(r, 0) = dag.node(rate);
    }
    for (unsigned k = 0; k < n; ++k) {
      const matrix w = model::vec3(J_b(0, k), J_b(1, k), J_b(2, k)), v = model::vec3(J_b(3, k), J_b(4, k), J_b(5, k));
      const matrix w_s = dag.node(tip.R.mul(w));
      const matrix v_s = dag.node(tip.R.mul(v).add(symbolic::detail::cross(tip.p, w_s)));
      for (unsigned r = 0; r < 3; ++r) J_s(r, k) = w_s(r, 0), J_s(r + 3, k) = v_s(r, 0);
    }
    add("tip_pose", {{ir::matrix_output("T", T), ""}});
    add("body_jacobian", {{ir::matrix_output("J_b", J_b), ""}});
    add("space_jacobian", {{ir::matrix_output("J_s", J_s), ""}});
    add("body_jacobian_dot_times_qd", {{ir::matrix_output("Jdot_qd", bias), ""}});
  }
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

}  // namespace

std::string regenerate_command(const HeaderOptions& options, const std::string& name) {
  std::string command = "eomgen generate " + shell_word(options.source);
  for (const std::string& a : options.arguments) command += " " + shell_word(a);
  return command + " --name " + name + " -o DIR";
}

RegressorRoutines regressor_routines(const model::Model& model) {
  RegressorRoutines out{symbolic::derive_regressor(model), {}, {}, {}, {}};
  const symbolic::Regressor& reg = out.regressor;
  out.base = symbolic::base_parameters(reg, model);
  const unsigned nv = reg.Y.rows(), P = reg.Y.cols();
  const auto B = static_cast<unsigned>(out.base.independent.size());
  matrix Yb(nv, B);
  for (unsigned k = 0; k < B; ++k)
    for (unsigned i = 0; i < nv; ++i) Yb(i, k) = reg.Y(i, static_cast<unsigned>(out.base.independent[k]));
  for (const ir::Signature& spec : ir::regressor_signatures()) {
    out.routines.push_back(ir::make_routine(reg.dag, spec.name, {ir::matrix_output("Y", spec.name == "regressor" ? reg.Y : Yb)}));
    out.routines.back().signature = &spec;
  }
  for (unsigned c = 0; c < P; ++c) {
    require_finite(reg.parameters[c].value, "generate: standard_parameters: " + escape::terminal(reg.parameters[c].name));
    out.pi.emplace_back(fmt::format("pi{}", c));
  }
  for (unsigned k = 0; k < B; ++k) {
    ex beta = 0;
    for (unsigned c = 0; c < P; ++c)
      if (!out.base.K_numbers(k, c).is_zero()) beta += out.base.K_numbers(k, c) * out.pi[c];
    require_finite(beta, "generate: base_parameters: " + escape::terminal(out.base.names[k]));
    out.beta.push_back(beta);
  }
  return out;
}

namespace {

struct RegressorSection {
  std::string constants, declarations, definitions, op_table;
  std::vector<RoutineStats> stats;
};

/// `eomgen generate --regressor`: the standard and base parameters' names, the regressor and the
/// base regressor (the description's geometry as numbers: K holds for it), pi of the Params, and
/// beta = K pi.
RegressorSection regressor_section(const model::Model& model, const CppPrinter& printer) {
  RegressorSection out;
  const RegressorRoutines regressor = regressor_routines(model);
  const symbolic::Regressor& reg = regressor.regressor;
  const unsigned P = reg.Y.cols();
  const auto B = static_cast<unsigned>(regressor.beta.size());
  CppPrinter numbers = printer;
  for (std::size_t k = 0; k < reg.q.size(); ++k) numbers.spell(reg.q[k], fmt::format("q[{}]", k));
  for (std::size_t k = 0; k < reg.qd.size(); ++k) {
    numbers.spell(reg.qd[k], fmt::format("qd[{}]", k));
    numbers.spell(reg.qdd[k], fmt::format("qdd[{}]", k));
  }
  for (const model::Parameter& p : model.parameters) numbers.spell(p.symbol, "S(" + cpp_double(p.value) + ")");
  CppPrinter plain = printer;  // for standard_parameters, a function of doubles
  plain.set_scalar("");
  for (const model::Parameter& p : model.parameters) plain.spell(p.symbol, "p." + p.name);
  CppPrinter entries({});  // for base_parameters, of doubles
  for (unsigned c = 0; c < P; ++c) entries.spell(regressor.pi[c], fmt::format("pi[{}]", c));
  for (const ir::Routine& r : regressor.routines) {
    const ir::Signature& spec = *r.signature;
    const ir::OpCount ops = r.ops();
    out.stats.push_back({r.name, ops});
    out.op_table += fmt::format("//   {:<28} {}\n", r.name, ops.text());
    out.declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", spec.doc, ops.text(), signature(r.name, spec, false));
    out.definitions += fmt::format("{} {{\n{}{}}}\n\n", signature(r.name, spec, true), prologue(r.name, spec), body(r, spec, numbers));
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
      "inline constexpr const char* base_parameter_names[num_base_parameters] = {{{}}};",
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

/// templates/header_support.hpp from its line `namespace detail {` on, as every header carries
/// it (without its last newline, which the template's line has).
std::string support_text() {
  const std::string_view file = embedded_template("header_support.hpp");
  const std::size_t at = file.find("\nnamespace detail {\n");
  if (at == std::string_view::npos) throw std::logic_error("templates/header_support.hpp: no line `namespace detail {`");
  std::string text(file.substr(at + 1));
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

/// The structs the functions return (ir::result_structs), for the template's $result_structs$.
std::string result_structs_text() {
  std::string out;
  for (const ir::ResultStruct& r : ir::result_structs()) {
    // Members of one type share a line: Matrix<S> dtau_dq, dtau_dqd;
    std::string members, type;
    for (const auto& [t, name] : r.members) {
      if (t != type) members += (type.empty() ? "  " : ";\n  ") + t + " ";
      else members += ", ";
      members += name;
      type = t;
    }
    out += fmt::format("{}/// {}\ntemplate <class S> struct {} {{\n{};\n}};", out.empty() ? "" : "\n", r.doc, r.name, members);
  }
  return out;
}

}  // namespace

Header generate_header(const model::Model& model, const HeaderOptions& options) {
  Header header;
  header.name = options.name.empty() ? model.name : options.name;
  if (const auto problem = description::identifier_problem(header.name, description::IdentifierUse::robot))
    throw UsageError("--name", *problem);
  // The loaders refuse a robot without a moving joint; a Model made otherwise is refused here (a
  // header of zero-size Eigen types and an empty joint_names[] would not compile).
  if (model.dof() == 0) throw EmitError("generate: " + model.name, "expected at least one moving joint, found none");
  if (options.progress) options.progress(fmt::format("deriving the structured form ({} joints)", model.dof()));
  symbolic::StructuredEquations eq = symbolic::derive_structured(model);
  // A singular M (massless distal links) is no error: everything but forward dynamics is defined.
  // Where M is singular for any Params, forward_dynamics is a function whose call fails to compile
  // with the reason, rather than one that returns inf or nan in a controller at run time.
  if (options.progress) options.progress("checking M for singular joints");
  header.singular = find_singularity(model, eq);
  std::vector<GiNaC::symbol> tau_in;
  const std::vector<ir::Routine> routines = header_routines(
      model, eq, tau_in, options.progress, !(header.singular && header.singular->every_parameter), true, options.functions);
  const bool has_forward_dynamics =
      std::any_of(routines.begin(), routines.end(), [](const ir::Routine& r) { return r.name == "forward_dynamics"; });
  const bool forward_dynamics_wanted = !options.functions || options.functions->count("forward_dynamics");
  if (forward_dynamics_wanted && !has_forward_dynamics && !(header.singular && header.singular->every_parameter))
    header.singular = Singularity{{}, true, "a joint whose pivot in its LDL^T is zero"};
  const std::optional<Singularity>& singular = header.singular;
  if (singular && singular->every_parameter)
    header.warnings.push_back(fmt::format(
        "M is singular in {} for any parameter values: forward_dynamics is not emitted (a call to it fails to "
        "compile and says why); give those links mass and inertia, or the joints an armature", escape::terminal(singular->text)));
  else if (singular)
    header.warnings.push_back(fmt::format(
        "M is singular at the default parameters in {}: forward_dynamics gives inf or nan there (it is right "
        "for parameters where M is regular)", escape::terminal(singular->text)));
  if (options.progress) options.progress("printing the header");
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
  const CppPrinter printer(spellings, "S");

  std::string declarations, definitions, op_table;
  const std::vector<HeaderFunction> functions = header_functions(routines, singular, options.functions);
  // The functions templated on the tip frame (one routine per frame each) after the others.
  for (const HeaderFunction& f : functions) {
    const ir::Signature& spec = *f.signature;
    const std::string& name = spec.name;
    if (spec.per_frame) continue;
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
    const ir::OpCount ops = r.ops();
    header.stats.push_back({r.name, ops});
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
    declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", doc, ops.text(), signature(r.name, spec, false));
    definitions += fmt::format("{} {{\n{}{}}}\n\n", signature(r.name, spec, true), prologue(r.name, spec), body(r, spec, printer));
    op_table += fmt::format("//   {:<28} {}\n", r.name, ops.text());
  }
  for (const HeaderFunction& f : functions) {
    const ir::Signature& spec = *f.signature;
    const std::string& name = spec.name;
    if (!spec.per_frame) continue;
    const std::vector<const ir::Routine*>& frames = f.routines;
    std::string counts;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const std::string entry = k == 0 ? name : fmt::format("{}<{}>", name, k);
      header.stats.push_back({entry, frames[k]->ops()});
      op_table += fmt::format("//   {:<28} {}\n", entry, frames[k]->ops().text());
      counts += fmt::format("{}{}: {}", k ? "; " : "", k, frames[k]->ops().text());
    }
    declarations += fmt::format("/// {}\n/// {}.\n{};\n\n", spec.doc, frames.size() == 1 ? frames[0]->ops().text() : "Per frame, " + counts,
                                signature(name, spec, false));
    std::string code = fmt::format("  static_assert(Frame >= 0 && Frame < num_frames, \"{}: Frame indexes frame_names\");\n", name) +
                       prologue(name, spec);
    if (frames.size() == 1) {
      code += body(*frames[0], spec, printer);
    } else {
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::string branch = k == 0 ? "  if constexpr (Frame == 0) {" : k + 1 < frames.size() ? fmt::format(" else if constexpr (Frame == {}) {{", k) : " else {";
        code += branch + "\n" + indented(body(*frames[k], spec, printer)) + "  }";
      }
      code += "\n";
    }
    definitions += fmt::format("{} {{\n{}}}\n\n", signature(name, spec, true), code);
  }
  std::string regressor_constants;
  if (options.regressor) {
    if (options.progress) options.progress("deriving the regressor and the base parameters");
    const RegressorSection section = regressor_section(model, printer);
    declarations += section.declarations;
    definitions += section.definitions;
    op_table += section.op_table;
    regressor_constants = section.constants;
    header.stats.insert(header.stats.end(), section.stats.begin(), section.stats.end());
  }
  while (!declarations.empty() && declarations.back() == '\n') declarations.pop_back();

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
    if (!std::isfinite(p.value))
      throw EmitError("generate: Params." + p.name, fmt::format("the default {} is not finite", model::shortest_decimal(p.value)));
    params += fmt::format("  S {} = S({});{}\n", p.name, cpp_double(p.value), comment.empty() ? "" : "  // " + escape::c_comment(comment));
  }
  if (!params.empty()) params.pop_back();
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
      {"name", header.name},
      {"title", model.description.empty() ? model.name : model.name + " (" + escape::c_comment(model.description) + ")"},
      {"version", EOMGEN_VERSION},
      {"source", escape::c_comment(options.source)},
      {"sha256", sha256_hex(options.source_text)},
      {"command", escape::c_comment(regenerate_command(options, header.name))},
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
      {"result_structs", result_structs_text()},
      {"support", support_text()},
      {"declarations", declarations},
      {"regressor_constants", regressor_constants},
      {"definitions", definitions},
  };
  header.text = render("header.hpp", embedded_template("header.hpp"), variables);
  return header;
}

std::string stats_text(const Header& header) {
  std::string out = header.name + ": operations per call\n";
  for (const auto& s : header.stats) out += fmt::format("  {:<28} {:>6} ops  ({})\n", s.name, s.ops.total(), s.ops.text());
  return out;
}

}  // namespace eomgen::emit
