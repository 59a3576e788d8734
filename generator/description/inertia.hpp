// Rigid-body inertia: the primitives of the notes (point, rod, box, cylinder, sphere, ellipsoid),
// composition of bodies (Steiner's theorem), and the numeric checks every inertia must pass.
#pragma once

#include <Eigen/Core>
#include <limits>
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

/// A body in numbers (a URDF's <inertial>, a sum of bodies in doubles): mass, centre of mass,
/// inertia about the centre of mass.
struct NumericBody {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};
/// A model::Body of it, each number the shortest decimal that reads back to it (model::decimal),
/// and a model::Body's numbers at `values`.
model::Body to_body(const NumericBody& b);
NumericBody numeric(const model::Body& b, const GiNaC::exmap& values);

/// How far a numeric inertia tensor (about the centre of mass) is from a physical one.
struct InertiaCheck {
  enum class Verdict {
    physical,
    /// Not a body's, but harmless to M: the triangle inequality missed at any margin (a 1e-6
    /// dummy link with every entry 1e-6, a sensor cover, a CAD placeholder), or a principal moment
    /// negative by at most inertia_tolerance of the largest (rounding in the source).
    non_physical,
    indefinite,  // a principal moment negative by more: such a body can make M indefinite
    invalid,     // not symmetric or not finite
  };
  Verdict verdict = Verdict::physical;
  std::string problem;      // what is wrong, with the principal moments and the margin ("" when physical)
  double margin = 0;        // by how much the worst inequality is missed
  Eigen::Matrix3d nearest;  // non_physical and indefinite: the nearest physical inertia (Frobenius norm)
};
/// Up to this fraction of the largest principal moment, a negative moment is rounding in the
/// source (CAD exports, hand-edited URDFs) rather than a body that can make M indefinite.
constexpr double inertia_tolerance = 0.1;
/// A negative moment this small (kg m^2) is noise in the source however it compares to the
/// others (iCub's point masses carry I_xz = 1.4e-20): no link's moments are this small, and it is
/// far below the rounding of any robot's M.
constexpr double negligible_moment = 1e-12;
/// What is physical, relative to the largest entry of the tensor. A principal moment may be
/// negative only by the rounding of computing it (the eigenvalues of a tensor in doubles are
/// within a few ulps of its largest entry of the exact ones; 64 ulps here): any more is a moment
/// no body has, however small (I_zz = -1e-10 beside I_xx = I_yy = 1). The triangle inequality
/// may be missed by 1e-9: a thin plate's I_zz = I_xx + I_yy, each written with nine digits,
/// misses it by that much.
constexpr double rounding_tolerance = 64 * std::numeric_limits<double>::epsilon();
constexpr double triangle_tolerance = 1e-9;
InertiaCheck check_inertia(const Eigen::Matrix3d& I);

/// The physical inertia nearest to a symmetric I in the Frobenius norm: the same principal axes,
/// the principal moments projected onto the cone of moments a rigid body can have (>= 0, each at
/// most the sum of the other two).
Eigen::Matrix3d nearest_physical_inertia(const Eigen::Matrix3d& I);

}  // namespace eomgen::description
