// `eomgen print --newton-euler` and `--closed-form-matrices` (newton_euler_print.hpp): the
// notes' quantities derived symbolically, checked against Lagrange's equations, and written as
// sections of items that the three formats print alike.
#include "emit/newton_euler_print.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "emit/escape.hpp"
#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"
#include "emit/grouping.hpp"
#include "emit/latex_breaking.hpp"
#include "emit/print_formats.hpp"
#include "emit/template.hpp"
#include "eomgen/crba.hpp"
#include "model/to_runtime.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/structured.hpp"
#include "symbolic/trig.hpp"

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::matrix;
using printing::VectorNames;
using printing::vector_names;

namespace {

// ---- The notes' algebra on GiNaC matrices ----

matrix skew(const matrix& v) {
  return matrix(3, 3, GiNaC::lst{0, -v(2, 0), v(1, 0), v(2, 0), 0, -v(0, 0), -v(1, 0), v(0, 0), 0});
}

/// [Ad_T] = [[R, 0], [[p] R, R]].
matrix adjoint(const model::Pose& T) {
  matrix out(6, 6);
  const matrix pR = skew(T.p).mul(T.R);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned k = 0; k < 3; ++k) {
      out(r, k) = T.R(r, k);
      out(r + 3, k + 3) = T.R(r, k);
      out(r + 3, k) = pR(r, k);
    }
  return out;
}

/// [ad_V] = [[[w], 0], [[v], [w]]].
matrix ad(const matrix& V) {
  matrix out(6, 6);
  const matrix w = skew(model::vec3(V(0, 0), V(1, 0), V(2, 0))), v = skew(model::vec3(V(3, 0), V(4, 0), V(5, 0)));
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned k = 0; k < 3; ++k) {
      out(r, k) = w(r, k);
      out(r + 3, k + 3) = w(r, k);
      out(r + 3, k) = v(r, k);
    }
  return out;
}

matrix zeros(unsigned rows, unsigned cols) { return matrix(rows, cols); }

/// The trigonometric normal form of every entry (closed_form.cpp's), after `at` is substituted
/// (--at: numbers, evaluated in floating point).
struct Normal {
  std::vector<GiNaC::symbol> angles;
  GiNaC::exmap at;
  ex operator()(const ex& e) const {
    if (!at.empty()) {
      const ex x = e.subs(at).evalf();
      // Rounding where an exact zero is meant (cos(pi/2) of a frame's rotation): printed 0.
      if (GiNaC::is_a<GiNaC::numeric>(x)) return std::abs(GiNaC::ex_to<GiNaC::numeric>(x).to_double()) < 1e-13 ? ex(0) : x;
      return symbolic::drop_float_noise_per_monomial(symbolic::linearize_trig(x, angles));
    }
    return symbolic::drop_float_noise_per_monomial(symbolic::linearize_trig(e, angles));
  }
  matrix operator()(const matrix& m) const {
    matrix out(m.rows(), m.cols());
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = (*this)(m(r, k));
    return out;
  }
  model::Pose operator()(const model::Pose& T) const { return {(*this)(T.R), (*this)(T.p)}; }
};

Normal normal_for(const model::Model& model, const GiNaC::exmap& at = {}) {
  Normal n;
  for (const auto& j : model.joints) n.angles.push_back(j.q);
  for (const auto& p : model.parameters) n.angles.push_back(p.symbol);
  n.at = at;
  return n;
}

std::vector<model::Pose> joint_transforms(const model::Model& model, const std::vector<NotesLink>& links, const Normal& normal) {
  std::vector<model::Pose> T;
  for (std::size_t i = 0; i < links.size(); ++i)
    T.push_back(normal(model::screw_motion(links[i].A, -model.joints[i].q) * links[i].M));
  return T;
}

/// How two derivations of one quantity agree: their difference is 0 in the normal form
/// (exact), or only floating-point rounding is left, every term of the difference a decimal
/// coefficient below 1e-12 of the largest coefficient of the reference (a description's decimal
/// lengths: the two derivations round their sums apart), or they differ.
enum class Agreement { exact, rounding, differs };

GiNaC::numeric coefficient_of(const ex& term) {
  if (GiNaC::is_a<GiNaC::numeric>(term)) return GiNaC::ex_to<GiNaC::numeric>(term);
  GiNaC::numeric c = 1;
  if (GiNaC::is_a<GiNaC::mul>(term))
    for (std::size_t k = 0; k < term.nops(); ++k)
      if (GiNaC::is_a<GiNaC::numeric>(term.op(k))) c *= GiNaC::ex_to<GiNaC::numeric>(term.op(k));
  return c;
}


Agreement agreement(const ex& a, const ex& reference, const std::vector<GiNaC::symbol>& angles) {
  const ex d = symbolic::linearize_trig(a - reference, angles).expand();
  if (d.is_zero() || d.normal().is_zero()) return Agreement::exact;
  double largest = 0;
  for (const ex& t : terms_of(symbolic::linearize_trig(reference, angles).expand()))
    largest = std::max(largest, std::abs(coefficient_of(t).to_double()));
  for (const ex& t : terms_of(d)) {
    const GiNaC::numeric c = coefficient_of(t);
    if (c.is_rational() || !(std::abs(c.to_double()) <= 1e-12 * largest)) return Agreement::differs;
  }
  return Agreement::rounding;
}

constexpr const char* rounding_note = ", but for floating-point rounding below 1e-12 of the largest coefficient";

/// The difference of two expressions in the normal form, as text cut to a line's length.
std::string difference_text(const ex& a, const ex& reference, const std::vector<GiNaC::symbol>& angles) {
  std::ostringstream out;
  out << symbolic::linearize_trig(a - reference, angles).expand();
  std::string text = out.str();
  return text.size() > 300 ? text.substr(0, 300) + "..." : text;
}

}  // namespace

