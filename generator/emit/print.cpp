#include "emit/print.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>

#include "emit/cpp_printer.hpp"
#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"
#include "emit/json.hpp"
#include "emit/latex_breaking.hpp"
#include "emit/template.hpp"
#include "ir/routine.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/structured.hpp"

namespace eomgen::emit {

using GiNaC::ex;

namespace {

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

/// The JSON's opening members: name, (description,) (form,) coordinates, velocities, accelerations, parameters.
std::string json_opening(const model::Model& model, const std::string& form) {
  const auto names = [&](int dots) {
    std::string s = "[";
    for (int i = 0; i < model.dof(); ++i) {
      const auto& j = model.joints[static_cast<std::size_t>(i)];
      s += (i ? ", " : "") + json_string((dots == 0 ? j.q : dots == 1 ? j.qd : j.qdd).get_name());
    }
    return s + "]";
  };
  std::string out = "{\n  \"name\": " + json_string(model.name) + ",\n";
  if (!model.description.empty()) out += "  \"description\": " + json_string(model.description) + ",\n";
  if (!form.empty()) out += "  \"form\": " + json_string(form) + ",\n";
  out += "  \"coordinates\": " + names(0) + ",\n  \"velocities\": " + names(1) + ",\n  \"accelerations\": " + names(2) +
         ",\n  \"parameters\": {";
  for (size_t i = 0; i < model.parameters.size(); ++i) {
    const model::Parameter& p = model.parameters[i];
    if (!std::isfinite(p.value))
      throw EmitError("print: parameters." + p.name, "the default " + model::shortest_decimal(p.value) + " is not finite");
    out += (i ? ", " : "") + json_string(p.name) + ": " + model::shortest_decimal(p.value);
  }
  return out + "}";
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

/// The names of the coordinate vector and its derivatives: theta, q... when every joint shares
/// one base name, q otherwise.
struct VectorNames {
  std::string q, qd, qdd;
};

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

GiNaC::matrix group_matrix(const GiNaC::matrix& m, const std::vector<GiNaC::symbol>& masses, const ExpressionPrinter& order) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = group_for_reading(m(r, k), masses, order);
  return out;
}

/// The terms of tau_r as the notes write them, in groups: M_r1 qdd_1 + ... | c_r | g_r | friction_r.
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

/// tau_r in LaTeX, a line per group after the first: a &= M qdd \\ &\quad + c \\ ...; with
/// `break_long`, a group too wide for a line goes on as many lines as it needs, its wide
/// terms broken inside their parentheses (latex_breaking.hpp).
std::string latex_tau(const GroupedEquations& ge, const symbolic::Equations& eq, int r, const ExpressionPrinter& p,
                      bool break_long) {
  std::string out;
  bool first = true;
  for (const auto& group : tau_groups(ge, eq, r, p)) {
    if (group.empty()) continue;
    const bool long_group = break_long && !latex_fits(latex_width(ExpressionPrinter::join(group)));
    out += long_group ? latex_lines(split_wide_terms(group), !first) : latex_lines(group, !first, std::string::npos);
    first = false;
  }
  return first ? "0" : out;
}

/// A heading of a LaTeX fragment: a comment, or set by options.latex_heading.
std::string latex_heading(const PrintOptions& options, const std::string& heading) {
  if (options.latex_heading.empty()) return "\n% " + heading + "\n";
  return "\n\\" + options.latex_heading + "{" + latex_escape(heading) + "}\n";
}

bool has_friction(const GroupedEquations& ge) {
  for (unsigned r = 0; r < ge.friction.rows(); ++r)
    if (!ge.friction(r, 0).is_zero()) return true;
  return false;
}

// ---- text -----------------------------------------------------------------------------------

std::string print_text(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                       const PrintOptions& options) {
  const Style style = options.ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style, options.digits);
  const VectorNames v = vector_names(model, style);
  const int n = model.dof();
  const std::string tau = style == Style::unicode ? "τ" : "tau";
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + model.description) << "\n";
  out << tau << " = M(" << v.q << ") " << v.qdd << " + c(" << v.q << ", " << v.qd << ") + g(" << v.q << ")"
      << (has_friction(ge) ? " + friction" : "") << "\n";
  out << coordinates_and_parameters(model, p);
  auto matrix = [&](const char* title, const char* name, const GiNaC::matrix& m) {
    out << "\n" << title << "\n";
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k)
        out << "  " << name << index_text(style, {int(r) + 1, int(k) + 1}) << " = " << p.print(m(r, k)) << "\n";
  };
  auto vector = [&](const char* title, const char* name, const GiNaC::matrix& m) {
    out << "\n" << title << "\n";
    for (unsigned r = 0; r < m.rows(); ++r)
      out << "  " << name << index_text(style, {int(r) + 1}) << " = " << p.print(m(r, 0)) << "\n";
  };
  for (Quantity q : options.only) {
    switch (q) {
      case Quantity::M: matrix(("M(" + v.q + "), the mass matrix:").c_str(), "M", ge.M); break;
      case Quantity::c:
        vector(("c(" + v.q + ", " + v.qd + "), the Coriolis and centripetal terms:").c_str(), "c", ge.c);
        break;
      case Quantity::C:
        matrix(("C(" + v.q + ", " + v.qd + "), the Coriolis matrix (c = C " + v.qd + "):").c_str(), "C", ge.C);
        break;
      case Quantity::g: vector(("g(" + v.q + "), the gravity terms:").c_str(), "g", ge.g); break;
      case Quantity::tau:
        out << "\n" << tau << ", the equations of motion:\n";
        for (int r = 0; r < n; ++r)
          out << "  " << tau << index_text(style, {r + 1}) << " = " << ExpressionPrinter::join(tau_terms(ge, eq, r, p))
              << "\n";
        break;
      case Quantity::K: out << "\nK, the kinetic energy:\n  K = " << p.print(ge.K) << "\n"; break;
      case Quantity::P: out << "\nP, the potential energy:\n  P = " << p.print(ge.P) << "\n"; break;
    }
  }
  return out.str();
}

