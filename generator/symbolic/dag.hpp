// The structured form's DAG: every intermediate quantity is a node, a GiNaC symbol bound to a
// small definition over earlier nodes and leaves, and all calculus is done on the DAG without
// ever expanding it (docs/architecture.md, "Symbolic: the structured form").
//
// Leaves: the variables (each joint's q, qd, qdd), the trigonometric leaves s_i = sin(q_i) and
// c_i = cos(q_i) of revolute joints, and the model's parameters (constants here). Nodes are
// hash-consed (the same definition gives the same node) and folded at creation: a number, a leaf
// or a number times a symbol is returned as it is, so zeros and ones of a numeric model never
// become nodes. Node indices are creation order, which is a topological order.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace eomgen::symbolic {

/// A set of a DAG's variables (bit 3k + kind for joint k's q, qd, qdd), of any size: three words
/// held in place (64 joints' variables: a small robot's DAG allocates nothing per node, and its
/// operations are those of a std::bitset<192>), all the words on the heap once a bit beyond is set.
class DependencySet {
 public:
  void set(std::size_t bit) {
    if (small() && bit < 64 * inline_words) {
      small_[bit / 64] |= std::uint64_t{1} << (bit % 64);
      return;
    }
    make_large(bit / 64 + 1);
    large_[bit / 64] |= std::uint64_t{1} << (bit % 64);
  }
  bool test(std::size_t bit) const { return bit / 64 < words() && ((data()[bit / 64] >> (bit % 64)) & 1U); }
  bool any() const {
    if (small()) return (small_[0] | small_[1] | small_[2]) != 0;
    for (const std::uint64_t w : large_)
      if (w != 0) return true;
    return false;
  }
  bool none() const { return !any(); }
  std::size_t count() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < words(); ++i) n += static_cast<std::size_t>(__builtin_popcountll(data()[i]));
    return n;
  }
  DependencySet& operator|=(const DependencySet& o) {
    if (small() && o.small()) {
      for (std::size_t i = 0; i < inline_words; ++i) small_[i] |= o.small_[i];
      return *this;
    }
    make_large(o.words());
    for (std::size_t i = 0; i < o.words(); ++i) large_[i] |= o.data()[i];
    return *this;
  }
  DependencySet& operator&=(const DependencySet& o) {
    if (small() && o.small()) {
      for (std::size_t i = 0; i < inline_words; ++i) small_[i] &= o.small_[i];
      return *this;
    }
    std::uint64_t* w = small() ? small_.data() : large_.data();
    for (std::size_t i = 0; i < words(); ++i) w[i] &= i < o.words() ? o.data()[i] : 0;
    return *this;
  }
  friend DependencySet operator&(DependencySet a, const DependencySet& b) { return a &= b; }
  friend DependencySet operator|(DependencySet a, const DependencySet& b) { return a |= b; }

 private:
  static constexpr std::size_t inline_words = 3;
  bool small() const { return large_.empty(); }
  std::size_t words() const { return small() ? inline_words : large_.size(); }
  const std::uint64_t* data() const { return small() ? small_.data() : large_.data(); }
  void make_large(std::size_t words) {
    if (small()) large_.assign(small_.begin(), small_.end());
    if (large_.size() < words) large_.resize(words, 0);
  }
  std::array<std::uint64_t, inline_words> small_{};
  std::vector<std::uint64_t> large_;  // empty while the set is small_
};

class Dag {
 public:
  using Dependencies = DependencySet;

