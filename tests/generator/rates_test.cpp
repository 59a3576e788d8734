// Logs of t, q and tau only (what a robot records): the rates estimated by a zero-phase low-pass
// filter and central differences (identify/rates.hpp) against a trajectory's analytic rates, on
// even and jittered steps; every refusal with its place in the file; and `eomgen identify` on
// such a log of the UR5 against the fit of the full log.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "identify/identify.hpp"
#include "identify/log.hpp"
#include "identify/rates.hpp"
#include "model/to_runtime.hpp"
#include "model/text.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::contains;
namespace fs = std::filesystem;

namespace {

/// q_i(t) = a_i sin(w_i t + phi_i) + c_i and its rates, for two joints; tau = 3 q + 2 qdd.
struct Sines {
  Eigen::Vector2d a{0.8, 1.3}, w{2 * M_PI * 0.7, 2 * M_PI * 1.3}, phi{0.3, -1.1}, c{0.2, -0.4};
  Eigen::Vector2d q(double t) const { return a.cwiseProduct((w * t + phi).array().sin().matrix()) + c; }
  Eigen::Vector2d qd(double t) const { return a.cwiseProduct(w).cwiseProduct((w * t + phi).array().cos().matrix()); }
  Eigen::Vector2d qdd(double t) const { return -a.cwiseProduct(w).cwiseProduct(w).cwiseProduct((w * t + phi).array().sin().matrix()); }
  Eigen::Vector2d tau(double t) const { return 3 * q(t) + 2 * qdd(t); }
};

/// A log of t, q and tau (qd too with `with_qd`) of `n` samples at 1 kHz, each time moved by up to
/// `jitter` steps.
identify::Log sampled(const Sines& f, int n, double jitter, bool with_qd = false) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double h = 1e-3;
  identify::Log log;
  log.file = "log.csv";
  log.header_line = 1;
  log.end_line = n + 2;
  log.has_qd = with_qd;
  log.has_qdd = false;
  log.t.resize(n);
  log.q.resize(n, 2);
  log.tau.resize(n, 2);
  if (with_qd) log.qd.resize(n, 2);
  for (int k = 0; k < n; ++k) {
    const double t = h * (k + u(rng));
    log.t(k) = t;
    log.q.row(k) = f.q(t).transpose();
    log.tau.row(k) = f.tau(t).transpose();
    if (with_qd) log.qd.row(k) = f.qd(t).transpose();
    log.lines.push_back(k + 2);
    log.t_columns.push_back(1);
  }
  return log;
}

/// The largest error of `x` (a row per sample) against `exact` at the log's times, relative to
/// the exact signal's largest magnitude.
template <class Exact>
double relative_error(const identify::Log& log, const Eigen::MatrixXd& x, const Exact& exact) {
  double error = 0, scale = 0;
  for (Eigen::Index k = 0; k < x.rows(); ++k) {
    const Eigen::Vector2d e = exact(log.t(k));
    error = std::max(error, (x.row(k).transpose() - e).cwiseAbs().maxCoeff());
    scale = std::max(scale, e.cwiseAbs().maxCoeff());
  }
  return error / scale;
}

/// The message of the DescriptionError (or UsageError) that `f` throws ("" if none).
template <class F>
std::string error_of(const F& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// The log's CSV text from its header and rows.
identify::Log parse(const std::string& csv) {
  return identify::parse_log(csv, "log.csv", identify::LogColumns{{"a", "b"}, {"a", "b"}});
}

}  // namespace

