#include "symbolic/dag.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <unordered_set>

#include "symbolic/canonical.hpp"
#include "symbolic/trig.hpp"
#include "symbolic/writer.hpp"

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

namespace {

/// The symbols of e, each once, in a deterministic order (GiNaC's canonical order of e).
void collect_symbols(const ex& e, std::vector<ex>& out, std::unordered_set<ex>& seen) {
  if (is_a<GiNaC::symbol>(e)) {
    if (seen.insert(e).second) out.push_back(e);
    return;
  }
  for (std::size_t k = 0; k < e.nops(); ++k) collect_symbols(e.op(k), out, seen);
}

/// A number, a symbol, or a number times a symbol: cheaper inline than as a node.
bool is_atom(const ex& e) {
  if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::symbol>(e)) return true;
  if (!is_a<GiNaC::mul>(e) || e.nops() != 2) return false;
  return (is_a<GiNaC::numeric>(e.op(0)) && is_a<GiNaC::symbol>(e.op(1))) ||
         (is_a<GiNaC::symbol>(e.op(0)) && is_a<GiNaC::numeric>(e.op(1)));
}

}  // namespace

namespace {

/// `name` is `letter` and one or more digits.
bool letter_and_digits(const std::string& name, const std::string& letter) {
  return name.size() > letter.size() && name.compare(0, letter.size(), letter) == 0 &&
         std::all_of(name.begin() + static_cast<std::ptrdiff_t>(letter.size()), name.end(),
                     [](char ch) { return ch >= '0' && ch <= '9'; });
}

}  // namespace

void Dag::avoid_names(const std::set<std::string>& taken) {
  if (!nodes_.empty() || !joints_.empty()) throw std::logic_error("Dag::avoid_names after the first joint or node");
  const auto free_letter = [&](std::initializer_list<const char*> letters) {
    for (const char* letter : letters)
      if (std::none_of(taken.begin(), taken.end(), [&](const std::string& n) { return letter_and_digits(n, letter); }))
        return std::string(letter);
    throw std::logic_error("Dag::avoid_names: every letter is taken");
  };
  node_letter_ = free_letter({"t", "u", "v", "w", "tt", "uu"});
  sin_letter_ = free_letter({"s", "sn", "sin", "ss"});
  cos_letter_ = free_letter({"c", "cs", "cos", "cc"});
}

void Dag::add_joint(const GiNaC::symbol& q, const GiNaC::symbol& qd, const GiNaC::symbol& qdd, bool trig,
                    const std::string& index) {
  const int k = joints();
  Joint j{q, qd, qdd, std::nullopt, std::nullopt};
  leaves_[q] = {k, 0};
  leaves_[qd] = {k, 1};
  leaves_[qdd] = {k, 2};
  if (trig) {
    j.s = GiNaC::symbol(sin_letter_ + index, sin_letter_ + "_{" + index + "}");
    j.c = GiNaC::symbol(cos_letter_ + index, cos_letter_ + "_{" + index + "}");
    leaves_[*j.s] = {k, 3};
    leaves_[*j.c] = {k, 4};
    trig_to_leaves_[GiNaC::sin(q)] = *j.s;
    trig_to_leaves_[GiNaC::cos(q)] = *j.c;
  }
  joints_.push_back(j);
}

void Dag::add_coupled_angle(const GiNaC::symbol& q, int k, const ex& multiplier, const ex& offset, const std::string& index) {
  if (k < 0 || k >= joints()) throw std::logic_error("Dag::add_coupled_angle: no joint " + std::to_string(k));
  const int a = static_cast<int>(coupled_.size());
  const GiNaC::symbol s(sin_letter_ + index, sin_letter_ + "_{" + index + "}");
  const GiNaC::symbol c(cos_letter_ + index, cos_letter_ + "_{" + index + "}");
  coupled_.push_back({k, joints_[static_cast<std::size_t>(k)].q, multiplier, offset, s, c});
  leaves_[s] = {k, 5, a};
  leaves_[c] = {k, 6, a};
  trig_to_leaves_[GiNaC::sin(q)] = s;
  trig_to_leaves_[GiNaC::cos(q)] = c;
}

std::optional<std::pair<int, bool>> Dag::coupled_leaf(const ex& e) const {
  const Leaf* l = leaf(e);
  if (l == nullptr || l->kind < 5) return std::nullopt;
  return std::make_pair(l->angle, l->kind == 5);
}

ex Dag::to_leaves(const ex& e) const { return trig_to_leaves_.empty() ? e : e.subs(trig_to_leaves_); }

std::vector<ex> Dag::symbols_of(const ex& e) const {
  std::vector<ex> symbols;
  std::unordered_set<ex> seen;
  collect_symbols(e, symbols, seen);
  // Each symbol's key once, then the sort.
  struct Keyed {
    int kind;
    std::size_t index;
    std::string name;
    ex symbol;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(symbols.size());
  for (ex& s : symbols) {
    if (const auto it = by_symbol_.find(s); it != by_symbol_.end())
      keyed.push_back({0, it->second, {}, std::move(s)});
    else if (const Leaf* l = leaf(s))
      // A coupled angle's leaves after every joint's, in the angles' order.
      keyed.push_back({1, l->angle >= 0 ? std::size_t{5} * joints_.size() + static_cast<std::size_t>(2 * l->angle + l->kind - 5)
                                        : static_cast<std::size_t>(5 * l->joint + l->kind),
                       {}, std::move(s)});
    else
      keyed.push_back({2, 0, ex_to<GiNaC::symbol>(s).get_name(), std::move(s)});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return std::tie(a.kind, a.index, a.name) < std::tie(b.kind, b.index, b.name);
  });
  std::vector<ex> out;
  out.reserve(keyed.size());
  for (Keyed& k : keyed) out.push_back(std::move(k.symbol));
  return out;
}

