// What the two check files of the generated headers share (support/header_check.cpp and
// support/controller_check.cpp): the description as the header was made from it, its friction,
// and the relative error they compare with.
#pragma once

#include <string>
#include <vector>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/model.hpp"
#include "support/checks.hpp"
#include "support/header_check.hpp"

namespace eomgen::testing::detail {

/// ||a - b|| / ||b||, floored at 1e-9 so that an exact zero compares absolutely.
inline double relative(const Mat& a, const Mat& b) { return rel_error(a, b, 1e-9); }

/// q moved by dv in the tangent space: q + dv for a fixed base, along the exponential for a
/// floating one (the runtime's integrate).
inline Vec moved(const Model<double>& rt, const Vec& q, const Vec& dv) {
  Vec out(q.size());
  integrate(rt, q, dv, 1.0, out);
  return out;
}

/// The description the header came from, loaded with --floating-base when the header's was.
inline model::Model load(const HeaderFacts& facts) {
  description::LoadOptions options;
  options.floating_base = facts.floating_base_option;
  return description::load(facts.robot, options);
}

/// The description's joint friction over qd's nv entries (zero for a floating base's six): each
/// joint's on its own rate, a coupled joint's (rate a qd[row]) G^T'd into its coordinate's row.
struct Friction {
  std::vector<Eigen::Index> row;
  std::vector<double> multiplier, viscous, coulomb;  // per joint
  Eigen::Index nv = 0;
  /// viscous qd + coulomb sign(qd), per joint, contracted.
  Vec operator()(const Vec& qd) const {
    Vec f = Vec::Zero(nv);
    for (std::size_t i = 0; i < row.size(); ++i) {
      const double a = multiplier[i], v = a * qd[row[i]];
      f[row[i]] += a * (viscous[i] * v + coulomb[i] * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0)));
    }
    return f;
  }
  /// d friction / d qd of its viscous part (diagonal: each joint drives one row), per entry of qd.
  Vec viscous_rates() const {
    Vec d = Vec::Zero(nv);
    for (std::size_t i = 0; i < row.size(); ++i) d[row[i]] += multiplier[i] * multiplier[i] * viscous[i];
    return d;
  }
};

inline Friction friction_of(const model::Model& m) {
  const int ov = m.nv() - m.coordinates();
  Friction f;
  f.nv = m.nv();
  for (int k = 0; k < m.dof(); ++k) {
    f.row.push_back(ov + m.coordinate(k));
    f.multiplier.push_back(model::evaluate(m.multiplier(k), m.defaults()));
    f.viscous.push_back(model::evaluate(m.joints[static_cast<std::size_t>(k)].viscous, m.defaults()));
    f.coulomb.push_back(model::evaluate(m.joints[static_cast<std::size_t>(k)].coulomb, m.defaults()));
  }
  return f;
}

}  // namespace eomgen::testing::detail
