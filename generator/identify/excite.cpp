#include "identify/excite.hpp"

#include <Eigen/QR>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "error.hpp"
#include "model/text.hpp"

namespace eomgen::identify {

namespace {

constexpr double two_pi = 6.283185307179586;

/// How close to a limit the amplitude is scaled. The bounds below hold for the continuous
/// trajectory; the 1 % left is the robot's: a controller that tracks a trajectory touching its
/// limits has no room for its tracking error.
constexpr double limit_margin = 0.99;
/// Grid points per period of the highest harmonic when bounding the trajectory (the bound between
/// two points adds (2 pi / 64)^2 / 8 = 0.12 % of the harmonics' amplitudes).
constexpr int limit_grid_per_harmonic = 64;
/// The same for the extents reported: a sinusoid's extreme missed by at most 1 - cos(pi / 256).
constexpr int extent_grid_per_harmonic = 256;

/// A deterministic uniform number in [-1, 1): mt19937's output is the same on every platform,
/// unlike std::uniform_real_distribution's.
double uniform(std::mt19937& rng) { return static_cast<double>(rng()) / 2147483648.0 - 1.0; }

/// An orthonormal basis (L x L - 1) of the coefficient vectors orthogonal to `c`: the a_i at rest
/// (sum_l a_il = 0: c = 1, .., 1) or the b_i (sum_l l b_il = 0: c = 1, 2, .., L). The last L - 1
/// columns of the Householder reflection that takes c to its first axis.
Eigen::MatrixXd null_space(const Eigen::VectorXd& c) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr{Eigen::MatrixXd(c)};
  const Eigen::MatrixXd Q = qr.householderQ();
  return Q.rightCols(c.size() - 1);
}

/// The search's coordinates of the coefficients at rest: per joint, L - 1 for a and L - 1 for b.
struct RestBasis {
  Eigen::MatrixXd a, b;  // L x L - 1 each
  explicit RestBasis(int L)
      : a(null_space(Eigen::VectorXd::Ones(L))), b(null_space(Eigen::VectorXd::LinSpaced(L, 1, L))) {}
  Eigen::Index free_per_joint() const { return a.cols() + b.cols(); }
};

/// x (per joint its L - 1 coordinates of a, then L - 1 of b, in `basis`) as a trajectory.
FourierTrajectory trajectory_of(const Eigen::VectorXd& x, const Eigen::VectorXd& q0, const RestBasis& basis, double period) {
  FourierTrajectory traj;
  traj.period = period;
  traj.q0 = q0;
  const auto n = q0.size();
  const Eigen::Index free = basis.a.cols(), per_joint = basis.free_per_joint();
  traj.a.resize(n, basis.a.rows());
  traj.b.resize(n, basis.b.rows());
  for (Eigen::Index i = 0; i < n; ++i) {
    traj.a.row(i) = (basis.a * x.segment(per_joint * i, free)).transpose();
    traj.b.row(i) = (basis.b * x.segment(per_joint * i + free, free)).transpose();
  }
  return traj;
}

/// Per joint, upper bounds over the whole period on how far q goes above and below q0 and on
/// |qd| and |qdd|: their largest values on a grid of step h, plus what a curve can do between two
/// points. A function f is above its chord by at most max|f''| h^2 / 8, and max|f''| is bounded by
/// the harmonics' amplitudes A_l = |(a_l, b_l)|: sum_l (w_f l)^k A_l, k = 1 for q, 2 for qd, 3
/// for qdd. Every bound is linear in the coefficients, so scaling them scales it.
struct TrajectoryBounds {
  Eigen::VectorXd above, below, speed, acceleration;
};

TrajectoryBounds trajectory_bounds(const FourierTrajectory& traj) {
  const auto n = traj.q0.size();
  const int L = static_cast<int>(traj.a.cols());
  const int points = limit_grid_per_harmonic * std::max(L, 1);
  TrajectoryBounds bounds{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd q, qd, qdd;
  for (int k = 0; k < points; ++k) {
    traj.evaluate(traj.period * k / points, q, qd, qdd);
    bounds.above = bounds.above.cwiseMax(q - traj.q0);
    bounds.below = bounds.below.cwiseMax(traj.q0 - q);
    bounds.speed = bounds.speed.cwiseMax(qd.cwiseAbs());
    bounds.acceleration = bounds.acceleration.cwiseMax(qdd.cwiseAbs());
  }
  const double w_f = two_pi / traj.period, h = traj.period / points;
  for (Eigen::Index i = 0; i < n; ++i) {
    double curvature_q = 0, curvature_qd = 0, curvature_qdd = 0;  // bounds on |qdd|, |qddd|, |qdddd|
    for (Eigen::Index l = 1; l <= L; ++l) {
      const double w = w_f * static_cast<double>(l), amplitude = std::hypot(traj.a(i, l - 1), traj.b(i, l - 1));
      curvature_q += w * amplitude;
      curvature_qd += w * w * amplitude;
      curvature_qdd += w * w * w * amplitude;
    }
    bounds.above(i) += curvature_q * h * h / 8;
    bounds.below(i) += curvature_q * h * h / 8;
    bounds.speed(i) += curvature_qd * h * h / 8;
    bounds.acceleration(i) += curvature_qdd * h * h / 8;
  }
  return bounds;
}

/// Scales each joint's coefficients down (never up) so that it stays within its range and
/// limits. The rest at both ends is kept: its constraints are linear and homogeneous.
void fit_to_ranges(FourierTrajectory& traj, const std::vector<JointRange>& ranges) {
  const TrajectoryBounds bounds = trajectory_bounds(traj);
  for (Eigen::Index i = 0; i < traj.q0.size(); ++i) {
    const JointRange& range = ranges[static_cast<std::size_t>(i)];
    double scale = 1;
    const auto limit = [&](double room, double reach) {
      if (reach > 0) scale = std::min(scale, limit_margin * room / reach);
    };
    limit(range.upper - traj.q0(i), bounds.above(i));
    limit(traj.q0(i) - range.lower, bounds.below(i));
    if (range.velocity) limit(*range.velocity, bounds.speed(i));
    if (range.acceleration) limit(*range.acceleration, bounds.acceleration(i));
    traj.a.row(i) *= scale;
    traj.b.row(i) *= scale;
  }
}

/// The columns a name takes on a terminal: one per code point (a joint named in another script
/// keeps the table aligned).
std::size_t printed_width(const std::string& text) {
  std::size_t width = 0;
  for (std::size_t at = 0; at < text.size(); at += model::decode_utf8(text, at).length) ++width;
  return width;
}

/// W stacked over the times `t`.
Eigen::MatrixXd stacked_regressor(const FourierTrajectory& traj, const BaseRegressorFunction& base_regressor, int B,
                                  const Eigen::VectorXd& t) {
  const auto n = traj.q0.size();
  Eigen::MatrixXd W(t.size() * n, B), Y_b(n, B);
  Eigen::VectorXd q, qd, qdd;
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    traj.evaluate(t(k), q, qd, qdd);
    Y_b.setZero();
    base_regressor(q, qd, qdd, Y_b);
    W.middleRows(k * n, n) = Y_b;
  }
  return W;
}

/// Nelder and Mead's simplex descent of f from x0 (initial edges `step`), at most `budget`
/// evaluations, counted in `evaluations`.
template <class F>
std::pair<Eigen::VectorXd, double> nelder_mead(const F& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& step, int budget,
                                               int& evaluations) {
  const auto d = x0.size();
  std::vector<Eigen::VectorXd> x(static_cast<std::size_t>(d + 1), x0);
  std::vector<double> fx(static_cast<std::size_t>(d + 1));
  int used = 0;
  const auto eval = [&](const Eigen::VectorXd& p) {
    ++used;
    ++evaluations;
    return f(p);
  };
  fx[0] = eval(x0);
  for (Eigen::Index j = 0; j < d; ++j) {
    x[static_cast<std::size_t>(j + 1)](j) += step(j);
    fx[static_cast<std::size_t>(j + 1)] = eval(x[static_cast<std::size_t>(j + 1)]);
  }
  std::vector<std::size_t> order(x.size());
  while (used < budget) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return fx[i] < fx[j]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[order.size() - 2];
    if (fx[worst] - fx[best] <= 1e-10 * (std::abs(fx[best]) + 1e-10)) break;
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(d);
    for (std::size_t i = 0; i + 1 < order.size(); ++i) centroid += x[order[i]];
    centroid /= static_cast<double>(d);
    const Eigen::VectorXd reflected = centroid + (centroid - x[worst]);
    const double f_reflected = eval(reflected);
    if (f_reflected < fx[best]) {
      const Eigen::VectorXd expanded = centroid + 2 * (centroid - x[worst]);
      const double f_expanded = eval(expanded);
      if (f_expanded < f_reflected) {
        x[worst] = expanded;
        fx[worst] = f_expanded;
      } else {
        x[worst] = reflected;
        fx[worst] = f_reflected;
      }
    } else if (f_reflected < fx[second]) {
      x[worst] = reflected;
      fx[worst] = f_reflected;
    } else {
      const bool outside = f_reflected < fx[worst];
      const Eigen::VectorXd contracted = outside ? Eigen::VectorXd(centroid + 0.5 * (reflected - centroid))
                                                 : Eigen::VectorXd(centroid + 0.5 * (x[worst] - centroid));
      const double f_contracted = eval(contracted);
      if (f_contracted < std::min(f_reflected, fx[worst])) {
        x[worst] = contracted;
        fx[worst] = f_contracted;
      } else {  // shrink towards the best
        for (std::size_t i = 0; i < x.size() && used < budget; ++i) {
          if (i == best) continue;
          x[i] = x[best] + 0.5 * (x[i] - x[best]);
          fx[i] = eval(x[i]);
        }
      }
    }
  }
  const auto best = static_cast<std::size_t>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  return {x[best], fx[best]};
}

}  // namespace

