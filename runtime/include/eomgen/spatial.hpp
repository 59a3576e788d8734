// SE(3) and se(3) in the conventions of the notes: a twist is V = (omega, v), a wrench is
// F = (m, f), angular part first. Everything is templated on the scalar and works on fixed-size
// Eigen types only, so nothing here allocates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

// The small spatial operations below sit in every inner loop. g++ would call them out of line;
// clang inlines them by itself and schedules CRBA worse when forced (measured with bench/).
#if defined(__GNUC__) && !defined(__clang__)
#define EOMGEN_INLINE inline __attribute__((always_inline))
#else
#define EOMGEN_INLINE inline
#endif

namespace eomgen {

template <class S> using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S> using Vec6 = Eigen::Matrix<S, 6, 1>;
template <class S> using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S> using Mat4 = Eigen::Matrix<S, 4, 4>;
template <class S> using Mat6 = Eigen::Matrix<S, 6, 6>;
/// A twist (omega, v) and a wrench (m, f): six numbers, angular part first.
template <class S> using Twist = Vec6<S>;
template <class S> using Wrench = Vec6<S>;

/// [w]: the skew-symmetric matrix with [w] x = w cross x.
template <class S> Mat3<S> skew(const Vec3<S>& w) {
  Mat3<S> W;
  W << S(0), -w.z(), w.y(),  //
      w.z(), S(0), -w.x(),   //
      -w.y(), w.x(), S(0);
  return W;
}

/// The vector of a skew-symmetric matrix (the inverse of skew).
template <class S> Vec3<S> unskew(const Mat3<S>& W) { return Vec3<S>(W(2, 1), W(0, 2), W(1, 0)); }

/// A rigid transform T = (R, p) in SE(3): T x = R x + p. T_ab is the pose of {b} in {a}.
template <class S> struct Transform {
  Mat3<S> R = Mat3<S>::Identity();
  Vec3<S> p = Vec3<S>::Zero();

  static Transform identity() { return {}; }
  static Transform from_matrix(const Mat4<S>& T) { return {T.template topLeftCorner<3, 3>(), T.template topRightCorner<3, 1>()}; }
  Mat4<S> matrix() const {
    Mat4<S> T = Mat4<S>::Identity();
    T.template topLeftCorner<3, 3>() = R;
    T.template topRightCorner<3, 1>() = p;
    return T;
  }
  Transform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }

  // act and act_transpose are written out in scalars: they sit in every inner loop of the
  // runtime, and Eigen's small temporaries cost store-forwarding stalls there.

  /// Ad_T V: the twist V of frame {b} expressed in {a}, for T = T_ab.
  template <class D> EOMGEN_INLINE Vec6<S> act(const Eigen::MatrixBase<D>& V) const {
    const S w0 = R(0, 0) * V[0] + R(0, 1) * V[1] + R(0, 2) * V[2];
    const S w1 = R(1, 0) * V[0] + R(1, 1) * V[1] + R(1, 2) * V[2];
    const S w2 = R(2, 0) * V[0] + R(2, 1) * V[1] + R(2, 2) * V[2];
    Vec6<S> out;
    out[0] = w0;
    out[1] = w1;
    out[2] = w2;
    out[3] = R(0, 0) * V[3] + R(0, 1) * V[4] + R(0, 2) * V[5] + (p[1] * w2 - p[2] * w1);
    out[4] = R(1, 0) * V[3] + R(1, 1) * V[4] + R(1, 2) * V[5] + (p[2] * w0 - p[0] * w2);
    out[5] = R(2, 0) * V[3] + R(2, 1) * V[4] + R(2, 2) * V[5] + (p[0] * w1 - p[1] * w0);
    return out;
  }
  /// Ad_T^T F: a wrench F given in {a} expressed in {b}, for T = T_ab.
  template <class D> EOMGEN_INLINE Vec6<S> act_transpose(const Eigen::MatrixBase<D>& F) const {
    const S f0 = F[3], f1 = F[4], f2 = F[5];
    const S m0 = F[0] - (p[1] * f2 - p[2] * f1);
    const S m1 = F[1] - (p[2] * f0 - p[0] * f2);
    const S m2 = F[2] - (p[0] * f1 - p[1] * f0);
    Vec6<S> out;
    out[0] = R(0, 0) * m0 + R(1, 0) * m1 + R(2, 0) * m2;
    out[1] = R(0, 1) * m0 + R(1, 1) * m1 + R(2, 1) * m2;
    out[2] = R(0, 2) * m0 + R(1, 2) * m1 + R(2, 2) * m2;
    out[3] = R(0, 0) * f0 + R(1, 0) * f1 + R(2, 0) * f2;
    out[4] = R(0, 1) * f0 + R(1, 1) * f1 + R(2, 1) * f2;
    out[5] = R(0, 2) * f0 + R(1, 2) * f1 + R(2, 2) * f2;
    return out;
  }
  /// The 6x6 matrix [Ad_T] = [[R, 0], [[p] R, R]].
  Mat6<S> adjoint() const {
    Mat6<S> A = Mat6<S>::Zero();
    A.template topLeftCorner<3, 3>() = R;
    A.template bottomRightCorner<3, 3>() = R;
    A.template bottomLeftCorner<3, 3>() = skew<S>(p) * R;
    return A;
  }
};

