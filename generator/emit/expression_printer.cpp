#include "emit/expression_printer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <tuple>

#include "symbolic/writer.hpp"
#include "emit/escape.hpp"

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using symbolic::Piece;
using symbolic::Precedence;
using symbolic::Written;

namespace {

const std::map<std::string, std::string>& greek() {
  static const std::map<std::string, std::string> letters{
      {"alpha", "α"},  {"beta", "β"},   {"gamma", "γ"}, {"delta", "δ"},   {"epsilon", "ε"}, {"zeta", "ζ"},
      {"eta", "η"},    {"theta", "θ"},  {"iota", "ι"},  {"kappa", "κ"},   {"lambda", "λ"},  {"mu", "μ"},
      {"nu", "ν"},     {"xi", "ξ"},     {"pi", "π"},    {"rho", "ρ"},     {"sigma", "σ"},   {"tau", "τ"},
      {"upsilon", "υ"}, {"phi", "φ"},   {"chi", "χ"},   {"psi", "ψ"},     {"omega", "ω"},   {"Gamma", "Γ"},
      {"Delta", "Δ"},  {"Theta", "Θ"},  {"Lambda", "Λ"}, {"Xi", "Ξ"},     {"Pi", "Π"},      {"Sigma", "Σ"},
      {"Phi", "Φ"},    {"Psi", "Ψ"},    {"Omega", "Ω"}};
  return letters;
}

std::string subscript_digits(const std::string& digits) {
  std::string out;
  for (char d : digits) out += std::string("\xE2\x82") + static_cast<char>('\x80' + (d - '0'));
  return out;
}

std::string superscript(long k) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = k < 0 ? "⁻" : "";
  for (char d : std::to_string(std::labs(k))) out += digits[d - '0'];
  return out;
}

/// A decimal as shortest_decimal() writes it, with its exponent as a reader writes one in the
/// latex (2.527 \times 10^{-5}) and unicode (2.527×10⁻⁵) styles; ascii and ginac keep 2.527e-05.
std::string spell_decimal(const std::string& decimal, Style s) {
  const size_t e = decimal.find('e');
  if (e == std::string::npos || s == Style::ascii || s == Style::ginac) return decimal;
  const std::string mantissa = decimal.substr(0, e);
  const long exponent = std::strtol(decimal.c_str() + e + 1, nullptr, 10);
  if (s == Style::latex) return mantissa + " \\times 10^{" + std::to_string(exponent) + "}";
  return mantissa + "×10" + superscript(exponent);
}

void collect_symbols(const ex& e, std::vector<GiNaC::symbol>& out) {
  if (is_a<GiNaC::symbol>(e)) {
    out.push_back(ex_to<GiNaC::symbol>(e));
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}


bool is_integer_exponent(const ex& e) { return is_a<GiNaC::numeric>(e) && ex_to<GiNaC::numeric>(e).is_integer(); }

}  // namespace

std::pair<std::string, std::string> split_name(const std::string& name) {
  size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k == 0 || k == name.size()) return {name, ""};
  std::string base = name.substr(0, k);
  if (base.size() > 1 && base.back() == '_') base.pop_back();
  return {base, name.substr(k)};
}

std::string unicode_name(const std::string& base, const std::string& index, int dots) {
  const auto g = greek().find(base);
  std::string out = g == greek().end() ? base : g->second;
  if (dots == 1) out += "\xCC\x87";  // U+0307 combining dot above
  if (dots == 2) out += "\xCC\x88";  // U+0308 combining diaeresis
  if (!index.empty()) out += subscript_digits(index);
  return out;
}

