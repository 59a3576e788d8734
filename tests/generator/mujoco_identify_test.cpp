// Identification closed on data eomgen did not make: MuJoCo simulates the Panda of
// tests/data/identify/panda_nohand_frictionloss.xml (Menagerie's, with armature, damping and a
// frictionloss on every joint) tracking an exciting trajectory (support/mujoco_log.hpp), and
// eomgen identifies it from the log. Noise-free with MuJoCo's frictionloss off, MuJoCo's dynamics
// are M qdd + c + g + armature qdd + damping qd, eomgen's model of the file without its Coulomb
// friction, so the fit is K pi of the file; with frictionloss on, its Coulomb columns find the
// frictionloss values (MuJoCo's friction being a soft constraint, not sign(qd)); and a noisy log
// of t, q and tau as a robot records it predicts the torques of another trajectory. Also the
// helper's log format and determinism, its trajectory files, and the simulate_log program.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "description/mjcf_oracle.hpp"
#include "identify/excite.hpp"
#include "identify/identify.hpp"
#include "identify/log.hpp"
#include "identify/rates.hpp"
#include "model/model.hpp"
#include "support/mujoco_log.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::contains;
using eomgen::testing::SimulatedLogOptions;
using Eigen::VectorXd;
using Kind = symbolic::StandardParameter::Kind;

namespace {

const std::string panda = std::string(EOMGEN_SOURCE_DIR) + "/tests/data/identify/panda_nohand_frictionloss.xml";
/// The file's frictionloss per joint (N m); Menagerie's armature 0.1 kg m^2 and damping 1 N m s on each.
const double frictionloss[7] = {0.8, 0.7, 0.6, 0.5, 0.35, 0.3, 0.2};

/// The Panda as eomgen reads the file, and its base regressor; without `coulomb`, its joints'
/// Coulomb friction set to 0, so that the regressor has no Coulomb columns (MuJoCo's frictionloss
/// off). Each derived once (the base parameters in exact arithmetic are most of a case's time).
struct Panda {
  model::Model model;
  identify::BaseRegressor base;
};
const Panda& panda_robot(bool coulomb) {
  static std::map<bool, Panda> made;
  auto it = made.find(coulomb);
  if (it == made.end()) {
    model::Model m = description::load(panda);
    if (!coulomb)
      for (model::Joint& j : m.joints) j.coulomb = 0;
    identify::BaseRegressor base = identify::base_regressor_function(m);
    it = made.emplace(coulomb, Panda{std::move(m), std::move(base)}).first;
  }
  return it->second;
}

/// An exciting trajectory of the Panda (its base regressor with the Coulomb columns), a short
/// optimization for speed; one per seed, computed once.
const identify::FourierTrajectory& exciting(unsigned seed) {
  static std::map<unsigned, identify::FourierTrajectory> made;
  auto it = made.find(seed);
  if (it == made.end()) {
    const Panda& robot = panda_robot(true);
    identify::ExciteOptions options;
    options.seed = seed;
    options.restarts = 1;
    options.evaluations = 30;
    options.optimization_samples = 50;
    it = made.emplace(seed, identify::excite(identify::joint_ranges(robot.model), robot.base.evaluate,
                                             static_cast<int>(robot.base.names.size()), options)
                                .trajectory)
             .first;
  }
  return it->second;
}

testing::DesiredTrajectory desired(const identify::FourierTrajectory& f) {
  return [&f](double t, VectorXd& q, VectorXd& qd, VectorXd& qdd) { f.evaluate(t, q, qd, qdd); };
}

/// eomgen's own base parameters of the model: K pi.
VectorXd k_pi(const model::Model& m, const identify::BaseRegressor& base) {
  return base.K * identify::standard_parameter_values(m, base.standard);
}

identify::Log parse(const std::string& csv, const model::Model& m) {
  return identify::parse_log(csv, "mujoco.csv", identify::log_columns(m));
}

/// Each joint's RMS of tau - Y_b beta over a log with rates.
VectorXd prediction_rms(const identify::Log& log, const identify::BaseRegressor& base, const VectorXd& beta) {
  VectorXd sum = VectorXd::Zero(log.nv());
  Eigen::MatrixXd Y(log.nv(), beta.size());
  for (int s = 0; s < log.samples(); ++s) {
    base.evaluate(log.q.row(s).transpose(), log.qd.row(s).transpose(), log.qdd.row(s).transpose(), Y);
    sum += (log.tau.row(s).transpose() - Y * beta).cwiseAbs2();
  }
  return (sum / static_cast<double>(log.samples())).cwiseSqrt();
}

}  // namespace

