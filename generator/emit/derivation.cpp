#include "emit/derivation.hpp"

#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "emit/escape.hpp"
#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"
#include "emit/latex_breaking.hpp"
#include "emit/template.hpp"
#include "symbolic/trig.hpp"

namespace eomgen::emit {

using GiNaC::ex;

namespace {


/// How the derivation's names print in one style: x_1, xd_1, K_1, dL/dqd_1, ...
struct Names {
  Style style;
  const ExpressionPrinter& p;

  bool latex() const { return style == Style::latex; }
  std::string index(int i) const {
    const std::string d = std::to_string(i);
    if (style == Style::unicode) return unicode_name("", d, 0);
    if (latex()) return "_{" + d + "}";
    return d;
  }
  std::string indices(int r, int k) const {
    if (latex()) return "_{" + std::to_string(r) + std::to_string(k) + "}";
    return index(r) + index(k);
  }
  /// x_i, or its time derivative with dots = 1.
  std::string coordinate(char axis, int i, int dots) const {
    const std::string a(1, axis);
    if (latex()) return (dots ? "\\dot{" + a + "}" : a) + index(i);
    if (style == Style::unicode) return unicode_name(a, std::to_string(i), dots);
    return a + (dots ? "d" : "") + index(i);
  }
  std::string omega(int i) const {
    if (latex()) return "\\boldsymbol{\\omega}" + index(i);
    return (style == Style::unicode ? "ω" : "omega") + index(i);
  }
  std::string K(const std::string& sub = "") const { return latex() ? "\\mathcal{K}" + sub : "K" + sub; }
  std::string P(const std::string& sub = "") const { return latex() ? "\\mathcal{P}" + sub : "P" + sub; }
  std::string L() const { return latex() ? "\\mathcal{L}" : "L"; }
  std::string partial(const GiNaC::symbol& s) const {
    if (latex()) return "\\frac{\\partial \\mathcal{L}}{\\partial " + p.print(s) + "}";
    if (style == Style::unicode) return "∂L/∂" + p.print(s);
    return "dL/d" + p.print(s);
  }
  std::string ddt(const GiNaC::symbol& s) const {
    if (latex()) return "\\frac{d}{dt}" + partial(s);
    return "d/dt " + partial(s);
  }
  std::string tau(const std::string& sub = "") const {
    if (latex()) return "\\tau" + sub;
    return (style == Style::unicode ? "τ" : "tau") + sub;
  }
  std::string minus() const { return "-"; }
  std::string eq_sign() const { return latex() ? " &= " : " = "; }
};

/// The base name shared by every joint coordinate (theta), or q.
std::string coordinate_base(const model::Model& model) {
  std::string base;
  for (const auto& j : model.joints) {
    const std::string b = split_name(j.q.get_name()).first;
    if (base.empty()) base = b;
    if (b != base) return "q";
  }
  return base.empty() ? "q" : base;
}

/// One line of a step: a label and an expression.
struct Line {
  std::string label, value;
  std::vector<SignedTerm> terms;  // value's terms, where LaTeX may break a long line (empty: never)
};

struct Section {
  std::string heading;  // plain text (LaTeX-escaped when printed as LaTeX); may hold a formula
  std::string formula;  // the step's general formula, in the style
  std::vector<Line> lines;
  std::vector<model::Text> notes;  // remarks after the lines, plain text, one a line (a body's name is the description's)
  std::vector<std::string> matrix;  // a display before the lines (text: its lines; LaTeX: one formula)
};

/// Text columns of a matrix display, each a column of cells (the bracket's rows).
struct Column {
  std::vector<std::string> cells;
  bool bracket = true;  // a matrix or vector in brackets, else a sign (=, +) on the middle row
};

/// The display width of UTF-8 text: code points, less the combining marks (the dots over θ̇).
std::size_t display_width(const std::string& s) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) continue;
    if (c == 0xCC && i + 1 < s.size()) {
      const auto c2 = static_cast<unsigned char>(s[i + 1]);
      if (c2 >= 0x80 && c2 <= 0xBF) continue;  // U+0300..U+033F
    }
    if (c == 0xCD && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) <= 0xAF) continue;  // ..U+036F
    ++w;
  }
  return w;
}

