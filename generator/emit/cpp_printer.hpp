// C++ text of the IR's expressions, for the emitted headers: every symbol spelled as the caller
// says (q[0], p.m1, t17), numbers as double literals, integer powers as products, sums and
// products in an order fixed by their text (never by GiNaC's hash order). The same text is C99's,
// Python's and MATLAB's with the functions renamed (emit/languages.hpp).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace eomgen::emit {

class CppPrinter {
 public:
  /// `spellings`: the C++ text of each symbol an expression may hold; a symbol missing from it
  /// prints as its name.
  /// `scalar`: the type that numbers are written as ("S": S(0.5) * x, so that a float or autodiff
  /// scalar takes no double); empty, plain double literals.
  explicit CppPrinter(std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> spellings, std::string scalar = "")
      : spellings_(std::move(spellings)), scalar_(std::move(scalar)) {}
  std::string print(const GiNaC::ex& e) const;
  void spell(const GiNaC::ex& symbol, std::string text) { spellings_[symbol] = std::move(text); }
  void set_scalar(std::string scalar) { scalar_ = std::move(scalar); }
  /// `function` (GiNaC's name: csgn, sin, cos, sqrt, abs, or pow for a power that is not an
  /// integer or 1/2) written as `text` (C's fabs, NumPy's sign, MATLAB's power); csgn is
  /// detail::sign, the header's, unless renamed.
  void rename_function(const std::string& function, std::string text) { functions_[function] = std::move(text); }

 private:
  enum Precedence { sum = 1, product = 2, atom = 3 };
  std::string print(const GiNaC::ex& e, Precedence& precedence) const;
  std::string operand(const GiNaC::ex& e, Precedence needed) const;
  /// A term as its text without the sign, and whether it is negative.
  std::pair<std::string, bool> product_parts(const GiNaC::ex& e) const;
  /// A sum's terms: (text without the sign, negative).
  std::vector<std::pair<std::string, bool>> sum_terms(const GiNaC::ex& e) const;
  static std::string join(std::vector<std::pair<std::string, bool>> terms);
  /// A number's literal, as scalar_(literal) when scalar_ is set.
  std::string number(double x) const;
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
