#include "ir/routine.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <set>
#include <unordered_map>

namespace eomgen::ir {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

OpCount& OpCount::operator+=(const OpCount& o) {
  add += o.add, mul += o.mul, div += o.div, trig += o.trig, trig_pairs += o.trig_pairs, sqrt += o.sqrt, other += o.other;
  rows += o.rows;
  return *this;
}

std::string OpCount::text() const {
  std::string out = fmt::format("{} add, {} mul", add, mul);
  if (div) out += fmt::format(", {} div", div);
  if (trig_pairs) out += fmt::format(", {} sin/cos pair{}", trig_pairs, trig_pairs == 1 ? "" : "s");
  if (const int single = trig - 2 * trig_pairs; single > 0) out += fmt::format(", {} sin or cos", single);
  if (sqrt) out += fmt::format(", {} sqrt", sqrt);
  if (other) out += fmt::format(", {} other", other);
  if (rows) out += fmt::format(", {} four-lane multiply-add{}", rows, rows == 1 ? "" : "s");
  return out;
}

namespace {

bool is_unit(const ex& e) { return e.is_equal(1) || e.is_equal(-1); }

/// The integer exponent of a power, or 1 for anything else.
long exponent_of(const ex& f) {
  if (is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) && ex_to<GiNaC::numeric>(f.op(1)).is_integer())
    return ex_to<GiNaC::numeric>(f.op(1)).to_long();
  return 1;
}

}  // namespace

OpCount count_ops(const ex& e) {
  OpCount n;
  if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::symbol>(e) || is_a<GiNaC::constant>(e)) return n;
  if (is_a<GiNaC::add>(e)) {
    n.add += static_cast<int>(e.nops()) - 1;
    for (std::size_t k = 0; k < e.nops(); ++k) n += count_ops(e.op(k));
    return n;
  }
  if (is_a<GiNaC::mul>(e)) {
    int numerator = 0, denominator = 0;
    bool scaled = false;
    for (std::size_t k = 0; k < e.nops(); ++k) {
      const ex& f = e.op(k);
      if (is_a<GiNaC::numeric>(f)) {
        scaled = !is_unit(f);
        continue;
      }
      const long p = exponent_of(f);
      (p < 0 ? denominator : numerator) += 1;
      // The factor's own cost, as a positive power (the division is counted here).
      n += count_ops(p < 0 ? GiNaC::pow(f.op(0), -p) : f);
    }
    n.mul += std::max(numerator - 1, 0) + (scaled ? 1 : 0);
    n.div += denominator > 0 ? 1 : 0;
    n.mul += std::max(denominator - 1, 0);
    return n;
  }
  if (is_a<GiNaC::power>(e)) {
    const long p = exponent_of(e);
    n += count_ops(e.op(0));
    if (is_a<GiNaC::numeric>(e.op(1)) && ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
      n.mul += static_cast<int>(std::labs(p) - 1);
      if (p < 0) n.div += 1;
    } else if (e.op(1).is_equal(GiNaC::numeric(1, 2))) {
      n.sqrt += 1;
    } else {
      n.other += 1;
    }
    return n;
  }
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    (name == "sin" || name == "cos" ? n.trig : n.other) += 1;
    for (std::size_t k = 0; k < e.nops(); ++k) n += count_ops(e.op(k));
    return n;
  }
  n.other += 1;
  return n;
}

Output matrix_output(const std::string& name, const GiNaC::matrix& m, bool symmetric) {
  Output o{name, m.rows(), m.cols(), {}, symmetric};
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned k = 0; k < m.cols(); ++k) o.entries.push_back(m(r, k));
  return o;
}

Output scalar_output(const std::string& name, const ex& e) { return Output{name, 1, 1, {e}, false}; }

namespace {

/// The expressions a routine computes: the entries (all, or a symmetric output's upper
/// triangle), then the rows' coefficients.
template <class F>
void for_each_computed(std::vector<Output>& outputs, Rows& rows, F f) {
  for (Output& o : outputs)
    for (unsigned r = 0; r < o.rows; ++r)
      for (unsigned k = o.symmetric ? r : 0; k < o.cols; ++k) f(o.at(r, k));
  for (auto& row : rows.rows) {
    for (auto& term : row.terms) f(term.first);
    for (auto& lane : row.lanes) f(lane.first);
  }
}

/// Adds to `uses` how often each symbol of e is used: a power counts its exponent's magnitude.
void count_uses(const ex& e, std::unordered_map<ex, int>& uses, int weight = 1) {
  if (is_a<GiNaC::symbol>(e)) {
    uses[e] += weight;
    return;
  }
  if (is_a<GiNaC::power>(e)) {
    const long p = exponent_of(e);
    count_uses(e.op(0), uses, weight * static_cast<int>(std::max(std::labs(p), 1L)));
    return;
  }
  for (std::size_t k = 0; k < e.nops(); ++k) count_uses(e.op(k), uses, weight);
}

}  // namespace

