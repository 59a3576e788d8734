// A printer of GiNaC expressions for people (Unicode or ASCII text, LaTeX) and for GiNaC's own
// parser, whose output depends only on the expression's meaning and the Model, never on GiNaC's
// hash order (which may vary from run to run). A back-end of the one walk over sums and products
// (symbolic/writer.hpp), with an order of its own.
//
// The stable order, used for every sum and every product:
//  - the symbols rank as: parameters by their role (masses, lengths, others, gravity: ParameterRole)
//    and within a role in description order, then the joint coordinates q, then
//    the velocities qd, then the accelerations qdd (each in joint order), then any other symbol
//    by name;
//  - the factors of a product: the numeric coefficient first, then factors over parameters only
//    (symbols, powers and sums of parameters; a sum of parameters and coordinates with no function
//    in it, such as m1 L1 + m2 d2, by its lowest-ranked symbol), then powers of coordinates, then
//    gravity (m2 d2 g cos(theta1)), then powers of velocities, of
//    accelerations, of other symbols, then functions (sin, cos, ...) by their argument, and last
//    the sums that involve coordinates or velocities. Within one class by the lowest-ranked symbol
//    in the factor, a single symbol before a sum, and higher degree first;
//  - the terms of a sum: by their factors' keys compared in turn (so L1^2, then L1 L2 cos(theta2),
//    then L2^2); a pure number last; the coefficient breaks a remaining tie.
// Every remaining tie is broken by the factor's own printed text in GiNaC syntax, so the order is
// total.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen::emit {

enum class Style {
  unicode,  // θ₁, θ̇₁, L₁², products by juxtaposition: m₁ L₁²
  ascii,    // theta1, thetad1, L1^2, products with '*'
  latex,    // the symbols' LaTeX names, \cos\theta_{2}, \frac{1}{2}
  ginac,    // GiNaC's own syntax ('^', '*'), read back by GiNaC::parser
};

/// How one symbol prints and where it ranks.
struct SymbolInfo {
  int rank_class = 5;     // 1 parameter, 2 coordinate, 3 velocity, 4 acceleration, 5 other
  int index = 0;          // order within its class: a parameter's role (ParameterRole), then description order
  std::string name;       // the C identifier (ASCII and GiNaC syntax)
  std::string unicode;    // θ̇₁
  std::string latex;      // \dot{\theta}_{1}
  bool gravity = false;   // a parameter of ParameterRole::gravity: a product's factor after the coordinates
};

/// One term of a sum, printed: its sign apart from its magnitude's text.
struct SignedTerm {
  bool negative = false;
  std::string text;
};

class ExpressionPrinter {
 public:
  /// `digits` > 0: decimals rounded to that many significant digits for reading (print
  /// --digits); integers and fractions (1/2, 1/6) stay exact, and Style::ginac never rounds.
  ExpressionPrinter(const model::Model& model, Style style, int digits = 0);

  std::string print(const GiNaC::ex& e) const;
  /// The terms of e in the stable order (one term if e is not a sum).
  std::vector<SignedTerm> terms(const GiNaC::ex& e) const;
  /// The terms of e as expressions, in the order terms() prints them (one term if e is not a sum).
  std::vector<GiNaC::ex> ordered_terms(const GiNaC::ex& e) const;
  /// `coefficient times symbol` as a textbook writes a term of M qdd: the coefficient first,
  /// in parentheses if it is a sum: (m1 L1^2 + ...) qdd1.
  SignedTerm coefficient_times(const GiNaC::ex& coefficient, const GiNaC::ex& symbol) const;
  /// Joins terms with " + " and " - ".
  static std::string join(const std::vector<SignedTerm>& terms);

  /// True if the first term of e in the stable order has a negative coefficient.
  bool leads_negative(const GiNaC::ex& e) const;
  /// The rank class of s (1 parameter ... 5 other) as described above.
  const SymbolInfo& info(const GiNaC::symbol& s) const;
  Style style() const { return style_; }

 private:
  struct FactorKey;
  class StyleWriter;  // the walk's back-end in one style (symbolic/writer.hpp)
  FactorKey factor_key(const GiNaC::ex& factor) const;
  std::vector<FactorKey> term_key(const GiNaC::ex& term) const;
  /// The indices of `terms` in the stable order.
  std::vector<std::size_t> term_order(const std::vector<GiNaC::ex>& terms) const;
  std::vector<GiNaC::ex> sorted_terms(const GiNaC::ex& sum) const;
  /// A term as its numeric coefficient and its other factors, every sum among them normalized.
  struct Product {
    GiNaC::numeric coefficient = 1;
    std::vector<GiNaC::ex> factors;
  };
  Product canonical(const GiNaC::ex& term) const;
  GiNaC::numeric coefficient(const GiNaC::ex& term) const;
  bool is_negative(const GiNaC::ex& term) const;
  std::string print_number(const GiNaC::numeric& n, Style s) const;

  Style style_;
  int digits_ = 0;
  std::map<GiNaC::ex, SymbolInfo, GiNaC::ex_is_less> symbols_;  // lookup only, never iterated for output
  mutable std::map<GiNaC::ex, SymbolInfo, GiNaC::ex_is_less> others_;
};

/// Unicode and ASCII spelling of a name with an index: ("theta", "1", 1) -> θ̇₁.
std::string unicode_name(const std::string& base, const std::string& index, int dots);
/// Splits a trailing index off a name: theta12 -> (theta, 12), L_1 -> (L, 1), g -> (g, "").
std::pair<std::string, std::string> split_name(const std::string& name);

/// What a parameter stands for, by its unit (kg, m, m/s^2) or else by where the model uses it
/// (a body's mass, the gravity vector): print's products order their factors by it, as a textbook
/// writes m2 L1 L2 g cos(theta1): numbers, masses, lengths, other parameters, then gravity.
enum class ParameterRole { mass = 1, length = 2, other = 3, gravity = 4 };
ParameterRole parameter_role(const model::Model& model, const model::Parameter& p);


/// The lines "coordinates: q1, q2" and "parameters: m1 = 1 kg, ..." of a printout.
/// With a parameter's description (the description's own words for it), one parameter to a line.
std::string coordinates_and_parameters(const model::Model& model, const ExpressionPrinter& p);
/// The parameters as a LaTeX itemize list: value, unit and description (p a Style::latex printer).
std::string latex_parameters(const model::Model& model, const ExpressionPrinter& p);

}  // namespace eomgen::emit