std::vector<JointRange> joint_ranges(const model::Model& model) {
  const GiNaC::exmap values = model.defaults();
  // Each joint's range of its own coordinate.
  const auto own_range = [&](const model::Joint& joint) {
    const double half = model::traits(joint.type).free_range;
    JointRange range{-half, half, std::nullopt, std::nullopt, false};
    const auto& limits = joint.limits;
    range.position_limited = limits.lower || limits.upper;
    if (limits.lower) range.lower = model::evaluate(*limits.lower, values);
    if (limits.upper) range.upper = model::evaluate(*limits.upper, values);
    if (limits.lower && !limits.upper) range.upper = std::max(range.upper, range.lower + 2 * half);
    if (limits.upper && !limits.lower) range.lower = std::min(range.lower, range.upper - 2 * half);
    if (limits.velocity) {
      const double v = model::evaluate(*limits.velocity, values);
      if (v > 0) range.velocity = v;  // a URDF's 0 says "not given"
    }
    return range;
  };
  // Per independent coordinate: its joint's range, narrowed to where each joint coupled to it
  // stays within its own (q_i = a q + b, qd_i = a qd).
  std::vector<JointRange> ranges(static_cast<std::size_t>(model.coordinates()));
  for (int k = 0; k < model.coordinates(); ++k)
    ranges[static_cast<std::size_t>(k)] = own_range(model.joints[static_cast<std::size_t>(model.independent_joint(k))]);
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& joint = model.joints[static_cast<std::size_t>(i)];
    if (!joint.mimic) continue;
    const double a = model::evaluate(model.multiplier(i), values), b = model::evaluate(model.offset(i), values);
    if (a == 0) continue;
    const JointRange own = own_range(joint);
    JointRange& range = ranges[static_cast<std::size_t>(model.coordinate(i))];
    const double x = (own.lower - b) / a, y = (own.upper - b) / a;
    range.lower = std::max(range.lower, std::min(x, y));
    range.upper = std::min(range.upper, std::max(x, y));
    range.position_limited = range.position_limited || own.position_limited;
    if (own.velocity) range.velocity = std::min(range.velocity.value_or(*own.velocity / std::abs(a)), *own.velocity / std::abs(a));
  }
  return ranges;
}