std::string Dag::symbol_key(const GiNaC::symbol& s) const {
  const std::string& name = s.get_name();
  if (by_symbol_.count(s) != 0) return name;
  if (const Leaf* l = leaf(s); l != nullptr && l->kind >= 3) return name;
  // Named like one of the DAG's own: a letter of theirs and digits.
  const bool own_like = letter_and_digits(name, node_letter_) || letter_and_digits(name, sin_letter_) ||
                        letter_and_digits(name, cos_letter_);
  return own_like ? "'" + name : name;
}

std::string Dag::key_text(const ex& e) const {
  return canonical_text(e, [this](const GiNaC::symbol& s) { return symbol_key(s); });
}

const Dag::Leaf* Dag::leaf(const ex& e) const {
  const auto it = leaves_.find(e);
  return it == leaves_.end() ? nullptr : &it->second;
}

bool Dag::is_node(const ex& e) const { return is_a<GiNaC::symbol>(e) && by_symbol_.count(e) != 0; }

std::size_t Dag::index(const ex& node_symbol) const {
  const auto it = by_symbol_.find(node_symbol);
  if (it == by_symbol_.end()) throw std::logic_error("not a node of this DAG");
  return it->second;
}

std::optional<std::pair<int, bool>> Dag::trig_leaf(const ex& e) const {
  const Leaf* l = leaf(e);
  if (l == nullptr || l->kind < 3 || l->kind > 4) return std::nullopt;
  return std::make_pair(l->joint, l->kind == 3);
}

int Dag::variable(const GiNaC::symbol& x) const {
  const Leaf* l = leaf(x);
  if (l == nullptr || l->kind > 2) throw std::logic_error("not a variable of this DAG: " + x.get_name());
  return 3 * l->joint + l->kind;
}

Dag::Dependencies Dag::dependencies(const ex& e) const {
  if (is_a<GiNaC::symbol>(e)) {
    if (const auto it = by_symbol_.find(e); it != by_symbol_.end()) return nodes_[it->second].depends;
    Dependencies d;
    if (const Leaf* l = leaf(e)) d.set(static_cast<std::size_t>(3 * l->joint + (l->kind >= 3 ? 0 : l->kind)));  // sin and cos depend on q
    return d;
  }
  Dependencies d;
  for (std::size_t k = 0; k < e.nops(); ++k) d |= dependencies(e.op(k));
  return d;
}

ex Dag::common_coefficients(const ex& e) {
  if (!is_a<GiNaC::add>(e)) return e;
  // The terms by the magnitude of their numeric coefficient (not 1), in the numbers' order.
  const auto less = [](const GiNaC::numeric& a, const GiNaC::numeric& b) { return a < b; };
  std::map<GiNaC::numeric, std::vector<std::size_t>, decltype(less)> by_coefficient(less);
  std::vector<std::pair<GiNaC::numeric, ex>> split;
  for (std::size_t k = 0; k < e.nops(); ++k) {
    split.push_back(split_coefficient(e.op(k)));
    const GiNaC::numeric& c = split.back().first;
    if (c.is_real() && GiNaC::abs(c) != 1 && !split.back().second.is_equal(1)) by_coefficient[GiNaC::abs(c)].push_back(k);
  }
  GiNaC::exvector terms;
  std::vector<bool> grouped(e.nops(), false);
  for (const auto& [magnitude, indices] : by_coefficient) {
    if (indices.size() < 2) continue;
    GiNaC::exvector inner;
    for (const std::size_t k : indices) {
      inner.push_back(split[k].first.is_negative() ? -split[k].second : split[k].second);
      grouped[k] = true;
    }
    terms.push_back(magnitude * node(GiNaC::add(inner)));
  }
  if (terms.empty()) return e;
  for (std::size_t k = 0; k < e.nops(); ++k)
    if (!grouped[k]) terms.push_back(e.op(k));
  return GiNaC::add(terms);
}