TEST_CASE("mujoco identify: the test Panda loads with MuJoCo's armature, damping and frictionloss per joint, and its dynamics are MuJoCo's") {
  const model::Model& m = panda_robot(true).model;
  REQUIRE(m.dof() == 7);
  const GiNaC::exmap defaults = m.defaults();
  for (int i = 0; i < 7; ++i) {
    CAPTURE(i);
    const model::Joint& j = m.joints[static_cast<std::size_t>(i)];
    CHECK(j.name.raw() == fmt::format("joint{}", i + 1));
    CHECK(model::evaluate(j.armature, defaults) == doctest::Approx(0.1).epsilon(1e-12));
    CHECK(model::evaluate(j.viscous, defaults) == doctest::Approx(1).epsilon(1e-12));
    CHECK(model::evaluate(j.coulomb, defaults) == doctest::Approx(frictionloss[i]).epsilon(1e-12));
  }
  // Each joint's viscous and Coulomb friction is a base parameter alone; so is the armature but
  // at joints 1 and 2, which the links' inertias about those axes absorb.
  const identify::BaseRegressor& base = panda_robot(true).base;
  std::string single;
  for (std::size_t k = 0; k < base.names.size(); ++k)
    if (base.single[k] >= 0 && base.standard[static_cast<std::size_t>(base.single[k])].kind >= Kind::armature)
      single += " " + base.names[k].raw();
  CHECK(single == " joint1.viscous joint1.coulomb joint2.viscous joint2.coulomb joint3.armature joint3.viscous joint3.coulomb"
                  " joint4.armature joint4.viscous joint4.coulomb joint5.armature joint5.viscous joint5.coulomb joint6.armature"
                  " joint6.viscous joint6.coulomb joint7.armature joint7.viscous joint7.coulomb");
  const description::MujocoComparison oracle = description::compare_with_mujoco(m, 50);
  CAPTURE(oracle.text());
  CHECK(oracle.compared);
  CHECK(oracle.passed());
}

TEST_CASE("mujoco identify: simulate_log writes identify's columns, jittered times, encoder counts; the same seed the same log") {
  const model::Model& m = panda_robot(true).model;
  SimulatedLogOptions options;
  options.duration = 0.3;
  options.encoder_resolution = 2 * M_PI / (1 << 18);
  const testing::SimulatedLog simulated = testing::simulate(panda, desired(exciting(1)), options);
  const std::string& csv = simulated.csv;
  std::string header = "t";
  for (const char* kind : {"q", "tau"})
    for (int i = 1; i <= 7; ++i) header += fmt::format(",{}_joint{}", kind, i);
  CHECK(csv.substr(0, csv.find('\n')) == header);
  const identify::Log log = parse(csv, m);
  CHECK(!log.has_qd);
  CHECK(!log.has_qdd);
  CHECK(log.samples() == simulated.samples);
  CHECK(log.t(0) == 0);
  CHECK(log.t(log.samples() - 1) <= 0.3);
  CHECK(log.t(log.samples() - 1) > 0.3 - 1.2e-3);
  double shortest = 1, longest = 0;
  for (int s = 1; s < log.samples(); ++s) {
    shortest = std::min(shortest, log.t(s) - log.t(s - 1));
    longest = std::max(longest, log.t(s) - log.t(s - 1));
  }
  CAPTURE(shortest);
  CAPTURE(longest);
  CHECK(shortest >= 0.8e-3 * (1 - 1e-9));
  CHECK(longest <= 1.2e-3 * (1 + 1e-9));
  CHECK(longest - shortest > 0.3e-3);  // the jitter is there
  double off_count = 0;  // the largest distance of a logged q from a whole number of counts
  for (int s = 0; s < log.samples(); ++s)
    for (int i = 0; i < 7; ++i) {
      const double counts = log.q(s, i) / options.encoder_resolution;
      off_count = std::max(off_count, std::abs(counts - std::round(counts)));
    }
  CHECK(off_count < 1e-6);
  // Computed torque tracks the trajectory (the feedback corrects the hold's drift).
  CAPTURE(simulated.tracking_error);
  CHECK(simulated.tracking_error < 1e-3);
  CHECK(simulated.tau_sigma.isApprox(0.01 * simulated.tau_rms));

  CHECK(testing::simulate_log(panda, desired(exciting(1)), options) == csv);
  options.seed = 2;
  CHECK(testing::simulate_log(panda, desired(exciting(1)), options) != csv);
  options.rates = true;
  const identify::Log with_rates = parse(testing::simulate_log(panda, desired(exciting(1)), options), m);
  CHECK(with_rates.has_qd);
  CHECK(with_rates.has_qdd);

  options.jitter = 1;
  CHECK_THROWS_WITH_AS(testing::simulate(panda, desired(exciting(1)), options), "simulate_log: jitter: expected a fraction in [0, 1), found 1",
                       std::invalid_argument);
}