std::vector<JointRange> override_limits(std::vector<JointRange> ranges, const std::vector<double>& velocity,
                                        const std::vector<double>& acceleration) {
  const std::size_t n = ranges.size();
  const auto apply = [&](const std::vector<double>& values, const std::string& option, std::optional<double> JointRange::*limit) {
    if (values.empty()) return;
    if (values.size() != 1 && values.size() != n)
      throw UsageError(option, "expected one value for every joint or one per joint (" + std::to_string(n) + "), found " +
                                   std::to_string(values.size()));
    for (const double value : values)
      if (!(value > 0) || !std::isfinite(value))
        throw UsageError(option, "expected limits greater than 0, found " + model::shortest_decimal(value));
    for (std::size_t i = 0; i < n; ++i) ranges[i].*limit = values[values.size() == 1 ? 0 : i];
  };
  apply(velocity, "--max-velocity", &JointRange::velocity);
  apply(acceleration, "--max-acceleration", &JointRange::acceleration);
  return ranges;
}

void FourierTrajectory::evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
  const double w_f = two_pi / period;
  q = q0;
  qd = Eigen::VectorXd::Zero(q0.size());
  qdd = Eigen::VectorXd::Zero(q0.size());
  for (Eigen::Index l = 1; l <= a.cols(); ++l) {
    const double w = w_f * static_cast<double>(l), s = std::sin(w * t), c = std::cos(w * t);
    q += (a.col(l - 1) * s - b.col(l - 1) * c) / w;
    qd += a.col(l - 1) * c + b.col(l - 1) * s;
    qdd += w * (b.col(l - 1) * c - a.col(l - 1) * s);
  }
}

