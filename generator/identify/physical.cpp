#include "identify/physical.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace eomgen::identify {

Eigen::Matrix4d pseudo_inertia(const StandardVector& pi) {
  Eigen::Matrix3d I_o;
  I_o << pi(4), pi(5), pi(7),  //
      pi(5), pi(6), pi(8),     //
      pi(7), pi(8), pi(9);
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * I_o.trace() * Eigen::Matrix3d::Identity() - I_o;
  J.topRightCorner<3, 1>() = pi.segment<3>(1);
  J.bottomLeftCorner<1, 3>() = pi.segment<3>(1).transpose();
  J(3, 3) = pi(0);
  return J;
}

StandardVector standard_of_pseudo_inertia(const Eigen::Matrix4d& J) {
  const Eigen::Matrix3d Sigma = 0.5 * (J.topLeftCorner<3, 3>() + J.topLeftCorner<3, 3>().transpose());
  const Eigen::Matrix3d I_o = Sigma.trace() * Eigen::Matrix3d::Identity() - Sigma;
  const Eigen::Vector3d h = 0.5 * (J.topRightCorner<3, 1>() + J.bottomLeftCorner<1, 3>().transpose());
  StandardVector pi;
  pi << J(3, 3), h, I_o(0, 0), I_o(0, 1), I_o(1, 1), I_o(0, 2), I_o(1, 2), I_o(2, 2);
  return pi;
}

namespace {

/// The symmetric matrix nearest J with no negative eigenvalue (Frobenius norm).
Eigen::Matrix4d clip_to_cone(const Eigen::Matrix4d& J) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(0.5 * (J + J.transpose()));
  return eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0).asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

StandardVector nearest_consistent(const StandardVector& pi) { return standard_of_pseudo_inertia(clip_to_cone(pseudo_inertia(pi))); }

bool physically_consistent(const StandardVector& pi) {
  if (!pi.allFinite() || !(pi(0) > 0)) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(pseudo_inertia(pi), Eigen::EigenvaluesOnly);
  return eigen.eigenvalues().minCoeff() >= -1e-12 * eigen.eigenvalues().maxCoeff();
}

namespace {

/// The cones of the fit: per body the positions in pi of its ten standard parameters (kind
/// order), and the positions of the coefficients that must not be negative.
struct Cones {
  std::vector<std::vector<Eigen::Index>> bodies;
  std::vector<Eigen::Index> coefficients;
  std::vector<Eigen::Index> free;  // of either sign: torque offsets
  Eigen::Index size() const { return static_cast<Eigen::Index>(16 * bodies.size() + coefficients.size()); }
};

Cones cones_of(const std::vector<symbolic::StandardParameter>& standard) {
  Cones cones;
  std::map<int, std::size_t> body_index;
  for (std::size_t j = 0; j < standard.size(); ++j) {
    const int kind = static_cast<int>(standard[j].kind);
    const auto at = static_cast<Eigen::Index>(j);
    if (standard[j].kind == symbolic::StandardParameter::Kind::offset) {
      cones.free.push_back(at);
      continue;
    }
    if (kind >= 10) {
      cones.coefficients.push_back(at);
      continue;
    }
    const auto [it, fresh] = body_index.emplace(standard[j].body, cones.bodies.size());
    if (fresh) cones.bodies.emplace_back(10, -1);
    cones.bodies[it->second][static_cast<std::size_t>(kind)] = at;
  }
  for (const auto& body : cones.bodies)
    if (std::count(body.begin(), body.end(), -1) != 0) throw std::logic_error("physical_fit: a body without its ten standard parameters");
  return cones;
}

/// M: pi -> the stacked pseudo-inertias (each J's 16 entries, column-major) and coefficients.
Eigen::MatrixXd cone_map(const Cones& cones, Eigen::Index P) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(cones.size(), P);
  Eigen::Index row = 0;
  for (const auto& body : cones.bodies) {
    for (int k = 0; k < 10; ++k) {
      const Eigen::Matrix4d J = pseudo_inertia(StandardVector::Unit(k));
      M.block(row, body[static_cast<std::size_t>(k)], 16, 1) = J.reshaped();
    }
    row += 16;
  }
  for (const Eigen::Index j : cones.coefficients) M(row++, j) = 1;
  return M;
}

/// y projected onto the product of the cones.
Eigen::VectorXd project(const Cones& cones, const Eigen::VectorXd& y) {
  Eigen::VectorXd out(y.size());
  Eigen::Index row = 0;
  for (std::size_t b = 0; b < cones.bodies.size(); ++b, row += 16)
    out.segment<16>(row) = clip_to_cone(y.segment<16>(row).reshaped(4, 4)).reshaped();
  for (std::size_t c = 0; c < cones.coefficients.size(); ++c, ++row) out(row) = std::max(y(row), 0.0);
  return out;
}

