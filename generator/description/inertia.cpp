#include "description/inertia.hpp"

#include <Eigen/Eigenvalues>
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

std::optional<std::string> inertia_problem(const Eigen::Matrix3d& I) {
  char buf[200];
  const double scale = std::max(1e-12, I.cwiseAbs().maxCoeff());
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    std::snprintf(buf, sizeof buf, "not symmetric (I_xy = %g but I_yx = %g, I_xz = %g but I_zx = %g, I_yz = %g but I_zy = %g)",
                  I(0, 1), I(1, 0), I(0, 2), I(2, 0), I(1, 2), I(2, 1));
    return std::string(buf);
  }
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-9 * scale;
  if (l.minCoeff() < -tol) {
    std::snprintf(buf, sizeof buf, "not positive semi-definite (principal moments %g, %g, %g)", l[0], l[1], l[2]);
    return std::string(buf);
  }
  if (l[0] + l[1] < l[2] - tol) {
    std::snprintf(buf, sizeof buf,
                  "violates the triangle inequality: principal moments %g + %g < %g (no rigid body has them)", l[0], l[1],
                  l[2]);
    return std::string(buf);
  }
  return std::nullopt;
}

}  // namespace eomgen::description