  /// Names the DAG's own symbols so that none is one of `taken` (a description's parameters and
  /// coordinates): nodes t0, t1, ... and leaves s1, c1 by default, another letter for each kind
  /// that one of `taken` has the form of (u0, u1, ... where a parameter is t3), so that a printout
  /// never shows two symbols under one name. Before the first add_joint() or node().
  void avoid_names(const std::set<std::string>& taken);
  /// The letter of the DAG's intermediate quantities ("t" unless avoid_names() chose another),
  /// for the routines' temporaries too.
  const std::string& node_letter() const { return node_letter_; }
  /// Registers joint k's variables (in joint order). With `trig` (a revolute joint) it gets the
  /// leaves s_k = sin(q), c_k = cos(q); `index` names them (s1, c1 for index "1").
  void add_joint(const GiNaC::symbol& q, const GiNaC::symbol& qd, const GiNaC::symbol& qdd, bool trig,
                 const std::string& index);
  int joints() const { return static_cast<int>(joints_.size()); }
  /// Registers the angle of a joint coupled to joint k (a mimic, registered with add_joint
  /// already): multiplier q_k + offset, with multiplier and offset constants. sin(q) and cos(q)
  /// of the coupled joint's own symbol q become its leaves s = sin(multiplier q_k + offset) and
  /// c = cos(...), named by `index` (s8, c8 for "8"), whose calculus is the chain rule through
  /// q_k: d s / d q_k = multiplier c.
  void add_coupled_angle(const GiNaC::symbol& q, int k, const GiNaC::ex& multiplier, const GiNaC::ex& offset,
                         const std::string& index);
  struct CoupledAngle {
    int joint;  // k
    GiNaC::symbol q;  // joint k's
    GiNaC::ex multiplier, offset;
    GiNaC::symbol s, c;
    GiNaC::ex angle() const { return multiplier * q + offset; }
  };
  const std::vector<CoupledAngle>& coupled_angles() const { return coupled_; }
  /// The coupled angle whose leaf e is and whether it is the sine, or nullopt.
  std::optional<std::pair<int, bool>> coupled_leaf(const GiNaC::ex& e) const;
  /// sin(q_k) and cos(q_k) of a joint k (0-based) registered with trig leaves.
  const GiNaC::symbol& sin_leaf(int k) const { return *joints_.at(k).s; }
  const GiNaC::symbol& cos_leaf(int k) const { return *joints_.at(k).c; }
  bool has_trig(int k) const { return joints_.at(k).s.has_value(); }
  const GiNaC::symbol& q(int k) const { return joints_.at(k).q; }
  const GiNaC::symbol& qd(int k) const { return joints_.at(k).qd; }
  const GiNaC::symbol& qdd(int k) const { return joints_.at(k).qdd; }

  /// Rewrites sin(q_k), cos(q_k) of the joints registered with trig leaves as those leaves.
  GiNaC::ex to_leaves(const GiNaC::ex& e) const;
  /// A node for `definition` (an expression over leaves and earlier nodes), or the definition
  /// itself if it is a number, a symbol, or a number times a symbol.
  GiNaC::ex node(const GiNaC::ex& definition);
  /// node() of every entry.
  GiNaC::matrix node(const GiNaC::matrix& m);