std::vector<NotesLink> notes_links(const model::Model& model) {
  if (model.floating_base)
    throw EmitError("print", model.name + " has a floating base; the notes' Newton-Euler steps and closed-form matrices are for fixed bases");
  if (model.coupled())
    throw EmitError("print", model.name + " has coupled joints (mimic); the notes' Newton-Euler steps and closed-form matrices are for "
                             "independent joints");
  symbolic::check_derivable(model);
  std::vector<NotesLink> out;
  for (const model::Joint& j : model.joints) {
    NotesLink l;
    l.parent = j.parent;
    // {i} is {j_i} moved to the link's centre of mass: C_i = {i} in {j_i}.
    const model::Pose C_i{model::identity3(), j.link.com};
    const model::Pose C_p = j.parent >= 0 ? model::Pose{model::identity3(), model.joints[static_cast<std::size_t>(j.parent)].link.com}
                                          : model::Pose{};
    l.M = C_i.inverse() * j.origin.inverse() * C_p;
    l.A = adjoint(C_i.inverse()).mul(j.screw);
    for (unsigned r = 0; r < 6; ++r) l.A(r, 0) = l.A(r, 0).expand();
    // G_i about {i}: each body's inertia moved from its centre of mass d (in {i}) by Steiner.
    l.G = zeros(6, 6);
    for (const model::Body& b : j.bodies()) {
      const matrix d = skew(b.com.sub(j.link.com));
      const matrix I = b.inertia.add(d.transpose().mul(d).mul_scalar(b.mass));
      const matrix md = d.mul_scalar(b.mass);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned k = 0; k < 3; ++k) {
          l.G(r, k) += I(r, k);
          l.G(r, k + 3) += md(r, k);
          l.G(r + 3, k) += md(k, r);
          if (r == k) l.G(r + 3, k + 3) += b.mass;
        }
    }
    for (unsigned r = 0; r < 6; ++r)
      for (unsigned k = 0; k < 6; ++k) l.G(r, k) = l.G(r, k).expand();
    out.push_back(l);
  }
  return out;
}

namespace {

NewtonEulerSteps newton_euler_with(const model::Model& model, const std::vector<NotesLink>& links, const Normal& normal,
                                   const symbolic::Progress& progress) {
  const std::size_t n = links.size();
  NewtonEulerSteps s;
  s.T = joint_transforms(model, links, normal);
  matrix Vd0(6, 1);
  for (unsigned r = 0; r < 3; ++r) Vd0(r + 3, 0) = -model.gravity(r, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (progress) progress(fmt::format("Newton-Euler: forward, link {}/{}", i + 1, n));
    const model::Joint& j = model.joints[i];
    const matrix Ad = adjoint(s.T[i]);
    const int p = links[i].parent;
    const matrix V_p = p >= 0 ? s.V[static_cast<std::size_t>(p)] : zeros(6, 1);
    const matrix Vd_p = p >= 0 ? s.Vd[static_cast<std::size_t>(p)] : Vd0;
    const matrix V = normal(Ad.mul(V_p).add(links[i].A.mul_scalar(j.qd)));
    s.V.push_back(V);
    s.Vd.push_back(normal(Ad.mul(Vd_p).add(ad(V).mul(links[i].A).mul_scalar(j.qd)).add(links[i].A.mul_scalar(j.qdd))));
  }
  s.F.assign(n, zeros(6, 1));
  s.tau = matrix(static_cast<unsigned>(n), 1);
  for (std::size_t k = n; k-- > 0;) {
    if (progress) progress(fmt::format("Newton-Euler: backward, link {}/{}", k + 1, n));
    const matrix& G = links[k].G;
    matrix F = G.mul(s.Vd[k]).sub(ad(s.V[k]).transpose().mul(G).mul(s.V[k]));
    for (std::size_t c = k + 1; c < n; ++c)
      if (links[c].parent == static_cast<int>(k)) F = F.add(adjoint(s.T[c]).transpose().mul(s.F[c]));
    s.F[k] = normal(F);
    const model::Joint& j = model.joints[k];
    s.tau(static_cast<unsigned>(k), 0) = normal(s.F[k].transpose().mul(links[k].A)(0, 0) + j.armature * j.qdd);
  }
  return s;
}

ClosedFormMatrices closed_form_with(const model::Model& model, const std::vector<NotesLink>& links, const Normal& normal,
                                    const symbolic::Progress& progress) {
  const unsigned n = static_cast<unsigned>(links.size()), N = 6 * n;
  ClosedFormMatrices cf;
  cf.T = joint_transforms(model, links, normal);
  cf.W = zeros(N, N);
  cf.L = zeros(N, N);
  cf.A = zeros(N, n);
  cf.G = zeros(N, N);
  std::vector<matrix> Ad;
  for (unsigned i = 0; i < n; ++i) Ad.push_back(adjoint(cf.T[i]));
  const auto set_block = [](matrix& m, unsigned bi, unsigned bk, const matrix& b) {
    for (unsigned r = 0; r < b.rows(); ++r)
      for (unsigned k = 0; k < b.cols(); ++k) m(6 * bi + r, b.cols() == 1 ? bk : 6 * bk + k) = b(r, k);
  };
  // L's block (i, j) is [Ad_{T_{i,j}}] = [Ad_{T_{i,lambda(i)}}] [Ad_{T_{lambda(i),j}}] for j = i or
  // an ancestor of i; the sum I + W + ... + W^{n-1}.
  std::vector<std::vector<matrix>> Lb(n, std::vector<matrix>(n));
  for (unsigned i = 0; i < n; ++i) {
    if (progress) progress(fmt::format("closed-form matrices: row {}/{} of L", i + 1, n));
    matrix I6(6, 6);
    for (unsigned r = 0; r < 6; ++r) I6(r, r) = 1;
    Lb[i][i] = I6;
    set_block(cf.L, i, i, I6);
    set_block(cf.A, i, i, links[i].A);
    set_block(cf.G, i, i, links[i].G);
    const int p = links[i].parent;
    if (p < 0) continue;
    set_block(cf.W, i, static_cast<unsigned>(p), normal(Ad[i]));
    for (unsigned jj = 0; jj <= static_cast<unsigned>(p); ++jj)
      if (Lb[static_cast<unsigned>(p)][jj].rows() == 6) {
        Lb[i][jj] = normal(Ad[i].mul(Lb[static_cast<unsigned>(p)][jj]));
        set_block(cf.L, i, jj, Lb[i][jj]);
      }
  }
  if (progress) progress("closed-form matrices: M = A^T L^T G L A");
  const matrix LA = cf.L.mul(cf.A);
  const matrix M = LA.transpose().mul(cf.G).mul(LA);
  cf.M = matrix(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned k = 0; k < n; ++k) cf.M(r, k) = normal(M(r, k) + (r == k ? model.joints[r].armature : ex(0)));
  return cf;
}

}  // namespace

NewtonEulerSteps newton_euler_steps(const model::Model& model, const std::vector<NotesLink>& links) {
  return newton_euler_with(model, links, normal_for(model), {});
}