namespace {

/// A product's number (its overall coefficient; 1 if none).
GiNaC::numeric coefficient_of(const ex& product) {
  const ex& last = product.op(product.nops() - 1);
  return is_a<GiNaC::numeric>(last) ? ex_to<GiNaC::numeric>(last) : GiNaC::numeric(1);
}

/// Every expression a routine computes, in its order: the assignments', the entries', the rows'.
template <class F>
void for_each_expression(Routine& r, F f) {
  for (Assignment& a : r.assignments) f(a.value);
  for_each_computed(r.outputs, r.rows, f);
}

/// Calls f on every product of e with a number other than +-1 and a symbol among its factors.
template <class F>
void for_each_scaled_product(const ex& e, F f) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<GiNaC::mul>(*it) && !is_unit(coefficient_of(*it))) f(*it);
}

}  // namespace

void share_scaled_factors(Routine& routine, const std::function<GiNaC::symbol()>& fresh) {
  // (|c|, x) -> the products c x y... that hold them, for a number c and a symbol x with another
  // factor y: each pays a multiplication for c that one temporary c x would pay once.
  using Key = std::pair<std::string, std::string>;  // c's and x's texts: an order the same every run
  std::map<Key, int> uses;
  std::map<Key, std::pair<GiNaC::numeric, ex>> what;
  const auto key = [](const GiNaC::numeric& c, const ex& x) {
    std::ostringstream text;
    text << c;
    return Key{text.str(), ex_to<GiNaC::symbol>(x).get_name()};
  };
  const auto candidates = [&](const ex& product, const std::function<void(const Key&, const GiNaC::numeric&, const ex&)>& f) {
    const GiNaC::numeric c = abs(coefficient_of(product));
    const std::size_t factors = product.nops() - 1;  // without the number
    if (factors < 2) return;
    for (std::size_t k = 0; k < factors; ++k)
      if (is_a<GiNaC::symbol>(product.op(k))) f(key(c, product.op(k)), c, product.op(k));
  };
  for_each_expression(routine, [&](ex& e) {
    for_each_scaled_product(e, [&](const ex& product) {
      candidates(product, [&](const Key& k, const GiNaC::numeric& c, const ex& x) {
        ++uses[k];
        what.emplace(k, std::pair{c, x});
      });
    });
  });
  // Each product takes the pair of most uses (of two or more), the first by text of equals.
  const auto best_of = [&](const ex& product) {
    std::optional<Key> best;
    candidates(product, [&](const Key& k, const GiNaC::numeric&, const ex&) {
      if (uses[k] >= 2 && (!best || uses[k] > uses[*best] || (uses[k] == uses[*best] && k < *best))) best = k;
    });
    return best;
  };
  // The temporaries named in the pairs' order (GiNaC's order of terms differs between runs).
  std::map<Key, GiNaC::symbol> made;
  for_each_expression(routine, [&](ex& e) {
    for_each_scaled_product(e, [&](const ex& product) {
      if (const std::optional<Key> best = best_of(product)) made.emplace(*best, GiNaC::symbol());
    });
  });
  if (made.empty()) return;
  for (auto& entry : made) entry.second = fresh();
  struct Share : GiNaC::map_function {
    const std::function<ex(const ex&)>* rewrite;
    ex operator()(const ex& e) override { return (*rewrite)(e); }
  } share;
  std::function<ex(const ex&)> rewrite = [&](const ex& e) -> ex {
    const ex inner = e.nops() ? e.map(share) : e;
    if (!is_a<GiNaC::mul>(inner) || is_unit(coefficient_of(inner))) return inner;
    const std::optional<Key> best = best_of(inner);
    if (!best) return inner;
    const auto [c, x] = what.at(*best);
    // c' x y... = sign(c') (|c'| / c) t y..., t = c x: the rest of the number stays.
    return inner / (coefficient_of(inner) * x) * (coefficient_of(inner) / c) * made.at(*best);
  };
  share.rewrite = &rewrite;
  for_each_expression(routine, [&](ex& e) { e = rewrite(e); });
  // Each temporary after the assignment of its symbol, or after the sines and cosines.
  std::size_t trig_end = 0;
  while (trig_end < routine.assignments.size() && is_a<GiNaC::function>(routine.assignments[trig_end].value)) ++trig_end;
  std::map<ex, std::size_t, GiNaC::ex_is_less> position;
  for (std::size_t k = 0; k < routine.assignments.size(); ++k) position.emplace(routine.assignments[k].target, k + 1);
  std::vector<std::vector<Assignment>> after(routine.assignments.size() + 1);
  for (const auto& [k, t] : made) {
    const auto& [c, x] = what.at(k);
    const auto p = position.find(x);
    after[p == position.end() ? trig_end : std::max(p->second, trig_end)].push_back({t, c * x});
  }
  std::vector<Assignment> out;
  for (std::size_t k = 0; k <= routine.assignments.size(); ++k) {
    if (k > 0) out.push_back(routine.assignments[k - 1]);
    out.insert(out.end(), after[k].begin(), after[k].end());
  }
  routine.assignments = std::move(out);
}

