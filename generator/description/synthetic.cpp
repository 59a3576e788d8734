#include "description/synthetic.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace eomgen::description {

std::string synthetic_chain_yaml(int n, bool with_prismatic) {
  if (n < 1) throw std::invalid_argument("a chain has at least one joint");
  std::string out = fmt::format(
      "name: chain{}\ndescription: Synthetic {}-joint chain (made-up numbers, for tests and benchmarks)\n"
      "gravity: [0, 0, -9.81]\nkinematics: frames\njoints:\n", n, n);
  const char* axes[] = {"[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"};
  for (int i = 1; i <= n; ++i) {
    const bool prismatic = with_prismatic && i % 5 == 0;
    const double length = 0.30 - 0.2 * (i - 1) / n;  // 0.30 m down to 0.10 m
    const double mass = 3.0 - 2.5 * (i - 1) / n;     // 3 kg down to 0.5 kg
    const double radius = 0.05 - 0.03 * (i - 1) / n;
    out += fmt::format("  - name: joint{}\n    type: {}\n", i, prismatic ? "prismatic" : "revolute");
    out += fmt::format("    origin: {{xyz: [{}, 0, {}], rpy: [{}, {}, 0]}}\n", i == 1 ? 0.0 : 0.02 * (i % 3),
                       i == 1 ? 0.0 : 0.30 - 0.2 * (i - 2) / n, 0.1 * (i % 2), -0.05 * (i % 3));
    out += fmt::format("    axis: {}\n", prismatic ? axes[0] : axes[(i - 1) % 3]);
    out += fmt::format("    link:\n      name: link{}\n      mass: {:.4g}\n      com: [0.01, 0, {:.4g}]\n", i, mass,
                       length / 2);
    out += fmt::format("      inertia: {{cylinder: {{radius: {:.4g}, length: {:.4g}, axis: z}}}}\n", radius, length);
  }
  return out;
}

}  // namespace eomgen::description
