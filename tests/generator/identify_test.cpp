// Identification on its own, against a hand-derived base regressor: the planar 2R (joints about
// z, gravity along -y, link frames at the joints), whose six base parameters are
//   beta = (I_zz1 + m2 L1^2, I_zz2, mc_x2, mc_y2, mc_x1 + m2 L1, mc_y1)
// with I_zz about each link frame's origin. The regressor is first checked against the runtime's
// RNEA on robots/planar_2r.yaml; then the fit (noise-free and noisy logs), its warnings and
// errors, the log reader's every refusal with its place in the file, the JSON through jq, the
// identified values written back into a description, and the exciting trajectories.
#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "description/inertia.hpp"
#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "emit/torque_plot.hpp"
#include "emit/yaml_writer.hpp"
#include "eomgen/rnea.hpp"
#include "error.hpp"
#include "identify/excite.hpp"
#include "identify/identify.hpp"
#include "identify/log.hpp"
#include "identify/physical.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"
#include "symbolic/regressor.hpp"

using namespace eomgen;
using eomgen::testing::contains;
using Eigen::VectorXd;
namespace fs = std::filesystem;

namespace {

constexpr double L1 = 1.0, gravity = 9.81;  // robots/planar_2r.yaml's L1 and g

/// Y_b of the planar 2R, from Lagrange's equations with
///   L = 1/2 b1 qd1^2 + 1/2 b2 w^2 + L1 qd1 w (b3 c2 - b4 s2) - g (b5 s1 + b6 c1 + b3 s12 + b4 c12),
/// w = qd1 + qd2 (the potential energy is g times the height y).
void planar_2r_regressor(const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, Eigen::MatrixXd& Y) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0)), s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  const double w = qd(0) + qd(1), wd = qdd(0) + qdd(1), g = gravity;
  Y(0, 0) = qdd(0);
  Y(1, 0) = 0;
  Y(0, 1) = wd;
  Y(1, 1) = wd;
  Y(0, 2) = L1 * c2 * (wd + qdd(0)) - L1 * s2 * qd(1) * (w + qd(0)) + g * c12;
  Y(1, 2) = L1 * c2 * qdd(0) + L1 * s2 * qd(0) * qd(0) + g * c12;
  Y(0, 3) = -L1 * s2 * (wd + qdd(0)) - L1 * c2 * qd(1) * (w + qd(0)) - g * s12;
  Y(1, 3) = -L1 * s2 * qdd(0) + L1 * c2 * qd(0) * qd(0) - g * s12;
  Y(0, 4) = g * c1;
  Y(1, 4) = 0;
  Y(0, 5) = -g * s1;
  Y(1, 5) = 0;
}

const std::vector<eomgen::model::Text> names = {"link1.IzzR", "link2.Izz", "link2.mcx", "link2.mcy", "link1.mcxR", "link1.mcy"};
const std::vector<std::string> expressions = {"I_zz1 + L1^2*m2", "I_zz2", "mc_x2", "mc_y2", "mc_x1 + L1*m2", "mc_y1"};
const identify::LogColumns columns{{"joint1", "joint2"}, {"joint1", "joint2"}};

/// beta of a physical 2R (and one the fit has to find).
VectorXd true_beta() {
  VectorXd beta(6);
  beta << 2.3, 0.7, 0.9, -0.12, 1.6, 0.05;
  return beta;
}

struct State {
  VectorXd q, qd, qdd;
};

/// Random states: q in [-pi, pi], qd in [-2, 2], qdd in [-5, 5].
std::vector<State> random_states(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<State> states;
  for (int k = 0; k < n; ++k) {
    State s{VectorXd(2), VectorXd(2), VectorXd(2)};
    for (int i = 0; i < 2; ++i) {
      s.q(i) = M_PI * u(rng);
      s.qd(i) = 2 * u(rng);
      s.qdd(i) = 5 * u(rng);
    }
    states.push_back(s);
  }
  return states;
}

VectorXd torque(const State& s, const VectorXd& beta) {
  Eigen::MatrixXd Y(2, 6);
  planar_2r_regressor(s.q, s.qd, s.qdd, Y);
  return Y * beta;
}

/// A log's CSV text: t, q, qd, qdd, tau (tau = Y_b beta + Gaussian noise of `sigma`).
std::string log_text(const std::vector<State>& states, const VectorXd& beta, double sigma = 0, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma > 0 ? sigma : 1);
  std::ostringstream out;
  out.precision(17);
  out << "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n";
  for (std::size_t k = 0; k < states.size(); ++k) {
    const State& s = states[k];
    VectorXd tau = torque(s, beta);
    if (sigma > 0)
      for (int i = 0; i < 2; ++i) tau(i) += noise(rng);
    out << 0.01 * static_cast<double>(k) << "," << s.q(0) << "," << s.q(1) << "," << s.qd(0) << "," << s.qd(1) << ","
        << s.qdd(0) << "," << s.qdd(1) << "," << tau(0) << "," << tau(1) << "\n";
  }
  return out.str();
}

identify::IdentifyResult fit(const std::string& csv, const identify::FitOptions& options = {}) {
  return identify::identify(identify::parse_log(csv, "log.csv", columns), planar_2r_regressor, names, expressions, nullptr, options);
}

/// The message of the DescriptionError that `f` throws ("" if none).
template <class F>
std::string description_error(const F& f) {
  try {
    f();
  } catch (const DescriptionError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("identify: the hand-derived planar 2R base regressor times its base parameters is the runtime's RNEA") {
  const model::Model model = eomgen::testing::load_robot("planar_2r");
  const eomgen::Model<double> runtime = model::to_runtime(model);
  eomgen::Data<double> data(runtime);
  // m1 = m2 = L1 = L2 = 1, point masses at the link ends: mc_x1 = m1 L1, I_zz1 = m1 L1^2, ...
  VectorXd beta(6);
  beta << 1 + 1, 1, 1, 0, 1 + 1, 0;
  for (const State& s : random_states(50, 3)) {
    const VectorXd tau = eomgen::rnea(runtime, data, s.q, s.qd, s.qdd);
    CHECK((torque(s, beta) - tau).norm() <= 1e-12 * (1 + tau.norm()));
  }
}

TEST_CASE("identify: noise-free data recovers beta to 1e-8") {
  const VectorXd beta = true_beta();
  const identify::IdentifyResult result = fit(log_text(random_states(200, 1), beta));
  REQUIRE(result.value.size() == 6);
  CHECK((result.value - beta).cwiseAbs().maxCoeff() < 1e-8);
  CHECK(result.samples == 200);
  CHECK(result.residual_rms.size() == 2);
  CHECK(result.residual_rms.maxCoeff() < 1e-9);
  CHECK(result.std_error.maxCoeff() < 1e-9);
  CHECK(result.condition_number > 1);
  CHECK(result.condition_number < identify::condition_warning_threshold);
  CHECK(result.warnings.empty());
}

TEST_CASE("compress: the log's least squares in a few rows per joint, over blocks of samples, exactly") {
  // 1300 samples: two full blocks and a partial one; joint 2's rows touch only three columns.
  const std::vector<State> states = random_states(1300, 5);
  const identify::Log log = identify::parse_log(log_text(states, true_beta(), 0.1), "log.csv", columns);
  const identify::CompressedLog compressed = identify::compress(log, planar_2r_regressor, 6);
  CHECK(compressed.samples == 1300);
  REQUIRE(compressed.joints.size() == 2);
  CHECK(compressed.joints[0].rows() == 7);  // B + 1 columns: at most B + 1 rows
  CHECK(compressed.joints[1].rows() == 4);  // three columns and tau's
  // The residual's squares, joint by joint, for any beta; and those of tau.
  Eigen::MatrixXd W(2 * 1300, 6), Y(2, 6);
  VectorXd tau(2 * 1300);
  for (int s = 0; s < 1300; ++s) {
    planar_2r_regressor(log.q.row(s).transpose(), log.qd.row(s).transpose(), log.qdd.row(s).transpose(), Y);
    W.middleRows(2 * s, 2) = Y;
    tau.segment(2 * s, 2) = log.tau.row(s).transpose();
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd beta = VectorXd::NullaryExpr(6, [&] { return normal(rng); });
    const VectorXd r = W * beta - tau;
    VectorXd direct = VectorXd::Zero(2);
    for (int s = 0; s < 1300; ++s) direct += r.segment(2 * s, 2).cwiseAbs2();
    CHECK((compressed.joint_squares(beta) - direct).cwiseAbs().maxCoeff() < 1e-10 * direct.maxCoeff());
  }
  VectorXd tau_squares = VectorXd::Zero(2);
  for (int s = 0; s < 1300; ++s) tau_squares += log.tau.row(s).transpose().cwiseAbs2();
  CHECK((compressed.tau_squares() - tau_squares).cwiseAbs().maxCoeff() < 1e-10 * tau_squares.maxCoeff());
  // A part of the log: samples [1000, 1300).
  const identify::CompressedLog tail = identify::compress(log, planar_2r_regressor, 6, 1000, 300);
  CHECK(tail.samples == 300);
  VectorXd tail_squares = VectorXd::Zero(2);
  for (int s = 1000; s < 1300; ++s) tail_squares += log.tau.row(s).transpose().cwiseAbs2();
  CHECK((tail.tau_squares() - tail_squares).cwiseAbs().maxCoeff() < 1e-10 * tail_squares.maxCoeff());
}

namespace {

/// Ordinary least squares: identify --weights none.
identify::FitOptions unweighted() {
  identify::FitOptions options;
  options.weighted = false;
  return options;
}

}  // namespace

TEST_CASE("identify --weights none: with Gaussian noise, the fitted model predicts torques on fresh states better than the noise level") {
  const double sigma = 0.05;  // N m
  const VectorXd beta = true_beta();
  const std::vector<State> states = random_states(2000, 11);
  const identify::IdentifyResult result = fit(log_text(states, beta, sigma), unweighted());
  CHECK(result.joint_sigma.size() == 0);  // ordinary least squares

  // Fresh states: the prediction's error against the true torques is well under the noise.
  double sum = 0;
  const std::vector<State> fresh = random_states(500, 99);
  for (const State& s : fresh) sum += (torque(s, result.value) - torque(s, beta)).squaredNorm();
  const double prediction_rms = std::sqrt(sum / (2.0 * static_cast<double>(fresh.size())));
  CAPTURE(prediction_rms);
  CHECK(prediction_rms < sigma / 5);
  // The residual is the noise: its RMS per joint near sigma.
  for (int i = 0; i < 2; ++i) CHECK(std::abs(result.residual_rms(i) - sigma) < 0.1 * sigma);
  // The standard errors are the covariance sigma^2 (W^T W)^-1 of the normal equations (computed
  // here independently, to check the QR's permutation), and the estimates within 5 of them.
  Eigen::MatrixXd W(2 * static_cast<Eigen::Index>(states.size()), 6), Y(2, 6);
  for (std::size_t k = 0; k < states.size(); ++k) {
    planar_2r_regressor(states[k].q, states[k].qd, states[k].qdd, Y);
    W.middleRows(2 * static_cast<Eigen::Index>(k), 2) = Y;
  }
  const Eigen::MatrixXd info_inverse = (W.transpose() * W).inverse();
  const double sigma_hat = std::sqrt((result.residual_rms.squaredNorm() * static_cast<double>(states.size())) /
                                     static_cast<double>(W.rows() - 6));
  for (Eigen::Index k = 0; k < 6; ++k) {
    CAPTURE(k);
    CHECK(result.std_error(k) == doctest::Approx(sigma_hat * std::sqrt(info_inverse(k, k))).epsilon(1e-6));
    CHECK(std::abs(result.value(k) - beta(k)) < 5 * result.std_error(k));
  }
}

TEST_CASE("identify: weighted least squares finds each joint's noise, and its standard errors are the weighted fit's covariance") {
  // Joint 2 ten times noisier than joint 1: the first, ordinary fit's residuals give each joint's
  // sigma, and the weighted fit counts joint 2's rows a hundredth as much.
  const VectorXd beta = true_beta();
  const std::vector<State> states = random_states(3000, 13);
  const double sigma[2] = {0.01, 0.1};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1);
  std::ostringstream csv;
  csv.precision(17);
  csv << "q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n";
  for (const State& s : states) {
    const VectorXd tau = torque(s, beta);
    csv << s.q(0) << "," << s.q(1) << "," << s.qd(0) << "," << s.qd(1) << "," << s.qdd(0) << "," << s.qdd(1) << ","
        << tau(0) + sigma[0] * noise(rng) << "," << tau(1) + sigma[1] * noise(rng) << "\n";
  }
  const identify::IdentifyResult weighted = fit(csv.str()), ordinary = fit(csv.str(), unweighted());
  REQUIRE(weighted.joint_sigma.size() == 2);
  for (int i = 0; i < 2; ++i) CHECK(weighted.joint_sigma(i) == doctest::Approx(sigma[i]).epsilon(0.05));
  CHECK(contains(identify::identify_text(weighted, {"joint1", "joint2"}), "weighted least squares, each joint's rows by 1/sigma"));
  // The standard errors: sigma_w^2 ((D W)^T (D W))^-1, D = diag(1/sigma_j), computed here apart.
  Eigen::MatrixXd W(2 * static_cast<Eigen::Index>(states.size()), 6), Y(2, 6);
  VectorXd tau(W.rows());
  const VectorXd parsed_tau = identify::parse_log(csv.str(), "log.csv", columns).tau.reshaped<Eigen::RowMajor>();
  for (std::size_t k = 0; k < states.size(); ++k) {
    planar_2r_regressor(states[k].q, states[k].qd, states[k].qdd, Y);
    for (int i = 0; i < 2; ++i) Y.row(i) /= weighted.joint_sigma(i);
    W.middleRows(2 * static_cast<Eigen::Index>(k), 2) = Y;
    for (int i = 0; i < 2; ++i) tau(2 * static_cast<Eigen::Index>(k) + i) = parsed_tau(2 * static_cast<Eigen::Index>(k) + i) / weighted.joint_sigma(i);
  }
  const VectorXd solution = W.colPivHouseholderQr().solve(tau);
  const double sigma_w = std::sqrt((W * solution - tau).squaredNorm() / static_cast<double>(W.rows() - 6));
  CHECK(sigma_w == doctest::Approx(1).epsilon(0.05));  // the weights are the noise's
  const Eigen::MatrixXd info_inverse = (W.transpose() * W).inverse();
  for (Eigen::Index k = 0; k < 6; ++k) {
    CAPTURE(k);
    CHECK(weighted.value(k) == doctest::Approx(solution(k)).epsilon(1e-9));
    CHECK(weighted.std_error(k) == doctest::Approx(sigma_w * std::sqrt(info_inverse(k, k))).epsilon(1e-6));
    CHECK(std::abs(weighted.value(k) - beta(k)) < 5 * weighted.std_error(k));
  }
  // Weighting pays: the estimates are nearer the truth than the ordinary fit's, in the metric of
  // the weighted fit's covariance (the ordinary fit lets joint 2's noise into every parameter).
  const VectorXd e_w = weighted.value - beta, e_o = ordinary.value - beta;
  CHECK(e_w.dot(W.transpose() * W * e_w) < e_o.dot(W.transpose() * W * e_o));
  // An exact fit is not weighted (every residual at round-off).
  CHECK(fit(log_text(states, beta)).joint_sigma.size() == 0);
}

TEST_CASE("identify: a log that hardly moves gives the condition number warning; one that does not move, an error naming the unexcited") {
  const VectorXd beta = true_beta();
  // Small motions about one pose: every column excited, but barely.
  std::vector<State> states;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.01 * k, e = 0.05;
    State s{VectorXd(2), VectorXd(2), VectorXd(2)};
    s.q << 0.3 + e * std::sin(t), -0.7 + e * std::cos(2 * t);
    s.qd << e * std::cos(t), -2 * e * std::sin(2 * t);
    s.qdd << -e * std::sin(t), -4 * e * std::cos(2 * t);
    states.push_back(s);
  }
  const identify::IdentifyResult result = fit(log_text(states, beta));
  CAPTURE(result.condition_number);
  CHECK(result.condition_number > identify::condition_warning_threshold);
  REQUIRE(result.warnings.size() == 1);
  CHECK(contains(result.warnings[0], "log.csv: the trajectory does not excite the robot enough: condition number "));
  CHECK(contains(result.warnings[0], "eomgen excite writes a better one"));

  // Standing still: the inertial columns are zero, the gravity columns two by two proportional.
  for (State& s : states) {
    s.q << 0.3, -0.7;
    s.qd.setZero();
    s.qdd.setZero();
  }
  const std::string message = description_error([&] { fit(log_text(states, beta)); });
  CHECK(contains(message, "log.csv: the log does not determine the base parameters "));
  CHECK(contains(message, "link1.IzzR"));
  CHECK(contains(message, "link2.Izz,"));
  CHECK(contains(message, "(rank 2 of 6, condition number "));
  CHECK(contains(message, "eomgen excite writes a trajectory that excites every one"));
  CHECK(!contains(message, "nan"));
}

