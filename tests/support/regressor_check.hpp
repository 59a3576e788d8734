// The runtime side of the regressor's checks (support/header_check.cpp for a header made with
// --regressor, generator/regressor_test.cpp for the symbolic regressor): the runtime model given
// a standard parameter vector pi, and its Newton-Euler torque plus friction.
#pragma once

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"

namespace eomgen::testing {

/// The runtime model of `m` with the standard parameters pi in the header's order: ten per body
/// (a floating base's first) about the origin of the description's link frame {j_i}, then the
/// joints' friction, named "joint.armature", "joint.viscous", "joint.coulomb". The runtime's link
/// frame is {j_i} moved to the description's centre of mass (SpatialInertia::transformed_by).
struct RuntimeWithPi {
  Model<double> rt;
  Eigen::VectorXd viscous, coulomb;  // per joint
  /// Per joint: the entry of qd and tau of its coordinate, and its coupling's multiplier (a
  /// coupled joint's friction acts on its own rate and is G^T'd into its coordinate's entry).
  std::vector<Eigen::Index> row;
  std::vector<double> multiplier;
};

/// RuntimeWithPi's coupling of `m`'s joints.
inline void set_coupling(RuntimeWithPi& r, const model::Model& m) {
  r.row.clear();
  r.multiplier.clear();
  for (int k = 0; k < m.dof(); ++k) {
    r.row.push_back((m.floating_base ? 6 : 0) + m.coordinate(k));
    r.multiplier.push_back(model::evaluate(m.multiplier(k), m.defaults()));
  }
}

inline RuntimeWithPi runtime_with(const model::Model& m, const char* const* names, int P, const Eigen::VectorXd& pi) {
  RuntimeWithPi out{model::to_runtime(m), Eigen::VectorXd::Zero(m.dof()), Eigen::VectorXd::Zero(m.dof()), {}, {}};
  set_coupling(out, m);
  out.rt.armature.setZero();
  const int bodies = m.dof() + (m.floating_base ? 1 : 0);
  REQUIRE(P >= 10 * bodies);
  for (int b = 0; b < bodies; ++b) {
    const int joint = m.floating_base ? b - 1 : b;
    const SpatialInertia<double> G = spatial_inertia_from_parameters<double>(pi.segment<10>(10 * b));
    if (joint >= 0) {
      const Eigen::Vector3d d = model::evaluate_vec3(m.joints[static_cast<std::size_t>(joint)].link.com, m.defaults());
      out.rt.G[static_cast<std::size_t>(joint)] = G.transformed_by({Eigen::Matrix3d::Identity(), d});
    } else {
      out.rt.G_base = G;
    }
  }
  for (int c = 10 * bodies; c < P; ++c) {
    const std::string name = names[c];
    const std::size_t dot = name.rfind('.');
    int joint = -1;
    for (int j = 0; j < m.dof(); ++j)
      if (m.joints[static_cast<std::size_t>(j)].name == name.substr(0, dot)) joint = j;
    REQUIRE_MESSAGE(joint >= 0, name);
    const std::string kind = name.substr(dot + 1);
    if (kind == "armature") out.rt.armature[joint] = pi[c];
    else if (kind == "viscous") out.viscous[joint] = pi[c];
    else if (kind == "coulomb") out.coulomb[joint] = pi[c];
    else FAIL("unknown parameter " << name);
  }
  return out;
}

/// tau of the runtime model with friction, at one state.
template <class Q, class V>
Eigen::VectorXd runtime_torque(RuntimeWithPi& r, Data<double>& data, const Q& q, const V& qd, const V& qdd) {
  Eigen::VectorXd tau = rnea(r.rt, data, q, qd, qdd);
  for (Eigen::Index k = 0; k < r.viscous.size(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    const double a = r.multiplier[u], v = a * qd[r.row[u]];
    tau[r.row[u]] += a * (r.viscous[k] * v + r.coulomb[k] * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0)));
  }
  return tau;
}

}  // namespace eomgen::testing
