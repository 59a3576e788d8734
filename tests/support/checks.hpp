// Comparison helpers for the tests.
#pragma once

#include <doctest/doctest.h>

#include <Eigen/Dense>

namespace eomgen::testing {

/// ||a - b|| / max(||b||, floor): a relative error that stays meaningful when b is near zero.
template <class A, class B> double rel_error(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double floor = 1.0) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

}  // namespace eomgen::testing

#define CHECK_CLOSE(a, b, tol) CHECK(::eomgen::testing::rel_error((a), (b)) < (tol))
