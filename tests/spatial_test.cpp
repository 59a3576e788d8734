// SE(3) algebra: each operation against its definition as a 4x4 or 6x6 matrix.
#include <doctest/doctest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include "support/checks.hpp"
#include "support/robots.hpp"

using namespace eomgen;
using namespace eomgen::testing;

namespace {
Mat4<double> se3_matrix(const Vec6d& S) {
  Mat4<double> X = Mat4<double>::Zero();
  X.topLeftCorner<3, 3>() = skew<double>(S.head<3>());
  X.topRightCorner<3, 1>() = S.tail<3>();
  return X;
}
}  // namespace

TEST_CASE("skew is the cross product and unskew inverts it") {
  std::mt19937 rng(1);
  const Vec3d a = random_vector(rng, 1), b = random_vector(rng, 1);
  CHECK_CLOSE(skew<double>(a) * b, a.cross(b), 1e-15);
  CHECK_CLOSE(unskew<double>(skew<double>(a)), a, 1e-15);
}

TEST_CASE("exp_se3 equals the matrix exponential of [S] theta") {
  std::mt19937 rng(2);
  for (int k = 0; k < 20; ++k) {
    Vec6d S;
    S << random_vector(rng, 2), random_vector(rng, 2);
    if (k % 5 == 0) S.head<3>().setZero();  // pure translations too
    const double theta = random_state(rng, 1, 3.0)[0];
    const Mat4<double> expected = (se3_matrix(S) * theta).exp();
    CHECK_CLOSE(exp_se3<double>(S, theta).matrix(), expected, 1e-12);
  }
}

TEST_CASE("Ad_T and ad_V act as their 6x6 matrices, and Ad is the conjugation of twists") {
  std::mt19937 rng(3);
  const Transform<double> T{random_rotation(rng), random_vector(rng, 1)};
  Vec6d V, X;
  V << random_vector(rng, 1), random_vector(rng, 1);
  X << random_vector(rng, 1), random_vector(rng, 1);
  CHECK_CLOSE(T.act(V), T.adjoint() * V, 1e-14);
  CHECK_CLOSE(T.act_transpose(V), T.adjoint().transpose() * V, 1e-14);
  CHECK_CLOSE(ad<double>(V, X), ad_matrix<double>(V) * X, 1e-14);
  CHECK_CLOSE(ad_transpose<double>(V, X), ad_matrix<double>(V).transpose() * X, 1e-14);
  // [Ad_T V] = T [V] T^-1 and [ad_V X] = [V][X] - [X][V].
  const Mat4<double> Tm = T.matrix();
  CHECK_CLOSE(se3_matrix(T.act(V)), Tm * se3_matrix(V) * Tm.inverse(), 1e-13);
  CHECK_CLOSE(se3_matrix(ad<double>(V, X)), se3_matrix(V) * se3_matrix(X) - se3_matrix(X) * se3_matrix(V), 1e-13);
  CHECK_CLOSE((T * T.inverse()).matrix(), Mat4<double>::Identity(), 1e-14);
}

TEST_CASE("spatial inertia: Steiner's theorem, G V, and change of frame") {
  std::mt19937 rng(4);
  const SpatialInertia<double> G = random_inertia(rng);
  const Mat6<double> Gm = G.matrix();
  CHECK_CLOSE(Gm, Gm.transpose(), 1e-15);
  CHECK(Gm.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() > 0);
  Vec6d V;
  V << random_vector(rng, 1), random_vector(rng, 1);
  CHECK_CLOSE(G * V, Gm * V, 1e-14);
  CHECK_CLOSE(SpatialInertia<double>::from_matrix(Gm).matrix(), Gm, 1e-15);
  // The notes: G_a = [Ad_T_ba]^T G_b [Ad_T_ba].
  const Transform<double> T{random_rotation(rng), random_vector(rng, 1)};
  CHECK_CLOSE(G.transformed_by(T).matrix(), T.adjoint().transpose() * Gm * T.adjoint(), 1e-13);
  CHECK_CLOSE(congruence_ad<double>(T, Gm), T.adjoint().transpose() * Gm * T.adjoint(), 1e-13);
  // Steiner: a point mass m at c has I = m (c^T c I3 - c c^T) about the origin.
  const Vec3d c(0.1, -0.2, 0.3);
  const auto P = SpatialInertia<double>::from_com(2.0, c, Mat3d::Zero());
  CHECK_CLOSE(P.I, 2.0 * (c.squaredNorm() * Mat3d::Identity() - c * c.transpose()), 1e-15);
  CHECK_CLOSE(P.com(), c, 1e-15);
}

TEST_CASE("JointMotion gives exp(-[A] theta) M for revolute, prismatic and pitched screws") {
  std::mt19937 rng(5);
  for (int k = 0; k < 30; ++k) {
    const Transform<double> M{random_rotation(rng), random_vector(rng, 1)};
    Vec6d A;
    A << random_vector(rng, 1), random_vector(rng, 1);
    if (k % 3 == 0) A.head<3>().setZero();
    const double theta = random_state(rng, 1, 3.0)[0];
    Transform<double> T;
    JointMotion<double>::make(A, M).transform(theta, T);
    CHECK_CLOSE(T.matrix(), (exp_se3<double>(A, -theta) * M).matrix(), 1e-13);
  }
}
