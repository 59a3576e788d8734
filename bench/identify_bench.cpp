// eomgen identify's time and memory on long logs: a 7-joint arm (robots/panda.yaml) moving on a
// smooth multi-sine trajectory sampled at 1 kHz, its torques from the runtime's inverse dynamics
// with 1% noise, written as CSV and identified by the eomgen binary in a child process, whose
// wall time and peak resident memory are reported. Two logs: one with every column (q, qd, qdd,
// tau) and one as a robot records it (t, q, tau), whose rates identify estimates.
//   identify_bench [SAMPLES]   (default 1000000)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "description/load.hpp"
#include "eomgen/rnea.hpp"
#include "model/to_runtime.hpp"

namespace {

/// Writes the two logs of `samples` samples; returns their paths.
std::vector<std::string> write_logs(const eomgen::model::Model& model, long samples, const std::filesystem::path& dir) {
  const eomgen::Model<double> rt = eomgen::model::to_runtime(model);
  eomgen::Data<double> data(rt);
  const int n = model.dof();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 1);
  const std::string full = (dir / "full.csv").string(), recorded = (dir / "t_q_tau.csv").string();
  std::ofstream a(full), b(recorded);
  std::string header_a = "t", header_b = "t";
  for (const char* group : {"q", "qd", "qdd", "tau"})
    for (int i = 1; i <= n; ++i) header_a += fmt::format(",{}{}", group, i);
  for (const char* group : {"q", "tau"})
    for (int i = 1; i <= n; ++i) header_b += fmt::format(",{}{}", group, i);
  a << header_a << "\n";
  b << header_b << "\n";
  Eigen::VectorXd q(n), qd(n), qdd(n);
  std::string line_a, line_b;
  for (long k = 0; k < samples; ++k) {
    const double t = 1e-3 * static_cast<double>(k);
    for (int i = 0; i < n; ++i) {
      // Three incommensurate sines per joint, 0.1 to 0.9 Hz.
      q(i) = qd(i) = qdd(i) = 0;
      for (int h = 1; h <= 3; ++h) {
        const double w = 2 * 3.141592653589793 * (0.1 + 0.27 * h + 0.031 * i), amplitude = 0.4 / h;
        q(i) += amplitude * std::sin(w * t + i);
        qd(i) += amplitude * w * std::cos(w * t + i);
        qdd(i) -= amplitude * w * w * std::sin(w * t + i);
      }
    }
    const Eigen::VectorXd tau = eomgen::rnea(rt, data, q, qd, qdd);
    line_a = fmt::format("{:.6f}", t);
    line_b = line_a;
    for (int i = 0; i < n; ++i) line_a += fmt::format(",{:.9g}", q(i));
    line_b += line_a.substr(line_a.find(','));
    for (int i = 0; i < n; ++i) line_a += fmt::format(",{:.9g}", qd(i));
    for (int i = 0; i < n; ++i) line_a += fmt::format(",{:.9g}", qdd(i));
    for (int i = 0; i < n; ++i) {
      const std::string cell = fmt::format(",{:.9g}", tau(i) * (1 + 0.01 * noise(rng)));
      line_a += cell;
      line_b += cell;
    }
    a << line_a << "\n";
    b << line_b << "\n";
  }
  return {full, recorded};
}

struct Run {
  double seconds = 0, megabytes = 0;
  int status = -1;
};

/// eomgen identify ROBOT LOG, its output (and its note of the estimated rates) discarded; its wall time and peak memory.
Run identify(const std::string& robot, const std::string& log) {
  std::fflush(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execl(EOMGEN_CLI, EOMGEN_CLI, "identify", robot.c_str(), log.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Run run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.megabytes = static_cast<double>(usage.ru_maxrss) / 1024;
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  const long samples = argc > 1 ? std::atol(argv[1]) : 1000000;
  const std::string robot = EOMGEN_SOURCE_DIR "/robots/panda.yaml";
  const eomgen::model::Model model = eomgen::description::load(robot);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("eomgen-identify-bench-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::vector<std::string> logs = write_logs(model, samples, dir);
  std::printf("### identify on a log of %ld samples of the 7-joint Panda (robots/panda.yaml)\n\n", samples);
  std::printf("| log | size (MB) | wall (s) | peak memory (MB) | exit |\n|---|---:|---:|---:|---:|\n");
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const Run run = identify(robot, logs[k]);
    std::printf("| %s | %.0f | %.1f | %.0f | %d |\n", k == 0 ? "t, q, qd, qdd, tau" : "t, q, tau (rates estimated)",
                static_cast<double>(std::filesystem::file_size(logs[k])) / 1e6, run.seconds, run.megabytes, run.status);
  }
  std::filesystem::remove_all(dir);
}
