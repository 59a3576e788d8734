// The grouping pass: rewrites an expanded closed-form expression into the grouped form a textbook
// prints, without changing its value.
//
// Candidates, each built from the expanded polynomial (the sin/cos atoms treated as variables):
//  1. by mass: collected by the monomials in the link-mass parameters (m1, m2, ...), each
//     coefficient left expanded:  m1 L1^2 + m2 (L1^2 + 2 L1 L2 cos(theta2) + L2^2);
//  2. by trigonometric atom: collected by the monomials in sin/cos, each coefficient factored
//     (GiNaC::factor) and split into its factors over parameters only, kept factored, and the rest
//     (coordinates, velocities), multiplied back out, as the notes write quadratic forms in the
//     velocities:  -m2 L1 L2 sin(theta2) (2 thetad1 thetad2 + thetad2^2),
//     (m1 + m2) L1 g cos(theta1) + m2 L2 g cos(theta1 + theta2);
//  3. the expanded form itself;
//  4. the expanded form over a common denominator (GiNaC::normal), for rational functions;
//  5. where e holds double angles of constants (cos(2 phi), phi a fixed angle of the
//     description): them written as 2 cos(phi)^2 - 1 and 2 sin(phi) cos(phi), collected by mass,
//     each coefficient factored: m2 (l1 + l2 cos(phi))^2, as the notes write Example 1.
// The rule: the candidate with the fewest operations (operation_count) wins; a tie goes to the
// earlier candidate in the order above. Sums are signed so that their first term in the printing
// order is positive. The result is checked: (grouped - input).expand() must be zero, or
// group_for_reading throws std::logic_error.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "emit/expression_printer.hpp"

namespace eomgen::emit {

/// Additions, multiplications, powers and function calls in e as written (a sum of k terms is
/// k - 1 additions, a coefficient of -1 is free).
int operation_count(const GiNaC::ex& e);

/// The symbols of the link masses in parameter order: the parameters that occur in some link's mass.
std::vector<GiNaC::symbol> mass_symbols(const model::Model& model);

/// The double angles of constants in e (cos(2 phi), sin(2 phi), phi over parameters only, as a
/// description's fixed angle between two parts) as a textbook writes them: 2 cos(phi)^2 - 1 and
/// 2 sin(phi) cos(phi). Empty if e has none. A check that a grouped expression equals another
/// substitutes them on both sides.
GiNaC::exmap constant_double_angles(const GiNaC::ex& e, const ExpressionPrinter& order);

/// e grouped for reading (see above). `order` gives the stable order used to choose signs and
/// which symbols are parameters.
GiNaC::ex group_for_reading(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& masses, const ExpressionPrinter& order);

/// The terms of an expanded sum (one term for anything else, none for zero).
std::vector<GiNaC::ex> terms_of(const GiNaC::ex& expanded);

}  // namespace eomgen::emit
