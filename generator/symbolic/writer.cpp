#include "symbolic/writer.hpp"

#include <algorithm>
#include <sstream>

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

std::pair<GiNaC::numeric, ex> split_coefficient(const ex& term) {
  if (is_a<GiNaC::numeric>(term)) return {ex_to<GiNaC::numeric>(term), 1};
  if (!is_a<GiNaC::mul>(term)) return {1, term};
  GiNaC::numeric c = 1;
  GiNaC::exvector rest;
  for (std::size_t k = 0; k < term.nops(); ++k) {
    if (is_a<GiNaC::numeric>(term.op(k)))
      c *= ex_to<GiNaC::numeric>(term.op(k));
    else
      rest.push_back(term.op(k));
  }
  return {c, GiNaC::mul(rest)};
}

long integer_exponent(const ex& exponent) {
  if (!is_a<GiNaC::numeric>(exponent) || !ex_to<GiNaC::numeric>(exponent).is_integer()) return 0;
  return ex_to<GiNaC::numeric>(exponent).to_long();
}

Written Writer::written(const ex& e) const {
  if (is_a<GiNaC::numeric>(e)) return number(ex_to<GiNaC::numeric>(e));
  if (is_a<GiNaC::symbol>(e)) return {symbol(ex_to<GiNaC::symbol>(e)), Precedence::atom};
  if (is_a<GiNaC::add>(e)) return {sum(terms(e)), Precedence::sum};
  if (is_a<GiNaC::mul>(e)) {
    const Piece t = term(e);
    return t.negative ? Written{"-" + t.text, Precedence::sum} : Written{t.text, Precedence::product};
  }
  if (is_a<GiNaC::power>(e)) return power(e.op(0), e.op(1));
  if (is_a<GiNaC::function>(e)) return {function(e), Precedence::atom};
  return {other(e), Precedence::atom};
}

std::vector<Piece> Writer::terms(const ex& e) const {
  std::vector<Piece> out;
  if (is_a<GiNaC::add>(e))
    for (std::size_t k = 0; k < e.nops(); ++k) out.push_back(term(e.op(k)));
  else
    out.push_back(term(e));
  order_terms(out);
  return out;
}

Piece Writer::term(const ex& t) const {
  const Product p = split(t);
  const bool coefficient_negative = p.coefficient.is_real() && p.coefficient.is_negative();
  bool negative = coefficient_negative;  // and a factor written negated flips it
  std::vector<Piece> factors;
  for (const ex& f : p.factors)
    if (!f.is_equal(1)) factors.push_back(factor(f, negative));
  order_factors(factors);
  return {t, product(coefficient_negative ? -p.coefficient : p.coefficient, factors), negative};
}

Writer::Product Writer::split(const ex& term) const {
  const auto [c, rest] = split_coefficient(term);
  Product p{c, {}};
  if (is_a<GiNaC::mul>(rest))
    p.factors.assign(rest.begin(), rest.end());
  else if (!rest.is_equal(1))
    p.factors.push_back(rest);
  return p;
}

std::string Writer::other(const ex& e) const {
  std::ostringstream s;
  s << e;
  return s.str();
}

std::string Writer::sum_factor(const ex& sum_expr, bool& flipped) const {
  std::vector<Piece> ts = terms(sum_expr);
  const auto smallest = std::min_element(ts.begin(), ts.end(), [](const Piece& a, const Piece& b) { return a.text < b.text; });
  flipped = smallest != ts.end() && smallest->negative;
  if (flipped) {
    for (Piece& t : ts) t.negative = !t.negative;
    order_terms(ts);
  }
  return "(" + sum(ts) + ")";
}

std::string Writer::operand(const ex& e, Precedence needed) const {
  const Written w = written(e);
  return w.precedence < needed ? "(" + w.text + ")" : w.text;
}

}  // namespace eomgen::symbolic