TEST_CASE("identify: a fit that degenerates (its numbers past double precision) is refused, never a NaN or an infinity") {
  const std::string csv = log_text(random_states(100, 4), true_beta());
  const identify::Log log = identify::parse_log(csv, "log.csv", columns);
  // A regressor whose entries are finite but whose columns' squares overflow (|Y| 1e160).
  const identify::BaseRegressorFunction huge = [](const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, Eigen::MatrixXd& Y) {
    planar_2r_regressor(q, qd, qdd, Y);
    Y *= 1e160;
  };
  const std::string message = description_error([&] { identify::identify(log, huge, names, expressions); });
  CAPTURE(message);
  CHECK(message.rfind("log.csv: the fit degenerates: ", 0) == 0);
  CHECK(contains(message, " is not finite (the log's torques and states are too large or too far apart in scale for double "
                          "precision); no estimate is given"));
  // Torques at the log's bound, on a regressor of ordinary size: a fit, every number finite.
  std::vector<State> states = random_states(100, 4);
  std::ostringstream text;
  text.precision(17);
  text << "q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n";
  for (const State& s : states) {
    const VectorXd tau = torque(s, true_beta()) * (identify::max_log_magnitude / 100);
    text << s.q(0) << "," << s.q(1) << "," << s.qd(0) << "," << s.qd(1) << "," << s.qdd(0) << "," << s.qdd(1) << ","
         << std::clamp(tau(0), -identify::max_log_magnitude, identify::max_log_magnitude) << ","
         << std::clamp(tau(1), -identify::max_log_magnitude, identify::max_log_magnitude) << "\n";
  }
  const identify::IdentifyResult result = fit(text.str());
  CHECK(result.value.allFinite());
  CHECK(result.std_error.allFinite());
  CHECK(result.residual_rms.allFinite());
  CHECK(std::isfinite(result.condition_number));
  CHECK(!contains(identify::identify_text(result, {"joint1", "joint2"}), "nan"));
  CHECK(!contains(identify::identify_text(result, {"joint1", "joint2"}), "inf"));
}

TEST_CASE("identify: the log's columns by joint name, in any order, with spaces, CRLF, a byte order mark and no final newline") {
  const VectorXd beta = true_beta();
  const std::vector<State> states = random_states(20, 5);
  std::string text = "\xEF\xBB\xBF" "tau_joint2 , qdd2,qd_joint1, q_joint1,note, q2,qd2 ,qdd_joint1,tau1,t\r\n";
  for (std::size_t k = 0; k < states.size(); ++k) {
    const State& s = states[k];
    const VectorXd tau = torque(s, beta);
    std::ostringstream row;
    row.precision(17);
    row << tau(1) << " , " << s.qdd(1) << "," << s.qd(0) << ",  " << s.q(0) << ",text here," << s.q(1) << "," << s.qd(1)
        << " ," << s.qdd(0) << ",+" << tau(0) << "," << k;
    text += row.str() + (k + 1 < states.size() ? "\r\n" : "");
    if (k == 3) text += "\r\n  \r\n";  // blank lines are skipped
  }
  const identify::Log log = identify::parse_log(text, "log.csv", columns);
  REQUIRE(log.samples() == 20);
  CHECK(log.lines[4] == 8);  // after the header, four rows and two blank lines
  CHECK(log.q(2, 0) == states[2].q(0));
  CHECK(log.tau(19, 0) == torque(states[19], beta)(0));
  CHECK((identify::identify(log, planar_2r_regressor, names, expressions).value - beta).cwiseAbs().maxCoeff() < 1e-8);
}

namespace {

struct BadLog {
  const char* what;
  std::string csv;
  const char* message;  // the whole message
};

}  // namespace

