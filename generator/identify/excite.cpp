#include "identify/excite.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "error.hpp"

namespace eomgen::identify {

namespace {

constexpr double two_pi = 6.283185307179586;

/// How close to a limit the amplitude is scaled: the trajectory is checked on a grid, and the
/// margin covers what a band-limited curve can do between its points.
constexpr double limit_margin = 0.99;
/// Grid points per period of the highest harmonic when checking the limits (between two points
/// a sinusoid's extreme is missed by at most 1 - cos(pi / 64) = 0.12 %).
constexpr int limit_grid_per_harmonic = 64;

/// A deterministic uniform number in [-1, 1): mt19937's output is the same on every platform,
/// unlike std::uniform_real_distribution's.
double uniform(std::mt19937& rng) { return static_cast<double>(rng()) / 2147483648.0 - 1.0; }

/// x (n 2L: per joint a_i1 .. a_iL, b_i1 .. b_iL) as a trajectory.
FourierTrajectory trajectory_of(const Eigen::VectorXd& x, const Eigen::VectorXd& q0, int L, double period) {
  FourierTrajectory traj;
  traj.period = period;
  traj.q0 = q0;
  const auto n = q0.size();
  traj.a.resize(n, L);
  traj.b.resize(n, L);
  for (Eigen::Index i = 0; i < n; ++i) {
    traj.a.row(i) = x.segment(2 * L * i, L).transpose();
    traj.b.row(i) = x.segment(2 * L * i + L, L).transpose();
  }
  return traj;
}

/// Scales each joint's coefficients down (never up) so that it stays within its range.
void fit_to_ranges(FourierTrajectory& traj, const std::vector<JointRange>& ranges) {
  const auto n = traj.q0.size();
  const int L = static_cast<int>(traj.a.cols());
  const int points = limit_grid_per_harmonic * std::max(L, 1);
  Eigen::VectorXd high = Eigen::VectorXd::Zero(n), low = Eigen::VectorXd::Zero(n), speed = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd q, qd, qdd;
  for (int k = 0; k < points; ++k) {
    traj.evaluate(traj.period * k / points, q, qd, qdd);
    high = high.cwiseMax(q - traj.q0);
    low = low.cwiseMin(q - traj.q0);
    speed = speed.cwiseMax(qd.cwiseAbs());
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const JointRange& range = ranges[static_cast<std::size_t>(i)];
    double scale = 1;
    if (high(i) > 0) scale = std::min(scale, limit_margin * (range.upper - traj.q0(i)) / high(i));
    if (low(i) < 0) scale = std::min(scale, limit_margin * (traj.q0(i) - range.lower) / -low(i));
    if (range.velocity && speed(i) > 0) scale = std::min(scale, limit_margin * *range.velocity / speed(i));
    traj.a.row(i) *= scale;
    traj.b.row(i) *= scale;
  }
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
    JointRange range{-half, half, std::nullopt};
    const auto& limits = joint.limits;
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
    if (own.velocity) range.velocity = std::min(range.velocity.value_or(*own.velocity / std::abs(a)), *own.velocity / std::abs(a));
  }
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

double condition_number(const Eigen::MatrixXd& W) {
  if (W.rows() < W.cols()) return std::numeric_limits<double>::infinity();
  // The singular values of W are those of R in W = Q R; R is B x B, W may have thousands of rows.
  const Eigen::MatrixXd R = Eigen::HouseholderQR<Eigen::MatrixXd>(W).matrixQR().topRows(W.cols()).triangularView<Eigen::Upper>();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
  const double smallest = sv(sv.size() - 1);
  if (!(smallest > sv(0) * std::numeric_limits<double>::epsilon())) return std::numeric_limits<double>::infinity();
  return sv(0) / smallest;
}

ExciteResult excite(const std::vector<JointRange>& ranges, const BaseRegressorFunction& base_regressor, int num_base_parameters,
                    const ExciteOptions& options) {
  const auto n = static_cast<Eigen::Index>(ranges.size());
  const int L = options.harmonics, B = num_base_parameters;
  if (L < 1) throw UsageError("--harmonics", "expected at least 1, found " + std::to_string(L));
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
  Eigen::VectorXd q0(n), scale(2 * L * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const JointRange& range = ranges[static_cast<std::size_t>(i)];
    q0(i) = (range.lower + range.upper) / 2;
    // A coefficient of this size moves the joint by about its half range at the base frequency.
    scale.segment(2 * L * i, 2 * L).setConstant(w_f * (range.upper - range.lower) / 2);
  }

  // The instants the condition number is minimised over: evenly over the period.
  const Eigen::Index coarse =
      std::min<Eigen::Index>(samples, std::max<Eigen::Index>(options.optimization_samples, 2 * (B + n - 1) / n));
  const Eigen::VectorXd t_coarse = Eigen::VectorXd::LinSpaced(coarse, 0, options.period * static_cast<double>(coarse - 1) / static_cast<double>(coarse));
  const auto fitted = [&](const Eigen::VectorXd& x) {
    FourierTrajectory traj = trajectory_of(x, q0, L, options.period);
    fit_to_ranges(traj, ranges);
    return traj;
  };
  // log10 of the condition number: the same minimiser, a better-scaled objective, finite always.
  const auto objective = [&](const Eigen::VectorXd& x) {
    const double c = condition_number(stacked_regressor(fitted(x), base_regressor, B, t_coarse));
    return std::log10(std::min(c, 1e300));
  };

  ExciteResult result;
  result.t.resize(samples);
  for (Eigen::Index k = 0; k < samples; ++k) result.t(k) = static_cast<double>(k) / options.rate;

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
  result.q.resize(samples, n);
  result.qd.resize(samples, n);
  result.qdd.resize(samples, n);
  Eigen::VectorXd q, qd, qdd;
  for (Eigen::Index k = 0; k < samples; ++k) {
    result.trajectory.evaluate(result.t(k), q, qd, qdd);
    result.q.row(k) = q.transpose();
    result.qd.row(k) = qd.transpose();
    result.qdd.row(k) = qdd.transpose();
  }
  result.condition_number = condition_number(stacked_regressor(result.trajectory, base_regressor, B, result.t));
  return result;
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
