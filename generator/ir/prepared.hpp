// The Params' own arithmetic, set apart from the state's: an IR pass every language gets. With
// parameters kept symbolic (--param, a YAML's parameters), a routine computes some quantities from
// the Params alone: a centre of mass from first moments (MX3 / M3), an inertia regrouped over the
// links beyond (D3^2 (M3 + M4 + M5 + M6) + ZZ2), a mass times a length. Those are the same at every
// state. set_apart_parameters() makes each of them a value of the Params (pv0, pv1, ...), shared by
// all routines, and the routine reads the values: the C++ header's Prepared computes them once, when
// the Params are set (prepare(p)), and each function takes it for its Params; given the Params
// themselves, a function computes the values it reads first.
//
// In a sum, terms that differ only in their parameters are gathered first (M3 x + M4 x is
// (M3 + M4) x, one value times x), as numbers would be folded: the per-call operations with a
// Prepared are those of the same description at numeric values, bar the zeros and ones numbers
// can have. Every parameter a routine reads is read through a value (a bare parameter is a value
// of no operations), so that a function body reads the Params nowhere else.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/routine.hpp"
#include "model/model.hpp"

namespace eomgen::ir {

/// The values of the Params alone that the routines read, in the order they were found; each is
/// over the parameters and earlier values.
struct ParameterValues {
  std::vector<Assignment> values;  // pv0 = ..., pv1 = ...
  /// The value computing e (made when new): one per distinct expression.
  GiNaC::symbol value_of(const GiNaC::ex& e);
  bool is_value(const GiNaC::ex& s) const { return index.count(s) > 0; }
  /// Its place in `values`; std::out_of_range for a symbol that is no value.
  std::size_t index_of(const GiNaC::ex& value) const;
  /// Operations of them all: what prepare() does once.
  OpCount ops() const;
  /// Renames the values pv0, pv1, ... in an order that is the same every run (each after those
  /// it reads), in themselves and in `routines`.
  void renumber(std::vector<Routine>& routines);

 private:
  std::unordered_map<GiNaC::ex, std::size_t> by_expression, index;
};

/// Sets apart, in each routine, what depends on `model`'s parameters alone (see above): the
/// routines then read values of `values`, each routine's in its Routine::prepared. A model
/// without parameters is left as it is.
void set_apart_parameters(std::vector<Routine>& routines, const model::Model& model, ParameterValues& values);

}  // namespace eomgen::ir
