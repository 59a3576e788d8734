// A Model from joint frames, the way URDF states a chain: each joint has an origin (its frame
// {j_i} in the previous joint frame, at q = 0), a screw axis in {j_i} (for URDF: the axis through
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
  Transform<S> origin;         // {j_i} in {j_{i-1}} ({j_0} is the base {0}) at q = 0
  Vec6<S> screw = revolute_screw<S>(Vec3<S>::UnitZ());  // in {j_i}
  S mass = S(0);
  Vec3<S> com = Vec3<S>::Zero();         // in {j_i}
  Mat3<S> inertia = Mat3<S>::Zero();     // about the centre of mass, {j_i}'s axes
  S armature = S(0);
};

/// tip: the tip frame {n+1} in the last joint frame {j_n}.
template <class S>
Model<S> make_model_from_frames(const std::vector<JointFrame<S>>& joints, const Transform<S>& tip,
                                const Vec3<S>& gravity) {
  const std::size_t n = joints.size();
  std::vector<Transform<S>> M_i_im1;
  std::vector<Vec6<S>> A;
  std::vector<SpatialInertia<S>> G;
  VectorX<S> armature(static_cast<Eigen::Index>(n));
  Transform<S> T_0j;                // {j_i} in {0} at home
  Transform<S> T_0prev;             // {i-1} in {0} at home
  for (std::size_t i = 0; i < n; ++i) {
    const JointFrame<S>& jf = joints[i];
    T_0j = T_0j * jf.origin;
    const Transform<S> T_ji{Mat3<S>::Identity(), jf.com};  // {i} in {j_i}
    const Transform<S> T_0i = T_0j * T_ji;
    M_i_im1.push_back(T_0i.inverse() * T_0prev);
    A.push_back(T_ji.inverse().act(jf.screw));
    G.push_back(SpatialInertia<S>{jf.mass, Vec3<S>::Zero(), jf.inertia});
    armature[static_cast<Eigen::Index>(i)] = jf.armature;
    T_0prev = T_0i;
  }
  const Transform<S> T_0tip = T_0j * tip;
  Model<S> model = make_model<S>(std::move(M_i_im1), std::move(A), std::move(G), T_0tip.inverse() * T_0prev, gravity,
                                 std::move(armature));
  for (std::size_t i = 0; i < n; ++i)
    if (!joints[i].name.empty()) model.joint_names[i] = joints[i].name;
  return model;
}

}  // namespace eomgen