// ---- LaTeX and Markdown ----------------------------------------------------------------------

/// The LaTeX of one display: a bmatrix for M and C, a column for c and g, aligned lines for tau.
/// With `break_long` (LaTeX, not Markdown), a matrix too wide for the page is printed as one
/// aligned equation per entry (M_{11} &= ...), and long expressions over several lines.
struct LatexBlock {
  std::string heading;
  std::string body;     // the math, without delimiters
  bool aligned = false; // lines with & and \\ (align* in LaTeX, aligned in Markdown)
};

std::vector<LatexBlock> latex_blocks(const model::Model& model, const symbolic::Equations& eq,
                                     const GroupedEquations& ge, const PrintOptions& options, bool break_long) {
  const ExpressionPrinter p(model, Style::latex, options.digits);
  const VectorNames v = vector_names(model, Style::latex);
  const int n = model.dof();
  auto bmatrix = [&](const GiNaC::matrix& m) {
    std::string s = "\\begin{bmatrix}\n";
    for (unsigned r = 0; r < m.rows(); ++r) {
      s += "  ";
      for (unsigned k = 0; k < m.cols(); ++k) s += (k ? " & " : "") + p.print(m(r, k));
      s += r + 1 < m.rows() ? " \\\\\n" : "\n";
    }
    return s + "\\end{bmatrix}";
  };
  auto too_wide = [&](const GiNaC::matrix& m) {
    if (!break_long) return false;
    for (unsigned r = 0; r < m.rows(); ++r) {
      size_t width = 0;
      for (unsigned k = 0; k < m.cols(); ++k) width += latex_width(p.print(m(r, k))) + 3;
      if (!latex_fits(width)) return true;  // the estimate counts \mathbf{C}(q, qd) = in its margin
    }
    return false;
  };
  auto display = [&](const std::string& heading, const std::string& lhs, const char* name, const GiNaC::matrix& m) {
    if (!too_wide(m)) return LatexBlock{heading, lhs + " = " + bmatrix(m)};
    const char* separator = m.rows() > 9 || m.cols() > 9 ? "," : "";
    std::string body;
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k) {
        body += std::string(body.empty() ? "" : " \\\\\n") + name + "_{" + std::to_string(r + 1);
        if (m.cols() > 1) body += separator + std::to_string(k + 1);
        body += "} &= " + latex_fitted(p.terms(m(r, k)));
      }
    return LatexBlock{heading, body, true};
  };
  auto scalar = [&](const std::string& heading, const std::string& name, const ex& e) {
    if (!break_long || latex_fits(latex_width(p.print(e)))) return LatexBlock{heading, name + " = " + p.print(e)};
    return LatexBlock{heading, name + " &= " + latex_fitted(p.terms(e)), true};
  };
  const std::string of_q = "(" + v.q + ")", of_q_qd = "(" + v.q + ", " + v.qd + ")";
  std::vector<LatexBlock> blocks;
  blocks.push_back({"Equations of motion",
                    "\\boldsymbol{\\tau} = \\mathbf{M}" + of_q + v.qdd + " + \\mathbf{c}" + of_q_qd + " + \\mathbf{g}" +
                        of_q + (has_friction(ge) ? " + \\boldsymbol{\\tau}_{f}(" + v.qd + ")" : ""),
                    false});
  for (Quantity q : options.only) {
    switch (q) {
      case Quantity::M: blocks.push_back(display("Mass matrix", "\\mathbf{M}" + of_q, "M", ge.M)); break;
      case Quantity::c:
        blocks.push_back(display("Coriolis and centripetal terms", "\\mathbf{c}" + of_q_qd, "c", ge.c));
        break;
      case Quantity::C: blocks.push_back(display("Coriolis matrix", "\\mathbf{C}" + of_q_qd, "C", ge.C)); break;
      case Quantity::g: blocks.push_back(display("Gravity terms", "\\mathbf{g}" + of_q, "g", ge.g)); break;
      case Quantity::tau: {
        std::string body;
        for (int r = 0; r < n; ++r)
          body += "\\tau_{" + std::to_string(r + 1) + "} &= " + latex_tau(ge, eq, r, p, break_long) +
                  (r + 1 < n ? " \\\\\n" : "");
        blocks.push_back({"Joint torques and forces", body, true});
        break;
      }
      case Quantity::K: blocks.push_back(scalar("Kinetic energy", "K", ge.K)); break;
      case Quantity::P: blocks.push_back(scalar("Potential energy", "P", ge.P)); break;
    }
  }
  return blocks;
}

