// The headers' sines and cosines of all joint angles at once (templates/header.hpp,
// detail::sin_cos on arrays), compiled for this machine (-march=native, tests/CMakeLists.txt) so
// that where it has AVX2 the vector path is the one proved; elsewhere the per-angle sincos is.
// Against std::sin and std::cos: random angles, angles next to multiples of pi/2 (where the
// reduction cancels), the ends of the reduced range, and what goes to the C library (beyond 1e5
// rad, infinities, NaN). Only detail::sin_cos is used here: the robot's functions are
// instantiated in the header's own test, without -march=native.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../../generated/planar_2r.hpp"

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
    planar_2r::detail::sin_cos(x, s, c);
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
  planar_2r::detail::sin_cos(0.7, s, c);
  CHECK(s == std::sin(0.7));
  CHECK(c == std::cos(0.7));
  float xf[3] = {0.1f, -2.5f, 40.0f}, sf[3], cf[3];
  planar_2r::detail::sin_cos(xf, sf, cf);
  for (int k = 0; k < 3; ++k) {
    CHECK(sf[k] == std::sin(xf[k]));
    CHECK(cf[k] == std::cos(xf[k]));
  }
}
