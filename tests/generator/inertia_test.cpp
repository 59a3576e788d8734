// Inertia primitives against the notes' formulas, rotation I_c = R I R^T, and composites against
// the runtime's spatial-inertia algebra (Steiner's theorem by another route).
#include <doctest/doctest.h>

#include "description/inertia.hpp"
#include "description/yaml_description.hpp"
#include "support/checks.hpp"
#include "support/robots.hpp"

using namespace eomgen;
using description::Primitive;
using GiNaC::ex;

namespace {
bool same(const model::Mat3& a, const model::Mat3& b) {
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      if (!(a(r, c) - b(r, c)).expand().is_zero()) return false;
  return true;
}
model::Mat3 diag(const ex& a, const ex& b, const ex& c) {
  model::Mat3 I = model::zero3();
  I(0, 0) = a, I(1, 1) = b, I(2, 2) = c;
  return I;
}
}  // namespace

TEST_CASE("primitives are the notes' formulas, symbolically") {
  const GiNaC::symbol m("m"), l("l"), w("w"), h("h"), r("r"), a("a"), b("b"), c("c");
  CHECK(same(description::primitive_inertia(Primitive::box, m, {l, w, h}),
             diag(m * (w * w + h * h) / 12, m * (l * l + h * h) / 12, m * (l * l + w * w) / 12)));
  CHECK(same(description::primitive_inertia(Primitive::cylinder, m, {r, h}, 2),
             diag(m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12, m * r * r / 2)));
  CHECK(same(description::primitive_inertia(Primitive::cylinder, m, {r, h}, 0),
             diag(m * r * r / 2, m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12)));
  CHECK(same(description::primitive_inertia(Primitive::ellipsoid, m, {a, b, c}),
             diag(m * (b * b + c * c) / 5, m * (a * a + c * c) / 5, m * (a * a + b * b) / 5)));
  CHECK(same(description::primitive_inertia(Primitive::sphere, m, {r}), diag(2 * m * r * r / 5, 2 * m * r * r / 5, 2 * m * r * r / 5)));
  CHECK(same(description::primitive_inertia(Primitive::rod, m, {l}, 1), diag(m * l * l / 12, 0, m * l * l / 12)));
  CHECK(same(description::primitive_inertia(Primitive::point, m, {}), model::zero3()));
}

TEST_CASE("a rotated body: I_c = R I_b R^T keeps the eigenvalues and turns the principal axes") {
  const model::Mat3 Ib = description::primitive_inertia(Primitive::box, 2, {GiNaC::numeric(3, 10), GiNaC::numeric(1, 10), GiNaC::numeric(2, 10)});
  const model::Mat3 R = model::rotation_rpy(GiNaC::numeric(3, 10), -GiNaC::numeric(7, 10), GiNaC::numeric(11, 10));
  const Eigen::Matrix3d Ic = model::evaluate_mat3(description::rotate_inertia(R, Ib), {});
  const Eigen::Matrix3d Rn = model::evaluate_mat3(R, {}), Ibn = model::evaluate_mat3(Ib, {});
  CHECK_CLOSE(Ic, Eigen::Matrix3d(Rn * Ibn * Rn.transpose()), 1e-14);
  CHECK_CLOSE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic).eigenvalues(),
              Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ibn).eigenvalues(), 1e-14);
}

TEST_CASE("the notes' compound body: centre of mass and inertia at it, two ways") {
  // A 2 kg cylinder at the origin of {a} (axis z) and a 1 kg prism along x beside it.
  const char* yaml = R"(
name: compound_body
kinematics: frames
joints:
  - name: turn
    type: revolute
    axis: [0, 0, 1]
    link:
      name: compound
      bodies:
        - {name: cylinder, mass: 2, inertia: {cylinder: {radius: 0.1, length: 0.2, axis: z}}}
        - {name: prism, mass: 1, origin: {xyz: [0.25, 0, 0], rpy: [0, 0, 0.3]}, inertia: {box: {size: [0.3, 0.1, 0.1]}}}
)";
  const model::Model m = description::parse_yaml(yaml, "compound.yaml");
  const model::Body& body = m.joints[0].link;
  CHECK(model::evaluate(body.mass, {}) == 3.0);  // 2 + 1, exactly
  const Eigen::Vector3d com = model::evaluate_vec3(body.com, {});
  CHECK_CLOSE(com, Eigen::Vector3d(0.25 / 3, 0, 0), 1e-15);

  // The runtime's route: both bodies as spatial inertias about {a}'s origin, summed, then moved
  // to the centre of mass: I_com = I_o - M [c]^T [c].
  const Eigen::Matrix3d I_cyl = Eigen::Vector3d(2 * (3 * 0.01 + 0.04) / 12, 2 * (3 * 0.01 + 0.04) / 12, 2 * 0.01 / 2).asDiagonal();
  const Eigen::Matrix3d R = rotation_rpy<double>(0, 0, 0.3);
  const Eigen::Matrix3d I_box = Eigen::Vector3d((0.01 + 0.01) / 12, (0.09 + 0.01) / 12, (0.09 + 0.01) / 12).asDiagonal();
  SpatialInertia<double> G = SpatialInertia<double>::from_com(2, Eigen::Vector3d::Zero(), I_cyl);
  G += SpatialInertia<double>::from_com(1, Eigen::Vector3d(0.25, 0, 0), R * I_box * R.transpose());
  const Eigen::Matrix3d C = skew<double>(G.com());
  const Eigen::Matrix3d I_com = G.I + G.m * C * C;
  CHECK_CLOSE(model::evaluate_mat3(body.inertia, {}), I_com, 1e-14);
}
