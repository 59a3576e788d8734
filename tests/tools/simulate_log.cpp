// simulate_log MJCF TRAJECTORY.csv -o LOG.csv [--noise F] [--jitter F] [--seed N] [--rate HZ]
//              [--encoder RAD] [--rates] [--no-frictionloss]
//
// MuJoCo standing in for the robot of an MJCF file: it runs the trajectory that `eomgen excite`
// wrote (t, q.., qd.., qdd..; between its samples by quintic Hermite interpolation) under
// computed-torque control and writes the log a robot would record, t, q and tau (qd and qdd too
// with --rates), for `eomgen identify` (tests/support/mujoco_log.hpp says how). A test tool, not
// installed. Bad input is one line on stderr and exit status 2; nothing is written then.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "description/load.hpp"
#include "error.hpp"
#include "identify/log.hpp"
#include "support/mujoco_log.hpp"

namespace {

const char* const usage =
    "usage: simulate_log MJCF TRAJECTORY.csv -o LOG.csv [--noise F] [--jitter F] [--seed N] [--rate HZ] [--encoder RAD] "
    "[--rates] [--no-frictionloss]";

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The number `text` of option `option`, in [lower, upper) (upper excluded where `open`).
double number(const std::string& option, const std::string& text, double lower, double upper, bool open) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(x) || x < lower ||
      (open ? x >= upper : x > upper))
    throw BadInput(fmt::format("{}: expected a number in [{}, {}{}, found '{}'", option, lower, upper, open ? ")" : "]", text));
  return x;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot read: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw BadInput(path + ": cannot read");
  return text.str();
}

int run(const std::vector<std::string>& args) {
  std::vector<std::string> positional;
  std::string output;
  eomgen::testing::SimulatedLogOptions options;
  options.tau_noise = 0;
  options.jitter = 0;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    const auto value = [&]() -> std::string {
      if (k + 1 >= args.size()) throw BadInput(a + ": expected a value, found none");
      return args[++k];
    };
    if (a == "-o" || a == "--output") output = value();
    else if (a == "--noise") options.tau_noise = number(a, value(), 0, 1, false);
    else if (a == "--jitter") options.jitter = number(a, value(), 0, 1, true);
    else if (a == "--rate") options.rate = number(a, value(), 1, 1e6, false);
    else if (a == "--encoder") options.encoder_resolution = number(a, value(), 0, 1, false);
    else if (a == "--seed") {
      const double seed = number(a, args.size() > k + 1 ? args[k + 1] : "", 0, 4294967295.0, false);
      if (seed != std::floor(seed)) throw BadInput(a + ": expected a whole number, found '" + args[k + 1] + "'");
      options.seed = static_cast<unsigned>(seed);
      ++k;
    } else if (a == "--rates") options.rates = true;
    else if (a == "--no-frictionloss") options.frictionloss = false;
    else if (a == "-h" || a == "--help") {
      std::cout << usage << "\n";
      return 0;
    } else if (!a.empty() && a[0] == '-') throw BadInput(a + ": unknown option");
    else positional.push_back(a);
  }
  if (positional.size() != 2) throw BadInput("expected MJCF and TRAJECTORY.csv, found " + std::to_string(positional.size()) + " arguments");
  if (output.empty()) throw BadInput("-o LOG.csv is required");

  const eomgen::model::Model model = eomgen::description::load(positional[0]);
  const eomgen::testing::SampledTrajectory trajectory =
      eomgen::testing::parse_trajectory(read_file(positional[1]), positional[1], eomgen::identify::log_columns(model));
  // The trajectory from its first sample, for as long as it lasts.
  const double start = trajectory.start();
  options.duration = trajectory.end() - start;
  const std::string csv = eomgen::testing::simulate_log(
      positional[0],
      [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) { trajectory.evaluate(start + t, q, qd, qdd); },
      options);
  const std::string temporary = output + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << csv;
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      throw BadInput(output + ": cannot write");
    }
  }
  if (std::rename(temporary.c_str(), output.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw BadInput(output + ": cannot write: " + std::strerror(errno));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // One line each: "simulate_log: " and what was wrong (the messages of the helper's own checks start so already).
  const auto say = [](const std::string& what) {
    std::cerr << (what.rfind("simulate_log: ", 0) == 0 ? "" : "simulate_log: ") << what << "\n";
  };
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const BadInput& e) {
    say(e.what());
  } catch (const eomgen::Error& e) {  // the description
    say(e.what());
  } catch (const std::invalid_argument& e) {  // the trajectory file, or a model it cannot simulate
    say(e.what());
  } catch (const std::exception& e) {  // MuJoCo's simulation diverged
    say(e.what());
    return 1;
  }
  return 2;
}
