#include "emit/grouping.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace eomgen::emit {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

std::vector<ex> terms_of(const ex& expanded) {
  std::vector<ex> out;
  if (is_a<GiNaC::add>(expanded))
    for (size_t i = 0; i < expanded.nops(); ++i) out.push_back(expanded.op(i));
  else if (!expanded.is_zero())
    out.push_back(expanded);
  return out;
}

namespace {

using Groups = std::vector<std::pair<ex, ex>>;  // (key monomial, coefficient), in first-seen order

void add_to(Groups& groups, const ex& key, const ex& coefficient) {
  for (auto& [k, c] : groups)
    if (k.is_equal(key)) {
      c += coefficient;
      return;
    }
  groups.emplace_back(key, coefficient);
}

std::vector<ex> factors_of(const ex& term) {
  std::vector<ex> out;
  if (is_a<GiNaC::mul>(term))
    for (size_t i = 0; i < term.nops(); ++i) out.push_back(term.op(i));
  else
    out.push_back(term);
  return out;
}

/// Splits a term into (the product of its factors that satisfy `in_key`, the rest).
template <class Pred>
std::pair<ex, ex> split(const ex& term, Pred in_key) {
  ex key = 1, rest = 1;
  for (const ex& f : factors_of(term)) {
    const ex base = is_a<GiNaC::power>(f) ? f.op(0) : f;
    if (in_key(base))
      key *= f;
    else
      rest *= f;
  }
  return {key, rest};
}

bool over_parameters_only(const ex& e, const ExpressionPrinter& order) {
  if (is_a<GiNaC::symbol>(e)) return order.info(ex_to<GiNaC::symbol>(e)).rank_class == 1;
  if (is_a<GiNaC::function>(e)) return false;
  for (size_t i = 0; i < e.nops(); ++i)
    if (!over_parameters_only(e.op(i), order)) return false;
  return true;
}

/// p factored into its factors over parameters only and the expanded rest, signs chosen so that
/// every sum leads with a positive term: -m2 L1 L2 (2 thetad1 thetad2 + thetad2^2).
ex factor_content(const ex& p, const ExpressionPrinter& order) {
  if (is_a<GiNaC::numeric>(p) || !p.info(GiNaC::info_flags::rational_polynomial)) return p;
  const ex f = GiNaC::factor(p);
  ex sign = 1, kept = 1, rest = 1;
  for (ex factor : factors_of(f)) {
    if (!over_parameters_only(factor, order)) {
      rest *= factor;
      continue;
    }
    if (is_a<GiNaC::add>(factor) && order.leads_negative(factor)) {
      factor = -factor;
      sign = -sign;
    }
    kept *= factor;
  }
  rest = rest.expand();
  if (is_a<GiNaC::add>(rest) && order.leads_negative(rest)) {
    rest = -rest;
    sign = -sign;
  }
  return sign * kept * rest;
}

/// A predicate for split: whether a base is one of the masses.
auto is_mass_of(const std::vector<GiNaC::symbol>& masses) {
  return [&masses](const ex& b) {
    for (const auto& m : masses)
      if (b.is_equal(m)) return true;
    return false;
  };
}

ex sum_groups(const Groups& groups) {
  ex out = 0;
  for (const auto& [key, coefficient] : groups) out += key * coefficient;
  return out;
}

}  // namespace

GiNaC::exmap constant_double_angles(const ex& e, const ExpressionPrinter& order) {
  GiNaC::exmap rules;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    const ex& x = *it;
    if (!is_a<GiNaC::function>(x)) continue;
    const std::string name = ex_to<GiNaC::function>(x).get_name();
    if (name != "sin" && name != "cos") continue;
    const ex angle = x.op(0);
    if (!over_parameters_only(angle, order) || angle.is_zero()) continue;
    const ex content = angle.expand().integer_content();
    if (!is_a<GiNaC::numeric>(content) || !GiNaC::irem(ex_to<GiNaC::numeric>(content), 2).is_zero()) continue;
    const ex half = (angle / 2).expand();
    rules[x] = name == "cos" ? 2 * GiNaC::pow(GiNaC::cos(half), 2) - 1 : 2 * GiNaC::sin(half) * GiNaC::cos(half);
  }
  return rules;
}