ClosedFormMatrices closed_form_matrices(const model::Model& model, const std::vector<NotesLink>& links) {
  return closed_form_with(model, links, normal_for(model), {});
}

std::vector<double> parse_joint_values(const std::string& text, const model::Model& model) {
  const std::size_t n = static_cast<std::size_t>(model.dof());
  if (model.floating_base || model.coupled()) notes_links(model);  // refused before its values are counted
  if (text.rfind("q=", 0) != 0)
    throw UsageError("--at", "expected q=VALUES (one number per joint, comma-separated: q=0.1,0.2), found '" + text + "'");
  std::vector<double> out;
  const std::string list = text.substr(2);
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value))
      throw UsageError("--at", fmt::format("q: expected a finite number for joint {}, found '{}'", out.size() + 1, item));
    out.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != n)
    throw UsageError("--at", fmt::format("q: expected {} values (one per joint of {}), found {}", n, model.name, out.size()));
  return out;
}

// ---- What the formats print: sections of items ----

namespace {

/// A name in the three styles.
struct Label {
  std::string unicode, ascii, latex;
  const std::string& in(Style s) const { return s == Style::latex ? latex : s == Style::ascii ? ascii : unicode; }
};

struct Item {
  enum Kind { formula, value, sentence } kind = value;
  Label label;       // formula: the left-hand side; value: the name
  Label rhs;         // formula: the right-hand side
  matrix m{1, 1};    // value: a scalar is 1 x 1
  bool column = false;  // value: a 6 x 1 twist or wrench (printed as a row in text)
  Label text;        // sentence: plain text (LaTeX: with math)
  /// value, a scalar: its terms as printed, when they are grouped apart (tau as M qdd + c + g).
  std::function<std::vector<SignedTerm>(const ExpressionPrinter&)> terms;
};

struct Section {
  std::string heading;  // plain text
  std::vector<Item> items;
};

/// Index texts: sub(style, "2,1") -> ₂,₁ / _2,1 / _{2,1}.
std::string sub(Style s, const std::string& index) {
  if (s == Style::latex) return "_{" + index + "}";
  if (s == Style::ascii) return "_" + index;
  std::string out;
  for (char c : index) out += (c >= '0' && c <= '9') ? unicode_name("", std::string(1, c), 0) : std::string(1, c);
  return out;
}

Label named(const std::string& unicode, const std::string& ascii, const std::string& latex, const std::string& index = "") {
  if (index.empty()) return {unicode, ascii, latex};
  return {unicode + sub(Style::unicode, index), ascii + sub(Style::ascii, index), latex + sub(Style::latex, index)};
}

Item value_item(Label label, const matrix& m, bool column = false) {
  Item it;
  it.kind = Item::value;
  it.label = std::move(label);
  it.m = m;
  it.column = column;
  return it;
}
Item scalar_item(Label label, const ex& e) {
  matrix m(1, 1);
  m(0, 0) = e;
  return value_item(std::move(label), m);
}
Item formula_item(Label lhs, Label rhs) {
  Item it;
  it.kind = Item::formula;
  it.label = std::move(lhs);
  it.rhs = std::move(rhs);
  return it;
}
Item sentence_item(Label text) {
  Item it;
  it.kind = Item::sentence;
  it.text = std::move(text);
  return it;
}

/// A pose as the 4 x 4 matrix [[R, p], [0, 1]].
matrix homogeneous(const model::Pose& T) {
  matrix m(4, 4);
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned k = 0; k < 3; ++k) m(r, k) = T.R(r, k);
    m(r, 3) = T.p(r, 0);
  }
  m(3, 3) = 1;
  return m;
}

std::string idx(int i) { return std::to_string(i); }
std::string idx2(int i, int k) { return std::to_string(i) + "," + std::to_string(k); }

struct Grouper {
  ExpressionPrinter order;
  std::vector<GiNaC::symbol> masses;
  bool numeric = false;
  ex operator()(const ex& e) const { return numeric ? e : group_for_reading(e, masses, order); }
  matrix operator()(const matrix& m) const {
    matrix out(m.rows(), m.cols());
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = (*this)(m(r, k));
    return out;
  }
};

Grouper grouper(const model::Model& model, bool numeric = false) {
  return Grouper{ExpressionPrinter(model, Style::ginac), mass_symbols(model), numeric};
}

/// The parent's index as the notes write it (0 the base).
int up(const std::vector<NotesLink>& links, std::size_t i) { return links[i].parent + 1; }

/// The links' M_{i,i-1}, A_i and G_i.
Section links_section(const std::vector<NotesLink>& links, const Grouper& group) {
  Section s{"The links in the notes' frames", {}};
  s.items.push_back(sentence_item(
      {"({i} at the centre of mass of link i, aligned with its joint frame; Mᵢ,ᵢ₋₁: {i-1} in {i} at θ = 0; Aᵢ: the screw of joint i "
       "in {i}; Gᵢ: the spatial inertia of link i in {i})",
       "({i} at the centre of mass of link i, aligned with its joint frame; M_i,i-1: {i-1} in {i} at theta = 0; A_i: the screw of "
       "joint i in {i}; G_i: the spatial inertia of link i in {i})",
       "($\\{i\\}$ at the centre of mass of link $i$, aligned with its joint frame; $M_{i,i-1}$: $\\{i-1\\}$ in $\\{i\\}$ at "
       "$\\boldsymbol{\\theta} = 0$; $\\mathcal{A}_{i}$: the screw of joint $i$ in $\\{i\\}$; $\\mathcal{G}_{i}$: the spatial "
       "inertia of link $i$ in $\\{i\\}$.)"}));
  for (std::size_t i = 0; i < links.size(); ++i) {
    const int k = static_cast<int>(i) + 1;
    s.items.push_back(value_item(named("M", "M", "M", idx2(k, up(links, i))), group(homogeneous(links[i].M))));
    s.items.push_back(value_item(named("A", "A", "\\mathcal{A}", idx(k)), group(links[i].A), true));
    s.items.push_back(value_item(named("G", "G", "\\mathcal{G}", idx(k)), group(links[i].G)));
  }
  return s;
}

