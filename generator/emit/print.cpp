#include "emit/print.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"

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


std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '_': case '%': case '&': case '#': case '$': case '{': case '}': out += std::string("\\") + ch; break;
      case '\\': out += "\\textbackslash{}"; break;
      case '^': out += "\\^{}"; break;
      case '~': out += "\\~{}"; break;
      default: out += ch;
    }
  }
  return out;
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

/// tau_r in LaTeX, a line per group after the first: a &= M qdd \\ &\quad + c \\ ...
std::string latex_tau(const GroupedEquations& ge, const symbolic::Equations& eq, int r, const ExpressionPrinter& p) {
  std::string out;
  bool first = true;
  for (const auto& group : tau_groups(ge, eq, r, p)) {
    if (group.empty()) continue;
    if (first) {
      out += ExpressionPrinter::join(group);
      first = false;
      continue;
    }
    std::vector<SignedTerm> rest(group.begin() + 1, group.end());
    out += " \\\\\n  &\\quad " + std::string(group[0].negative ? "- " : "+ ") + group[0].text;
    for (const auto& t : rest) out += (t.negative ? " - " : " + ") + t.text;
  }
  return first ? "0" : out;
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
  const ExpressionPrinter p(model, style);
  const VectorNames v = vector_names(model, style);
  const int n = model.dof();
  const std::string tau = style == Style::unicode ? "τ" : "tau";
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + model.description) << "\n";
  out << tau << " = M(" << v.q << ") " << v.qdd << " + c(" << v.q << ", " << v.qd << ") + g(" << v.q << ")"
      << (has_friction(ge) ? " + friction" : "") << "\n";
  out << "coordinates:";
  for (int i = 0; i < n; ++i) out << (i ? ", " : " ") << p.print(eq.q[i]);
  out << "\n";
  if (!model.parameters.empty()) {
    out << "parameters:";
    for (size_t i = 0; i < model.parameters.size(); ++i) {
      const auto& par = model.parameters[i];
      out << (i ? ", " : " ") << p.print(par.symbol) << " = " << model::shortest_decimal(par.value)
          << (par.unit.empty() ? "" : " " + par.unit);
    }
    out << "\n";
  }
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
struct LatexBlock {
  std::string heading;
  std::string body;     // the math, without delimiters
  bool aligned = false; // lines with & and \\ (align* in LaTeX, aligned in Markdown)
};

std::vector<LatexBlock> latex_blocks(const model::Model& model, const symbolic::Equations& eq,
                                     const GroupedEquations& ge, const PrintOptions& options) {
  const ExpressionPrinter p(model, Style::latex);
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
  const std::string of_q = "(" + v.q + ")", of_q_qd = "(" + v.q + ", " + v.qd + ")";
  std::vector<LatexBlock> blocks;
  blocks.push_back({"Equations of motion",
                    "\\boldsymbol{\\tau} = \\mathbf{M}" + of_q + v.qdd + " + \\mathbf{c}" + of_q_qd + " + \\mathbf{g}" +
                        of_q + (has_friction(ge) ? " + \\boldsymbol{\\tau}_{f}(" + v.qd + ")" : ""),
                    false});
  for (Quantity q : options.only) {
    switch (q) {
      case Quantity::M: blocks.push_back({"Mass matrix", "\\mathbf{M}" + of_q + " = " + bmatrix(ge.M)}); break;
      case Quantity::c:
        blocks.push_back({"Coriolis and centripetal terms", "\\mathbf{c}" + of_q_qd + " = " + bmatrix(ge.c)});
        break;
      case Quantity::C:
        blocks.push_back({"Coriolis matrix", "\\mathbf{C}" + of_q_qd + " = " + bmatrix(ge.C)});
        break;
      case Quantity::g: blocks.push_back({"Gravity terms", "\\mathbf{g}" + of_q + " = " + bmatrix(ge.g)}); break;
      case Quantity::tau: {
        std::string body;
        for (int r = 0; r < n; ++r)
          body += "\\tau_{" + std::to_string(r + 1) + "} &= " + latex_tau(ge, eq, r, p) +
                  (r + 1 < n ? " \\\\\n" : "");
        blocks.push_back({"Joint torques and forces", body, true});
        break;
      }
      case Quantity::K: blocks.push_back({"Kinetic energy", "K = " + p.print(ge.K)}); break;
      case Quantity::P: blocks.push_back({"Potential energy", "P = " + p.print(ge.P)}); break;
    }
  }
  return blocks;
}

