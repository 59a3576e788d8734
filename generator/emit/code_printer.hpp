// C++ text of the IR's expressions, for the emitted headers: every symbol spelled as the caller
// says (q[0], p.m1, t17), numbers as double literals, integer powers as products, sums and
// products in an order fixed by their text (never by GiNaC's hash order). The same text is C99's,
// Python's and MATLAB's with the functions renamed (each back-end of emit/, emit/backend.hpp). A back-end of the one walk
// over sums and products (symbolic/writer.hpp).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "symbolic/writer.hpp"

namespace eomgen::emit {

class CodePrinter : public symbolic::Writer {
 public:
  /// `spellings`: the C++ text of each symbol an expression may hold; a symbol missing from it
  /// prints as its name.
  /// `scalar`: the type that numbers are written as ("S": S(0.5) * x, so that a float or autodiff
  /// scalar takes no double); empty, plain double literals.
  explicit CodePrinter(std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> spellings, std::string scalar = "")
      : spellings_(std::move(spellings)), scalar_(std::move(scalar)) {}
  std::string print(const GiNaC::ex& e) const { return write(e); }
  void spell(const GiNaC::ex& symbol, std::string text) { spellings_[symbol] = std::move(text); }
  void set_scalar(std::string scalar) { scalar_ = std::move(scalar); }
  /// `function` (GiNaC's name: csgn, sin, cos, sqrt, abs, or pow for a power that is not an
  /// integer or 1/2) written as `text` (C's fabs, NumPy's sign, MATLAB's power); csgn is
  /// detail::sign, the header's, unless renamed.
  void rename_function(const std::string& function, std::string text) { functions_[function] = std::move(text); }

 protected:
  symbolic::Piece factor(const GiNaC::ex& f, bool& negative) const override;
  void order_terms(std::vector<symbolic::Piece>& terms) const override;
  void order_factors(std::vector<symbolic::Piece>& factors) const override;
  std::string product(const GiNaC::numeric& magnitude, const std::vector<symbolic::Piece>& factors) const override;
  std::string sum(const std::vector<symbolic::Piece>& terms) const override;
  symbolic::Written number(const GiNaC::numeric& n) const override;
  std::string symbol(const GiNaC::symbol& s) const override;
  symbolic::Written power(const GiNaC::ex& base, const GiNaC::ex& exponent) const override;
  std::string function(const GiNaC::ex& f) const override;
  std::string other(const GiNaC::ex& e) const override;

 private:
  /// A number's literal, as scalar_(literal) when scalar_ is set.
  std::string literal(double x) const;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> spellings_;
  std::string scalar_;
  std::map<std::string, std::string> functions_{{"csgn", "detail::sign"}};
};

/// A double as a C++ literal that reads back to the same value: "0.5", "2.0", "1.0000000000000001e-05".
/// Throws EmitError for inf or nan, which no header may hold.
std::string cpp_double(double x);

/// Throws EmitError "`what`: ..." if e holds a number that is not finite as a double (an exact
/// 1e400 that overflows, a nan): the emitters' last guard, with the function and entry as `what`.
void require_finite(const GiNaC::ex& e, const std::string& what);

}  // namespace eomgen::emit
