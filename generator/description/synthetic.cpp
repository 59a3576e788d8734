#include "description/synthetic.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

namespace eomgen::description {

std::string synthetic_chain_yaml(int n, bool with_prismatic) {
  if (n < 1) throw std::invalid_argument("a chain has at least one joint");
  std::string out = fmt::format(
      "name: chain{}\ndescription: Synthetic {}-joint chain (made-up numbers, for tests and benchmarks)\n"
      "gravity: [0, 0, -9.81]\nkinematics: frames\njoints:\n", n, n);
  const char* chain_axes[] = {"[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"};
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = with_prismatic && i % 5 == 0;
    const double length = 0.30 - 0.2 * (i - 1) / n;  // 0.30 m down to 0.10 m
    const double mass = 3.0 - 2.5 * (i - 1) / n;     // 3 kg down to 0.5 kg
    const double radius = 0.05 - 0.03 * (i - 1) / n;
    out += fmt::format("  - name: joint{}\n    type: {}\n", i, prismatic ? "prismatic" : "revolute");
    out += fmt::format("    origin: {{xyz: [{}, 0, {}], rpy: [{}, {}, 0]}}\n", i == 1 ? 0.0 : 0.02 * (i % 3),
                       i == 1 ? 0.0 : 0.30 - 0.2 * (i - 2) / n, 0.1 * (i % 2), -0.05 * (i % 3));
    out += fmt::format("    axis: {}\n", prismatic ? chain_axes[0] : chain_axes[(i - 1) % 3]);
    out += fmt::format("    link:\n      name: link{}\n      mass: {:.4g}\n      com: [0.01, 0, {:.4g}]\n", i, mass,
                       length / 2);
    out += fmt::format("      inertia: {{cylinder: {{radius: {:.4g}, length: {:.4g}, axis: z}}}}\n", radius, length);
  }
  return out;
}

std::string synthetic_generic_chain_yaml(int n, unsigned seed) {
  if (n < 1) throw std::invalid_argument("a chain has at least one joint");
  std::mt19937 random(seed);  // its sequence is fixed by the standard
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(random()) / 4294967296.0); };
  using Vec = std::array<double, 3>;
  const auto unit = [&] {
    Vec v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    const double r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return r < 0.1 ? Vec{0, 0, 1} : Vec{v[0] / r, v[1] / r, v[2] / r};
  };
  const auto number = [](double x) { return fmt::format("{:.6g}", x); };
  std::string out = fmt::format(
      "name: generic{}\ndescription: Synthetic {}-joint chain with random axes, origins and inertias (made-up numbers, "
      "for benchmarks)\ngravity: [0, 0, -9.81]\nkinematics: frames\njoints:\n", n, n);
  for (int i = 1; i <= n; ++i) {
    const Vec axis = unit();
    out += fmt::format("  - name: joint{}\n    type: revolute\n", i);
    out += fmt::format("    origin: {{xyz: [{}, {}, {}], rpy: [{}, {}, {}]}}\n", number(uniform(-0.05, 0.05)),
                       number(uniform(-0.05, 0.05)), number(i == 1 ? 0.1 : uniform(0.1, 0.3)), number(uniform(-3, 3)),
                       number(uniform(-1.5, 1.5)), number(uniform(-3, 3)));
    out += fmt::format("    axis: [{}, {}, {}]\n", number(axis[0]), number(axis[1]), number(axis[2]));
    // R diag(d) R^T for a rotation R about a random axis by a random angle (Rodrigues).
    const Vec k = unit();
    const double a = uniform(0.2, 3.0), c = std::cos(a), s = std::sin(a);
    double R[3][3];
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) R[r][col] = (r == col ? c : 0) + (1 - c) * k[r] * k[col];
    R[0][1] -= s * k[2], R[0][2] += s * k[1], R[1][0] += s * k[2], R[1][2] -= s * k[0], R[2][0] -= s * k[1], R[2][1] += s * k[0];
    // Principal moments that satisfy the triangle inequality.
    const double d[3] = {uniform(0.012, 0.02), uniform(0.012, 0.02), uniform(0.008, 0.012)};
    double I[3][3];
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) {
        I[r][col] = 0;
        for (int m = 0; m < 3; ++m) I[r][col] += R[r][m] * d[m] * R[col][m];
      }
    out += fmt::format("    link:\n      name: link{}\n      mass: {}\n      com: [{}, {}, {}]\n", i, number(uniform(0.5, 3)),
                       number(uniform(-0.03, 0.03)), number(uniform(-0.03, 0.03)), number(uniform(0.05, 0.15)));
    out += fmt::format("      inertia: {{ixx: {}, iyy: {}, izz: {}, ixy: {}, ixz: {}, iyz: {}}}\n", number(I[0][0]), number(I[1][1]),
                       number(I[2][2]), number(I[0][1]), number(I[0][2]), number(I[1][2]));
  }
  return out;
}

}  // namespace eomgen::description