TEST_CASE("identify: every bad log is one line at its place in the file, with what was expected and what was found") {
  const std::string header = "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n";
  const std::string row = "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8\n";
  const std::vector<BadLog> cases = {
      {"empty file", "", "log.csv:1:1: expected a header row (q1, ..., qd1, ..., qdd1, ..., tau1, ...), found an empty file"},
      {"only blank lines", "\n  \r\n", "log.csv:1:1: expected a header row (q1, ..., qd1, ..., qdd1, ..., tau1, ...), found an empty file"},
      {"missing columns", "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1\n0,1,2,3,4,5,6,7\n",
       "log.csv:1:1: header: expected the columns tau2 (or tau_joint2), found none of that name"},
      {"two missing columns", "q1,q2,qd2,qdd1,qdd2,tau1\n",
       "log.csv:1:1: header: expected the columns qd1 (or qd_joint1), tau2 (or tau_joint2), found none of that name"},
      {"duplicate column", "t,q1,q2,q1,qd1,qd2,qdd1,qdd2,tau1,tau2\n",
       "log.csv:1:9: q1: expected each column once, found it again (first at column 3)"},
      {"duplicate ignored column", "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2, t\n",
       "log.csv:1:38: t: expected each column once, found it again (first at column 1)"},
      {"an entry by index and by name", "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2,q_joint1\n",
       "log.csv:1:37: q_joint1: expected each entry once, found it again (as q1 at column 3)"},
      {"empty column name", "t,q1,q2,,qd1,qd2,qdd1,qdd2,tau1,tau2\n",
       "log.csv:1:9: header: expected a column name, found an empty cell"},
      {"no samples", header, "log.csv:2:1: expected samples after the header, found none"},
      {"a non-number", header + row + "0.01,0.1,0.2,abc,0.4,0.5,0.6,0.7,0.8\n",
       "log.csv:3:14: qd1: expected a number, found 'abc'"},
      {"a number with trailing text", header + "0,0.1,0.2,0.3,0.4,0.5kg,0.6,0.7,0.8\n",
       "log.csv:2:19: qdd1: expected a number, found '0.5kg'"},
      {"an empty cell", header + "0,0.1,0.2,0.3,0.4,0.5,,0.7,0.8\n", "log.csv:2:23: qdd2: expected a number, found an empty cell"},
      {"a blank cell", header + "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,  \n", "log.csv:2:31: tau2: expected a number, found an empty cell"},
      {"NaN", header + "0,nan,0.2,0.3,0.4,0.5,0.6,0.7,0.8\n", "log.csv:2:3: q1: expected a finite number, found 'nan'"},
      {"infinity", header + row + row + "0,0.1,0.2,0.3,0.4,0.5,0.6,-inf,0.8\n",
       "log.csv:4:27: tau1: expected a finite number, found '-inf'"},
      {"overflow", header + "0,0.1,1e999,0.3,0.4,0.5,0.6,0.7,0.8\n",
       "log.csv:2:7: q2: expected a finite number, found '1e999' (beyond the range of a double)"},
      {"a short row", header + row + "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7\r\n",
       "log.csv:3:30: expected 9 cells as in the header, found 8"},
      {"a long row", header + "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9\n",
       "log.csv:2:35: expected 9 cells as in the header, found 10"},
  };
  for (const BadLog& c : cases) {
    CAPTURE(std::string(c.what));
    CHECK(description_error([&] { identify::parse_log(c.csv, "log.csv", columns); }) == c.message);
  }
  // Finite but beyond the bound the fit's products need (1e308 squared is infinite), the place of
  // the number; at the bound, a number.
  CHECK(description_error([&] { identify::parse_log(header + row + "0,0.1,0.2,0.3,0.4,0.5,0.6,1e308,0.8\n", "log.csv", columns); }) ==
        "log.csv:3:27: tau1: expected a magnitude of at most 1e+30 (the fit's products would overflow), found '1e308'");
  CHECK(description_error([&] { identify::parse_log(header + "0,-1.0000001e30,0.2,0.3,0.4,0.5,0.6,0.7,0.8\n", "log.csv", columns); }) ==
        "log.csv:2:3: q1: expected a magnitude of at most 1e+30 (the fit's products would overflow), found '-1.0000001e30'");
  const identify::Log at_bound =
      identify::parse_log(header + "0,0.1,0.2,1e30,0.4,0.5,0.6,-1e30,0.8\n", "log.csv", columns);
  CHECK(at_bound.qd(0, 0) == identify::max_log_magnitude);
  CHECK(at_bound.tau(0, 0) == -identify::max_log_magnitude);
  // Underflow is a number (zero or subnormal), not an error.
  CHECK(identify::parse_log(header + "0,1e-400,0.2,0.3,0.4,0.5,0.6,0.7,0.8\n", "log.csv", columns).q(0, 0) == doctest::Approx(0).epsilon(1e-12));
  // Fewer samples than base parameters: at the end of the file.
  CHECK(description_error([&] { fit(header + row + row + row); }) ==
        "log.csv:5:1: expected at least 6 samples to fit 6 base parameters, found 3");
  // A file that cannot be read.
  CHECK_THROWS_AS(identify::read_log("/nonexistent/log.csv", columns), IoError);
}

TEST_CASE("identify: the JSON reads back through jq, names and expressions escaped; the text is a table") {
  REQUIRE(eomgen::testing::run("command -v jq > /dev/null 2>&1") == 0);
  identify::IdentifyResult result = fit(log_text(random_states(100, 2), true_beta(), 0.01));
  result.expressions[1] = "a \"quoted\" \\ back\tslash";
  const std::string json = identify::identify_json(result);
  const eomgen::testing::Scratch scratch;
  const std::string path = scratch.write("fit.json", json);
  const auto jq = [&](const std::string& filter) {
    return eomgen::testing::run("jq -e '" + filter + "' '" + path + "' > /dev/null") == 0;
  };
  CHECK(jq(".base_parameters | length == 6"));
  CHECK(jq(".base_parameters[0] | keys == [\"expression\", \"name\", \"std_error\", \"value\"]"));
  CHECK(jq(".base_parameters[0].name == \"link1.IzzR\""));
  CHECK(jq(".base_parameters[1].expression == \"a \\\"quoted\\\" \\\\ back\\tslash\""));
  CHECK(jq(".base_parameters | map(.value | type == \"number\") | all"));
  CHECK(jq(".residual_rms | length == 2"));
  CHECK(jq(".condition_number > 1"));
  CHECK(jq("keys == [\"base_parameters\", \"condition_number\", \"joint_sigma\", \"residual_rms\"]"));
  // The values in the JSON are the estimates, to the last digit.
  const std::string value_path = scratch.write("value.txt", "");
  REQUIRE(eomgen::testing::run("jq -j '.base_parameters[2].value' '" + path + "' > '" + value_path + "'") == 0);
  CHECK(std::stod(eomgen::testing::read_text(value_path)) == result.value(2));

  const std::string text = identify::identify_text(result, {"joint1", "joint2"});
  CHECK(contains(text, "6 base parameters from 100 samples\n"));
  CHECK(contains(text, "base parameter  expression"));
  CHECK(contains(text, "rel. std error\n"));
  CHECK(contains(text, "link1.mcxR      mc_x1 + L1*m2"));
  CHECK(contains(text, "\nresidual RMS: joint1 "));
  CHECK(contains(text, ", joint2 "));
  CHECK(contains(text, "\ncondition number: "));
}

namespace {

/// A 2R with boxes for links (inertias with room for estimates), friction on joint 2.
const char* const boxes_2r = R"(name: boxes_2r
parameters:
  m1: {value: 2.0}
kinematics: frames
gravity: [0, -9.81, 0]
joints:
  - name: shoulder
    type: revolute
    origin: {xyz: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: upper, mass: m1, com: [0.5, 0, 0], inertia: {box: {size: [1, 0.1, 0.1]}}}
  - name: elbow
    type: revolute
    origin: {xyz: [1, 0, 0]}
    axis: [0, 0, 1]
    friction: {viscous: 0.1}
    link: {name: fore, mass: 1.5, com: [0.4, 0.02, 0], inertia: {ixx: 0.03, iyy: 0.09, izz: 0.1}}
)";

/// The standard parameters of boxes_2r as the regressor lists them (and elbow's viscous).
std::vector<symbolic::StandardParameter> boxes_2r_parameters() {
  using Kind = symbolic::StandardParameter::Kind;
  const char* suffix[10] = {"m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"};
  std::vector<symbolic::StandardParameter> out;
  for (int body = 0; body < 2; ++body)
    for (int k = 0; k < 10; ++k) {
      symbolic::StandardParameter p;
      p.kind = static_cast<Kind>(k);
      p.body = body;
      p.name = std::string(body == 0 ? "upper." : "fore.") + suffix[k];
      out.push_back(p);
    }
  symbolic::StandardParameter viscous;
  viscous.kind = Kind::viscous;
  viscous.body = 1;
  viscous.name = "elbow.viscous";
  out.push_back(viscous);
  return out;
}

}  // namespace

TEST_CASE("identify: standard parameters and bodies convert both ways") {
  const model::Model model = description::parse_yaml(boxes_2r, "boxes_2r.yaml");
  const GiNaC::exmap values = model.defaults();
  for (const model::Joint& joint : model.joints) {
    const Eigen::Matrix<double, 10, 1> pi = identify::standard_parameters(joint.link, values);
    CHECK((identify::standard_parameters(identify::body_of(pi), values) - pi).norm() < 1e-14);
  }
  // The upper link: a 2 kg box 1 x 0.1 x 0.1 centred at x = 0.5; I_zz about the joint = m (1 + 0.01) / 12 + m 0.25.
  const Eigen::Matrix<double, 10, 1> pi = identify::standard_parameters(model.joints[0].link, values);
  CHECK(pi(0) == doctest::Approx(2).epsilon(1e-12));
  CHECK(pi(1) == doctest::Approx(1).epsilon(1e-12));
  CHECK(pi(9) == doctest::Approx(2 * 1.01 / 12 + 0.5).epsilon(1e-12));
  CHECK(pi(4) == doctest::Approx(2 * 0.02 / 12).epsilon(1e-12));
}

TEST_CASE("identify: single_standard_parameters finds the base parameters that are one standard parameter alone") {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(4, 5);
  K(0, 2) = 1;             // beta_0 = pi_2
  K(1, 0) = 1;             // beta_1 = pi_0 + 0.5 pi_4
  K(1, 4) = 0.5;
  K(2, 3) = 2;             // beta_2 = 2 pi_3: not pi_3 alone with coefficient 1
  K(3, 1) = 1 + 1e-15;     // rounding of an exact 1
  CHECK(identify::single_standard_parameters(K) == std::vector<int>{2, -1, -1, 1});
}

TEST_CASE("identify: -o's description holds the estimates of the standard parameters a base parameter is alone, the rest as described") {
  const model::Model described = description::parse_yaml(boxes_2r, "boxes_2r.yaml");
  const GiNaC::exmap values = described.defaults();
  const std::vector<symbolic::StandardParameter> standard = boxes_2r_parameters();
  const Eigen::Matrix<double, 10, 1> pi_upper = identify::standard_parameters(described.joints[0].link, values);
  const Eigen::Matrix<double, 10, 1> pi_fore = identify::standard_parameters(described.joints[1].link, values);
  // beta as the planar 2R's, plus elbow.viscous alone: fore.Izz (19), fore.mcy (12), upper.mcy (2)
  // and elbow.viscous (20) are determined; the others are combinations.
  const std::vector<int> single = {-1, 19, -1, 12, -1, 2, 20};
  VectorXd beta(7);
  beta << 3.1, pi_fore(9) * 1.05, 0.6, 0.04, 2.0, -0.01, 0.25;

  model::Model model = described;
  const identify::AppliedParameters applied = identify::apply_identified(model, standard, single, beta);
  CHECK_MESSAGE(applied.warnings.empty(), (applied.warnings.empty() ? "" : applied.warnings[0]));
  CHECK(applied.determined == std::vector<eomgen::model::Text>{"upper.mcy", "fore.mcy", "fore.Izz", "elbow.viscous"});
  CHECK(applied.undetermined.size() == 17);
  CHECK(applied.undetermined.front() == "upper.m");

  // Written and read back: the estimates where determined, the description's standard parameters elsewhere.
  const model::Model back = description::parse_yaml(emit::write_yaml(model), "identified.yaml");
  Eigen::Matrix<double, 10, 1> expected_upper = pi_upper, expected_fore = pi_fore;
  expected_upper(2) = -0.01;
  expected_fore(2) = 0.04;
  expected_fore(9) = beta(1);
  CHECK((identify::standard_parameters(back.joints[0].link, back.defaults()) - expected_upper).norm() < 1e-12);
  CHECK((identify::standard_parameters(back.joints[1].link, back.defaults()) - expected_fore).norm() < 1e-12);
  CHECK(model::evaluate(back.joints[1].viscous, {}) == 0.25);
  // What did not change keeps its expression: upper's mass is still the parameter m1.
  CHECK(GiNaC::is_a<GiNaC::symbol>(model.joints[0].link.mass));
  CHECK(model.joints[0].link.com(0, 0) == described.joints[0].link.com(0, 0));

  // An estimate that would make a body unphysical leaves it as described, with a warning.
  model::Model unphysical = described;
  VectorXd bad = beta;
  bad(1) = -1;  // fore's I_zz about the joint below m c^2
  bad(6) = -0.5;
  const identify::AppliedParameters refused = identify::apply_identified(unphysical, standard, single, bad);
  REQUIRE(refused.warnings.size() == 2);
  CHECK(contains(refused.warnings[0], "fore: kept as described: with the estimates its inertia is not physical"));
  CHECK(refused.warnings[1] == "elbow.viscous: kept as described: the estimate -0.5 is negative");
  CHECK(refused.determined == std::vector<eomgen::model::Text>{"upper.mcy"});
  CHECK((identify::standard_parameters(unphysical.joints[1].link, values) - pi_fore).norm() == 0);
}

