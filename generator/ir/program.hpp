// A routine lowered to the order in which every language writes it: the IR's last passes, so that
// C++, C, Python and MATLAB get the same schedule.
// - The values of the Params alone that it reads (ir/prepared.hpp) come first, before anything
//   reads them.
// - Sine and cosine batching: the sines and cosines come first (make_routine); a joint's sine and
//   cosine of one angle are a pair, and the pairs are one batch, computed side by side (the C++
//   header's detail::sin_cos, NumPy's and MATLAB's sin and cos of a vector); a lone sine or cosine
//   is an assignment of its own.
// - Store interleaving: in a routine of over `interleave_above` operations, each output entry (and
//   each tangent row) is written as soon as the last assignment it reads is made, not all at the
//   end, so that the temporaries live no longer than they are needed (clang++ kept hundreds of
//   them live in the iiwa's derivatives: 770 ns, 322 written as they are ready). A small
//   routine's entries stay at the end, where the stores of its result are together (its
//   mass_matrix was 2-7% slower interleaved). Entries that read no assignment come first.
#pragma once

#include <cstddef>
#include <tuple>
#include <vector>

#include "ir/routine.hpp"

namespace eomgen::ir {

struct Statement {
  enum class Kind {
    sin_cos,    // the batch: for each of `pairs`, assignment k (a sine) and k + 1 (the cosine of its angle)
    assign,     // assignment `index`
    store,      // output `output`'s entry (r, k) = its expression (a symmetric output's r <= k)
    row,        // tangent row `index` (Rows::rows)
    row_entry,  // Rows::entries[index]: an output entry that is that row's lane (plus its expression)
    value,      // Routine::prepared[index], a value of the Params alone: computed here from the Params, or read
  };
  explicit Statement(Kind what, std::size_t at = 0) : kind(what), index(at) {}
  Kind kind;
  std::size_t index = 0;
  std::size_t output = 0;
  unsigned r = 0, k = 0;
  std::vector<std::size_t> pairs;
};

struct Program {
  std::vector<Statement> statements;
  /// The symmetric outputs' entries below the diagonal, (output, r, k) with r > k, each a copy of
  /// (k, r), written after the statements; only those whose upper entry is not zero.
  std::vector<std::tuple<std::size_t, unsigned, unsigned>> mirrors;
};

inline constexpr int interleave_above = 2000;

/// The statements of `r` in the order every language writes them (see above).
Program lower(const Routine& r);

}  // namespace eomgen::ir
