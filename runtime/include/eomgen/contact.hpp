// Contact dynamics: forward dynamics under rigid point contacts, the impulse at an impact, and a
// tip's operational-space inertia. References: R. Featherstone, "Rigid Body Dynamics Algorithms",
// Springer 2008, ch. 8 (the constraint's Schur complement J M^-1 J^T) and ch. 11 (contact and
// impact); O. Khatib, "A unified approach for motion and force control of robot manipulators:
// the operational space formulation", IEEE J. Robotics and Automation 3(1), 1987 (Lambda);
// J. Baumgarte, "Stabilization of constraints and integrals of motion in dynamical systems",
// Computer Methods in Applied Mechanics and Engineering 1(1), 1972. The damping is Pinocchio's
// (forwardDynamics and impulseDynamics' inv_damping), with a fixed relative size.
//
// Frames and signs. A point contact k acts at the origin of tips[frames[k]]: its Jacobian J_k is
// contact_jacobian's (3 x nv, J_k qd the point's velocity in {0}) and its Jdot qd is
// contact_jacobian_dot_times_qd's. J stacks the J_k (nc = 3 x frames rows), in the frames' order.
// lambda_k is the force the environment (the ground) exerts on the robot at the point, in {0}'s
// axes, so that
//   M qdd + h = tau + J^T lambda,                                    h = rnea(q, qd, 0)
// (the opposite sign to rnea's F_tip, the wrench the tip applies to the environment: one contact
// is rnea's F_tip = (0, -R_{0,tip}^T lambda_k) at that tip).
//
// The damping. With K = J M^-1 J^T (positive semidefinite: singular where contacts are redundant,
// a tip listed twice, or more constraints than the robot has velocities), every solve here is of
//   (K + mu I) lambda = b,   mu = 10^4 eps tr(K) / nc   (eps the scalar's epsilon: 2.2e-12 times
// K's mean eigenvalue in double; mu = 1 when K = 0, where b = 0 too),
// by Cholesky, which then never fails, refined once (iterated Tikhonov, a proximal-point step):
//   lambda_1 = (K + mu I)^-1 b,   lambda = lambda_1 + (K + mu I)^-1 (b - K lambda_1).
// Each step is the KKT system [[M, -J^T], [J, mu I]] (qdd, lambda) = (tau - h, -Jdot qd + mu
// lambda_prev), lambda_prev = 0 then lambda_1; the constraints are met up to
// J qdd + Jdot qd = -mu^2 (K + mu I)^-2 b (data.contact_mu holds mu). Where K is regular, lambda
// is then the rigid one to (mu / sigma_min(K))^2 relatively, below roundoff unless K's condition
// number passes 10^5 or so. Where it is singular, lambda is the regularized force: where some
// force meets every constraint it tends, as mu -> 0, to the minimum-norm one (a tip listed twice:
// each listing takes half of the one force; how the half splits between the two carries roundoff
// over mu, 1e-4 relatively), and it meets them to mu^2 / sigma^2 of the nonzero eigenvalues
// sigma. Where the velocity already breaks redundant constraints (no force meets them all: J qd
// off what the contacts allow), the least-squares residual stays, and lambda has a component of
// about 2 |residual| / mu along J^T's null space, forces that cancel and move nothing but cost qdd
// digits (eps |J| |lambda|): list independent contacts there.
//
// Data holds room for as many frames as the model has tips (each once); a longer list grows it on
// that call (an allocation), and calls with as many frames after it allocate nothing.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "eomgen/crba.hpp"
#include "eomgen/kinematics.hpp"
#include "eomgen/model.hpp"
#include "eomgen/rnea.hpp"