/// Columns side by side as a matrix equation in text, brackets in Unicode (⎡ ⎢ ⎣) or ASCII ([ ]).
std::vector<std::string> text_display(const std::vector<Column>& columns, int rows, bool unicode) {
  std::vector<std::string> out(static_cast<std::size_t>(rows));
  for (const Column& c : columns) {
    std::size_t width = 0;
    for (const auto& cell : c.cells) width = std::max(width, display_width(cell));
    for (int r = 0; r < rows; ++r) {
      const std::string& cell = c.cells[static_cast<std::size_t>(r)];
      const std::string pad(width - display_width(cell), ' ');
      if (!c.bracket) {
        out[r] += " " + cell + pad + " ";
        continue;
      }
      std::string open = "[", close = "]";
      if (unicode && rows > 1) {
        open = r == 0 ? "⎡" : r + 1 == rows ? "⎣" : "⎢";
        close = r == 0 ? "⎤" : r + 1 == rows ? "⎦" : "⎥";
      }
      out[r] += open + cell + pad + close;
    }
  }
  for (auto& l : out)
    while (!l.empty() && l.back() == ' ') l.pop_back();
  return out;
}

template <class Names>
std::vector<std::string> matrix_equation(const model::Model& model, const symbolic::Equations& eq, const Names& nm, int n,
                                         bool friction) {
  (void)model;
  const bool latex = nm.latex();
  const int mid = (n - 1) / 2;
  auto vec = [&](const std::function<std::string(int)>& cell) {
    Column c;
    for (int r = 0; r < n; ++r) c.cells.push_back(cell(r));
    return c;
  };
  auto sign = [&](const std::string& s) {
    Column c{std::vector<std::string>(static_cast<std::size_t>(n)), false};
    c.cells[static_cast<std::size_t>(mid)] = s;
    return c;
  };
  std::vector<Column> cols;
  cols.push_back(vec([&](int r) { return nm.tau(nm.index(r + 1)); }));
  cols.push_back(sign("="));
  for (int k = 0; k < n; ++k)
    cols.push_back(vec([&](int r) { return "M" + nm.indices(r + 1, k + 1); }));
  cols.push_back(vec([&](int r) { return nm.p.print(eq.qdd[r]); }));
  cols.push_back(sign("+"));
  cols.push_back(vec([&](int r) { return "c" + nm.index(r + 1); }));
  cols.push_back(sign("+"));
  cols.push_back(vec([&](int r) { return "g" + nm.index(r + 1); }));
  if (friction) {
    cols.push_back(sign("+"));
    cols.push_back(vec([&](int r) { return latex ? "\\tau_{f" + std::to_string(r + 1) + "}" : "friction" + nm.index(r + 1); }));
  }
  if (!latex) {
    // The matrix M's columns in one bracket: merge the n columns of M.
    std::vector<Column> merged;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (i >= 2 && i < 2 + static_cast<std::size_t>(n)) {
        if (i == 2) merged.push_back(Column{std::vector<std::string>(static_cast<std::size_t>(n)), true});
        std::size_t width = 0;
        for (const auto& cell : cols[i].cells) width = std::max(width, display_width(cell));
        for (int r = 0; r < n; ++r) {
          std::string& m = merged.back().cells[static_cast<std::size_t>(r)];
          const std::string& cell = cols[i].cells[static_cast<std::size_t>(r)];
          m += (i > 2 ? "  " : "") + cell + std::string(width - display_width(cell), ' ');
        }
        continue;
      }
      merged.push_back(cols[i]);
    }
    return text_display(merged, n, nm.style == Style::unicode);
  }
  // LaTeX: bmatrix for each, M's columns joined.
  auto bmatrix = [&](const std::vector<const Column*>& cs) {
    std::string s = "\\begin{bmatrix} ";
    for (int r = 0; r < n; ++r) {
      for (std::size_t k = 0; k < cs.size(); ++k) s += (k ? " & " : "") + cs[k]->cells[static_cast<std::size_t>(r)];
      s += r + 1 < n ? " \\\\ " : " ";
    }
    return s + "\\end{bmatrix}";
  };
  std::string f;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (!cols[i].bracket) {
      f += " " + cols[i].cells[static_cast<std::size_t>(mid)] + " ";
    } else if (i == 2) {
      std::vector<const Column*> m;
      for (int k = 0; k < n; ++k) m.push_back(&cols[2 + static_cast<std::size_t>(k)]);
      f += bmatrix(m);
      i += static_cast<std::size_t>(n) - 1;
    } else {
      f += bmatrix({&cols[i]});
    }
  }
  return {f};
}