TEST_CASE("mujoco identify: noise-free, with MuJoCo's frictionloss off, the fit is eomgen's K pi of the file") {
  // MuJoCo's dynamics are then M qdd + c + g + armature qdd + damping qd: eomgen's model of the
  // file with its Coulomb friction set to 0 (no Coulomb columns to fit).
  const model::Model& m = panda_robot(false).model;
  const identify::BaseRegressor& base = panda_robot(false).base;
  SimulatedLogOptions options;
  options.tau_noise = 0;
  options.frictionloss = false;
  options.rates = true;
  options.duration = 5;  // half the trajectory's period: 5,000 samples for 55 base parameters
  const identify::Log log = parse(testing::simulate_log(panda, desired(exciting(1)), options), m);
  const identify::IdentifyResult fit = identify::identify(log, base.evaluate, base.names, base.expressions);
  const VectorXd beta = k_pi(m, base);
  REQUIRE(fit.value.size() == beta.size());
  double worst = 0;
  std::string at;
  for (Eigen::Index k = 0; k < beta.size(); ++k) {
    const double e = std::abs(fit.value(k) - beta(k)) / std::max(std::abs(beta(k)), 1e-3 * beta.cwiseAbs().maxCoeff());
    if (e > worst) worst = e, at = base.names[static_cast<std::size_t>(k)].raw();
  }
  const double norm_error = (fit.value - beta).norm() / beta.norm();
  // Measured: 55 base parameters, condition number 40, the worst 1.3e-12 relative (link4.Iyz, of
  // 1e-3 times the largest), 2.7e-15 relative in norm, the residual 5e-14 N m: round-off.
  CAPTURE(fit.condition_number);
  CAPTURE(at);
  CAPTURE(norm_error);
  CAPTURE(fit.residual_rms.maxCoeff());
  CHECK(worst < 1e-9);
  CHECK(norm_error < 1e-12);
  CHECK(fit.residual_rms.maxCoeff() < 1e-10);
}

TEST_CASE("mujoco identify: noise-free, with MuJoCo's frictionloss on, the Coulomb columns find the frictionloss values") {
  const model::Model& m = panda_robot(true).model;
  const identify::BaseRegressor& base = panda_robot(true).base;
  SimulatedLogOptions options;
  options.tau_noise = 0;
  options.rates = true;  // the trajectory's whole period (10 s)
  const identify::Log log = parse(testing::simulate_log(panda, desired(exciting(1)), options), m);
  const identify::IdentifyResult fit = identify::identify(log, base.evaluate, base.names, base.expressions);
  const VectorXd beta = k_pi(m, base);
  // MuJoCo's frictionloss is a soft constraint, made stiff in the test file (solreffriction,
  // solimpfriction): it holds a joint at rest and slides at nearly the full frictionloss, as the
  // Coulomb column's f_c tanh(qd / 1e-3) has it. Measured: each estimate within 1.1% of the file's
  // (joint5 +1.1%, joint4 +0.86%, the others 0.04-0.24%), the residual 0.01-0.05 N m RMS, from the
  // instants near each velocity reversal where the two differ.
  std::string figures;
  for (std::size_t k = 0; k < base.names.size(); ++k) {
    const int p = base.single[k];
    const auto e = static_cast<Eigen::Index>(k);
    if (p < 0 || base.standard[static_cast<std::size_t>(p)].kind != Kind::coulomb) continue;
    const int joint = base.standard[static_cast<std::size_t>(p)].body;
    CAPTURE(joint);
    CHECK(beta(e) == doctest::Approx(frictionloss[joint]).epsilon(1e-12));
    figures += fmt::format(" joint{} {:.4g} ({:+.2g}%)", joint + 1, fit.value(e), 100 * (fit.value(e) - beta(e)) / beta(e));
    CHECK(std::abs(fit.value(e) - beta(e)) < 0.02 * beta(e));
  }
  CAPTURE(figures);
  CAPTURE(fit.residual_rms.transpose());
  for (int i = 0; i < 7; ++i) CHECK(fit.residual_rms(i) < 0.2 * frictionloss[i]);
}

