// A routine of the IR evaluated with doubles: a back-end beside the printers, which computes what
// the emitted code computes without compiling it. The routine's assignments and outputs are
// translated once into a flat list of operations on a table of values (the inputs, the numbers,
// then one slot per operation's result), so an evaluation is a loop of plain arithmetic, no GiNaC
// in it. Sums and products are taken in the order of their operands' C++ text (CodePrinter), not
// GiNaC's hash order, so the same routine gives the same bits on every run. For the report's
// simulation (emit/report.hpp) and for tests that check the emitted routines against the runtime.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <vector>

#include "ir/routine.hpp"

namespace eomgen::emit {

class Evaluator {
 public:
  /// Translates `routine` over `inputs`, the symbols whose values each call gives, in this order.
  /// A symbol of the routine that is neither an input nor an earlier assignment's target, or an
  /// operation the emitters do not emit (anything but sums, products, powers (a square root is
  /// one), sin, cos, abs, csgn and real numbers), throws std::logic_error: the routine is not
  /// one of eomgen's.
  Evaluator(const ir::Routine& routine, const std::vector<GiNaC::symbol>& inputs);

  /// The number of values evaluate() writes: every output's entries, row-major, one output after
  /// the other (a symmetric output's lower triangle copied from its upper).
  std::size_t size() const { return outputs_.size(); }

  /// The outputs at `inputs` (as many as the constructor's symbols) into `outputs` (size() of
  /// them). Not thread-safe: it works in the evaluator's own table.
  void evaluate(const double* inputs, double* outputs);
  std::vector<double> evaluate(const std::vector<double>& inputs);

 private:
  enum class Op { add, mul, div, square, sin, cos, sqrt, abs, sign, pow };
  struct Instruction {
    Op op;
    int target, a, b;  // b: add, mul, div, pow
  };
  int compile(const GiNaC::ex& e);
  /// e's operands in the order of their C++ text.
  std::vector<GiNaC::ex> ordered_operands(const GiNaC::ex& e) const;
  int slot();
  int constant(double value);
  int emit(Op op, int a, int b = -1);

  std::size_t inputs_ = 0;
  std::vector<double> values_;     // the table: inputs, constants, results
  std::vector<Instruction> code_;  // in order
  std::vector<int> outputs_;       // the slot of each output value
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> slot_of_;  // symbols and numbers, while translating
};

}  // namespace eomgen::emit
