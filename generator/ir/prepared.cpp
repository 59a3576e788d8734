#include "ir/prepared.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_set>

namespace eomgen::ir {

using GiNaC::ex;
using GiNaC::is_a;

std::size_t ParameterValues::index_of(const ex& value) const { return index.at(value); }

GiNaC::symbol ParameterValues::value_of(const ex& e) {
  if (is_value(e)) return GiNaC::ex_to<GiNaC::symbol>(e);
  if (const auto at = by_expression.find(e); at != by_expression.end()) return GiNaC::ex_to<GiNaC::symbol>(values[at->second].target);
  const std::string name = "pv" + std::to_string(values.size());
  const GiNaC::symbol v(name, "\\pi_{" + std::to_string(values.size()) + "}");
  by_expression.emplace(e, values.size());
  index.emplace(v, values.size());
  values.push_back({v, e});
  return v;
}

OpCount ParameterValues::ops() const {
  OpCount n;
  for (const Assignment& a : values) n += count_ops(a.value);
  return n;
}

namespace {

/// e with the symbols of `map` (any map from a symbol to an expression) that it holds replaced: a
/// substitution of only those (one of the whole map per expression is quadratic).
template <class Map>
ex substituted(const ex& e, const Map& map) {
  if (map.empty()) return e;
  GiNaC::exmap local;
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<GiNaC::symbol>(*it))
      if (const auto at = map.find(*it); at != map.end()) local.emplace(*it, at->second);
  return local.empty() ? e : e.subs(local, GiNaC::subs_options::no_pattern);
}

/// One routine's pass: its expressions rebuilt over values where they read the Params alone.
class SetApart {
 public:
  SetApart(const std::unordered_set<ex>& parameters, ParameterValues& values)
      : parameters_(parameters), values_(values) {}

  /// e with the targets set apart replaced and its parts over the Params alone made values.
  ex apply(const ex& e) {
    const Reads reads = what_reads(e);
    if (reads == Reads::nothing) return e;
    if (reads == Reads::parameters) return values_.value_of(replaced(e));
    if (is_a<GiNaC::add>(e)) return gathered(e);
    if (is_a<GiNaC::mul>(e)) {
      const auto [coefficient, rest] = split(e);
      return coefficient_value(coefficient) * rest;
    }
    // A function, a power: its operands on their own.
    struct Map : GiNaC::map_function {
      SetApart* self;
      explicit Map(SetApart* s) : self(s) {}
      ex operator()(const ex& x) override { return self->apply(x); }
    } map(this);
    return e.map(map);
  }

  /// Records that the target's value reads the Params alone: it is that value from now on.
  void set_apart(const ex& target, const ex& value) { replaced_.emplace(target, value); }
  bool reads_parameters_only(const ex& e) { return what_reads(e) == Reads::parameters; }

 private:
  enum class Reads { nothing, parameters, state };

  Reads what_reads(const ex& e) const {
    Reads out = Reads::nothing;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (!is_a<GiNaC::symbol>(*it)) continue;
      if (parameters_.count(*it) || values_.is_value(*it) || replaced_.count(*it)) out = Reads::parameters;
      else return Reads::state;
    }
    return out;
  }

  /// e (over the Params alone) with the targets set apart replaced by their values.
  ex replaced(const ex& e) const { return substituted(e, replaced_); }

  /// A product as (its factors over the Params alone and numbers, the others each applied).
  std::pair<ex, ex> split(const ex& product) {
    ex coefficient = 1, rest = 1;
    for (std::size_t k = 0; k < product.nops(); ++k) {
      const ex& f = product.op(k);
      const Reads reads = what_reads(f);
      if (reads == Reads::state) rest *= apply(f);
      else coefficient *= replaced(f);
    }
    return {coefficient, rest};
  }

  /// A coefficient over the Params (and numbers) as the routine reads it: a number as it is; a
  /// negated one as the negation of a value (-M3 x reads M3's value); else one value.
  ex coefficient_value(const ex& c) {
    if (what_reads(c) == Reads::nothing) return c;
    if (is_a<GiNaC::mul>(c)) {
      const ex& last = c.op(c.nops() - 1);
      if (is_a<GiNaC::numeric>(last) && GiNaC::ex_to<GiNaC::numeric>(last).is_negative())
        return -ex(values_.value_of(-c));
    }
    return values_.value_of(c);
  }

  /// A sum with its terms gathered by what they read of the state: sum_k c_k x is (sum_k c_k) x,
  /// the c_k over the Params alone.
  ex gathered(const ex& sum) {
    std::map<ex, ex, GiNaC::ex_is_less> by_rest;  // the state's part -> the sum of its coefficients
    std::vector<ex> order;
    for (std::size_t k = 0; k < sum.nops(); ++k) {
      const ex& term = sum.op(k);
      std::pair<ex, ex> parts;
      if (is_a<GiNaC::mul>(term)) parts = split(term);
      else if (what_reads(term) == Reads::state) parts = {1, apply(term)};
      else parts = {replaced(term), 1};
      const auto [at, made] = by_rest.emplace(parts.second, parts.first);
      if (made) order.push_back(parts.second);
      else at->second += parts.first;
    }
    GiNaC::exvector terms;
    for (const ex& rest : order) terms.push_back(coefficient_value(by_rest.at(rest)) * rest);
    return GiNaC::add(terms);
  }

  const std::unordered_set<ex>& parameters_;
  ParameterValues& values_;
  std::unordered_map<ex, ex> replaced_;  // target -> its value
};

