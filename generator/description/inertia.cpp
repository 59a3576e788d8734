#include "description/inertia.hpp"

#include <Eigen/Dense>
#include <cstdio>

namespace eomgen::description {

using model::ex;

model::Mat3 primitive_inertia(Primitive shape, const ex& m, const std::vector<ex>& d, int axis) {
  model::Mat3 I = model::zero3();
  const auto set_axial = [&](const ex& along, const ex& across) {
    for (unsigned k = 0; k < 3; ++k) I(k, k) = (static_cast<int>(k) == axis) ? along : across;
  };
  switch (shape) {
    case Primitive::point: break;
    case Primitive::rod: set_axial(0, m * d[0] * d[0] / 12); break;
    case Primitive::box:
      I(0, 0) = m * (d[1] * d[1] + d[2] * d[2]) / 12;
      I(1, 1) = m * (d[0] * d[0] + d[2] * d[2]) / 12;
      I(2, 2) = m * (d[0] * d[0] + d[1] * d[1]) / 12;
      break;
    case Primitive::cylinder: set_axial(m * d[0] * d[0] / 2, m * (3 * d[0] * d[0] + d[1] * d[1]) / 12); break;
    case Primitive::sphere: set_axial(2 * m * d[0] * d[0] / 5, 2 * m * d[0] * d[0] / 5); break;
    case Primitive::ellipsoid:
      I(0, 0) = m * (d[1] * d[1] + d[2] * d[2]) / 5;
      I(1, 1) = m * (d[0] * d[0] + d[2] * d[2]) / 5;
      I(2, 2) = m * (d[0] * d[0] + d[1] * d[1]) / 5;
      break;
  }
  return I;
}

model::Mat3 rotate_inertia(const model::Mat3& R, const model::Mat3& I) {
  const GiNaC::matrix out = R.mul(I).mul(R.transpose());
  model::Mat3 e(3, 3);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) e(r, c) = out(r, c).expand();
  return e;
}

model::Body transform_body(const model::Body& body, const model::Pose& pose) {
  model::Body out;
  out.mass = body.mass;
  out.com = (pose * model::Pose{model::identity3(), body.com}).p;
  out.inertia = rotate_inertia(pose.R, body.inertia);
  return out;
}

namespace {
/// m ([d]^T [d]) = m ((d.d) I3 - d d^T): Steiner's term for a displacement d.
model::Mat3 steiner(const ex& m, const model::Vec3& d) {
  const ex dd = d(0, 0) * d(0, 0) + d(1, 0) * d(1, 0) + d(2, 0) * d(2, 0);
  model::Mat3 S(3, 3);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) S(r, c) = (m * ((r == c ? dd : ex(0)) - d(r, 0) * d(c, 0))).expand();
  return S;
}
}  // namespace

model::Body to_body(const NumericBody& b) {
  model::Body body;
  body.mass = model::decimal(b.mass);
  body.com = model::vec3(model::decimal(b.com[0]), model::decimal(b.com[1]), model::decimal(b.com[2]));
  body.inertia = model::zero3();
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) body.inertia(r, c) = model::decimal(b.inertia(static_cast<int>(r), static_cast<int>(c)));
  return body;
}

NumericBody numeric(const model::Body& b, const GiNaC::exmap& values) {
  return {model::evaluate(b.mass, values), model::evaluate_vec3(b.com, values), model::evaluate_mat3(b.inertia, values)};
}

model::Body combine(const std::vector<model::Body>& bodies, const GiNaC::exmap& defaults) {
  if (bodies.size() == 1) return bodies.front();
  model::Body out;
  ex moment[3] = {0, 0, 0};
  for (const auto& b : bodies) {
    out.mass += b.mass;
    for (unsigned k = 0; k < 3; ++k) moment[k] += b.mass * b.com(k, 0);
  }
  out.mass = out.mass.expand();
  const bool massless = model::evaluate(out.mass, defaults) == 0.0;
  for (unsigned k = 0; k < 3; ++k) out.com(k, 0) = massless ? ex(0) : (moment[k] / out.mass).normal();
  for (const auto& b : bodies) {
    const model::Vec3 d = model::vec3(b.com(0, 0) - out.com(0, 0), b.com(1, 0) - out.com(1, 0), b.com(2, 0) - out.com(2, 0));
    out.inertia = out.inertia.add(b.inertia).add(steiner(b.mass, d));
  }
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) out.inertia(r, c) = out.inertia(r, c).normal();
  return out;
}