std::string print_latex(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                        const PrintOptions& options) {
  std::ostringstream out;
  if (!options.standalone)
    out << "% " << model.name << ": the closed-form equations of motion (eomgen print); needs amsmath\n";
  for (const LatexBlock& b : latex_blocks(model, eq, ge, options, true)) {
    out << latex_heading(options, b.heading);
    if (b.aligned)
      out << "\\begin{align*}\n" << b.body << "\n\\end{align*}\n";
    else
      out << "\\[\n" << b.body << "\n\\]\n";
  }
  if (!options.standalone) return out.str();
  std::string body = out.str();
  if (!body.empty()) body.pop_back();  // its final newline: the template's line ends it
  return render("latex_document.tex", embedded_template("latex_document.tex"),
                {{"title", latex_escape(model.name)}, {"description", latex_escape(model.description)}, {"body", body}});
}

std::string print_markdown(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                           const PrintOptions& options) {
  std::ostringstream out;
  out << "# " << model.name << "\n";
  if (!model.description.empty()) out << "\n" << model.description << "\n";
  for (const LatexBlock& b : latex_blocks(model, eq, ge, options, false)) {
    out << "\n## " << b.heading << "\n\n$$\n";
    if (b.aligned)
      out << "\\begin{aligned}\n" << b.body << "\n\\end{aligned}\n";
    else
      out << b.body << "\n";
    out << "$$\n";
  }
  return out.str();
}

// ---- JSON -------------------------------------------------------------------------------------

