#include "emit/backend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "description/names.hpp"
#include "emit/escape.hpp"
#include "emit/sha256.hpp"
#include "error.hpp"
#include "ir/program.hpp"

#ifndef EOMGEN_VERSION
#define EOMGEN_VERSION "unknown"
#endif

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::matrix;

// Each folder of emit/ with a backend.cpp: EOMGEN_BACKEND(cpp) ... (generator/CMakeLists.txt).
#define EOMGEN_BACKEND(folder) const Backend& folder##_backend();
#include "backends.inc"
#undef EOMGEN_BACKEND

const std::vector<const Backend*>& backends() {
  static const std::vector<const Backend*> all{
#define EOMGEN_BACKEND(folder) &folder##_backend(),
#include "backends.inc"
#undef EOMGEN_BACKEND
  };
  return all;
}

const Backend& backend(const std::string& name) {
  std::string names;
  for (const Backend* b : backends()) {
    if (b->name() == name) return *b;
    names += (names.empty() ? "" : ", ") + b->name();
  }
  throw UsageError("--lang", "expected one of " + names + ", found '" + name + "'");
}

Unit prepare(const model::Model& model, const HeaderOptions& options, const Backend& backend) {
  Unit unit{model, options, options.name.empty() ? model.name : options.name, {}, {}, {}, {}, {}, {}, false, {}};
  if (const auto problem = description::identifier_problem(unit.name, description::IdentifierUse::robot)) throw UsageError("--name", *problem);
  // The loaders refuse a robot without a moving joint; a Model made otherwise is refused here (a
  // header of zero-size Eigen types and an empty joint_names[] would not compile).
  if (model.dof() == 0) throw EmitError("generate: " + model.name, "expected at least one moving joint, found none");
  for (const model::Parameter& p : model.parameters)
    if (!std::isfinite(p.value))
      throw EmitError("generate: Params." + p.name, fmt::format("the default {} is not finite", model::shortest_decimal(p.value)));
  if (options.progress) options.progress(fmt::format("deriving the structured form ({} joints)", model.dof()));
  unit.eq = symbolic::derive_structured(model);
  // A singular M (massless distal links) is no error: everything but forward dynamics is defined.
  // Where M is singular for any Params, forward_dynamics is a function that says why it is not
  // defined (in C++, a call fails to compile), rather than one that returns inf or nan in a
  // controller at run time.
  if (options.progress) options.progress("checking M for singular joints");
  unit.singular = symbolic::find_singularity(model, unit.eq);
  const bool structural = unit.singular && unit.singular->every_parameter;
  unit.routines = ir::header_routines(model, unit.eq, unit.tau_in, options.progress, !structural, backend.tangent_rows(), options.functions);
  ir::set_apart_parameters(unit.routines, model, unit.values);
  unit.has_forward_dynamics =
      std::any_of(unit.routines.begin(), unit.routines.end(), [](const ir::Routine& r) { return r.name == "forward_dynamics"; });
  const bool forward_dynamics_wanted = !options.functions || options.functions->count("forward_dynamics");
  if (forward_dynamics_wanted && !unit.has_forward_dynamics && !structural)
    unit.singular = symbolic::Singularity{{}, true, "a joint whose pivot in its LDL^T is zero"};
  // What the model does not define, in its place, with the reason.
  unit.functions = ir::header_functions(unit.routines, unit.singular, options.functions);
  // The regressor's functions after the others (whatever --functions says).
  if (options.regressor) {
    if (options.progress) options.progress("deriving the regressor and the base parameters");
    unit.regressor = regressor_routines(model);
    for (const ir::Routine& r : unit.regressor->routines) unit.functions.push_back({r.signature, {&r}, {}});
  }
  return unit;
}

Generated generate(const model::Model& model, const HeaderOptions& options, const Backend& backend) {
  const Unit unit = prepare(model, options, backend);
  Generated out{unit.name, backend.file(unit.name), {}, {}, unit.singular, {}};
  if (const std::optional<symbolic::Singularity>& s = unit.singular; s && s->every_parameter)
    out.warnings.push_back(fmt::format("M is singular in {} for any parameter values: forward_dynamics is not defined (a call to it {}); "
                                       "give those links mass and inertia, or the joints an armature",
                                       escape::terminal(s->text), backend.undefined_call()));
  else if (s)
    out.warnings.push_back(fmt::format("M is singular at the default parameters in {}: forward_dynamics gives inf or nan there (it is "
                                       "right for parameters where M is regular)", escape::terminal(s->text)));
  if (options.progress) options.progress("printing " + out.file);
  out.text = backend.text(unit);
  for (const ir::HeaderFunction& f : unit.functions)
    for (std::size_t k = 0; k < f.routines.size(); ++k)
      out.stats.push_back({f.routines.size() > 1 && k > 0 ? fmt::format("{}<{}>", f.signature->name, k) : f.signature->name,
                           f.routines[k]->ops(), f.routines[k]->prepared_ops()});
  return out;
}

const char* version_text() { return EOMGEN_VERSION; }

