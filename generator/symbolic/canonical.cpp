#include "symbolic/canonical.hpp"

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

bool flip_sum(const std::vector<std::pair<std::string, bool>>& terms) {
  const auto smallest = std::min_element(terms.begin(), terms.end(),
                                         [](const auto& a, const auto& b) { return a.first < b.first; });
  return smallest != terms.end() && smallest->second;
}

namespace {

std::string number_text(const GiNaC::numeric& n) {
  std::ostringstream s;
  s << n;
  return s.str();
}

/// The text of a sum as its terms (sign aside) and signs.
std::vector<std::pair<std::string, bool>> sum_terms(const ex& sum);

/// A product's text with its sign apart: negative if the product is.
std::pair<std::string, bool> product_text(const ex& e) {
  const auto [c, rest] = split_coefficient(e);
  bool negative = c.is_negative();
  std::vector<std::string> factors;
  const GiNaC::exvector list = is_a<GiNaC::mul>(rest) ? GiNaC::exvector(rest.begin(), rest.end()) : GiNaC::exvector{rest};
  for (const ex& f : list) {
    if (f.is_equal(1)) continue;
    const bool power_of_sum = is_a<GiNaC::power>(f) && is_a<GiNaC::add>(f.op(0));
    if (is_a<GiNaC::add>(f) || power_of_sum) {
      auto terms = sum_terms(power_of_sum ? f.op(0) : f);
      if (flip_sum(terms)) {
        for (auto& t : terms) t.second = !t.second;
        const bool odd = !power_of_sum || (is_a<GiNaC::numeric>(f.op(1)) && ex_to<GiNaC::numeric>(f.op(1)).is_odd());
        if (odd) negative = !negative;
      }
      std::sort(terms.begin(), terms.end());
      std::string text = "(";
      for (const auto& t : terms) text += (t.second ? "-" : "+") + t.first;
      text += ")";
      if (power_of_sum) text += "^" + canonical_text(f.op(1));
      factors.push_back(text);
    } else {
      factors.push_back(canonical_text(f));
    }
  }
  std::sort(factors.begin(), factors.end());
  const GiNaC::numeric magnitude = GiNaC::abs(c);
  std::string out = magnitude == 1 && !factors.empty() ? "" : number_text(magnitude);
  for (const std::string& f : factors) out += (out.empty() ? "" : "*") + f;
  return {out, negative};
}

std::vector<std::pair<std::string, bool>> sum_terms(const ex& sum) {
  std::vector<std::pair<std::string, bool>> terms;
  for (std::size_t k = 0; k < sum.nops(); ++k) terms.push_back(product_text(sum.op(k)));
  return terms;
}

}  // namespace

std::string canonical_text(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return ex_to<GiNaC::symbol>(e).get_name();
  if (is_a<GiNaC::numeric>(e)) return number_text(ex_to<GiNaC::numeric>(e));
  if (is_a<GiNaC::add>(e)) {
    auto terms = sum_terms(e);
    std::sort(terms.begin(), terms.end());
    std::string out;
    for (const auto& t : terms) out += (t.second ? "-" : "+") + t.first;
    return out;
  }
  if (is_a<GiNaC::mul>(e)) {
    const auto [text, negative] = product_text(e);
    return (negative ? "-" : "") + text;
  }
  if (is_a<GiNaC::power>(e)) return "(" + canonical_text(e.op(0)) + ")^" + canonical_text(e.op(1));
  if (is_a<GiNaC::function>(e)) {
    std::string out = ex_to<GiNaC::function>(e).get_name() + "(";
    for (std::size_t k = 0; k < e.nops(); ++k) out += (k ? "," : "") + canonical_text(e.op(k));
    return out + ")";
  }
  std::ostringstream s;
  s << e;
  return s.str();
}

}  // namespace eomgen::symbolic
