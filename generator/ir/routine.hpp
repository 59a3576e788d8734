// The IR between the structured form and the emitters: a routine is its outputs and an ordered
// list of assignments (temporary, expression) that computes them; no target-language text. The
// DAG already is the common-subexpression elimination: a routine takes the nodes reachable from
// its outputs, numbers them by a fixed walk (outputs row-major, each in post-order), and inlines
// the nodes used once where that keeps an expression small.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

#include "ir/signature.hpp"
#include "symbolic/dag.hpp"
#include "symbolic/schedules.hpp"

namespace eomgen::ir {

/// Floating-point operations, as a compiler would do them without fusing.
struct OpCount {
  int add = 0;   // additions and subtractions
  int mul = 0;   // multiplications (a negation is free: it folds into an addition)
  int div = 0;
  int trig = 0;  // sin and cos (a joint's pair counts two)
  int trig_pairs = 0;  // of trig: sin and cos of one angle, computed together (one sincos call)
  int sqrt = 0;
  int other = 0; // sign, pow, ...
  int rows = 0;  // multiply-adds (or additions) of four lanes of a tangent row at once
  int total() const { return add + mul + div + trig + sqrt + other + rows; }
  OpCount& operator+=(const OpCount& o);
  std::string text() const;  // "123 add, 140 mul, 2 div, 6 sin/cos pairs, 1 sin or cos"
};
OpCount count_ops(const GiNaC::ex& e);

struct Assignment {
  GiNaC::symbol target;  // s1, c1 (the sine and cosine of joint 1), t0, t1, ...
  GiNaC::ex value;       // over the inputs and earlier targets
};

struct Output {
  std::string name;
  unsigned rows = 1, cols = 1;
  std::vector<GiNaC::ex> entries;  // row-major; for a symmetric output, only r <= k is used
  bool symmetric = false;
  GiNaC::ex& at(unsigned r, unsigned k) { return entries[r * cols + k]; }
  const GiNaC::ex& at(unsigned r, unsigned k) const { return entries[r * cols + k]; }
};

Output matrix_output(const std::string& name, const GiNaC::matrix& m, bool symmetric = false);
Output scalar_output(const std::string& name, const GiNaC::ex& e);

/// A routine's tangent rows (symbolic::Dag::TangentProgram): each a row of lanes, computed whole
/// from earlier rows and coefficients over the routine's inputs and targets; an output entry can
/// be one lane of a row.
using Rows = symbolic::TangentRows;

struct Routine {
  std::string name;
  /// What it takes and returns, for a function of the generated header (ir/signature.hpp:
  /// the table's, or the regressor's); null for the others (the structured form's printout).
  const Signature* signature = nullptr;
  std::string schedule;  // how its outputs were derived, when there were alternatives ("Newton-Euler")
  std::vector<Assignment> assignments;
  std::vector<Output> outputs;  // over the inputs and the targets
  Rows rows;
  /// The values of the Params alone that it reads (ir/prepared.hpp), in the order they are
  /// computed: a function given a Prepared reads them, one given Params computes them first.
  std::vector<Assignment> prepared;
  /// The operations of the assignments and of every output entry computed (a symmetric
  /// output's upper triangle): a call's, with the Params' values prepared.
  OpCount ops() const;
  /// The operations of `prepared`: what a call given the Params themselves adds.
  OpCount prepared_ops() const;
};

struct RoutineOptions {
  /// Inline a node used once when its definition has at most this many operations.
  int inline_max_ops = 4;
  /// Keep a sum used once a temporary where inlining it into a product would multiply it out at a
  /// cost (0.43 (a - b) as 0.43 a - 0.43 b): fewer operations, for code; false for a printout,
  /// where fewer intermediates read better.
  bool fewest_operations = true;
};

/// The routine computing `outputs` (expressions over the DAG's nodes and leaves).
Routine make_routine(const symbolic::Dag& dag, const std::string& name, std::vector<Output> outputs,
                     const RoutineOptions& options = {});
/// The same with tangent rows, whose coefficients are computed as the outputs' entries are.
Routine make_routine(const symbolic::Dag& dag, const std::string& name, std::vector<Output> outputs, Rows rows,
                     const RoutineOptions& options = {});

/// A number times a symbol that two or more of r's products hold (0.45 b9 t13 and 0.45 b8 t13: the
/// DAG keeps a number times a symbol inline) made a temporary of `fresh` once, so that each
/// product pays one multiplication for it, not two. make_routine does it where it makes the
/// fewest operations.
void share_scaled_factors(Routine& r, const std::function<GiNaC::symbol()>& fresh);

/// The outputs with every assignment substituted back: a check that the routine computes what
/// it was made from (`round trip`), for small routines.
std::vector<GiNaC::ex> inline_routine(const Routine& routine);

}  // namespace eomgen::ir