/// The values `r` reads, with those they read in turn, in the order they are computed.
std::vector<Assignment> values_read(const Routine& r, const ParameterValues& values) {
  std::set<std::size_t> used;  // the values' indices, ascending: their order of computation
  std::vector<std::size_t> stack;
  const auto note = [&](const ex& e) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (is_a<GiNaC::symbol>(*it) && values.is_value(*it)) {
        const std::size_t k = values.index_of(*it);
        if (used.insert(k).second) stack.push_back(k);
      }
  };
  for (const Assignment& a : r.assignments) note(a.value);
  for (const Output& o : r.outputs)
    for (const ex& e : o.entries) note(e);
  for (const auto& row : r.rows.rows) {
    for (const auto& term : row.terms) note(term.first);
    for (const auto& lane : row.lanes) note(lane.first);
  }
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    note(values.values[k].value);
  }
  std::vector<Assignment> out;
  for (const std::size_t k : used) out.push_back(values.values[k]);
  return out;
}

/// A text of e that does not depend on GiNaC's order of terms and factors (which follows hashes
/// that differ between runs): terms and factors sorted by their own texts, a value as the text of
/// what it computes.
std::string canonical_text(const ex& e, const std::unordered_map<ex, std::string>& value_texts) {
  if (is_a<GiNaC::symbol>(e)) {
    const auto at = value_texts.find(e);
    return at != value_texts.end() ? "(" + at->second + ")" : GiNaC::ex_to<GiNaC::symbol>(e).get_name();
  }
  if (is_a<GiNaC::numeric>(e)) {
    std::ostringstream out;
    out << e;
    return out.str();
  }
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < e.nops(); ++k) parts.push_back(canonical_text(e.op(k), value_texts));
  std::string head;
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    std::sort(parts.begin(), parts.end());
    head = is_a<GiNaC::add>(e) ? "+" : "*";
  } else if (is_a<GiNaC::function>(e)) {
    head = GiNaC::ex_to<GiNaC::function>(e).get_name();
  } else {
    head = "^";
  }
  std::string out = head + "(";
  for (const std::string& p : parts) out += p + ",";
  return out + ")";
}

/// Each expression of the routines with `map`'s symbols replaced.
void substitute(std::vector<Routine>& routines, const GiNaC::exmap& map) {
  const auto renamed = [&](const ex& e) { return substituted(e, map); };
  for (Routine& r : routines) {
    for (Assignment& a : r.assignments) a.value = renamed(a.value);
    for (Output& o : r.outputs)
      for (ex& e : o.entries) e = renamed(e);
    for (auto& row : r.rows.rows) {
      for (auto& term : row.terms) term.first = renamed(term.first);
      for (auto& lane : row.lanes) lane.first = renamed(lane.first);
    }
  }
}

}  // namespace

void ParameterValues::renumber(std::vector<Routine>& routines) {
  // Each value's text (over the parameters alone) and depth (1 + the deepest value it reads), so
  // that the order is by depth, then text: every value after those it reads, the same every run.
  std::unordered_map<ex, std::string> texts;
  std::vector<std::tuple<int, std::string, std::size_t>> keys;
  std::vector<int> depth(values.size(), 0);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string text = canonical_text(values[k].value, texts);
    texts.emplace(values[k].target, text);
    for (GiNaC::const_preorder_iterator it = values[k].value.preorder_begin(); it != values[k].value.preorder_end(); ++it)
      if (is_a<GiNaC::symbol>(*it) && is_value(*it)) depth[k] = std::max(depth[k], depth[index_of(*it)] + 1);
    keys.emplace_back(depth[k], text, k);
  }
  std::sort(keys.begin(), keys.end());
  GiNaC::exmap map;
  std::vector<GiNaC::symbol> renamed;
  for (std::size_t n = 0; n < keys.size(); ++n) {
    const std::size_t k = std::get<2>(keys[n]);
    renamed.emplace_back("pv" + std::to_string(n), "\\pi_{" + std::to_string(n) + "}");
    map.emplace(values[k].target, renamed.back());
  }
  std::vector<Assignment> old = std::move(values);
  values.clear();
  by_expression.clear();
  index.clear();
  for (std::size_t n = 0; n < keys.size(); ++n) {
    const ex value = old[std::get<2>(keys[n])].value.subs(map, GiNaC::subs_options::no_pattern);
    by_expression.emplace(value, n);
    index.emplace(renamed[n], n);
    values.push_back({renamed[n], value});
  }
  substitute(routines, map);
}

void set_apart_parameters(std::vector<Routine>& routines, const model::Model& model, ParameterValues& values) {
  if (model.parameters.empty()) return;
  std::unordered_set<ex> parameters;
  for (const model::Parameter& p : model.parameters) parameters.insert(p.symbol);
  for (Routine& r : routines) {
    SetApart pass(parameters, values);
    std::vector<Assignment> kept;
    for (const Assignment& a : r.assignments) {
      if (pass.reads_parameters_only(a.value)) {
        pass.set_apart(a.target, pass.apply(a.value));
        continue;
      }
      kept.push_back({a.target, pass.apply(a.value)});
    }
    r.assignments = std::move(kept);
    for (Output& o : r.outputs)
      for (unsigned i = 0; i < o.rows; ++i)
        for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) o.at(i, k) = pass.apply(o.at(i, k));
    for (auto& row : r.rows.rows) {
      for (auto& term : row.terms) term.first = pass.apply(term.first);
      for (auto& lane : row.lanes) lane.first = pass.apply(lane.first);
    }
  }
  values.renumber(routines);
  for (Routine& r : routines) r.prepared = values_read(r, values);
}

}  // namespace eomgen::ir