ExciteResult excite(const std::vector<JointRange>& ranges, const BaseRegressorFunction& base_regressor, int num_base_parameters,
                    const ExciteOptions& options) {
  const auto n = static_cast<Eigen::Index>(ranges.size());
  const int L = options.harmonics, B = num_base_parameters;
  if (L < 2)
    throw UsageError("--harmonics", "expected at least 2 (one harmonic at rest at both ends does not move), found " + std::to_string(L));
  if (!(options.period > 0) || !std::isfinite(options.period))
    throw UsageError("--period", "expected a positive number of seconds, found " + model::shortest_decimal(options.period));
  if (!(options.rate > 0) || !std::isfinite(options.rate))
    throw UsageError("--rate", "expected a positive number of samples a second, found " + model::shortest_decimal(options.rate));
  const double samples_exact = std::round(options.period * options.rate);
  if (samples_exact > 1e7)
    throw UsageError("--rate", "expected at most 10^7 samples in a period, found " + model::shortest_decimal(samples_exact));
  const auto samples = static_cast<Eigen::Index>(samples_exact);
  if (n == 0 || samples * n < B)
    throw UsageError("--rate", std::to_string(samples) + " samples of " + std::to_string(n) + " joints give fewer equations than the " +
                                   std::to_string(B) + " base parameters");
  for (const JointRange& range : ranges)
    if (!(range.lower < range.upper)) throw std::logic_error("excite: a joint range with lower >= upper");

  const double w_f = two_pi / options.period;
  const RestBasis basis(L);
  const Eigen::Index per_joint = basis.free_per_joint();
  Eigen::VectorXd q0(n), scale(per_joint * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const JointRange& range = ranges[static_cast<std::size_t>(i)];
    q0(i) = (range.lower + range.upper) / 2;
    // A coefficient of this size moves the joint by about its half range at the base frequency
    // (the basis is orthonormal: the coefficients are as large as their coordinates).
    scale.segment(per_joint * i, per_joint).setConstant(w_f * (range.upper - range.lower) / 2);
  }

  // The instants the condition number is minimised over: evenly over the period.
  const Eigen::Index coarse =
      std::min<Eigen::Index>(samples, std::max<Eigen::Index>(options.optimization_samples, 2 * (B + n - 1) / n));
  const Eigen::VectorXd t_coarse = Eigen::VectorXd::LinSpaced(coarse, 0, options.period * static_cast<double>(coarse - 1) / static_cast<double>(coarse));
  const auto fitted = [&](const Eigen::VectorXd& x) {
    FourierTrajectory traj = trajectory_of(x, q0, basis, options.period);
    fit_to_ranges(traj, ranges);
    return traj;
  };
  // log10 of the condition number: the same minimiser, a better-scaled objective, finite always.
  const auto objective = [&](const Eigen::VectorXd& x) {
    const double c = condition_number(stacked_regressor(fitted(x), base_regressor, B, t_coarse));
    return std::log10(std::min(c, 1e300));
  };

  ExciteResult result;
  // Both ends: the robot starts at rest at the first sample and stops at the last.
  result.t.resize(samples + 1);
  for (Eigen::Index k = 0; k <= samples; ++k) result.t(k) = options.period * static_cast<double>(k) / static_cast<double>(samples);

  std::mt19937 rng(options.seed);
  const int restarts = std::max(options.restarts, 1);
  Eigen::VectorXd best_x;
  double best_f = std::numeric_limits<double>::infinity();
  for (int r = 0; r < restarts; ++r) {
    Eigen::VectorXd x(scale.size());
    for (Eigen::Index j = 0; j < x.size(); ++j) x(j) = uniform(rng) * scale(j);
    if (r == 0)
      result.initial_condition_number = condition_number(stacked_regressor(fitted(x), base_regressor, B, result.t));
    const int budget = std::max(options.evaluations / restarts, static_cast<int>(x.size()) + 2);
    const auto [x_min, f_min] = nelder_mead(objective, x, 0.25 * scale, budget, result.evaluations);
    if (f_min < best_f) {
      best_f = f_min;
      best_x = x_min;
    }
  }

  result.trajectory = fitted(best_x);
  result.q.resize(result.t.size(), n);
  result.qd.resize(result.t.size(), n);
  result.qdd.resize(result.t.size(), n);
  Eigen::VectorXd q, qd, qdd;
  for (Eigen::Index k = 0; k < result.t.size(); ++k) {
    result.trajectory.evaluate(result.t(k), q, qd, qdd);
    result.q.row(k) = q.transpose();
    result.qd.row(k) = qd.transpose();
    result.qdd.row(k) = qdd.transpose();
  }
  result.condition_number = condition_number(stacked_regressor(result.trajectory, base_regressor, B, result.t));
  return result;
}