std::vector<Section> sections(const model::Model& model, const symbolic::Equations& eq, const DerivationSteps& d,
                              Style style, int digits) {
  const ExpressionPrinter p(model, style, digits);
  const ExpressionPrinter plain(model, style == Style::latex ? Style::ascii : style, digits);  // in a note's plain text
  const Names nm{style, p};
  const int n = model.dof();
  const std::string base = coordinate_base(model);
  const std::string i_sub = style == Style::unicode ? "ᵢ" : (style == Style::latex ? "_{i}" : "_i");
  auto sym = [&](int dots) {
    if (style == Style::latex) {
      const std::string tex = base == "q" ? "q" : eq.q[0].get_TeX_name().substr(0, eq.q[0].get_TeX_name().find("_{"));
      return (dots == 1 ? "\\dot{" + tex + "}" : tex) + i_sub;
    }
    if (style == Style::unicode) return unicode_name(base, "", dots) + i_sub;
    return base + (dots ? "d" : "") + i_sub;
  };
  auto row = [&](const GiNaC::matrix& m) {
    std::string s = style == Style::latex ? "\\begin{bmatrix} " : "(";
    for (unsigned r = 0; r < 3; ++r)
      s += (r ? (style == Style::latex ? " & " : ", ") : "") + p.print(m(r, 0));
    return s + (style == Style::latex ? " \\end{bmatrix}^{T}" : ")");
  };
  auto line = [&](const std::string& label, const ex& e) { return Line{label, p.print(e), p.terms(e)}; };
  // e, linear in vars, as sum_k (coefficient_k) var_k + the rest, each part grouped for reading:
  // dL/dqd_i = (M_i1) qd_1 + ..., d/dt dL/dqd_i = (M_i1) qdd_1 + ... + the rest.
  const ExpressionPrinter order(model, Style::ginac);
  const std::vector<GiNaC::symbol> masses = mass_symbols(model);
  auto regroup = [&](const ex& e) { return group_for_reading(symbolic::linearize_trig(e, eq.angles), masses, order); };
  auto collected = [&](const std::string& label, const ex& e, const std::vector<GiNaC::symbol>& vars) {
    const ex x = e.expand();
    for (const auto& v : vars)
      if (x.degree(v) > 1 || x.ldegree(v) < 0) return line(label, e);
    std::vector<SignedTerm> terms;
    ex rest = x;
    for (const auto& v : vars) {
      const ex c = x.coeff(v, 1);
      if (c.is_zero()) continue;
      terms.push_back(p.coefficient_times(regroup(c), v));
      rest -= c * v;
    }
    for (const auto& t : p.terms(regroup(rest)))
      if (!(t.text == "0" && !t.negative)) terms.push_back(t);
    if (terms.empty()) return line(label, e);
    return Line{label, ExpressionPrinter::join(terms), terms};
  };
  const char axis_names[3] = {'x', 'y', 'z'};
  const bool latex = style == Style::latex;
  const std::string half = latex ? "\\frac{1}{2}" : "1/2";
  const std::string T = style == Style::unicode ? "ᵀ" : "^T";
  std::vector<Section> out;

  // 1. Kinematics: each body apart (a composite link's bodies each at their own centre of mass).
  const int B = static_cast<int>(d.bodies.size());
  const bool composite = B != n;
  Section kin;
  kin.heading = composite ? "1. Kinematics: each body's own centre of mass in {0}, its velocity, and its angular velocity "
                            "in its link's joint frame"
                          : "1. Kinematics: each link's centre of mass in {0}, its velocity, and its angular velocity "
                            "in the link's joint frame";
  for (int i = 0; i < B; ++i) {
    const auto& b = d.bodies[i];
    for (int a = 0; a < 3; ++a)
      if (d.axes[a]) kin.lines.push_back(line(nm.coordinate(axis_names[a], i + 1, 0), b.p(a, 0)));
    for (int a = 0; a < 3; ++a)
      if (d.axes[a]) kin.lines.push_back(line(nm.coordinate(axis_names[a], i + 1, 1), b.v(a, 0)));
    kin.lines.push_back({nm.omega(i + 1), row(b.omega), {}});
  }
  std::string zero;
  for (int a = 0; a < 3; ++a)
    if (!d.axes[a]) zero += std::string(zero.empty() ? "" : " and ") + axis_names[a];
  const std::string whose = composite ? "body's" : "link's";
  if (composite) {
    // Which body is which: body i of link j, its name and mass.
    model::Text which;
    for (int i = 0; i < B; ++i) {
      const auto& b = d.bodies[i];
      which += std::string(i ? "; " : "") + std::to_string(i + 1) + ": " + b.name + " of " +
               model.joints[b.link].link_name + ", mass " + plain.print(b.mass);
    }
    kin.notes.push_back("(the bodies: " + which + ")");
  }
  if (!zero.empty())
    kin.notes.push_back(std::string("(the ") + zero + " components of every " + whose + " position and velocity are zero)");
  out.push_back(kin);

  // 2. The bodies' energies.
  Section energy;
  energy.heading = composite ? "2. Each body's kinetic and potential energy" : "2. Each link's kinetic and potential energy";
  if (latex) {
    energy.formula = "\\mathcal{K}_{i} = \\frac{1}{2} m_{i} \\mathbf{v}_{i}^{T} \\mathbf{v}_{i} + \\frac{1}{2} "
                     "\\boldsymbol{\\omega}_{i}^{T} \\mathbf{I}_{i} \\boldsymbol{\\omega}_{i}, \\quad "
                     "\\mathcal{P}_{i} = -m_{i} \\mathbf{g}^{T} \\mathbf{p}_{i}";
  } else {
    const std::string w = style == Style::unicode ? "ω" : "omega";
    energy.formula = "K" + i_sub + " = " + half + " m" + i_sub + " v" + i_sub + T + " v" + i_sub + " + " + half + " " + w +
                     i_sub + T + " I" + i_sub + " " + w + i_sub + ",  P" + i_sub + " = -m" + i_sub + " g" + T + " p" + i_sub;
  }
  for (int i = 0; i < B; ++i) {
    energy.lines.push_back(line(nm.K(nm.index(i + 1)), d.bodies[i].K));
    energy.lines.push_back(line(nm.P(nm.index(i + 1)), d.bodies[i].P));
  }
  bool armature = false;
  for (const auto& j : model.joints) armature = armature || !j.armature.is_zero();
  if (armature) energy.notes.push_back(std::string("(K of a ") + (composite ? "link's first body" : "link") +
                              " includes its joint's rotor inertia, 1/2 I_a qd^2)");
  out.push_back(energy);

  // 3. The Lagrangian: L = K - P with K's terms and P's apart, as a student writes it.
  Section lag;
  lag.heading = "3. The Lagrangian";
  std::string sumK, sumP;
  for (int i = 0; i < B; ++i) {
    sumK += (i ? " + " : "") + nm.K(nm.index(i + 1));
    sumP += (i ? " + " : "") + nm.P(nm.index(i + 1));
  }
  lag.formula = nm.K() + " = " + sumK + (latex ? ", \\quad " : ",  ") + nm.P() + " = " + sumP +
                (latex ? ", \\quad " : ",  ") + nm.L() + " = " + nm.K() + " " + nm.minus() + " " + nm.P();
  lag.lines.push_back(line(nm.K(), d.K));
  lag.lines.push_back(line(nm.P(), d.P));
  {
    std::vector<SignedTerm> terms;
    for (const auto& t : p.terms(d.K))
      if (!(t.text == "0" && !t.negative)) terms.push_back(t);
    const std::vector<SignedTerm> pot = p.terms(d.P);
    if (pot.size() > 1)
      terms.push_back({true, "(" + p.print(d.P) + ")"});  // plain parentheses: LaTeX may break inside them
    else if (!d.P.is_zero())
      terms.push_back({!pot.front().negative, pot.front().text});
    lag.lines.push_back({nm.L(), ExpressionPrinter::join(terms), terms});
  }
  out.push_back(lag);

  // 4. Lagrange's equations, each tau_i collected as the notes write it: the accelerations' terms,
  // then the velocities', then gravity's (and friction's).
  const GroupedEquations& ge = d.grouped;
  bool friction = false;
  for (int r = 0; r < n; ++r) friction = friction || !ge.friction(r, 0).is_zero();
  auto tau_line = [&](int r) {
    std::vector<SignedTerm> terms;
    for (int k = 0; k < n; ++k)
      if (!ge.M(r, k).is_zero()) terms.push_back(p.coefficient_times(ge.M(r, k), eq.qdd[k]));
    for (const ex* part : {&ge.c(r, 0), &ge.g(r, 0), &ge.friction(r, 0)})
      if (!part->is_zero())
        for (const auto& t : p.terms(*part)) terms.push_back(t);
    return Line{nm.tau(nm.index(r + 1)), terms.empty() ? "0" : ExpressionPrinter::join(terms), terms};
  };
  Section eqs;
  eqs.heading = "4. Lagrange's equations";
  if (latex)
    eqs.formula = "\\tau_{i} = \\frac{d}{dt}\\frac{\\partial \\mathcal{L}}{\\partial " + sym(1) +
                  "} - \\frac{\\partial \\mathcal{L}}{\\partial " + sym(0) + "}" +
                  (friction ? " + \\tau_{f,i}" : "");
  else
    eqs.formula = nm.tau(i_sub) + " = d/dt " + (style == Style::unicode ? "∂L/∂" : "dL/d") + sym(1) + " " + nm.minus() +
                  " " + (style == Style::unicode ? "∂L/∂" : "dL/d") + sym(0) + (friction ? " + friction" + i_sub : "");
  for (int r = 0; r < n; ++r) {
    const auto& j = d.joints[r];
    eqs.lines.push_back(collected(nm.partial(eq.qd[r]), j.dL_dqd, eq.qd));
    eqs.lines.push_back(collected(nm.ddt(eq.qd[r]), j.ddt_dL_dqd, eq.qdd));
    eqs.lines.push_back(line(nm.partial(eq.q[r]), j.dL_dq));
    eqs.lines.push_back(tau_line(r));
  }
  out.push_back(eqs);

  // 5. The grouping into M, c, g.
  Section group;
  group.heading = "5. Gathered into the textbook form";
  {
    const std::string q = latex ? "\\boldsymbol{" + sym(0).substr(0, sym(0).size() - i_sub.size()) + "}"
                                : sym(0).substr(0, sym(0).size() - i_sub.size());
    const std::string qd = latex ? "\\dot{" + q + "}" : (style == Style::unicode ? unicode_name(base, "", 1) : base + "d");
    const std::string qdd = latex ? "\\ddot{" + q + "}" : (style == Style::unicode ? unicode_name(base, "", 2) : base + "dd");
    if (latex)
      group.formula = "\\boldsymbol{\\tau} = \\mathbf{M}(" + q + ")" + qdd + " + \\mathbf{c}(" + q + ", " + qd +
                      ") + \\mathbf{g}(" + q + ")" + (friction ? " + \\boldsymbol{\\tau}_{f}(" + qd + ")" : "");
    else
      group.formula = nm.tau() + " = M(" + q + ") " + qdd + " + c(" + q + ", " + qd + ") + g(" + q + ")" +
                      (friction ? " + friction" : "");
  }
  group.matrix = matrix_equation(model, eq, nm, n, friction);
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k) group.lines.push_back(line("M" + nm.indices(r + 1, k + 1), ge.M(r, k)));
  for (int r = 0; r < n; ++r) group.lines.push_back(line("c" + nm.index(r + 1), ge.c(r, 0)));
  for (int r = 0; r < n; ++r) group.lines.push_back(line("g" + nm.index(r + 1), ge.g(r, 0)));
  if (friction)
    for (int r = 0; r < n; ++r)
      group.lines.push_back({(latex ? "\\tau_{f" + std::to_string(r + 1) + "}" : "friction" + nm.index(r + 1)),
                             p.print(ge.friction(r, 0)), p.terms(ge.friction(r, 0))});
  out.push_back(group);
  return out;
}

