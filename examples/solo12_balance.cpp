// Standing balance of the Solo-12 quadruped on its generated header (solo12.hpp, made at build time
// by eomgen_generate from robots/urdf/solo12.urdf on a floating base), the controller and the
// simulation written against the header alone.
//
// The robot stands on its four feet, rigid point contacts at the feet's origins. The simulation is
// the header's contact_forward_dynamics<0, 1, 2, 3> (Baumgarte's term holding the feet's drift),
// integrated at 5 kHz: semi-implicit Euler, the base's orientation along the exponential of its
// angular velocity. At t = 0.5 s the trunk is pushed sideways and forwards (a force on the base
// for 0.1 s, through tau's base entries).
//
// The controller, at 1 kHz (zero-order hold), is a whole-body one:
//   - the contact-consistent compensation of h = c + g: the feet's forces lambda that hold the
//     base's six unactuated rows, h_base = J_base^T lambda, the least-norm ones (J the feet's
//     contact_jacobian stacked), and the joints' torques tau_j = h_j - J_j^T lambda;
//   - a joint PD towards the standing posture, which with the feet fixed sets the trunk's pose;
//   - a centre-of-mass PD through the feet: the forces that accelerate the centre of mass by
//     Kc (c_d - c) - Dc cdot (center_of_mass, and its velocity center_of_mass_jacobian qd) are
//     spread over the feet and mapped to torques by J_j^T.
// It prints the centre of mass's largest deviation, when it is back within 1 mm of its set point
// for good, the error at the end, the centroidal momentum (centroidal_momentum_matrix qd), the
// smallest normal force and the largest friction ratio of the feet (the contacts hold if mu >=
// that), and the time per controller call. Exit status 1 unless the centre of mass is within 1 mm
// of its set point for the last 5 s and the feet push on the ground throughout, within a friction
// cone of mu = 0.7.
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "solo12.hpp"

namespace {

using Configuration = solo12::Configuration<double>;
using Vector = solo12::Vector<double>;
constexpr int nj = solo12::num_joints;
using Contacts = Eigen::Matrix<double, 12, solo12::nv>;  // the four feet's contact Jacobians

/// The four feet's contact Jacobians stacked, foot 0's rows first.
Contacts foot_jacobians(const Configuration& q) {
  Contacts J;
  J.middleRows<3>(0) = solo12::contact_jacobian<0>(q);
  J.middleRows<3>(3) = solo12::contact_jacobian<1>(q);
  J.middleRows<3>(6) = solo12::contact_jacobian<2>(q);
  J.middleRows<3>(9) = solo12::contact_jacobian<3>(q);
  return J;
}

/// The standing posture: hips straight, thighs and knees bent (front legs forward, hind legs
/// back), the trunk level with its feet on the ground z = 0.
Configuration standing() {
  Configuration q = Configuration::Zero();
  q[6] = 1;  // the identity quaternion (x, y, z, w)
  const double thigh = 0.8, knee = -1.6;
  for (int leg = 0; leg < 4; ++leg) {
    const double sign = leg < 2 ? 1 : -1;  // FL, FR in front; HL, HR behind
    q[7 + 3 * leg + 1] = sign * thigh;
    q[7 + 3 * leg + 2] = sign * knee;
  }
  const double feet = std::min({solo12::tip_pose<0>(q)(2, 3), solo12::tip_pose<1>(q)(2, 3), solo12::tip_pose<2>(q)(2, 3),
                                solo12::tip_pose<3>(q)(2, 3)});
  q[2] = -feet;
  return q;
}

struct Controller {
  Configuration q_set;
  Eigen::Vector3d com_set;
  // Joint PD (N m/rad, N m s/rad) and centre-of-mass PD (1/s^2, 1/s, per unit mass).
  double kp = 20, kd = 0.6, kc = 60, dc = 12;
  double mass = 0;