/// The sections of print --newton-euler.
std::vector<Section> newton_euler_sections(const model::Model& model, const std::vector<NotesLink>& links, const NewtonEulerSteps& s,
                                           const symbolic::Equations& eq) {
  const Grouper group = grouper(model);
  const int n = model.dof();
  const VectorNames vu = vector_names(model, Style::unicode), va = vector_names(model, Style::ascii),
                    vl = vector_names(model, Style::latex);
  // The coordinate's base name with an index i: theta_i.
  const auto coordinate = [&](int dots) {
    const std::string u = dots == 0 ? vu.q : dots == 1 ? vu.qd : vu.qdd;
    const std::string a = dots == 0 ? va.q : dots == 1 ? va.qd : va.qdd;
    std::string l = dots == 0 ? vl.q : dots == 1 ? vl.qd : vl.qdd;
    // \boldsymbol{\theta} -> \theta_{i}; \dot{\boldsymbol{\theta}} -> \dot{\theta}_{i}
    for (const char* bold : {"\\boldsymbol{", "\\mathbf{"}) {
      const auto at = l.find(bold);
      if (at != std::string::npos) {
        const auto close = l.find('}', at);
        l = l.substr(0, at) + l.substr(at + std::string(bold).size(), close - at - std::string(bold).size()) + l.substr(close + 1);
      }
    }
    return Label{u + "ᵢ", a + "_i", l + "_{i}"};
  };
  const Label th = coordinate(0), thd = coordinate(1), thdd = coordinate(2);
  std::vector<Section> out;
  out.push_back(links_section(links, group));

  Section fwd{"Forward iterations, i = 1 to n: twists and accelerations, base to tip", {}};
  fwd.items.push_back(formula_item({"Tᵢ,ᵢ₋₁", "T_i,i-1", "T_{i,i-1}"},
                                   {"e^(-[Aᵢ] " + th.unicode + ") Mᵢ,ᵢ₋₁", "exp(-[A_i] " + th.ascii + ") M_i,i-1",
                                    "e^{-[\\mathcal{A}_{i}] " + th.latex + "} M_{i,i-1}"}));
  fwd.items.push_back(formula_item({"Vᵢ", "V_i", "\\mathcal{V}_{i}"},
                                   {"[Ad_Tᵢ,ᵢ₋₁] Vᵢ₋₁ + Aᵢ " + thd.unicode, "[Ad_T_i,i-1] V_i-1 + A_i " + thd.ascii,
                                    "[\\mathrm{Ad}_{T_{i,i-1}}] \\mathcal{V}_{i-1} + \\mathcal{A}_{i} " + thd.latex}));
  fwd.items.push_back(formula_item(
      {"V̇ᵢ", "Vd_i", "\\dot{\\mathcal{V}}_{i}"},
      {"[Ad_Tᵢ,ᵢ₋₁] V̇ᵢ₋₁ + [ad_Vᵢ] Aᵢ " + thd.unicode + " + Aᵢ " + thdd.unicode,
       "[Ad_T_i,i-1] Vd_i-1 + [ad_V_i] A_i " + thd.ascii + " + A_i " + thdd.ascii,
       "[\\mathrm{Ad}_{T_{i,i-1}}] \\dot{\\mathcal{V}}_{i-1} + [\\mathrm{ad}_{\\mathcal{V}_{i}}] \\mathcal{A}_{i} " + thd.latex +
           " + \\mathcal{A}_{i} " + thdd.latex}));
  matrix Vd0(6, 1);
  for (unsigned r = 0; r < 3; ++r) Vd0(r + 3, 0) = -model.gravity(r, 0);
  fwd.items.push_back(value_item(named("V", "V", "\\mathcal{V}", "0"), zeros(6, 1), true));
  fwd.items.push_back(value_item(named("V̇", "Vd", "\\dot{\\mathcal{V}}", "0"), group(Vd0), true));
  for (int i = 1; i <= n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i - 1);
    fwd.items.push_back(value_item(named("T", "T", "T", idx2(i, up(links, k))), group(homogeneous(s.T[k]))));
    fwd.items.push_back(value_item(named("V", "V", "\\mathcal{V}", idx(i)), group(s.V[k]), true));
    fwd.items.push_back(value_item(named("V̇", "Vd", "\\dot{\\mathcal{V}}", idx(i)), group(s.Vd[k]), true));
  }
  out.push_back(fwd);

  bool armature = false;
  for (const auto& j : model.joints) armature = armature || !j.armature.is_zero();
  Section bwd{"Backward iterations, i = n to 1: wrenches and joint torques, tip to base", {}};
  bwd.items.push_back(sentence_item({"(F" + sub(Style::unicode, idx(n + 1)) + " = 0: no wrench at the tip" +
                                         (model.is_chain() ? "" : "; on a tree the sum runs over the link's children") + ")",
                                     "(F_" + idx(n + 1) + " = 0: no wrench at the tip" +
                                         (model.is_chain() ? "" : "; on a tree the sum runs over the link's children") + ")",
                                     "($\\mathcal{F}_{" + idx(n + 1) + "} = 0$: no wrench at the tip" +
                                         (model.is_chain() ? "" : "; on a tree the sum runs over the link's children") + ".)"}));
  bwd.items.push_back(formula_item({"Fᵢ", "F_i", "\\mathcal{F}_{i}"},
                                   {"[Ad_Tᵢ₊₁,ᵢ]ᵀ Fᵢ₊₁ + Gᵢ V̇ᵢ - [ad_Vᵢ]ᵀ Gᵢ Vᵢ", "[Ad_T_i+1,i]^T F_i+1 + G_i Vd_i - [ad_V_i]^T G_i V_i",
                                    "[\\mathrm{Ad}_{T_{i+1,i}}]^{T} \\mathcal{F}_{i+1} + \\mathcal{G}_{i} \\dot{\\mathcal{V}}_{i} - "
                                    "[\\mathrm{ad}_{\\mathcal{V}_{i}}]^{T} \\mathcal{G}_{i} \\mathcal{V}_{i}"}));
  bwd.items.push_back(formula_item({"τᵢ", "tau_i", "\\tau_{i}"},
                                   {std::string("Fᵢᵀ Aᵢ") + (armature ? " + I_a,ᵢ " + thdd.unicode : ""),
                                    std::string("F_i^T A_i") + (armature ? " + I_a,i " + thdd.ascii : ""),
                                    std::string("\\mathcal{F}_{i}^{T} \\mathcal{A}_{i}") + (armature ? " + I_{a,i} " + thdd.latex : "")}));
  for (int i = n; i >= 1; --i) {
    const std::size_t k = static_cast<std::size_t>(i - 1);
    bwd.items.push_back(value_item(named("F", "F", "\\mathcal{F}", idx(i)), group(s.F[k]), true));
    bwd.items.push_back(scalar_item(named("τ", "tau", "\\tau", idx(i)), group(s.tau(static_cast<unsigned>(k), 0))));
  }
  out.push_back(bwd);

  // tau as print groups it: M qdd + c + g, each part grouped.
  Section tau{"The joint torques and forces", {}};
  const auto grouped = std::make_shared<GroupedEquations>(group_equations(model, eq));
  const std::vector<GiNaC::symbol> qdd = eq.qdd;
  for (int r = 0; r < n; ++r) {
    Item it = scalar_item(named("τ", "tau", "\\tau", idx(r + 1)), s.tau(static_cast<unsigned>(r), 0));
    it.terms = [grouped, qdd, r](const ExpressionPrinter& p) {
      std::vector<SignedTerm> terms;
      for (unsigned k = 0; k < grouped->M.cols(); ++k)
        if (!grouped->M(r, k).is_zero()) terms.push_back(p.coefficient_times(grouped->M(r, k), qdd[k]));
      for (const ex* part : {&grouped->c(r, 0), &grouped->g(r, 0)})
        if (!part->is_zero())
          for (const SignedTerm& t : p.terms(*part)) terms.push_back(t);
      if (terms.empty()) terms.push_back({false, "0"});
      return terms;
    };
    tau.items.push_back(it);
  }
  tau.items.push_back(sentence_item(
      {"τ (Newton-Euler) = τ (Lagrange): holds (each entry's difference is 0 in the trigonometric normal form)",
       "tau (Newton-Euler) = tau (Lagrange): holds (each entry's difference is 0 in the trigonometric normal form)",
       "$\\boldsymbol{\\tau}_{\\text{Newton-Euler}} = \\boldsymbol{\\tau}_{\\text{Lagrange}}$: holds (each entry's difference is 0 "
       "in the trigonometric normal form)."}));
  out.push_back(tau);
  return out;
}

