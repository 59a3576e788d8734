#include "support/mujoco_log.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "description/load.hpp"
#include "description/mujoco_compile.hpp"
#include "model/model.hpp"

namespace eomgen::testing {

namespace {

namespace mj = description::mujoco;

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// The PD gains of the feedback: a critically damped error of natural frequency 2 pi 4 Hz, well
/// below the 1 kHz controller and well above the excitation's harmonics.
constexpr double omega = 2 * M_PI * 4, kp = omega * omega, kd = 2 * omega;

/// Column k of one kind ("q", "qd", ...): "<kind>_<joint>" where the joint has a name, else "<kind><k+1>".
std::string column_name(const std::string& kind, const std::vector<std::string>& names, std::size_t k) {
  return names[k].empty() ? fmt::format("{}{}", kind, k + 1) : kind + "_" + names[k];
}

void check_option(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("simulate_log: " + what);
}

}  // namespace

SimulatedLog simulate(const std::string& mjcf_path, const DesiredTrajectory& desired, const SimulatedLogOptions& options) {
  check_option(std::isfinite(options.rate) && options.rate > 0, fmt::format("rate: expected a positive number, found {}", options.rate));
  check_option(options.jitter >= 0 && options.jitter < 1, fmt::format("jitter: expected a fraction in [0, 1), found {}", options.jitter));
  check_option(std::isfinite(options.encoder_resolution) && options.encoder_resolution >= 0,
               fmt::format("encoder resolution: expected 0 or more, found {}", options.encoder_resolution));
  check_option(std::isfinite(options.tau_noise) && options.tau_noise >= 0,
               fmt::format("tau noise: expected 0 or more, found {}", options.tau_noise));
  check_option(std::isfinite(options.duration) && options.duration > 0,
               fmt::format("duration: expected a positive time, found {}", options.duration));
  check_option(options.substeps >= 1, fmt::format("substeps: expected 1 or more, found {}", options.substeps));

  const model::Model model = description::load(mjcf_path);
  check_option(!model.floating_base && model.coordinates() == model.dof(),
               mjcf_path + ": expected a fixed-base arm without coupled joints");
  const identify::LogColumns columns = identify::log_columns(model);
  const int n = model.nv();

  mj::Compiled compiled = mj::compile(mjcf_path);
  mjModel* m = compiled.model.get();
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_EQUALITY | mjDSBL_ACTUATION;
  if (!options.frictionloss) m->opt.disableflags |= mjDSBL_FRICTIONLOSS;
  // eomgen's joint i is MuJoCo's joint of the same name: its qpos and dof addresses.
  const std::vector<std::string> names = mj::joint_names(*m);
  std::vector<int> qpos(static_cast<std::size_t>(n), -1), dof(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < m->njnt; ++j)
    for (std::size_t i = 0; i < model.joints.size(); ++i)
      if (model.joints[i].name.raw() == names[static_cast<std::size_t>(j)]) qpos[i] = m->jnt_qposadr[j], dof[i] = m->jnt_dofadr[j];
  check_option(m->nv == n && std::find(dof.begin(), dof.end(), -1) == dof.end(),
               mjcf_path + ": expected MuJoCo's joints to be eomgen's, one for one");

  const mj::Handlers quiet;  // MuJoCo's warnings kept from stdout; its divergence checked below
  const DataPtr d(mj_makeData(m)), inverse(mj_makeData(m));
  Eigen::VectorXd q_d(n), qd_d(n), qdd_d(n);
  desired(0, q_d, qd_d, qdd_d);
  for (int i = 0; i < n; ++i) d->qpos[qpos[i]] = q_d[i], d->qvel[dof[i]] = qd_d[i];

  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> jitter(-options.jitter, options.jitter);
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd, tau;
  SimulatedLog out;
  const double period = 1 / options.rate;
  for (double t_k = 0; t_k <= options.duration * (1 + 1e-12);) {
    desired(t_k, q_d, qd_d, qdd_d);
    // Computed torque at the simulated state: MuJoCo's inverse dynamics of the PD-corrected acceleration.
    for (int i = 0; i < n; ++i) {
      const double e = q_d[i] - d->qpos[qpos[i]], ed = qd_d[i] - d->qvel[dof[i]];
      out.tracking_error = std::max(out.tracking_error, std::abs(e));
      inverse->qacc[dof[i]] = qdd_d[i] + kp * e + kd * ed;
    }
    for (int k = 0; k < m->nq; ++k) inverse->qpos[k] = d->qpos[k];
    for (int k = 0; k < m->nv; ++k) inverse->qvel[k] = d->qvel[k];
    mj_inverse(m, inverse.get());
    for (int k = 0; k < m->nv; ++k) d->qfrc_applied[k] = inverse->qfrc_inverse[k];
    // The state at t_k under tau_k: qvel, and qacc as MuJoCo's forward dynamics gives it.
    mj_forward(m, d.get());
    Eigen::VectorXd q_k(n), qd_k(n), qdd_k(n), tau_k(n);
    for (int i = 0; i < n; ++i) {
      q_k[i] = d->qpos[qpos[i]];
      qd_k[i] = d->qvel[dof[i]];
      qdd_k[i] = d->qacc[dof[i]];
      tau_k[i] = d->qfrc_applied[dof[i]];
    }
    t.push_back(t_k);
    q.push_back(q_k), qd.push_back(qd_k), qdd.push_back(qdd_k), tau.push_back(tau_k);

    // tau_k held over the interval (zero-order hold), in substeps that divide it.
    const double h = period * (1 + jitter(rng));
    m->opt.timestep = h / options.substeps;
    for (int s = 0; s < options.substeps; ++s) mj_step(m, d.get());
    t_k += h;
  }
  for (const int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_INERTIA})
    if (d->warning[w].number > 0)
      throw std::runtime_error(fmt::format("simulate_log: {}: MuJoCo's simulation diverged at {} s (warning {})", mjcf_path,
                                           d->time, w));

