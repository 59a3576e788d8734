#include "symbolic/trig.hpp"

#include <functional>
#include <map>

#include <algorithm>
#include <cmath>

namespace eomgen::symbolic {

using GiNaC::ex;

namespace {

struct Trig {
  bool is_sin;
  ex arg;
};

/// Canonical sign of an angle: sin(-a) = -sin(a), cos(-a) = cos(a).
ex canonical(bool is_sin, const ex& arg, const std::vector<GiNaC::symbol>& angles, ex& sign) {
  const ex a = arg.expand();
  sign = 1;
  for (const auto& s : angles) {
    const ex c = a.coeff(s, 1);
    if (c.is_zero()) continue;
    if (GiNaC::is_a<GiNaC::numeric>(c) && GiNaC::ex_to<GiNaC::numeric>(c).is_negative()) {
      if (is_sin) sign = -1;
      return -a;
    }
    return a;
  }
  return a;
}

ex make(bool is_sin, const ex& arg, const std::vector<GiNaC::symbol>& angles) {
  ex sign;
  const ex a = canonical(is_sin, arg, angles, sign);
  return sign * (is_sin ? GiNaC::sin(a) : GiNaC::cos(a));
}

/// Appends coeff * prod(factors) to out as single sines and cosines: products of two factors
/// become sums, recursively. (Terms are collected in a vector and summed once: adding them one by
/// one to a GiNaC sum costs quadratic time in the number of terms.)
void reduce(const ex& coeff, std::vector<Trig> factors, const std::vector<GiNaC::symbol>& angles, GiNaC::exvector& out) {
  if (factors.empty()) {
    out.push_back(coeff);
    return;
  }
  if (factors.size() == 1) {
    out.push_back(coeff * make(factors[0].is_sin, factors[0].arg, angles));
    return;
  }
  const Trig a = factors.back();
  factors.pop_back();
  const Trig b = factors.back();
  factors.pop_back();
  const ex sum = (a.arg + b.arg).expand(), diff = (a.arg - b.arg).expand();
  // cos a cos b = (cos(a-b) + cos(a+b))/2;  sin a sin b = (cos(a-b) - cos(a+b))/2;
  // sin a cos b = (sin(a+b) + sin(a-b))/2.
  std::vector<std::pair<ex, Trig>> terms;
  if (!a.is_sin && !b.is_sin) terms = {{ex(1) / 2, {false, diff}}, {ex(1) / 2, {false, sum}}};
  if (a.is_sin && b.is_sin) terms = {{ex(1) / 2, {false, diff}}, {-ex(1) / 2, {false, sum}}};
  if (a.is_sin && !b.is_sin) terms = {{ex(1) / 2, {true, sum}}, {ex(1) / 2, {true, diff}}};
  if (!a.is_sin && b.is_sin) terms = {{ex(1) / 2, {true, sum}}, {-ex(1) / 2, {true, diff}}};
  for (const auto& [c, t] : terms) {
    // A zero angle: cos(0) = 1 leaves the other factors; sin(0) = 0 drops the term.
    if (t.arg.is_zero()) {
      if (!t.is_sin) reduce(coeff * c, factors, angles, out);
      continue;
    }
    std::vector<Trig> next = factors;
    next.push_back(t);
    reduce(coeff * c, next, angles, out);
  }
}

void linearize_term(const ex& term, const std::vector<GiNaC::symbol>& angles, GiNaC::exvector& out) {
  ex coeff = 1;
  std::vector<Trig> factors;
  const auto take = [&](const ex& f) {
    ex base = f;
    long power = 1;
    if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
        GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer()) {
      base = f.op(0);
      power = GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long();
    }
    const bool s = GiNaC::is_the_function<GiNaC::sin_SERIAL>(base), c = GiNaC::is_the_function<GiNaC::cos_SERIAL>(base);
    if (!s && !c) {
      coeff *= f;
      return;
    }
    for (long k = 0; k < power; ++k) factors.push_back({s, base.op(0)});
  };
  if (GiNaC::is_a<GiNaC::mul>(term))
    for (const auto& f : term) take(f);
  else
    take(term);
  reduce(coeff, factors, angles, out);
}

}  // namespace

ex linearize_trig(const ex& e, const std::vector<GiNaC::symbol>& angles) {
  const ex x = e.expand();
  GiNaC::exvector out;
  if (GiNaC::is_a<GiNaC::add>(x))
    for (const auto& term : x) linearize_term(term, angles, out);
  else
    linearize_term(x, angles, out);
  return ex(GiNaC::add(out)).expand();
}

