// `eomgen print` as LaTeX (a fragment, or with --standalone a document) and as Markdown with
// LaTeX math: the closed form, the structured form and the base parameters. LaTeX's lines are
// fitted to the page (latex_breaking.hpp); Markdown viewers scroll.
#include <fmt/format.h>

#include <sstream>

#include "emit/escape.hpp"
#include "emit/latex_breaking.hpp"
#include "emit/print_formats.hpp"
#include "emit/template.hpp"

namespace eomgen::emit::printing {

using GiNaC::ex;

namespace {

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
  return "\n\\" + options.latex_heading + "{" + escape::latex_text(heading) + "}\n";
}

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

std::string structured_body(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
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

}  // namespace

std::string latex_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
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
                {{"title", escape::latex_text(model.name)}, {"description", escape::latex_text(model.description)}, {"body", body}});
}

std::string markdown_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                                   const PrintOptions& options) {
  std::ostringstream out;
  out << "# " << model.name << "\n";
  if (!model.description.empty()) out << "\n" << escape::markdown_text(model.description) << "\n";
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

std::string latex_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                             const PrintOptions& options) {
  std::ostringstream out;
  if (!options.standalone)
    out << "% " << model.name << ": the structured form of the equations of motion (eomgen print --structured); needs amsmath\n";
  std::string body = structured_body(model, r, qs, options, false, out);
  if (!options.standalone) return body;
  if (!body.empty()) body.pop_back();
  return render("latex_document.tex", embedded_template("latex_document.tex"),
                {{"title", escape::latex_text(model.name) + ": the structured form of the equations of motion"},
                 {"description", escape::latex_text(model.description)},
                 {"body", body}});
}

std::string markdown_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                                const PrintOptions& options) {
  std::ostringstream out;
  out << "# " << model.name << ": the structured form\n";
  if (!model.description.empty()) out << "\n" << escape::markdown_text(model.description) << "\n";
  return structured_body(model, r, qs, options, true, out);
}

std::string latex_base_parameters(const BaseParameterList& list) {
  std::ostringstream out;
  const std::size_t B = list.names.size();
  // A group that lets the list break across pages.
  out << "% " << list.summary << "\n{\\allowdisplaybreaks\n\\begin{align*}\n";
  for (std::size_t k = 0; k < B; ++k) {
    const std::vector<SignedTerm>& t = list.terms[k];
    std::string line = fmt::format("\\beta_{{{}}} &= ", k + 1);
    // Four terms to a line, continued aligned.
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i && i % 4 == 0) line += " \\\\\n  &\\quad";
      line += (i ? (t[i].negative ? " - " : " + ") : (t[i].negative ? "-" : "")) + t[i].text;
    }
    out << line << (k + 1 < B ? " \\\\\n" : "\n");
  }
  out << "\\end{align*}}\n% unidentifiable: " << list.unidentifiable_text([](const model::Text& t) { return escape::latex_text(t); }) << "\n";
  return out.str();
}

std::string markdown_base_parameters(const BaseParameterList& list) {
  std::ostringstream out;
  out << "**" << list.summary << "**\n\n| | name | base parameter |\n|---|---|---|\n";
  for (std::size_t k = 0; k < list.names.size(); ++k)
    out << fmt::format("| β{} | `{}` | {} |\n", unicode_name("", std::to_string(k + 1), 0), escape::markdown_text(list.names[k]),
                       ExpressionPrinter::join(list.terms[k]));
  out << "\nUnidentifiable: " << list.unidentifiable_text(escape::markdown_text) << "\n";
  return out.str();
}

}  // namespace eomgen::emit::printing