namespace {
/// The principal moments l (sorted ascending) projected onto {x : x_i >= 0, x_i <= x_j + x_k}.
/// The projection onto a polyhedral cone lies on the face spanned by some set of its active
/// constraints: try every set (2^6), keep the nearest feasible point.
Eigen::Vector3d project_moments(const Eigen::Vector3d& l) {
  Eigen::Matrix<double, 6, 3> A;  // A x >= 0
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 1, 1, 1, -1, 1, 1, 1, -1;
  const double scale = std::max(1e-300, l.cwiseAbs().maxCoeff());
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_distance = l.norm();  // the origin is always feasible
  for (unsigned set = 1; set < 64; ++set) {
    Eigen::MatrixXd active(0, 3);
    for (int k = 0; k < 6; ++k)
      if (set & (1u << k)) {
        active.conservativeResize(active.rows() + 1, 3);
        active.row(active.rows() - 1) = A.row(k);
      }
    // The projection onto the null space of the active rows.
    const Eigen::MatrixXd pinv = active.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::Vector3d x = l - pinv * (active * l);
    if ((A * x).minCoeff() < -1e-12 * scale) continue;
    if (const double d = (x - l).norm(); d < best_distance) best_distance = d, best = x;
  }
  if ((A * l).minCoeff() >= 0) return l;
  return best;
}
}  // namespace

Eigen::Matrix3d nearest_physical_inertia(const Eigen::Matrix3d& I) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (I + I.transpose()));
  const Eigen::Matrix3d V = eigen.eigenvectors();
  const Eigen::Matrix3d out = V * project_moments(eigen.eigenvalues()).asDiagonal() * V.transpose();
  return 0.5 * (out + out.transpose());
}

InertiaCheck check_inertia(const Eigen::Matrix3d& I) {
  InertiaCheck check;
  char buf[300];
  if (!I.allFinite()) {
    check.verdict = InertiaCheck::Verdict::invalid;
    check.problem = "is not finite";
    return check;
  }
  const double scale = std::max(1e-12, I.cwiseAbs().maxCoeff());
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    std::snprintf(buf, sizeof buf, "is not symmetric (I_xy = %g but I_yx = %g, I_xz = %g but I_zx = %g, I_yz = %g but I_zy = %g)",
                  I(0, 1), I(1, 0), I(0, 2), I(2, 0), I(1, 2), I(2, 1));
    check.verdict = InertiaCheck::Verdict::invalid;
    check.problem = buf;
    return check;
  }
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();  // ascending
  const double negative = -l[0], triangle = l[2] - l[0] - l[1];
  if (negative <= rounding_tolerance * scale && triangle <= triangle_tolerance * scale) return check;
  const double largest = std::abs(l[2]);
  check.margin = std::max(negative, triangle);
  if (negative > rounding_tolerance * scale)
    std::snprintf(buf, sizeof buf, "is not positive semi-definite: principal moments %g, %g, %g", l[0], l[1], l[2]);
  else
    std::snprintf(buf, sizeof buf, "violates the triangle inequality: principal moments %g + %g < %g", l[0], l[1], l[2]);
  check.problem = buf;
  if (l[2] > 0) {
    std::snprintf(buf, sizeof buf, ", missed by %.3g (%.3g%% of the largest principal moment)", check.margin,
                  100 * check.margin / largest);
    check.problem += buf;
  }
  const bool harmless = negative <= rounding_tolerance * scale || negative <= negligible_moment ||
                       (l[2] > 0 && negative <= inertia_tolerance * largest);
  check.verdict = harmless ? InertiaCheck::Verdict::non_physical : InertiaCheck::Verdict::indefinite;
  check.nearest = nearest_physical_inertia(I);
  return check;
}

}  // namespace eomgen::description