TEST_CASE("identify --physical: pseudo-inertias, both ways, and the consistent set") {
  const model::Model model = description::parse_yaml(boxes_2r, "boxes_2r.yaml");
  for (const model::Joint& joint : model.joints) {
    const identify::StandardVector pi = identify::standard_parameters(joint.link, model.defaults());
    CHECK((identify::standard_of_pseudo_inertia(identify::pseudo_inertia(pi)) - pi).norm() < 1e-15);
    CHECK(identify::physically_consistent(pi));
    CHECK((identify::nearest_consistent(pi) - pi).norm() < 1e-14);
    identify::StandardVector negative_mass = pi;
    negative_mass(0) = -pi(0);
    CHECK(!identify::physically_consistent(negative_mass));
    identify::StandardVector against_triangle = pi;
    against_triangle(9) += 1;  // I_zz above I_xx + I_yy
    CHECK(!identify::physically_consistent(against_triangle));
    CHECK(identify::physically_consistent(identify::nearest_consistent(against_triangle)));
  }
  // J's definition: for a point mass m at p, J = m [p; 1] [p; 1]^T.
  identify::StandardVector point;
  point << 2, 2, 0, 0, 0, 0, 2, 0, 0, 2;  // 2 kg at (1, 0, 0)
  Eigen::Vector4d p(1, 0, 0, 1);
  CHECK((identify::pseudo_inertia(point) - 2 * p * p.transpose()).norm() < 1e-15);
  CHECK(identify::physically_consistent(point));
  // Consistency is the triangle inequality of the inertia about the centre of mass (and m > 0).
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    identify::StandardVector pi;
    for (int i = 0; i < 10; ++i) pi(i) = u(rng);
    pi(0) = 1 + 0.5 * u(rng);
    pi(4) += 1;
    pi(6) += 1;
    pi(9) += 1;
    const description::InertiaCheck check = description::check_inertia(model::evaluate_mat3(identify::body_of(pi).inertia, {}));
    CHECK(identify::physically_consistent(pi) == (check.verdict == description::InertiaCheck::Verdict::physical));
  }
}

namespace {

/// K of the planar 2R's base parameters over boxes_2r's standard parameters (upper 0..9, fore
/// 10..19, elbow.viscous 20), L1 = 1.
Eigen::MatrixXd planar_2r_K() {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 21);
  K(0, 9) = 1;  // I_zz1 + L1^2 m2
  K(0, 10) = L1 * L1;
  K(1, 19) = 1;  // I_zz2
  K(2, 11) = 1;  // mc_x2
  K(3, 12) = 1;  // mc_y2
  K(4, 1) = 1;   // mc_x1 + L1 m2
  K(4, 10) = L1;
  K(5, 2) = 1;   // mc_y1
  return K;
}

}  // namespace

TEST_CASE("identify --physical: a consistent fit; where the unconstrained one is not physical, the nearest that is") {
  const model::Model model = description::parse_yaml(boxes_2r, "boxes_2r.yaml");
  const std::vector<symbolic::StandardParameter> standard = boxes_2r_parameters();
  const identify::PhysicalConstraint constraint{planar_2r_K(), standard, identify::standard_parameter_values(model, standard)};
  CHECK(constraint.prior(0) == doctest::Approx(2).epsilon(1e-12));     // upper's mass, m1 = 2
  CHECK(constraint.prior(20) == doctest::Approx(0.1).epsilon(1e-12));  // elbow's viscous friction
  const auto consistent = [&](const VectorXd& pi) {
    return identify::physically_consistent(pi.segment<10>(0)) && identify::physically_consistent(pi.segment<10>(10));
  };

  // Data of a physical robot: the description with its second link 20% denser, and 0.01 more I_zz.
  VectorXd pi_true = constraint.prior;
  pi_true.segment<10>(10) *= 1.2;
  pi_true(19) += 0.01;
  REQUIRE(consistent(pi_true));
  const VectorXd beta_true = planar_2r_K() * pi_true;
  const std::string csv = log_text(random_states(300, 21), beta_true, 0.01);
  const identify::Log log = identify::parse_log(csv, "log.csv", columns);
  const identify::IdentifyResult free_fit = identify::identify(log, planar_2r_regressor, names, expressions);
  const identify::IdentifyResult fit = identify::identify(log, planar_2r_regressor, names, expressions, &constraint);
  REQUIRE(fit.standard_value.size() == 21);
  CHECK(consistent(fit.standard_value));
  CHECK((fit.value - planar_2r_K() * fit.standard_value).norm() < 1e-12);
  // The constraint is inactive: the same fit as without it, up to the prior's small pull.
  CHECK((fit.value - free_fit.value).cwiseAbs().maxCoeff() < 1e-4);
  CHECK((fit.residual_rms - free_fit.residual_rms).cwiseAbs().maxCoeff() < 1e-6);
  // Its standard errors, linearized: with the constraint inactive, the free fit's.
  REQUIRE(fit.std_error.allFinite());
  CHECK((fit.std_error - free_fit.std_error).cwiseQuotient(free_fit.std_error).cwiseAbs().maxCoeff() < 1e-3);
  CHECK(!contains(identify::identify_json(fit), "\"std_error\": null"));

  // Data whose best base parameters no robot has: I_zz2 < 0 about the elbow.
  VectorXd beta_bad = beta_true;
  beta_bad(1) = -0.05;
  const identify::Log bad_log = identify::parse_log(log_text(random_states(300, 22), beta_bad), "log.csv", columns);
  const identify::IdentifyResult free_bad = identify::identify(bad_log, planar_2r_regressor, names, expressions);
  CHECK(free_bad.value(1) == doctest::Approx(-0.05).epsilon(1e-12));
  const identify::IdentifyResult physical_bad = identify::identify(bad_log, planar_2r_regressor, names, expressions, &constraint);
  CHECK(consistent(physical_bad.standard_value));
  CHECK(physical_bad.value(1) > 0);
  CHECK(physical_bad.residual_rms.norm() > free_bad.residual_rms.norm());
  // It explains the log better than the robot that made beta_true, and than every consistent
  // robot near it: a minimum over the consistent set.
  const std::vector<State> bad_states = random_states(300, 22);
  const auto data_cost = [&](const VectorXd& pi) {
    double sum = 0;
    for (const State& state : bad_states) sum += (torque(state, planar_2r_K() * pi) - torque(state, beta_bad)).squaredNorm();
    return sum;
  };
  const double best = data_cost(physical_bad.standard_value);
  CHECK(best < data_cost(pi_true));
  std::mt19937 rng(8);
  std::normal_distribution<double> step(0, 1e-3);
  for (int k = 0; k < 200; ++k) {
    VectorXd pi = physical_bad.standard_value;
    for (int i = 0; i < 20; ++i) pi(i) += step(rng);
    for (int b = 0; b < 2; ++b) pi.segment<10>(10 * b) = identify::nearest_consistent(pi.segment<10>(10 * b));
    CHECK(data_cost(pi) >= best * (1 - 1e-9));
  }
}

namespace {

/// The ranges of the excitation tests: joint 1 within [-1, 2] rad and 1.5 rad/s, joint 2 within
/// +-0.5 rad.
std::vector<identify::JointRange> test_ranges() {
  return {{-1, 2, 1.5, std::nullopt, true}, {-0.5, 0.5, std::nullopt, std::nullopt, true}};
}

identify::ExciteOptions quick_options() {
  identify::ExciteOptions options;
  options.evaluations = 600;
  options.restarts = 2;
  options.optimization_samples = 100;
  return options;
}

}  // namespace