ex Dag::common_factors(const ex& e) {
  if (!is_a<GiNaC::add>(e) || e.nops() < 2) return e;
  // Each term with its factors that are symbols (nodes and leaves), by name.
  struct Term {
    ex term;
    std::map<std::string, ex> symbols;
  };
  std::vector<Term> terms;
  for (const ex& t : e) {
    Term entry{t, {}};
    for (const ex& f : is_a<GiNaC::mul>(t) ? GiNaC::exvector(t.begin(), t.end()) : GiNaC::exvector{t})
      if (is_a<GiNaC::symbol>(f)) entry.symbols.emplace(symbol_key(ex_to<GiNaC::symbol>(f)), f);
    terms.push_back(std::move(entry));
  }
  GiNaC::exvector out;
  while (terms.size() >= 2) {
    // The symbol that most terms share (two at least), ties to the smaller name: its terms as
    // that symbol times their sum, a node.
    std::map<std::string, std::pair<ex, int>> count;
    for (const Term& t : terms)
      for (const auto& [name, f] : t.symbols) ++count.emplace(name, std::make_pair(f, 0)).first->second.second;
    const std::pair<const std::string, std::pair<ex, int>>* best = nullptr;
    for (const auto& c : count)
      if (c.second.second >= 2 && (best == nullptr || c.second.second > best->second.second)) best = &c;
    if (best == nullptr) break;
    GiNaC::exvector inner;
    std::vector<Term> rest;
    for (Term& t : terms) {
      if (t.symbols.count(best->first))
        inner.push_back(t.term / best->second.first);
      else
        rest.push_back(std::move(t));
    }
    out.push_back(best->second.first * node(GiNaC::add(inner)));
    terms = std::move(rest);
  }
  if (out.empty()) return e;
  for (const Term& t : terms) out.push_back(t.term);
  return GiNaC::add(out);
}

ex Dag::shared_factors(const ex& e) {
  // The sums to make nodes of: the factors of e's terms that are sums, and the bases of their
  // powers, each in the one of its two signs whose canonical text is smaller (GiNaC puts a
  // product's sign into one of its sums by hash order, (a - b) c or -(b - a) c, which can differ
  // from run to run). Made in the order of that text, not in GiNaC's operand order, so that the
  // nodes are the same and numbered the same on every run.
  std::map<std::string, ex> sums;                              // by that text: the sum in that sign, then its node
  std::unordered_map<ex, std::pair<std::string, bool>> found;  // each factor's text, and whether negated
  const auto collect = [&](const ex& f) {
    const ex base = is_a<GiNaC::power>(f) ? f.op(0) : f;
    if (!is_a<GiNaC::add>(base) || found.count(base)) return;
    std::string text = key_text(base), negated_text = key_text(-base);
    const bool negated = negated_text < text;
    std::string& key = negated ? negated_text : text;
    sums.emplace(key, negated ? -base : base);
    found.emplace(base, std::make_pair(std::move(key), negated));
  };
  const auto collect_term = [&](const ex& t) {
    if (is_a<GiNaC::mul>(t))
      for (std::size_t k = 0; k < t.nops(); ++k) collect(t.op(k));
    else if (is_a<GiNaC::power>(t))
      collect(t);
  };
  if (is_a<GiNaC::add>(e))
    for (std::size_t k = 0; k < e.nops(); ++k) collect_term(e.op(k));
  else
    collect_term(e);
  if (sums.empty()) return e;
  for (auto& [text, sum] : sums) sum = node(sum);  // each sum, now its node
  const auto replaced = [&](const ex& f) -> ex {
    const bool power = is_a<GiNaC::power>(f);
    const auto it = found.find(power ? f.op(0) : f);
    if (it == found.end()) return f;
    const ex& n = sums.at(it->second.first);
    const ex base = it->second.second ? -n : n;
    return power ? GiNaC::pow(base, f.op(1)) : base;
  };
  const auto term = [&](const ex& t) -> ex {
    if (!is_a<GiNaC::mul>(t)) return replaced(t);
    GiNaC::exvector factors;
    for (std::size_t k = 0; k < t.nops(); ++k) factors.push_back(replaced(t.op(k)));
    return GiNaC::mul(factors);
  };
  if (!is_a<GiNaC::add>(e)) return term(e);
  GiNaC::exvector terms;
  for (std::size_t k = 0; k < e.nops(); ++k) terms.push_back(term(e.op(k)));
  return GiNaC::add(terms);
}

ex Dag::node(const ex& definition) {
  // Rounding noise is dropped only beside terms that multiply the same nodes: a definition may
  // sum the terms of a mass of 1e30 and an inertia of 0.1, neither of them noise.
  const ex d = shared_factors(common_factors(common_coefficients(
      drop_float_noise_per_monomial(definition, [this](const ex& f) { return trig_leaf(f).has_value(); }))));
  if (is_atom(d)) return d;
  // Keyed by a text independent of GiNaC's hash order, so the DAG is the same on every run.
  std::string key = key_text(d);
  if (const auto it = by_definition_.find(key); it != by_definition_.end()) return nodes_[it->second].symbol;
  // The negation of a node is that node, negated (an atom): -m2 L2 reuses m2 L2.
  if (const auto it = by_definition_.find(key_text(-d)); it != by_definition_.end())
    return -nodes_[it->second].symbol;
  const std::size_t i = nodes_.size();
  Node n{GiNaC::symbol(node_letter_ + std::to_string(i)), d, dependencies(d), symbols_of(d)};
  by_symbol_[n.symbol] = i;
  by_definition_[std::move(key)] = i;
  nodes_.push_back(std::move(n));
  return nodes_.back().symbol;
}

GiNaC::matrix Dag::node(const GiNaC::matrix& m) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = node(m(r, k));
  return out;
}

