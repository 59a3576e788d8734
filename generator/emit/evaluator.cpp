#include "emit/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "emit/code_printer.hpp"

namespace eomgen::emit {

using GiNaC::ex;

Evaluator::Evaluator(const ir::Routine& routine, const std::vector<GiNaC::symbol>& inputs) : inputs_(inputs.size()) {
  for (const GiNaC::symbol& s : inputs) slot_of_[s] = slot();
  for (const ir::Assignment& a : routine.assignments) slot_of_[a.target] = compile(a.value);
  for (const ir::Output& o : routine.outputs)
    for (unsigned r = 0; r < o.rows; ++r)
      for (unsigned k = 0; k < o.cols; ++k) outputs_.push_back(compile(o.symmetric && k < r ? o.at(k, r) : o.at(r, k)));
  slot_of_.clear();
}

int Evaluator::slot() {
  values_.push_back(0);
  return static_cast<int>(values_.size()) - 1;
}

int Evaluator::constant(double value) {
  const int s = slot();
  values_[static_cast<std::size_t>(s)] = value;
  return s;
}

int Evaluator::emit(Op op, int a, int b) {
  const int target = slot();
  code_.push_back({op, target, a, b});
  return target;
}

/// The slot that holds e's value once the code so far has run.
int Evaluator::compile(const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) {
    if (const auto it = slot_of_.find(e); it != slot_of_.end()) return it->second;
    if (GiNaC::is_a<GiNaC::symbol>(e))
      throw std::logic_error("emit::Evaluator: the symbol " + GiNaC::ex_to<GiNaC::symbol>(e).get_name() +
                             " is neither an input nor an earlier assignment");
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (!n.is_real()) throw std::logic_error("emit::Evaluator: a complex number in a routine");
    return slot_of_[e] = constant(n.to_double());
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const Op op = GiNaC::is_a<GiNaC::add>(e) ? Op::add : Op::mul;
    const std::vector<ex> operands = ordered_operands(e);
    int acc = compile(operands[0]);
    for (std::size_t k = 1; k < operands.size(); ++k) acc = emit(op, acc, compile(operands[k]));
    return acc;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex& exponent = e.op(1);
    const int base = compile(e.op(0));
    if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(exponent);
      // x^k by squaring and multiplying, x^(k/2) through one square root, 1/x^k by one division.
      if (n.is_integer() || (2 * n).is_integer()) {
        const GiNaC::numeric magnitude = GiNaC::abs(n);
        long whole = (magnitude.is_integer() ? magnitude : magnitude - GiNaC::numeric(1, 2)).to_long();
        int result = magnitude.is_integer() ? -1 : emit(Op::sqrt, base), power = base;
        for (; whole > 0; whole >>= 1) {
          if (whole & 1) result = result < 0 ? power : emit(Op::mul, result, power);
          if (whole > 1) power = emit(Op::square, power);
        }
        if (result < 0) result = constant(1);
        return n.is_negative() ? emit(Op::div, constant(1), result) : result;
      }
    }
    return emit(Op::pow, base, compile(exponent));
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const int a = compile(e.op(0));
    if (GiNaC::is_the_function<GiNaC::sin_SERIAL>(e)) return emit(Op::sin, a);
    if (GiNaC::is_the_function<GiNaC::cos_SERIAL>(e)) return emit(Op::cos, a);
    if (GiNaC::is_the_function<GiNaC::abs_SERIAL>(e)) return emit(Op::abs, a);
    if (GiNaC::is_the_function<GiNaC::csgn_SERIAL>(e)) return emit(Op::sign, a);
    throw std::logic_error("emit::Evaluator: the function " + GiNaC::ex_to<GiNaC::function>(e).get_name() +
                           " is not one the emitters emit");
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) return constant(GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double());
  throw std::logic_error("emit::Evaluator: an expression the emitters do not emit");
}

std::vector<ex> Evaluator::ordered_operands(const ex& e) const {
  const CodePrinter printer({});
  std::vector<std::pair<std::string, ex>> keyed;
  for (std::size_t k = 0; k < e.nops(); ++k) keyed.emplace_back(printer.print(e.op(k)), e.op(k));
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ex> out;
  for (auto& [text, operand] : keyed) out.push_back(operand);
  return out;
}

void Evaluator::evaluate(const double* inputs, double* outputs) {
  double* v = values_.data();
  for (std::size_t k = 0; k < inputs_; ++k) v[k] = inputs[k];
  for (const Instruction& i : code_) {
    const double a = v[i.a];
    switch (i.op) {
      case Op::add: v[i.target] = a + v[i.b]; break;
      case Op::mul: v[i.target] = a * v[i.b]; break;
      case Op::div: v[i.target] = a / v[i.b]; break;
      case Op::square: v[i.target] = a * a; break;
      case Op::sin: v[i.target] = std::sin(a); break;
      case Op::cos: v[i.target] = std::cos(a); break;
      case Op::sqrt: v[i.target] = std::sqrt(a); break;
      case Op::abs: v[i.target] = std::abs(a); break;
      case Op::sign: v[i.target] = static_cast<double>((a > 0) - (a < 0)); break;
      case Op::pow: v[i.target] = std::pow(a, v[i.b]); break;
    }
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k) outputs[k] = v[outputs_[k]];
}

std::vector<double> Evaluator::evaluate(const std::vector<double>& inputs) {
  if (inputs.size() != inputs_)
    throw std::logic_error("emit::Evaluator: " + std::to_string(inputs.size()) + " inputs, expected " + std::to_string(inputs_));
  std::vector<double> out(outputs_.size());
  evaluate(inputs.data(), out.data());
  return out;
}

}  // namespace eomgen::emit
