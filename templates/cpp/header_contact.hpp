// ---------------------------------------------------------------------------------------------
// Contact dynamics and operational-space inertia: numeric algorithms over the functions above
// (dynamics_terms, mass_matrix, body_jacobian, contact_jacobian and its bias), with M factored as
// L^T D L along velocity_parent (no fill-in on a tree) and the contacts' Schur complement
// K = J M^-1 J^T = W^T D^-1 W, W = L^-T J^T, solved by Cholesky.
//
// Frames and signs. A point contact at frame F acts at the origin of tip frame_names[F]: J stacks
// contact_jacobian<F> of each frame in the list's order (3 rows each; a frame may be listed twice),
// and lambda is the force the environment (the ground) exerts on the robot at each point, in {0}:
//   M qdd + h = tau + J^T lambda.
// The damping. K is singular where contacts are redundant (a frame listed twice, more constraints
// than velocities); every solve is of (K + mu I) x = b, mu = 1e4 eps tr(K) / (3 frames) (2.2e-12
// of K's mean eigenvalue in double), refined once, x += (K + mu I)^-1 (b - K x). Where K is
// regular, x is the rigid solution to (mu / sigma_min(K))^2 relatively, below roundoff unless K's
// condition number passes 1e5; where it is singular, the regularized (minimum-norm-like) force,
// and nothing fails. Where the velocity already breaks redundant constraints, no force meets them
// all: list independent contacts there.
// Branches on data: none but the Jacobi sweeps of operational_space_inertia (until converged).
// Products are Eigen's lazy (coefficient-based) ones: its matrix-vector kernels warn under g++
// -march=native -Werror (AVX-512 intrinsics), and these sizes gain nothing from them.

/// False where M is singular for any Params (these functions then fail to compile, saying so);
/// unlike has_forward_dynamics, true whether or not --functions kept forward_dynamics.
constexpr bool has_contact_dynamics = $has_contact_dynamics$;
/// velocity_parent's paths, for the factorization's loops.
inline constexpr detail::TreePaths<nv> velocity_paths = detail::tree_paths(velocity_parent);

/// contact_forward_dynamics' result: the accelerations and, 3 per frame in the frames' order, the
/// ground's force on the robot at each contact point, in {0}.
template <class S, int Frames> struct ContactDynamics {
  Vector<S> qdd;
  Eigen::Matrix<S, 3 * Frames, 1> lambda;
};
/// impulse_dynamics' result: the velocities after the impact and, 3 per frame, the ground's
/// impulse on the robot at each contact point, in {0} (N s).
template <class S, int Frames> struct ImpulseDynamics {
  Vector<S> qd_plus;
  Eigen::Matrix<S, 3 * Frames, 1> impulse;
};

namespace detail {
/// The frames' contact Jacobians stacked, 3 rows each in the frames' order.
template <int... Frames, class Q, class P, class S, int C>
void stack_jacobians(const Q& q, const P& p, Eigen::Matrix<S, C, nv>& J) {
  int k = 0;
  ((J.template middleRows<3>(3 * k) = contact_jacobian<Frames>(q, p), ++k), ...);
}
/// Their Jdot qd stacked alike.
template <int... Frames, class Q, class Qd, class P, class S, int C>
void stack_biases(const Q& q, const Qd& qd, const P& p, Eigen::Matrix<S, C, 1>& gamma) {
  int k = 0;
  ((gamma.template segment<3>(3 * k) = contact_jacobian_dot_times_qd<Frames>(q, qd, p), ++k), ...);
}
/// W = L^-T J^T (M = L^T D L), row-major: each step of the tree's solve is one row of C entries.
template <class S, int C> using Solved = Eigen::Matrix<S, nv, C, Eigen::RowMajor>;
/// H = M factored in place (tree_ltdl along velocity_parent), W = L^-T J^T and the Schur
/// complement K = J M^-1 J^T = W^T D^-1 W (half the tree's solve per column, and M^-1 J^T x later
/// as L^-1 D^-1 (W x), one vector's).
template <class S, int C>
void contact_schur(Matrix<S>& H, const Eigen::Matrix<S, C, nv>& J, Solved<S, C>& W, Eigen::Matrix<S, C, C>& K) {
  tree_ltdl(H, velocity_paths);
  W = J.transpose();
  tree_solve_lt_columns<nv, C>(H, velocity_paths, W);
  K.setZero();
  for (int i = 0; i < nv; ++i) {
    const Eigen::Matrix<S, 1, C> scaled = W.row(i) / H(i, i);
    K.noalias() += W.row(i).transpose().lazyProduct(scaled);
  }
}
/// M^-1 J^T x = L^-1 D^-1 (W x).
template <class S, int C>
Vector<S> solve_transposed(const Matrix<S>& H, const Solved<S, C>& W, const Eigen::Matrix<S, C, 1>& x) {
  Vector<S> y = W.lazyProduct(x);
  tree_solve_dl(H, velocity_paths, y);
  return y;
}
/// x = (K + mu I)^-1 x refined once (see above).
template <class S, int C>
void solve_contacts(const Eigen::Matrix<S, C, C>& K, Eigen::Matrix<S, C, 1>& x) {
  Eigen::Matrix<S, C, C> F = K;
  S trace(0);
  for (int i = 0; i < C; ++i) trace += K(i, i);
  const S mu = trace > S(0) ? S(1e4) * Eigen::NumTraits<S>::epsilon() * trace / S(C) : S(1);
  for (int i = 0; i < C; ++i) F(i, i) += mu;
  Eigen::Matrix<S, C, 1> inverse;
  cholesky<C>(F, inverse);
  const Eigen::Matrix<S, C, 1> b = x;
  cholesky_solve<C>(F, inverse, x);
  Eigen::Matrix<S, C, 1> r = b - K.lazyProduct(x);
  cholesky_solve<C>(F, inverse, r);
  x += r;
}
}  // namespace detail