  // The noise: Gaussian, each joint's sigma a fraction of its torque's RMS over the log.
  out.samples = static_cast<int>(t.size());
  out.tau_rms = Eigen::VectorXd::Zero(n);
  for (const Eigen::VectorXd& x : tau) out.tau_rms += x.cwiseAbs2();
  out.tau_rms = (out.tau_rms / static_cast<double>(out.samples)).cwiseSqrt();
  out.tau_sigma = options.tau_noise * out.tau_rms;
  std::seed_seq noise_seed{options.seed, 2u};  // apart from the jitter's generator
  std::mt19937 noise_rng(noise_seed);
  std::normal_distribution<double> unit(0, 1);

  std::string csv = "t";
  for (std::size_t k = 0; k < columns.q_names.size(); ++k) csv += "," + column_name("q", columns.q_names, k);
  if (options.rates)
    for (const char* kind : {"qd", "qdd"})
      for (std::size_t k = 0; k < columns.v_names.size(); ++k) csv += "," + column_name(kind, columns.v_names, k);
  for (std::size_t k = 0; k < columns.v_names.size(); ++k) csv += "," + column_name("tau", columns.v_names, k);
  csv += "\n";
  const double res = options.encoder_resolution;
  for (std::size_t s = 0; s < t.size(); ++s) {
    csv += model::shortest_decimal(t[s]);
    for (int i = 0; i < n; ++i) csv += "," + model::shortest_decimal(res > 0 ? res * std::round(q[s][i] / res) : q[s][i]);
    if (options.rates)
      for (const std::vector<Eigen::VectorXd>* x : {&qd, &qdd})
        for (int i = 0; i < n; ++i) csv += "," + model::shortest_decimal((*x)[s][i]);
    for (int i = 0; i < n; ++i)
      csv += "," + model::shortest_decimal(tau[s][i] + (options.tau_noise > 0 ? out.tau_sigma[i] * unit(noise_rng) : 0.0));
    csv += "\n";
  }
  out.csv = std::move(csv);
  return out;
}