TEST_CASE("estimate_rates: a trajectory's qd and qdd by the zero-phase filter and central differences, on even and jittered steps") {
  const Sines f;
  const auto qd = [&](double t) { return f.qd(t); };
  const auto qdd = [&](double t) { return f.qdd(t); };
  const auto q = [&](double t) { return f.q(t); };
  const auto tau = [&](double t) { return f.tau(t); };

  // Even steps at 1 kHz: the default cutoff 20 Hz, its transient (3 fs / fc = 150 samples) dropped
  // at each end, the rest within 1e-4 (qd) and 1e-3 (qdd) of the exact rates: a lag of one sample
  // would be 8e-3 in qd.
  const identify::EstimatedRates even = identify::estimate_rates(sampled(f, 3000, 0));
  CHECK(even.cutoff == 20);
  CHECK(even.sampling_rate == doctest::Approx(1000).epsilon(1e-12));
  CHECK_FALSE(even.resampled);
  CHECK(even.dropped == 150);
  REQUIRE(even.log.samples() == 2700);
  CHECK(even.log.lines.front() == 152);  // the file's line of the first sample kept
  CHECK(relative_error(even.log, even.log.q, q) < 1e-6);
  CHECK(relative_error(even.log, even.log.tau, tau) < 1e-6);
  CHECK(relative_error(even.log, even.log.qd, qd) < 1e-4);
  CHECK(relative_error(even.log, even.log.qdd, qdd) < 1e-3);
  CHECK(contains(even.summary(), "log.csv: no qd and qdd columns: estimated from q by a 4th-order Butterworth low-pass at 20 Hz, "
                                 "forwards and backwards (zero phase), then central differences; tau filtered alike; 150 samples "
                                 "dropped at each end (the filter's transient), 2700 used"));

  // Steps jittered by up to 30 %: resampled onto the median step by interpolation first.
  const identify::EstimatedRates jittered = identify::estimate_rates(sampled(f, 3000, 0.3));
  CHECK(jittered.resampled);
  CHECK(contains(jittered.summary(), "resampled to uniform steps of"));
  CAPTURE(relative_error(jittered.log, jittered.log.qd, qd));
  CAPTURE(relative_error(jittered.log, jittered.log.qdd, qdd));
  CHECK(relative_error(jittered.log, jittered.log.qd, qd) < 2e-4);
  CHECK(relative_error(jittered.log, jittered.log.qdd, qdd) < 2e-3);
  CHECK(relative_error(jittered.log, jittered.log.tau, tau) < 1e-4);

  // With qd given, qdd alone from it; and a lower cutoff drops a longer transient.
  const identify::EstimatedRates from_qd = identify::estimate_rates(sampled(f, 3000, 0, true), 5.0);
  CHECK_FALSE(from_qd.qd_estimated);
  CHECK(from_qd.dropped == 600);
  CHECK(relative_error(from_qd.log, from_qd.log.qd, qd) < 1e-4);
  CHECK(relative_error(from_qd.log, from_qd.log.qdd, qdd) < 1e-3);
  CHECK(contains(from_qd.summary(), "no qdd columns: estimated from the given qd"));
}

TEST_CASE("estimate_rates and the log reader: each refusal of a log of t, q and tau, at its place in the file") {
  // The log reader: without qd and qdd, a t column; qdd without qd is refused.
  CHECK(error_of([] { parse("q1,q2,tau1,tau2\n0,0,0,0\n"); }) ==
        "log.csv:1:1: header: expected the columns qd1 (or qd_a), qd2 (or qd_b), qdd1 (or qdd_a), qdd2 (or qdd_b), found none of "
        "that name (without qd or qdd columns, a t column to estimate them from q)");
  CHECK(error_of([] { parse("t,q1,q2,qdd1,qdd2,tau1,tau2\n0,0,0,0,0,0,0\n"); }) ==
        "log.csv:1:1: header: expected qd1.. columns beside the qdd1.. columns (or neither, estimated from q and t), found none");
  CHECK(error_of([] { parse("t,q1,q2,qd1,tau1,tau2\n0,0,0,0,0,0\n"); }).rfind("log.csv:1:1: header: expected the columns qd2 (or qd_b)", 0) == 0);
  CHECK(error_of([] { parse("t,q1,q2,tau1,tau2\nnow,0,0,0,0\n"); }) == "log.csv:2:1: t: expected a number, found 'now'");

  // Times that do not increase, and gaps, at the sample's line and its t cell's column.
  const identify::Log even = parse("q1,q2,tau1,tau2, t\n" + [] {
    std::string r;
    for (int k = 0; k < 10; ++k) r += "0, 0, 0, 0, " + model::shortest_decimal(0.001 * k) + "\n";
    return r;
  }());
  CHECK(even.t.size() == 10);
  const identify::Log back = parse("t,q1,q2,tau1,tau2\n0,0,0,0,0\n0.001,0,0,0,0\n0.001,0,0,0,0\n");
  CHECK(error_of([&] { identify::estimate_rates(back); }) == "log.csv:4:1: t: expected a time after the previous sample's 0.001, found 0.001");
  const identify::Log gap = parse("q1,q2,tau1,tau2, t\n0,0,0,0, 0\n0,0,0,0, 0.001\n0,0,0,0, 0.002\n0,0,0,0, 0.01\n0,0,0,0, 0.011\n");
  CHECK(error_of([&] { identify::estimate_rates(gap); }) ==
        "log.csv:5:10: t: expected steps of at most 3 times the median step 0.001 s, found a gap of 0.008 s after t = 0.002");
  // Too short for the filter's transient, and a cutoff at or past Nyquist.
  CHECK(error_of([&] { identify::estimate_rates(even); }) ==
        "log.csv:12:1: expected more than 300 samples to estimate rates from at a cutoff of 20 Hz (the filter's transient of 150 "
        "samples at each end is dropped), found 10");
  CHECK(error_of([&] { identify::estimate_rates(even, 500.0); }) ==
        "--cutoff: expected a frequency above 0 and below half the sampling rate (500 Hz), found 500 Hz");
}