ex Dag::diff_symbol(const ex& s, const GiNaC::symbol& x, int v) {
  if (s.is_equal(x)) return 1;
  if (const auto it = by_symbol_.find(s); it != by_symbol_.end()) {
    const std::size_t i = it->second;
    if (!nodes_[i].depends.test(static_cast<std::size_t>(v))) return 0;
    const auto key = std::make_pair(i, v);
    if (const auto m = diff_memo_.find(key); m != diff_memo_.end()) return m->second;
    const Node& n = nodes_[i];
    const ex def = n.definition;
    const std::vector<ex> operands = n.operands;
    ex sum = 0;
    for (const ex& o : operands) {
      const ex d = diff_symbol(o, x, v);
      if (!d.is_zero()) sum += def.diff(ex_to<GiNaC::symbol>(o)) * d;
    }
    const ex result = node(sum);
    diff_memo_[key] = result;
    return result;
  }
  if (const Leaf* l = leaf(s); l != nullptr && l->kind >= 3 && 3 * l->joint == v) {
    if (l->angle >= 0) {
      const CoupledAngle& a = coupled_[static_cast<std::size_t>(l->angle)];
      return l->kind == 5 ? ex(a.multiplier * a.c) : ex(-a.multiplier * a.s);
    }
    const Joint& j = joints_[static_cast<std::size_t>(l->joint)];
    return l->kind == 3 ? ex(*j.c) : ex(-*j.s);
  }
  return 0;
}

ex Dag::diff(const ex& e, const GiNaC::symbol& x) {
  const int v = variable(x);
  if (!dependencies(e).test(static_cast<std::size_t>(v))) return 0;
  if (is_a<GiNaC::symbol>(e)) return diff_symbol(e, x, v);
  ex sum = 0;
  for (const ex& s : symbols_of(e)) {
    const ex d = diff_symbol(s, x, v);
    if (!d.is_zero()) sum += e.diff(ex_to<GiNaC::symbol>(s)) * d;
  }
  return node(sum);
}

