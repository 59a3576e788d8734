// A Model from joint frames, the way URDF states a chain or a tree: each joint has an origin (its
// frame {j_i} in its parent's joint frame {j_lambda(i)}, or in the base frame, at q = 0), a screw axis in {j_i} (for URDF: the axis through
// the origin of {j_i}), and the link it moves carries a mass, a centre of mass and an inertia
// about that centre, in {j_i}'s axes.
//
// The model's link frame {i} is placed at the centre of mass, with {j_i}'s axes, as in the notes;
// so G_i = diag(I_c, m I3). A massless link keeps {i} = {j_i}.
#pragma once

#include <string>
#include <vector>

#include "eomgen/model.hpp"

namespace eomgen {

/// R = Rz(yaw) Ry(pitch) Rx(roll), URDF's fixed-axis roll-pitch-yaw.
template <class S> Mat3<S> rotation_rpy(const S& roll, const S& pitch, const S& yaw) {
  using V = Vec3<S>;
  return (Eigen::AngleAxis<S>(yaw, V::UnitZ()) * Eigen::AngleAxis<S>(pitch, V::UnitY()) *
          Eigen::AngleAxis<S>(roll, V::UnitX()))
      .toRotationMatrix();
}

template <class S> Transform<S> transform_xyz_rpy(const Vec3<S>& xyz, const Vec3<S>& rpy) {
  return {rotation_rpy<S>(rpy.x(), rpy.y(), rpy.z()), xyz};
}

/// The screw of a revolute joint about a unit axis through the origin, and of a prismatic one.
template <class S> Vec6<S> revolute_screw(const Vec3<S>& axis) {
  Vec6<S> A;
  A << axis / axis.norm(), Vec3<S>::Zero();
  return A;
}
template <class S> Vec6<S> prismatic_screw(const Vec3<S>& axis) {
  Vec6<S> A;
  A << Vec3<S>::Zero(), axis / axis.norm();
  return A;
}

template <class S> struct JointFrame {
  std::string name;
  Transform<S> origin;         // {j_i} in its parent's joint frame (or the base's) at q = 0
  Vec6<S> screw = revolute_screw<S>(Vec3<S>::UnitZ());  // in {j_i}
  S mass = S(0);
  Vec3<S> com = Vec3<S>::Zero();         // in {j_i}
  Mat3<S> inertia = Mat3<S>::Zero();     // about the centre of mass, {j_i}'s axes
  S armature = S(0);
};

/// A tip frame given the way URDF gives a link: its origin in the joint frame {j_body} of the link
/// it is fixed in (body = -1: in the base frame).
template <class S> struct TipFrame {
  std::string name;
  int body = -1;
  Transform<S> origin;
};

/// A tree: parent[i] is joint i's parent (-1: the base), in depth-first order, and joints[i].origin
/// is {j_i} in that parent's joint frame.
template <class S>
Model<S> make_tree_from_frames(const std::vector<JointFrame<S>>& joints, std::vector<int> parent,
                               const std::vector<TipFrame<S>>& tip_frames, const Vec3<S>& gravity) {
  const std::size_t n = joints.size();
  if (parent.size() != n) throw std::invalid_argument("make_tree_from_frames: one parent per joint");
  std::vector<Transform<S>> M_i_p, T_0j(n), T_0i(n);  // at home: {j_i} and {i} in the base frame
  std::vector<Vec6<S>> A;
  std::vector<SpatialInertia<S>> G;
  VectorX<S> armature(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const JointFrame<S>& jf = joints[i];
    const int p = parent[i];
    if (p < -1 || p >= static_cast<int>(i)) throw std::invalid_argument("make_tree_from_frames: a parent after its child");
    const Transform<S> T_0pj = p >= 0 ? T_0j[static_cast<std::size_t>(p)] : Transform<S>();
    const Transform<S> T_0p = p >= 0 ? T_0i[static_cast<std::size_t>(p)] : Transform<S>();
    T_0j[i] = T_0pj * jf.origin;
    const Transform<S> T_ji{Mat3<S>::Identity(), jf.com};  // {i} in {j_i}
    T_0i[i] = T_0j[i] * T_ji;
    M_i_p.push_back(T_0i[i].inverse() * T_0p);
    A.push_back(T_ji.inverse().act(jf.screw));
    G.push_back(SpatialInertia<S>{jf.mass, Vec3<S>::Zero(), jf.inertia});
    armature[static_cast<Eigen::Index>(i)] = jf.armature;
  }
  std::vector<Tip<S>> tips;
  for (const TipFrame<S>& tf : tip_frames) {
    if (tf.body < -1 || tf.body >= static_cast<int>(n)) throw std::invalid_argument("make_tree_from_frames: tip on no link");
    const auto b = static_cast<std::size_t>(tf.body);
    const Transform<S> T_0tip = (tf.body >= 0 ? T_0j[b] : Transform<S>()) * tf.origin;
    tips.push_back({tf.name, tf.body, T_0tip.inverse() * (tf.body >= 0 ? T_0i[b] : Transform<S>())});
  }
  Model<S> model = make_tree_model<S>(std::move(parent), std::move(M_i_p), std::move(A), std::move(G), std::move(tips),
                                      gravity, std::move(armature));
  for (std::size_t i = 0; i < n; ++i)
    if (!joints[i].name.empty()) model.joint_names[i] = joints[i].name;
  return model;
}

/// A chain: the tree with lambda(i) = i - 1; tip is the tip frame {n+1} in the last joint frame {j_n}.
template <class S>
Model<S> make_model_from_frames(const std::vector<JointFrame<S>>& joints, const Transform<S>& tip,
                                const Vec3<S>& gravity) {
  const int n = static_cast<int>(joints.size());
  std::vector<int> parent(joints.size());
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i - 1;
  return make_tree_from_frames<S>(joints, std::move(parent), {TipFrame<S>{"tip", n - 1, tip}}, gravity);
}

}  // namespace eomgen