/// Each body's pseudo-inertia in Z moved off the cone's edge, J + 1e-11 |J| 1: a fit usually
/// ends on the edge (a flat or massless body), where rounding leaves it a hair outside; inside,
/// it is a body (positive mass, inertia within the triangle inequality) to the description's
/// checks too, and beta moves by 1e-11 of it.
void move_inside(const Cones& cones, Eigen::VectorXd& Z) {
  for (std::size_t b = 0; b < cones.bodies.size(); ++b) {
    auto J = Z.segment<16>(static_cast<Eigen::Index>(16 * b)).reshaped(4, 4);
    J += 1e-11 * J.norm() * Eigen::Matrix4d::Identity();
  }
}

/// pi of a point of the cones (M's left inverse).
Eigen::VectorXd pi_of(const Cones& cones, const Eigen::VectorXd& Z, Eigen::Index P) {
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(P);
  Eigen::Index row = 0;
  for (const auto& body : cones.bodies) {
    const StandardVector pi_body = standard_of_pseudo_inertia(Z.segment<16>(row).reshaped(4, 4));
    for (int k = 0; k < 10; ++k) pi(body[static_cast<std::size_t>(k)]) = pi_body(k);
    row += 16;
  }
  for (const Eigen::Index j : cones.coefficients) pi(j) = Z(row++);
  return pi;
}

}  // namespace

Eigen::VectorXd physical_fit(const Eigen::MatrixXd& A, const Eigen::VectorXd& z, const Eigen::MatrixXd& K,
                             const std::vector<symbolic::StandardParameter>& standard, const Eigen::VectorXd& prior) {
  const auto P = static_cast<Eigen::Index>(standard.size());
  if (K.cols() != P || prior.size() != P || A.cols() != K.rows() || A.rows() != z.size())
    throw std::logic_error("physical_fit: sizes of A, z, K, the standard parameters and the prior disagree");
  const Cones cones = cones_of(standard);
  const Eigen::MatrixXd M = cone_map(cones, P);
  const Eigen::MatrixXd MtM = M.transpose() * M;

  // The quadratic 1/2 pi^T H pi - g^T pi, halved from the least squares.
  const Eigen::MatrixXd AK = A * K;
  const double lambda = physical_prior_weight * AK.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(P, 1));
  const Eigen::MatrixXd H = AK.transpose() * AK + lambda * Eigen::MatrixXd::Identity(P, P);
  const Eigen::VectorXd g = AK.transpose() * z + lambda * prior;

  // Scaled ADMM on pi (the quadratic) and Z (the cones), M pi = Z, over-relaxed; rho balanced
  // every few iterations so that neither residual lags (Boyd et al. 2011, sections 3.4.1, 3.4.3).
  double rho = H.diagonal().mean() / MtM.diagonal().mean();
  Eigen::LDLT<Eigen::MatrixXd> solver(H + rho * MtM);
  Eigen::VectorXd Z = project(cones, M * prior), U = Eigen::VectorXd::Zero(M.rows()), pi = prior;
  const double scale = std::max(1.0, (M * prior).norm());
  constexpr double relaxation = 1.6;
  for (int iteration = 1; iteration <= 50000; ++iteration) {
    pi = solver.solve(g + rho * M.transpose() * (Z - U));
    const Eigen::VectorXd Mpi = M * pi;
    const Eigen::VectorXd Z_old = Z;
    const Eigen::VectorXd relaxed = relaxation * Mpi + (1 - relaxation) * Z_old;  // over-relaxation, section 3.4.3
    Z = project(cones, relaxed + U);
    U += relaxed - Z;
    const double primal = (Mpi - Z).norm(), dual = rho * (M.transpose() * (Z - Z_old)).norm();
    const double tolerance = 1e-10 * std::max({scale, Mpi.norm(), Z.norm()});
    if (primal <= tolerance && dual <= tolerance * std::max(1.0, g.norm() / scale)) break;
    if (iteration % 25 == 0 && (primal > 10 * dual || dual > 10 * primal)) {
      const double factor = primal > dual ? 2.0 : 0.5;
      rho *= factor;
      U /= factor;
      solver.compute(H + rho * MtM);
    }
  }
  // The cones' point, consistent exactly (pi itself is within the tolerance of it), and the
  // free parameters as solved.
  move_inside(cones, Z);
  Eigen::VectorXd out = pi_of(cones, Z, P);
  for (const Eigen::Index j : cones.free) out(j) = pi(j);
  return out;
}