Dag::TangentProgram Dag::tangent_program(const std::vector<ex>& ys, const std::vector<GiNaC::symbol>& xs,
                                         const TangentOptions& options) {
  Dependencies wanted;
  for (const auto& x : xs) wanted.set(static_cast<std::size_t>(variable(x)));
  TangentProgram program;
  // The lanes in joint order, each joint's velocity before its position: a link's quantities
  // depend on the joints up to it, so their lanes are a prefix.
  std::vector<std::pair<int, std::size_t>> by_joint;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const Leaf* l = leaf(xs[k]);
    by_joint.push_back({3 * l->joint + (l->kind == 1 ? 0 : 1), k});
  }
  std::sort(by_joint.begin(), by_joint.end());
  const unsigned first_lane = options.affine ? 1 : 0;  // lane 0: the value at xs = 0
  program.lane.resize(xs.size());
  for (std::size_t k = 0; k < by_joint.size(); ++k) program.lane[by_joint[k].second] = first_lane + static_cast<unsigned>(k);
  std::vector<std::pair<std::size_t, unsigned>> lane_of_variable;  // (variable bit, lane)
  for (std::size_t k = 0; k < xs.size(); ++k) lane_of_variable.push_back({static_cast<std::size_t>(variable(xs[k])), program.lane[k]});
  // A row's width: the lanes up to its last variable, in whole groups of `group`.
  const auto width_of = [&](const Dependencies& d) {
    unsigned last = first_lane;
    for (const auto& [bit, lane] : lane_of_variable)
      if (d.test(bit)) last = std::max(last, lane + 1);
    const unsigned g = options.group;
    return (last + g - 1) / g * g;
  };

  // The linearized graph. Vertices in a topological order: the variables, the sines and cosines
  // of the revolute ones, the nodes on a path from a variable to an output, the outputs.
  struct Vertex {
    std::map<int, ex> in;  // predecessor -> d this / d predecessor
    std::set<int> out;
    long weight = 0;  // the operations of one multiply-add of its tangent row
    unsigned width = 0;
    bool fixed = false;  // a variable or an output, never eliminated
    bool eliminated = false;
  };
  std::vector<Vertex> graph;
  std::unordered_map<ex, int> id;
  const auto add_vertex = [&](const ex& symbol, const Dependencies& d, bool fixed) {
    Vertex v;
    v.width = width_of(d & wanted);
    // Its lanes one by one (only those it depends on), or its groups of lanes.
    v.weight = options.group == 1 ? static_cast<long>((d & wanted).count() + first_lane) : static_cast<long>(v.width / options.group);
    v.fixed = fixed;
    graph.push_back(std::move(v));
    if (!symbol.is_zero()) id[symbol] = static_cast<int>(graph.size()) - 1;
    return static_cast<int>(graph.size()) - 1;
  };
  const auto connect = [&](int from, int to, const ex& label) {
    if (label.is_zero()) return;
    graph[static_cast<std::size_t>(to)].in[from] = label;
    graph[static_cast<std::size_t>(from)].out.insert(to);
  };
  // The sources: the variables, then (affine) the constant 1 of lane 0.
  std::vector<unsigned> source_lane = program.lane;
  for (const auto& x : xs) add_vertex(x, dependencies(x), true);
  const int one = options.affine ? add_vertex(0, Dependencies(), true) : -1;
  if (options.affine) source_lane.push_back(0);
  const int variables = static_cast<int>(source_lane.size());
  for (const auto& x : xs) {
    const Leaf* l = leaf(x);
    const Joint& j = joints_[static_cast<std::size_t>(l->joint)];
    if (l->kind != 0 || !j.s) continue;
    if (options.affine) throw std::invalid_argument("tangent_program: affine in a revolute joint's angle");
    connect(id.at(x), add_vertex(*j.s, dependencies(x), false), *j.c);
    connect(id.at(x), add_vertex(*j.c, dependencies(x), false), -*j.s);
  }
  for (const auto& x : xs) {
    const Leaf* l = leaf(x);
    if (l->kind != 0) continue;
    for (const CoupledAngle& a : coupled_) {
      if (a.joint != l->joint) continue;
      if (options.affine) throw std::invalid_argument("tangent_program: affine in a revolute joint's angle");
      connect(id.at(x), add_vertex(a.s, dependencies(x), false), a.multiplier * a.c);
      connect(id.at(x), add_vertex(a.c, dependencies(x), false), -a.multiplier * a.s);
    }
  }
  // Affine: what a definition is with its active operands zero enters from lane 0, and a partial
  // derivative must not depend on xs.
  const auto link = [&](int to, const ex& definition, const std::vector<ex>& operands) {
    GiNaC::exmap at_zero;
    for (const ex& o : operands) {
      const auto it = id.find(o);
      if (it == id.end()) continue;
      const ex partial = definition.diff(ex_to<GiNaC::symbol>(o));
      if (options.affine && (dependencies(partial) & wanted).any())
        throw std::invalid_argument("tangent_program: an output is not affine in the variables: " + canonical_text(definition));
      connect(it->second, to, partial);
      at_zero[o] = 0;
    }
    if (options.affine) connect(one, to, definition.subs(at_zero, GiNaC::subs_options::no_pattern));
  };
  for (const std::size_t i : reachable(ys)) {
    if ((nodes_[i].depends & wanted).none()) continue;
    const ex definition = nodes_[i].definition;
    const std::vector<ex> operands = nodes_[i].operands;
    link(add_vertex(nodes_[i].symbol, nodes_[i].depends, false), definition, operands);
  }
  std::vector<int> outputs;
  for (const ex& y : ys) {
    const int v = add_vertex(0, dependencies(y), true);
    if (const auto it = id.find(y); it != id.end())
      connect(it->second, v, 1);
    else if ((dependencies(y) & wanted).any() || options.affine)
      link(v, y, symbols_of(y));
    outputs.push_back(v);
  }

  // Operations per tangent row along an edge: a multiply-add per group of lanes (a multiplication
  // and an addition per lane when the lanes are one by one, an addition alone for a label of
  // +-1). A product of two labels costs one multiplication once, none if either is +-1.
  const auto unit = [](const ex& c) { return c.is_equal(1) || c.is_equal(-1); };
  const long per_lane = options.group == 1 ? 2 : 1;
  const auto per_tangent = [&](const ex& c) -> long { return unit(c) ? 1 : per_lane; };
  const auto vertex = [&](int k) -> Vertex& { return graph[static_cast<std::size_t>(k)]; };
  // The operations saved if vertex k were eliminated.
  const auto saving = [&](int k) -> long {
    const Vertex& v = vertex(k);
    long before = 0, after = 0;
    for (const auto& [u, c] : v.in) before += vertex(u).weight * per_tangent(c);
    for (const int s : v.out) before += v.weight * per_tangent(vertex(s).in.at(k));
    for (const auto& [u, cu] : v.in) {
      for (const int s : v.out) {
        const ex& cs = vertex(s).in.at(k);
        const bool free = unit(cu) || unit(cs) || (is_a<GiNaC::numeric>(cu) && is_a<GiNaC::numeric>(cs));
        after += free ? 0 : 1;
        const auto existing = vertex(s).in.find(u);
        if (existing == vertex(s).in.end())
          after += vertex(u).weight * (unit(cu) && unit(cs) ? 1 : per_lane);
        else
          after += 1 + (unit(existing->second) ? vertex(u).weight * (per_lane - 1) : 0);
      }
    }
    return before - after;
  };
  const auto atomic = [&](const ex& c) { return is_atom(c) ? c : node(c); };
  const auto eliminate = [&](int k) {
    Vertex& v = vertex(k);
    for (auto& [u, c] : v.in) {
      c = atomic(c);
      vertex(u).out.erase(k);
    }
    for (const int s : v.out) {
      Vertex& w = vertex(s);
      const ex cs = atomic(w.in.at(k));
      w.in.erase(k);
      for (const auto& [u, cu] : v.in) {
        const ex product = cu * cs;
        const auto [it, inserted] = w.in.emplace(u, product);
        if (!inserted) it->second = it->second + product;
        if (it->second.is_zero()) {
          w.in.erase(it);
          vertex(u).out.erase(s);
        } else {
          vertex(u).out.insert(s);
        }
      }
    }
    v.in.clear();
    v.out.clear();
    v.eliminated = true;
  };
  // Greedy: the largest saving first, each vertex's saving checked again when its turn comes;
  // rounds until none saves more than -slack.
  const long threshold = -options.slack;
  for (bool changed = options.eliminate; changed;) {
    changed = false;
    std::set<std::pair<long, int>> queue;  // (-saving, vertex)
    std::vector<long> queued(graph.size(), 0);
    const auto enqueue = [&](int k) {
      queued[static_cast<std::size_t>(k)] = saving(k);
      if (queued[static_cast<std::size_t>(k)] > threshold) queue.insert({-queued[static_cast<std::size_t>(k)], k});
    };
    for (int k = 0; k < static_cast<int>(graph.size()); ++k)
      if (!vertex(k).fixed && !vertex(k).eliminated) enqueue(k);
    while (!queue.empty()) {
      const auto [negative, k] = *queue.begin();
      queue.erase(queue.begin());
      if (saving(k) != -negative) {
        enqueue(k);
        continue;
      }
      std::set<int> neighbours(vertex(k).out);
      for (const auto& [u, c] : vertex(k).in) neighbours.insert(u);
      eliminate(k);
      changed = true;
      for (const int m : neighbours) {
        if (vertex(m).fixed) continue;
        queue.erase({-queued[static_cast<std::size_t>(m)], m});
        enqueue(m);
      }
    }
  }

  // What is left, as rows: each vertex's tangent from its predecessors' and the variables' lanes.
  std::vector<int> row(graph.size(), -1);
  for (int k = variables; k < static_cast<int>(graph.size()); ++k) {
    Vertex& v = vertex(k);
    if (v.eliminated) continue;
    TangentProgram::Row r;
    r.width = v.width;
    for (auto& [u, c] : v.in) {
      c = atomic(c);
      if (u < variables)
        r.lanes.push_back({c, source_lane[static_cast<std::size_t>(u)]});
      else if (row[static_cast<std::size_t>(u)] >= 0)
        r.terms.push_back({c, row[static_cast<std::size_t>(u)]});
    }
    if (r.terms.empty() && r.lanes.empty()) continue;
    // A copy of one row (an output that is a node, say) is that row.
    if (r.lanes.empty() && r.terms.size() == 1 && r.terms[0].first.is_equal(1) &&
        program.rows[static_cast<std::size_t>(r.terms[0].second)].width == r.width) {
      row[static_cast<std::size_t>(k)] = r.terms[0].second;
      continue;
    }
    row[static_cast<std::size_t>(k)] = static_cast<int>(program.rows.size());
    program.rows.push_back(std::move(r));
  }
  for (const int v : outputs) program.outputs.push_back(row[static_cast<std::size_t>(v)]);
  return program;
}

