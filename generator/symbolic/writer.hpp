// One ordered walk over GiNaC expressions for every text the project writes: the canonical text
// the DAG hash-conses on (symbolic/canonical.hpp), the code of the emitted files
// (emit/code_printer.hpp: C++, C99, Python, MATLAB) and the equations for people
// (emit/expression_printer.hpp: Unicode, ASCII, LaTeX, GiNaC's syntax).
//
// The walk is the same for all of them: a sum is its terms; a term is its sign, its numeric
// coefficient and its other factors, each over or under the line; a factor that is a sum may be
// written in a sign of its own, which then goes into the term's. A back-end says how each piece
// is spelled (number, symbol, power, function, product, sum) and in which order the terms and
// the factors come: by their own text (the code), or by the ranks of their symbols (for people),
// never by GiNaC's hash order, which can vary from run to run.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace eomgen::symbolic {

/// How tightly a written expression binds: a back-end puts a looser one in parentheses where a
/// tighter one is needed.
enum class Precedence { sum = 1, product = 2, atom = 3 };

struct Written {
  std::string text;
  Precedence precedence = Precedence::atom;
};

/// A term of a sum or a factor of a product, written.
struct Piece {
  GiNaC::ex e;            // the term, or the factor as it stands in the term
  std::string text;       // a term: without its sign; a factor under the line: as its reciprocal
  bool negative = false;  // a term: its sign
  bool denominator = false;  // a factor: written under the line
};

class Writer {
 public:
  virtual ~Writer() = default;
  std::string write(const GiNaC::ex& e) const { return written(e).text; }
  /// By default: a number, symbol, power or function spelled as such, a sum as its terms, a
  /// product as one term.
  virtual Written written(const GiNaC::ex& e) const;
  /// The terms of e (one if e is not a sum) in the back-end's order, each with its sign apart.
  std::vector<Piece> terms(const GiNaC::ex& e) const;
  /// One term: its text without the sign, and the sign.
  Piece term(const GiNaC::ex& t) const;

  /// A term as its numeric coefficient and its other factors.
  struct Product {
    GiNaC::numeric coefficient = 1;
    std::vector<GiNaC::ex> factors;
  };

 protected:
  /// `term` taken apart; by default the numbers multiplied into the coefficient.
  virtual Product split(const GiNaC::ex& term) const;
  /// A factor (never 1) of a term, written; `negative` (the term's sign) flips where the factor
  /// is written negated, a sum in a sign of its own.
  virtual Piece factor(const GiNaC::ex& f, bool& negative) const = 0;
  virtual void order_terms(std::vector<Piece>& terms) const = 0;
  /// The factors of one term, over and under the line together (the product keeps their order).
  virtual void order_factors(std::vector<Piece>& factors) const = 0;
  /// A term's magnitude: `magnitude` (the coefficient, made positive when it was negative)
  /// times the factors in order.
  virtual std::string product(const GiNaC::numeric& magnitude, const std::vector<Piece>& factors) const = 0;
  /// The terms in order, with their signs.
  virtual std::string sum(const std::vector<Piece>& terms) const = 0;
  virtual Written number(const GiNaC::numeric& n) const = 0;
  virtual std::string symbol(const GiNaC::symbol& s) const = 0;
  virtual Written power(const GiNaC::ex& base, const GiNaC::ex& exponent) const = 0;
  virtual std::string function(const GiNaC::ex& f) const = 0;
  /// Anything else (a constant such as Pi): GiNaC's own spelling by default.
  virtual std::string other(const GiNaC::ex& e) const;

  /// The text of e, in parentheses when it binds less than `needed`.
  std::string operand(const GiNaC::ex& e, Precedence needed) const;
  /// A sum as a factor, "(a - b)", in its canonical sign: the one in which its term of smallest
  /// text, sign aside, is positive, whatever sign GiNaC gave it (which can differ from run to
  /// run); `flipped` says the sum was negated for it.
  std::string sum_factor(const GiNaC::ex& sum, bool& flipped) const;
};

/// The numeric coefficient of a term and the term without it.
std::pair<GiNaC::numeric, GiNaC::ex> split_coefficient(const GiNaC::ex& term);

/// An integer power's exponent, or 0 if `exponent` is not an integer.
long integer_exponent(const GiNaC::ex& exponent);

}  // namespace eomgen::symbolic