struct ExpressionPrinter::FactorKey {
  int cls = 0;        // 0 number, 1 parameters, 2 q, 3 qd, 4 qdd, 5 other symbols, 6 functions, 7 other sums
  int lead = 0;       // the lowest-ranked symbol in the factor
  int is_sum = 0;     // a single symbol before a sum
  double neg_degree = 0;
  std::string text;   // the factor in GiNaC syntax: the total tie-break
  bool operator<(const FactorKey& o) const {
    return std::tie(cls, lead, is_sum, neg_degree, text) < std::tie(o.cls, o.lead, o.is_sum, o.neg_degree, o.text);
  }
  bool operator==(const FactorKey& o) const {
    return std::tie(cls, lead, is_sum, neg_degree, text) == std::tie(o.cls, o.lead, o.is_sum, o.neg_degree, o.text);
  }
};

ExpressionPrinter::ExpressionPrinter(const model::Model& model, Style style, int digits) : style_(style), digits_(digits) {
  int i = 0;
  for (const auto& p : model.parameters) {
    const auto [base, index] = split_name(p.name);
    const ParameterRole role = parameter_role(model, p);
    symbols_[p.symbol] = {1, static_cast<int>(role) * 100000 + i++, p.name, unicode_name(base, index, 0),
                          p.symbol.get_TeX_name(), role == ParameterRole::gravity};
  }
  for (int j = 0; j < model.dof(); ++j) {
    const auto& joint = model.joints[j];
    const auto [base, index] = split_name(joint.q.get_name());
    const GiNaC::symbol* syms[] = {&joint.q, &joint.qd, &joint.qdd};
    for (int dots = 0; dots < 3; ++dots)
      symbols_[*syms[dots]] = {2 + dots, j, syms[dots]->get_name(), unicode_name(base, index, dots),
                               syms[dots]->get_TeX_name()};
  }
}

const SymbolInfo& ExpressionPrinter::info(const GiNaC::symbol& s) const {
  const auto known = symbols_.find(s);
  if (known != symbols_.end()) return known->second;
  auto other = others_.find(s);
  if (other == others_.end()) {
    const auto [base, index] = split_name(s.get_name());
    std::string tex = s.get_TeX_name();
    other = others_.emplace(s, SymbolInfo{5, 0, s.get_name(), unicode_name(base, index, 0), tex}).first;
  }
  return other->second;
}

ExpressionPrinter::Product ExpressionPrinter::canonical(const ex& term) const {
  Product p;
  if (is_a<GiNaC::numeric>(term)) {
    p.coefficient = ex_to<GiNaC::numeric>(term);
    return p;
  }
  std::vector<ex> list;
  if (is_a<GiNaC::mul>(term))
    for (size_t i = 0; i < term.nops(); ++i) list.push_back(term.op(i));
  else
    list.push_back(term);
  std::vector<ex> irrational_sums;
  for (const ex& f : list) {
    if (is_a<GiNaC::numeric>(f)) {
      p.coefficient *= ex_to<GiNaC::numeric>(f);
    } else if (is_a<GiNaC::add>(f)) {
      // GiNaC keeps a numeric content of a sum inside a product in a form of its own choosing;
      // take it out again by a rule that depends on the sum's meaning only: its rational
      // content (1 if a coefficient is not rational), signed so the first term is positive.
      GiNaC::numeric gcd_num = 0, lcm_den = 1;
      bool rational = true;
      for (size_t i = 0; i < f.nops(); ++i) {
        const GiNaC::numeric c = coefficient(f.op(i));
        if (!c.is_rational()) {
          rational = false;
          break;
        }
        gcd_num = GiNaC::gcd(gcd_num, GiNaC::abs(c.numer()));
        lcm_den = GiNaC::lcm(lcm_den, c.denom());
      }
      if (!rational) {
        // A sum with floating-point coefficients takes the whole numeric coefficient in.
        irrational_sums.push_back(f);
        continue;
      }
      GiNaC::numeric k = !gcd_num.is_zero() ? gcd_num / lcm_den : GiNaC::numeric(1);
      if (leads_negative(f)) k = -k;
      if (k == 1) {
        p.factors.push_back(f);
      } else {
        ex scaled = 0;
        for (size_t i = 0; i < f.nops(); ++i) scaled += f.op(i) * k.inverse();
        p.factors.push_back(scaled);
        p.coefficient *= k;
      }
    } else {
      p.factors.push_back(f);
    }
  }
  for (size_t j = 0; j < irrational_sums.size(); ++j) {
    const ex& f = irrational_sums[j];
    const GiNaC::numeric k = j == 0 ? p.coefficient : GiNaC::numeric(1);
    ex scaled = 0;
    for (size_t i = 0; i < f.nops(); ++i) scaled += f.op(i) * k;
    const bool negative = leads_negative(scaled);
    p.factors.push_back(negative ? ex(0) - scaled : scaled);
    p.coefficient = (j == 0 ? GiNaC::numeric(1) : p.coefficient) * (negative ? -1 : 1);
  }
  return p;
}