std::string print_json(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                       const PrintOptions& options) {
  const ExpressionPrinter p(model, Style::ginac);
  const int n = model.dof();
  std::ostringstream out;
  // An entry's text; an EmitError naming it ("print: M[0][1]") if it holds inf or nan.
  const auto entry = [&](const ex& e, const std::string& what) {
    require_finite(e, "print: " + what);
    return json_string(p.print(e));
  };
  auto column = [&](const GiNaC::matrix& m, const std::string& name) {
    std::string s = "[";
    for (unsigned r = 0; r < m.rows(); ++r)
      s += std::string(r ? ",\n    " : "\n    ") + entry(m(r, 0), name + "[" + std::to_string(r) + "]");
    return s + "\n  ]";
  };
  auto rows = [&](const GiNaC::matrix& m, const std::string& name) {
    std::string s = "[";
    for (unsigned r = 0; r < m.rows(); ++r) {
      s += r ? ",\n    [" : "\n    [";
      for (unsigned k = 0; k < m.cols(); ++k)
        s += (k ? ", " : "") + entry(m(r, k), name + "[" + std::to_string(r) + "][" + std::to_string(k) + "]");
      s += "]";
    }
    return s + "\n  ]";
  };
  out << json_opening(model, "");
  for (Quantity q : options.only) {
    out << ",\n  " << json_string(quantity_name(q)) << ": ";
    switch (q) {
      case Quantity::M: out << rows(ge.M, "M"); break;
      case Quantity::c: out << column(ge.c, "c"); break;
      case Quantity::C: out << rows(ge.C, "C"); break;
      case Quantity::g: out << column(ge.g, "g"); break;
      case Quantity::tau: {
        out << "[";
        for (int r = 0; r < n; ++r) {
          require_finite(eq.tau(static_cast<unsigned>(r), 0), "print: tau[" + std::to_string(r) + "]");
          out << (r ? ",\n    " : "\n    ") << json_string(ExpressionPrinter::join(tau_terms(ge, eq, r, p)));
        }
        out << "\n  ],\n  \"friction\": " << column(ge.friction, "friction");
        break;
      }
      case Quantity::K: out << entry(ge.K, "K"); break;
      case Quantity::P: out << entry(ge.P, "P"); break;
    }
  }
  out << "\n}\n";
  return out.str();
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
    ex difference = raw.subs(constant_double_angles(raw, order)).expand();
    if (!difference.is_zero()) difference = difference.normal();
    if (!difference.is_zero())
      throw std::logic_error("tau != M qdd + c + g + friction for joint " + std::to_string(r + 1) +
                             " (a bug in eomgen::symbolic)");
  }
  return ge;
}

std::string print_equations(const model::Model& model, const symbolic::Equations& eq, const PrintOptions& options) {
  const GroupedEquations ge = group_equations(model, eq);
  switch (options.format) {
    case Format::text: return print_text(model, eq, ge, options);
    case Format::latex: return print_latex(model, eq, ge, options);
    case Format::markdown: return print_markdown(model, eq, ge, options);
    case Format::json: return print_json(model, eq, ge, options);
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

// ---- The structured form --------------------------------------------------------------------

namespace {

/// One printed quantity of the structured form: its entries over the routine's intermediates.
struct StructuredQuantity {
  Quantity quantity;
  const ir::Output* output;
  bool scalar() const { return quantity == Quantity::K || quantity == Quantity::P; }
  bool matrix() const { return quantity == Quantity::M || quantity == Quantity::C; }
};

std::string structured_text(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                            const PrintOptions& options, bool friction) {
  const Style style = options.ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style, options.digits);
  const VectorNames v = vector_names(model, style);
  const std::string tau = style == Style::unicode ? "τ" : "tau";
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + model.description) << "\n";
  out << tau << " = M(" << v.q << ") " << v.qdd << " + c(" << v.q << ", " << v.qd << ") + g(" << v.q << ")"
      << (friction ? " + friction" : "") << "\n";
  out << coordinates_and_parameters(model, p);
  out << "\nThe structured form: " << r.assignments.size() << " intermediate quantities, each computed once ("
      << r.ops().text() << " in all).\n";
  out << "\nIntermediate quantities:\n";
  for (const auto& a : r.assignments) out << "  " << p.print(a.target) << " = " << p.print(a.value) << "\n";
  for (const StructuredQuantity& sq : qs) {
    const ir::Output& o = *sq.output;
    switch (sq.quantity) {
      case Quantity::M: out << "\nM(" << v.q << "), the mass matrix (symmetric):\n"; break;
      case Quantity::c: out << "\nc(" << v.q << ", " << v.qd << "), the Coriolis and centripetal terms:\n"; break;
      case Quantity::C: out << "\nC(" << v.q << ", " << v.qd << "), the Coriolis matrix (c = C " << v.qd << "):\n"; break;
      case Quantity::g: out << "\ng(" << v.q << "), the gravity terms:\n"; break;
      case Quantity::tau:
        out << "\n" << tau << " = M " << v.qdd << " + c + g, " << (model.floating_base ? "Newton-Euler" : "Lagrange's equations")
            << ":\n";
        break;
      case Quantity::K: out << "\nK, the kinetic energy:\n"; break;
      case Quantity::P: out << "\nP, the potential energy:\n"; break;
    }
    const std::string name = sq.quantity == Quantity::tau ? tau : quantity_name(sq.quantity);
    for (unsigned i = 0; i < o.rows; ++i)
      for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) {
        const std::string index = sq.scalar()   ? ""
                                  : sq.matrix() ? index_text(style, {int(i) + 1, int(k) + 1})
                                                : index_text(style, {int(i) + 1});
        out << "  " << name << index << " = " << p.print(o.at(i, k)) << "\n";
      }
  }
  return out.str();
}