void Dag::TangentProgram::narrow(const std::vector<unsigned>& lanes, unsigned group) {
  // The lanes each row must have, from the outputs back: a term needs its source's lanes up to
  // the row's own width.
  std::vector<unsigned> need(rows.size(), 0);
  for (std::size_t r = 0; r < outputs.size(); ++r)
    if (outputs[r] >= 0) need[static_cast<std::size_t>(outputs[r])] = std::max(need[static_cast<std::size_t>(outputs[r])], lanes.at(r));
  for (std::size_t k = rows.size(); k-- > 0;) {
    Row& row = rows[k];
    row.width = std::min(row.width, (need[k] + group - 1) / group * group);
    for (const auto& term : row.terms) {
      unsigned& n = need[static_cast<std::size_t>(term.second)];
      n = std::max(n, row.width);
    }
    const auto outside = [&](const auto& added) { return added.second >= row.width; };
    row.lanes.erase(std::remove_if(row.lanes.begin(), row.lanes.end(), outside), row.lanes.end());
  }
  // Rows left without lanes, or without anything to compute, are dropped; the others renumbered.
  std::vector<int> renumbered(rows.size(), -1);
  std::vector<Row> kept;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Row& row = rows[k];
    const auto dropped = [&](const auto& term) { return renumbered[static_cast<std::size_t>(term.second)] < 0; };
    row.terms.erase(std::remove_if(row.terms.begin(), row.terms.end(), dropped), row.terms.end());
    for (auto& term : row.terms) term.second = renumbered[static_cast<std::size_t>(term.second)];
    if (row.width == 0 || (row.terms.empty() && row.lanes.empty())) continue;
    renumbered[k] = static_cast<int>(kept.size());
    kept.push_back(std::move(row));
  }
  rows = std::move(kept);
  for (int& o : outputs) o = o < 0 ? -1 : renumbered[static_cast<std::size_t>(o)];
}

std::vector<std::vector<ex>> Dag::jacobian(const std::vector<ex>& ys, const std::vector<GiNaC::symbol>& xs,
                                           const TangentOptions& options) {
  const TangentProgram program = tangent_program(ys, xs, options);
  std::vector<std::vector<ex>> lanes;  // each row's lanes, as nodes
  for (const TangentProgram::Row& r : program.rows) {
    std::vector<GiNaC::exvector> sums(r.width);
    for (const auto& [c, source] : r.terms) {
      const std::vector<ex>& s = lanes[static_cast<std::size_t>(source)];
      for (std::size_t l = 0; l < s.size(); ++l)
        if (!s[l].is_zero()) sums[l].push_back(c * s[l]);
    }
    for (const auto& [c, lane] : r.lanes) sums[lane].push_back(c);
    std::vector<ex> values;
    for (const GiNaC::exvector& sum : sums) values.push_back(node(GiNaC::add(sum)));
    lanes.push_back(std::move(values));
  }
  std::vector<std::vector<ex>> out;
  for (const int r : program.outputs) {
    std::vector<ex> entries(xs.size(), 0);
    if (r >= 0)
      for (std::size_t k = 0; k < xs.size(); ++k) {
        const std::vector<ex>& l = lanes[static_cast<std::size_t>(r)];
        if (program.lane[k] < l.size()) entries[k] = l[program.lane[k]];
      }
    out.push_back(std::move(entries));
  }
  return out;
}