GiNaC::numeric ExpressionPrinter::coefficient(const ex& term) const { return canonical(term).coefficient; }

bool ExpressionPrinter::is_negative(const ex& term) const {
  const GiNaC::numeric c = coefficient(term);
  return c.is_real() && c.is_negative();
}

std::vector<ExpressionPrinter::FactorKey> ExpressionPrinter::term_key(const ex& term) const {
  std::vector<FactorKey> keys;
  for (const ex& f : canonical(term).factors) {
    // Gravity goes after the coordinates inside a product only: the terms of a sum rank it as the
    // parameter it is, m2 (g sin(theta1) - d2 thetad1^2 + ...).
    FactorKey k = factor_key(f);
    if (k.cls == 25) k.cls = 10;
    keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<std::size_t> ExpressionPrinter::term_order(const std::vector<ex>& terms) const {
  struct Entry {
    std::vector<FactorKey> key;
    GiNaC::numeric coefficient;
    std::size_t index;
  };
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < terms.size(); ++i) entries.push_back({term_key(terms[i]), coefficient(terms[i]), i});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.key.empty() != b.key.empty()) return b.key.empty();  // a pure number last
    if (a.key != b.key) return a.key < b.key;
    return a.coefficient.to_double() < b.coefficient.to_double();
  });
  std::vector<std::size_t> order;
  for (const Entry& e : entries) order.push_back(e.index);
  return order;
}

std::vector<ex> ExpressionPrinter::sorted_terms(const ex& sum) const {
  const std::vector<ex> terms(sum.begin(), sum.end());
  std::vector<ex> out;
  for (const std::size_t i : term_order(terms)) out.push_back(terms[i]);
  return out;
}

/// The people's back-end of the walk (symbolic/writer.hpp) in one style: the terms and factors
/// in the order of the symbols' ranks, sums that are factors normalized by canonical(), powers
/// with negative exponents under a fraction line (but in GiNaC's syntax).
class ExpressionPrinter::StyleWriter : public symbolic::Writer {
 public:
  StyleWriter(const ExpressionPrinter& printer, Style style) : p_(printer), s_(style) {}

  /// A sum as its terms, anything else as one term (a negative power as a fraction).
  Written written(const ex& e) const override {
    if (is_a<GiNaC::add>(e)) return {sum(terms(e)), Precedence::sum};
    const Piece t = term(e);
    return {t.negative ? "-" + t.text : t.text, t.negative ? Precedence::sum : Precedence::product};
  }

  /// A factor of a product: sums and products in parentheses.
  std::string factor_text(const ex& f) const {
    if (is_a<GiNaC::add>(f) || is_a<GiNaC::mul>(f)) return "(" + write(f) + ")";
    if (is_a<GiNaC::power>(f)) return power(f.op(0), f.op(1)).text;
    if (is_a<GiNaC::symbol>(f)) return symbol(ex_to<GiNaC::symbol>(f));
    if (is_a<GiNaC::function>(f)) return function(f);
    if (is_a<GiNaC::numeric>(f)) return number(ex_to<GiNaC::numeric>(f)).text;
    return other(f);  // never produced by the engine: GiNaC's own spelling
  }

