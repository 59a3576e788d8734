// What the two check files of the generated headers share (support/header_check.cpp and
// support/controller_check.cpp): the description as the header was made from it, its friction,
// and the relative error they compare with.
#pragma once

#include <string>

#include "description/load.hpp"
#include "model/model.hpp"
#include "support/checks.hpp"
#include "support/header_check.hpp"

namespace eomgen::testing::detail {

/// ||a - b|| / ||b||, floored at 1e-9 so that an exact zero compares absolutely.
inline double relative(const Mat& a, const Mat& b) { return rel_error(a, b, 1e-9); }

/// The description the header came from, loaded with --floating-base when the header's was.
inline model::Model load(const HeaderFacts& facts) {
  description::LoadOptions options;
  options.floating_base = facts.floating_base_option;
  return description::load(facts.robot, options);
}

/// The description's joint friction over qd's nv entries (zero for a floating base's six).
struct Friction {
  Vec viscous, coulomb;
  /// viscous qd + coulomb sign(qd).
  Vec operator()(const Vec& qd) const {
    Vec f(qd.size());
    for (Eigen::Index k = 0; k < qd.size(); ++k)
      f[k] = viscous[k] * qd[k] + coulomb[k] * (qd[k] > 0 ? 1.0 : (qd[k] < 0 ? -1.0 : 0.0));
    return f;
  }
};

inline Friction friction_of(const model::Model& m) {
  const int N = m.nv(), ov = N - m.dof();
  Friction f{Vec::Zero(N), Vec::Zero(N)};
  for (int k = 0; k < m.dof(); ++k) {
    f.viscous[ov + k] = model::evaluate(m.joints[static_cast<std::size_t>(k)].viscous, m.defaults());
    f.coulomb[ov + k] = model::evaluate(m.joints[static_cast<std::size_t>(k)].coulomb, m.defaults());
  }
  return f;
}

}  // namespace eomgen::testing::detail