ex Dag::time_derivative_symbol(const ex& s) {
  if (const auto it = by_symbol_.find(s); it != by_symbol_.end()) {
    const std::size_t i = it->second;
    if (nodes_[i].depends.none()) return 0;
    if (const auto m = time_derivative_memo_.find(i); m != time_derivative_memo_.end()) return m->second;
    const ex def = nodes_[i].definition;
    const std::vector<ex> operands = nodes_[i].operands;
    ex sum = 0;
    for (const ex& o : operands) {
      const ex d = time_derivative_symbol(o);
      if (!d.is_zero()) sum += def.diff(ex_to<GiNaC::symbol>(o)) * d;
    }
    const ex result = node(sum);
    time_derivative_memo_[i] = result;
    return result;
  }
  const Leaf* l = leaf(s);
  if (l == nullptr) return 0;  // a parameter
  const Joint& j = joints_[static_cast<std::size_t>(l->joint)];
  switch (l->kind) {
    case 0: return j.qd;
    case 1: return j.qdd;
    case 3: return *j.c * j.qd;
    case 4: return -*j.s * j.qd;
    case 5: return coupled_[static_cast<std::size_t>(l->angle)].multiplier * coupled_[static_cast<std::size_t>(l->angle)].c * j.qd;
    case 6: return -coupled_[static_cast<std::size_t>(l->angle)].multiplier * coupled_[static_cast<std::size_t>(l->angle)].s * j.qd;
    default: throw std::logic_error("time derivative of an acceleration");
  }
}

ex Dag::time_derivative(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return time_derivative_symbol(e);
  ex sum = 0;
  for (const ex& s : symbols_of(e)) {
    const ex d = time_derivative_symbol(s);
    if (!d.is_zero()) sum += e.diff(ex_to<GiNaC::symbol>(s)) * d;
  }
  return node(sum);
}

std::vector<ex> Dag::gradient(const ex& y, const std::vector<GiNaC::symbol>& xs) {
  Dependencies wanted;
  for (const auto& x : xs) wanted.set(static_cast<std::size_t>(variable(x)));
  const auto relevant = [&](const ex& s) { return (dependencies(s) & wanted).any(); };
  // Adjoint contributions, per node (processed from the highest index down, so every node's
  // adjoint is complete before it propagates) and per leaf.
  std::map<std::size_t, GiNaC::exvector> pending;
  std::map<ex, GiNaC::exvector, GiNaC::ex_is_less> at_leaf;
  const auto push = [&](const ex& s, const ex& term) {
    if (term.is_zero()) return;
    if (const auto it = by_symbol_.find(s); it != by_symbol_.end())
      pending[it->second].push_back(term);
    else
      at_leaf[s].push_back(term);
  };
  for (const ex& s : symbols_of(y))
    if (relevant(s)) push(s, is_a<GiNaC::symbol>(y) ? ex(1) : y.diff(ex_to<GiNaC::symbol>(s)));
  while (!pending.empty()) {
    const auto last = std::prev(pending.end());
    const std::size_t i = last->first;
    const ex adjoint = node(GiNaC::add(last->second));
    pending.erase(last);
    if (adjoint.is_zero()) continue;
    const ex def = nodes_[i].definition;
    const std::vector<ex> operands = nodes_[i].operands;
    for (const ex& o : operands)
      if (relevant(o)) push(o, adjoint * def.diff(ex_to<GiNaC::symbol>(o)));
  }
  const auto total = [&](const ex& leaf_symbol) -> ex {
    const auto it = at_leaf.find(leaf_symbol);
    return it == at_leaf.end() ? ex(0) : node(GiNaC::add(it->second));
  };
  std::vector<ex> out;
  for (const auto& x : xs) {
    ex g = total(x);
    const Leaf* l = leaf(x);
    const Joint& j = joints_[static_cast<std::size_t>(l->joint)];
    if (l->kind == 0 && j.s) {
      // In sequence: two node-making calls in one expression would run in a compiler's order.
      const ex through_sin = total(*j.s);
      const ex through_cos = total(*j.c);
      g = node(g + through_sin * *j.c - through_cos * *j.s);
    }
    if (l->kind == 0)
      for (const CoupledAngle& a : coupled_) {
        if (a.joint != l->joint) continue;
        const ex through_sin = total(a.s);
        const ex through_cos = total(a.c);
        g = node(g + a.multiplier * (through_sin * a.c - through_cos * a.s));
      }
    out.push_back(g);
  }
  return out;
}