std::string print_latex(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                        const PrintOptions& options) {
  std::ostringstream out;
  if (options.standalone) {
    out << "\\documentclass{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n\\begin{document}\n"
        << "\\section*{" << latex_escape(model.name) << "}\n";
    if (!model.description.empty()) out << latex_escape(model.description) << "\n";
  } else {
    out << "% " << model.name << ": the closed-form equations of motion (eomgen print); needs amsmath\n";
  }
  for (const LatexBlock& b : latex_blocks(model, eq, ge, options)) {
    out << "\n% " << b.heading << "\n";
    if (b.aligned)
      out << "\\begin{align*}\n" << b.body << "\n\\end{align*}\n";
    else
      out << "\\[\n" << b.body << "\n\\]\n";
  }
  if (options.standalone) out << "\n\\end{document}\n";
  return out.str();
}

std::string print_markdown(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                           const PrintOptions& options) {
  std::ostringstream out;
  out << "# " << model.name << "\n";
  if (!model.description.empty()) out << "\n" << model.description << "\n";
  for (const LatexBlock& b : latex_blocks(model, eq, ge, options)) {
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
  auto names = [&](const std::vector<GiNaC::symbol>& syms) {
    std::string s = "[";
    for (size_t i = 0; i < syms.size(); ++i) s += (i ? ", " : "") + json_string(syms[i].get_name());
    return s + "]";
  };
  auto column = [&](const GiNaC::matrix& m) {
    std::string s = "[";
    for (unsigned r = 0; r < m.rows(); ++r) s += std::string(r ? ",\n    " : "\n    ") + json_string(p.print(m(r, 0)));
    return s + "\n  ]";
  };
  auto rows = [&](const GiNaC::matrix& m) {
    std::string s = "[";
    for (unsigned r = 0; r < m.rows(); ++r) {
      s += r ? ",\n    [" : "\n    [";
      for (unsigned k = 0; k < m.cols(); ++k) s += (k ? ", " : "") + json_string(p.print(m(r, k)));
      s += "]";
    }
    return s + "\n  ]";
  };
  out << "{\n  \"name\": " << json_string(model.name) << ",\n";
  out << "  \"coordinates\": " << names(eq.q) << ",\n";
  out << "  \"velocities\": " << names(eq.qd) << ",\n";
  out << "  \"accelerations\": " << names(eq.qdd) << ",\n";
  out << "  \"parameters\": {";
  for (size_t i = 0; i < model.parameters.size(); ++i)
    out << (i ? ", " : "") << json_string(model.parameters[i].name) << ": " << model::shortest_decimal(model.parameters[i].value);
  out << "}";
  for (Quantity q : options.only) {
    out << ",\n  " << json_string(quantity_name(q)) << ": ";
    switch (q) {
      case Quantity::M: out << rows(ge.M); break;
      case Quantity::c: out << column(ge.c); break;
      case Quantity::C: out << rows(ge.C); break;
      case Quantity::g: out << column(ge.g); break;
      case Quantity::tau: {
        out << "[";
        for (int r = 0; r < n; ++r)
          out << (r ? ",\n    " : "\n    ") << json_string(ExpressionPrinter::join(tau_terms(ge, eq, r, p)));
        out << "\n  ],\n  \"friction\": " << column(ge.friction);
        break;
      }
      case Quantity::K: out << json_string(p.print(ge.K)); break;
      case Quantity::P: out << json_string(p.print(ge.P)); break;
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
    throw EmitError("print: unknown --format '" + format + "' (expected text, latex, markdown or json)");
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
        throw EmitError("print: unknown --only item '" + item + "' (expected a comma-separated list of M, c, C, g, tau, K, P)");
    }
    if (only.back() == ',') throw EmitError("print: unknown --only item '' (expected a comma-separated list of M, c, C, g, tau, K, P)");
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
    ex difference = (printed - eq.tau(r, 0) - eq.friction(r, 0)).expand();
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
    throw EmitError("print: " + model.name + " has " + std::to_string(model.dof()) +
                    " joints; the closed form is printed for up to " + std::to_string(symbolic::closed_form_max_dof) +
                    " joints (--closed-form prints it anyway) and the structured form is not implemented yet");
  return print_equations(model, symbolic::derive_closed_form(model, options.closed_form), options);
}

}  // namespace eomgen::emit
