// How long `eomgen generate` takes and how much memory it needs: for every description in
// robots/*.yaml and for synthetic n-joint chains (description/synthetic.hpp), the wall time of
// emit::generate_header (all functions; the description is parsed before the clock starts), the
// peak resident memory and the operation counts of the emitted inverse_dynamics and mass_matrix.
// Prints a Markdown table, then the growth of time and op count with n.
//
// Each case runs in a forked child, so that one case's memory (GiNaC's caches, the expression
// DAG) neither carries over into the next nor hides in the parent's high-water mark; the child's
// peak comes from wait4's rusage. Time is the best of --repeat runs (default 3) for robots and
// chains below 15 joints, one run from 15 joints on.
//
// Then chains as a CAD export writes them (description::synthetic_generic_chain_yaml: random
// axes, origin rotations and inertias), n = 5, 10, ..., up to --generic-max-n.
//
//   generation_bench [--robots DIR] [--max-n N] [--generic-max-n N] [--repeat R]
//   generation_bench --print-generic N     the n-joint generic chain's YAML, for eomgen generate
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "description/synthetic.hpp"
#include "description/yaml_description.hpp"
#include "emit/cpp/backend.hpp"

namespace {

struct Case {
  std::string label;  // robots/ur5.yaml, or chain7 (synthetic)
  std::string path;   // as the banner shows it
  std::string text;   // the description
  int n = 0;          // synthetic chain length; 0 for robots/
  int runs = 3;
  bool generic = false;  // a chain of synthetic_generic_chain_yaml
  double target_s = 0;  // the time target, 0 where there is none
};

struct Result {
  bool ok = false;
  std::string error;
  int dof = 0;
  double seconds = 0;
  long peak_kib = 0;
  int id_ops = 0, id_mul = 0, id_add = 0, mm_ops = 0;
};

/// In the child: parse, then generate `runs` times; one line on `fd`.
[[noreturn]] void run_child(const Case& c, int fd) {
  std::string line;
  try {
    const eomgen::model::Model model = eomgen::description::parse_yaml(c.text, c.path);
    double best = 1e300;
    eomgen::emit::Header header;
    for (int r = 0; r < c.runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      header = eomgen::emit::generate_header(model, {"", c.path, c.text, {}, false, {}});
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      best = std::min(best, took.count());
    }
    int id = -1, id_mul = -1, id_add = -1, mm = -1;
    for (const auto& s : header.stats) {
      if (s.name == "inverse_dynamics") id = s.ops.total(), id_mul = s.ops.mul, id_add = s.ops.add;
      if (s.name == "mass_matrix") mm = s.ops.total();
    }
    std::ostringstream out;
    out.precision(17);
    out << "ok " << model.dof() << ' ' << best << ' ' << id << ' ' << id_mul << ' ' << id_add << ' ' << mm << '\n';
    line = out.str();
  } catch (const std::exception& e) {
    line = std::string("error ") + e.what() + '\n';
    std::replace(line.begin(), line.end() - 1, '\n', ' ');
  }
  const char* p = line.data();
  std::size_t left = line.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w <= 0) break;
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  ::close(fd);
  std::fflush(nullptr);
  ::_exit(0);
}