  /// A function, its power (the latex style's \cos^{2}) between its name and its argument.
  std::string function_text(const ex& e, const std::string& latex_power) const {
    const auto& f = ex_to<GiNaC::function>(e);
    std::string name = f.get_name();
    std::string joined;
    for (size_t i = 0; i < e.nops(); ++i) joined += (i ? ", " : "") + write(e.op(i));
    if (s_ == Style::ginac) return name + "(" + joined + ")";
    if (name == "csgn") name = "sgn";
    if (s_ != Style::latex) return name + "(" + joined + ")";
    static const std::set<std::string> known{"sin", "cos", "tan", "exp", "log", "sinh", "cosh", "tanh"};
    std::string head = known.count(name) ? "\\" + name : "\\operatorname{" + name + "}";
    head += latex_power;
    // \cos\theta_{2} for a single symbol, \cos(\theta_{1} + \theta_{2}) otherwise.
    if (e.nops() == 1 && is_a<GiNaC::symbol>(e.op(0))) return head + (joined[0] == '\\' ? "" : " ") + joined;
    return head + "(" + joined + ")";
  }

  std::string separator() const { return s_ == Style::ascii || s_ == Style::ginac ? "*" : " "; }

 protected:
  Product split(const ex& term) const override {
    ExpressionPrinter::Product c = p_.canonical(term);
    return {c.coefficient, std::move(c.factors)};
  }