// ---- The three formats ----

std::string text_vector(const ExpressionPrinter& p, const matrix& m) {
  std::string s = "(";
  for (unsigned r = 0; r < m.rows(); ++r) s += (r ? ", " : "") + p.print(m(r, 0));
  return s + ")";
}

constexpr std::size_t text_line_width = 100;

std::string text_sections(const model::Model& model, const std::vector<Section>& sections, const std::string& title,
                          const PrintOptions& options) {
  const Style style = options.ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style, options.digits);
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + escape::terminal(model.description)) << "\n";
  out << title << "\n";
  out << coordinates_and_parameters(model, p);
  for (const Section& s : sections) {
    out << "\n" << s.heading << ":\n";
    for (const Item& it : s.items) {
      const std::string label = it.label.in(style);
      switch (it.kind) {
        case Item::formula: {
          const std::string& rhs = it.rhs.in(style);
          out << "  " << label << (rhs.rfind('\n', 0) == 0 ? " =" : " = ") << rhs << "\n";
          break;
        }
        case Item::sentence: out << "  " << it.text.in(style) << "\n"; break;
        case Item::value: {
          const matrix& m = it.m;
          if (m.rows() == 1 && m.cols() == 1) {
            const std::string value = it.terms ? ExpressionPrinter::join(it.terms(p)) : p.print(m(0, 0));
            out << "  " << label << " = " << value << "\n";
          } else if (it.column) {
            const std::string one = text_vector(p, m);
            if (one.size() + label.size() + 5 <= text_line_width) {
              out << "  " << label << " = " << one << "\n";
            } else {
              out << "  " << label << " = (\n";
              for (unsigned r = 0; r < m.rows(); ++r) out << "    " << p.print(m(r, 0)) << (r + 1 < m.rows() ? ",\n" : ")\n");
            }
          } else {
            out << "  " << label << " =\n";
            for (unsigned r = 0; r < m.rows(); ++r) {
              out << "    [";
              for (unsigned k = 0; k < m.cols(); ++k) out << (k ? ", " : "") << p.print(m(r, k));
              out << "]\n";
            }
          }
          break;
        }
      }
    }
  }
  return out.str();
}

/// A matrix in LaTeX: an array (bmatrix stops at 10 columns).
std::string latex_matrix(const ExpressionPrinter& p, const matrix& m) {
  std::string s = "\\left[\\begin{array}{" + std::string(m.cols(), 'c') + "}\n";
  for (unsigned r = 0; r < m.rows(); ++r) {
    s += "  ";
    for (unsigned k = 0; k < m.cols(); ++k) s += (k ? " & " : "") + p.print(m(r, k));
    s += r + 1 < m.rows() ? " \\\\\n" : "\n";
  }
  return s + "\\end{array}\\right]";
}

/// The rows of one section's align*: `label &= value`, a value too wide for the page written
/// entry by entry (LaTeX; Markdown viewers scroll).
std::vector<std::string> latex_rows(const ExpressionPrinter& p, const Section& s, bool markdown, std::vector<std::string>& sentences) {
  std::vector<std::string> rows;
  for (const Item& it : s.items) {
    const std::string& label = it.label.latex;
    switch (it.kind) {
      case Item::formula: rows.push_back(label + " &= " + it.rhs.latex); break;
      case Item::sentence: sentences.push_back(it.text.latex); break;
      case Item::value: {
        const matrix& m = it.m;
        if (m.rows() == 1 && m.cols() == 1) {
          const std::vector<SignedTerm> terms = it.terms ? it.terms(p) : p.terms(m(0, 0));
          rows.push_back(label + " &= " + (markdown ? ExpressionPrinter::join(terms) : latex_fitted(terms, latex_width(label))));
          break;
        }
        std::size_t widest = 0;
        for (unsigned r = 0; r < m.rows(); ++r) {
          std::size_t w = 0;
          for (unsigned k = 0; k < m.cols(); ++k) w += latex_width(p.print(m(r, k))) + 3;
          widest = std::max(widest, w);
        }
        // A twist or a wrench as the notes write it, (omega, v), where the line holds it.
        if (it.column) {
          std::string tuple;
          for (unsigned r = 0; r < m.rows(); ++r) tuple += (r ? ", " : "") + p.print(m(r, 0));
          if (markdown || latex_fits(latex_width(tuple) + 2, latex_width(label))) {
            rows.push_back(label + " &= (" + tuple + ")");
            break;
          }
        }
        // The estimate undercounts arrays' column gaps and fractions: a quarter more.
        if (markdown || latex_fits(widest + widest / 4 + 2, latex_width(label))) {
          rows.push_back(label + " &= " + latex_matrix(p, m));
          break;
        }
        // Entry by entry: (V_{2})_{4} &= ..., M_{1,2} &= ...
        bool zeros = false;
        for (unsigned r = 0; r < m.rows(); ++r)
          for (unsigned k = 0; k < m.cols(); ++k) {
            if (m(r, k).is_zero()) {
              zeros = true;
              continue;
            }
            const std::string index = "_{" + (m.cols() == 1 ? std::to_string(r + 1) : idx2(int(r) + 1, int(k) + 1)) + "}";
            const std::string entry = label.find('_') == std::string::npos ? label + index : "(" + label + ")" + index;
            rows.push_back(entry + " &= " + latex_fitted(p.terms(m(r, k)), latex_width(entry)));
          }
        if (zeros) rows.push_back("& \\text{(the other entries of } " + label + " \\text{ are 0)}");
        break;
      }
    }
  }
  return rows;
}