TEST_CASE("excite: the optimized trajectory has a lower condition number than the first random one, within the limits") {
  const identify::ExciteResult result = identify::excite(test_ranges(), planar_2r_regressor, 6, quick_options());
  CAPTURE(result.initial_condition_number);
  CAPTURE(result.condition_number);
  CHECK(result.condition_number < result.initial_condition_number);
  CHECK(result.condition_number < 100);
  CHECK(result.evaluations <= 600 + 2 * 20);
  REQUIRE(result.q.rows() == 1001);  // 10 s at 100 Hz, both ends
  CHECK(result.t(999) == doctest::Approx(9.99).epsilon(1e-12));
  CHECK(result.t(1000) == 10);
  const std::vector<identify::JointRange> ranges = test_ranges();
  for (Eigen::Index i = 0; i < 2; ++i) {
    CAPTURE(i);
    CHECK(result.q.col(i).minCoeff() >= ranges[static_cast<std::size_t>(i)].lower);
    CHECK(result.q.col(i).maxCoeff() <= ranges[static_cast<std::size_t>(i)].upper);
    // The joints move over a good part of their range (the limits scale, not the optimizer's whim).
    CHECK(result.q.col(i).maxCoeff() - result.q.col(i).minCoeff() > 0.2 * (ranges[static_cast<std::size_t>(i)].upper -
                                                                           ranges[static_cast<std::size_t>(i)].lower));
  }
  CHECK(result.qd.col(0).cwiseAbs().maxCoeff() <= 1.5);

  // qd and qdd are q's derivatives (central differences), and the trajectory is periodic.
  const identify::FourierTrajectory& traj = result.trajectory;
  VectorXd q0, qd0, qdd0, qa, qda, qdda, qb, qdb, qddb;
  const double h = 1e-5;
  for (const double t : {0.0, 1.234, 7.5}) {
    traj.evaluate(t, q0, qd0, qdd0);
    traj.evaluate(t + h, qa, qda, qdda);
    traj.evaluate(t - h, qb, qdb, qddb);
    CHECK(((qa - qb) / (2 * h) - qd0).norm() < 1e-7);
    CHECK(((qda - qdb) / (2 * h) - qdd0).norm() < 1e-7);
    traj.evaluate(t + traj.period, qa, qda, qdda);
    CHECK((qa - q0).norm() < 1e-12);
  }

  // The same seed gives the same trajectory, another seed another one.
  const std::string csv = identify::excite_csv(result);
  CHECK(identify::excite_csv(identify::excite(test_ranges(), planar_2r_regressor, 6, quick_options())) == csv);
  identify::ExciteOptions other = quick_options();
  other.seed = 2;
  CHECK(identify::excite_csv(identify::excite(test_ranges(), planar_2r_regressor, 6, other)) != csv);
  CHECK(csv.substr(0, csv.find('\n')) == "t,q1,q2,qd1,qd2,qdd1,qdd2");
  CHECK(contains(csv, "\n0.01,"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1002);

  // Identification on it: well conditioned, beta recovered.
  std::vector<State> states;
  for (Eigen::Index k = 0; k < result.q.rows(); ++k)
    states.push_back({result.q.row(k).transpose(), result.qd.row(k).transpose(), result.qdd.row(k).transpose()});
  const identify::IdentifyResult fitted = fit(log_text(states, true_beta()));
  CHECK(fitted.warnings.empty());
  CHECK(fitted.condition_number == doctest::Approx(result.condition_number).epsilon(1e-6));
  CHECK((fitted.value - true_beta()).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("excite: the options, harmonics and rate, and the ranges of a model's joints") {
  identify::ExciteOptions options = quick_options();
  options.harmonics = 2;
  options.period = 4;
  options.rate = 50;
  const identify::ExciteResult result = identify::excite(test_ranges(), planar_2r_regressor, 6, options);
  CHECK(result.q.rows() == 201);
  CHECK(result.trajectory.a.cols() == 2);
  CHECK(result.trajectory.period == 4);
  CHECK(result.condition_number < result.initial_condition_number);

  options.rate = 0.5;  // two samples of two joints: fewer equations than base parameters
  CHECK_THROWS_WITH_AS(identify::excite(test_ranges(), planar_2r_regressor, 6, options),
                       "--rate: 2 samples of 2 joints give fewer equations than the 6 base parameters", UsageError);
  options.rate = 50;
  options.harmonics = 0;
  CHECK_THROWS_AS(identify::excite(test_ranges(), planar_2r_regressor, 6, options), UsageError);
  options.harmonics = 1;  // at rest at t = 0, one harmonic is all zero
  CHECK_THROWS_WITH_AS(identify::excite(test_ranges(), planar_2r_regressor, 6, options),
                       "--harmonics: expected at least 2 (one harmonic at rest at both ends does not move), found 1", UsageError);

  // planar_2r has no limits: +-pi about 0. A joint with limits keeps them.
  const std::vector<identify::JointRange> ranges = identify::joint_ranges(eomgen::testing::load_robot("planar_2r"));
  REQUIRE(ranges.size() == 2);
  CHECK(ranges[0].lower == doctest::Approx(-M_PI).epsilon(1e-12));
  CHECK(ranges[0].upper == doctest::Approx(M_PI).epsilon(1e-12));
  CHECK(!ranges[0].velocity);
  const model::Model ur5 = eomgen::testing::load_robot("ur5");
  const std::vector<identify::JointRange> ur5_ranges = identify::joint_ranges(ur5);
  REQUIRE(ur5_ranges.size() == 6);
  REQUIRE(ur5.joints[0].limits.lower);
  CHECK(ur5_ranges[0].lower == doctest::Approx(model::evaluate(*ur5.joints[0].limits.lower, ur5.defaults())).epsilon(1e-12));
}

namespace {

/// A trajectory's extremes per joint on a grid of `points` a period, far finer than its samples
/// or eomgen's own grids.
struct Extremes {
  VectorXd lowest, highest, speed, acceleration;
};

Extremes dense_extremes(const identify::FourierTrajectory& trajectory, int points = 20000) {
  VectorXd q, qd, qdd;
  trajectory.evaluate(0, q, qd, qdd);
  Extremes extremes{q, q, qd.cwiseAbs(), qdd.cwiseAbs()};
  for (int k = 1; k < points; ++k) {
    trajectory.evaluate(trajectory.period * k / points, q, qd, qdd);
    extremes.lowest = extremes.lowest.cwiseMin(q);
    extremes.highest = extremes.highest.cwiseMax(q);
    extremes.speed = extremes.speed.cwiseMax(qd.cwiseAbs());
    extremes.acceleration = extremes.acceleration.cwiseMax(qdd.cwiseAbs());
  }
  return extremes;
}

/// The words of a line, without the "%" that follows a share.
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string word; in >> word;)
    if (word != "%") out.push_back(word);
  return out;
}

/// The test's ranges with limits of the options: |qd| <= 0.9 on both joints (over joint 1's 1.5
/// of the description), |qdd| <= 2 and 0.6.
std::vector<identify::JointRange> limited_ranges() { return identify::override_limits(test_ranges(), {0.9}, {2, 0.6}); }

}  // namespace

TEST_CASE("excite: the trajectory starts and ends at rest, in the samples and between them") {
  for (const int harmonics : {2, 5, 7}) {
    CAPTURE(harmonics);
    identify::ExciteOptions options = quick_options();
    options.harmonics = harmonics;
    const identify::ExciteResult result = identify::excite(test_ranges(), planar_2r_regressor, 6, options);
    const Eigen::Index last = result.t.size() - 1;
    REQUIRE(result.t(last) == result.trajectory.period);
    CHECK(result.t(0) == 0);
    // The first and the last samples, as written.
    for (const Eigen::Index k : {Eigen::Index{0}, last}) {
      CAPTURE(k);
      CHECK(result.qd.row(k).cwiseAbs().maxCoeff() < 1e-13);
      CHECK(result.qdd.row(k).cwiseAbs().maxCoeff() < 1e-13);
    }
    CHECK((result.q.row(last) - result.q.row(0)).cwiseAbs().maxCoeff() < 1e-12);
    // The series itself: qd(0) = sum_l a_il, qdd(0) = w_f sum_l l b_il; at t = T the same.
    const identify::FourierTrajectory& traj = result.trajectory;
    const VectorXd l = VectorXd::LinSpaced(harmonics, 1, harmonics);
    CHECK(traj.a.rowwise().sum().cwiseAbs().maxCoeff() < 1e-14);
    CHECK((traj.b * l).cwiseAbs().maxCoeff() < 1e-14);
    VectorXd q, qd, qdd;
    for (const double t : {0.0, traj.period, 3 * traj.period}) {
      traj.evaluate(t, q, qd, qdd);
      CHECK(qd.cwiseAbs().maxCoeff() < 1e-13);
      CHECK(qdd.cwiseAbs().maxCoeff() < 1e-13);
    }
    // And it moves in between: every joint over a good part of its range.
    for (Eigen::Index i = 0; i < 2; ++i)
      CHECK(result.q.col(i).maxCoeff() - result.q.col(i).minCoeff() > 0.2 * (test_ranges()[static_cast<std::size_t>(i)].upper -
                                                                             test_ranges()[static_cast<std::size_t>(i)].lower));
    CHECK(result.condition_number < result.initial_condition_number);
  }
}

TEST_CASE("excite: the options' velocity and acceleration limits over the description's; a bad one is a usage error") {
  const std::vector<identify::JointRange> kept = identify::override_limits(test_ranges(), {}, {});
  REQUIRE(kept.size() == 2);
  CHECK(kept[0].velocity == 1.5);
  CHECK(!kept[1].velocity);
  CHECK(!kept[0].acceleration);
  const std::vector<identify::JointRange> ranges = limited_ranges();
  CHECK(ranges[0].velocity == 0.9);  // over the description's 1.5
  CHECK(ranges[1].velocity == 0.9);
  CHECK(ranges[0].acceleration == 2);
  CHECK(ranges[1].acceleration == 0.6);
  CHECK(ranges[0].lower == -1);
  CHECK(ranges[0].upper == 2);

  CHECK_THROWS_WITH_AS(identify::override_limits(test_ranges(), {1, 2, 3}, {}),
                       "--max-velocity: expected one value for every joint or one per joint (2), found 3", UsageError);
  CHECK_THROWS_WITH_AS(identify::override_limits(test_ranges(), {1}, {0}), "--max-acceleration: expected limits greater than 0, found 0",
                       UsageError);
  CHECK_THROWS_WITH_AS(identify::override_limits(test_ranges(), {1, -0.5}, {}),
                       "--max-velocity: expected limits greater than 0, found -0.5", UsageError);
  CHECK_THROWS_AS(identify::override_limits(test_ranges(), {}, {std::nan("")}), UsageError);
  CHECK_THROWS_AS(identify::override_limits(test_ranges(), {}, {HUGE_VAL}), UsageError);
}

TEST_CASE("excite: every position, velocity and acceleration limit holds on a dense grid, and the tightest is nearly reached") {
  const std::vector<identify::JointRange> ranges = limited_ranges();
  const identify::ExciteResult result = identify::excite(ranges, planar_2r_regressor, 6, quick_options());
  const Extremes extremes = dense_extremes(result.trajectory);
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(i);
    const auto j = static_cast<Eigen::Index>(i);
    const identify::JointRange& range = ranges[i];
    CHECK(extremes.lowest(j) >= range.lower);
    CHECK(extremes.highest(j) <= range.upper);
    CHECK(extremes.speed(j) <= *range.velocity);
    CHECK(extremes.acceleration(j) <= *range.acceleration);
    // The samples too (the bounds are the continuous trajectory's).
    CHECK(result.qdd.col(j).cwiseAbs().maxCoeff() <= *range.acceleration);
    // The amplitude is scaled to the tightest limit, not far below it: 99 % of it, less what the
    // bound between grid points adds.
    const double middle = (range.lower + range.upper) / 2;
    const double tightest = std::max({(extremes.highest(j) - middle) / (range.upper - middle),
                                      (middle - extremes.lowest(j)) / (middle - range.lower), extremes.speed(j) / *range.velocity,
                                      extremes.acceleration(j) / *range.acceleration});
    CHECK(tightest > 0.95);
    CHECK(tightest <= 0.99);
  }
  // The acceleration limit of the options is the one that binds joint 2: without it, it goes faster.
  CHECK(extremes.acceleration(1) / 0.6 > 0.95);
  const identify::ExciteResult free = identify::excite(test_ranges(), planar_2r_regressor, 6, quick_options());
  CHECK(dense_extremes(free.trajectory).acceleration(1) > 0.6);
}

TEST_CASE("excite: the limits table says how much of each limit the trajectory uses") {
  std::vector<identify::JointRange> ranges = limited_ranges();
  ranges[1].position_limited = false;  // a joint without position limits: its range is eomgen's own
  ranges[1].velocity.reset();
  const identify::ExciteResult result = identify::excite(ranges, planar_2r_regressor, 6, quick_options());
  const std::string table = identify::limits_table(result.trajectory, ranges, {"\u00e9paule", "elbow"});
  CAPTURE(table);
  std::istringstream in(table);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 3);
  CHECK(lines[0].rfind("joint ", 0) == 0);
  CHECK(contains(lines[0], "|qd| max"));
  // Aligned: names padded, numbers right-aligned, every line as wide (in code points: a name in
  // another script takes a column per letter, not per byte).
  const auto printed_width = [](const std::string& line) {
    return std::count_if(line.begin(), line.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
  };
  CHECK(printed_width(lines[1]) == printed_width(lines[0]));
  CHECK(printed_width(lines[2]) == printed_width(lines[0]));

  const Extremes extremes = dense_extremes(result.trajectory);
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(i);
    const auto j = static_cast<Eigen::Index>(i);
    const identify::JointRange& range = ranges[i];
    const std::vector<std::string> row = words(lines[i + 1]);
    REQUIRE(row.size() == 8);
    CHECK(row[0] == (i == 0 ? "\u00e9paule" : "elbow"));
    // Four significant digits of the extremes; shares to a tenth of a percent.
    CHECK(std::stod(row[1]) == doctest::Approx(extremes.lowest(j)).epsilon(1e-3));
    CHECK(std::stod(row[2]) == doctest::Approx(extremes.highest(j)).epsilon(1e-3));
    CHECK(std::stod(row[4]) == doctest::Approx(extremes.speed(j)).epsilon(1e-3));
    CHECK(std::stod(row[6]) == doctest::Approx(extremes.acceleration(j)).epsilon(1e-3));
    CHECK(std::stod(row[7]) == doctest::Approx(100 * extremes.acceleration(j) / *range.acceleration).epsilon(1e-3));
  }
  const double middle = 0.5;  // of joint 1's [-1, 2]
  const double position = std::max((extremes.highest(0) - middle) / 1.5, (middle - extremes.lowest(0)) / 1.5);
  const std::vector<std::string> first = words(lines[1]), second = words(lines[2]);
  CHECK(std::stod(first[3]) == doctest::Approx(100 * position).epsilon(1e-3));
  CHECK(std::stod(first[5]) == doctest::Approx(100 * extremes.speed(0) / 0.9).epsilon(1e-3));
  CHECK(second[3] == "-");  // no position limit
  CHECK(second[5] == "-");  // no velocity limit
}

