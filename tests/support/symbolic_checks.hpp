// Symbolic comparisons for the generator's tests.
#pragma once

#include <ginac/ginac.h>

#include <cmath>

namespace eomgen::testing {

/// True if d (a difference of two forms of one expression) is zero: exactly over the rationals,
/// or, for decimal models, up to round-off: every term left has a floating-point coefficient
/// below `tolerance`.
inline bool zero_up_to_round_off(const GiNaC::ex& difference, double tolerance = 1e-14) {
  const GiNaC::ex d = difference.normal().expand();
  if (d.is_zero()) return true;
  const GiNaC::exvector terms = GiNaC::is_a<GiNaC::add>(d) ? GiNaC::exvector(d.begin(), d.end()) : GiNaC::exvector{d};
  for (const GiNaC::ex& t : terms) {
    const GiNaC::ex c = GiNaC::is_a<GiNaC::mul>(t) ? t.op(t.nops() - 1) : t;
    if (!GiNaC::is_a<GiNaC::numeric>(c) || GiNaC::ex_to<GiNaC::numeric>(c).is_rational() ||
        std::abs(GiNaC::ex_to<GiNaC::numeric>(c).to_double()) > tolerance)
      return false;
  }
  return true;
}

}  // namespace eomgen::testing