std::string latex_heading_line(const std::string& command, const std::string& heading) {
  if (command.empty()) return "\n% " + heading + "\n";
  return "\n\\" + command + "{" + escape::latex_text(heading) + "}\n";
}

std::string latex_sections(const model::Model& model, const std::vector<Section>& sections, const PrintOptions& options,
                           const std::string& subheading) {
  const ExpressionPrinter p(model, Style::latex, options.digits);
  std::ostringstream out;
  for (const Section& s : sections) {
    out << latex_heading_line(subheading, s.heading);
    std::vector<std::string> sentences;
    const std::vector<std::string> rows = latex_rows(p, s, false, sentences);
    std::size_t lead = 0;  // the sentences before the first formula or value come first
    while (lead < s.items.size() && s.items[lead].kind == Item::sentence) out << sentences[lead++] << "\n";
    sentences.erase(sentences.begin(), sentences.begin() + static_cast<std::ptrdiff_t>(lead));
    if (!rows.empty()) {
      out << "{\\allowdisplaybreaks\n\\begin{align*}\n";
      for (std::size_t k = 0; k < rows.size(); ++k) out << rows[k] << (k + 1 < rows.size() ? " \\\\\n" : "\n");
      out << "\\end{align*}}\n";
    }
    for (const std::string& t : sentences) out << t << "\n";
  }
  return out.str();
}

std::string markdown_sections(const model::Model& model, const std::vector<Section>& sections, const std::string& title,
                              const PrintOptions& options) {
  const ExpressionPrinter p(model, Style::latex, options.digits);
  std::ostringstream out;
  out << "# " << model.name << ": " << title << "\n";
  if (!model.description.empty()) out << "\n" << escape::markdown_text(model.description) << "\n";
  for (const Section& s : sections) {
    out << "\n## " << escape::markdown_text(s.heading) << "\n";
    std::vector<std::string> sentences;
    const std::vector<std::string> rows = latex_rows(p, s, true, sentences);
    std::size_t lead = 0;
    while (lead < s.items.size() && s.items[lead].kind == Item::sentence) out << "\n" << sentences[lead++] << "\n";
    sentences.erase(sentences.begin(), sentences.begin() + static_cast<std::ptrdiff_t>(lead));
    if (!rows.empty()) {
      out << "\n$$\n\\begin{aligned}\n";
      for (std::size_t k = 0; k < rows.size(); ++k) out << rows[k] << (k + 1 < rows.size() ? " \\\\\n" : "\n");
      out << "\\end{aligned}\n$$\n";
    }
    for (const std::string& t : sentences) out << "\n" << t << "\n";
  }
  return out.str();
}

std::string write(const model::Model& model, const std::vector<Section>& sections, const std::string& title,
                  const std::string& command, const PrintOptions& options) {
  switch (options.format) {
    case Format::text: return text_sections(model, sections, title, options);
    case Format::markdown: return markdown_sections(model, sections, title, options);
    case Format::latex: {
      std::string body;
      if (!options.standalone) body = "% " + model.name + ": " + title + " (eomgen print " + command + "); needs amsmath\n";
      body += latex_sections(model, sections, options, options.standalone ? "subsection*" : options.latex_heading);
      if (!options.standalone) return body;
      if (!body.empty()) body.pop_back();
      return render("latex_document.tex", embedded_template("latex_document.tex"),
                    {{"title", escape::latex_text(model.name) + ": " + escape::latex_text(title)},
                     {"description", escape::latex_text(model.description)},
                     {"body", body}});
    }
    case Format::json: break;
  }
  throw EmitError("print", command + " is printed as text, latex or markdown, not json");
}

/// The Newton-Euler steps, checked against Lagrange's equations.
std::vector<Section> checked_newton_euler(const model::Model& model, const symbolic::Progress& progress) {
  if (model.dof() > symbolic::closed_form_max_dof)
    throw EmitError("print", model.name + " has " + std::to_string(model.dof()) + " joints; the Newton-Euler steps are printed for up to " +
                                 std::to_string(symbolic::closed_form_max_dof) + " joints, as the closed form");
  const std::vector<NotesLink> links = notes_links(model);
  const Normal normal = normal_for(model);
  const NewtonEulerSteps s = newton_euler_with(model, links, normal, progress);
  const symbolic::Equations eq = symbolic::derive_closed_form(model, false, progress);
  bool rounding = false;
  for (int r = 0; r < model.dof(); ++r) {
    const Agreement agree = agreement(s.tau(static_cast<unsigned>(r), 0), eq.tau(r, 0), normal.angles);
    rounding = rounding || agree == Agreement::rounding;
    if (agree == Agreement::differs)
      throw std::logic_error("tau (Newton-Euler) != tau (Lagrange) for joint " + std::to_string(r + 1) + " (a bug in eomgen): they differ by " +
                             difference_text(s.tau(static_cast<unsigned>(r), 0), eq.tau(r, 0), normal.angles));
  }
  if (progress) progress("grouping the Newton-Euler steps for reading");
  std::vector<Section> sections = newton_euler_sections(model, links, s, eq);
  if (rounding)
    for (std::string* text : {&sections.back().items.back().text.unicode, &sections.back().items.back().text.ascii,
                              &sections.back().items.back().text.latex})
      text->insert(text->rfind("normal form") + std::string("normal form").size(), rounding_note);
  return sections;
}

}  // namespace

std::string print_newton_euler(const model::Model& model, const PrintOptions& options) {
  if (options.format == Format::json) throw EmitError("print", "--newton-euler is printed as text, latex or markdown, not json");
  return write(model, checked_newton_euler(model, options.progress), "the recursive Newton-Euler algorithm, step by step",
               "--newton-euler", options);
}

