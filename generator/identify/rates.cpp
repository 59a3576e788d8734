#include "identify/rates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "error.hpp"
#include "model/text.hpp"

namespace eomgen::identify {

namespace {

/// A second-order section in transposed direct form II: y = b0 x + z1, z1 <- b1 x - a1 y + z2,
/// z2 <- b2 x - a2 y.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// The 4th-order Butterworth low-pass at `cutoff` (Hz) for samples at `rate` (Hz), by the bilinear
/// transform with the cutoff prewarped: two sections of quality factors 1 / (2 sin(pi (2k + 1) / 8)).
std::array<Biquad, 2> butterworth4(double cutoff, double rate) {
  const double K = std::tan(M_PI * cutoff / rate);
  std::array<Biquad, 2> sections;
  for (int k = 0; k < 2; ++k) {
    const double Q = 1 / (2 * std::sin(M_PI * (2 * k + 1) / 8));
    const double norm = 1 / (1 + K / Q + K * K);
    Biquad& s = sections[static_cast<std::size_t>(k)];
    s.b0 = K * K * norm;
    s.b1 = 2 * s.b0;
    s.b2 = s.b0;
    s.a1 = 2 * (K * K - 1) * norm;
    s.a2 = (1 - K / Q + K * K) * norm;
  }
  return sections;
}

/// `x` through the sections, each started in its steady state for a constant input x[0] (unit
/// gain at DC: z2 = (b2 - a2) x0, z1 = (b1 + b2 - a1 - a2) x0), so that the output starts at rest.
void filter_forwards(const std::array<Biquad, 2>& sections, std::vector<double>& x) {
  for (const Biquad& s : sections) {
    const double x0 = x.front();
    double z2 = (s.b2 - s.a2) * x0, z1 = (s.b1 + s.b2 - s.a1 - s.a2) * x0;
    for (double& v : x) {
      const double y = s.b0 * v + z1;
      z1 = s.b1 * v - s.a1 * y + z2;
      z2 = s.b2 * v - s.a2 * y;
      v = y;
    }
  }
}

/// Zero-phase filtering: the signal padded at both ends by its odd reflection (pad samples), run
/// forwards, reversed, run again, reversed back, the padding cut.
std::vector<double> filtfilt(const std::array<Biquad, 2>& sections, const std::vector<double>& signal, std::size_t pad) {
  const std::size_t n = signal.size();
  pad = std::min(pad, n - 1);
  std::vector<double> x;
  x.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) x.push_back(2 * signal.front() - signal[k]);
  x.insert(x.end(), signal.begin(), signal.end());
  for (std::size_t k = 1; k <= pad; ++k) x.push_back(2 * signal.back() - signal[n - 1 - k]);
  filter_forwards(sections, x);
  std::reverse(x.begin(), x.end());
  filter_forwards(sections, x);
  std::reverse(x.begin(), x.end());
  return {x.begin() + static_cast<std::ptrdiff_t>(pad), x.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

}  // namespace

double default_cutoff(double sampling_rate) { return std::min(sampling_rate / 10, 20.0); }

std::string EstimatedRates::summary() const {
  const std::string what = qd_estimated ? "qd and qdd" : "qdd";
  const std::string from = qd_estimated ? "q" : "the given qd";
  return fmt::format("{}: no {} columns: estimated from {} by a 4th-order Butterworth low-pass at {} Hz, forwards and "
                     "backwards (zero phase), then central differences; tau filtered alike; {}{} samples dropped at each "
                     "end (the filter's transient), {} used",
                     log.file, what, from, fmt::format("{:g}", cutoff),
                     resampled ? fmt::format("resampled to uniform steps of {} s (the median step); ",
                                             model::shortest_decimal(1 / sampling_rate))
                               : "",
                     dropped, log.samples());
}

EstimatedRates estimate_rates(const Log& log, std::optional<double> cutoff) {
  const auto fail = [&](Eigen::Index sample, const std::string& message) {
    const auto s = static_cast<std::size_t>(sample);
    throw DescriptionError(model::Location{log.file, log.lines[s], log.t_columns.empty() ? 1 : log.t_columns[s]}, "t", message);
  };
  const Eigen::Index n = log.samples();
  if (log.t.size() != n)
    throw DescriptionError(model::Location{log.file, log.header_line, 1}, "header",
                           "expected a t column to estimate the missing rates from (or the columns qd1.., qdd1..), found none");
  for (Eigen::Index s = 1; s < n; ++s)
    if (!(log.t(s) > log.t(s - 1)))
      fail(s, fmt::format("expected a time after the previous sample's {}, found {}", model::shortest_decimal(log.t(s - 1)),
                          model::shortest_decimal(log.t(s))));
  if (n < 3) throw DescriptionError(model::Location{log.file, log.end_line, 1}, "", fmt::format("expected at least 3 samples to estimate rates from, found {}", n));

  // The grid: the median step; a step past 3 times it is a gap the estimate cannot bridge.
  std::vector<double> steps(static_cast<std::size_t>(n - 1));
  for (Eigen::Index s = 1; s < n; ++s) steps[static_cast<std::size_t>(s - 1)] = log.t(s) - log.t(s - 1);
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double dt = sorted[sorted.size() / 2];
  bool uneven = false;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (steps[k] > 3 * dt)
      fail(static_cast<Eigen::Index>(k + 1),
           fmt::format("expected steps of at most 3 times the median step {} s, found a gap of {} s after t = {}",
                       model::shortest_decimal(dt), model::shortest_decimal(steps[k]), model::shortest_decimal(log.t(static_cast<Eigen::Index>(k)))));
    if (std::abs(steps[k] - dt) > 1e-6 * dt) uneven = true;
  }
  const double rate = 1 / dt;
  // Rates and cutoffs print at %g: the rate is measured from the log's decimal times (250.0000000000275).
  const double fc = cutoff ? *cutoff : default_cutoff(rate);
  if (!(fc > 0) || !(fc < rate / 2))
    throw UsageError("--cutoff", fmt::format("expected a frequency above 0 and below half the sampling rate ({} Hz), found {} Hz",
                                             fmt::format("{:g}", rate / 2), fmt::format("{:g}", fc)));

