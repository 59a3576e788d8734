// Rigid-body inertia: the primitives of the notes (point, rod, box, cylinder, sphere, ellipsoid),
// composition of bodies (Steiner's theorem), and the numeric checks every inertia must pass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen::description {

enum class Primitive { point, rod, box, cylinder, sphere, ellipsoid };

/// Principal inertia about the centre of mass of a uniform solid of mass m, in its own axes.
/// dims: rod {length}, box {lx, ly, lz}, cylinder {radius, length}, sphere {radius},
/// ellipsoid {a, b, c}; axis (0, 1, 2 = x, y, z) for rod and cylinder.
model::Mat3 primitive_inertia(Primitive shape, const model::ex& m, const std::vector<model::ex>& dims, int axis = 2);

/// R I R^T: an inertia given in a body's axes, in the axes of a frame in which the body's axes
/// have rotation R.
model::Mat3 rotate_inertia(const model::Mat3& R, const model::Mat3& I);

/// A body placed at `pose` in a frame: its centre of mass moves with the pose, its inertia turns.
model::Body transform_body(const model::Body& body, const model::Pose& pose);

/// The sum of bodies in one frame: total mass, mass-weighted centre of mass, inertias moved to
/// that centre by Steiner's theorem. A massless sum has its centre at the origin.
model::Body combine(const std::vector<model::Body>& bodies, const GiNaC::exmap& defaults);

/// Why a numeric inertia tensor is not physical, or nothing: not symmetric, not positive
/// semi-definite, or its principal moments violate the triangle inequality.
std::optional<std::string> inertia_problem(const Eigen::Matrix3d& I);

}  // namespace eomgen::description