/// A line's value in LaTeX, over as many lines as the page leaves after labels `label_width` wide
/// (latex_breaking.hpp); a value without terms to break at (a matrix row) as it is.
std::string latex_broken(const Line& l, std::size_t label_width) {
  return l.terms.empty() ? l.value : latex_fitted(l.terms, label_width);
}

std::string print_text(const model::Model& model, const symbolic::Equations& eq, const DerivationSteps& d,
                       const PrintOptions& options) {
  const Style style = options.ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style, options.digits);
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + escape::terminal(model.description)) << "\n";
  out << "The equations of motion derived from the Lagrangian, step by step\n";
  out << coordinates_and_parameters(model, p);
  for (const Section& s : sections(model, eq, d, style, options.digits)) {
    out << "\n" << s.heading << (s.formula.empty() ? ":" : ":\n  " + s.formula) << "\n";
    for (const std::string& m : s.matrix) out << "  " << m << "\n";
    for (const Line& l : s.lines) out << "  " << l.label << " = " << l.value << "\n";
    for (const model::Text& note : s.notes) out << "  " << escape::terminal(note) << "\n";
  }
  return out.str();
}

std::string print_latex(const model::Model& model, const symbolic::Equations& eq, const DerivationSteps& d,
                        const PrintOptions& options) {
  std::ostringstream out;
  const bool prose = options.standalone || !options.latex_heading.empty();
  if (!options.standalone) {
    out << "% " << model.name << ": the derivation of the equations of motion (eomgen print --derivation); needs amsmath\n";
    if (!model.description.empty() && !prose) out << "% " << escape::latex_text(model.description) << "\n";
  }
  if (!options.standalone && !model.description.empty() && prose && options.head) out << "\n" << escape::latex_text(model.description) << "\n";
  // The parameters in the description's own words.
  if (prose && options.head) {
    const ExpressionPrinter p(model, Style::latex, options.digits);
    const std::string list = latex_parameters(model, p);
    if (!list.empty()) out << "\nParameters:\n" << list;
  } else if (!prose) {
    for (const auto& par : model.parameters)
      if (!par.description.empty()) out << "% " << par.name << ": " << escape::latex_text(par.description) << "\n";
  }
  std::vector<Section> all = sections(model, eq, d, Style::latex, options.digits);
  if (!options.gathered_entries && !all.empty()) {
    // The form alone: the document prints M, c and g as matrices right after it.
    all.back().lines.clear();
    all.back().notes.clear();
    all.back().matrix.clear();
  }
  for (const Section& s : all) {
    if (options.standalone || !options.latex_heading.empty())
      out << "\n\\" << (options.standalone ? "subsection*" : options.latex_heading) << "{" << escape::latex_text(s.heading) << "}\n";
    else
      out << "\n% " << s.heading << "\n";
    if (!s.formula.empty()) out << "\\[\n" << s.formula << "\n\\]\n";
    for (const std::string& m : s.matrix) out << "\\[\n" << m << "\n\\]\n";
    if (s.lines.empty()) {
      for (const model::Text& note : s.notes)
        out << (options.standalone || !options.latex_heading.empty() ? "" : "% ") << escape::latex_text(note) << "\n";
      continue;
    }
    out << "\\begin{align*}\n";
    // The label column is as wide as its widest label, on every line.
    size_t label_width = 0;
    for (const Line& l : s.lines) label_width = std::max(label_width, latex_width(l.label));
    for (size_t i = 0; i < s.lines.size(); ++i)
      out << s.lines[i].label << " &= " << latex_broken(s.lines[i], label_width) << (i + 1 < s.lines.size() ? " \\\\\n" : "\n");
    out << "\\end{align*}\n";
    for (const model::Text& note : s.notes)
      out << (options.standalone || !options.latex_heading.empty() ? "" : "% ") << escape::latex_text(note) << "\n";
  }
  if (!options.standalone) return out.str();
  std::string body = out.str();
  if (!body.empty()) body.pop_back();  // its final newline: the template's line ends it
  return render("latex_document.tex", embedded_template("latex_document.tex"),
                {{"title", escape::latex_text(model.name) + ": the derivation of the equations of motion"},
                 {"description", escape::latex_text(model.description)},
                 {"body", body}});
}

