// The linear algebra of the headers' contact functions (templates/cpp/header_support.hpp): the
// tree's L^T D L and its solve, Cholesky and Jacobi's eigenvalues, by the identities that define
// them (M x = b, L L^T = A, A = V diag(w) V^T with V orthogonal). Built with the project's flags
// (support_test.cpp has -march=native, under which Eigen's own large products warn).
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

// As a header has it: inside its namespace, after <Eigen/Core>, <cmath>, <cstring> and <limits>.
namespace support {
#include "../../templates/cpp/header_support.hpp"
}  // namespace support

namespace {

/// A random symmetric positive definite matrix with the sparsity of the tree `parent`: L^T D L
/// with L unit lower triangular, nonzero only on each row's path to the root.
template <int N>
Eigen::Matrix<double, N, N> tree_matrix(const int (&parent)[N], std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), d(0.5, 2);
  Eigen::Matrix<double, N, N> L = Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, N, 1> D;
  for (int k = 0; k < N; ++k) {
    D[k] = d(rng);
    for (int j = parent[k]; j >= 0; j = parent[j]) L(k, j) = u(rng);
  }
  return L.transpose() * D.asDiagonal() * L;
}

}  // namespace

TEST_CASE("the headers' tree_ltdl and tree_solve solve M x = b, touching only the tree's paths; L^-T on columns at once") {
  std::mt19937_64 rng(11);
  // A floating base (a chain of six) with two legs of three, and a fixed-base tree with two roots.
  constexpr int legs[12] = {-1, 0, 1, 2, 3, 4, 5, 6, 7, 5, 9, 10};
  constexpr int forest[5] = {-1, 0, -1, 2, 2};
  constexpr auto leg_paths = support::detail::tree_paths(legs);
  constexpr auto forest_paths = support::detail::tree_paths(forest);
  static_assert(leg_paths.count[11] == 8 && leg_paths.path[11][0] == 10 && leg_paths.path[11][2] == 5, "a leg's path: 10, 9, 5, ..., 0");
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 12, 12> M = tree_matrix(legs, rng);
    Eigen::Matrix<double, 12, 12> H = M;
    // Entries off the paths hold garbage the factorization must not read.
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < i; ++j)
        if (M(i, j) == 0) H(i, j) = std::numeric_limits<double>::quiet_NaN();
    support::detail::tree_ltdl(H, leg_paths);
    Eigen::Matrix<double, 12, 1> b = Eigen::Matrix<double, 12, 1>::Random(), x = b;
    support::detail::tree_solve(H, leg_paths, x);
    CHECK((M * x - b).norm() <= 1e-12 * b.norm());
    // L^-T on 4 columns at once, row-major, equals it column by column; and L^-T then L^-1 D^-1
    // is the solve.
    Eigen::Matrix<double, 12, 4, Eigen::RowMajor> B = Eigen::Matrix<double, 12, 4>::Random(), Y = B;
    support::detail::tree_solve_lt_columns<12, 4>(H, leg_paths, Y);
    for (int c = 0; c < 4; ++c) {
      Eigen::Matrix<double, 12, 1> column = B.col(c);
      support::detail::tree_solve_lt(H, leg_paths, column);
      CHECK((column - Y.col(c)).norm() <= 1e-15 * (1 + column.norm()));
      support::detail::tree_solve_dl(H, leg_paths, column);
      CHECK((M * column - B.col(c)).norm() <= 1e-12 * B.col(c).norm());
    }
    const Eigen::Matrix<double, 5, 5> M5 = tree_matrix(forest, rng);
    Eigen::Matrix<double, 5, 5> H5 = M5;
    support::detail::tree_ltdl(H5, forest_paths);
    Eigen::Matrix<double, 5, 1> y = Eigen::Matrix<double, 5, 1>::Ones();
    support::detail::tree_solve(H5, forest_paths, y);
    CHECK((M5 * y - Eigen::Matrix<double, 5, 1>::Ones()).norm() <= 1e-12);
  }
  // A chain (parent k - 1) is the dense L^T D L: M = L^T D L of the factors it leaves.
  constexpr int chain[4] = {-1, 0, 1, 2};
  constexpr auto chain_paths = support::detail::tree_paths(chain);
  const Eigen::Matrix4d A = Eigen::Matrix4d::Random();
  const Eigen::Matrix4d M = A * A.transpose() + Eigen::Matrix4d::Identity();
  Eigen::Matrix4d H = M;
  support::detail::tree_ltdl(H, chain_paths);
  Eigen::Matrix4d L = H.triangularView<Eigen::StrictlyLower>();
  L.diagonal().setOnes();
  CHECK((L.transpose() * H.diagonal().asDiagonal() * L - M).norm() <= 1e-13 * M.norm());
}

TEST_CASE("the headers' cholesky gives L L^T = A and cholesky_solve A x = b") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 9, 9> A;
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j) A(i, j) = u(rng);
    const Eigen::Matrix<double, 9, 9> M = A * A.transpose() + 1e-3 * Eigen::Matrix<double, 9, 9>::Identity();
    Eigen::Matrix<double, 9, 9> F = M;
    Eigen::Matrix<double, 9, 1> inverse;
    support::detail::cholesky<9>(F, inverse);
    const Eigen::Matrix<double, 9, 9> L = F.triangularView<Eigen::Lower>();
    CHECK((L * L.transpose() - M).norm() <= 1e-14 * M.norm());
    CHECK(L.diagonal().minCoeff() > 0);
    Eigen::Matrix<double, 9, 1> b = Eigen::Matrix<double, 9, 1>::Random(), x = b;
    CHECK((inverse - F.diagonal().cwiseInverse()).norm() <= 1e-15 * inverse.norm());
    support::detail::cholesky_solve<9>(F, inverse, x);
    CHECK((M * x - b).norm() <= 1e-9 * b.norm());
  }
}

TEST_CASE("the headers' symmetric_eigen: A = V diag(w) V^T with V orthogonal; rank-deficient and diagonal A") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 30; ++trial) {
    // Full rank, rank 3 (a tip that moves in three directions only) and an already diagonal one.
    const int rank = trial % 3 == 0 ? 3 : 6;
    Eigen::Matrix<double, 6, 6> B = Eigen::Matrix<double, 6, 6>::Zero();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < rank; ++j) B(i, j) = u(rng);
    Eigen::Matrix<double, 6, 6> A = trial % 5 == 4 ? Eigen::Matrix<double, 6, 6>(B.diagonal().cwiseAbs().asDiagonal()) : B * B.transpose();
    const Eigen::Matrix<double, 6, 6> A0 = A;
    Eigen::Matrix<double, 6, 6> V;
    Eigen::Matrix<double, 6, 1> w;
    support::detail::symmetric_eigen<6>(A, V, w);
    CHECK((V * w.asDiagonal() * V.transpose() - A0).norm() <= 1e-14 * (1 + A0.norm()));
    CHECK((V.transpose() * V - Eigen::Matrix<double, 6, 6>::Identity()).norm() <= 1e-14);
    // Rank 3: three eigenvalues at roundoff, the others not.
    Eigen::Matrix<double, 6, 1> sorted = w.cwiseAbs();
    std::sort(sorted.data(), sorted.data() + 6);
    if (rank == 3) CHECK((sorted[2] <= 1e-14 * A0.norm() && sorted[3] > 1e-6 * A0.norm()));
  }
}