TEST_CASE("mujoco identify: a noisy log of t, q and tau (encoder counts, jitter, 1% torque noise) predicts another trajectory's torques") {
  // The log as a robot records it: q in counts of an 18-bit encoder, the torque with Gaussian
  // noise of 1% of each joint's RMS, the period jittered by 20%; the rates estimated and the fit
  // weighted per joint, as `eomgen identify` does it. The fit's torques against MuJoCo's on
  // another trajectory, simulated noise-free, each joint's RMS error as a multiple of its noise.
#if EOMGEN_TESTS_SANITIZED
  const std::vector<bool> cases = {true};  // under the sanitizers, the log with friction alone
#else
  const std::vector<bool> cases = {false, true};
#endif
  for (const bool with_frictionloss : cases) {
    CAPTURE(with_frictionloss);
    const model::Model& m = panda_robot(with_frictionloss).model;
    const identify::BaseRegressor& base = panda_robot(with_frictionloss).base;
    SimulatedLogOptions options;
    options.encoder_resolution = 2 * M_PI / (1 << 18);
    options.tau_noise = 0.01;
    options.jitter = 0.2;
    options.frictionloss = with_frictionloss;
    const testing::SimulatedLog simulated = testing::simulate(panda, desired(exciting(1)), options);
    const identify::EstimatedRates rates = identify::estimate_rates(parse(simulated.csv, m));
    const identify::IdentifyResult fit = identify::identify(rates.log, base.evaluate, base.names, base.expressions);
    REQUIRE(fit.joint_sigma.size() == 7);  // weighted

    SimulatedLogOptions fresh_options;
    fresh_options.tau_noise = 0;
    fresh_options.rates = true;
    fresh_options.seed = 2;
    fresh_options.duration = 5;
    fresh_options.frictionloss = with_frictionloss;
    const identify::Log fresh = parse(testing::simulate_log(panda, desired(exciting(2)), fresh_options), m);
    const VectorXd factor = prediction_rms(fresh, base, fit.value).cwiseQuotient(simulated.tau_sigma);
    // The file's own parameters, K pi, predict as well as the model can: exactly without
    // frictionloss, with it no better than sign(qd) is MuJoCo's friction.
    const VectorXd floor = prediction_rms(fresh, base, k_pi(m, base)).cwiseQuotient(simulated.tau_sigma);
    CAPTURE(simulated.tau_sigma.transpose());
    CAPTURE(factor.transpose());
    CAPTURE(floor.transpose());
    if (!with_frictionloss) {
      // Measured 0.04 (joint2) to 0.09 (joint5) of the noise: the fit averages it out over 10,000 samples.
      CHECK(factor.maxCoeff() < 0.25);
      continue;
    }
    // Measured 0.88, 0.17, 0.32, 0.32, 0.99, 1.15, 0.68 times the noise, within 0.08 of K pi's
    // own 0.80, 0.12, 0.30, 0.27, 0.96, 1.08, 0.67: the fit is as good as the file's
    // parameters, and what is left is MuJoCo's friction near each velocity reversal against the
    // Coulomb model, which the wrist joints' small torques (and so small noise) show most. The
    // target: within 2 times the noise on every joint.
#if !EOMGEN_TESTS_SANITIZED  // its ADMM takes half a minute at -O1 under the sanitizers; the UR5's -o tests run there
    // identify -o's description: the consistent standard parameters nearest the file's with the
    // fit's base parameters; they predict as the fit does.
    const identify::PhysicalConstraint constraint{base.K, base.standard, identify::standard_parameter_values(m, base.standard)};
    const identify::KeptFit kept = identify::keep_fit(fit, constraint);
    CHECK(kept.reproduces);
    const VectorXd written = prediction_rms(fresh, base, base.K * kept.pi).cwiseQuotient(simulated.tau_sigma);
    CAPTURE(written.transpose());
    CHECK((written - factor).cwiseQuotient(factor).maxCoeff() < 0.1);  // within 1.1 times the fit's
#endif
    for (int i = 0; i < 7; ++i) {
      CAPTURE(i);
      CHECK(factor(i) < 2.0);
      CHECK(factor(i) < floor(i) + 0.1);
    }
  }
}