  Piece factor(const ex& f, bool&) const override {
    if (s_ != Style::ginac && is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) &&
        ex_to<GiNaC::numeric>(f.op(1)).is_negative())
      return {f, factor_text(GiNaC::pow(f.op(0), -f.op(1))), false, true};
    return {f, factor_text(f)};
  }

  void order_terms(std::vector<Piece>& ts) const override {
    std::vector<ex> es;
    for (const Piece& t : ts) es.push_back(t.e);
    std::vector<Piece> out;
    for (const std::size_t i : p_.term_order(es)) out.push_back(std::move(ts[i]));
    ts = std::move(out);
  }

  void order_factors(std::vector<Piece>& fs) const override {
    std::vector<std::pair<FactorKey, Piece>> entries;
    for (Piece& f : fs) entries.push_back({p_.factor_key(f.e), std::move(f)});
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    fs.clear();
    for (auto& e : entries) fs.push_back(std::move(e.second));
  }

  std::string product(const GiNaC::numeric& c, const std::vector<Piece>& fs) const override {
    if (fs.empty()) return p_.print_number(c, s_);
    std::vector<std::string> numerator, denominator;
    for (const Piece& f : fs) (f.denominator ? denominator : numerator).push_back(f.text);
    std::string coef = c == 1 ? "" : p_.print_number(c, s_);
    const bool fraction = s_ != Style::ginac && c.is_rational() && !c.is_integer() && coef.find('.') == std::string::npos;
    if (fraction && !denominator.empty()) {
      if (!(c.numer() == 1)) numerator.insert(numerator.begin(), p_.print_number(c.numer(), s_));
      denominator.insert(denominator.begin(), p_.print_number(c.denom(), s_));
      coef.clear();
    }
    const std::string sep = separator();
    auto joined = [&](const std::vector<std::string>& parts) {
      std::string out;
      for (size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
      return out;
    };
    if (!coef.empty()) numerator.insert(numerator.begin(), coef);
    const std::string num = numerator.empty() ? "1" : joined(numerator);
    if (denominator.empty()) return num;
    if (s_ == Style::latex) return "\\frac{" + num + "}{" + joined(denominator) + "}";
    const std::string den = denominator.size() == 1 ? denominator[0] : "(" + joined(denominator) + ")";
    return (numerator.size() > 1 ? "(" + num + ")" : num) + "/" + den;
  }

  std::string sum(const std::vector<Piece>& ts) const override {
    std::vector<SignedTerm> signed_terms;
    for (const Piece& t : ts) signed_terms.push_back({t.negative, t.text});
    return ExpressionPrinter::join(signed_terms);
  }

  Written number(const GiNaC::numeric& n) const override { return {p_.print_number(n, s_)}; }

  std::string symbol(const GiNaC::symbol& sym) const override {
    const SymbolInfo& i = p_.info(sym);
    switch (s_) {
      case Style::unicode: return i.unicode;
      case Style::latex: return i.latex.empty() ? i.name : i.latex;
      default: return i.name;
    }
  }

  Written power(const ex& base, const ex& exponent) const override {
    std::string exp_text;
    if (is_integer_exponent(exponent)) {
      const long k = ex_to<GiNaC::numeric>(exponent).to_long();
      if (s_ == Style::unicode)
        exp_text = superscript(k);
      else if (s_ == Style::latex)
        exp_text = "^{" + std::to_string(k) + "}";
      else
        exp_text = k < 0 ? "^(" + std::to_string(k) + ")" : "^" + std::to_string(k);
    } else {
      const std::string x = write(exponent);
      exp_text = s_ == Style::latex ? "^{" + x + "}" : "^(" + x + ")";
    }
    if (is_a<GiNaC::symbol>(base)) {
      // A symbol with a superscript of its own (a floating base's v_{x}^{b}) is braced: TeX
      // refuses a double superscript.
      const std::string name = symbol(ex_to<GiNaC::symbol>(base));
      return {(s_ == Style::latex && name.find('^') != std::string::npos ? "{" + name + "}" : name) + exp_text};
    }
    if (is_a<GiNaC::function>(base)) {
      if (s_ == Style::latex) return {function_text(base, exp_text)};
      return {function_text(base, "") + exp_text};
    }
    if (is_a<GiNaC::numeric>(base) && ex_to<GiNaC::numeric>(base).is_integer() && !ex_to<GiNaC::numeric>(base).is_negative())
      return {p_.print_number(ex_to<GiNaC::numeric>(base), s_) + exp_text};
    const std::string inner = write(base);
    return {(s_ == Style::latex ? "\\left(" + inner + "\\right)" : "(" + inner + ")") + exp_text};
  }

  std::string function(const ex& f) const override { return function_text(f, ""); }

 private:
  const ExpressionPrinter& p_;
  Style s_;
};

ExpressionPrinter::FactorKey ExpressionPrinter::factor_key(const ex& f) const {
  FactorKey key;
  ex base = f;
  if (is_a<GiNaC::power>(f)) {
    base = f.op(0);
    if (is_a<GiNaC::numeric>(f.op(1)) && ex_to<GiNaC::numeric>(f.op(1)).is_real())
      key.neg_degree = -ex_to<GiNaC::numeric>(f.op(1)).to_double();
    else
      key.neg_degree = -1;
  } else {
    key.neg_degree = -1;
  }
  std::vector<GiNaC::symbol> syms;
  collect_symbols(f, syms);
  int max_class = 0;
  bool gravity = !syms.empty();
  key.lead = 1 << 30;
  for (const auto& s : syms) {
    const SymbolInfo& i = info(s);
    max_class = std::max(max_class, i.rank_class);
    gravity = gravity && i.gravity;
    key.lead = std::min(key.lead, i.rank_class * 10000000 + i.index);
  }
  // The classes, ten apart: gravity (a factor of nothing but gravity's parameters) goes between
  // the coordinates and the velocities, m2 d2 g cos(theta1), as a textbook writes it.
  if (is_a<GiNaC::numeric>(base)) {
    key.cls = 0;
  } else if (is_a<GiNaC::function>(base)) {
    key.cls = 60;
  } else if (is_a<GiNaC::add>(base)) {
    key.is_sum = 1;
    // A sum of parameters, or of parameters and coordinates without a function (m1 L1 + m2 d2),
    // is read as a coefficient and goes by its lowest-ranked symbol; any other sum last.
    bool function = false;
    for (GiNaC::const_preorder_iterator it = base.preorder_begin(); it != base.preorder_end(); ++it)
      function = function || is_a<GiNaC::function>(*it);
    key.cls = max_class <= 1 || (max_class == 2 && !function) ? 10 : 70;
  } else {
    key.cls = gravity && max_class == 1 ? 25 : max_class * 10;
  }
  key.text = StyleWriter(*this, Style::ginac).factor_text(f);
  return key;
}