/// The bodies the derivation prints for a link: a composite link's parts each (when they still sum
/// to the link: a fixed link merged into it, or a --param edit, leaves the sum), then the
/// attached bodies; else the link's body as one.
std::vector<model::Joint::Part> printed_bodies(const model::Joint& j) {
  std::vector<model::Joint::Part> out;
  bool whole = !j.parts.empty();
  if (whole) {
    // Same mass, first moment and inertia about the joint frame's origin as the link's body.
    auto about_origin = [](const model::Body& b) {
      GiNaC::matrix I = b.inertia;
      const ex cc = b.com(0, 0) * b.com(0, 0) + b.com(1, 0) * b.com(1, 0) + b.com(2, 0) * b.com(2, 0);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned c = 0; c < 3; ++c) I(r, c) = I(r, c) + b.mass * ((r == c ? cc : ex(0)) - b.com(r, 0) * b.com(c, 0));
      return I;
    };
    ex mass = 0;
    GiNaC::matrix moment(3, 1), I(3, 3);
    for (const auto& part : j.parts) {
      mass += part.body.mass;
      moment = moment.add(part.body.com.mul_scalar(part.body.mass));
      I = I.add(about_origin(part.body));
    }
    const GiNaC::matrix I_link = about_origin(j.link);
    whole = (mass - j.link.mass).normal().is_zero();
    for (unsigned r = 0; r < 3 && whole; ++r) {
      whole = (moment(r, 0) - j.link.mass * j.link.com(r, 0)).normal().is_zero();
      for (unsigned c = 0; c < 3 && whole; ++c) whole = (I(r, c) - I_link(r, c)).normal().is_zero();
    }
  }
  if (whole)
    out = j.parts;
  else
    out.push_back({j.link_name, j.link});
  for (std::size_t k = 0; k < j.attached.size(); ++k) out.push_back({"attached body " + std::to_string(k + 1), j.attached[k]});
  return out;
}

}  // namespace

