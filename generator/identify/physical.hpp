// The physically consistent fit (identify --physical): standard parameters pi that a real robot
// can have, whose base parameters K pi explain the log best.
//
// A body's standard parameters are physically consistent exactly when its pseudo-inertia
//   J = [Sigma h; h^T m],  Sigma = tr(I_o)/2 1 - I_o  (the second moment of the mass about {i}),
// is positive semi-definite: a positive mass and an inertia about the centre of mass whose
// principal moments satisfy the triangle inequality (Wensing, Kim, Slotine, "Linear matrix
// inequalities for physically consistent inertial parameter identification", IEEE RA-L 2018).
// J is linear in pi, so the fit
//   min ||W K pi - tau||^2 + lambda ||pi - pi_prior||^2  over pi with every J_i >= 0 (and
//   armature and friction >= 0)
// is a convex quadratic program over a product of positive semi-definite cones, solved by ADMM
// (Boyd et al., "Distributed optimization and statistical learning via the alternating direction
// method of multipliers", 2011): a fixed linear solve, then each J projected onto its cone by
// clipping its eigenvalues. The small lambda term only settles what the log cannot: how each
// base parameter splits into standard parameters, drawn to the description's (pi_prior).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "symbolic/regressor.hpp"

namespace eomgen::identify {

using StandardVector = Eigen::Matrix<double, 10, 1>;

/// A body's pseudo-inertia J (4 x 4) from its standard parameters, and back.
Eigen::Matrix4d pseudo_inertia(const StandardVector& pi);
StandardVector standard_of_pseudo_inertia(const Eigen::Matrix4d& J);

/// The consistent body nearest pi in the pseudo-inertias' Frobenius norm: J's negative
/// eigenvalues set to zero.
StandardVector nearest_consistent(const StandardVector& pi);

/// True if J is positive semi-definite (its smallest eigenvalue at least -1e-12 of its largest,
/// for rounding) with a positive mass: a body a rigid body can be, a flat or thin one included
/// (where the fit ends on the edge of the consistent set).
bool physically_consistent(const StandardVector& pi);

/// The weight lambda of the prior term, relative to the data term's scale ||A K||_F^2 / P.
constexpr double physical_prior_weight = 1e-6;

/// The standard parameters (P, `standard`'s order: each body's ten, and armature and friction)
/// minimising ||A K pi - z||^2 + lambda ||pi - prior||^2 over physically consistent pi, where
/// ||A beta - z||^2 is the data term up to a constant (A = R P^T, z = Q^T tau's first B entries).
Eigen::VectorXd physical_fit(const Eigen::MatrixXd& A, const Eigen::VectorXd& z, const Eigen::MatrixXd& K,
                             const std::vector<symbolic::StandardParameter>& standard, const Eigen::VectorXd& prior);

/// Per standard parameter, the scale by which closest_consistent measures its change: a body's
/// mass m by m, its first moments by m l and its inertias by m l^2, with m and l = sqrt(tr I_c /
/// m) the prior's (where the prior body is massless, the robot's mean body mass and 0.1 m); an
/// armature or friction coefficient by its prior magnitude (at least 1e-3); an offset by 1. So
/// the distance is dimensionless, each body's change relative to its own size.
Eigen::VectorXd parameter_scales(const std::vector<symbolic::StandardParameter>& standard, const Eigen::VectorXd& prior);

/// What closest_consistent found.
struct ConsistentSplit {
  Eigen::VectorXd pi;      // P: physically consistent
  bool reproduces = false;  // K pi = beta (to 1e-9 of beta's largest magnitude); else no consistent pi does
  double beta_error = 0;    // max |K pi - beta|
};

/// The physically consistent standard parameters closest to `prior` (in the metric of
/// parameter_scales) among those whose base parameters are `beta`: min ||(pi - prior) / scale||
/// subject to K pi = beta and every body's pseudo-inertia positive semi-definite (armature and
/// friction not negative), by ADMM as physical_fit with the equality kept exactly in each linear
/// solve. The "closest to CAD, consistent with the data" fit (Sousa and Cortesao 2014; Wensing,
/// Kim, Slotine 2018). Where no consistent pi has these base parameters, `reproduces` is false
/// and pi is the ADMM's last cone point; the caller falls back to physical_fit.
ConsistentSplit closest_consistent(const Eigen::VectorXd& beta, const Eigen::MatrixXd& K,
                                   const std::vector<symbolic::StandardParameter>& standard, const Eigen::VectorXd& prior);

}  // namespace eomgen::identify
