// The headers' support code (templates/cpp/header_support.hpp, which every header carries verbatim)
// on its own, compiled for this machine (-march=native, tests/CMakeLists.txt) so that where it has
// AVX2 the vector paths are the ones proved; elsewhere the per-angle sincos and the generic rows
// are. The sines and cosines of all joint angles at once against std::sin and std::cos: random
// angles, angles next to multiples of pi/2 (where the reduction cancels), the ends of the reduced
// range, and what goes to the C library (beyond 1e5 rad, infinities, NaN). The row kernels, in
// double (four lanes at a time) and in float (the generic loops), against plain loops.
// The contact functions' linear algebra is proved in linear_algebra_test.cpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

// As a header has it: inside its namespace, after <cmath>, <cstddef>, <cstring>, <limits> and
// <type_traits>.
namespace support {
#include "../../templates/cpp/header_support.hpp"
}  // namespace support
// Again as a header compiled without GCC's vector extensions has it (EOMGEN_NO_VECTOR_EXTENSIONS:
// the batches' lanes an array), for the lanes' tests.
#undef EOMGEN_LANE_VECTORS
#define EOMGEN_NO_VECTOR_EXTENSIONS
namespace support_arrays {
#include "../../templates/cpp/header_support.hpp"
}  // namespace support_arrays
#undef EOMGEN_NO_VECTOR_EXTENSIONS