DerivationSteps derivation_steps(const model::Model& model, const symbolic::Equations& eq) {
  const ExpressionPrinter order(model, Style::ginac);
  const std::vector<GiNaC::symbol> masses = mass_symbols(model);
  auto group = [&](const ex& e) { return group_for_reading(symbolic::linearize_trig(e, eq.angles), masses, order); };
  auto group3 = [&](const GiNaC::matrix& m) {
    GiNaC::matrix out(3, 1);
    for (unsigned r = 0; r < 3; ++r) out(r, 0) = group(m(r, 0));
    return out;
  };
  // A position or velocity as the shorter of its trigonometric normal form and its products as
  // they are: (l1 + l2 cos(phi)) cos(theta), not l1 cos(theta) + 1/2 l2 cos(theta - phi) + ...
  auto kinematic3 = [&](const GiNaC::matrix& m) {
    GiNaC::matrix out(3, 1);
    for (unsigned r = 0; r < 3; ++r) {
      const ex normal = group(m(r, 0)), products = group_for_reading(m(r, 0).expand(), masses, order);
      out(r, 0) = order.print(products).size() < order.print(normal).size() ? products : normal;
    }
    return out;
  };
  DerivationSteps d;
  for (int i = 0; i < model.dof(); ++i) {
    const auto& l = eq.links.at(i);
    const model::Joint& j = model.joints[i];
    const std::vector<model::Joint::Part> bodies = printed_bodies(j);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const model::Body& b = bodies[k].body;
      GiNaC::matrix p(3, 1), v(3, 1);
      for (unsigned r = 0; r < 3; ++r) {
        ex pr = l.T.p(r, 0);
        for (unsigned c = 0; c < 3; ++c) pr += l.T.R(r, c) * b.com(c, 0);
        p(r, 0) = pr;
      }
      for (unsigned r = 0; r < 3; ++r) {
        ex vr = 0;
        for (int q = 0; q <= i; ++q) vr += p(r, 0).diff(eq.q[q]) * eq.qd[q];
        v(r, 0) = vr;
      }
      ex K = 0, P = 0;
      for (unsigned r = 0; r < 3; ++r) {
        K += b.mass * v(r, 0) * v(r, 0) / 2;
        for (unsigned c = 0; c < 3; ++c) K += l.omega(r, 0) * b.inertia(r, c) * l.omega(c, 0) / 2;
        P -= b.mass * model.gravity(r, 0) * p(r, 0);
      }
      if (k == 0) K += j.armature * j.qd * j.qd / 2;
      DerivationSteps::Body body{bodies[k].name, i, b.mass, kinematic3(p), kinematic3(v), group3(l.omega), group(K), group(P)};
      for (int a = 0; a < 3; ++a) d.axes[a] = d.axes[a] || !body.p(a, 0).is_zero() || !body.v(a, 0).is_zero();
      d.bodies.push_back(body);
    }
  }
  d.K = group(eq.K);
  d.P = group(eq.P);
  d.L = group(eq.L);
  for (int r = 0; r < model.dof(); ++r) {
    const auto& t = eq.lagrange.at(r);
    d.joints.push_back({group(t.dL_dqd), group(t.ddt_dL_dqd), group(t.dL_dq), group(t.ddt_dL_dqd - t.dL_dq)});
  }
  d.grouped = group_equations(model, eq);
  return d;
}

std::string print_derivation(const model::Model& model, const symbolic::Equations& eq, const PrintOptions& options) {
  if (options.format != Format::text && options.format != Format::latex)
    throw EmitError("print", "--derivation is printed as text or latex, not " +
                    std::string(options.format == Format::json ? "json" : "markdown"));
  const DerivationSteps d = derivation_steps(model, eq);
  return options.format == Format::text ? print_text(model, eq, d, options) : print_latex(model, eq, d, options);
}

std::string print_closed_form_derivation(const model::Model& model, const PrintOptions& options) {
  if (model.dof() > symbolic::closed_form_max_dof)
    throw EmitError("print", model.name + " has " + std::to_string(model.dof()) +
                    " joints; the derivation is printed for up to " + std::to_string(symbolic::closed_form_max_dof) +
                    " joints");
  return print_derivation(model, symbolic::derive_closed_form(model, false, options.progress), options);
}

}  // namespace eomgen::emit
