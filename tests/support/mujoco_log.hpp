// Logs that eomgen did not compute: MuJoCo simulates an MJCF arm tracking a desired trajectory,
// and the log is written as a robot's controller would record it, in identify's format
// (identify/log.hpp), so that identification is proved on data from a simulator of its own.
//
// The simulation: MuJoCo's forward dynamics of the file (description/mujoco_compile.hpp compiles
// it as the MJCF reader does) with contacts, joint limits, equality constraints and the file's
// actuators off; gravity, the joints' armature, damping and, unless turned off, frictionloss
// (MuJoCo's Coulomb friction, a soft constraint) as the file says. The controller runs at jittered
// instants t_k, each interval (1 + u) / rate with u uniform in [-jitter, jitter]: at t_k it
// computes the torque by computed torque with PD feedback on the simulated state,
//   tau_k = mj_inverse(q, qd, qdd_d + kp (q_d - q) + kd (qd_d - qd)),
// (MuJoCo's own inverse dynamics: armature, damping and friction included, so the feedback only
// corrects the zero-order hold's and the integrator's drift) and holds it over [t_k, t_k+1], which
// MuJoCo integrates in `substeps` steps of its Euler integrator with the timestep set to divide the
// interval. Row k of the log is t_k, q(t_k) (rounded to the encoder's resolution where one is given),
// with `rates` MuJoCo's qvel and qacc at t_k under tau_k (mj_forward: noise-free, they and tau_k
// satisfy MuJoCo's dynamics exactly), and tau_k plus Gaussian noise (sigma_j a fraction of joint
// j's torque RMS over the log). Deterministic for a seed (with one standard library: the
// distributions of <random> are the library's own).
#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>

#include "identify/log.hpp"

namespace eomgen::testing {

struct SimulatedLogOptions {
  double rate = 1000;               // the controller's nominal samples per second
  double jitter = 0.2;              // +- fraction of the nominal period, uniform; below 1
  double encoder_resolution = 0;    // of the logged q, rad (or m) per count; 0: exact
  double tau_noise = 0.01;          // Gaussian, sigma a fraction of each joint's tau RMS; 0: none
  bool frictionloss = true;         // false: MuJoCo's frictionloss disabled
  bool rates = false;               // also write qd and qdd columns: MuJoCo's qvel and qacc
  unsigned seed = 1;                // of the jitter and the noise
  double duration = 10;             // s: the samples t_0 = 0 < t_1 < ... <= duration
  int substeps = 4;                 // MuJoCo steps per interval
};

/// q, qd, qdd (nv each, eomgen's joint order) desired at time t.
using DesiredTrajectory = std::function<void(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd)>;

/// A simulated log and what the test needs to know of it.
struct SimulatedLog {
  std::string csv;            // identify's log: t, q, [qd, qdd,] tau, columns by joint name
  int samples = 0;
  Eigen::VectorXd tau_rms;    // nv: each joint's RMS of the applied torque
  Eigen::VectorXd tau_sigma;  // nv: the standard deviation of the noise on each joint's logged tau
  double tracking_error = 0;  // the largest |q - q_d| at the samples (rad or m)
};

/// The log of the arm of `mjcf_path` (a fixed base, no coupled joints) tracking `desired`.
/// Throws std::invalid_argument for options out of range or a model it cannot simulate, a
/// DescriptionError where the file does not load, std::runtime_error where MuJoCo's simulation
/// diverges.
SimulatedLog simulate(const std::string& mjcf_path, const DesiredTrajectory& desired, const SimulatedLogOptions& options);

/// simulate()'s CSV text.
std::string simulate_log(const std::string& mjcf_path, const DesiredTrajectory& desired, const SimulatedLogOptions& options);

/// A trajectory given at samples (as `eomgen excite` writes it), between them by the quintic
/// Hermite polynomial through both ends' q, qd and qdd (so q, qd and qdd stay each other's
/// derivatives), held at the first and last sample outside.
class SampledTrajectory {
 public:
  /// t increasing (at least two samples), a row of q, qd and qdd per sample.
  SampledTrajectory(Eigen::VectorXd t, Eigen::MatrixXd q, Eigen::MatrixXd qd, Eigen::MatrixXd qdd);
  void evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
  double start() const { return t_(0); }
  double end() const { return t_(t_.size() - 1); }

 private:
  Eigen::VectorXd t_;
  Eigen::MatrixXd q_, qd_, qdd_;
};

/// The trajectory of CSV text (named `file` in messages): a column t and q, qd and qdd by
/// identify's column names of `columns` (q1 or q_<joint>, ...), other columns ignored. Throws
/// std::invalid_argument, "file:line:column: what was expected, and what was found", at the first
/// problem: a missing column, a cell that is not a finite number, a row of the wrong length, a
/// time that does not increase, fewer than two samples.
SampledTrajectory parse_trajectory(const std::string& text, const std::string& file, const identify::LogColumns& columns);

}  // namespace eomgen::testing