std::string ExpressionPrinter::print(const ex& e) const { return StyleWriter(*this, style_).write(e); }

std::vector<SignedTerm> ExpressionPrinter::terms(const ex& e) const {
  std::vector<SignedTerm> out;
  for (const symbolic::Piece& t : StyleWriter(*this, style_).terms(e)) out.push_back({t.negative, t.text});
  return out;
}

std::vector<ex> ExpressionPrinter::ordered_terms(const ex& e) const {
  return is_a<GiNaC::add>(e) ? sorted_terms(e) : std::vector<ex>{e};
}

bool ExpressionPrinter::leads_negative(const ex& e) const {
  if (!is_a<GiNaC::add>(e)) return is_negative(e);
  return is_negative(sorted_terms(e).front());
}

std::string ExpressionPrinter::join(const std::vector<SignedTerm>& terms) {
  std::string out;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (i == 0)
      out += terms[i].negative ? "-" : "";
    else
      out += terms[i].negative ? " - " : " + ";
    out += terms[i].text;
  }
  return out.empty() ? "0" : out;
}

SignedTerm ExpressionPrinter::coefficient_times(const ex& coefficient_expr, const ex& symbol) const {
  const StyleWriter w(*this, style_);
  const std::string sym = w.write(symbol);
  if (coefficient_expr.is_equal(1)) return {false, sym};
  if (coefficient_expr.is_equal(-1)) return {true, sym};
  if (is_a<GiNaC::add>(coefficient_expr)) return {false, "(" + w.write(coefficient_expr) + ")" + w.separator() + sym};
  const symbolic::Piece t = w.term(coefficient_expr);
  return {t.negative, t.text + w.separator() + sym};
}

std::string ExpressionPrinter::print_number(const GiNaC::numeric& n, Style s) const {
  // A decimal rounded for reading (print --digits); never in Style::ginac.
  const auto rounded = [&] { return spell_decimal(fmt::format("{:.{}g}", n.to_double(), digits_), s); };
  std::ostringstream out;
  if (n.is_integer()) {
    out << n;
    return out.str();
  }
  if (n.is_rational()) {
    const GiNaC::numeric p = n.numer(), q = n.denom();
    std::ostringstream ps, qs;
    ps << p;
    qs << q;
    if (s == Style::ginac) return ps.str() + "/" + qs.str();
    // A denominator 2^a 5^b of 10 or more is a finite decimal as written (9.81); others are fractions.
    GiNaC::numeric r = q;
    int twos = 0, fives = 0;
    while (GiNaC::irem(r, 2).is_zero()) r = r / 2, ++twos;
    while (GiNaC::irem(r, 5).is_zero()) r = r / 5, ++fives;
    if (r == 1 && q >= 10 && digits_ > 0) return rounded();
    if (r == 1 && q >= 10) {
      const int k = std::max(twos, fives);
      const GiNaC::numeric scaled = GiNaC::abs(p) * GiNaC::numeric(10).power(GiNaC::numeric(k)) / q;
      std::ostringstream ds;
      ds << scaled;
      std::string digits = ds.str();
      if (static_cast<int>(digits.size()) <= k) digits = std::string(k + 1 - digits.size(), '0') + digits;
      digits.insert(digits.size() - k, ".");
      return (p.is_negative() ? "-" : "") + digits;
    }
    if (s == Style::latex) return (p.is_negative() ? "-" : "") + std::string("\\frac{") + (ps.str()[0] == '-' ? ps.str().substr(1) : ps.str()) + "}{" + qs.str() + "}";
    return ps.str() + "/" + qs.str();
  }
  if (n.is_real() && digits_ > 0 && s != Style::ginac) return rounded();
  if (n.is_real()) return spell_decimal(model::shortest_decimal(n.to_double()), s);
  out << n;
  return out.str();
}