Routine make_routine(const symbolic::Dag& dag, const std::string& name, std::vector<Output> outputs,
                     const RoutineOptions& options) {
  return make_routine(dag, name, std::move(outputs), Rows{}, options);
}

Routine make_routine(const symbolic::Dag& dag, const std::string& name, std::vector<Output> outputs, Rows rows,
                     const RoutineOptions& options) {
  // Post-order over the nodes, from the computed entries in order, operands in the DAG's
  // deterministic order.
  std::vector<std::size_t> order;
  std::vector<char> state(dag.size(), 0);  // 0 new, 1 open, 2 done
  std::vector<bool> trig_used(2 * static_cast<std::size_t>(dag.joints()), false);
  std::vector<bool> coupled_used(2 * dag.coupled_angles().size(), false);  // the same for coupled joints' angles
  const auto note_leaf = [&](const ex& s) {
    if (const auto t = dag.trig_leaf(s)) trig_used[2 * static_cast<std::size_t>(t->first) + (t->second ? 0 : 1)] = true;
    if (const auto t = dag.coupled_leaf(s)) coupled_used[2 * static_cast<std::size_t>(t->first) + (t->second ? 0 : 1)] = true;
  };
  const auto visit = [&](const ex& root) {
    std::vector<std::pair<std::size_t, bool>> stack;  // (node, operands pushed)
    for (const ex& s : dag.symbols_of(root)) {
      note_leaf(s);
      if (!dag.is_node(s)) continue;
      stack.push_back({dag.index(s), false});
      while (!stack.empty()) {
        auto [i, expanded] = stack.back();
        if (state[i] == 2) {
          stack.pop_back();
          continue;
        }
        if (expanded) {
          state[i] = 2;
          order.push_back(i);
          stack.pop_back();
          continue;
        }
        stack.back().second = true;
        state[i] = 1;
        const std::vector<ex>& operands = dag.operands(i);
        for (auto it = operands.rbegin(); it != operands.rend(); ++it) {
          note_leaf(*it);
          if (dag.is_node(*it) && state[dag.index(*it)] == 0) stack.push_back({dag.index(*it), false});
        }
      }
    }
  };
  for_each_computed(outputs, rows, [&](ex& e) { visit(e); });

  std::unordered_map<ex, int> uses;  // looked up only, as the maps below
  for (const std::size_t i : order) count_uses(dag.definition(i), uses);
  std::unordered_map<ex, bool> is_whole_entry;  // a node that is an output entry by itself
  for_each_computed(outputs, rows, [&](ex& e) {
    count_uses(e, uses);
    if (dag.is_node(e)) is_whole_entry[e] = true;
  });

  Routine routine;
  routine.name = name;
  for (int k = 0; k < dag.joints(); ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (trig_used[2 * uk]) routine.assignments.push_back({dag.sin_leaf(k), GiNaC::sin(dag.q(k))});
    if (trig_used[2 * uk + 1]) routine.assignments.push_back({dag.cos_leaf(k), GiNaC::cos(dag.q(k))});
  }
  for (std::size_t a = 0; a < dag.coupled_angles().size(); ++a) {
    const symbolic::Dag::CoupledAngle& angle = dag.coupled_angles()[a];
    if (coupled_used[2 * a]) routine.assignments.push_back({angle.s, GiNaC::sin(angle.angle())});
    if (coupled_used[2 * a + 1]) routine.assignments.push_back({angle.c, GiNaC::cos(angle.angle())});
  }
  std::unordered_map<ex, ex> renamed;
  // e with its nodes renamed: a substitution of only the symbols e holds (one of the whole map per
  // node made the routine quadratic in the DAG's size).
  const auto rename_over = [&](const ex& e, const std::vector<ex>& symbols) {
    GiNaC::exmap local;
    for (const ex& s : symbols)
      if (const auto it = renamed.find(s); it != renamed.end()) local.insert(*it);
    return local.empty() ? e : e.subs(local, GiNaC::subs_options::no_pattern);
  };
  int next = 0;
  const auto assign = [&](const ex& value) {
    const std::string& letter = dag.node_letter();
    const GiNaC::symbol t(letter + std::to_string(next), letter + "_{" + std::to_string(next) + "}");
    ++next;
    routine.assignments.push_back({t, value});
    return t;
  };
  // The sums inlined so far. Inlined into a product, GiNaC multiplies a sum out, 0.43 (a - b)
  // as 0.43 a - 0.43 b; where that costs more than the sum apart, the sum is a temporary after all.
  std::unordered_map<ex, ex> inlined_sums;
  const auto renamed_value = [&](const ex& e, const std::vector<ex>& symbols) {
    ex value = rename_over(e, symbols);
    std::vector<ex> sums;
    int apart = 0;
    for (const ex& s : symbols)
      if (const auto it = inlined_sums.find(s); it != inlined_sums.end()) {
        sums.push_back(s);
        apart += count_ops(it->second).total();
      }
    if (!options.fewest_operations || sums.empty() || count_ops(value).total() <= apart + count_ops(e).total()) return value;
    for (const ex& s : sums) {
      renamed[s] = assign(inlined_sums.at(s));
      inlined_sums.erase(s);
    }
    return rename_over(e, symbols);
  };
  for (const std::size_t i : order) {
    const ex node = dag.symbol(i);
    const ex value = renamed_value(dag.definition(i), dag.operands(i));
    const int n_uses = uses[node];
    if (n_uses == 1 && (count_ops(value).total() <= options.inline_max_ops || is_whole_entry.count(node))) {
      renamed[node] = value;
      if (is_a<GiNaC::add>(value)) inlined_sums.emplace(node, value);
      continue;
    }
    renamed[node] = assign(value);
  }
  for_each_computed(outputs, rows, [&](ex& e) { e = renamed_value(e, dag.symbols_of(e)); });
  // Inlining can cancel a symbol (t1 = a + b, t2 = t1 - a is b): drop what is no longer used,
  // from the last assignment back.
  std::unordered_map<ex, int> live;
  for_each_computed(outputs, rows, [&](ex& e) { count_uses(e, live); });
  std::vector<Assignment> kept;
  for (auto it = routine.assignments.rbegin(); it != routine.assignments.rend(); ++it) {
    if (!live.count(it->target)) continue;
    count_uses(it->value, live);
    kept.push_back(*it);
  }
  routine.assignments.assign(kept.rbegin(), kept.rend());
  routine.outputs = std::move(outputs);
  routine.rows = std::move(rows);
  if (options.fewest_operations) share_scaled_factors(routine, [&] {
    const std::string& letter = dag.node_letter();
    const GiNaC::symbol t(letter + std::to_string(next), letter + "_{" + std::to_string(next) + "}");
    ++next;
    return t;
  });
  return routine;
}