#ifdef EOMGEN_CLI
TEST_CASE("identify and excite on the command line: a bad log or option is one line on stderr, exit 2, nothing written") {
  const eomgen::testing::Scratch scratch;
  const std::string robot = std::string(EOMGEN_SOURCE_DIR) + "/robots/planar_2r.yaml";
  const std::string out = (scratch.dir / "out").string(), err = (scratch.dir / "err").string();
  const auto eomgen_cli = [&](const std::string& args) {
    return eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' " + args + " > '" + out + "' 2> '" + err + "'");
  };
  const auto stderr_text = [&] { return eomgen::testing::read_text(err); };
  const std::string written = (scratch.dir / "written").string();

  const std::string bad = scratch.write("bad.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n0,1,2,abc,4,5,6,7,8\n");
  CHECK(eomgen_cli("identify '" + robot + "' '" + bad + "' -o '" + written + "'") == 2);
  CHECK(stderr_text() == bad + ":2:7: qd1: expected a number, found 'abc'\n");
  CHECK(eomgen::testing::read_text(out).empty());
  CHECK(!std::filesystem::exists(written));

  // A torque of 1e308: a number, but one whose square is not; refused at its place, nothing written.
  const std::string huge = scratch.write("huge.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n0,1,2,3,4,5,6,1e308,8\n");
  CHECK(eomgen_cli("identify '" + robot + "' '" + huge + "' -o '" + written + "'") == 2);
  CHECK(stderr_text() == huge + ":2:15: tau1: expected a magnitude of at most 1e+30 (the fit's products would overflow), found '1e308'\n");
  CHECK(eomgen::testing::read_text(out).empty());
  CHECK(!std::filesystem::exists(written));

  CHECK(eomgen_cli("identify '" + robot + "' '" + (scratch.dir / "missing.csv").string() + "'") == 2);
  CHECK(stderr_text() == "eomgen: " + (scratch.dir / "missing.csv").string() + ": cannot read: No such file or directory\n");

  CHECK(eomgen_cli("identify '" + robot + "' '" + bad + "' --format xml") == 2);
  const std::string usage = stderr_text();
  CHECK(contains(usage, "eomgen: --format: xml not in {text,json}"));
  CHECK(std::count(usage.begin(), usage.end(), '\n') == 1);

  CHECK(eomgen_cli("excite '" + robot + "' -o '" + written + "' --harmonics 0") == 2);
  CHECK(contains(stderr_text(), "--harmonics"));
  CHECK(eomgen_cli("excite '" + robot + "'") == 2);
  CHECK(contains(stderr_text(), "--output is required"));
  CHECK(eomgen_cli("excite '" + std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/ur5.urdf' --floating-base -o '" + written + "'") == 2);
  CHECK(contains(stderr_text(), "eomgen: excite: a floating base's motion cannot be commanded"));
  CHECK(!std::filesystem::exists(written));
}

TEST_CASE("excite on the command line: at rest at both ends, within the options' limits, a table of how much of each it uses") {
  const eomgen::testing::Scratch scratch;
  const std::string robot = std::string(EOMGEN_SOURCE_DIR) + "/robots/planar_2r.yaml";
  const std::string out = (scratch.dir / "out").string(), err = (scratch.dir / "err").string();
  const std::string written = (scratch.dir / "traj.csv").string();
  const auto eomgen_cli = [&](const std::string& args) {
    return eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' excite '" + robot + "' -o '" + written + "' " + args + " > '" +
                                out + "' 2> '" + err + "'");
  };
  REQUIRE(eomgen_cli("--harmonics 3 --period 2 --rate 50 --max-velocity 1.5 --max-acceleration 4,3") == 0);
  CHECK(eomgen::testing::read_text(err).empty());

  // The CSV: t, q1, q2, qd1, qd2, qdd1, qdd2, from t = 0 to t = 2 at rest.
  std::istringstream csv(eomgen::testing::read_text(written));
  std::string line;
  REQUIRE(std::getline(csv, line));
  CHECK(line == "t,q1,q2,qd1,qd2,qdd1,qdd2");
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    REQUIRE(row.size() == 7);
    rows.push_back(row);
  }
  REQUIRE(rows.size() == 101);
  CHECK(rows.front()[0] == 0);
  CHECK(rows.back()[0] == 2);
  for (const std::vector<double>* row : {&rows.front(), &rows.back()})
    for (std::size_t c = 3; c < 7; ++c) CHECK(std::abs((*row)[c]) < 1e-13);
  std::vector<double> speed(2, 0), acceleration(2, 0);
  for (const std::vector<double>& row : rows)
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(std::abs(row[1 + i]) <= M_PI);  // planar_2r has no limits: +-pi
      speed[i] = std::max(speed[i], std::abs(row[3 + i]));
      acceleration[i] = std::max(acceleration[i], std::abs(row[5 + i]));
    }
  CHECK(speed[0] <= 1.5);
  CHECK(speed[1] <= 1.5);
  CHECK(acceleration[0] <= 4);
  CHECK(acceleration[1] <= 3);

  // stdout: the condition number, then per joint the extremes and their share of the limits, which
  // the samples reach to within what falls between them (50 samples a period of the 3rd harmonic).
  std::istringstream text(eomgen::testing::read_text(out));
  REQUIRE(std::getline(text, line));
  CHECK(line.rfind(written + ": 101 samples over 2 s, at rest at both ends; condition number ", 0) == 0);
  REQUIRE(std::getline(text, line));
  CHECK(line.empty());
  REQUIRE(std::getline(text, line));
  CHECK(line.rfind("the share of each limit it uses", 0) == 0);
  REQUIRE(std::getline(text, line));
  CHECK(words(line)[0] == "joint");
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(i);
    REQUIRE(std::getline(text, line));
    const std::vector<std::string> row = words(line);
    REQUIRE(row.size() == 8);
    CHECK(row[0] == "joint" + std::to_string(i + 1));
    CHECK(row[3] == "-");  // no position limits
    const double table_speed = std::stod(row[4]), table_acceleration = std::stod(row[6]);
    CHECK(speed[i] <= table_speed * (1 + 1e-3));
    CHECK(speed[i] >= table_speed * 0.99);
    CHECK(acceleration[i] <= table_acceleration * (1 + 1e-3));
    CHECK(acceleration[i] >= table_acceleration * 0.99);
    CHECK(std::stod(row[5]) == doctest::Approx(100 * table_speed / 1.5).epsilon(2e-3));
    CHECK(std::stod(row[7]) == doctest::Approx(100 * table_acceleration / (i == 0 ? 4 : 3)).epsilon(2e-3));
    // The tightest limit is nearly reached: the amplitude was scaled to it.
    CHECK(std::max(std::stod(row[5]), std::stod(row[7])) > 95);
  }
  CHECK(!std::getline(text, line));

  // A limit not > 0, not a number, or not one per joint: one line on stderr, exit 2, nothing written.
  std::filesystem::remove(written);
  for (const auto& refusal : std::vector<std::pair<std::string, std::string>>{
           {"--max-velocity 0", "eomgen: --max-velocity: expected limits greater than 0, found 0\n"},
           {"--max-velocity=-1", "eomgen: --max-velocity: expected limits greater than 0, found -1\n"},
           {"--max-velocity 1,-2", "eomgen: --max-velocity: expected limits greater than 0, found -2\n"},
           {"--max-acceleration fast", "eomgen: --max-acceleration: expected finite numbers separated by commas, found 'fast'\n"},
           {"--max-acceleration 1,,2", "eomgen: --max-acceleration: expected finite numbers separated by commas, found ''\n"},
           {"--max-acceleration inf", "eomgen: --max-acceleration: expected finite numbers separated by commas, found 'inf'\n"},
           {"--max-acceleration 1,2,3",
            "eomgen: --max-acceleration: expected one value for every joint or one per joint (2), found 3\n"}}) {
    const std::string& args = refusal.first;  // a named reference: doctest's CAPTURE takes no structured binding
    CAPTURE(args);
    CHECK(eomgen_cli(args) == 2);
    CHECK(eomgen::testing::read_text(err) == refusal.second);
    CHECK(eomgen::testing::read_text(out).empty());
    CHECK(!std::filesystem::exists(written));
  }
  CHECK(eomgen_cli("--harmonics 1") == 2);
  CHECK(contains(eomgen::testing::read_text(err), "--harmonics"));
}
#endif

namespace {

/// A log of `rows` random states of `m` with the runtime's torques (RNEA plus friction, plus what
/// `extra` adds to tau given qd), as CSV.
std::string synthetic_log(const eomgen::model::Model& m, int rows, unsigned seed,
                          const std::function<void(const Eigen::VectorXd& qd, Eigen::VectorXd& tau)>& extra = {}) {
  const eomgen::Model<double> rt = eomgen::model::to_runtime(m);
  eomgen::Data<double> data(rt);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  const int nq = m.nq(), nv = m.nv(), ov = nv - m.dof();
  std::string csv = "t";
  for (const char* kind : {"q", "qd", "qdd", "tau"})
    for (int k = 1; k <= (std::string(kind) == "q" ? nq : nv); ++k) csv += fmt::format(",{}{}", kind, k);
  csv += "\n";
  for (int r = 0; r < rows; ++r) {
    Eigen::VectorXd q(nq), qd(nv), qdd(nv);
    for (int k = 0; k < nq; ++k) q[k] = u(rng);
    for (int k = 0; k < nv; ++k) qd[k] = u(rng), qdd[k] = u(rng);
    if (m.floating_base) q.segment<4>(3).normalize();
    Eigen::VectorXd tau = eomgen::rnea(rt, data, q, qd, qdd);
    for (int i = 0; i < m.dof(); ++i) {
      const auto& j = m.joints[static_cast<std::size_t>(i)];
      const double v = qd[ov + i];
      tau[ov + i] += eomgen::model::evaluate(j.viscous, m.defaults()) * v +
                     eomgen::model::evaluate(j.coulomb, m.defaults()) * (v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0);
    }
    if (extra) extra(qd, tau);
    csv += fmt::format("{}", 0.01 * r);
    for (const Eigen::VectorXd* x : {&q, &qd, &qdd, &tau})
      for (Eigen::Index k = 0; k < x->size(); ++k) csv += "," + eomgen::model::shortest_decimal((*x)[k]);
    csv += "\n";
  }
  return csv;
}

}  // namespace