std::vector<ex> Dag::substitute(const std::vector<ex>& es, const GiNaC::exmap& values) {
  Dependencies touched;
  for (const auto& [k, v] : values) touched.set(static_cast<std::size_t>(variable(ex_to<GiNaC::symbol>(k))));
  std::map<std::size_t, ex> memo;
  std::function<ex(const ex&)> replace = [&](const ex& e) -> ex {
    if ((dependencies(e) & touched).none()) return e;
    if (is_a<GiNaC::symbol>(e)) {
      if (const auto it = by_symbol_.find(e); it != by_symbol_.end()) {
        if (const auto m = memo.find(it->second); m != memo.end()) return m->second;
        const ex definition = nodes_[it->second].definition;  // a copy: replace() may grow nodes_
        const ex result = replace(definition);
        memo[it->second] = result;
        return result;
      }
      const auto v = values.find(e);
      return v == values.end() ? e : v->second;
    }
    GiNaC::exmap inner;
    for (const ex& s : symbols_of(e)) {
      const ex r = replace(s);
      if (!r.is_equal(s)) inner[s] = r;
    }
    return node(e.subs(inner));
  };
  std::vector<ex> out;
  for (const ex& e : es) out.push_back(replace(e));
  return out;
}

std::vector<std::size_t> Dag::reachable(const std::vector<ex>& es) const {
  std::vector<bool> seen(nodes_.size(), false);
  std::vector<ex> stack;
  for (const ex& e : es)
    for (const ex& s : symbols_of(e)) stack.push_back(s);
  while (!stack.empty()) {
    const ex s = stack.back();
    stack.pop_back();
    const auto it = by_symbol_.find(s);
    if (it == by_symbol_.end() || seen[it->second]) continue;
    seen[it->second] = true;
    for (const ex& o : nodes_[it->second].operands) stack.push_back(o);
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (seen[i]) out.push_back(i);
  return out;
}

ex Dag::inline_all(const ex& e) const {
  GiNaC::exmap expanded;
  for (const std::size_t i : reachable({e})) expanded[nodes_[i].symbol] = nodes_[i].definition.subs(expanded);
  GiNaC::exmap trig;
  for (const Joint& j : joints_)
    if (j.s) trig[*j.s] = GiNaC::sin(j.q), trig[*j.c] = GiNaC::cos(j.q);
  for (const CoupledAngle& a : coupled_) trig[a.s] = GiNaC::sin(a.angle()), trig[a.c] = GiNaC::cos(a.angle());
  return e.subs(expanded).subs(trig);
}

Dag::Evaluator::Evaluator(const Dag& dag, const std::vector<ex>& outputs)
    : dag_(dag), outputs_(outputs), order_(dag.reachable(outputs)), node_values_(dag.size(), 0.0) {}

double Dag::Evaluator::value(const ex& e) const {
  if (is_a<GiNaC::numeric>(e)) return ex_to<GiNaC::numeric>(e).to_double();
  if (is_a<GiNaC::symbol>(e)) {
    if (const auto it = dag_.by_symbol_.find(e); it != dag_.by_symbol_.end()) return node_values_[it->second];
    const auto it = leaves_.find(e);
    if (it == leaves_.end()) throw std::invalid_argument("no value for " + ex_to<GiNaC::symbol>(e).get_name());
    return it->second;
  }
  if (is_a<GiNaC::add>(e)) {
    double s = 0;
    for (std::size_t k = 0; k < e.nops(); ++k) s += value(e.op(k));
    return s;
  }
  if (is_a<GiNaC::mul>(e)) {
    double p = 1;
    for (std::size_t k = 0; k < e.nops(); ++k) p *= value(e.op(k));
    return p;
  }
  if (is_a<GiNaC::power>(e)) return std::pow(value(e.op(0)), value(e.op(1)));
  if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    const double x = value(e.op(0));
    if (name == "sin") return std::sin(x);
    if (name == "cos") return std::cos(x);
    if (name == "csgn") return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
    if (name == "abs") return std::abs(x);
    throw std::invalid_argument("cannot evaluate " + name);
  }
  if (is_a<GiNaC::constant>(e)) return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double();
  throw std::invalid_argument("cannot evaluate an expression of this kind");
}

std::vector<double> Dag::Evaluator::operator()(const GiNaC::exmap& values) const {
  leaves_.clear();
  for (const auto& [k, v] : values) leaves_[k] = ex_to<GiNaC::numeric>(v.evalf()).to_double();
  for (const Joint& j : dag_.joints_) {
    if (!j.s) continue;
    const auto it = leaves_.find(j.q);
    if (it == leaves_.end()) continue;
    leaves_[*j.s] = std::sin(it->second);
    leaves_[*j.c] = std::cos(it->second);
  }
  for (const CoupledAngle& a : dag_.coupled_) {
    const auto it = leaves_.find(dag_.joints_[static_cast<std::size_t>(a.joint)].q);
    if (it == leaves_.end()) continue;
    const ex angle = a.angle().subs(values).evalf();
    if (!is_a<GiNaC::numeric>(angle)) throw std::invalid_argument("no value for a coupled joint's multiplier or offset");
    leaves_[a.s] = std::sin(ex_to<GiNaC::numeric>(angle).to_double());
    leaves_[a.c] = std::cos(ex_to<GiNaC::numeric>(angle).to_double());
  }
  for (const std::size_t i : order_) node_values_[i] = value(dag_.nodes_[i].definition);
  std::vector<double> out;
  out.reserve(outputs_.size());
  for (const ex& e : outputs_) out.push_back(value(e));
  return out;
}

}  // namespace eomgen::symbolic