  /// d e / d x for x a registered variable; memoized per (node, variable), zero at once where a
  /// node does not depend on x.
  GiNaC::ex diff(const GiNaC::ex& e, const GiNaC::symbol& x);
  /// How tangent_program() eliminates and groups lanes.
  struct TangentOptions {
    bool eliminate = true;  // false: plain forward mode
    /// Also eliminate vertices estimated to cost up to this many operations more, which can open
    /// larger savings beyond (the estimate does not see what node() folds).
    long slack = 0;
    /// Lanes computed together (4: one multiply-add of four lanes costs one operation), and the
    /// multiple a row's width is rounded up to.
    unsigned group = 1;
    /// Lane 0 is the value at xs = 0, carried with the tangents (ys must be affine in xs: tau in
    /// qdd is M qdd + h, and lane 0 of tau's rows is h). The variables' lanes start at 1.
    bool affine = false;
  };
  /// The forward-mode tangents of ys with respect to xs (registered variables) as rows of lanes,
  /// one lane per variable: row = sum of coefficient * earlier row + coefficients added to lanes.
  /// The DAG's linearized graph (an edge per operand, labelled with the partial derivative) has
  /// its vertices eliminated first wherever that makes the whole cheaper (Griewank and Naumann's
  /// vertex elimination, greedy, the largest estimated saving first): a vertex eliminated joins
  /// each predecessor to each successor by the product of the two labels, computed once, instead
  /// of carrying a tangent row.
  struct TangentProgram {
    struct Row {
      unsigned width = 0;  // lanes 0 .. width-1; the others are zero
      std::vector<std::pair<GiNaC::ex, int>> terms;  // coefficient times an earlier row
      std::vector<std::pair<GiNaC::ex, unsigned>> lanes;  // coefficient added to one lane
    };
    std::vector<unsigned> lane;  // xs[k]'s lane: joint order, a joint's velocity before its position
    std::vector<Row> rows;       // in order: a row's terms are earlier rows
    std::vector<int> outputs;    // ys[r]'s row; -1 where ys[r] depends on none of xs
    /// Only the first lanes[r] lanes of ys[r]'s row kept (rounded up to whole groups): each row
    /// narrowed to the lanes some output needs through it, and the rows no output needs dropped.
    /// M from tau's rows needs M(r, k) for r <= k only, a prefix of tau_k's lanes.
    void narrow(const std::vector<unsigned>& lanes, unsigned group);
  };
  TangentProgram tangent_program(const std::vector<GiNaC::ex>& ys, const std::vector<GiNaC::symbol>& xs,
                                 const TangentOptions& options);
  /// The Jacobian d ys[r] / d xs[k]: tangent_program()'s rows, lane by lane, as nodes. With
  /// `eliminate` false it is forward mode, the same nodes as diff().
  std::vector<std::vector<GiNaC::ex>> jacobian(const std::vector<GiNaC::ex>& ys, const std::vector<GiNaC::symbol>& xs,
                                               const TangentOptions& options);
  /// d e / d t = sum_k (d e / d q_k) qd_k + (d e / d qd_k) qdd_k, forward over the DAG, memoized.
  /// e must not depend on an acceleration.
  GiNaC::ex time_derivative(const GiNaC::ex& e);
  /// The gradient of the scalar y with respect to each of xs (registered variables) by one
  /// reverse sweep over y's DAG: a constant times the size of that DAG.
  std::vector<GiNaC::ex> gradient(const GiNaC::ex& y, const std::vector<GiNaC::symbol>& xs);
  /// The expressions with variables replaced by the given values (a number or another leaf),
  /// node by node; nodes that depend on none of them stay as they are.
  std::vector<GiNaC::ex> substitute(const std::vector<GiNaC::ex>& es, const GiNaC::exmap& values);

  /// e with every node replaced by its definition, recursively, and the trig leaves by sin and
  /// cos: an expression over the variables and parameters (for small robots and tests only).
  GiNaC::ex inline_all(const GiNaC::ex& e) const;

  /// The nodes e depends on, in index order (a topological order).
  std::vector<std::size_t> reachable(const std::vector<GiNaC::ex>& es) const;
  std::size_t size() const { return nodes_.size(); }
  bool is_node(const GiNaC::ex& e) const;
  std::size_t index(const GiNaC::ex& node_symbol) const;
  const GiNaC::symbol& symbol(std::size_t i) const { return nodes_[i].symbol; }
  const GiNaC::ex& definition(std::size_t i) const { return nodes_[i].definition; }
  /// symbols_of(definition(i)), kept from when the node was made.
  const std::vector<GiNaC::ex>& operands(std::size_t i) const { return nodes_[i].operands; }
  /// The trigonometric leaf's joint and whether it is the sine, or nullopt.
  std::optional<std::pair<int, bool>> trig_leaf(const GiNaC::ex& e) const;
  Dependencies dependencies(const GiNaC::ex& e) const;
  /// The symbols of e, each once, in an order that does not depend on GiNaC's hash order (nodes
  /// by index, then leaves by joint and kind, then other symbols by name), so that the DAG is built
  /// the same way on every run.
  std::vector<GiNaC::ex> symbols_of(const GiNaC::ex& e) const;