namespace {
/// The numeric factor of a term (1 when there is none).
GiNaC::numeric coefficient(const ex& term) {
  if (GiNaC::is_a<GiNaC::numeric>(term)) return GiNaC::ex_to<GiNaC::numeric>(term);
  if (GiNaC::is_a<GiNaC::mul>(term))
    for (const auto& f : term)
      if (GiNaC::is_a<GiNaC::numeric>(f)) return GiNaC::ex_to<GiNaC::numeric>(f);
  return 1;
}
}  // namespace

ex drop_float_noise(const ex& e, double relative) {
  if (!GiNaC::is_a<GiNaC::add>(e)) return e;
  double largest = 0;
  for (const auto& term : e) {
    const GiNaC::numeric c = coefficient(term);
    if (!c.is_rational()) largest = std::max(largest, std::abs(c.to_double()));
  }
  if (largest == 0) return e;
  GiNaC::exvector kept;
  for (const auto& term : e) {
    const GiNaC::numeric c = coefficient(term);
    if (c.is_rational() || std::abs(c.to_double()) >= relative * largest) kept.push_back(term);
  }
  return GiNaC::add(kept);
}

namespace {
bool is_sin_or_cos(const ex& f) {
  return GiNaC::is_the_function<GiNaC::sin_SERIAL>(f) || GiNaC::is_the_function<GiNaC::cos_SERIAL>(f);
}

/// A term without its numeric factor and its sines and cosines (`trig`, and their powers): what
/// it multiplies (qdd1, qd1 qd2, m2 L1, 1).
ex monomial(const ex& term, const std::function<bool(const ex&)>& trig) {
  const auto ignored = [&](const ex& f) { return trig(GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f); };
  if (GiNaC::is_a<GiNaC::numeric>(term) || ignored(term)) return 1;
  if (!GiNaC::is_a<GiNaC::mul>(term)) return term;
  ex out = 1;
  for (const auto& f : term)
    if (!GiNaC::is_a<GiNaC::numeric>(f) && !ignored(f)) out *= f;
  return out;
}
}  // namespace

ex drop_float_noise_per_monomial(const ex& e, double relative) { return drop_float_noise_per_monomial(e, is_sin_or_cos, relative); }

ex drop_float_noise_per_monomial(const ex& e, const std::function<bool(const ex&)>& trig, double relative) {
  if (!GiNaC::is_a<GiNaC::add>(e)) return e;
  std::map<ex, double, GiNaC::ex_is_less> largest;
  bool floats = false;
  for (const auto& term : e) {
    const GiNaC::numeric c = coefficient(term);
    if (c.is_rational()) continue;
    floats = true;
    double& l = largest[monomial(term, trig)];
    l = std::max(l, std::abs(c.to_double()));
  }
  if (!floats) return e;
  GiNaC::exvector kept;
  for (const auto& term : e) {
    const GiNaC::numeric c = coefficient(term);
    if (c.is_rational() || std::abs(c.to_double()) >= relative * largest[monomial(term, trig)]) kept.push_back(term);
  }
  return GiNaC::add(kept);
}

bool is_float_noise(const ex& difference, const ex& reference, double relative) {
  const auto terms = [](const ex& e) {
    GiNaC::exvector out;
    if (GiNaC::is_a<GiNaC::add>(e))
      for (const auto& t : e) out.push_back(t);
    else if (!e.is_zero())
      out.push_back(e);
    return out;
  };
  std::map<ex, double, GiNaC::ex_is_less> largest;
  for (const ex& t : terms(reference)) {
    const GiNaC::numeric c = coefficient(t);
    if (!c.is_real()) continue;
    double& l = largest[monomial(t, is_sin_or_cos)];
    l = std::max(l, std::abs(c.to_double()));
  }
  for (const ex& t : terms(difference)) {
    const GiNaC::numeric c = coefficient(t);
    if (c.is_rational() || !c.is_real()) return false;  // exact arithmetic leaves no rounding
    const auto it = largest.find(monomial(t, is_sin_or_cos));
    if (it == largest.end() || !(std::abs(c.to_double()) <= relative * it->second)) return false;
  }
  return true;
}

}  // namespace eomgen::symbolic