/// Forward dynamics under rigid point contacts at the origins of the tip frames Frames...: qdd and
/// lambda (3 per frame, the ground's force on the robot in {0}) such that M qdd + h = tau + J^T lambda
/// and J qdd + Jdot qd + 2 baumgarte J qd = 0 (to the damping above). baumgarte = alpha >= 0 (1/s)
/// adds Baumgarte's velocity term: a contact point's drift velocity decays as exp(-2 alpha t).
/// By the Schur complement: qdd_free = M^-1 (tau - h), K lambda = -(J qdd_free + Jdot qd +
/// 2 alpha J qd), qdd = qdd_free + M^-1 J^T lambda. No frames: forward dynamics.
template <int... Frames, class Q, class Qd, class Tau, class P = Params, class S = typename Q::Scalar>
ContactDynamics<S, int(sizeof...(Frames))> contact_forward_dynamics(const Eigen::MatrixBase<Q>& q, const Eigen::MatrixBase<Qd>& qd,
                                                                    const Eigen::MatrixBase<Tau>& tau, const S& baumgarte = S(0),
                                                                    const P& p = P{}) {
  static_assert(has_contact_dynamics || sizeof(S) == 0, "contact_forward_dynamics: M is singular for any Params");
  static_assert(((Frames >= 0 && Frames < num_frames) && ...), "contact_forward_dynamics: every frame indexes frame_names");
  constexpr int C = 3 * int(sizeof...(Frames));
  const Vector<S> v = qd;
  const DynamicsTerms<S> terms = dynamics_terms(q, v, p);
  Matrix<S> H = terms.M;
  ContactDynamics<S, int(sizeof...(Frames))> out;
  out.qdd = tau - terms.h;
  if constexpr (C == 0) {
    detail::tree_ltdl(H, velocity_paths);
    detail::tree_solve(H, velocity_paths, out.qdd);
  } else {
    Eigen::Matrix<S, C, nv> J;
    Eigen::Matrix<S, C, 1> gamma;
    detail::stack_jacobians<Frames...>(q, p, J);
    detail::stack_biases<Frames...>(q, v, p, gamma);
    detail::Solved<S, C> W;
    Eigen::Matrix<S, C, C> K;
    detail::contact_schur(H, J, W, K);
    detail::tree_solve(H, velocity_paths, out.qdd);
    const Vector<S> drift = out.qdd + (S(2) * baumgarte) * v;
    out.lambda = -(J.lazyProduct(drift) + gamma);
    detail::solve_contacts(K, out.lambda);
    out.qdd += detail::solve_transposed(H, W, out.lambda);
  }
  return out;
}