OpCount Routine::ops() const {
  OpCount n;
  for (const Assignment& a : assignments) n += count_ops(a.value);
  // A joint's sin and cos, both assigned, are one pair: the header computes them in one call.
  std::set<ex, GiNaC::ex_is_less> sines, cosines;
  for (const Assignment& a : assignments) {
    if (!is_a<GiNaC::function>(a.value)) continue;
    const std::string function = ex_to<GiNaC::function>(a.value).get_name();
    if (function == "sin") sines.insert(a.value.op(0));
    if (function == "cos") cosines.insert(a.value.op(0));
  }
  for (const ex& x : sines)
    if (cosines.count(x)) ++n.trig_pairs;
  for (const Output& o : outputs)
    for (unsigned r = 0; r < o.rows; ++r)
      for (unsigned k = o.symmetric ? r : 0; k < o.cols; ++k) n += count_ops(o.at(r, k));
  // A term is one operation per four lanes of the row it reads; a coefficient added to a lane
  // is an addition.
  for (const auto& row : rows.rows) {
    for (const auto& [c, source] : row.terms) {
      n += count_ops(c);
      n.rows += static_cast<int>((rows.rows[static_cast<std::size_t>(source)].width + 3) / 4);
    }
    for (const auto& [c, lane] : row.lanes) {
      n += count_ops(c);
      n.add += 1;
    }
  }
  for (const Rows::Entry& e : rows.entries)
    if (!outputs.at(e.output).at(e.r, e.k).is_zero()) n.add += 1;
  return n;
}

OpCount Routine::prepared_ops() const {
  OpCount n;
  for (const Assignment& a : prepared) n += count_ops(a.value);
  return n;
}

std::vector<ex> inline_routine(const Routine& routine) {
  GiNaC::exmap values;
  for (const Assignment& a : routine.prepared) values[a.target] = a.value.subs(values);
  for (const Assignment& a : routine.assignments) values[a.target] = a.value.subs(values);
  std::vector<ex> out;
  for (const Output& o : routine.outputs)
    for (const ex& e : o.entries) out.push_back(e.subs(values));
  return out;
}

}  // namespace eomgen::ir