Eigen::VectorXd parameter_scales(const std::vector<symbolic::StandardParameter>& standard, const Eigen::VectorXd& prior) {
  const auto P = static_cast<Eigen::Index>(standard.size());
  const Cones cones = cones_of(standard);
  // The robot's mean body mass, for a massless prior body.
  double total = 0;
  int massive = 0;
  for (const auto& body : cones.bodies)
    if (prior(body[0]) > 0) total += prior(body[0]), ++massive;
  const double mean_mass = massive > 0 ? total / massive : 1.0;
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(P);
  for (const auto& body : cones.bodies) {
    StandardVector pi;
    for (int k = 0; k < 10; ++k) pi(k) = prior(body[static_cast<std::size_t>(k)]);
    double m = pi(0), l = 0.1;
    if (m > 0) {
      // tr I_c = tr I_o - 2 |h|^2 / m.
      const double trace_c = pi(4) + pi(6) + pi(9) - 2 * pi.segment<3>(1).squaredNorm() / m;
      if (trace_c > 0) l = std::max(std::sqrt(trace_c / m), 1e-3);
    } else {
      m = mean_mass;
    }
    for (int k = 0; k < 10; ++k) scale(body[static_cast<std::size_t>(k)]) = k == 0 ? m : k < 4 ? m * l : m * l * l;
  }
  for (const Eigen::Index j : cones.coefficients) scale(j) = std::max(std::abs(prior(j)), 1e-3);
  return scale;
}

ConsistentSplit closest_consistent(const Eigen::VectorXd& beta, const Eigen::MatrixXd& K,
                                   const std::vector<symbolic::StandardParameter>& standard, const Eigen::VectorXd& prior) {
  const auto P = static_cast<Eigen::Index>(standard.size()), B = K.rows();
  if (K.cols() != P || prior.size() != P || beta.size() != B)
    throw std::logic_error("closest_consistent: sizes of beta, K, the standard parameters and the prior disagree");
  const Cones cones = cones_of(standard);
  const Eigen::MatrixXd M = cone_map(cones, P);
  const Eigen::MatrixXd MtM = M.transpose() * M;
  const Eigen::VectorXd D2 = parameter_scales(standard, prior).cwiseInverse().cwiseAbs2();

  // ADMM on pi (the quadratic, on the affine set K pi = beta) and Z (the cones), M pi = Z: each
  // pi step the KKT system [H K^T; K 0] [pi; nu] = [g; beta] with H = D^2 + rho M^T M.
  double rho = D2.mean() / std::max(MtM.diagonal().mean(), 1e-300);
  const auto factor = [&](double r) {
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(P + B, P + B);
    kkt.topLeftCorner(P, P) = Eigen::MatrixXd(D2.asDiagonal()) + r * MtM;
    kkt.topRightCorner(P, B) = K.transpose();
    kkt.bottomLeftCorner(B, P) = K;
    return Eigen::PartialPivLU<Eigen::MatrixXd>(kkt);
  };
  Eigen::PartialPivLU<Eigen::MatrixXd> solver = factor(rho);
  Eigen::VectorXd rhs(P + B), pi = prior;
  Eigen::VectorXd Z = project(cones, M * prior), U = Eigen::VectorXd::Zero(M.rows());
  const double scale = std::max(1e-300, (M * prior).norm() + beta.norm());
  double last_check = std::numeric_limits<double>::infinity();
  for (int iteration = 1; iteration <= 50000; ++iteration) {
    rhs << D2.cwiseProduct(prior) + rho * M.transpose() * (Z - U), beta;
    pi = solver.solve(rhs).head(P);
    const Eigen::VectorXd Mpi = M * pi;
    const Eigen::VectorXd Z_old = Z;
    Z = project(cones, Mpi + U);
    U += Mpi - Z;
    const double primal = (Mpi - Z).norm(), dual = rho * (M.transpose() * (Z - Z_old)).norm();
    const double tolerance = 1e-13 * std::max({scale, Mpi.norm(), Z.norm()});
    if (primal <= tolerance && dual <= tolerance * std::max(1.0, rho)) break;
    // Where no consistent pi has these base parameters, the primal residual settles at their
    // distance instead of falling: stop once 5,000 iterations no longer halve it.
    if (iteration % 5000 == 0) {
      if (primal > 0.5 * last_check) break;
      last_check = primal;
    }
    // rho kept close to balancing the residuals: at the cones' edge, where the nearest
    // consistent split usually lies, a looser balance converges many times slower.
    if (iteration % 25 == 0 && (primal > 1.5 * dual || dual > 1.5 * primal)) {
      const double change = primal > dual ? 2.0 : 0.5;
      rho *= change;
      U /= change;
      solver = factor(rho);
    }
  }
  move_inside(cones, Z);
  ConsistentSplit out;
  out.pi = pi_of(cones, Z, P);
  for (const Eigen::Index j : cones.free) out.pi(j) = pi(j);
  out.beta_error = (K * out.pi - beta).cwiseAbs().maxCoeff();
  out.reproduces = out.beta_error <= 1e-9 * std::max(beta.cwiseAbs().maxCoeff(), 1e-300);
  return out;
}

}  // namespace eomgen::identify