std::string simulate_log(const std::string& mjcf_path, const DesiredTrajectory& desired, const SimulatedLogOptions& options) {
  return simulate(mjcf_path, desired, options).csv;
}

SampledTrajectory::SampledTrajectory(Eigen::VectorXd t, Eigen::MatrixXd q, Eigen::MatrixXd qd, Eigen::MatrixXd qdd)
    : t_(std::move(t)), q_(std::move(q)), qd_(std::move(qd)), qdd_(std::move(qdd)) {
  if (t_.size() < 2 || q_.rows() != t_.size() || qd_.rows() != t_.size() || qdd_.rows() != t_.size() || qd_.cols() != q_.cols() ||
      qdd_.cols() != q_.cols())
    throw std::invalid_argument("SampledTrajectory: expected two samples or more, a row of q, qd and qdd each");
  for (Eigen::Index k = 1; k < t_.size(); ++k)
    if (!(t_(k) > t_(k - 1))) throw std::invalid_argument("SampledTrajectory: expected increasing times");
}

void SampledTrajectory::evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
  const Eigen::Index last = t_.size() - 1;
  if (t <= t_(0) || t >= t_(last)) {
    const Eigen::Index k = t <= t_(0) ? 0 : last;
    q = q_.row(k).transpose(), qd = qd_.row(k).transpose(), qdd = qdd_.row(k).transpose();
    return;
  }
  // The segment [t_a, t_a+1] that holds t, and the quintic Hermite basis at s = (t - t_a) / h.
  const Eigen::Index a = std::upper_bound(t_.data(), t_.data() + t_.size(), t) - t_.data() - 1, b = a + 1;
  const double h = t_(b) - t_(a), s = (t - t_(a)) / h, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double H[6] = {1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5,
                       0.5 * s3 - s4 + 0.5 * s5, -4 * s3 + 7 * s4 - 3 * s5, 10 * s3 - 15 * s4 + 6 * s5};
  const double D[6] = {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, s - 4.5 * s2 + 6 * s3 - 2.5 * s4,
                       1.5 * s2 - 4 * s3 + 2.5 * s4, -12 * s2 + 28 * s3 - 15 * s4, 30 * s2 - 60 * s3 + 30 * s4};
  const double DD[6] = {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 1 - 9 * s + 18 * s2 - 10 * s3,
                        3 * s - 12 * s2 + 10 * s3, -24 * s + 84 * s2 - 60 * s3, 60 * s - 180 * s2 + 120 * s3};
  const auto combine = [&](const double* w) -> Eigen::VectorXd {
    return (w[0] * q_.row(a) + w[1] * h * qd_.row(a) + w[2] * h * h * qdd_.row(a) + w[3] * h * h * qdd_.row(b) +
            w[4] * h * qd_.row(b) + w[5] * q_.row(b))
        .transpose();
  };
  q = combine(H);
  qd = combine(D) / h;
  qdd = combine(DD) / (h * h);
}