std::vector<JointExtent> trajectory_extents(const FourierTrajectory& trajectory) {
  const auto n = trajectory.q0.size();
  const int points = extent_grid_per_harmonic * std::max(static_cast<int>(trajectory.a.cols()), 1);
  std::vector<JointExtent> extents(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) extents[static_cast<std::size_t>(i)] = {trajectory.q0(i), trajectory.q0(i), 0, 0};
  Eigen::VectorXd q, qd, qdd;
  for (int k = 0; k < points; ++k) {
    trajectory.evaluate(trajectory.period * k / points, q, qd, qdd);
    for (Eigen::Index i = 0; i < n; ++i) {
      JointExtent& extent = extents[static_cast<std::size_t>(i)];
      extent.lowest = std::min(extent.lowest, q(i));
      extent.highest = std::max(extent.highest, q(i));
      extent.speed = std::max(extent.speed, std::abs(qd(i)));
      extent.acceleration = std::max(extent.acceleration, std::abs(qdd(i)));
    }
  }
  return extents;
}

std::string limits_table(const FourierTrajectory& trajectory, const std::vector<JointRange>& ranges,
                         const std::vector<std::string>& names) {
  constexpr std::size_t columns = 8;
  const std::vector<JointExtent> extents = trajectory_extents(trajectory);
  const auto share = [](double used, std::optional<double> limit) {
    return limit ? fmt::format("{:.1f} %", 100 * used / *limit) : std::string("-");
  };
  std::vector<std::array<std::string, columns>> rows;
  rows.push_back({"joint", "q lowest", "q highest", "of range", "|qd| max", "of limit", "|qdd| max", "of limit"});
  for (std::size_t i = 0; i < extents.size(); ++i) {
    const JointExtent& extent = extents[i];
    const JointRange& range = ranges[i];
    // The position's share: how far it goes from the middle of the range towards the nearer limit.
    const double middle = (range.lower + range.upper) / 2;
    const double position = std::max((extent.highest - middle) / (range.upper - middle), (middle - extent.lowest) / (middle - range.lower));
    rows.push_back({names[i], fmt::format("{:.4g}", extent.lowest), fmt::format("{:.4g}", extent.highest),
                    range.position_limited ? share(position, 1.0) : "-", fmt::format("{:.4g}", extent.speed), share(extent.speed, range.velocity),
                    fmt::format("{:.4g}", extent.acceleration), share(extent.acceleration, range.acceleration)});
  }
  std::array<std::size_t, columns> width{};
  for (const auto& row : rows)
    for (std::size_t c = 0; c < columns; ++c) width[c] = std::max(width[c], printed_width(row[c]));
  std::string out;
  for (const auto& row : rows) {
    // Names to the left, numbers to the right.
    std::string line = row[0] + std::string(width[0] - printed_width(row[0]), ' ');
    for (std::size_t c = 1; c < columns; ++c) line += std::string(2 + width[c] - row[c].size(), ' ') + row[c];
    out += line + "\n";
  }
  return out;
}

std::string excite_csv(const ExciteResult& result) {
  const auto n = result.q.cols();
  std::string out = "t";
  for (const char* prefix : {"q", "qd", "qdd"})
    for (Eigen::Index i = 0; i < n; ++i) out += "," + std::string(prefix) + std::to_string(i + 1);
  out += "\n";
  for (Eigen::Index k = 0; k < result.t.size(); ++k) {
    out += model::shortest_decimal(result.t(k));
    for (const Eigen::MatrixXd* m : {&result.q, &result.qd, &result.qdd})
      for (Eigen::Index i = 0; i < n; ++i) out += "," + model::shortest_decimal((*m)(k, i));
    out += "\n";
  }
  return out;
}

}  // namespace eomgen::identify