std::string structured_latex_body(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                                  const PrintOptions& options, bool markdown, std::ostringstream& out) {
  const ExpressionPrinter p(model, Style::latex, options.digits);
  const auto block = [&](const std::string& heading, const std::vector<std::pair<std::string, std::string>>& lines) {
    if (lines.empty()) return;
    out << (markdown ? "\n## " + heading + "\n\n$$\n\\begin{aligned}\n" : latex_heading(options, heading) + "\\begin{align*}\n");
    for (std::size_t k = 0; k < lines.size(); ++k)
      out << "  " << lines[k].first << " &= " << lines[k].second << (k + 1 < lines.size() ? " \\\\\n" : "\n");
    out << (markdown ? "\\end{aligned}\n$$\n" : "\\end{align*}\n");
  };
  // A right-hand side wider than the page goes on over lines (LaTeX; Markdown viewers scroll).
  // The labels (t_{946}, M_{12}) are some 6 units wide.
  const auto rhs = [&](const ex& value) {
    std::string text = p.print(value);
    if (!markdown && !latex_fits(latex_width(text), 6)) text = latex_fitted(p.terms(value), 6);
    return text;
  };
  std::vector<std::pair<std::string, std::string>> lines;
  for (const auto& a : r.assignments) lines.push_back({p.print(a.target), rhs(a.value)});
  block("Intermediate quantities", lines);
  for (const StructuredQuantity& sq : qs) {
    const ir::Output& o = *sq.output;
    lines.clear();
    const std::string name = sq.quantity == Quantity::tau ? "\\tau" : quantity_name(sq.quantity);
    for (unsigned i = 0; i < o.rows; ++i)
      for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) {
        const std::string index = sq.scalar()   ? ""
                                  : sq.matrix() ? "_{" + std::to_string(i + 1) + std::to_string(k + 1) + "}"
                                                : "_{" + std::to_string(i + 1) + "}";
        lines.push_back({name + index, rhs(o.at(i, k))});
      }
    block(std::string(quantity_name(sq.quantity)), lines);
  }
  return out.str();
}

std::string structured_json(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs) {
  const ExpressionPrinter p(model, Style::ginac);
  std::ostringstream out;
  // An entry's text; an EmitError naming it ("print: M[0][1]") if it holds inf or nan.
  const auto entry = [&](const ex& e, const std::string& what) {
    require_finite(e, "print: " + what);
    return json_string(p.print(e));
  };
  out << json_opening(model, "structured") << ",\n  \"intermediates\": [";
  for (std::size_t k = 0; k < r.assignments.size(); ++k) {
    const std::string target = r.assignments[k].target.get_name();
    out << (k ? ",\n    [" : "\n    [") << json_string(target) << ", " << entry(r.assignments[k].value, target) << "]";
  }
  out << "\n  ]";
  for (const StructuredQuantity& sq : qs) {
    const ir::Output& o = *sq.output;
    const std::string name = quantity_name(sq.quantity);
    out << ",\n  " << json_string(name) << ": ";
    if (sq.scalar()) {
      out << entry(o.at(0, 0), name);
      continue;
    }
    out << "[";
    for (unsigned i = 0; i < o.rows; ++i) {
      out << (i ? ",\n    " : "\n    ");
      const std::string row = name + "[" + std::to_string(i) + "]";
      if (!sq.matrix()) {
        out << entry(o.at(i, 0), row);
        continue;
      }
      out << "[";
      for (unsigned k = 0; k < o.cols; ++k)
        out << (k ? ", " : "") << entry(o.symmetric && k < i ? o.at(k, i) : o.at(i, k), row + "[" + std::to_string(k) + "]");
      out << "]";
    }
    out << "\n  ]";
  }
  out << "\n}\n";
  return out.str();
}

}  // namespace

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
  const ir::Routine r = ir::make_routine(eq.dag, "equations", std::move(outputs), {6});
  std::vector<StructuredQuantity> qs;
  for (std::size_t k = 0; k < shown.only.size(); ++k) qs.push_back({shown.only[k], &r.outputs[k]});
  const bool friction = model.has_friction();
  switch (options.format) {
    case Format::text: return structured_text(model, r, qs, options, friction);
    case Format::json: return structured_json(model, r, qs);
    case Format::markdown: {
      std::ostringstream out;
      out << "# " << model.name << ": the structured form\n";
      if (!model.description.empty()) out << "\n" << model.description << "\n";
      return structured_latex_body(model, r, qs, options, true, out);
    }
    case Format::latex: {
      std::ostringstream out;
      if (!options.standalone)
        out << "% " << model.name << ": the structured form of the equations of motion (eomgen print --structured); needs amsmath\n";
      std::string body = structured_latex_body(model, r, qs, options, false, out);
      if (!options.standalone) return body;
      if (!body.empty()) body.pop_back();
      return render("latex_document.tex", embedded_template("latex_document.tex"),
                    {{"title", latex_escape(model.name) + ": the structured form of the equations of motion"},
                     {"description", latex_escape(model.description)},
                     {"body", body}});
    }
  }
  return {};
}

