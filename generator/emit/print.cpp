// `eomgen print`: the options, the equations derived and grouped for reading, the structured
// form's routine, and each format's writer called (emit/print_formats.hpp).
#include "emit/print.hpp"

#include <fmt/format.h>

#include <sstream>

#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"
#include "emit/print_formats.hpp"
#include "ir/routine.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/structured.hpp"
#include "symbolic/trig.hpp"

namespace eomgen::emit {

using GiNaC::ex;

namespace printing {

const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::M: return "M";
    case Quantity::c: return "c";
    case Quantity::C: return "C";
    case Quantity::g: return "g";
    case Quantity::tau: return "tau";
    case Quantity::K: return "K";
    case Quantity::P: return "P";
  }
  return "";
}

/// Unicode subscript of a 1-based index (joint numbers stay below 10 in the closed form).
std::string index_text(Style style, std::initializer_list<int> indices) {
  std::string out;
  for (int i : indices) {
    const std::string digits = std::to_string(i);
    if (style == Style::unicode)
      for (char d : digits) out += std::string("\xE2\x82") + static_cast<char>('\x80' + (d - '0'));
    else
      out += digits;
  }
  return out;
}

VectorNames vector_names(const model::Model& model, Style style) {
  std::string base, tex_base;
  bool shared = model.dof() > 0;
  for (const auto& j : model.joints) {
    const std::string b = split_name(j.q.get_name()).first;
    std::string tex = j.q.get_TeX_name();
    const auto sub = tex.find("_{");
    if (sub != std::string::npos) tex = tex.substr(0, sub);
    if (base.empty()) base = b, tex_base = tex;
    if (b != base) shared = false;
  }
  if (!shared) base = "q", tex_base = "q";
  switch (style) {
    case Style::unicode:
      return {unicode_name(base, "", 0), unicode_name(base, "", 1), unicode_name(base, "", 2)};
    case Style::latex: {
      const std::string v = tex_base.size() > 1 ? "\\boldsymbol{" + tex_base + "}" : "\\mathbf{" + tex_base + "}";
      return {v, "\\dot{" + v + "}", "\\ddot{" + v + "}"};
    }
    default:
      return {base, base + "d", base + "dd"};
  }
}

std::vector<std::vector<SignedTerm>> tau_groups(const GroupedEquations& ge, const symbolic::Equations& eq, int r,
                                                const ExpressionPrinter& p) {
  std::vector<std::vector<SignedTerm>> out(1);
  for (unsigned k = 0; k < ge.M.cols(); ++k)
    if (!ge.M(r, k).is_zero()) out[0].push_back(p.coefficient_times(ge.M(r, k), eq.qdd[k]));
  for (const ex* part : {&ge.c(r, 0), &ge.g(r, 0), &ge.friction(r, 0)})
    if (!part->is_zero()) out.push_back(p.terms(*part));
  return out;
}

std::vector<SignedTerm> tau_terms(const GroupedEquations& ge, const symbolic::Equations& eq, int r,
                                  const ExpressionPrinter& p) {
  std::vector<SignedTerm> out;
  for (const auto& group : tau_groups(ge, eq, r, p)) out.insert(out.end(), group.begin(), group.end());
  return out;
}

bool has_friction(const GroupedEquations& ge) {
  for (unsigned r = 0; r < ge.friction.rows(); ++r)
    if (!ge.friction(r, 0).is_zero()) return true;
  return false;
}

}  // namespace printing

namespace {

using namespace printing;

GiNaC::matrix group_matrix(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& masses, const ExpressionPrinter& order) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = group_for_reading(m(r, k), masses, order);
  return out;
}

}  // namespace