namespace {

/// e with the constant angles' double angles written out, grouped by mass, each mass's coefficient
/// factored (the sin and cos of the constants as variables): m2 (l1 + l2 cos(phi))^2 for
/// m2 l1^2 + 2 m2 l1 l2 cos(phi) + 1/2 m2 l2^2 + 1/2 m2 l2^2 cos(2 phi).
ex with_constant_angles(const ex& rewritten, const std::vector<GiNaC::symbol>& masses, const ExpressionPrinter& order) {
  // The sin and cos of constants as symbols, so that GiNaC::factor sees a polynomial.
  GiNaC::exmap to_symbols, back;
  for (auto it = rewritten.preorder_begin(); it != rewritten.preorder_end(); ++it)
    if (is_a<GiNaC::function>(*it) && over_parameters_only(it->op(0), order) && !to_symbols.count(*it)) {
      const GiNaC::symbol atom;
      to_symbols[*it] = atom;
      back[atom] = *it;
    }
  Groups by_mass;
  for (const ex& t : terms_of(rewritten.subs(to_symbols).expand())) {
    const auto [key, rest] = split(t, is_mass_of(masses));
    add_to(by_mass, key, rest);
  }
  ex out = 0;
  for (const auto& [key, coefficient] : by_mass) {
    const ex c = coefficient.info(GiNaC::info_flags::rational_polynomial) ? GiNaC::factor(coefficient) : coefficient;
    out += key * c.subs(back);
  }
  return out;
}

}  // namespace

int operation_count(const ex& e) {
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e)) return 0;
  int n = 0;
  if (is_a<GiNaC::add>(e)) {
    n = static_cast<int>(e.nops()) - 1;
  } else if (is_a<GiNaC::mul>(e)) {
    int factors = 0;
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex& f = e.op(i);
      if (!(is_a<GiNaC::numeric>(f) && (f.is_equal(-1) || f.is_equal(1)))) ++factors;
    }
    n = factors - 1;
  } else if (is_a<GiNaC::power>(e)) {
    return 1 + operation_count(e.op(0)) + (is_a<GiNaC::numeric>(e.op(1)) ? 0 : operation_count(e.op(1)));
  } else if (is_a<GiNaC::function>(e)) {
    n = 1;
  }
  for (size_t i = 0; i < e.nops(); ++i) n += operation_count(e.op(i));
  return n;
}

std::vector<GiNaC::symbol> mass_symbols(const model::Model& model) {
  std::vector<GiNaC::symbol> out;
  for (const auto& p : model.parameters)
    for (const auto& j : model.joints)
      if (const auto bodies = j.bodies();
          std::any_of(bodies.begin(), bodies.end(), [&](const model::Body& b) { return b.mass.has(p.symbol); })) {
        out.push_back(p.symbol);
        break;
      }
  return out;
}

ex group_for_reading(const ex& e, const std::vector<GiNaC::symbol>& masses, const ExpressionPrinter& order) {
  const ex expanded = e.expand();
  const std::vector<ex> terms = terms_of(expanded);

  Groups by_mass, by_trig;
  for (const ex& t : terms) {
    const auto [mass_key, mass_rest] = split(t, is_mass_of(masses));
    add_to(by_mass, mass_key, mass_rest);
    const auto [trig_key, trig_rest] = split(t, [](const ex& b) { return is_a<GiNaC::function>(b); });
    add_to(by_trig, trig_key, trig_rest);
  }
  for (auto& [key, coefficient] : by_trig) coefficient = factor_content(coefficient, order);

  // A rational function (a composite body's centre of mass divides by the total mass) reads best
  // over a common denominator.
  std::vector<ex> candidates = {sum_groups(by_mass), sum_groups(by_trig), expanded, expanded.normal()};
  // 5. the double angles of constants written out, from the common-denominator form where the
  // division by the total mass cancels (Example 1's composite link); it wins where it is shorter.
  const GiNaC::exmap double_angles = constant_double_angles(expanded, order);
  if (!double_angles.empty()) {
    const ex common = is_a<GiNaC::numeric>(candidates[3].denom()) ? candidates[3] : expanded;
    candidates.push_back(with_constant_angles(common.subs(double_angles), masses, order));
  }
  std::size_t best = 0;
  int best_ops = operation_count(candidates[0]);
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    const int ops = operation_count(candidates[k]);
    if (ops < best_ops) best = k, best_ops = ops;
  }
  // Zero after expanding (and, for rational functions, over a common denominator), the double
  // angles written out on both sides.
  ex difference = (candidates[best] - e).subs(double_angles).expand();
  if (!difference.is_zero()) difference = difference.normal();
  if (!difference.is_zero())
    throw std::logic_error("grouping changed the value of an expression (a bug in eomgen::emit)");
  return candidates[best];
}

}  // namespace eomgen::emit
