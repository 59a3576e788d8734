// Linear solves on the DAG, straight-line: x = M^-1 b by the LDL^T of M (a chain) or by it with
// the joints in reverse order (a tree: Featherstone's L^T D L, no fill-in), and the same on
// tangent rows; and the joints where M is singular, numerically. Every function that solves by M
// (forward dynamics, its derivatives) takes its candidates from here.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "model/model.hpp"
#include "symbolic/dag.hpp"

namespace eomgen::symbolic {

/// x = M^-1 b by a straight-line LDL^T of M as nodes; nothing when a pivot folds to zero (M is
/// singular for every value of the parameters).
std::optional<GiNaC::matrix> solve_ldlt(Dag& dag, const GiNaC::matrix& M, const GiNaC::matrix& b);

/// x = -M^-1 b for tangent rows b (indices into `rows`, -1 for a zero row): the same
/// substitutions as solve_ldlt on whole rows, appended to `rows`. `reversed`: the joints in
/// reverse order, as solve_tree. Nothing when a pivot folds to zero.
std::optional<std::vector<int>> solve_rows(Dag& dag, const GiNaC::matrix& M, const std::vector<int>& b,
                                           std::vector<Dag::TangentProgram::Row>& rows, bool reversed);

/// x = M^-1 b for a tree: the LDL^T of M with the joints in reverse order.
std::optional<GiNaC::matrix> solve_tree(Dag& dag, const GiNaC::matrix& M, const GiNaC::matrix& b);

/// The joints whose pivot in the LDL^T of M(q) vanishes (below 1e-12 of the size of the terms
/// its diagonal entry sums, model::dynamics_scale) at every one of a few seeded random
/// configurations, for the parameters `values`.
std::vector<int> singular_pivots(const Dag& dag, const std::vector<GiNaC::ex>& M_entries, unsigned n,
                                 const model::Model& model, const GiNaC::exmap& values);

}  // namespace eomgen::symbolic