PrintOptions parse_print_options(const std::string& format, const std::string& only, bool ascii, bool standalone) {
  PrintOptions options;
  if (format == "text" || format.empty())
    options.format = Format::text;
  else if (format == "latex")
    options.format = Format::latex;
  else if (format == "markdown")
    options.format = Format::markdown;
  else if (format == "json")
    options.format = Format::json;
  else
    throw EmitError("print", "unknown --format '" + format + "' (expected text, latex, markdown or json)");
  if (!only.empty()) {
    const std::vector<Quantity> all = options.only;
    std::vector<bool> chosen(all.size(), false);
    std::stringstream list(only);
    std::string item;
    while (std::getline(list, item, ',')) {
      bool found = false;
      for (size_t i = 0; i < all.size(); ++i)
        if (item == quantity_name(all[i])) chosen[i] = found = true;
      if (!found)
        throw EmitError("print", "unknown --only item '" + item + "' (expected a comma-separated list of M, c, C, g, tau, K, P)");
    }
    if (only.back() == ',') throw EmitError("print", "unknown --only item '' (expected a comma-separated list of M, c, C, g, tau, K, P)");
    options.only.clear();
    for (size_t i = 0; i < all.size(); ++i)
      if (chosen[i]) options.only.push_back(all[i]);
  }
  options.ascii = ascii;
  options.standalone = standalone;
  return options;
}

GroupedEquations group_equations(const model::Model& model, const symbolic::Equations& eq) {
  const ExpressionPrinter order(model, Style::ginac);
  const std::vector<GiNaC::symbol> masses = mass_symbols(model);
  GroupedEquations ge;
  ge.M = group_matrix(eq.M, masses, order);
  ge.C = group_matrix(eq.C, masses, order);
  ge.c = group_matrix(eq.c, masses, order);
  ge.g = group_matrix(eq.g, masses, order);
  ge.friction = group_matrix(eq.friction, masses, order);
  ge.K = group_for_reading(eq.K, masses, order);
  ge.P = group_for_reading(eq.P, masses, order);
  // tau as printed (M qdd + c + g + friction) must be Lagrange's equations plus friction.
  for (int r = 0; r < model.dof(); ++r) {
    ex printed = ge.c(r, 0) + ge.g(r, 0) + ge.friction(r, 0);
    for (int k = 0; k < model.dof(); ++k) printed += ge.M(r, k) * eq.qdd[k];
    const ex raw = printed - eq.tau(r, 0) - eq.friction(r, 0);
    const GiNaC::exmap angles = constant_double_angles(raw, order);
    const ex expanded = raw.subs(angles).expand();
    ex difference = expanded;
    if (!difference.is_zero()) difference = difference.normal();
    // In floating point the two sides may differ by rounding of their own terms (1e-22 qd2 qd3
    // beside terms of 1e8 in a robot whose numbers span many orders of magnitude).
    if (!difference.is_zero() &&
        !symbolic::is_float_noise(expanded, (eq.tau(r, 0) + eq.friction(r, 0)).subs(angles).expand()))
      throw std::logic_error("tau != M qdd + c + g + friction for joint " + std::to_string(r + 1) +
                             " (a bug in eomgen::symbolic)");
  }
  return ge;
}

std::string print_equations(const model::Model& model, const symbolic::Equations& eq, const PrintOptions& options) {
  const GroupedEquations ge = group_equations(model, eq);
  switch (options.format) {
    case Format::text: return printing::text_equations(model, eq, ge, options);
    case Format::latex: return printing::latex_equations(model, eq, ge, options);
    case Format::markdown: return printing::markdown_equations(model, eq, ge, options);
    case Format::json: return printing::json_equations(model, eq, ge, options);
  }
  return {};
}

std::string print_closed_form(const model::Model& model, const PrintOptions& options) {
  if (model.dof() > symbolic::closed_form_max_dof && !options.closed_form)
    throw EmitError("print", model.name + " has " + std::to_string(model.dof()) +
                    " joints; the closed form is printed for up to " + std::to_string(symbolic::closed_form_max_dof) +
                    " joints (--closed-form prints it anyway; --structured prints the structured form)");
  const symbolic::Equations eq = symbolic::derive_closed_form(model, options.closed_form, options.progress);
  if (options.progress) options.progress("grouping the closed form for reading");
  return print_equations(model, eq, options);
}