/// The impulse of rigid point contacts at the tip frames Frames..., struck at velocity qd_minus
/// with restitution e (0: plastic, the points stop; 1: they bounce back as fast as they came):
/// qd_plus and impulse (3 per frame, N s, the ground's on the robot in {0}) such that
/// M (qd_plus - qd_minus) = J^T impulse and J qd_plus = -e J qd_minus (to the damping above).
/// Every listed point takes the impulse, approaching or not: the list is the set of contacts.
template <int... Frames, class Q, class Qd, class P = Params, class S = typename Q::Scalar>
ImpulseDynamics<S, int(sizeof...(Frames))> impulse_dynamics(const Eigen::MatrixBase<Q>& q, const Eigen::MatrixBase<Qd>& qd_minus,
                                                            const S& restitution, const P& p = P{}) {
  static_assert(has_contact_dynamics || sizeof(S) == 0, "impulse_dynamics: M is singular for any Params");
  static_assert(((Frames >= 0 && Frames < num_frames) && ...), "impulse_dynamics: every frame indexes frame_names");
  constexpr int C = 3 * int(sizeof...(Frames));
  ImpulseDynamics<S, int(sizeof...(Frames))> out;
  out.qd_plus = qd_minus;
  if constexpr (C > 0) {
    Matrix<S> H = mass_matrix(q, p);
    Eigen::Matrix<S, C, nv> J;
    detail::stack_jacobians<Frames...>(q, p, J);
    detail::Solved<S, C> W;
    Eigen::Matrix<S, C, C> K;
    detail::contact_schur(H, J, W, K);
    out.impulse = -(S(1) + restitution) * J.lazyProduct(out.qd_plus);
    detail::solve_contacts(K, out.impulse);
    out.qd_plus += detail::solve_transposed(H, W, out.impulse);
  }
  return out;
}

/// Lambda^-1 = J_b M^-1 J_b^T (6 x 6, symmetric) at tip frame_names[Frame], J_b body_jacobian's:
/// twists and wrenches in the tip's frame, angular first. A wrench F on the tip changes its body
/// acceleration by Lambda^-1 F. Defined wherever M is regular.
template <int Frame = 0, class Q, class P = Params, class S = typename Q::Scalar>
Eigen::Matrix<S, 6, 6> operational_space_inertia_inverse(const Eigen::MatrixBase<Q>& q, const P& p = P{}) {
  static_assert(has_contact_dynamics || sizeof(S) == 0, "operational_space_inertia_inverse: M is singular for any Params");
  static_assert(Frame >= 0 && Frame < num_frames, "operational_space_inertia_inverse: Frame indexes frame_names");
  Matrix<S> H = mass_matrix(q, p);
  const Jacobian<S> J = body_jacobian<Frame>(q, p);
  detail::Solved<S, 6> W;
  Eigen::Matrix<S, 6, 6> K;
  detail::contact_schur(H, J, W, K);  // W^T D^-1 W: symmetric to the last bit
  return K;
}

/// Lambda, the operational-space inertia (Khatib) at tip frame_names[Frame], in its frame: the
/// inverse of operational_space_inertia_inverse, F = Lambda Vdot. Where Lambda^-1 is singular (a
/// tip moved by fewer than six velocities, or at a singularity of J_b), the pseudo-inverse: with
/// Lambda^-1 = sum sigma_i v_i v_i^T (Jacobi's eigenvalues), Lambda = the sum over sigma_i >= delta
/// of v_i v_i^T / sigma_i, delta = sqrt(eps) sigma_max. So Lambda is bounded by 1 / delta, zero on
/// the directions the tip cannot accelerate in, and the exact inverse where every sigma_i >= delta.
template <int Frame = 0, class Q, class P = Params, class S = typename Q::Scalar>
Eigen::Matrix<S, 6, 6> operational_space_inertia(const Eigen::MatrixBase<Q>& q, const P& p = P{}) {
  using std::sqrt;
  static_assert(Frame >= 0 && Frame < num_frames, "operational_space_inertia: Frame indexes frame_names");
  Eigen::Matrix<S, 6, 6> A = operational_space_inertia_inverse<Frame>(q, p), V;
  Eigen::Matrix<S, 6, 1> sigma;
  detail::symmetric_eigen<6>(A, V, sigma);
  const S delta = sqrt(Eigen::NumTraits<S>::epsilon()) * sigma.maxCoeff();
  Eigen::Matrix<S, 6, 1> f;
  for (int i = 0; i < 6; ++i) f[i] = sigma[i] >= delta && sigma[i] > S(0) ? S(1) / sigma[i] : S(0);
  const Eigen::Matrix<S, 6, 6> scaled = V * f.asDiagonal();
  return scaled.lazyProduct(V.transpose());
}