TEST_CASE("mujoco identify: a trajectory file as excite writes it, between its samples by quintic Hermite; each refusal at its place") {
  const model::Model& m = panda_robot(true).model;
  const identify::LogColumns columns = identify::log_columns(m);
  // excite's CSV of the trajectory at 100 Hz, read back and evaluated between the samples.
  const identify::FourierTrajectory& f = exciting(1);
  identify::ExciteResult samples;
  const int n = 1000;
  samples.t.resize(n);
  samples.q.resize(n, 7), samples.qd.resize(n, 7), samples.qdd.resize(n, 7);
  for (int s = 0; s < n; ++s) {
    VectorXd q, qd, qdd;
    f.evaluate(s / 100.0, q, qd, qdd);
    samples.t(s) = s / 100.0;
    samples.q.row(s) = q.transpose(), samples.qd.row(s) = qd.transpose(), samples.qdd.row(s) = qdd.transpose();
  }
  const testing::SampledTrajectory read = testing::parse_trajectory(identify::excite_csv(samples), "traj.csv", columns);
  CHECK(read.start() == 0);
  CHECK(read.end() == doctest::Approx(9.99).epsilon(1e-12));
  double error[3] = {0, 0, 0}, scale[3] = {0, 0, 0};
  for (double t = 0.003; t < 9.98; t += 0.0137) {
    VectorXd q, qd, qdd, q_i, qd_i, qdd_i;
    f.evaluate(t, q, qd, qdd);
    read.evaluate(t, q_i, qd_i, qdd_i);
    const VectorXd* exact[3] = {&q, &qd, &qdd};
    const VectorXd* interpolated[3] = {&q_i, &qd_i, &qdd_i};
    for (int k = 0; k < 3; ++k) {
      error[k] = std::max(error[k], (*interpolated[k] - *exact[k]).cwiseAbs().maxCoeff());
      scale[k] = std::max(scale[k], exact[k]->cwiseAbs().maxCoeff());
    }
  }
  CAPTURE(error[0] / scale[0]);
  CAPTURE(error[1] / scale[1]);
  CAPTURE(error[2] / scale[2]);
  CHECK(error[0] < 1e-9 * scale[0]);
  CHECK(error[1] < 1e-7 * scale[1]);
  CHECK(error[2] < 1e-5 * scale[2]);

  const auto refusal = [&](const std::string& text) -> std::string {
    try {
      testing::parse_trajectory(text, "traj.csv", columns);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  std::string header = "t";
  for (const char* kind : {"q", "qd", "qdd"})
    for (int i = 1; i <= 7; ++i) header += fmt::format(",{}{}", kind, i);
  const std::string row = ",0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  CHECK(refusal("") == "traj.csv:1:1: expected a header row (t, q.., qd.., qdd..), found an empty file");
  CHECK(refusal(header.substr(2) + "\n0" + row.substr(2) + "1" + row.substr(2)) ==
        "traj.csv:1:1: expected a column t (the time in seconds), found none");
  CHECK(refusal("t,q1\n0,1\n1,2\n") == "traj.csv:1:1: expected a column q_joint2 or q2, found none");
  CHECK(refusal(header + "\n0" + row) == "traj.csv:3:1: expected two samples or more, found 1");
  CHECK(refusal(header + "\n0" + row + "0" + row) == "traj.csv:3:1: t: expected a time after the previous sample's 0, found 0");
  CHECK(refusal(header + "\n0" + row + "1,x" + row.substr(2)) == "traj.csv:3:3: q1: expected a finite number, found 'x'");
  CHECK(refusal(header + "\n0" + row + "1,0\n") == "traj.csv:3:1: expected 22 cells as in the header, found 2");
}

TEST_CASE("mujoco identify: the simulate_log program writes the log of a trajectory file; bad input is one line, exit 2") {
  const testing::Scratch scratch;
  const model::Model& m = panda_robot(true).model;
  identify::ExciteResult samples;
  const int n = 51;  // 0.5 s at 100 Hz
  samples.t.resize(n);
  samples.q.resize(n, 7), samples.qd.resize(n, 7), samples.qdd.resize(n, 7);
  for (int s = 0; s < n; ++s) {
    VectorXd q, qd, qdd;
    exciting(1).evaluate(s / 100.0, q, qd, qdd);
    samples.t(s) = s / 100.0;
    samples.q.row(s) = q.transpose(), samples.qd.row(s) = qd.transpose(), samples.qdd.row(s) = qdd.transpose();
  }
  const std::string traj = scratch.write("traj.csv", identify::excite_csv(samples));
  const std::string log = (scratch.dir / "log.csv").string(), err = (scratch.dir / "err.txt").string();
  const std::string tool = std::string(EOMGEN_SIMULATE_LOG) + " '" + panda + "' '";
  REQUIRE(testing::run(tool + traj + "' -o '" + log + "' --noise 0.01 --jitter 0.2 --seed 3 --rates 2> '" + err + "'") == 0);
  CHECK(testing::read_text(err).empty());
  const identify::Log written = parse(testing::read_text(log), m);
  CHECK(written.has_qd);
  CHECK(written.samples() >= 400);
  CHECK(written.t(written.samples() - 1) <= 0.5);
  // The same seed, the same log; the helper's, with the same options.
  SimulatedLogOptions options;
  options.tau_noise = 0.01;
  options.seed = 3;
  options.rates = true;
  options.duration = 0.5;
  const testing::SampledTrajectory read = testing::parse_trajectory(identify::excite_csv(samples), "traj.csv", identify::log_columns(m));
  const auto sampled = [&read](double t, VectorXd& q, VectorXd& qd, VectorXd& qdd) { read.evaluate(t, q, qd, qdd); };
  CHECK(testing::read_text(log) == testing::simulate_log(panda, sampled, options));

  const auto refused = [&](const std::string& arguments) {
    std::filesystem::remove(log);
    const int status = testing::run(tool + arguments + " 2> '" + err + "'");
    const std::string message = testing::read_text(err);
    CAPTURE(message);
    CHECK(std::count(message.begin(), message.end(), '\n') == 1);
    CHECK(!std::filesystem::exists(log));
    return status == 2 ? message : "exit " + std::to_string(status) + ": " + message;
  };
  CHECK(refused(traj + "' -o '" + log + "' --jitter 1") == "simulate_log: --jitter: expected a number in [0, 1), found '1'\n");
  CHECK(refused(traj + "' -o '" + log + "' --noise") == "simulate_log: --noise: expected a value, found none\n");
  CHECK(refused(traj + "' -o '" + log + "' --seed 1.5") == "simulate_log: --seed: expected a whole number, found '1.5'\n");
  CHECK(refused(traj + "' -o '" + log + "' --frobnicate") == "simulate_log: --frobnicate: unknown option\n");
  CHECK(refused(traj + "'") == "simulate_log: -o LOG.csv is required\n");
  const std::string short_traj = scratch.write("short.csv", "t,q1\n0,0\n");
  CHECK(refused(short_traj + "' -o '" + log + "'") == "simulate_log: " + short_traj + ":1:1: expected a column q_joint2 or q2, found none\n");
  CHECK(contains(refused((scratch.dir / "missing.csv").string() + "' -o '" + log + "'"), "missing.csv: cannot read"));
}
