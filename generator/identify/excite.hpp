// Exciting trajectories for identification (Swevers, Ganseman, Tukel, De Schutter, Van Brussel,
// "Optimal robot excitation and identification", IEEE T-RA 13(5), 1997): per joint a finite
// Fourier series of base pulsation w_f = 2 pi / T,
//   q_i(t)   = q0_i + sum_{l=1..L} a_il / (w_f l) sin(w_f l t) - b_il / (w_f l) cos(w_f l t),
//   qd_i(t)  = sum_l a_il cos(w_f l t) + b_il sin(w_f l t),
//   qdd_i(t) = sum_l w_f l (b_il cos(w_f l t) - a_il sin(w_f l t)),
// periodic (so a log of several periods can be averaged) and band-limited. A robot must start it
// from rest and may stop at its end, so qd = qdd = 0 at t = 0 (and so at t = T): per joint
//   sum_l a_il = 0 and sum_l l b_il = 0,
// which the search holds exactly by moving only in the null space of these two constraints
// (L - 1 free a's and b's per joint; L >= 2). The coefficients are chosen to minimise the
// condition number of the stacked base regressor over one period, with the amplitude of each
// joint scaled down where the continuous trajectory would leave its position, velocity or
// acceleration limits.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "identify/identify.hpp"
#include "model/model.hpp"

namespace eomgen::identify {

/// The range a joint may move in.
struct JointRange {
  double lower = 0, upper = 0;         // position, lower < upper
  std::optional<double> velocity;      // the largest |qd|, if limited
  std::optional<double> acceleration;  // the largest |qdd|, if limited (a description states none)
  bool position_limited = true;        // false: [lower, upper] is the free range of a joint without limits
};

/// Without a position limit, a joint moves within +-free_range of 0 (model::joint_types: pi for a
/// revolute joint, 0.5 m for a prismatic one; one side given, the other that far from it);
/// velocity limits where stated (> 0).
std::vector<JointRange> joint_ranges(const model::Model& model);

/// The ranges with the command line's velocity and acceleration limits over the description's
/// (--max-velocity, --max-acceleration): each list empty (the ranges' own), one value (every
/// joint's) or one value per joint. UsageError(option) for another count or a value not > 0.
std::vector<JointRange> override_limits(std::vector<JointRange> ranges, const std::vector<double>& velocity,
                                        const std::vector<double>& acceleration);

/// A finite Fourier series trajectory: n joints, L harmonics.
struct FourierTrajectory {
  double period = 10;      // T (s); w_f = 2 pi / T
  Eigen::VectorXd q0;      // n: the mean position
  Eigen::MatrixXd a, b;    // n x L
  /// q, qd, qdd (n each) at time t.
  void evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
};

struct ExciteOptions {
  int harmonics = 5;       // L, at least 2 (one harmonic at rest at t = 0 does not move)
  double period = 10;      // T (s): the base frequency is 1 / T
  double rate = 100;       // samples per second
  unsigned seed = 1;       // of the random starts: the same seed gives the same trajectory
  int restarts = 4;        // random starts, each followed by a Nelder-Mead descent
  int evaluations = 2000;  // of the condition number, over all restarts
  /// The condition number is minimised over this many instants of the period (fewer than the
  /// samples, for speed); the reported one is over the samples written.
  int optimization_samples = 250;
};

struct ExciteResult {
  FourierTrajectory trajectory;
  /// The sample times T k / N for k = 0 .. N, N = round(T rate): both ends of the period (at
  /// rest), a step of 1 / rate where T rate is a whole number.
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd;       // a row per sample
  double condition_number = 0;      // of the stacked base regressor over the samples
  double initial_condition_number = 0;  // the same for the first random start, for comparison
  int evaluations = 0;
};

/// The trajectory of `ranges.size()` joints whose stacked base regressor (`base_regressor`, with
/// `num_base_parameters` columns) has the lowest condition number found; deterministic for a
/// given seed. It starts and ends at rest, and every sample, and the trajectory between them,
/// stays within the ranges' position, velocity and acceleration limits.
ExciteResult excite(const std::vector<JointRange>& ranges, const BaseRegressorFunction& base_regressor,
                    int num_base_parameters, const ExciteOptions& options = {});


/// How far a trajectory goes, per joint: its lowest and highest q, its largest |qd| and |qdd|.
struct JointExtent {
  double lowest = 0, highest = 0, speed = 0, acceleration = 0;
};

/// The extents of `trajectory` over a grid fine enough (256 points per period of the highest
/// harmonic) that a sinusoid's extreme is missed by less than 0.01 %.
std::vector<JointExtent> trajectory_extents(const FourierTrajectory& trajectory);

/// The share of each limit the trajectory uses, as a table for people: per joint (`names`, fit
/// to print), its lowest and highest q, how far it goes from the middle of its position range
/// towards a limit, and its largest |qd| and |qdd| with their share of the limits ("-" where
/// there is none).
std::string limits_table(const FourierTrajectory& trajectory, const std::vector<JointRange>& ranges,
                         const std::vector<std::string>& names);

/// The samples as CSV: t, q1 .., qd1 .., qdd1 .. (identify's column names, without tau).
std::string excite_csv(const ExciteResult& result);

}  // namespace eomgen::identify