namespace eomgen {

/// The tips at which point contacts act: indices into model.tips, in order, a tip possibly more
/// than once. Any contiguous int vector (Eigen::VectorXi, Eigen::Vector4i, a segment), not copied.
using ContactFrames = Eigen::Ref<const Eigen::VectorXi>;

namespace detail {
[[noreturn]] inline void throw_wrong_frame(const char* function, Eigen::Index k, int frame, std::size_t tips) {
  throw std::invalid_argument(std::string(function) + ": frames[" + std::to_string(k) + "] is " + std::to_string(frame) +
                              ", expected 0 <= frame < " + std::to_string(tips) + " (the model's tips)");
}

/// Throws std::invalid_argument unless every frame indexes one of model.tips.
template <class S> void check_frames(const char* function, const Model<S>& model, const ContactFrames& frames) {
  for (Eigen::Index k = 0; k < frames.size(); ++k)
    if (frames[k] < 0 || static_cast<std::size_t>(frames[k]) >= model.tips.size())
      throw_wrong_frame(function, k, frames[k], model.tips.size());
}

/// Room in data for `frames` contact frames: grows the contact buffers if they have less.
template <class S> void reserve_contacts(Data<S>& data, Eigen::Index frames) {
  if (frames <= data.contact_capacity) return;
  const Eigen::Index n = data.Jc.cols(), nc = 3 * frames;
  data.contact_capacity = frames;
  data.Jc.setZero(nc, n);
  data.MinvJt.setZero(n, nc);
  data.Kc.setZero(nc, nc);
  data.gamma.setZero(nc);
  data.lambda_c.setZero(nc);
  data.r_c.setZero(nc);
}

/// The top 3 x frames rows of data.Jc: the frames' contact Jacobians at q, stacked; with qd, the
/// same entries of data.gamma: their Jdot qd.
template <class S>
void stack_contacts(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>* qd,
                    const ContactFrames& frames) {
  for (Eigen::Index k = 0; k < frames.size(); ++k) {
    contact_jacobian(model, data, q, data.J3, frames[k]);
    data.Jc.middleRows(3 * k, 3) = data.J3;
    if (qd) data.gamma.template segment<3>(3 * k) = contact_jacobian_dot_times_qd(model, data, q, *qd, frames[k]);
  }
}

/// With M already factored in data.ldlt and the top nc rows of data.Jc stacked: data.MinvJt's
/// first nc columns = M^-1 Jc^T, data.Kc's top-left nc x nc block = the Cholesky factor of
/// K + mu I (lower triangle), and data.contact_mu = mu (see the top of this file).
template <class S> void factor_contacts(Data<S>& data, Eigen::Index nc) {
  auto Y = data.MinvJt.leftCols(nc);
  Y = data.Jc.topRows(nc).transpose();
  data.ldlt.solveInPlace(Y);
  auto K = data.Kc.topLeftCorner(nc, nc);
  K.noalias() = data.Jc.topRows(nc) * Y;
  const S trace = K.trace();
  data.contact_mu = trace > S(0) ? S(1e4) * Eigen::NumTraits<S>::epsilon() * trace / S(nc) : S(1);
  K.diagonal().array() += data.contact_mu;
  Eigen::Ref<MatrixX<S>> factor(K);
  Eigen::LLT<Eigen::Ref<MatrixX<S>>> llt(factor);  // in place, into K's lower triangle
}

/// x = (K + mu I)^-1 x with the factor of factor_contacts, refined once: with b the x given,
/// x += (K + mu I)^-1 (b - K x), K x as Jc (M^-1 Jc^T x). Writes data.r_c and data.v_c.
template <class S, class X> void solve_contacts(Data<S>& data, Eigen::Index nc, X&& x) {
  const auto L = data.Kc.topLeftCorner(nc, nc).template triangularView<Eigen::Lower>();
  auto r = data.r_c.head(nc);
  r = x;
  L.solveInPlace(x);
  L.transpose().solveInPlace(x);
  data.v_c.noalias() = data.MinvJt.leftCols(nc) * x;
  r.noalias() -= data.Jc.topRows(nc) * data.v_c;
  L.solveInPlace(r);
  L.transpose().solveInPlace(r);
  x += r;
}
}  // namespace detail

/// Forward dynamics under rigid point contacts at the origins of tips[frames[k]]: qdd (nv) and
/// lambda (3 x frames: the ground's force on the robot at each point, in {0}, see the top of this
/// file) such that
///   M qdd + h = tau + J^T lambda,   J qdd + Jdot qd + 2 baumgarte J qd = 0,
/// the second the contacts' accelerations held at zero (to the damping, see the top of this
/// file). baumgarte = alpha >= 0 (1/s, zero by default) adds Baumgarte's velocity term: a contact
/// point's drift velocity then decays as exp(-2 alpha t) instead of staying (there is no position
/// term: a point contact carries no reference position). Solved by the Schur complement:
/// M = LDL^T (crba, as forward_dynamics), qdd_free = M^-1 (tau - h), K lambda = -(J qdd_free +
/// Jdot qd + 2 alpha J qd) by the damped, refined solve, qdd = qdd_free + M^-1 J^T lambda. Writes
/// data's contact buffers, data.rhs = tau - h, data.qdd = qdd_free, data.Mq and data.ldlt.
template <class S>
void contact_forward_dynamics(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd,
                              const VecRef<S>& tau, const ContactFrames& frames, VectorX<S>& qdd, VectorX<S>& lambda,
                              const typename non_deduced<S>::type& baumgarte = S(0)) {
  const char* const name = "contact_forward_dynamics";
  const Eigen::Index nc = 3 * frames.size();
  detail::check_q(name, model, q);
  detail::check_v(name, "qd", model, qd);
  detail::check_v(name, "tau", model, tau);
  detail::check_frames(name, model, frames);
  detail::check_v(name, "qdd", model, qdd);
  detail::check_size(name, "lambda", lambda.size(), "3 x frames", nc);
  detail::reserve_contacts(data, frames.size());
  detail::stack_contacts(model, data, q, &qd, frames);
  detail::rnea_coupled(model, data, q, qd, data.zero, model.gravity, Vec6<S>::Zero(), 0, data.rhs);
  data.rhs = tau - data.rhs;
  data.ldlt.compute(crba(model, data, q));
  data.qdd = data.ldlt.solve(data.rhs);
  qdd = data.qdd;
  if (nc == 0) return;
  detail::factor_contacts(data, nc);
  auto lam = data.lambda_c.head(nc);
  const auto J = data.Jc.topRows(nc);
  lam.noalias() = J * data.qdd;
  if (baumgarte != S(0)) lam.noalias() += (S(2) * baumgarte) * (J * qd);
  lam = -(lam + data.gamma.head(nc));
  detail::solve_contacts(data, nc, lam);
  qdd.noalias() += data.MinvJt.leftCols(nc) * lam;
  lambda = lam;
}

/// The impulse of rigid point contacts at the origins of tips[frames[k]], struck at velocity
/// qd_minus with restitution e (0: plastic, the points stop; 1: they bounce back at the speed
/// they came): qd_plus (nv) and impulse (3 x frames, N s: the ground's impulse on the robot at
/// each point, in {0}) such that
///   M (qd_plus - qd_minus) = J^T impulse,   J qd_plus = -e J qd_minus (to the damping),
/// by the same damped Schur complement as contact_forward_dynamics: K impulse = -(1 + e) J qd_minus,
/// qd_plus = qd_minus + M^-1 J^T impulse. Every listed point takes the
/// impulse, approaching or not (a frame list is the set of active contacts). Writes data's
/// contact buffers, data.Mq and data.ldlt.
template <class S>
void impulse_dynamics(const Model<S>& model, Data<S>& data, const VecRef<S>& q, const VecRef<S>& qd_minus,
                      const typename non_deduced<S>::type& restitution, const ContactFrames& frames,
                      VectorX<S>& qd_plus, VectorX<S>& impulse) {
  const char* const name = "impulse_dynamics";
  const Eigen::Index nc = 3 * frames.size();
  detail::check_q(name, model, q);
  detail::check_v(name, "qd_minus", model, qd_minus);
  detail::check_frames(name, model, frames);
  detail::check_v(name, "qd_plus", model, qd_plus);
  detail::check_size(name, "impulse", impulse.size(), "3 x frames", nc);
  detail::reserve_contacts(data, frames.size());
  detail::stack_contacts<S>(model, data, q, nullptr, frames);
  data.ldlt.compute(crba(model, data, q));
  qd_plus = qd_minus;
  if (nc == 0) return;
  detail::factor_contacts(data, nc);
  auto imp = data.lambda_c.head(nc);
  imp.noalias() = data.Jc.topRows(nc) * qd_minus;
  imp *= -(S(1) + restitution);
  detail::solve_contacts(data, nc, imp);
  qd_plus.noalias() += data.MinvJt.leftCols(nc) * imp;
  impulse = imp;
}

/// Lambda^-1 = J_b M^-1 J_b^T (6 x 6, symmetric), J_b body_jacobian's of tips[tip]: twists and
/// wrenches in the tip's frame, angular first. A wrench F on the tip (about its origin, in its
/// axes) changes the tip's body acceleration by Lambda^-1 F. Writes data.J6, data.MinvJ6t,
/// data.Mq and data.ldlt.
template <class S>
void operational_space_inertia_inverse(const Model<S>& model, Data<S>& data, const VecRef<S>& q, int tip,
                                       Mat6<S>& Linv) {
  const char* const name = "operational_space_inertia_inverse";
  detail::check_q(name, model, q);
  detail::check_tip(name, model, tip);
  body_jacobian(model, data, q, data.J6, tip);
  data.ldlt.compute(crba(model, data, q));
  data.MinvJ6t = data.J6.transpose();
  data.ldlt.solveInPlace(data.MinvJ6t);
  const Mat6<S> product = data.J6 * data.MinvJ6t;
  Linv = S(0.5) * (product + product.transpose());  // symmetric to the last bit
}

/// Lambda, the tip's operational-space inertia (Khatib): the inverse of
/// operational_space_inertia_inverse's Lambda^-1, in the tip's frame, F = Lambda Vdot. Where
/// Lambda^-1 is singular (a tip moved by fewer than six velocities, or at a singularity of J_b)
/// it is regularized as a pseudo-inverse: with Lambda^-1 = sum_i sigma_i v_i v_i^T,
/// Lambda = sum over sigma_i >= delta of v_i v_i^T / sigma_i, delta = sqrt(eps) sigma_max
/// (1.5e-8 sigma_max in double). So Lambda is bounded by 1 / delta, zero on the directions the tip
/// cannot accelerate in (a wrench there moves no joint: J_b^T F = 0), and the exact inverse where
/// every sigma_i >= delta. Not damped (sigma / (sigma^2 + delta^2)): the null space's eigenvalues
/// are roundoff, +-1e-16 sigma_max, and a damped inverse turns them into entries of 1 / sigma_max.
/// Writes what operational_space_inertia_inverse writes.
template <class S>
void operational_space_inertia(const Model<S>& model, Data<S>& data, const VecRef<S>& q, int tip, Mat6<S>& Lambda) {
  using std::sqrt;
  const char* const name = "operational_space_inertia";
  detail::check_q(name, model, q);
  detail::check_tip(name, model, tip);
  Mat6<S> Linv;
  operational_space_inertia_inverse(model, data, q, tip, Linv);
  const Eigen::SelfAdjointEigenSolver<Mat6<S>> eigen(Linv);
  const Vec6<S>& sigma = eigen.eigenvalues();  // ascending
  const S delta = sqrt(Eigen::NumTraits<S>::epsilon()) * sigma[5];
  Vec6<S> f;
  // Below delta, the null space (and all six for Lambda^-1 = 0: a tip on a fixed base).
  for (int i = 0; i < 6; ++i) f[i] = sigma[i] >= delta && sigma[i] > S(0) ? S(1) / sigma[i] : S(0);
  Lambda.noalias() = eigen.eigenvectors() * f.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace eomgen