std::string print_structured(const model::Model& model, const PrintOptions& options) {
  symbolic::StructuredEquations eq = symbolic::derive_structured(model);
  std::vector<ir::Output> outputs;
  if (!eq.has_coriolis_matrix && options.only.size() == 1 && options.only[0] == Quantity::C)
    throw EmitError("print", model.name + " has a floating base, whose velocities are quasi-velocities: there is no Coriolis "
                             "matrix from Christoffel symbols (c is printed)");
  PrintOptions shown = options;  // without C where there is none
  shown.only.clear();
  for (Quantity q : options.only)
    if (q != Quantity::C || eq.has_coriolis_matrix) shown.only.push_back(q);
  for (Quantity q : shown.only) {
    switch (q) {
      case Quantity::M: outputs.push_back(ir::matrix_output("M", eq.M, true)); break;
      case Quantity::c: outputs.push_back(ir::matrix_output("c", eq.c)); break;
      case Quantity::C: outputs.push_back(ir::matrix_output("C", eq.C)); break;
      case Quantity::g: outputs.push_back(ir::matrix_output("g", eq.g)); break;
      case Quantity::tau: outputs.push_back(ir::matrix_output("tau", eq.tau)); break;
      case Quantity::K: outputs.push_back(ir::scalar_output("K", eq.K)); break;
      case Quantity::P: outputs.push_back(ir::scalar_output("P", eq.P)); break;
    }
  }
  // All quantities over one set of intermediates; nodes used once are inlined up to a size a
  // reader takes in at a glance.
  const ir::Routine r = ir::make_routine(eq.dag, "equations", std::move(outputs), {6, false});
  std::vector<printing::StructuredQuantity> qs;
  for (std::size_t k = 0; k < shown.only.size(); ++k) qs.push_back({shown.only[k], &r.outputs[k]});
  const bool friction = model.has_friction();
  switch (options.format) {
    case Format::text: return printing::text_structured(model, r, qs, options, friction);
    case Format::latex: return printing::latex_structured(model, r, qs, options);
    case Format::markdown: return printing::markdown_structured(model, r, qs, options);
    case Format::json: return printing::json_structured(model, r, qs);
  }
  return {};
}

std::string print(const model::Model& model, const PrintOptions& options) {
  if (options.structured ||
      ((model.dof() > symbolic::closed_form_max_dof || model.floating_base || model.coupled()) && !options.closed_form))
    return print_structured(model, options);
  return print_closed_form(model, options);
}

std::string print_base_parameters(const model::Model& model, Format format, bool ascii) {
  const symbolic::Regressor reg = symbolic::derive_regressor(model);
  const symbolic::BaseParameters base = symbolic::base_parameters(reg, model);
  const std::size_t B = base.names.size(), P = reg.parameters.size();
  const Style style = format == Format::json ? Style::ginac
                      : format == Format::latex ? Style::latex
                      : ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style);
  // beta_k's terms: its own standard parameter first, then the regrouped ones in column order.
  const auto terms = [&](std::size_t k) {
    std::vector<SignedTerm> out;
    for (unsigned c = 0; c < P; ++c) {
      const GiNaC::ex coefficient = base.K(static_cast<unsigned>(k), c);
      if (coefficient.is_zero()) continue;
      const std::vector<SignedTerm> t = p.terms(coefficient * reg.parameters[c].symbol);
      out.insert(c == static_cast<unsigned>(base.independent[k]) ? out.begin() : out.end(), t.begin(), t.end());
    }
    if (!out.empty() && out.front().negative) out.front().text = "-" + out.front().text, out.front().negative = false;
    return out;
  };
  printing::BaseParameterList list;
  list.model_name = model.name;
  list.standard = P;
  list.exact = base.exact;
  list.names = base.names;
  for (std::size_t k = 0; k < B; ++k) list.terms.push_back(terms(k));
  for (const int u : base.unidentifiable) list.unidentifiable.push_back(reg.parameters[static_cast<std::size_t>(u)].name);
  list.summary = fmt::format("{}: {} base parameters of {} standard parameters ({}; {} unidentifiable)", model.name, B, P,
                             base.exact ? "grouped exactly" : "grouped in 60-digit floating point", base.unidentifiable.size());
  switch (format) {
    case Format::text: return printing::text_base_parameters(list, ascii);
    case Format::latex: return printing::latex_base_parameters(list);
    case Format::markdown: return printing::markdown_base_parameters(list);
    case Format::json: return printing::json_base_parameters(list);
  }
  return {};
}

}  // namespace eomgen::emit