/// [ad_V] = [[ [w], 0 ], [ [v], [w] ]] for V = (w, v).
template <class S> Mat6<S> ad_matrix(const Vec6<S>& V) {
  Mat6<S> A = Mat6<S>::Zero();
  const Mat3<S> W = skew<S>(V.template head<3>());
  A.template topLeftCorner<3, 3>() = W;
  A.template bottomRightCorner<3, 3>() = W;
  A.template bottomLeftCorner<3, 3>() = skew<S>(V.template tail<3>());
  return A;
}

/// [ad_V] X, the Lie bracket of twists V = (w, v) and X = (x, y): (w x x, v x x + w x y).
template <class S> EOMGEN_INLINE Vec6<S> ad(const Vec6<S>& V, const Vec6<S>& X) {
  Vec6<S> out;
  out[0] = V[1] * X[2] - V[2] * X[1];
  out[1] = V[2] * X[0] - V[0] * X[2];
  out[2] = V[0] * X[1] - V[1] * X[0];
  out[3] = V[4] * X[2] - V[5] * X[1] + V[1] * X[5] - V[2] * X[4];
  out[4] = V[5] * X[0] - V[3] * X[2] + V[2] * X[3] - V[0] * X[5];
  out[5] = V[3] * X[1] - V[4] * X[0] + V[0] * X[4] - V[1] * X[3];
  return out;
}

/// [ad_V]^T F for a twist V = (w, v) and a wrench F = (n, f): -(w x n + v x f, w x f).
template <class S> EOMGEN_INLINE Vec6<S> ad_transpose(const Vec6<S>& V, const Vec6<S>& F) {
  Vec6<S> out;
  out[0] = -(V[1] * F[2] - V[2] * F[1] + V[4] * F[5] - V[5] * F[4]);
  out[1] = -(V[2] * F[0] - V[0] * F[2] + V[5] * F[3] - V[3] * F[5]);
  out[2] = -(V[0] * F[1] - V[1] * F[0] + V[3] * F[4] - V[4] * F[3]);
  out[3] = -(V[1] * F[5] - V[2] * F[4]);
  out[4] = -(V[2] * F[3] - V[0] * F[5]);
  out[5] = -(V[0] * F[4] - V[1] * F[3]);
  return out;
}

/// exp([w] theta) for a unit axis w (Rodrigues' formula).
template <class S> Mat3<S> exp_so3(const Vec3<S>& w_unit, const S& theta) {
  using std::cos;
  using std::sin;
  const Mat3<S> W = skew<S>(w_unit);
  return Mat3<S>::Identity() + sin(theta) * W + (S(1) - cos(theta)) * W * W;
}

/// exp([S] theta) for a screw axis S = (w, v): the closed form of the notes, for any |w|
/// (|w| = 0 is a pure translation).
template <class S> Transform<S> exp_se3(const Vec6<S>& screw, const S& theta) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Vec3<S> w = screw.template head<3>();
  const Vec3<S> v = screw.template tail<3>();
  const S wn = w.norm();
  if (wn == S(0)) return {Mat3<S>::Identity(), v * theta};
  const Vec3<S> wu = w / wn;
  const Vec3<S> vu = v / wn;
  const S phi = theta * wn;
  const Mat3<S> W = skew<S>(wu);
  const Mat3<S> W2 = W * W;
  const S s = sin(phi), c = cos(phi);
  Transform<S> T;
  T.R = Mat3<S>::Identity() + s * W + (S(1) - c) * W2;
  T.p = (phi * Mat3<S>::Identity() + (S(1) - c) * W + (phi - s) * W2) * vu;
  return T;
}

