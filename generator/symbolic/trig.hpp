// Trigonometric normal form for the closed-form equations: every product of sines and cosines is
// rewritten as a sum of single sines and cosines of sums of angles (product-to-sum), and every
// angle is put in a canonical sign. The result is unique for a trigonometric polynomial, so
// cos(t1) cos(t2) - sin(t1) sin(t2) becomes cos(t1 + t2) and sin(t)^2 + cos(t)^2 becomes 1.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace eomgen::symbolic {

/// `angles` fixes the sign convention: an argument is flipped so that its coefficient on the
/// first angle (in this order) that occurs in it is positive.
GiNaC::ex linearize_trig(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& angles);

/// Drops the terms of a sum whose numeric coefficient is a floating-point number below `relative`
/// times the largest floating-point coefficient of the sum: round-off left by terms that cancel
/// exactly in real arithmetic (1e-22 cos(2 q1) in a PUMA's M11). Exact coefficients stay.
GiNaC::ex drop_float_noise(const GiNaC::ex& e, double relative = 1e-14);

}  // namespace eomgen::symbolic