model::Text parameter_comment(const model::Parameter& p) {
  if (p.description.empty()) return p.unit;
  return p.unit.empty() ? p.description : p.unit + ": " + p.description;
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
  RegressorRoutines out{symbolic::derive_regressor(model), {}, {}, {}, {}, {}, {}};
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
  // pi with beta at the kept columns and zero at the others: Y pi is then Y_b beta.
  std::vector<ex> pi(P, 0);
  for (unsigned k = 0; k < B; ++k) {
    out.beta_in.emplace_back(fmt::format("beta{}", k));
    pi[static_cast<std::size_t>(out.base.independent[k])] = out.beta_in.back();
  }
  const matrix tau = symbolic::dynamics_of_parameters(out.regressor, model, pi);
  out.base_dynamics = ir::make_routine(out.regressor.dag, "inverse_dynamics_base", {ir::matrix_output("tau", tau)});
  out.base_dynamics.signature = &ir::inverse_dynamics_base_signature();
  return out;
}

model::Text frame_name(const model::Model& model, std::size_t k) {
  return model.tips[k].name.empty() ? std::to_string(model.dof() + 1) : model.tips[k].name;
}

std::vector<std::string> banner(const Unit& unit, const std::string& language, Indexing indexing,
                                const std::function<std::string(const model::Text&)>& text) {
  const model::Model& model = unit.model;
  const HeaderOptions& options = unit.options;
  const std::string& name = unit.name;
  const bool one = indexing == Indexing::one_based;
  std::vector<std::string> out;
  out.push_back(fmt::format("{}: the equations of motion of {}, in {}.", name, model.name, language));
  if (!model.description.empty()) out.push_back(text(model.description));
  out.push_back(fmt::format("Generated by eomgen {} from {} (sha256 {}).", version_text(), text(options.source),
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
  for (const ir::HeaderFunction& f : unit.functions)
    for (std::size_t k = 0; k < f.routines.size(); ++k)
      out.push_back(fmt::format("  {:<30} {}", f.routines.size() > 1 ? fmt::format("{} (frame {})", f.signature->name, k) : f.signature->name,
                                operations_text(*f.routines[k])));
  return out;
}

std::map<ex, std::string, GiNaC::ex_is_less> spellings(const Unit& unit, const IndexSpelling& index, const std::string& param_prefix) {
  std::map<ex, std::string, GiNaC::ex_is_less> s;
  const symbolic::StructuredEquations& eq = unit.eq;
  for (std::size_t k = 0; k < eq.q.size(); ++k) s[eq.q[k]] = index("q", k);
  for (std::size_t k = 0; k < eq.qd.size(); ++k) {
    s[eq.qd[k]] = index("qd", k);
    s[eq.qdd[k]] = index("qdd", k);
  }
  for (std::size_t k = 0; k < unit.tau_in.size(); ++k) s[unit.tau_in[k]] = index("tau", k);
  for (std::size_t k = 0; k < eq.F_tip.size(); ++k) s[eq.F_tip[k]] = index("F_tip", k);
  for (const model::Parameter& par : unit.model.parameters) s[par.symbol] = param_prefix + par.name;
  return s;
}

CodePrinter regressor_printer(CodePrinter printer, const Unit& unit, const IndexSpelling& index) {
  if (!unit.regressor) return printer;
  const symbolic::Regressor& reg = unit.regressor->regressor;
  for (std::size_t k = 0; k < reg.q.size(); ++k) printer.spell(reg.q[k], index("q", k));
  for (std::size_t k = 0; k < reg.qd.size(); ++k) {
    printer.spell(reg.qd[k], index("qd", k));
    printer.spell(reg.qdd[k], index("qdd", k));
  }
  for (const model::Parameter& par : unit.model.parameters)
    printer.spell(par.symbol, par.value < 0 ? "(" + cpp_double(par.value) + ")" : cpp_double(par.value));
  for (std::size_t k = 0; k < unit.regressor->beta_in.size(); ++k) printer.spell(unit.regressor->beta_in[k], index("beta", k));
  return printer;
}

CodePrinter pi_printer(const Unit& unit, const IndexSpelling& index) {
  CodePrinter printer({});
  for (std::size_t c = 0; c < unit.regressor->pi.size(); ++c) printer.spell(unit.regressor->pi[c], index("pi", c));
  return printer;
}

std::pair<std::string, std::string> name_lists(const model::Model& model, const std::function<std::string(const model::Text&)>& quote) {
  std::string joints, frames;
  // The independent joints: a coupled one has no entry of its own.
  for (const model::Joint& j : model.joints)
    if (!j.mimic) joints += (joints.empty() ? "" : ", ") + quote(j.name);
  for (std::size_t k = 0; k < model.tips.size(); ++k) frames += (frames.empty() ? "" : ", ") + quote(frame_name(model, k));
  return {joints, frames};
}

std::pair<std::string, std::string> parameter_name_lists(const RegressorRoutines& r, const std::function<std::string(const model::Text&)>& quote) {
  std::string standard, base;
  for (const symbolic::StandardParameter& par : r.regressor.parameters) standard += (standard.empty() ? "" : ", ") + quote(par.name);
  for (const model::Text& name : r.base.names) base += (base.empty() ? "" : ", ") + quote(name);
  return {standard, base};
}

std::string input_size(ir::Input in, const std::string& nq, const std::string& nv) {
  const ir::Size z = ir::size(in);
  return z == ir::Size::nq ? nq : z == ir::Size::nv ? nv : std::to_string(ir::fixed_size(z));
}

std::vector<std::pair<unsigned, unsigned>> entries_of(const ir::Output& o) {
  std::vector<std::pair<unsigned, unsigned>> out;
  for (unsigned i = 0; i < o.rows; ++i)
    for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) out.emplace_back(i, k);
  return out;
}

bool is_regressor(const ir::HeaderFunction& f) {
  const std::vector<ir::Signature>& table = ir::regressor_signatures();
  return std::any_of(table.begin(), table.end(), [&](const ir::Signature& s) { return &s == f.signature; });
}
std::string operations_text(const ir::Routine& r) {
  const ir::OpCount prepared = r.prepared_ops();
  return r.ops().text() + (prepared.total() ? "; given the Params, also " + prepared.text() + " of the Params alone" : "");
}

std::string operations_with_values_text(const ir::Routine& r) {
  ir::OpCount all = r.ops();
  all += r.prepared_ops();
  return all.text();
}

std::string stats_text(const Generated& file) {
  std::string out = file.name + ": operations per call\n";
  for (const auto& s : file.stats)
    out += fmt::format("  {:<28} {:>6} ops  ({}){}\n", s.name, s.ops.total(), s.ops.text(),
                       s.prepared.total() ? fmt::format("; given the Params, also {} of the Params alone", s.prepared.text()) : "");
  return out;
}

std::string array_body(const ir::Routine& r, const CodePrinter& printer, const std::string& indent, const ArraySyntax& syntax,
                       const std::vector<model::Parameter>& parameters) {
  std::string out;
  const auto print = [&](const ex& e, const std::string& what) {
    require_finite(e, fmt::format("generate: {}: {}", r.name, what));
    return printer.print(e);
  };
  const bool scalar = r.signature->scalar();
  if (!scalar)
    for (const ir::Output& o : r.outputs) out += fmt::format("{}{} = {}{}\n", indent, o.name, syntax.zeros(o), syntax.end);
  const auto target = [&](std::size_t k) { return r.assignments[k].target.get_name(); };
  // Whether an angle reads the state: a symbol other than a parameter (the sines and cosines come
  // first: their angles read no assignment).
  const auto reads_state = [&](const ex& angle) {
    for (GiNaC::const_preorder_iterator it = angle.preorder_begin(); it != angle.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it) &&
          std::none_of(parameters.begin(), parameters.end(), [&](const model::Parameter& p) { return GiNaC::ex(p.symbol).is_equal(*it); }))
        return true;
    return false;
  };
  const ir::Program program = ir::lower(r);
  for (const ir::Statement& s : program.statements) {
    switch (s.kind) {
      case ir::Statement::Kind::sin_cos: {
        std::vector<std::array<std::string, 3>> pairs;
        for (const std::size_t k : s.pairs) {
          require_finite(r.assignments[k].value, fmt::format("generate: {}: {}", r.name, target(k)));
          const ex& angle = r.assignments[k].value.op(0);
          const std::array<std::string, 3> pair{target(k), target(k + 1), printer.print(angle)};
          if (reads_state(angle)) pairs.push_back(pair);
          else out += syntax.sin_cos({pair}, indent);
        }
        if (!pairs.empty()) out += syntax.sin_cos(pairs, indent);
        break;
      }
      case ir::Statement::Kind::assign:
        out += fmt::format("{}{} = {}{}\n", indent, target(s.index), print(r.assignments[s.index].value, target(s.index)), syntax.end);
        break;
      case ir::Statement::Kind::value: {
        const ir::Assignment& v = r.prepared[s.index];
        out += fmt::format("{}{} = {}{}\n", indent, v.target.get_name(), print(v.value, v.target.get_name()), syntax.end);
        break;
      }
      case ir::Statement::Kind::store: {
        if (scalar) break;  // the result, at the end
        const ir::Output& o = r.outputs[s.output];
        const std::string at = syntax.entry(o, s.r, s.k);
        out += fmt::format("{}{} = {}{}\n", indent, at, print(o.at(s.r, s.k), at), syntax.end);
        break;
      }
      case ir::Statement::Kind::row:
      case ir::Statement::Kind::row_entry: throw std::logic_error("array_body: tangent rows are the C++ header's");
    }
  }
  if (scalar) return out + syntax.scalar(r.outputs[0], print(r.outputs[0].at(0, 0), r.outputs[0].name), indent);
  for (const auto& [n, i, k] : program.mirrors)
    out += fmt::format("{}{} = {}{}\n", indent, syntax.entry(r.outputs[n], i, k), syntax.entry(r.outputs[n], k, i), syntax.end);
  return out;
}

}  // namespace eomgen::emit