std::string newton_euler_latex_section(const model::Model& model, const symbolic::Progress& progress, const std::string& heading,
                                       const std::string& subheading) {
  PrintOptions options;
  options.format = Format::latex;
  std::ostringstream out;
  out << "\\" << heading << "{The recursive Newton-Euler algorithm}\n"
      << "The same equations by the notes' recursive Newton-Euler algorithm in twist-wrench form: the links' twists and "
         "accelerations outwards from the base, their wrenches and the joint torques inwards from the tip.\n";
  out << latex_sections(model, checked_newton_euler(model, progress), options, subheading);
  return out.str();
}

namespace {

std::vector<Section> closed_form_sections(const model::Model& model, const std::vector<NotesLink>& links, const ClosedFormMatrices& cf,
                                          bool numeric, const std::string& check) {
  const Grouper group = grouper(model, numeric);
  const int n = model.dof();
  std::vector<Section> out;
  out.push_back(links_section(links, group));
  const VectorNames vl = vector_names(model, Style::latex), vu = vector_names(model, Style::unicode),
                    va = vector_names(model, Style::ascii);
  const Label W{"W(" + vu.q + ")", "W(" + va.q + ")", "\\mathcal{W}(" + vl.q + ")"};
  const Label L{"L(" + vu.q + ")", "L(" + va.q + ")", "\\mathcal{L}(" + vl.q + ")"};
  const auto block = [](const matrix& m, int bi, int bk) {
    matrix b6(6, 6);
    for (unsigned r = 0; r < 6; ++r)
      for (unsigned k = 0; k < 6; ++k) b6(r, k) = m(6 * unsigned(bi) + r, 6 * unsigned(bk) + k);
    return b6;
  };
  const auto nonzero = [](const matrix& m) {
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k)
        if (!m(r, k).is_zero()) return true;
    return false;
  };
  // [Ad_T_{i,j}] in the three styles.
  const auto ad_label = [](int i, int j) {
    return Label{"[Ad_T" + sub(Style::unicode, idx2(i, j)) + "]", "[Ad_T" + sub(Style::ascii, idx2(i, j)) + "]",
                 "{[\\mathrm{Ad}_{T_{" + idx2(i, j) + "}}]}"};  // braced: a row that starts with [ reads as the \\ before it taking an argument
  };
  // A block matrix of labels: cell(i, k) names block (i, k), 1-based; an empty unicode name is 0.
  const auto pattern = [&](const std::function<Label(int, int)>& cell) {
    Label cells;
    std::string latex = "\\left[\\begin{array}{" + std::string(static_cast<std::size_t>(n), 'c') + "}\n";
    for (int i = 1; i <= n; ++i) {
      cells.unicode += "\n    [";
      cells.ascii += "\n    [";
      latex += "  ";
      for (int k = 1; k <= n; ++k) {
        const Label c = cell(i, k);
        cells.unicode += (k > 1 ? ", " : "") + c.unicode;
        cells.ascii += (k > 1 ? ", " : "") + c.ascii;
        latex += (k > 1 ? " & " : "") + c.latex;
      }
      cells.unicode += "]";
      cells.ascii += "]";
      latex += i < n ? " \\\\\n" : "\n";
    }
    cells.latex = latex + "\\end{array}\\right]";
    return cells;
  };
  const Label zero{"0", "0", "0"}, identity{"I", "I", "I"};
  // Block (i, j) of L is [Ad_T_{i,j}] for j = i and each link j below i on the way to the base.
  std::vector<std::vector<bool>> below(static_cast<std::size_t>(n), std::vector<bool>(static_cast<std::size_t>(n), false));
  for (int i = 0; i < n; ++i)
    for (int j = links[static_cast<std::size_t>(i)].parent; j >= 0; j = links[static_cast<std::size_t>(j)].parent)
      below[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = true;
  Section s{"The closed form: the matrices W and L", {}};
  s.items.push_back(sentence_item({"(W has [Ad_Tᵢ,ᵢ₋₁] at block (i, i-1); L = I + W + ... + Wⁿ⁻¹ has [Ad_Tᵢ,ⱼ] at block (i, j) "
                                   "for each link j below i, I on the diagonal: 6 x 6 blocks)",
                                   "(W has [Ad_T_i,i-1] at block (i, i-1); L = I + W + ... + W^(n-1) has [Ad_T_i,j] at block (i, j) "
                                   "for each link j below i, I on the diagonal: 6 x 6 blocks)",
                                   "($\\mathcal{W}$ has $[\\mathrm{Ad}_{T_{i,i-1}}]$ at block $(i, i-1)$; $\\mathcal{L} = I + "
                                   "\\mathcal{W} + \\dots + \\mathcal{W}^{n-1}$ has $[\\mathrm{Ad}_{T_{i,j}}]$ at block $(i, j)$ for "
                                   "each link $j$ below $i$, $I$ on the diagonal: $6 \\times 6$ blocks.)"}));
  for (int i = 1; i <= n; ++i)
    s.items.push_back(value_item(named("T", "T", "T", idx2(i, up(links, static_cast<std::size_t>(i - 1)))),
                                 group(homogeneous(cf.T[static_cast<std::size_t>(i - 1)]))));
  s.items.push_back(formula_item(W, pattern([&](int i, int k) {
    return links[static_cast<std::size_t>(i - 1)].parent == k - 1 ? ad_label(i, k) : zero;
  })));
  for (int i = 1; i <= n; ++i) {
    const int p = links[static_cast<std::size_t>(i - 1)].parent;
    if (p >= 0) s.items.push_back(value_item(ad_label(i, p + 1), group(block(cf.W, i - 1, p))));
  }
  s.items.push_back(formula_item(L, pattern([&](int i, int k) {
    if (i == k) return identity;
    return below[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(k - 1)] ? ad_label(i, k) : zero;
  })));
  for (int i = 1; i <= n; ++i)
    for (int k = 1; k < i; ++k)
      if (below[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(k - 1)] && links[static_cast<std::size_t>(i - 1)].parent != k - 1) {
        const matrix b = block(cf.L, i - 1, k - 1);
        if (nonzero(b)) s.items.push_back(value_item(ad_label(i, k), group(b)));
      }
  out.push_back(s);
  Section stacked{"The stacked screws A (6n x n) and spatial inertias G (6n x 6n), block diagonal", {}};
  stacked.items.push_back(value_item({"A", "A", "\\mathcal{A}"}, group(cf.A)));
  if (n <= closed_form_matrices_max_dof)
    stacked.items.push_back(value_item({"G", "G", "\\mathcal{G}"}, group(cf.G)));
  else
    stacked.items.push_back(formula_item({"G", "G", "\\mathcal{G}"},
                                         pattern([&](int i, int k) { return i == k ? named("G", "G", "\\mathcal{G}", idx(i)) : zero; })));
  out.push_back(stacked);
  bool armature = false;
  for (const auto& j : model.joints) armature = armature || !j.armature.is_zero();
  Section mass{"The mass matrix", {}};
  mass.items.push_back(formula_item({"M(" + vu.q + ")", "M(" + va.q + ")", "\\mathbf{M}(" + vl.q + ")"},
                                    {std::string("Aᵀ Lᵀ(") + vu.q + ") G L(" + vu.q + ") A" + (armature ? " + diag(I_a)" : ""),
                                     "A^T L^T(" + va.q + ") G L(" + va.q + ") A" + (armature ? " + diag(I_a)" : ""),
                                     "\\mathcal{A}^{T} \\mathcal{L}^{T}(" + vl.q + ") \\mathcal{G} \\mathcal{L}(" + vl.q + ") \\mathcal{A}" +
                                         (armature ? " + \\mathrm{diag}(I_{a})" : "")}));
  mass.items.push_back(value_item({"M", "M", "\\mathbf{M}"}, group(cf.M)));
  mass.items.push_back(sentence_item({check, check, check}));
  out.push_back(mass);
  return out;
}

}  // namespace