ParameterRole parameter_role(const model::Model& model, const model::Parameter& p) {
  for (unsigned a = 0; a < 3; ++a)
    if (model.gravity(a, 0).has(p.symbol)) return ParameterRole::gravity;
  const model::Text& unit = p.unit;
  if (unit == "kg") return ParameterRole::mass;
  if (unit == "m") return ParameterRole::length;
  for (const char* a : {"m/s^2", "m/s2", "m/s\xC2\xB2", "m s^-2", "m/s/s"})
    if (unit == a) return ParameterRole::gravity;
  if (!unit.empty()) return ParameterRole::other;
  for (const auto& j : model.joints)
    for (const model::Body& b : j.bodies())
      if (b.mass.has(p.symbol)) return ParameterRole::mass;
  return ParameterRole::other;
}

std::string coordinates_and_parameters(const model::Model& model, const ExpressionPrinter& p) {
  std::ostringstream out;
  out << "coordinates:";
  for (int k = 0; k < model.coordinates(); ++k) out << (k ? ", " : " ") << p.print(model.joints[model.independent_joint(k)].q);
  // A coupled joint's coordinate is its source's through the coupling.
  for (const model::Joint& j : model.joints)
    if (j.mimic)
      out << "; " << p.print(j.q) << " = " << p.print(j.mimic->multiplier * model.joints[j.mimic->source].q + j.mimic->offset);
  if (model.floating_base)
    out << " after the floating base's position in {0}, unit quaternion, and twist in {b} (see generate's header)";
  out << "\n";
  if (!model.parameters.empty()) {
    // With the description's own words for them, one to a line; else all on one line.
    const bool described = std::any_of(model.parameters.begin(), model.parameters.end(),
                                       [](const model::Parameter& par) { return !par.description.empty(); });
    out << "parameters:";
    for (size_t i = 0; i < model.parameters.size(); ++i) {
      const auto& par = model.parameters[i];
      out << (described ? "\n  " : i ? ", " : " ") << p.print(par.symbol) << " = "
          << spell_decimal(model::shortest_decimal(par.value), p.style())
          << (par.unit.empty() ? "" : " " + escape::terminal(par.unit));
      if (described && !par.description.empty()) out << ": " << escape::terminal(par.description);
    }
    out << "\n";
  }
  return out.str();
}

namespace {
/// A unit after a value in LaTeX: in math, upright with its powers raised, where it parses.
std::string unit_text(const model::Text& unit) {
  if (unit.empty()) return "";
  const std::string math = escape::latex_unit_math(unit, 40);
  return math.empty() ? "~" + escape::latex_text(unit) : "~$" + math + "$";
}
}  // namespace

std::string latex_parameters(const model::Model& model, const ExpressionPrinter& p) {
  if (model.parameters.empty()) return "";
  std::ostringstream out;
  out << "\\begin{itemize}\n";
  for (const auto& par : model.parameters) {
    out << "\\item $" << p.print(par.symbol) << " = " << spell_decimal(model::shortest_decimal(par.value), Style::latex)
        << "$" << unit_text(par.unit)
        << (par.description.empty() ? "" : ": " + escape::latex_text(par.description)) << "\n";
  }
  out << "\\end{itemize}\n";
  return out.str();
}

}  // namespace eomgen::emit