SampledTrajectory parse_trajectory(const std::string& text, const std::string& file, const identify::LogColumns& columns) {
  const auto fail = [&](int line, std::size_t column, const std::string& what) {
    throw std::invalid_argument(fmt::format("{}:{}:{}: {}", file, line, column, what));
  };
  // The cells of each nonblank line, with their line and column (1-based).
  struct Cell {
    std::string text;
    std::size_t column;
  };
  std::vector<std::pair<int, std::vector<Cell>>> rows;
  std::size_t at = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  for (int line = 1; at <= text.size(); ++line) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string row = text.substr(at, end - at);
    if (!row.empty() && row.back() == '\r') row.pop_back();
    if (row.find_first_not_of(" \t") != std::string::npos) {
      std::vector<Cell> cells;
      for (std::size_t from = 0;;) {
        const std::size_t comma = std::min(row.find(',', from), row.size());
        const std::size_t first = row.find_first_not_of(" \t", from), last = row.find_last_not_of(" \t", comma - 1);
        cells.push_back(first < comma && last != std::string::npos && last >= first
                            ? Cell{row.substr(first, last - first + 1), first + 1}
                            : Cell{"", from + 1});
        if (comma == row.size()) break;
        from = comma + 1;
      }
      rows.emplace_back(line, std::move(cells));
    }
    at = end + 1;
  }
  if (rows.empty()) fail(1, 1, "expected a header row (t, q.., qd.., qdd..), found an empty file");

  // The header: each column wanted, by joint name or by index.
  const int header_line = rows.front().first;
  const std::vector<Cell>& header = rows.front().second;
  std::map<std::string, std::size_t> index;
  for (std::size_t c = 0; c < header.size(); ++c)
    if (!index.emplace(header[c].text, c).second) fail(header_line, header[c].column, "duplicate column '" + header[c].text + "'");
  const auto find = [&](const std::string& kind, const std::vector<std::string>& names, std::size_t k) {
    const std::string by_index = fmt::format("{}{}", kind, k + 1);
    auto it = names[k].empty() ? index.end() : index.find(kind + "_" + names[k]);
    if (it == index.end()) it = index.find(by_index);
    if (it == index.end())
      fail(header_line, 1, "expected a column " + (names[k].empty() ? by_index : kind + "_" + names[k] + " or " + by_index) +
                               ", found none");
    return it->second;
  };
  if (index.count("t") == 0) fail(header_line, 1, "expected a column t (the time in seconds), found none");
  const std::size_t t_column = index["t"];
  const std::size_t n = columns.v_names.size();
  std::vector<std::size_t> wanted;
  for (std::size_t k = 0; k < columns.q_names.size(); ++k) wanted.push_back(find("q", columns.q_names, k));
  for (const char* kind : {"qd", "qdd"})
    for (std::size_t k = 0; k < n; ++k) wanted.push_back(find(kind, columns.v_names, k));

  const Eigen::Index samples = static_cast<Eigen::Index>(rows.size()) - 1;
  if (samples < 2) fail(rows.back().first + 1, 1, fmt::format("expected two samples or more, found {}", samples));
  Eigen::VectorXd t(samples);
  Eigen::MatrixXd q(samples, static_cast<Eigen::Index>(columns.q_names.size())), qd(samples, static_cast<Eigen::Index>(n)),
      qdd(samples, static_cast<Eigen::Index>(n));
  for (Eigen::Index s = 0; s < samples; ++s) {
    const int line = rows[static_cast<std::size_t>(s) + 1].first;
    const std::vector<Cell>& cells = rows[static_cast<std::size_t>(s) + 1].second;
    if (cells.size() != header.size())
      fail(line, 1, fmt::format("expected {} cells as in the header, found {}", header.size(), cells.size()));
    const auto number = [&](std::size_t c) {
      const Cell& cell = cells[c];
      char* end = nullptr;
      const double x = std::strtod(cell.text.c_str(), &end);
      if (cell.text.empty() || end != cell.text.c_str() + cell.text.size() || !std::isfinite(x))
        fail(line, cell.column, header[c].text + ": expected a finite number, found '" + cell.text + "'");
      return x;
    };
    t(s) = number(t_column);
    if (s > 0 && !(t(s) > t(s - 1)))
      fail(line, cells[t_column].column,
           fmt::format("t: expected a time after the previous sample's {}, found {}", t(s - 1), t(s)));
    Eigen::Index c = 0;
    for (Eigen::Index k = 0; k < q.cols(); ++k) q(s, k) = number(wanted[static_cast<std::size_t>(c++)]);
    for (Eigen::Index k = 0; k < qd.cols(); ++k) qd(s, k) = number(wanted[static_cast<std::size_t>(c++)]);
    for (Eigen::Index k = 0; k < qdd.cols(); ++k) qdd(s, k) = number(wanted[static_cast<std::size_t>(c++)]);
  }
  return SampledTrajectory(std::move(t), std::move(q), std::move(qd), std::move(qdd));
}

}  // namespace eomgen::testing