TEST_CASE("eomgen identify on a log of t, q and tau only estimates the rates, says so, and fits as the full log does") {
  // The UR5 on a Fourier trajectory at 500 Hz: tau from the runtime's RNEA; one log with every
  // column, one with t, q and tau only.
  const eomgen::testing::Scratch scratch;
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "ur5.yaml").string();
  const model::Model m = description::load(robot);
  const Model<double> rt = model::to_runtime(m);
  Data<double> data(rt);
  const int n = m.nv(), samples = 4000;
  const double rate = 500;
  std::string full = "t", short_log = "t";
  for (int k = 1; k <= n; ++k) full += fmt::format(",q{}", k), short_log += fmt::format(",q{}", k);
  for (int k = 1; k <= n; ++k) full += fmt::format(",qd{}", k);
  for (int k = 1; k <= n; ++k) full += fmt::format(",qdd{}", k);
  for (int k = 1; k <= n; ++k) full += fmt::format(",tau{}", k), short_log += fmt::format(",tau{}", k);
  full += "\n", short_log += "\n";
  for (int s = 0; s < samples; ++s) {
    const double t = s / rate;
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int k = 0; k < n; ++k) {
      q[k] = qd[k] = qdd[k] = 0;
      for (int l = 1; l <= 3; ++l) {
        const double w = 2 * M_PI * 0.25 * l, a = 0.4 / l * std::cos(1.7 * k + l), b = 0.3 / l * std::sin(0.9 * k + 2 * l);
        q[k] += a * std::sin(w * t) + b * std::cos(w * t);
        qd[k] += w * (a * std::cos(w * t) - b * std::sin(w * t));
        qdd[k] += -w * w * (a * std::sin(w * t) + b * std::cos(w * t));
      }
    }
    const Eigen::VectorXd tau = rnea(rt, data, q, qd, qdd);
    std::string time = model::shortest_decimal(t), qs, rest, taus;
    for (int k = 0; k < n; ++k) qs += "," + model::shortest_decimal(q[k]), taus += "," + model::shortest_decimal(tau[k]);
    for (const Eigen::VectorXd* x : {&qd, &qdd})
      for (int k = 0; k < n; ++k) rest += "," + model::shortest_decimal((*x)[k]);
    full += time + qs + rest + taus + "\n";
    short_log += time + qs + taus + "\n";
  }
  const std::string cli = std::string(EOMGEN_CLI) + " identify '" + robot + "' '";
  const std::string full_path = scratch.write("full.csv", full), short_path = scratch.write("short.csv", short_log);
  const fs::path err = scratch.dir / "err.txt", json = scratch.dir / "fit.json";
  REQUIRE(eomgen::testing::run(cli + short_path + "' --format json > '" + json.string() + "' 2> '" + err.string() + "'") == 0);
  CAPTURE(eomgen::testing::read_text(err));
  CHECK(contains(eomgen::testing::read_text(err),
                 "eomgen identify: " + short_path + ": no qd and qdd columns: estimated from q by a 4th-order Butterworth low-pass at "
                 "20 Hz, forwards and backwards (zero phase), then central differences; tau filtered alike; 75 samples dropped at "
                 "each end (the filter's transient), 3850 used\n"));

  // The two fits predict the same torques on fresh states (the estimate's error is the central
  // differences' truncation, h^2 w^2 / 6 ~ 1e-5 at the trajectory's highest harmonic).
  const identify::BaseRegressor base = identify::base_regressor_function(m);
  const auto fitted = [&](const std::string& path) {
    identify::Log log = identify::read_log(path, identify::log_columns(m));
    if (!log.has_qd) log = identify::estimate_rates(log).log;
    return identify::identify(log, base.evaluate, base.names, base.expressions).value;
  };
  const Eigen::VectorXd beta_full = fitted(full_path), beta_short = fitted(short_path);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double error = 0, scale = 0;
  for (int s = 0; s < 50; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int k = 0; k < n; ++k) q[k] = M_PI * u(rng), qd[k] = u(rng), qdd[k] = 2 * u(rng);
    Eigen::MatrixXd Y(n, static_cast<Eigen::Index>(base.names.size()));
    base.evaluate(q, qd, qdd, Y);
    error = std::max(error, (Y * (beta_short - beta_full)).cwiseAbs().maxCoeff());
    scale = std::max(scale, (Y * beta_full).cwiseAbs().maxCoeff());
  }
  CAPTURE(error / scale);
  CHECK(error < 1e-3 * scale);

  // A bad time column: one line, exit 2, nothing on stdout.
  std::string bad = short_log;
  bad.replace(bad.find("\n0.004,"), 7, "\n0.001,");
  const std::string bad_path = scratch.write("bad.csv", bad);
  CHECK(eomgen::testing::run(cli + bad_path + "' > '" + json.string() + "' 2> '" + err.string() + "'") == 2);
  CHECK(eomgen::testing::read_text(json).empty());
  const std::string message = eomgen::testing::read_text(err);
  CHECK(message == bad_path + ":4:1: t: expected a time after the previous sample's 0.002, found 0.001\n");
  CHECK(eomgen::testing::run(cli + short_path + "' --cutoff 300 > /dev/null 2> '" + err.string() + "'") == 2);
  CHECK(contains(eomgen::testing::read_text(err), "--cutoff: expected a frequency above 0 and below half the sampling rate (250 Hz), found 300 Hz"));
}