namespace {

/// |a - b| in units of b's last place (ulp of b's magnitude, the smallest normal's below it).
double ulps(double a, double b) {
  const double m = std::max(std::abs(b), std::numeric_limits<double>::min());
  return std::abs(a - b) / (std::nextafter(m, std::numeric_limits<double>::infinity()) - m);
}

/// The worst error in ulp of sin and cos over `angles`, seven at a time (two vectors, the second
/// partly filled), against std::sin and std::cos; NaN where one is NaN and the other not.
double worst_ulps(const std::vector<double>& angles) {
  double worst = 0;
  for (std::size_t at = 0; at + 7 <= angles.size(); at += 7) {
    double x[7], s[7], c[7];
    for (int k = 0; k < 7; ++k) x[k] = angles[at + static_cast<std::size_t>(k)];
    support::detail::sin_cos(x, s, c);
    for (int k = 0; k < 7; ++k) {
      const double rs = std::sin(x[k]), rc = std::cos(x[k]);
      if (std::isnan(rs) || std::isnan(rc)) {
        if (!(std::isnan(s[k]) && std::isnan(c[k]))) return std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      worst = std::max({worst, ulps(s[k], rs), ulps(c[k], rc)});
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("the headers' sin_cos of all angles is within 4 ulp of std::sin and std::cos") {
#if defined(__AVX2__) && !defined(__FAST_MATH__)
  MESSAGE("proving the vector path (AVX2)");
#else
  MESSAGE("this machine has no AVX2: proving the per-angle path");
#endif
  std::mt19937_64 rng(7);
  std::vector<double> angles;
  std::uniform_real_distribution<double> joint(-2 * M_PI, 2 * M_PI), wide(-1e5, 1e5);
  for (int i = 0; i < 700000; ++i) angles.push_back(joint(rng));
  for (int i = 0; i < 700000; ++i) angles.push_back(wide(rng));
  // Next to k pi/2 and to the ends of the reduced range, (k + 1/2) pi/2.
  for (int k = -4000; k <= 4000; ++k)
    for (const double at : {k * M_PI_2, (k + 0.5) * M_PI_2})
      for (const double d : {0.0, 1e-15, -1e-15, 1e-9, -1e-9})
        angles.push_back(std::nextafter(at, 0.0) + d);
  angles.insert(angles.end(), {0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e5, -1e5, std::nextafter(1e5, 2e5), 2e5, -3e7, 1e300,
                               std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()});
  while (angles.size() % 7 != 0) angles.push_back(0.25);
  const double worst = worst_ulps(angles);
  MESSAGE("worst error: " << worst << " ulp over " << angles.size() << " angles");
  CHECK(worst <= 4);  // NaN fails too
}

TEST_CASE("the headers' sin_cos of one angle and of a float is the C library's") {
  // One angle: the scalar overload (one sincos call); float: each through std::sin and std::cos.
  double s = 0, c = 0;
  support::detail::sin_cos(0.7, s, c);
  CHECK(s == std::sin(0.7));
  CHECK(c == std::cos(0.7));
  float xf[3] = {0.1f, -2.5f, 40.0f}, sf[3], cf[3];
  support::detail::sin_cos(xf, sf, cf);
  for (int k = 0; k < 3; ++k) {
    CHECK(sf[k] == std::sin(xf[k]));
    CHECK(cf[k] == std::cos(xf[k]));
  }
}

namespace {

template <class S, int W>
support::detail::Row<S, W> random_row(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2, 2);
  support::detail::Row<S, W> r;
  for (int k = 0; k < W; ++k) r.v[k] = S(u(rng));
  return r;
}

/// The kernels on rows of S, out of W lanes from in of V, against plain loops: each lane is one
/// product or one multiply-add either way, to within a few ulp where one side fuses the
/// multiply-add and the other does not.
template <class S, int W, int V>
void check_rows() {
  CAPTURE(W);
  CAPTURE(V);
  namespace d = support::detail;
  std::mt19937 rng(5);
  const double tolerance = 4 * std::numeric_limits<S>::epsilon();
  const auto close = [&](const d::Row<S, W>& a, const S (&b)[W]) {
    for (int k = 0; k < W; ++k)
      if (std::abs(double(a.v[k]) - double(b[k])) > tolerance * (1 + std::abs(double(b[k])))) return false;
    return true;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const d::Row<S, V> in = random_row<S, V>(rng);
    const d::Row<S, W> start = random_row<S, W>(rng);
    const S c = S(std::uniform_real_distribution<double>(-3, 3)(rng)), x = S(0.75);
    constexpr int shared = V < W ? V : W, L = W - 1;
    S expected[W];
    d::Row<S, W> out = start;
    d::row_set(out, c, in);
    for (int k = 0; k < W; ++k) expected[k] = k < shared ? c * in.v[k] : S(0);
    CHECK(close(out, expected));
    out = start;
    d::row_add(out, c, in);
    for (int k = 0; k < W; ++k) expected[k] = start.v[k] + (k < shared ? c * in.v[k] : S(0));
    CHECK(close(out, expected));
    out = start;
    d::row_set_lane<L>(out, c, in, x);
    for (int k = 0; k < W; ++k) expected[k] = (k < shared ? c * in.v[k] : S(0)) + (k == L ? x : S(0));
    CHECK(close(out, expected));
    out = start;
    d::row_set_lane<0>(out, c, in, x);
    for (int k = 0; k < W; ++k) expected[k] = (k < shared ? c * in.v[k] : S(0)) + (k == 0 ? x : S(0));
    CHECK(close(out, expected));
    out = start;
    d::row_lane_add<1>(out, x);
    for (int k = 0; k < W; ++k) expected[k] = start.v[k] + (k == 1 ? x : S(0));
    CHECK(close(out, expected));
    out = start;
    d::row_zero(out);
    for (int k = 0; k < W; ++k) expected[k] = S(0);
    CHECK(close(out, expected));
  }
}

}  // namespace

TEST_CASE("the headers' row kernels: out = c in, out += c in, a lane set or added, zero; narrower, wider and equal rows") {
#if defined(__GNUC__) && defined(__AVX__)
  MESSAGE("proving the four-lane vector path (AVX)");
#endif
  // double: the vector kernels (whole groups of four lanes); float: the generic loops.
  check_rows<double, 8, 8>();
  check_rows<double, 8, 4>();
  check_rows<double, 4, 12>();
  check_rows<double, 12, 8>();
  check_rows<float, 8, 8>();
  check_rows<float, 5, 3>();
  check_rows<float, 3, 7>();
}

TEST_CASE("the headers' sign is -1, 0 or 1") {
  CHECK(support::detail::sign(-2.5) == -1.0);
  CHECK(support::detail::sign(0.0) == 0.0);
  CHECK(support::detail::sign(-0.0) == 0.0);
  CHECK(support::detail::sign(3.0f) == 1.0f);
}

namespace {

/// A column-major matrix of T, as the batches' gather and scatter take one (x(r, c), rows()).
template <class T>
struct Columns {
  int n_rows, n_cols;
  std::vector<T> x;
  Columns(int r, int c) : n_rows(r), n_cols(c), x(std::size_t(r) * std::size_t(c), T(-7)) {}
  T& operator()(int r, std::ptrdiff_t c) { return x[std::size_t(c) * std::size_t(n_rows) + std::size_t(r)]; }
  const T& operator()(int r, std::ptrdiff_t c) const { return x[std::size_t(c) * std::size_t(n_rows) + std::size_t(r)]; }
  int rows() const { return n_rows; }
  int cols() const { return n_cols; }
};
/// A fixed column of lanes, as a header's Configuration<Lanes> is to gather.
template <class L, int N>
struct LaneColumn {
  using Scalar = L;
  L v[N];
  L& operator[](int k) { return v[k]; }
  L& operator()(int i, int) { return v[i]; }
  const L& operator()(int i, int) const { return v[i]; }
  static constexpr int rows() { return N; }
  static constexpr int cols() { return 1; }
};

/// Lanes<T, W> (L): each operation and function lane by lane equals T's, bit for bit; gather and
/// scatter move states to lanes and back, the last group's unused lanes filled and never written.
/// The lanes' functions by argument-dependent lookup, in L's namespace (vectors or arrays).
template <class L>
void check_lanes() {
  using T = decltype(L{}.lane(0));
  constexpr int W = L::width;
  static_assert(sizeof(L) == sizeof(T) * W, "a lane group is its W values");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4, 4);
  L a, b;
  for (int l = 0; l < W; ++l) a.set_lane(l, T(u(rng))), b.set_lane(l, T(u(rng)) + T(5));
  b.set_lane(0, T(0.5));
  a.set_lane(W - 1, T(0));  // sign's zero
  const L sum = a + b, difference = a - b, product = a * b, quotient = a / b, negated = -a, scaled = T(3) * a;
  L compound = a;
  compound += b;
  compound *= b;
  compound -= a;
  compound /= b;
  L s, c;
  sin_cos(a, s, c);
  const L root = sqrt(b), magnitude = abs(a), sine = sin(a), cosine = cos(a), signs = sign(a);
  for (int l = 0; l < W; ++l) {
    CAPTURE(l);
    const T x = a.lane(l), y = b.lane(l);
    CHECK(sum.lane(l) == x + y);
    CHECK(difference.lane(l) == x - y);
    CHECK(product.lane(l) == x * y);
    CHECK(quotient.lane(l) == x / y);
    CHECK(negated.lane(l) == -x);
    CHECK(scaled.lane(l) == T(3) * x);
    // One operation a statement, as the lanes take them (no contraction into an FMA).
    T e = x + y;
    e *= y;
    e -= x;
    e /= y;
    CHECK(compound.lane(l) == e);
    CHECK(root.lane(l) == std::sqrt(y));
    CHECK(magnitude.lane(l) == std::abs(x));
    CHECK(sine.lane(l) == std::sin(x));
    CHECK(cosine.lane(l) == std::cos(x));
    CHECK(signs.lane(l) == support::detail::sign(x));
    // The scalar path's sines: one angle's, as a header's function of T takes them.
    T s1[1] = {}, c1[1] = {};
    const T x1[1] = {x};
    support::detail::sin_cos(x1, s1, c1);
    CHECK(s.lane(l) == s1[0]);
    CHECK(c.lane(l) == c1[0]);
  }
  // Gather and scatter at N = 2 W + 1 states: the last group has one state.
  const int n = 2 * W + 1, rows = 3;
  Columns<T> in(rows, n), out(rows, n);
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < rows; ++r) in(r, j) = T(10 * j + r);
  for (std::ptrdiff_t first = 0; first < n; first += W) {
    const int m = support::detail::lanes_used<L>(n - first);
    CHECK(m == (first + W <= n ? W : n - first));
    LaneColumn<L, rows> column;
    gather(column, in, first, m);
    for (int r = 0; r < rows; ++r)
      for (int l = 0; l < W; ++l) CHECK(column[r].lane(l) == in(r, first + (l < m ? l : 0)));
    scatter(out, 0, first, m, column);
  }
  CHECK(out.x == in.x);
}

}  // namespace

TEST_CASE("the batches' lanes, vectors and arrays: arithmetic, sqrt, abs, sin, cos and sign lane by lane as the scalar's; gather and scatter") {
  MESSAGE("lanes of a batch here: " << support::detail::batch_lanes<double> << " doubles, " << support::detail::batch_lanes<float>
                                    << " floats");
  using support::detail::batch_lanes;
  using support::detail::Lanes;
  check_lanes<Lanes<double, batch_lanes<double>>>();
  check_lanes<Lanes<double, 2>>();
  check_lanes<Lanes<double, 4>>();
  check_lanes<Lanes<double, 8>>();
  check_lanes<Lanes<float, batch_lanes<float>>>();
  check_lanes<Lanes<float, 16>>();
  // Without the vector extensions: an array per lane group, lane by lane.
  check_lanes<support_arrays::detail::Lanes<double, 4>>();
  check_lanes<support_arrays::detail::Lanes<double, 3>>();
  check_lanes<support_arrays::detail::Lanes<float, 8>>();
}