  Vector torque(const Configuration& q, const Vector& qd) const {
    const Contacts J = foot_jacobians(q);
    const Vector h = solo12::nonlinear_effects(q, qd);
    // The base's rows are unactuated: the feet's forces hold them, h_base + (CoM task) = J_base^T lambda.
    const Eigen::Matrix<double, 6, 12> G = J.leftCols<6>().transpose();
    const Eigen::Vector3d com = solo12::center_of_mass(q);
    const Eigen::Vector3d com_rate = solo12::center_of_mass_jacobian(q) * qd;
    const Eigen::Vector3d force = mass * (kc * (com_set - com) - dc * com_rate);  // on the centre of mass, in {0}
    // The CoM force shared equally by the feet, its base rows taken up by the least-norm forces.
    Eigen::Matrix<double, 12, 1> lambda_task;
    for (int k = 0; k < 4; ++k) lambda_task.segment<3>(3 * k) = force / 4;
    const Eigen::Matrix<double, 6, 1> rest = h.head<6>() - G * lambda_task;
    const Eigen::Matrix<double, 12, 1> lambda = lambda_task + G.transpose() * (G * G.transpose()).ldlt().solve(rest);
    Vector tau = Vector::Zero();
    tau.tail<nj>() = h.tail<nj>() - J.rightCols<nj>().transpose() * lambda;
    tau.tail<nj>() += kp * (q_set.tail<nj>() - q.tail<nj>()) - kd * qd.tail<nj>();
    return tau;
  }
};

/// q advanced by qd over dt: the base's position by its velocity in {0}, its orientation along the
/// exponential of its angular velocity (in {b}), the joints by their rates.
Configuration integrate(const Configuration& q, const Vector& qd, double dt) {
  Configuration out = q;
  const Eigen::Quaterniond r(q[6], q[3], q[4], q[5]);
  out.head<3>() += r * qd.segment<3>(3) * dt;
  const Eigen::Vector3d w = qd.head<3>() * dt;
  const double angle = w.norm();
  const Eigen::Quaterniond step = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle)) : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond next = (r * step).normalized();
  out[3] = next.x(), out[4] = next.y(), out[5] = next.z(), out[6] = next.w();
  out.tail<nj>() += qd.tail<nj>() * dt;
  return out;
}

}  // namespace

int main() {
  Controller control;
  control.q_set = standing();
  control.com_set = solo12::center_of_mass(control.q_set);
  control.mass = solo12::total_mass();
  Configuration q = control.q_set;
  Vector qd = Vector::Zero();

  const double dt = 2e-4, control_dt = 1e-3, T = 6.0, baumgarte = 20;
  const double push_start = 0.5, push_end = 0.6;
  const Eigen::Vector3d push(2.0, 3.0, 0.0);  // N, in {0}, on the trunk
  const int steps = static_cast<int>(std::lround(T / dt)), per_control = static_cast<int>(std::lround(control_dt / dt));
  Vector tau = Vector::Zero();
  double worst = 0, back = -1, min_normal = 1e9, max_ratio = 0, control_seconds = 0, momentum_end = 0;
  int control_calls = 0;
  for (int step = 0; step <= steps; ++step) {
    const double t = step * dt;
    const double error = (solo12::center_of_mass(q) - control.com_set).norm();
    worst = std::max(worst, error);
    if (t > push_start) {
      if (error > 1e-3) back = -1;
      else if (back < 0) back = t;
    }
    if (step == steps) break;
    if (step % per_control == 0) {
      const auto start = std::chrono::steady_clock::now();
      tau = control.torque(q, qd);
      control_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++control_calls;
    }
    Vector applied = tau;
    if (t >= push_start && t < push_end) {
      // The push as a wrench on the base in {b}: its force turned from {0}, no moment about the origin.
      const Eigen::Quaterniond r(q[6], q[3], q[4], q[5]);
      applied.segment<3>(3) += r.conjugate() * push;
    }
    const auto result = solo12::contact_forward_dynamics<0, 1, 2, 3>(q, qd, applied, baumgarte);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d f = result.lambda.segment<3>(3 * k);
      min_normal = std::min(min_normal, f.z());
      if (f.z() > 0) max_ratio = std::max(max_ratio, f.head<2>().norm() / f.z());
    }
    qd += result.qdd * dt;
    q = integrate(q, qd, dt);
  }
  momentum_end = (solo12::centroidal_momentum_matrix(q) * qd).norm();
  const double final_error = (solo12::center_of_mass(q) - control.com_set).norm();
  // The contacts would hold on a floor of friction coefficient 0.7 (rubber feet on most floors).
  const double mu = 0.7;
  const bool held = back >= 0 && T - back >= 5.0 && min_normal > 0 && max_ratio <= mu;
  std::printf("Solo-12 standing on four feet, pushed with (%.0f, %.0f) N for %.1f s at t = %.1f s; %.1f kg\n", push.x(), push.y(),
              push_end - push_start, push_start, control.mass);
  std::printf("  centre of mass: largest deviation %.2f mm, back within 1 mm at t = %.3f s and there for %.2f s, %.4f mm at the end\n",
              1e3 * worst, back, back >= 0 ? T - back : 0.0, 1e3 * final_error);
  std::printf("  centroidal momentum at the end %.2e; feet: smallest normal force %.2f N, largest friction ratio %.3f\n", momentum_end,
              min_normal, max_ratio);
  std::printf("  controller %.2f us per call (%d calls); %s\n", 1e6 * control_seconds / control_calls, control_calls,
              held ? "PASS" : "FAIL: the centre of mass did not stay within 1 mm for 5 s, or a foot pulled or slid");
  return held ? 0 : 1;
}