/// A spatial inertia about the origin of its frame, in the compact form (m, h, I):
/// G = [[I, [h]], [[h]^T, m I3]] with h = m c (c the centre of mass) and I the rotational inertia
/// about the frame's origin. At the centre of mass h = 0 and G = diag(I_c, m I3), as in the notes.
template <class S> struct SpatialInertia {
  S m = S(0);
  Vec3<S> h = Vec3<S>::Zero();
  Mat3<S> I = Mat3<S>::Zero();

  /// Mass m with its centre of mass at c, and rotational inertia I_c about the centre of mass
  /// (axes of this frame): Steiner's theorem I = I_c + m [c]^T [c].
  static SpatialInertia from_com(const S& m, const Vec3<S>& c, const Mat3<S>& I_c) {
    const Mat3<S> C = skew<S>(c);
    return {m, m * c, I_c - m * C * C};
  }
  /// Reads the compact form off a 6x6 spatial inertia matrix of the structure above.
  static SpatialInertia from_matrix(const Mat6<S>& G) {
    SpatialInertia out;
    out.m = G(3, 3);
    out.h = unskew<S>(Mat3<S>(G.template topRightCorner<3, 3>()));
    out.I = G.template topLeftCorner<3, 3>();
    return out;
  }
  Mat6<S> matrix() const {
    Mat6<S> G;
    const Mat3<S> H = skew<S>(h);
    G << I, H, H.transpose(), m * Mat3<S>::Identity();
    return G;
  }
  Vec3<S> com() const { return m == S(0) ? Vec3<S>::Zero() : Vec3<S>(h / m); }

  /// G V for a twist V = (w, v): the momentum (I w + h x v, m v - h x w).
  EOMGEN_INLINE Vec6<S> operator*(const Vec6<S>& V) const {
    Vec6<S> out;
    out[0] = I(0, 0) * V[0] + I(0, 1) * V[1] + I(0, 2) * V[2] + (h[1] * V[5] - h[2] * V[4]);
    out[1] = I(1, 0) * V[0] + I(1, 1) * V[1] + I(1, 2) * V[2] + (h[2] * V[3] - h[0] * V[5]);
    out[2] = I(2, 0) * V[0] + I(2, 1) * V[1] + I(2, 2) * V[2] + (h[0] * V[4] - h[1] * V[3]);
    out[3] = m * V[3] - (h[1] * V[2] - h[2] * V[1]);
    out[4] = m * V[4] - (h[2] * V[0] - h[0] * V[2]);
    out[5] = m * V[5] - (h[0] * V[1] - h[1] * V[0]);
    return out;
  }
  SpatialInertia& operator+=(const SpatialInertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }

  /// Ad_T^T G Ad_T for T = T_ab: this inertia, given in {a}, expressed in {b}.
  SpatialInertia transformed_by(const Transform<S>& T_ab) const {
    // Pose of {a} in {b}: rotation Rt = R^T, origin pt = -R^T p.
    const Mat3<S> Rt = T_ab.R.transpose();
    const Vec3<S> pt = -(Rt * T_ab.p);
    const Vec3<S> k = Rt * h;
    SpatialInertia out;
    out.m = m;
    out.h = k + m * pt;
    // I' = Rt I Rt^T - ([k][pt] + [pt][k]) - m [pt][pt], with [a][b] = b a^T - (a.b) I3.
    const S kp = k.dot(pt);
    out.I.noalias() = Rt * I * Rt.transpose();
    out.I -= pt * k.transpose() + k * pt.transpose() - (S(2) * kp) * Mat3<S>::Identity();
    out.I -= m * (pt * pt.transpose() - pt.squaredNorm() * Mat3<S>::Identity());
    return out;
  }
};

/// Ad_T^T X Ad_T for a general 6x6 matrix X (used for articulated-body inertias), blockwise:
/// with X = [[A, B], [B^T, C]] and P = [p], the result is
/// [[R^T (A + B P - P B^T - P C P) R, R^T (B - P C) R], [.., R^T C R]].
template <class S> Mat6<S> congruence_ad(const Transform<S>& T, const Mat6<S>& X) {
  const Mat3<S> P = skew<S>(T.p);
  const Mat3<S> A = X.template topLeftCorner<3, 3>();
  const Mat3<S> B = X.template topRightCorner<3, 3>();
  const Mat3<S> C = X.template bottomRightCorner<3, 3>();
  const Mat3<S> PC = P * C;
  const Mat3<S> Bp = B - PC;
  const Mat3<S> Ap = A + B * P - P * B.transpose() - PC * P;
  const Mat3<S> Rt = T.R.transpose();
  Mat6<S> out;
  out.template topLeftCorner<3, 3>().noalias() = Rt * Ap * T.R;
  out.template topRightCorner<3, 3>().noalias() = Rt * Bp * T.R;
  out.template bottomLeftCorner<3, 3>() = out.template topRightCorner<3, 3>().transpose();
  out.template bottomRightCorner<3, 3>().noalias() = Rt * C * T.R;
  return out;
}

}  // namespace eomgen
