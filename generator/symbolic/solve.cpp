#include "symbolic/solve.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

/// M = L D L^T on the DAG, the structural zeros of M folding away: L unit lower triangular (below
/// the diagonal here), D diagonal (its inverse).
struct Ldlt {
  matrix L, D_inv;
};

/// The LDL^T of M as nodes; nothing when a pivot folds to zero.
std::optional<Ldlt> factor_ldlt(Dag& dag, const matrix& M) {
  const unsigned n = M.rows();
  matrix L(n, n), D_inv(n, 1);
  std::vector<ex> D(n);
  for (unsigned j = 0; j < n; ++j) {
    ex d = M(j, j);
    for (unsigned k = 0; k < j; ++k) d -= L(j, k) * L(j, k) * D[k];
    D[j] = dag.node(d);
    if (D[j].is_zero()) return std::nullopt;
    D_inv(j, 0) = dag.node(1 / D[j]);
    for (unsigned i = j + 1; i < n; ++i) {
      ex a = M(i, j);
      for (unsigned k = 0; k < j; ++k) a -= L(i, k) * L(j, k) * D[k];
      L(i, j) = dag.node(dag.node(a) * D_inv(j, 0));
    }
  }
  return Ldlt{L, D_inv};
}

}  // namespace

std::optional<matrix> solve_ldlt(Dag& dag, const matrix& M, const matrix& b) {
  const unsigned n = M.rows();
  const std::optional<Ldlt> f = factor_ldlt(dag, M);
  if (!f) return std::nullopt;
  const matrix &L = f->L, &D_inv = f->D_inv;
  matrix z(n, 1), x(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    ex s = b(i, 0);
    for (unsigned k = 0; k < i; ++k) s -= L(i, k) * z(k, 0);
    z(i, 0) = dag.node(s);
  }
  for (unsigned ii = n; ii-- > 0;) {
    ex s = z(ii, 0) * D_inv(ii, 0);
    for (unsigned k = ii + 1; k < n; ++k) s -= L(k, ii) * x(k, 0);
    x(ii, 0) = dag.node(s);
  }
  return x;
}

std::optional<std::vector<int>> solve_rows(Dag& dag, const matrix& M, const std::vector<int>& b,
                                           std::vector<Dag::TangentProgram::Row>& rows, bool reversed) {
  const unsigned n = M.rows();
  const auto at = [&](unsigned i) { return reversed ? n - 1 - i : i; };
  matrix P(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned k = 0; k < n; ++k) P(r, k) = M(at(r), at(k));
  const std::optional<Ldlt> f = factor_ldlt(dag, P);
  if (!f) return std::nullopt;
  // A row sum of terms (coefficient, row), as wide as the widest; -1 if it has none.
  const auto add_row = [&](const std::vector<std::pair<ex, int>>& terms) {
    Dag::TangentProgram::Row row;
    for (const auto& [c, source] : terms) {
      if (source < 0 || c.is_zero()) continue;
      row.terms.push_back({c, source});
      row.width = std::max(row.width, rows[static_cast<std::size_t>(source)].width);
    }
    if (row.terms.empty()) return -1;
    rows.push_back(std::move(row));
    return static_cast<int>(rows.size()) - 1;
  };
  std::vector<int> z(n, -1), x(n, -1);
  for (unsigned i = 0; i < n; ++i) {
    std::vector<std::pair<ex, int>> terms{{-1, b[at(i)]}};
    for (unsigned k = 0; k < i; ++k) terms.push_back({-f->L(i, k), z[k]});
    z[i] = add_row(terms);
  }
  for (unsigned ii = n; ii-- > 0;) {
    std::vector<std::pair<ex, int>> terms{{f->D_inv(ii, 0), z[ii]}};
    for (unsigned k = ii + 1; k < n; ++k) terms.push_back({-f->L(k, ii), x[k]});
    x[ii] = add_row(terms);
  }
  std::vector<int> out(n);
  for (unsigned i = 0; i < n; ++i) out[at(i)] = x[i];
  return out;
}

// A tree: the LDL^T of M with the joints in reverse order is Featherstone's LTL factorization
// M = L^T D L. In depth-first order every joint comes after its ancestors, so eliminating from the
// last joint up has no fill-in: M_ij is zero for joints on different branches, and so is every
// factor entry between them.
std::optional<matrix> solve_tree(Dag& dag, const matrix& M, const matrix& b) {
  const unsigned n = M.rows();
  matrix M_rev(n, n), b_rev(n, 1);
  for (unsigned r = 0; r < n; ++r) {
    b_rev(r, 0) = b(n - 1 - r, 0);
    for (unsigned k = 0; k < n; ++k) M_rev(r, k) = M(n - 1 - r, n - 1 - k);
  }
  const std::optional<matrix> x_rev = solve_ldlt(dag, M_rev, b_rev);
  if (!x_rev) return std::nullopt;
  matrix x(n, 1);
  for (unsigned r = 0; r < n; ++r) x(r, 0) = (*x_rev)(n - 1 - r, 0);
  return x;
}

std::vector<int> singular_pivots(const Dag& dag, const std::vector<ex>& M_entries, unsigned n,
                                 const model::Model& model, const GiNaC::exmap& values) {
  const Dag::Evaluator evaluate(dag, M_entries);
  const double range = 3.0;
  std::mt19937 rng(1913);
  std::uniform_real_distribution<double> angle(-range, range);
  // Each pivot against the size of the terms its diagonal entry sums, not against M's largest
  // entry: a joint near the tip of a chain with a link 1e30 m long has a pivot some 1e-60 of
  // M_11 that is as well determined as any; one that vanishes is rounding noise of its own terms.
  const std::vector<double> scale = model::dynamics_scale(model, values, range).inertia;
  if (scale.size() != n) throw std::logic_error("singular_pivots: M is not nv x nv");
  std::vector<int> count(n, 0);
  const int samples = 3;
  for (int s = 0; s < samples; ++s) {
    GiNaC::exmap at = values;
    for (const auto& j : model.joints) at[j.q] = angle(rng);
    const std::vector<double> m = evaluate(at);
    std::vector<double> A(m), D(n, 0.0);
    // A semi-definite LDL^T: a vanishing pivot's column is dropped (M is positive semi-definite,
    // so that column of the Schur complement vanishes with it).
    for (unsigned j = 0; j < n; ++j) {
      D[j] = A[j * n + j];
      if (!(std::abs(D[j]) > 1e-12 * scale[j])) {
        ++count[j];
        continue;
      }
      for (unsigned i = j + 1; i < n; ++i)
        for (unsigned k = j + 1; k <= i; ++k) A[i * n + k] -= A[i * n + j] * A[k * n + j] / D[j];
    }
  }
  std::vector<int> out;
  for (unsigned j = 0; j < n; ++j)
    if (count[j] == samples) out.push_back(static_cast<int>(j));
  return out;
}

}  // namespace eomgen::symbolic