  // The samples on the grid t0 + k dt: the log's own where its steps are even, linear
  // interpolation between its samples otherwise (the line of the sample before, for messages).
  const Eigen::Index m = uneven ? static_cast<Eigen::Index>(std::floor((log.t(n - 1) - log.t(0)) / dt + 1e-9)) + 1 : n;
  // Each grid point k between the log's samples before[k] and before[k] + 1, at weight w[k].
  Eigen::VectorXd t = log.t;
  std::vector<int> lines = log.lines;
  std::vector<Eigen::Index> before;
  std::vector<double> w;
  if (uneven) {
    t.resize(m);
    lines.resize(static_cast<std::size_t>(m));
    for (Eigen::Index k = 0, b = 0; k < m; ++k) {
      t(k) = std::min(log.t(0) + static_cast<double>(k) * dt, log.t(n - 1));
      while (b + 2 < n && log.t(b + 1) <= t(k)) ++b;
      before.push_back(b);
      w.push_back(std::clamp((t(k) - log.t(b)) / (log.t(b + 1) - log.t(b)), 0.0, 1.0));
      lines[static_cast<std::size_t>(k)] = log.lines[static_cast<std::size_t>(w.back() < 0.5 ? b : b + 1)];
    }
  }
  const auto on_grid = [&](const Eigen::MatrixXd& x) {
    if (!uneven) return x;
    Eigen::MatrixXd y(m, x.cols());
    for (Eigen::Index k = 0; k < m; ++k) {
      const auto i = static_cast<std::size_t>(k);
      y.row(k) = (1 - w[i]) * x.row(before[i]) + w[i] * x.row(before[i] + 1);
    }
    return y;
  };
  const bool qd_given = log.has_qd;
  const Eigen::MatrixXd q = on_grid(log.q), tau = on_grid(log.tau);
  const Eigen::MatrixXd qd_in = qd_given ? on_grid(log.qd) : Eigen::MatrixXd();

  const int drop = static_cast<int>(std::ceil(3 * rate / fc - 1e-6));  // rate from decimal times: 499.9999...
  if (m - 2 * drop < 1)
    throw DescriptionError(model::Location{log.file, log.end_line, 1}, "",
                           fmt::format("expected more than {} samples to estimate rates from at a cutoff of {} Hz (the filter's "
                                       "transient of {} samples at each end is dropped), found {}",
                                       2 * drop, fmt::format("{:g}", fc), drop, m));
  const std::array<Biquad, 2> sections = butterworth4(fc, rate);
  const auto pad = static_cast<std::size_t>(2 * drop);
  const auto filtered = [&](const Eigen::MatrixXd& x) {
    Eigen::MatrixXd y(x.rows(), x.cols());
    std::vector<double> column(static_cast<std::size_t>(x.rows()));
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      for (Eigen::Index r = 0; r < x.rows(); ++r) column[static_cast<std::size_t>(r)] = x(r, c);
      const std::vector<double> f = filtfilt(sections, column, pad);
      for (Eigen::Index r = 0; r < x.rows(); ++r) y(r, c) = f[static_cast<std::size_t>(r)];
    }
    return y;
  };
  const Eigen::MatrixXd qf = filtered(q), tauf = filtered(tau);

  // Central differences: of q for qd and qdd, or of the given (filtered) qd for qdd.
  const Eigen::Index first = drop, count = m - 2 * drop;
  EstimatedRates out;
  Log& r = out.log;
  r.file = log.file;
  r.header_line = log.header_line;
  r.end_line = log.end_line;
  r.has_qd = r.has_qdd = true;
  r.t = t.segment(first, count);
  r.q = qf.middleRows(first, count);
  r.tau = tauf.middleRows(first, count);
  r.qdd.resize(count, log.tau.cols());
  if (qd_given) {
    const Eigen::MatrixXd qdf = filtered(qd_in);
    r.qd = qdf.middleRows(first, count);
    for (Eigen::Index k = 0; k < count; ++k) r.qdd.row(k) = (qdf.row(first + k + 1) - qdf.row(first + k - 1)) / (2 * dt);
  } else {
    if (log.q.cols() != log.tau.cols())
      throw DescriptionError(model::Location{log.file, log.header_line, 1}, "header",
                             "expected qd1.. and qdd1.. columns for a floating base (its quaternion's rates are not "
                             "differences of q), found none");
    r.qd.resize(count, q.cols());
    for (Eigen::Index k = 0; k < count; ++k) {
      const Eigen::Index i = first + k;
      r.qd.row(k) = (qf.row(i + 1) - qf.row(i - 1)) / (2 * dt);
      r.qdd.row(k) = (qf.row(i + 1) - 2 * qf.row(i) + qf.row(i - 1)) / (dt * dt);
    }
  }
  r.lines.assign(lines.begin() + first, lines.begin() + first + count);
  out.sampling_rate = rate;
  out.cutoff = fc;
  out.resampled = uneven;
  out.dropped = drop;
  out.qd_estimated = !qd_given;
  return out;
}

}  // namespace eomgen::identify