std::string print_closed_form_matrices(const model::Model& model, const PrintOptions& options, const std::optional<std::vector<double>>& at) {
  if (options.format == Format::json) throw EmitError("print", "--closed-form-matrices is printed as text, latex or markdown, not json");
  const std::vector<NotesLink> links = notes_links(model);
  if (!at) {
    if (model.dof() > closed_form_matrices_max_dof)
      throw EmitError("print", model.name + " has " + std::to_string(model.dof()) +
                                   " joints; the closed-form matrices are printed symbolically for up to " +
                                   std::to_string(closed_form_matrices_max_dof) + " joints (--at q=... prints them at numbers)");
    const Normal normal = normal_for(model);
    const ClosedFormMatrices cf = closed_form_with(model, links, normal, options.progress);
    const symbolic::Equations eq = symbolic::derive_closed_form(model, false, options.progress);
    bool rounding = false;
    for (int r = 0; r < model.dof(); ++r)
      for (int k = 0; k < model.dof(); ++k) {
        const Agreement agree = agreement(cf.M(static_cast<unsigned>(r), static_cast<unsigned>(k)), eq.M(r, k), normal.angles);
        rounding = rounding || agree == Agreement::rounding;
        if (agree == Agreement::differs)
          throw std::logic_error(fmt::format("M from the closed-form matrices != M from Lagrange at ({}, {}) (a bug in eomgen)", r + 1, k + 1));
      }
    const std::string note = rounding ? rounding_note : "";
    const std::string check =
        options.format == Format::text
            ? "M (A^T L^T G L A) = M (Lagrange): holds (each entry's difference is 0 in the trigonometric normal form" + note + ")"
            : "$\\mathcal{A}^{T} \\mathcal{L}^{T} \\mathcal{G} \\mathcal{L} \\mathcal{A} = \\mathbf{M}_{\\text{Lagrange}}$: holds (each "
              "entry's difference is 0 in the trigonometric normal form" + note + ").";
    if (options.progress) options.progress("grouping the closed-form matrices for reading");
    return write(model, closed_form_sections(model, links, cf, false, check), "the closed-form matrices of the Newton-Euler equations",
                 "--closed-form-matrices", options);
  }
  // At numbers: the joints' coordinates at `at`, the parameters at their defaults.
  GiNaC::exmap values = model.defaults();
  for (int i = 0; i < model.dof(); ++i) values[model.joints[static_cast<std::size_t>(i)].q] = GiNaC::numeric((*at)[static_cast<std::size_t>(i)]);
  const Normal normal = normal_for(model, values);
  std::vector<NotesLink> numeric_links = links;
  for (NotesLink& l : numeric_links) {
    l.M = normal(l.M);
    l.A = normal(l.A);
    l.G = normal(l.G);
  }
  const ClosedFormMatrices cf = closed_form_with(model, numeric_links, normal, options.progress);
  // The runtime's composite-rigid-body M at the same state, a reference computed apart.
  const eomgen::Model<double> rt = model::to_runtime(model);
  eomgen::Data<double> data(rt);
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) q[i] = (*at)[static_cast<std::size_t>(i)];
  const Eigen::MatrixXd& M_ref = eomgen::crba(rt, data, q);
  double worst = 0, scale = 1;
  for (int r = 0; r < model.dof(); ++r)
    for (int k = 0; k < model.dof(); ++k) {
      const ex e = cf.M(static_cast<unsigned>(r), static_cast<unsigned>(k));
      if (!GiNaC::is_a<GiNaC::numeric>(e)) throw std::logic_error("M at --at is not a number (a bug in eomgen)");
      worst = std::max(worst, std::abs(GiNaC::ex_to<GiNaC::numeric>(e).to_double() - M_ref(r, k)));
      scale = std::max(scale, std::abs(M_ref(r, k)));
    }
  if (!(worst <= 1e-9 * scale))
    throw std::logic_error(fmt::format("M from the closed-form matrices differs from the runtime's by {:.3g} (a bug in eomgen)", worst));
  std::string q_text;
  for (std::size_t i = 0; i < at->size(); ++i) q_text += (i ? "," : "") + model::shortest_decimal((*at)[i]);
  const std::string difference = fmt::format("{:.1e}", worst);
  const std::string check =
      options.format == Format::text
          ? "M (A^T L^T G L A) = M (the runtime's composite rigid bodies): holds, the largest difference " + difference
          : "$\\mathcal{A}^{T} \\mathcal{L}^{T} \\mathcal{G} \\mathcal{L} \\mathcal{A} = \\mathbf{M}$ of the runtime's composite "
            "rigid bodies: holds, the largest difference " + difference + ".";
  PrintOptions shown = options;
  if (shown.digits == 0) shown.digits = 6;
  return write(model, closed_form_sections(model, numeric_links, cf, true, check),
               "the closed-form matrices of the Newton-Euler equations at q = (" + q_text + "), the parameters at their defaults",
               "--closed-form-matrices --at q=" + q_text, shown);
}

}  // namespace eomgen::emit
