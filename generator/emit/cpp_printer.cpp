#include "emit/cpp_printer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "error.hpp"
#include "model/model.hpp"
#include "symbolic/canonical.hpp"

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

std::string cpp_double(double x) {
  if (!std::isfinite(x)) throw EmitError("generate", "a number that is not finite (" + model::shortest_decimal(x) + ") cannot be emitted as C++");
  std::string s = model::shortest_decimal(x);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

void require_finite(const ex& e, const std::string& what) {
  std::vector<ex> stack{e};
  while (!stack.empty()) {
    const ex f = stack.back();
    stack.pop_back();
    double x = 0;
    if (is_a<GiNaC::numeric>(f))
      x = GiNaC::real(ex_to<GiNaC::numeric>(f)).to_double() + GiNaC::imag(ex_to<GiNaC::numeric>(f)).to_double();
    else if (is_a<GiNaC::constant>(f))
      x = ex_to<GiNaC::numeric>(f.evalf()).to_double();
    if (!std::isfinite(x))
      throw EmitError(what, "holds a number that is not finite as a double (" + model::shortest_decimal(x) +
                      "); the description's numbers are too large");
    for (std::size_t k = 0; k < f.nops(); ++k) stack.push_back(f.op(k));
  }
}

namespace {

using symbolic::split_coefficient;

}  // namespace

std::string CppPrinter::number(double x) const {
  return scalar_.empty() ? cpp_double(x) : scalar_ + "(" + cpp_double(x) + ")";
}

std::pair<std::string, bool> CppPrinter::product_parts(const ex& e) const {
  if (!is_a<GiNaC::mul>(e)) {
    if (is_a<GiNaC::numeric>(e) && ex_to<GiNaC::numeric>(e).is_negative())
      return {number(-ex_to<GiNaC::numeric>(e).to_double()), true};
    return {operand(e, product), false};
  }
  const auto [c, rest] = split_coefficient(e);
  bool negative = c.is_negative();
  std::vector<std::string> numerator, denominator;
  GiNaC::exvector factors = is_a<GiNaC::mul>(rest) ? GiNaC::exvector(rest.begin(), rest.end()) : GiNaC::exvector{rest};
  for (const ex& f : factors) {
    const bool inverse = is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) &&
                         ex_to<GiNaC::numeric>(f.op(1)).is_integer() && ex_to<GiNaC::numeric>(f.op(1)).is_negative();
    const ex g = inverse ? GiNaC::pow(f.op(0), -f.op(1)) : f;
    if (g.is_equal(1)) continue;
    // A sum (or an integer power of one) as a factor: in the canonical sign of
    // symbolic::flip_sum, whatever sign GiNaC gave it.
    const bool power_of_sum = is_a<GiNaC::power>(g) && is_a<GiNaC::add>(g.op(0)) &&
                              is_a<GiNaC::numeric>(g.op(1)) && ex_to<GiNaC::numeric>(g.op(1)).is_integer();
    std::string text;
    if (is_a<GiNaC::add>(g) || power_of_sum) {
      auto terms = sum_terms(power_of_sum ? g.op(0) : g);
      if (symbolic::flip_sum(terms)) {
        for (auto& t : terms) t.second = !t.second;
        if (!power_of_sum || ex_to<GiNaC::numeric>(g.op(1)).is_odd()) negative = !negative;
      }
      const std::string base = "(" + join(terms) + ")";
      text = base;
      const long k = power_of_sum ? ex_to<GiNaC::numeric>(g.op(1)).to_long() : 1;
      for (long i = 1; i < k; ++i) text += " * " + base;
      if (k > 1 && inverse) text = "(" + text + ")";
    } else {
      text = operand(g, inverse ? atom : product);
    }
    (inverse ? denominator : numerator).push_back(text);
  }
  std::sort(numerator.begin(), numerator.end());
  std::sort(denominator.begin(), denominator.end());
  const GiNaC::numeric magnitude = GiNaC::abs(c);
  std::string out;
  if (magnitude != 1 || numerator.empty()) out = number(magnitude.to_double());
  for (const std::string& f : numerator) out += (out.empty() ? "" : " * ") + f;
  for (const std::string& f : denominator) out += " / " + f;
  return {out, negative};
}