TEST_CASE("identify's base regressor: the runtime's numeric path equals Y_b on the symbolic regressor's DAG") {
  std::vector<eomgen::model::Model> models{eomgen::testing::load_robot("ur5"), eomgen::testing::load_robot("puma560"),
                                           eomgen::testing::load_robot("torso_two_arms")};
  eomgen::description::LoadOptions floating;
  floating.floating_base = true;
  models.push_back(eomgen::description::load((fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf" / "solo12.urdf").string(), floating));
  for (const eomgen::model::Model& m : models) {
    CAPTURE(m.name);
    eomgen::identify::FrictionOptions exact_sign;  // the DAG's Coulomb friction is f_c sign(qd)
    exact_sign.coulomb_scale = 0;
    const eomgen::identify::BaseRegressor fast = eomgen::identify::base_regressor_function(m, exact_sign);
    const eomgen::symbolic::Regressor reg = eomgen::symbolic::derive_regressor(m);
    const eomgen::identify::BaseRegressorFunction on_dag =
        eomgen::identify::dag_base_regressor(reg, eomgen::symbolic::base_parameters(reg, m), m);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    double worst = 0;
    for (int s = 0; s < 20; ++s) {
      Eigen::VectorXd q(m.nq()), qd(m.nv()), qdd(m.nv());
      for (int k = 0; k < m.nq(); ++k) q[k] = u(rng);
      for (int k = 0; k < m.nv(); ++k) qd[k] = u(rng), qdd[k] = u(rng);
      if (m.floating_base) q.segment<4>(3).normalize();
      Eigen::MatrixXd a, b;
      fast.evaluate(q, qd, qdd, a);
      on_dag(q, qd, qdd, b);
      REQUIRE(a.rows() == b.rows());
      REQUIRE(a.cols() == b.cols());
      worst = std::max(worst, (a - b).cwiseAbs().maxCoeff() / (1 + b.cwiseAbs().maxCoeff()));
    }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("eomgen identify on a noise-free log of the PUMA 560 (friction, armature) recovers K pi of its description; -o writes it back") {
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model m = eomgen::testing::load_robot("puma560");
  const fs::path log = scratch.dir / "puma.csv", json = scratch.dir / "fit.json", out = scratch.dir / "identified.yaml";
  std::ofstream(log) << synthetic_log(m, 400, 11);
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "puma560.yaml").string();
  // --coulomb-scale 0: the log's friction is f_c sign(qd) exactly.
  REQUIRE(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' identify '" + robot + "' '" + log.string() + "' --coulomb-scale 0 --format json -o '" +
                               out.string() + "' > '" + json.string() + "' 2>/dev/null") == 0);
  const eomgen::identify::BaseRegressor base = eomgen::identify::base_regressor_function(m);
  const Eigen::VectorXd beta = base.K * eomgen::identify::standard_parameter_values(m, base.standard);
  const std::string text = eomgen::testing::read_text(json);
  // Each base parameter's value, in order, read back by jq.
  for (std::size_t k = 0; k < base.names.size(); ++k) {
    const fs::path value = scratch.dir / "value.txt";
    REQUIRE(eomgen::testing::run(fmt::format("jq -j '.base_parameters[{}] | .name, \" \", .value' '{}' > '{}'", k, json.string(),
                                             value.string())) == 0);
    std::istringstream in(eomgen::testing::read_text(value));
    std::string name;
    double x = 0;
    in >> name >> x;
    CHECK(name == base.names[k]);
    CHECK(std::abs(x - beta[static_cast<Eigen::Index>(k)]) <= 1e-8 * std::max(1.0, std::abs(beta[static_cast<Eigen::Index>(k)])));
  }
  // The description written back (the frames form: a DH robot's link frames move onto its joint
  // axes, so its base parameters are other combinations) loads and has the same torques.
  const eomgen::model::Model back = eomgen::description::load(out.string());
  const eomgen::identify::BaseRegressor again = eomgen::identify::base_regressor_function(back);
  const Eigen::VectorXd beta_back = again.K * eomgen::identify::standard_parameter_values(back, again.standard);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(m.nq()), qd(m.nv()), qdd(m.nv());
    for (int k = 0; k < m.nq(); ++k) q[k] = u(rng);
    for (int k = 0; k < m.nv(); ++k) qd[k] = u(rng), qdd[k] = u(rng);
    Eigen::MatrixXd Y, Y_back;
    base.evaluate(q, qd, qdd, Y);
    again.evaluate(q, qd, qdd, Y_back);
    const Eigen::VectorXd tau = Y * beta, tau_back = Y_back * beta_back;
    CHECK((tau_back - tau).cwiseAbs().maxCoeff() <= 1e-6 * (1 + tau.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("eomgen identify --friction viscous,coulomb,offset fits friction the description lacks; -o writes it") {
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model m = eomgen::testing::load_robot("planar_2r");  // no friction in its description
  const double viscous[] = {0.3, 0.12}, coulomb[] = {0.8, 0.25}, offset[] = {-0.05, 0.02}, scale = 0.05;
  const fs::path log = scratch.dir / "log.csv", json = scratch.dir / "fit.json", out = scratch.dir / "identified.yaml",
                 err = scratch.dir / "err.txt";
  std::ofstream(log) << synthetic_log(m, 300, 4, [&](const Eigen::VectorXd& qd, Eigen::VectorXd& tau) {
    for (int i = 0; i < 2; ++i) tau[i] += viscous[i] * qd[i] + coulomb[i] * std::tanh(qd[i] / scale) + offset[i];
  });
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml").string();
  const std::string command = "'" + std::string(EOMGEN_CLI) + "' identify '" + robot + "' '" + log.string() + "'";
  REQUIRE(eomgen::testing::run(command + " --friction viscous,coulomb,offset --coulomb-scale 0.05 --format json -o '" + out.string() +
                               "' > '" + json.string() + "' 2> '" + err.string() + "'") == 0);
  const std::string said = eomgen::testing::read_text(err);
  CHECK(said.find("Coulomb friction fitted as f_c tanh(qd / 0.05)") != std::string::npos);
  CHECK(said.find("fitted but not written (a description has no torque offset): joint1.offset, joint2.offset") != std::string::npos);
  // The fit, read back by jq: each friction parameter its own base parameter, recovered.
  const auto value_of = [&](const std::string& name) {
    const fs::path value = scratch.dir / "value.txt";
    REQUIRE(eomgen::testing::run(fmt::format("jq -j '.base_parameters[] | select(.name == \"{}\") | .value' '{}' > '{}'", name,
                                             json.string(), value.string())) == 0);
    return std::stod(eomgen::testing::read_text(value));
  };
  for (int i = 0; i < 2; ++i) {
    const std::string joint = "joint" + std::to_string(i + 1);
    CHECK(value_of(joint + ".viscous") == doctest::Approx(viscous[i]).epsilon(1e-8));
    CHECK(value_of(joint + ".coulomb") == doctest::Approx(coulomb[i]).epsilon(1e-8));
    CHECK(value_of(joint + ".offset") == doctest::Approx(offset[i]).epsilon(1e-8));
  }
  // -o: the description now has the friction.
  const eomgen::model::Model back = eomgen::description::load(out.string());
  for (int i = 0; i < 2; ++i) {
    const auto& joint = back.joints[static_cast<std::size_t>(i)];
    CHECK(eomgen::model::evaluate(joint.viscous, back.defaults()) == doctest::Approx(viscous[i]).epsilon(1e-8));
    CHECK(eomgen::model::evaluate(joint.coulomb, back.defaults()) == doctest::Approx(coulomb[i]).epsilon(1e-8));
  }
  // --validate: the last fifth held out, or a second log; the error per joint, in text and JSON.
  const fs::path second = scratch.dir / "second.csv", text = scratch.dir / "fit.txt";
  std::ofstream(second) << synthetic_log(m, 100, 9, [&](const Eigen::VectorXd& qd, Eigen::VectorXd& tau) {
    for (int i = 0; i < 2; ++i) tau[i] += viscous[i] * qd[i] + coulomb[i] * std::tanh(qd[i] / scale) + offset[i];
  });
  const std::string fitted = command + " --friction viscous,coulomb,offset --coulomb-scale 0.05";
  REQUIRE(eomgen::testing::run(fitted + " --validate 0.2 > '" + text.string() + "'") == 0);
  CHECK(eomgen::testing::read_text(text).find("validation on " + log.string() + " (60 samples), torque error RMS per joint") !=
        std::string::npos);
  REQUIRE(eomgen::testing::run(fitted + " --validate '" + second.string() + "' --format json > '" + json.string() + "'") == 0);
  const fs::path value = scratch.dir / "value.txt";
  REQUIRE(eomgen::testing::run(fmt::format("jq -j '.validation | .samples, \" \", (.error_rms | max), \" \", (.tau_rms | min)' '{}' > '{}'",
                                           json.string(), value.string())) == 0);
  std::istringstream validation(eomgen::testing::read_text(value));
  int samples = 0;
  double worst = 1, smallest_tau = 0;
  validation >> samples >> worst >> smallest_tau;
  CHECK(samples == 100);
  CHECK(worst < 1e-8 * smallest_tau);  // noise-free: the fit predicts the second log exactly
  for (const char* bad : {"0", "1", "-0.5", "1e-9"}) {
    CAPTURE(bad);
    CHECK(eomgen::testing::run(fitted + " --validate " + bad + " > /dev/null 2> '" + err.string() + "'") == 2);
    CHECK(eomgen::testing::read_text(err).find("--validate") != std::string::npos);
  }
  CHECK(eomgen::testing::run(fitted + " --validate '" + (scratch.dir / "none.csv").string() + "' > /dev/null 2> '" + err.string() + "'") == 2);

  // A term it does not know, or a negative scale: one line, exit 2, nothing written.
  fs::remove(out);
  CHECK(eomgen::testing::run(command + " --friction viscous,dry -o '" + out.string() + "' > /dev/null 2> '" + err.string() + "'") == 2);
  CHECK(eomgen::testing::read_text(err).find("dry") != std::string::npos);
  CHECK(eomgen::testing::run(command + " --coulomb-scale -1 > /dev/null 2> '" + err.string() + "'") == 2);
  CHECK(!fs::exists(out));
}

namespace {

/// `m` with every link's mass scaled by 1 + 0.15 s, its centre of mass moved by 0.02 s m along
/// each axis and its inertia scaled by 1 + 0.2 s: a robot other than its description, physical
/// for s > -1/1.15 (scaled inertias keep the triangle inequality).
eomgen::model::Model perturbed(eomgen::model::Model m, double s) {
  for (auto& joint : m.joints) {
    eomgen::model::Body& b = joint.link;
    const GiNaC::exmap values = m.defaults();
    b.mass = eomgen::model::decimal(eomgen::model::evaluate(b.mass, values) * (1 + 0.15 * s));
    const Eigen::Vector3d c = eomgen::model::evaluate_vec3(b.com, values) + Eigen::Vector3d::Constant(0.02 * s);
    b.com = eomgen::model::vec3(eomgen::model::decimal(c.x()), eomgen::model::decimal(c.y()), eomgen::model::decimal(c.z()));
    const Eigen::Matrix3d I = eomgen::model::evaluate_mat3(b.inertia, values) * (1 + 0.2 * s);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k) b.inertia(r, k) = eomgen::model::decimal(I(r, k));
  }
  return m;
}

/// The RMS over `samples` random states of Y_b (of `of`) times its beta, against the runtime's
/// torque of `truth`, relative to the true torque's RMS.
double torque_error(const eomgen::model::Model& truth, const eomgen::identify::BaseRegressor& of, const Eigen::VectorXd& beta, int samples) {
  const eomgen::Model<double> rt = eomgen::model::to_runtime(truth);
  eomgen::Data<double> data(rt);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-2, 2);
  double error = 0, norm = 0;
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q(truth.nq()), qd(truth.nv()), qdd(truth.nv());
    for (int k = 0; k < truth.nq(); ++k) q[k] = u(rng);
    for (int k = 0; k < truth.nv(); ++k) qd[k] = u(rng), qdd[k] = u(rng);
    Eigen::MatrixXd Y;
    of.evaluate(q, qd, qdd, Y);
    const Eigen::VectorXd tau = eomgen::rnea(rt, data, q, qd, qdd);
    error += (Y * beta - tau).squaredNorm();
    norm += tau.squaredNorm();
  }
  return std::sqrt(error / norm);
}

}  // namespace

TEST_CASE("identify -o keeps the fit: the written description has the fitted beta, physical and nearest the description") {
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model nominal = eomgen::testing::load_robot("ur5"), truth = perturbed(nominal, 1);
  const fs::path log = scratch.dir / "log.csv", out = scratch.dir / "identified.yaml", err = scratch.dir / "err.txt";
  std::mt19937 rng(8);
  std::normal_distribution<double> noise;
  std::ofstream(log) << synthetic_log(truth, 600, 2, [&](const Eigen::VectorXd&, Eigen::VectorXd& tau) {
    for (Eigen::Index i = 0; i < tau.size(); ++i) tau[i] += 0.01 * (1 + std::abs(tau[i])) * noise(rng);
  });
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "ur5.yaml").string();
  REQUIRE(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' identify '" + robot + "' '" + log.string() + "' -o '" + out.string() +
                               "' > /dev/null 2> '" + err.string() + "'") == 0);
  const std::string said = eomgen::testing::read_text(err);
  CHECK(said.find("keeps the fit: its base parameters are the fit's") != std::string::npos);
  CHECK(said.find("from the log, each alone a base parameter") != std::string::npos);
  CHECK(said.find("split as near the description as physical consistency allows") != std::string::npos);

  // The fit itself, in process, and the description written: the same torques at any state.
  const eomgen::identify::BaseRegressor base = eomgen::identify::base_regressor_function(nominal);
  const eomgen::identify::IdentifyResult fit =
      eomgen::identify::identify(eomgen::identify::read_log(log.string(), eomgen::identify::log_columns(nominal)), base.evaluate, base.names,
                                 base.expressions);
  const eomgen::model::Model back = eomgen::description::load(out.string());
  const eomgen::identify::BaseRegressor again = eomgen::identify::base_regressor_function(back);
  const Eigen::VectorXd beta_back = again.K * eomgen::identify::standard_parameter_values(back, again.standard);
  CHECK((beta_back - fit.value).cwiseAbs().maxCoeff() <= 1e-9 * fit.value.cwiseAbs().maxCoeff());
  // Every body physical.
  for (const auto& joint : back.joints) CHECK(eomgen::identify::physically_consistent(eomgen::identify::standard_parameters(joint.link, back.defaults())));
  // On fresh states, the description written predicts as the fit does, far better than the nominal.
  const double nominal_error = torque_error(truth, base, base.K * eomgen::identify::standard_parameter_values(nominal, base.standard), 200);
  const double fit_error = torque_error(truth, base, fit.value, 200), written_error = torque_error(truth, again, beta_back, 200);
  MESSAGE("UR5, 15-20% off its description, 1% noise: torque error of the nominal " << nominal_error << ", of the fit " << fit_error
                                                                                  << ", of the description written " << written_error);
  CHECK(written_error <= 1.0001 * fit_error);
  CHECK(written_error < 0.1 * nominal_error);
}

TEST_CASE("identify -o where no physical description has the fitted beta: the nearest physical one, and how far its torques are") {
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model nominal = eomgen::testing::load_robot("ur5");
  // The log of a robot no rigid body can be: the last link's Iyy (alone a base parameter) negative.
  eomgen::model::Model impossible = perturbed(nominal, 1);
  impossible.joints.back().link.inertia(1, 1) = eomgen::model::decimal(-0.05);
  const fs::path log = scratch.dir / "log.csv", out = scratch.dir / "identified.yaml", err = scratch.dir / "err.txt";
  std::ofstream(log) << synthetic_log(impossible, 600, 2);
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "ur5.yaml").string();
  REQUIRE(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' identify '" + robot + "' '" + log.string() + "' -o '" + out.string() +
                               "' > /dev/null 2> '" + err.string() + "'") == 0);
  const std::string said = eomgen::testing::read_text(err);
  CHECK(said.find("no physically consistent description found with the fit's base parameters") != std::string::npos);
  CHECK(said.find("written: the consistent one whose torques are nearest the fit's, which differ from them by RMS") != std::string::npos);
  CHECK(said.find("wrist_3_joint") != std::string::npos);  // the joints' differences, by name
  const eomgen::model::Model back = eomgen::description::load(out.string());
  for (const auto& joint : back.joints) CHECK(eomgen::identify::physically_consistent(eomgen::identify::standard_parameters(joint.link, back.defaults())));
  // What was written is --physical's fit: the same torques.
  const eomgen::identify::BaseRegressor base = eomgen::identify::base_regressor_function(nominal);
  const eomgen::identify::Log parsed = eomgen::identify::read_log(log.string(), eomgen::identify::log_columns(nominal));
  const eomgen::identify::PhysicalConstraint constraint{base.K, base.standard, eomgen::identify::standard_parameter_values(nominal, base.standard)};
  const eomgen::identify::IdentifyResult physical = eomgen::identify::identify(parsed, base.evaluate, base.names, base.expressions, &constraint);
  const eomgen::identify::BaseRegressor again = eomgen::identify::base_regressor_function(back);
  const Eigen::VectorXd beta_back = again.K * eomgen::identify::standard_parameter_values(back, again.standard);
  CHECK((beta_back - physical.value).cwiseAbs().maxCoeff() <= 1e-6 * physical.value.cwiseAbs().maxCoeff());
}