Result run_case(const Case& c) {
  Result result;
  int fds[2];
  if (::pipe(fds) != 0) {
    result.error = "pipe failed";
    return result;
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.error = "fork failed";
    return result;
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(c, fds[1]);
  }
  ::close(fds[1]);
  std::string text;
  char buffer[512];
  for (ssize_t r; (r = ::read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(r));
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  result.peak_kib = usage.ru_maxrss;  // KiB on Linux
  std::istringstream in(text);
  std::string word;
  in >> word;
  if (word == "ok") {
    in >> result.dof >> result.seconds >> result.id_ops >> result.id_mul >> result.id_add >> result.mm_ops;
    result.ok = static_cast<bool>(in);
  } else if (word == "error") {
    std::getline(in, result.error);
  } else {
    result.error = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) : "no result";
  }
  return result;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string seconds_text(double s) {
  char b[32];
  if (s < 0.01)
    std::snprintf(b, sizeof b, "%.4f", s);
  else if (s < 10)
    std::snprintf(b, sizeof b, "%.3f", s);
  else
    std::snprintf(b, sizeof b, "%.1f", s);
  return b;
}

/// Least-squares slope and intercept of y on x.
std::pair<double, double> fit(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {slope, (sy - slope * sx) / n};
}

[[noreturn]] void usage() {
  std::fprintf(stderr, "usage: generation_bench [--robots DIR] [--max-n N] [--generic-max-n N] [--repeat R]\n"
                       "       generation_bench --print-generic N\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path robots = std::filesystem::path(EOMGEN_SOURCE_DIR) / "robots";
  int max_n = 30, generic_max_n = 30, repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage();
    if (a == "--robots")
      robots = argv[++i];
    else if (a == "--max-n")
      max_n = std::atoi(argv[++i]);
    else if (a == "--print-generic") {
      const int n = std::atoi(argv[++i]);
      if (n < 1) {
        std::fprintf(stderr, "generation_bench: --print-generic: expected a number of joints of at least 1, found '%s'\n", argv[i]);
        return 2;
      }
      std::fputs(eomgen::description::synthetic_generic_chain_yaml(n).c_str(), stdout);
      return 0;
    } else if (a == "--generic-max-n")
      generic_max_n = std::atoi(argv[++i]);
    else if (a == "--repeat")
      repeat = std::max(1, std::atoi(argv[++i]));
    else
      usage();
  }

  std::vector<Case> cases;
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(robots, error))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  if (error) {
    std::fprintf(stderr, "generation_bench: %s: %s\n", robots.string().c_str(), error.message().c_str());
    return 1;
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    Case c;
    c.label = "robots/" + f.filename().string();
    c.path = c.label;
    c.text = read_text(f);
    c.runs = repeat;
    const std::string stem = f.stem().string();
    if (stem == "ur5" || stem == "puma560") c.target_s = 1;
    if (stem == "panda") c.target_s = 2;
    if (stem == "chain12") c.target_s = 10;
    cases.push_back(c);
  }
  for (int n = 1; n <= max_n; ++n) {
    Case c;
    c.label = "chain" + std::to_string(n) + " (synthetic)";
    c.path = "chain" + std::to_string(n) + ".yaml";
    c.text = eomgen::description::synthetic_chain_yaml(n);
    c.n = n;
    c.runs = n >= 15 ? 1 : repeat;
    if (n == 12) c.target_s = 10;
    if (n == 20) c.target_s = 8;
    if (n == 30) c.target_s = 60;
    cases.push_back(c);
  }
  for (int n = 5; n <= generic_max_n; n += 5) {
    Case c;
    c.label = "generic" + std::to_string(n) + " (synthetic)";
    c.path = "generic" + std::to_string(n) + ".yaml";
    c.text = eomgen::description::synthetic_generic_chain_yaml(n);
    c.generic = true;
    c.runs = n >= 15 ? 1 : repeat;
    if (n == 15) c.target_s = 5;
    if (n == 20) c.target_s = 15;
    if (n == 30) c.target_s = 90;
    cases.push_back(c);
  }

  rusage self{};
  ::getrusage(RUSAGE_SELF, &self);
  std::printf("| description | dof | generate (s) | runs | peak memory (MiB) | inverse_dynamics ops | per joint | "
              "mass_matrix ops | target |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  std::fflush(stdout);
  std::vector<double> chain_n, chain_s, chain_id;
  bool memory_ok = true;
  for (const Case& c : cases) {
    const Result r = run_case(c);
    if (!r.ok) {
      std::printf("| %s | | error: %s | | | | | | |\n", c.label.c_str(), r.error.c_str());
      std::fflush(stdout);
      continue;
    }
    const double mib = static_cast<double>(r.peak_kib) / 1024.0;
    memory_ok = memory_ok && mib < 1024;
    std::string target;
    if (c.target_s > 0) {
      char b[64];
      std::snprintf(b, sizeof b, "< %g s: %s", c.target_s, r.seconds < c.target_s ? "met" : "missed");
      target = b;
    }
    std::printf("| %s | %d | %s | %d | %.0f | %d | %.0f | %d | %s |\n", c.label.c_str(), r.dof,
                seconds_text(r.seconds).c_str(), c.runs, mib, r.id_ops, static_cast<double>(r.id_ops) / r.dof,
                r.mm_ops, target.c_str());
    std::fflush(stdout);
    if (c.n > 0) {
      chain_n.push_back(c.n);
      chain_s.push_back(r.seconds);
      chain_id.push_back(r.id_ops);
    }
  }

  std::printf("\nPeak memory is each case's own process (forked from a %.0f MiB parent); the bound, "
              "1 GiB, is %s.\n",
              static_cast<double>(self.ru_maxrss) / 1024.0, memory_ok ? "met by every case" : "exceeded by some case");
  // Time against n on log-log axes, from n = 8 on (below, fixed costs dominate).
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < chain_n.size(); ++i)
    if (chain_n[i] >= 8 && chain_s[i] > 0) lx.push_back(std::log(chain_n[i])), ly.push_back(std::log(chain_s[i]));
  if (lx.size() >= 3) {
    const auto [k, c] = fit(lx, ly);
    (void)c;
    std::printf("Generation time of the synthetic chains grows like n^%.2f (least squares on log-log, n = %.0f..%.0f).\n",
                k, std::exp(lx.front()), std::exp(lx.back()));
  }
  if (chain_n.size() >= 3) {
    const auto [a, b] = fit(chain_n, chain_id);
    double mean = 0, residual = 0, total = 0;
    for (double y : chain_id) mean += y / static_cast<double>(chain_id.size());
    for (std::size_t i = 0; i < chain_n.size(); ++i) {
      residual += std::pow(chain_id[i] - (a * chain_n[i] + b), 2);
      total += std::pow(chain_id[i] - mean, 2);
    }
    double low = 1e300, high = -1e300;  // ops added by each further joint, from n = 10 on
    for (std::size_t i = 1; i < chain_n.size(); ++i)
      if (chain_n[i] >= 10) low = std::min(low, chain_id[i] - chain_id[i - 1]), high = std::max(high, chain_id[i] - chain_id[i - 1]);
    std::printf("Emitted inverse_dynamics ops of the synthetic chains: %.1f n %+.1f (least squares, n = 1..%.0f, "
                "R^2 = %.4f)",
                a, b, chain_n.back(), total > 0 ? 1 - residual / total : 1.0);
    if (high >= low) std::printf("; each joint from the 10th on adds %.0f to %.0f", low, high);
    std::printf(".\n");
  }
  return 0;
}