std::vector<std::pair<std::string, bool>> CppPrinter::sum_terms(const ex& e) const {
  std::vector<std::pair<std::string, bool>> terms;
  for (std::size_t k = 0; k < e.nops(); ++k) terms.push_back(product_parts(e.op(k)));
  return terms;
}

std::string CppPrinter::join(std::vector<std::pair<std::string, bool>> terms) {
  // Positive terms first, each group in the order of its text.
  std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? !a.second : a.first < b.first;
  });
  std::string out = terms[0].second ? "-" + terms[0].first : terms[0].first;
  for (std::size_t k = 1; k < terms.size(); ++k) out += (terms[k].second ? " - " : " + ") + terms[k].first;
  return out;
}

std::string CppPrinter::operand(const ex& e, Precedence needed) const {
  Precedence p = atom;
  const std::string text = print(e, p);
  return p < needed ? "(" + text + ")" : text;
}

std::string CppPrinter::print(const ex& e) const {
  Precedence p = atom;
  return print(e, p);
}

std::string CppPrinter::print(const ex& e, Precedence& precedence) const {
  precedence = atom;
  if (is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) throw EmitError("generate", "a complex number cannot be emitted as C++");
    const double x = n.to_double();
    if (x < 0) precedence = sum;
    return x < 0 ? "-" + number(-x) : number(x);
  }
  if (is_a<GiNaC::symbol>(e)) {
    const auto it = spellings_.find(e);
    return it == spellings_.end() ? ex_to<GiNaC::symbol>(e).get_name() : it->second;
  }
  if (is_a<GiNaC::constant>(e)) return number(ex_to<GiNaC::numeric>(e.evalf()).to_double());
  if (is_a<GiNaC::add>(e)) {
    precedence = sum;
    return join(sum_terms(e));
  }
  if (is_a<GiNaC::mul>(e)) {
    const auto [text, negative] = product_parts(e);
    precedence = negative ? sum : product;
    return negative ? "-" + text : text;
  }
  if (is_a<GiNaC::power>(e)) {
    const ex& base = e.op(0);
    const ex& exponent = e.op(1);
    if (is_a<GiNaC::numeric>(exponent) && ex_to<GiNaC::numeric>(exponent).is_integer()) {
      const long k = ex_to<GiNaC::numeric>(exponent).to_long();
      // A sum in the canonical sign of symbolic::flip_sum, whatever sign GiNaC gave it (which
      // can differ between runs): an odd power takes the flip out as a minus.
      bool negative = false;
      std::string b;
      if (is_a<GiNaC::add>(base)) {
        auto terms = sum_terms(base);
        if (symbolic::flip_sum(terms)) {
          for (auto& t : terms) t.second = !t.second;
          negative = k % 2 != 0;
        }
        b = "(" + join(terms) + ")";
      } else {
        b = operand(base, atom);
      }
      std::string out = b;
      for (long i = 1; i < std::labs(k); ++i) out += " * " + b;
      if (k < 0) out = number(1) + " / " + (std::labs(k) > 1 ? "(" + out + ")" : out);
      precedence = negative ? sum : (k < 0 || std::labs(k) > 1) ? product : atom;
      return negative ? "-" + out : out;
    }
    if (exponent.is_equal(GiNaC::numeric(1, 2))) return "sqrt(" + print(base) + ")";
    const auto it = functions_.find("pow");
    return (it == functions_.end() ? std::string("pow") : it->second) + "(" + print(base) + ", " + print(exponent) + ")";
  }
  if (is_a<GiNaC::function>(e)) {
    std::string name = ex_to<GiNaC::function>(e).get_name();
    if (name != "csgn" && name != "sin" && name != "cos" && name != "sqrt" && name != "abs")
      throw EmitError("generate", "the function " + name + " cannot be emitted as C++");
    if (const auto it = functions_.find(name); it != functions_.end()) name = it->second;
    std::string args;
    for (std::size_t k = 0; k < e.nops(); ++k) args += (k ? ", " : "") + print(e.op(k));
    return name + "(" + args + ")";
  }
  throw EmitError("generate", "an expression of this kind cannot be emitted as C++");
}

}  // namespace eomgen::emit