TEST_CASE("torque_plot_latex: a plot per joint, names escaped, a long log drawn every k-th sample") {
  const int n = 4000;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd measured(n, 2), predicted(n, 2);
  for (int s = 0; s < n; ++s) {
    t(s) = 0.001 * s;
    measured.row(s) << std::sin(t(s)), std::cos(t(s));
    predicted.row(s) = 1.01 * measured.row(s);
  }
  const std::string tex = eomgen::emit::torque_plot_latex({eomgen::model::Text("elbow_$1"), eomgen::model::Text("wrist\\x")}, t, measured,
                                                          predicted, eomgen::model::Text("log_%.csv"));
  CHECK(contains(tex, "ylabel={elbow\\_\\allowbreak{}\\$1 (N m)}"));
  CHECK(contains(tex, "wrist\\textbackslash{}x"));
  CHECK(contains(tex, "log\\_\\allowbreak{}\\%.csv"));
  CHECK(!contains(tex, "elbow_$1"));
  // Two curves per joint, each every 3rd sample: ceil(4000 / 3) = 1334 points, at most torque_plot_points.
  std::size_t curves = 0;
  for (std::size_t at = tex.find("\\addplot"); at != std::string::npos; at = tex.find("\\addplot", at + 1)) ++curves;
  CHECK(curves == 4);
  CHECK(contains(tex, fmt::format("({:.6g},{:.6g}) ", t(3), measured(3, 0))));
  CHECK(!contains(tex, fmt::format("({:.6g},{:.6g}) ", t(1), measured(1, 0))));
}

TEST_CASE("eomgen identify --plot FILE.png draws measured against predicted torque; a name not .pdf or .png is refused") {
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model m = eomgen::testing::load_robot("planar_2r");
  const fs::path log = scratch.dir / "log.csv", png = scratch.dir / "plot.png", err = scratch.dir / "err.txt";
  std::ofstream(log) << synthetic_log(m, 200, 4);
  const std::string command = "'" + std::string(EOMGEN_CLI) + "' identify '" +
                              (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml").string() + "' '" + log.string() + "'";
  REQUIRE(eomgen::testing::run(command + " --validate 0.25 --plot '" + png.string() + "' > /dev/null 2> '" + err.string() + "'") == 0);
  const std::string bytes = eomgen::testing::read_text(png);
  REQUIRE(bytes.size() > 24);
  CHECK(bytes.substr(0, 8) == "\x89PNG\r\n\x1a\n");
  // IHDR's width and height (big-endian, bytes 16-23): a page 18 cm wide at 110 dpi, two plots tall.
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  CHECK(be32(16) == 780);
  CHECK(be32(20) > 300);
  CHECK(be32(20) < 600);
  const fs::path bad = scratch.dir / "plot.svg";
  CHECK(eomgen::testing::run(command + " --plot '" + bad.string() + "' > /dev/null 2> '" + err.string() + "'") == 2);
  CHECK(contains(eomgen::testing::read_text(err), "--plot: expected a file name ending in .pdf or .png"));
  CHECK(!fs::exists(bad));
}

TEST_CASE("identify -o on a description without inertias (massless links) writes the bodies the log found") {
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model truth = eomgen::testing::load_robot("ur5");
  eomgen::model::Model massless = truth;
  for (auto& joint : massless.joints) {
    joint.link.mass = 0;
    joint.link.com = eomgen::model::vec3(0, 0, 0);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k) joint.link.inertia(r, k) = 0;
  }
  const fs::path robot = scratch.dir / "massless.yaml", log = scratch.dir / "log.csv", out = scratch.dir / "identified.yaml",
                 err = scratch.dir / "err.txt";
  std::ofstream(robot) << eomgen::emit::write_yaml(massless);
  std::ofstream(log) << synthetic_log(truth, 600, 2);
  REQUIRE(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' identify '" + robot.string() + "' '" + log.string() + "' -o '" +
                               out.string() + "' > /dev/null 2> '" + err.string() + "'") == 0);
  // From a massless prior, the split converges slowly: in its iterations it comes to 7e-4 of
  // beta (measured), not 1e-9, and -o falls back to the physical fit, saying so.
  CHECK(contains(eomgen::testing::read_text(err), "no physically consistent description found with the fit's base parameters"));
  const eomgen::model::Model back = eomgen::description::load(out.string());
  const eomgen::identify::BaseRegressor base = eomgen::identify::base_regressor_function(back);
  const Eigen::VectorXd beta_true = base.K * eomgen::identify::standard_parameter_values(truth, base.standard);
  const double written_error = torque_error(truth, base, base.K * eomgen::identify::standard_parameter_values(back, base.standard), 200);
  CHECK(written_error < 1e-3);  // measured 5.2e-5 of the true robot's torques (the log is noise-free)
  for (const auto& joint : back.joints) CHECK(eomgen::model::evaluate(joint.link.mass, back.defaults()) > 0);
}