std::string print(const model::Model& model, const PrintOptions& options) {
  if (options.structured || ((model.dof() > symbolic::closed_form_max_dof || model.floating_base) && !options.closed_form))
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
  std::string unidentifiable;
  for (std::size_t k = 0; k < base.unidentifiable.size(); ++k)
    unidentifiable += (k ? ", " : "") + reg.parameters[static_cast<std::size_t>(base.unidentifiable[k])].name;
  std::ostringstream out;
  const std::string summary = fmt::format("{}: {} base parameters of {} standard parameters ({}; {} unidentifiable)", model.name, B, P,
                                          base.exact ? "grouped exactly" : "grouped in 60-digit floating point",
                                          base.unidentifiable.size());
  switch (format) {
    case Format::text: {
      out << summary << "\n";
      const std::string beta = ascii ? "beta" : "β";
      for (std::size_t k = 0; k < B; ++k) {
        const std::string index = ascii ? std::to_string(k + 1) : unicode_name("", std::to_string(k + 1), 0);
        out << fmt::format("{}{} {} = {}\n", beta, index, base.names[k], ExpressionPrinter::join(terms(k)));
      }
      out << "unidentifiable: " << (unidentifiable.empty() ? "none" : unidentifiable) << "\n";
      break;
    }
    case Format::markdown: {
      out << "**" << summary << "**\n\n| | name | base parameter |\n|---|---|---|\n";
      for (std::size_t k = 0; k < B; ++k)
        out << fmt::format("| β{} | `{}` | {} |\n", unicode_name("", std::to_string(k + 1), 0), base.names[k], ExpressionPrinter::join(terms(k)));
      out << "\nUnidentifiable: " << (unidentifiable.empty() ? "none" : unidentifiable) << "\n";
      break;
    }
    case Format::latex: {
      // A group that lets the list break across pages.
      out << "% " << summary << "\n{\\allowdisplaybreaks\n\\begin{align*}\n";
      for (std::size_t k = 0; k < B; ++k) {
        const std::vector<SignedTerm> t = terms(k);
        std::string line = fmt::format("\\beta_{{{}}} &= ", k + 1);
        // Four terms to a line, continued aligned.
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (i && i % 4 == 0) line += " \\\\\n  &\\quad";
          line += (i ? (t[i].negative ? " - " : " + ") : (t[i].negative ? "-" : "")) + t[i].text;
        }
        out << line << (k + 1 < B ? " \\\\\n" : "\n");
      }
      out << "\\end{align*}}\n% unidentifiable: " << (unidentifiable.empty() ? "none" : unidentifiable) << "\n";
      break;
    }
    case Format::json: {
      out << "{\n  \"name\": " << json_string(model.name) << ",\n  \"standard_parameters\": " << P
          << ",\n  \"count\": " << B << ",\n  \"exact\": " << (base.exact ? "true" : "false") << ",\n  \"base_parameters\": [";
      for (std::size_t k = 0; k < B; ++k)
        out << (k ? ",\n    " : "\n    ") << "{\"name\": " << json_string(base.names[k])
            << ", \"expression\": " << json_string(ExpressionPrinter::join(terms(k))) << "}";
      out << "\n  ],\n  \"unidentifiable\": [";
      for (std::size_t k = 0; k < base.unidentifiable.size(); ++k)
        out << (k ? ", " : "") << json_string(reg.parameters[static_cast<std::size_t>(base.unidentifiable[k])].name);
      out << "]\n}\n";
      break;
    }
  }
  return out.str();
}

}  // namespace eomgen::emit
