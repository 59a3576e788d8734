// The runtime's model at another scalar (Eigen's AutoDiffScalar): the same bodies, joints and
// tips, each number converted, so that the runtime's algorithms give derivatives by forward mode.
#pragma once

#include <vector>

#include "eomgen/runtime.hpp"

namespace eomgen::testing {

template <class AD> Transform<AD> cast_transform(const Transform<double>& T) { return {T.R.cast<AD>(), T.p.cast<AD>()}; }

template <class AD> SpatialInertia<AD> cast_inertia(const SpatialInertia<double>& G) {
  return {AD(G.m), G.h.cast<AD>(), G.I.cast<AD>()};
}

template <class AD> Model<AD> cast_model(const Model<double>& m) {
  std::vector<Transform<AD>> M;
  std::vector<Vec6<AD>> A;
  std::vector<SpatialInertia<AD>> G;
  std::vector<Tip<AD>> tips;
  for (int i = 0; i < m.joints(); ++i) {
    M.push_back(cast_transform<AD>(m.M[i]));
    A.push_back(m.A[i].template cast<AD>());
    G.push_back(cast_inertia<AD>(m.G[i]));
  }
  for (const Tip<double>& t : m.tips) tips.push_back({t.name, t.body, cast_transform<AD>(t.M)});
  Model<AD> out = make_tree_model<AD>(m.parent, M, A, G, tips, m.gravity.template cast<AD>(), m.armature.template cast<AD>());
  if (m.floating) out = with_floating_base(out, cast_inertia<AD>(m.G_base));
  if (!m.coupled()) return out;
  std::vector<AD> multiplier, offset;
  for (std::size_t i = 0; i < m.coordinate.size(); ++i) multiplier.push_back(AD(m.multiplier[i])), offset.push_back(AD(m.offset[i]));
  return with_coupling(std::move(out), m.coordinate, multiplier, offset);
}

}  // namespace eomgen::testing
