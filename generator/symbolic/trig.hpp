// Trigonometric normal form for the closed-form equations: every product of sines and cosines is
// rewritten as a sum of single sines and cosines of sums of angles (product-to-sum), and every
// angle is put in a canonical sign. The result is unique for a trigonometric polynomial, so
// cos(t1) cos(t2) - sin(t1) sin(t2) becomes cos(t1 + t2) and sin(t)^2 + cos(t)^2 becomes 1.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <vector>

namespace eomgen::symbolic {

/// `angles` fixes the sign convention: an argument is flipped so that its coefficient on the
/// first angle (in this order) that occurs in it is positive.
GiNaC::ex linearize_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles);

/// Drops the terms of a sum whose numeric coefficient is a floating-point number below `relative`
/// times the largest floating-point coefficient of the sum: round-off left by terms that cancel
/// exactly in real arithmetic (1e-22 cos(2 q1) in a PUMA's M11). Exact coefficients stay.
GiNaC::ex drop_float_noise(const GiNaC::ex& e, double relative = 1e-14);

/// drop_float_noise() within each group of terms that multiply the same monomial (their factors
/// but the number and the sines and cosines: qdd1, qd1 qd2, m2, 1), each against the largest
/// floating-point coefficient of its group: the noise of a sum is that of the terms it cancelled,
/// which multiply what it multiplies. Across groups the sizes say nothing (M's qdd terms of a
/// link with an inertia of 1e30 beside its gravity term of 5 in tau; a mass of 1e-30 beside an
/// inertia of 0.1), and nothing is dropped.
GiNaC::ex drop_float_noise_per_monomial(const GiNaC::ex& e, double relative = 1e-14);
/// The same with `trig` saying which factors are sines and cosines (the DAG's leaves s1, c1).
GiNaC::ex drop_float_noise_per_monomial(const GiNaC::ex& e, const std::function<bool(const GiNaC::ex&)>& trig,
                                        double relative = 1e-14);

/// True if every term of `difference` (expanded) is rounding: a floating-point coefficient at
/// most `relative` times the largest coefficient of the terms of `reference` (expanded) that
/// multiply the same monomial. Two derivations of one quantity in floating point agree so.
bool is_float_noise(const GiNaC::ex& difference, const GiNaC::ex& reference, double relative = 1e-12);

}  // namespace eomgen::symbolic