  /// Numeric evaluation of many expressions at many points: the needed nodes once, in order.
  class Evaluator {
   public:
    Evaluator(const Dag& dag, const std::vector<GiNaC::ex>& outputs);
    /// `values`: every variable and parameter the outputs use (sin and cos leaves are computed).
    std::vector<double> operator()(const GiNaC::exmap& values) const;

   private:
    double value(const GiNaC::ex& e) const;
    const Dag& dag_;
    std::vector<GiNaC::ex> outputs_;
    std::vector<std::size_t> order_;
    mutable std::vector<double> node_values_;
    mutable std::map<GiNaC::ex, double, GiNaC::ex_is_less> leaves_;
  };

 private:
  struct Joint {
    GiNaC::symbol q, qd, qdd;
    std::optional<GiNaC::symbol> s, c;
  };
  struct Node {
    GiNaC::symbol symbol;
    GiNaC::ex definition;
    Dependencies depends;
    std::vector<GiNaC::ex> operands;  // the nodes and leaves of the definition, each once
  };
  struct Leaf {
    int joint = 0;
    int kind = 0;  // 0 q, 1 qd, 2 qdd, 3 sin q, 4 cos q, 5 and 6 sin and cos of coupled angle `angle` of q
    int angle = -1;
  };
  const Leaf* leaf(const GiNaC::ex& e) const;

  /// A sum with two or more terms of one coefficient's magnitude c (not 1) as c times their
  /// sum, a node: 0.43 a - 0.43 b + d is 0.43 t + d, t = a - b, one multiplication for several.
  GiNaC::ex common_coefficients(const GiNaC::ex& e);
  /// A sum with a symbol common to two or more terms as that symbol times their sum, a node,
  /// greedily (the symbol most terms share first): c2 a + c2 b + d is c2 t + d, t = a + b.
  GiNaC::ex common_factors(const GiNaC::ex& e);
  /// A symbol's text in the DAG's keys, one per symbol: a node's or a sine's or cosine's leaf's
  /// name (t12, s3, c3); any other symbol's name, marked ('t3) where it looks like one of those,
  /// so that a description may name a parameter or a coordinate t3, s1 or c2.
  std::string symbol_key(const GiNaC::symbol& s) const;
  /// canonical_text() with symbol_key(): the key of a definition.
  std::string key_text(const GiNaC::ex& e) const;
  /// e with every sum that is a factor of a product (or the base of a power) made a node of its
  /// own, so that the same sum inside two definitions is computed once.
  GiNaC::ex shared_factors(const GiNaC::ex& e);
  GiNaC::ex diff_symbol(const GiNaC::ex& s, const GiNaC::symbol& x, int variable);
  GiNaC::ex time_derivative_symbol(const GiNaC::ex& s);
  int variable(const GiNaC::symbol& x) const;

  std::vector<Joint> joints_;
  std::vector<CoupledAngle> coupled_;
  // Looked up only, never iterated: hashed (GiNaC's hash of a symbol is its serial number).
  std::unordered_map<GiNaC::ex, Leaf> leaves_;
  std::vector<Node> nodes_;
  std::unordered_map<GiNaC::ex, std::size_t> by_symbol_;
  std::map<std::string, std::size_t> by_definition_;  // key_text() of a definition -> node
  std::string node_letter_ = "t", sin_letter_ = "s", cos_letter_ = "c";  // avoid_names()
  std::map<std::pair<std::size_t, int>, GiNaC::ex> diff_memo_;
  std::map<std::size_t, GiNaC::ex> time_derivative_memo_;
  GiNaC::exmap trig_to_leaves_;
};

}  // namespace eomgen::symbolic
