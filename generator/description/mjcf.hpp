// The MJCF reader: MuJoCo's own compiler reads the file (description/mujoco_compile.hpp: what
// is dropped first, missing meshes, includes), and the compiled mjModel feeds the tree builder.
//
// From the mjModel: hinge joints (revolute) and slide joints (prismatic); a body with several
// joints is a chain of massless links at the joints' anchors, the last carrying the body; a
// body without joints is fixed to its parent. A free joint on a body of the world is the
// floating base (no --floating-base needed); MuJoCo's qpos (pos, quaternion w x y z) and qvel
// (linear velocity in the world, angular velocity in the body) map to eomgen's q (pos,
// quaternion x y z w) and v (angular then linear velocity, both in the body), as
// docs/description-format.md states. Ball joints, and free joints below the top, are refused
// with the joint's name. Per body its mass, centre of mass and principal inertia (body_mass,
// body_ipos, body_iquat, body_inertia); per joint dof_armature, dof_damping (viscous friction),
// dof_frictionloss (Coulomb friction), the range of a limited joint, and the force range of
// the force-limited actuators on it times their gear (the effort limit). Joint references
// (ref) are folded into the frames, so q is MuJoCo's qpos. Sites are named frames (tips).
// Joint equality constraints that are linear (polycoef a0 + a1 x) couple the first joint to
// the second, as URDF's mimic; other equality constraints and tendons are not modelled (one
// warning names them). opt.gravity is the gravity.
#pragma once

#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// Throws DescriptionError for what MuJoCo cannot compile (its message at the line it names),
/// for what the generator cannot model (ball joints, two floating bodies), and for the tree
/// builder's checks (description/tree.hpp).
model::Model load_mjcf(const std::string& path, const LoadOptions& options);

}  // namespace eomgen::description
