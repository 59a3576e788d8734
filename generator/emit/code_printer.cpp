#include "emit/code_printer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "error.hpp"
#include "model/model.hpp"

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

using symbolic::Piece;
using symbolic::Precedence;
using symbolic::Written;

std::string CodePrinter::literal(double x) const {
  return scalar_.empty() ? cpp_double(x) : scalar_ + "(" + cpp_double(x) + ")";
}

Piece CodePrinter::factor(const ex& f, bool& negative) const {
  // A power with a negative integer exponent goes under the line as its reciprocal.
  const bool inverse = symbolic::integer_exponent(is_a<GiNaC::power>(f) ? f.op(1) : ex(0)) < 0;
  const ex g = inverse ? GiNaC::pow(f.op(0), -f.op(1)) : f;
  const bool power_of_sum = is_a<GiNaC::power>(g) && is_a<GiNaC::add>(g.op(0)) && symbolic::integer_exponent(g.op(1)) != 0;
  if (!is_a<GiNaC::add>(g) && !power_of_sum) return {f, operand(g, inverse ? Precedence::atom : Precedence::product), false, inverse};
  bool flipped = false;
  const std::string base = sum_factor(power_of_sum ? g.op(0) : g, flipped);
  const long k = power_of_sum ? symbolic::integer_exponent(g.op(1)) : 1;
  if (flipped && k % 2 != 0) negative = !negative;
  std::string text = base;
  for (long i = 1; i < k; ++i) text += " * " + base;
  if (k > 1 && inverse) text = "(" + text + ")";
  return {f, text, false, inverse};
}

void CodePrinter::order_terms(std::vector<Piece>& ts) const {
  // Positive terms first, each group in the order of its text.
  std::sort(ts.begin(), ts.end(), [](const Piece& a, const Piece& b) {
    return a.negative != b.negative ? !a.negative : a.text < b.text;
  });
}

void CodePrinter::order_factors(std::vector<Piece>& fs) const {
  std::sort(fs.begin(), fs.end(), [](const Piece& a, const Piece& b) { return a.text < b.text; });
}

std::string CodePrinter::product(const GiNaC::numeric& magnitude, const std::vector<Piece>& fs) const {
  const bool numerator = std::any_of(fs.begin(), fs.end(), [](const Piece& f) { return !f.denominator; });
  std::string out;
  if (magnitude != 1 || !numerator) out = literal(magnitude.to_double());
  for (const Piece& f : fs)
    if (!f.denominator) out += (out.empty() ? "" : " * ") + f.text;
  for (const Piece& f : fs)
    if (f.denominator) out += " / " + f.text;
  return out;
}

std::string CodePrinter::sum(const std::vector<Piece>& ts) const {
  std::string out = ts[0].negative ? "-" + ts[0].text : ts[0].text;
  for (std::size_t k = 1; k < ts.size(); ++k) out += (ts[k].negative ? " - " : " + ") + ts[k].text;
  return out;
}

Written CodePrinter::number(const GiNaC::numeric& n) const {
  if (!n.is_real()) throw EmitError("generate", "a complex number cannot be emitted as C++");
  const double x = n.to_double();
  return x < 0 ? Written{"-" + literal(-x), Precedence::sum} : Written{literal(x), Precedence::atom};
}

std::string CodePrinter::symbol(const GiNaC::symbol& s) const {
  const auto it = spellings_.find(s);
  return it == spellings_.end() ? s.get_name() : it->second;
}

std::string CodePrinter::other(const ex& e) const {
  if (is_a<GiNaC::constant>(e)) return literal(ex_to<GiNaC::numeric>(e.evalf()).to_double());
  throw EmitError("generate", "an expression of this kind cannot be emitted as C++");
}

Written CodePrinter::power(const ex& base, const ex& exponent) const {
  if (const long k = symbolic::integer_exponent(exponent); k != 0) {
    // A sum in its canonical sign (Writer::sum_factor): an odd power takes the flip out as a minus.
    bool flipped = false;
    const std::string b = is_a<GiNaC::add>(base) ? sum_factor(base, flipped) : operand(base, Precedence::atom);
    const bool negative = flipped && k % 2 != 0;
    std::string out = b;
    for (long i = 1; i < std::labs(k); ++i) out += " * " + b;
    if (k < 0) out = literal(1) + " / " + (std::labs(k) > 1 ? "(" + out + ")" : out);
    const Precedence p = negative ? Precedence::sum : (k < 0 || std::labs(k) > 1) ? Precedence::product : Precedence::atom;
    return {negative ? "-" + out : out, p};
  }
  if (exponent.is_equal(GiNaC::numeric(1, 2))) return {"sqrt(" + print(base) + ")"};
  const auto it = functions_.find("pow");
  return {(it == functions_.end() ? std::string("pow") : it->second) + "(" + print(base) + ", " + print(exponent) + ")"};
}

std::string CodePrinter::function(const ex& e) const {
  std::string name = ex_to<GiNaC::function>(e).get_name();
  if (name != "csgn" && name != "sin" && name != "cos" && name != "sqrt" && name != "abs")
    throw EmitError("generate", "the function " + name + " cannot be emitted as C++");
  if (const auto it = functions_.find(name); it != functions_.end()) name = it->second;
  std::string args;
  for (std::size_t k = 0; k < e.nops(); ++k) args += (k ? ", " : "") + print(e.op(k));
  return name + "(" + args + ")";
}

}  // namespace eomgen::emit
