// Computed-torque control of the UR5 on its generated header (ur5.hpp, made at build time by
// eomgen_generate). The control law linearizes the arm by feedback and puts a PD loop around a
// reference acceleration:
//   tau = M(q) (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + c(q, qd) + g(q)
// With a perfect model the tracking error e = q_d - q obeys edd + Kd ed + Kp e = 0 and stays at zero
// from a zero start, up to the effect of the digital loop. The plant is ur5::forward_dynamics
// integrated by RK4 at 1 kHz, tau held over each step (zero-order hold). Two runs: the ideal model,
// and a plant with an unmodelled constant torque disturbance (the UR5's header has no parameters
// to put off). Prints, per run, the RMS and the max tracking error over all joints and steps, and
// the time per controller call.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ur5.hpp"

namespace {

using Vector = ur5::Vector<double>;
using Matrix = ur5::Matrix<double>;

// Kp and Kd are these scalars times the identity: critically damped error dynamics on every
// joint, Kp = wn^2, Kd = 2 wn, with wn = 40 rad/s well below the 1 kHz loop rate.
const double wn = 40.0, Kp = wn * wn, Kd = 2 * wn;
const double dt = 1e-3, T = 5.0;  // 1 kHz for 5 s

// The reference: q_d = q0 + a (1 - cos(w t)) per joint, starting at rest from q0, a pose away from
// the UR5's singularities; each joint swings by 2a = 0.6 to 1.2 rad at 1 to 3 rad/s.
struct Reference {
  Vector q, qd, qdd;
};
Reference reference(double t) {
  const Vector q0 = (Vector() << 0.0, -1.2, 1.5, -1.8, -1.57, 0.0).finished();
  const Vector a = (Vector() << 0.6, 0.4, 0.5, 0.4, 0.3, 0.3).finished();
  const Vector w = (Vector() << 1.0, 1.3, 1.7, 2.1, 2.6, 3.1).finished();
  Reference r;
  for (int i = 0; i < ur5::dof; ++i) {
    r.q[i] = q0[i] + a[i] * (1 - std::cos(w[i] * t));
    r.qd[i] = a[i] * w[i] * std::sin(w[i] * t);
    r.qdd[i] = a[i] * w[i] * w[i] * std::cos(w[i] * t);
  }
  return r;
}

// The controller: computed torque on the generated M, c, g.
Vector computed_torque(const Vector& q, const Vector& qd, const Reference& r) {
  const Vector v = r.qdd + Kd * (r.qd - qd) + Kp * (r.q - q);
  const Matrix M = ur5::mass_matrix(q);
  return M * v + ur5::coriolis_vector(q, qd) + ur5::gravity_vector(q);
}

struct Result {
  double rms, max, ns_per_step;
};

// Simulates T seconds from the reference's initial state; the plant sees tau + tau_dist.
Result simulate(const Vector& tau_dist) {
  const auto plant = [&](const Vector& q, const Vector& qd, const Vector& tau) {
    return ur5::forward_dynamics(q, qd, Vector(tau + tau_dist));  // qdd
  };
  Reference r = reference(0);
  Vector q = r.q, qd = r.qd;
  double sum_e2 = 0, max_e = 0, ns = 0;
  const int steps = static_cast<int>(std::lround(T / dt));
  for (int k = 0; k < steps; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const Vector tau = computed_torque(q, qd, r);
    ns += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();

    // RK4 on x = (q, qd), xd = (qd, qdd), tau constant over the step.
    const Vector k1q = qd, k1v = plant(q, qd, tau);
    const Vector k2q = qd + dt / 2 * k1v, k2v = plant(q + dt / 2 * k1q, k2q, tau);
    const Vector k3q = qd + dt / 2 * k2v, k3v = plant(q + dt / 2 * k2q, k3q, tau);
    const Vector k4q = qd + dt * k3v, k4v = plant(q + dt * k3q, k4q, tau);
    q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);

    r = reference((k + 1) * dt);
    const Vector e = r.q - q;
    sum_e2 += e.squaredNorm();
    max_e = std::fmax(max_e, e.cwiseAbs().maxCoeff());
  }
  return {std::sqrt(sum_e2 / (steps * ur5::dof)), max_e, ns / steps};
}

}  // namespace

int main() {
  // The mismatch: a constant torque the model does not know (N m), as from a payload or cable drag:
  // about 10% of the gravity torque on the shoulder and elbow (31 and 15 N m at the start), 0.1 N m
  // on the wrists. The PD loop leaves a steady error of about M^-1 tau_dist / Kp, largest (4e-3 rad)
  // on wrist 3, whose inertia is only 0.017 kg m^2.
  const Vector tau_dist = (Vector() << 1.0, 3.0, 1.5, 0.1, 0.1, 0.1).finished();
  const Result ideal = simulate(Vector::Zero());
  const Result mismatch = simulate(tau_dist);

  std::printf("UR5 computed-torque control: Kp = %g, Kd = %g, RK4 at %g kHz for %g s\n\n", Kp, Kd,
              1e-3 / dt, T);
  std::printf("%-28s %17s %17s %17s\n", "run", "RMS error (rad)", "max error (rad)", "ns per step");
  std::printf("%-28s %17.3e %17.3e %17.0f\n", "ideal model", ideal.rms, ideal.max, ideal.ns_per_step);
  std::printf("%-28s %17.3e %17.3e %17.0f\n", "unmodelled constant torque", mismatch.rms,
              mismatch.max, mismatch.ns_per_step);

  // Bounds, about 2.5 times the measured maxima. The ideal run's error is not zero because tau is
  // held over each 1 ms step while M, c, g and the reference move: it measures 1.05e-5 rad and
  // shrinks tenfold at dt = 1e-4 (so it is the hold, not the model), while g off by 1% in the
  // controller gives 1.6e-4 rad. The mismatch run measures 4.2e-3 rad, as the steady-state
  // estimate above predicts.
  const bool ok = ideal.max < 3e-5 && mismatch.max < 1e-2;
  std::printf("\n%s\n", ok ? "ok: within bounds" : "FAILED: tracking error above bound");
  return ok ? 0 : 1;
}
