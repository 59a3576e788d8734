// `eomgen report`: the evaluator of the emitted routines against the runtime, the free swing's
// energy, the PDF through the command line (pages, pdflatex's log, bad input, missing tools), and
// the page of --html in headless Chromium (the arm where the simulation has it, no script errors).
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "emit/evaluator.hpp"
#include "emit/report.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

namespace {

using eomgen::testing::contains;
using eomgen::testing::read_text;
using eomgen::testing::run;

const std::string cli = EOMGEN_CLI;

/// The number after `label` in `text` (a report's "% eomgen: relative energy drift 3.7e-10"), or nan.
double number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + label.size(), nullptr);
}

/// The pages pdfinfo counts in `pdf`, -1 if it cannot.
int pages(const eomgen::testing::Scratch& scratch, const std::string& pdf) {
  const std::string info = (scratch.dir / "pdfinfo.txt").string();
  if (run("pdfinfo '" + pdf + "' >'" + info + "' 2>/dev/null") != 0) return -1;
  const std::string text = read_text(info);
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("Pages:\\s+(\\d+)"))) return -1;
  return std::stoi(m[1]);
}

/// pdflatex's complaints in its log: errors ("! ...") and overfull boxes above 1 pt.
std::vector<std::string> log_problems(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream lines(log);
  std::string line;
  const std::regex overfull("Overfull \\\\hbox \\(([0-9.]+)pt too wide\\)");
  while (std::getline(lines, line)) {
    std::smatch m;
    if (line.rfind("! ", 0) == 0) out.push_back(line);
    if (std::regex_search(line, m, overfull) && std::stod(m[1]) > 1.0) out.push_back(line);
  }
  return out;
}

/// Files left in a directory (the temporaries a run must not leave).
std::vector<std::string> entries(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("report: the evaluator computes a routine's outputs in order, and refuses what it cannot evaluate") {
  const GiNaC::symbol x("x"), y("y"), t0("t0"), stray("stray");
  eomgen::ir::Routine r;
  r.name = "test";
  r.assignments.push_back({t0, GiNaC::pow(x, 2) + 3 * y});
  r.outputs.push_back(eomgen::ir::scalar_output("a", GiNaC::sqrt(t0) * GiNaC::csgn(y) + GiNaC::sin(x) / GiNaC::pow(y, 3)));
  GiNaC::matrix S(2, 2);
  S = GiNaC::matrix{{t0, GiNaC::abs(y)}, {GiNaC::abs(y), GiNaC::cos(x) * GiNaC::pow(x, GiNaC::numeric(3, 2))}};
  r.outputs.push_back(eomgen::ir::matrix_output("S", S, true));
  eomgen::emit::Evaluator e(r, {x, y});
  REQUIRE(e.size() == 5);
  const double X = 2.5, Y = -1.5, T = X * X + 3 * Y;
  const std::vector<double> out = e.evaluate({X, Y});
  CHECK(out[0] == doctest::Approx(-std::sqrt(T) + std::sin(X) / (Y * Y * Y)).epsilon(1e-15));
  CHECK(out[1] == T);
  CHECK(out[2] == 1.5);
  CHECK(out[3] == 1.5);  // the lower triangle from the upper
  CHECK(out[4] == doctest::Approx(std::cos(X) * std::pow(X, 1.5)).epsilon(1e-15));
  eomgen::ir::Routine unknown = r;
  unknown.outputs.push_back(eomgen::ir::scalar_output("b", stray + x));
  CHECK_THROWS_AS(eomgen::emit::Evaluator(unknown, {x, y}), std::logic_error);
  eomgen::ir::Routine exotic = r;
  exotic.outputs.push_back(eomgen::ir::scalar_output("b", GiNaC::exp(x)));
  CHECK_THROWS_AS(eomgen::emit::Evaluator(exotic, {x, y}), std::logic_error);
}

TEST_CASE("report: the emitted forward dynamics and energies, evaluated, equal the runtime's aba and energies") {
  for (const char* name : {"planar_2r", "puma560", "torso_two_arms"}) {
    CAPTURE(name);
    const eomgen::model::Model model = eomgen::emit::without_friction(eomgen::testing::load_robot(name));
    eomgen::emit::EmittedDynamics emitted(model);
    const eomgen::Model<double> runtime = eomgen::model::to_runtime(model);
    eomgen::Data<double> data(runtime);
    const int n = model.dof();
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-2, 2), torque(-20, 20);
    double worst = 0;
    for (int sample = 0; sample < 40; ++sample) {
      Eigen::VectorXd q(n), qd(n), tau(n);
      for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng), tau[i] = torque(rng);
      const Eigen::VectorXd qdd = emitted.forward_dynamics(q, qd, tau);
      const Eigen::VectorXd reference = eomgen::aba(runtime, data, q, qd, tau);
      worst = std::max(worst, eomgen::testing::rel_error(qdd, reference));
      const double K = eomgen::kinetic_energy(runtime, data, q, qd), P = eomgen::potential_energy(runtime, data, q);
      CHECK(std::abs(emitted.kinetic_energy(q, qd) - K) <= 1e-10 * std::max(1.0, std::abs(K)));
      CHECK(std::abs(emitted.potential_energy(q) - P) <= 1e-10 * std::max(1.0, std::abs(P)));
    }
    CHECK(worst < 1e-10);
    MESSAGE(name << ": worst relative difference to aba " << worst);
  }
  // The comparison sees a difference: the PUMA 560's friction is in the header's forward
  // dynamics and not in the runtime's aba.
  const eomgen::model::Model puma = eomgen::testing::load_robot("puma560");
  eomgen::emit::EmittedDynamics with_friction(puma);
  const eomgen::Model<double> runtime = eomgen::model::to_runtime(puma);
  eomgen::Data<double> data(runtime);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3), qd = Eigen::VectorXd::Constant(6, 1.0), tau = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd reference = eomgen::aba(runtime, data, q, qd, tau);
  CHECK(eomgen::testing::rel_error(with_friction.forward_dynamics(q, qd, tau), reference) > 1e-2);
}

TEST_CASE("report: the free swing conserves the energy and follows aba") {
  const eomgen::model::Model model = eomgen::testing::load_robot("planar_2r");
  eomgen::emit::ReportOptions options;
  options.duration = 1;
  const eomgen::emit::FreeSwing swing = eomgen::emit::simulate_free_swing(model, options);
  CHECK(swing.steps == 1000);
  CHECK(swing.q0 == std::vector<double>{0.5, 0.5});
  CHECK(swing.max_kinetic > 1);        // it swings
  CHECK(swing.relative_drift < 1e-8);  // RK4 at 1 ms: about 1e-10
  CHECK(swing.aba_difference < 1e-12);
  CHECK(swing.t.back() == doctest::Approx(1.0).epsilon(1e-12));
  // A coarser step drifts more: the drift measures the integration.
  options.step = 0.02;
  const eomgen::emit::FreeSwing coarse = eomgen::emit::simulate_free_swing(model, options);
  CHECK(coarse.relative_drift > 100 * swing.relative_drift);
}

TEST_CASE("report: the default start is 0.5 rad within the limits, and bad options are refused") {
  eomgen::model::Model model = eomgen::testing::load_robot("planar_rp");
  CHECK(eomgen::emit::default_start(model) == std::vector<double>{0.5, 0.0});
  eomgen::model::Model limited = model;
  limited.joints[0].limits.upper = GiNaC::numeric(1, 5);
  limited.joints[1].limits.lower = GiNaC::numeric(3, 10);
  CHECK(eomgen::emit::default_start(limited) == std::vector<double>{0.2, 0.3});
  eomgen::emit::ReportOptions options;
  options.q0 = {0.1};
  CHECK_THROWS_WITH_AS(eomgen::emit::check_report_options(model, options),
                       "--q0: expected 2 values (one per joint of planar_rp), found 1", eomgen::UsageError);
  options.q0.clear();
  options.duration = -1;
  CHECK_THROWS_WITH_AS(eomgen::emit::check_report_options(model, options),
                       "--duration: expected a positive number of seconds, found -1", eomgen::UsageError);
  options.duration = 1;
  options.step = 2;
  CHECK_THROWS_AS(eomgen::emit::check_report_options(model, options), eomgen::UsageError);
}

namespace {

/// Builds the report of robots/NAME.yaml through the command line (the PDF, and the .tex with
/// --latex compiled here to read pdflatex's log); checks pages, log and drift.
void check_report(const std::string& name, int min_pages) {
  CAPTURE(name);
  const eomgen::testing::Scratch scratch;
  const std::filesystem::path tmp = scratch.dir / "tmp", out = scratch.dir / "out";
  std::filesystem::create_directories(tmp);
  std::filesystem::create_directories(out);
  const std::string robot = "robots/" + name + ".yaml", pdf = (out / "report.pdf").string();
  const std::string tex = (scratch.dir / "source" / "report.tex").string();
  REQUIRE(run("TMPDIR='" + tmp.string() + "' " + cli + " report " + robot + " -o '" + pdf + "'") == 0);
  CHECK(pages(scratch, pdf) >= min_pages);
  CHECK(entries(tmp).empty());                                // pdflatex's directory removed
  CHECK(entries(out) == std::vector<std::string>{"report.pdf"});  // nothing beside the PDF
  std::filesystem::create_directories(scratch.dir / "source");
  REQUIRE(run(cli + " report " + robot + " --latex -o '" + tex + "'") == 0);
  const std::string source = read_text(tex);
  REQUIRE(run("cd '" + (scratch.dir / "source").string() +
              "' && pdflatex -interaction=nonstopmode -halt-on-error report.tex >/dev/null 2>&1") == 0);
  const std::vector<std::string> problems = log_problems(read_text(scratch.dir / "source" / "report.log"));
  for (const std::string& p : problems) MESSAGE(p);
  CHECK(problems.empty());
  const double drift = number_after(source, "% eomgen: relative energy drift ");
  const double aba = number_after(source, "ABA difference ");
  MESSAGE(name << ": " << pages(scratch, pdf) << " pages, relative energy drift " << drift << ", aba difference " << aba);
  CHECK(drift < 1e-7);
  CHECK(aba < 1e-10);
  CHECK(contains(source, "\\section{A free swing}"));
}

}  // namespace

TEST_CASE("report: the 2R's report builds, fits the page and states a small drift" * eomgen::testing::external_programs_only) {
  check_report("planar_2r", 4);
}

TEST_CASE("report: the PUMA 560's report builds, fits the page and states a small drift" * eomgen::testing::external_programs_only) {
  check_report("puma560", 4);
}

TEST_CASE("report: every number typeset in math mode, in the text as in the tables: durations of 10, 100 s, 1e-5 s compile" * eomgen::testing::external_programs_only) {
  REQUIRE(run("command -v pdflatex > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  struct Case {
    std::string arguments, duration, step;  // as the text must state them
  };
  for (const Case& c : {Case{"--duration 10", "$10$", "$0.001$"}, Case{"--duration 100 --step 0.01", "$100$", "$0.01$"},
                        Case{"--duration 1e-5 --step 1e-7 --q0 1e-7,25000", "$1 \\times 10^{-5}$", "$1 \\times 10^{-7}$"}}) {
    CAPTURE(c.arguments);
    const std::string tex = (scratch.dir / "r.tex").string(), pdf = (scratch.dir / "r.pdf").string();
    REQUIRE(run(cli + " report robots/planar_2r.yaml " + c.arguments + " --quiet -o '" + tex + "'") == 0);
    const std::string source = read_text(tex);
    CHECK(contains(source, "for " + c.duration + " s under gravity"));
    CHECK(contains(source, "with a fixed step of " + c.step + " s ("));
    // The PDF: pdflatex stops at a "\\times" outside math mode ("Missing $ inserted").
    CHECK(run(cli + " report robots/planar_2r.yaml " + c.arguments + " --quiet -o '" + pdf + "'") == 0);
    CHECK(pages(scratch, pdf) >= 4);
    // The command line in the subtitle as typed, not 1e+01 (each '-' kept from a TeX ligature).
    if (c.arguments == "--duration 10") CHECK(contains(source, "-{}-{}duration 10}"));
  }
}

TEST_CASE("report: the .tex by its extension, and bad input refused with one line and nothing written") {
  const eomgen::testing::Scratch scratch;
  const std::string out = (scratch.dir / "r.pdf").string(), err = (scratch.dir / "err").string();
  REQUIRE(run(cli + " report robots/planar_2r.yaml -o '" + (scratch.dir / "r.tex").string() + "'") == 0);
  CHECK(read_text(scratch.dir / "r.tex").rfind("% planar_2r: equations of motion", 0) == 0);
  std::filesystem::remove(scratch.dir / "r.tex");
  const auto refused = [&](const std::string& arguments, const std::string& message) {
    CAPTURE(arguments);
    CHECK(run(cli + " report robots/planar_2r.yaml -o '" + out + "' " + arguments + " 2>'" + err + "'") == 2);
    CHECK(read_text(err) == message);
    CHECK(entries(scratch.dir) == std::vector<std::string>{"err"});
  };
  refused("--q0 0.1", "eomgen: --q0: expected 2 values (one per joint of planar_2r), found 1\n");
  refused("--q0 0.1,x", "eomgen: --q0: expected finite numbers separated by commas, found 'x'\n");
  refused("--duration -1", "eomgen: --duration: expected a positive number of seconds, found -1\n");
  refused("--duration 0", "eomgen: --duration: expected a positive number of seconds, found 0\n");
  refused("--step 5", "eomgen: --step: 5 s is longer than the duration, 3 s\n");
  refused("--duration 10 --step 20", "eomgen: --step: 20 s is longer than the duration, 10 s\n");
}

TEST_CASE("report: a missing pdflatex or pgfplots, and a pdflatex that fails, are one line each, nothing written") {
  const eomgen::testing::Scratch scratch;
  const std::filesystem::path bin = scratch.dir / "bin", tmp = scratch.dir / "tmp";
  std::filesystem::create_directories(bin);
  std::filesystem::create_directories(tmp);
  const std::string out = (scratch.dir / "r.pdf").string(), err = (scratch.dir / "err").string();
  const auto report = [&](const std::string& path) {
    return run("PATH='" + path + "' TMPDIR='" + tmp.string() + "' " + cli + " report robots/planar_2r.yaml -o '" + out + "' 2>'" +
               err + "'");
  };
  CHECK(report(bin.string()) == 2);
  CHECK(read_text(err) == "eomgen: report: pdflatex is not on PATH (on Debian: apt-get install texlive-latex-base texlive-pictures)\n");
  // A pdflatex, and a kpsewhich that finds no pgfplots.sty.
  const auto script = [&](const std::string& name, const std::string& body) {
    const std::string path = scratch.write("bin/" + name, "#!/bin/sh\n" + body);
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  };
  script("pdflatex", "exit 0\n");
  script("kpsewhich", "exit 1\n");
  CHECK(report(bin.string()) == 2);
  CHECK(read_text(err) == "eomgen: report: the LaTeX package pgfplots is not installed (on Debian: apt-get install texlive-pictures)\n");
  // A pdflatex that stops on an error: its first line and the source line, nothing written.
  script("kpsewhich", "exit 0\n");
  script("pdflatex", "printf 'This is pdfTeX\\n! Undefined control sequence.\\nl.42 \\\\foo\\n! Emergency stop.\\n' > report.log\nexit 1\n");
  CHECK(report(bin.string()) == 2);
  CHECK(read_text(err) == "eomgen: report: pdflatex: Undefined control sequence. (report.tex line 42)\n");
  CHECK(!std::filesystem::exists(out));
  CHECK(entries(tmp).empty());

  // A pdflatex that hangs, with a child of its own: both stopped at --pdflatex-timeout, one line
  // naming what timed out, nothing written.
  const std::string pid_file = (scratch.dir / "child.pid").string();
  script("pdflatex", "PATH=/usr/bin:/bin\nsleep 60 &\necho $! > '" + pid_file + "'\nsleep 60\n");
  const auto started = std::chrono::steady_clock::now();
  CHECK(run("PATH='" + bin.string() + "' TMPDIR='" + tmp.string() + "' " + cli + " report robots/planar_2r.yaml -o '" + out +
            "' --pdflatex-timeout 0.5 2>'" + err + "'") == 2);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  CHECK(seconds < 20);
  CHECK(read_text(err) == "eomgen: report: pdflatex: did not finish within 0.5 s (--pdflatex-timeout); stopped it\n");
  CHECK(!std::filesystem::exists(out));
  CHECK(entries(tmp).empty());
  // The script's own child is gone too (or a zombie its new parent has yet to reap).
  const std::string child = read_text(pid_file);
  REQUIRE(!child.empty());
  const auto alive = [&] {
    std::ifstream stat("/proc/" + std::to_string(std::stoi(child)) + "/stat");
    std::string pid, name, state;
    if (!(stat >> pid >> name >> state)) return false;
    return state != "Z" && state != "X";
  };
  for (int k = 0; k < 100 && alive(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(!alive());
  // The option itself: a positive number of seconds.
  CHECK(run(cli + " report robots/planar_2r.yaml -o '" + out + "' --pdflatex-timeout 0 2>'" + err + "'") == 2);
  CHECK(read_text(err) == "eomgen: --pdflatex-timeout: expected a positive number of seconds, found 0\n");
  CHECK(!std::filesystem::exists(out));
}

// ---- The hand-in's parts: the title block, names and units, the DH table, limits, the summary ----

namespace {

/// The report's LaTeX source through the command line (--latex), `arguments` after the robot.
std::string report_source(const eomgen::testing::Scratch& scratch, const std::string& robot, const std::string& arguments,
                          const std::string& environment = "") {
  const std::string tex = (scratch.dir / "r.tex").string();
  REQUIRE(run(environment + " " + cli + " report " + robot + " " + arguments + " --quiet --latex -o '" + tex + "'") == 0);
  return read_text(tex);
}

/// A 2R with parameters named as people name them, one of them given its own LaTeX.
const char* const named_2r = R"(name: named_2r
parameters:
  m1: {value: 1.0, unit: kg}
  m2: {value: 1.0, unit: kg}
  L1: {value: 1.0, unit: m}
  lc1: {value: 0.5, unit: m, description: distance to the centre of mass of link 1}
  lc2: {value: 0.5, unit: m, latex: '\ell_{c,2}'}
  I_zz2: {value: 0.1, unit: kg*m^2}
  g: {value: 9.81, unit: m/s^2}
gravity: [0, -g, 0]
kinematics: frames
joints:
  - name: joint1
    type: revolute
    coordinate: theta1
    origin: {xyz: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link1, mass: m1, com: [lc1, 0, 0], inertia: point}
  - name: joint2
    type: revolute
    coordinate: theta2
    origin: {xyz: [L1, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link2, mass: m2, com: [lc2, 0, 0], inertia: {ixx: 0, iyy: 0, izz: I_zz2}}
)";

}  // namespace

TEST_CASE("report: parameters are typeset by the structure of their names") {
  using eomgen::model::symbol_latex;
  CHECK(symbol_latex("m1") == "m_{1}");
  CHECK(symbol_latex("L1") == "L_{1}");
  CHECK(symbol_latex("L_1") == "L_{1}");
  CHECK(symbol_latex("lc1") == "l_{c1}");
  CHECK(symbol_latex("I_zz2") == "I_{zz,2}");
  CHECK(symbol_latex("I_zz_2") == "I_{zz,2}");
  CHECK(symbol_latex("Izz2") == "I_{zz,2}");
  CHECK(symbol_latex("theta2") == "\\theta_{2}");
  CHECK(symbol_latex("phi") == "\\phi");
  CHECK(symbol_latex("m_cyl") == "m_{\\mathrm{cyl}}");
  CHECK(symbol_latex("mass") == "\\mathrm{mass}");
  CHECK(symbol_latex("g") == "g");
  CHECK(symbol_latex("lx") == "l_{x}");
  // In the report's tables and equations, the same names.
  const eomgen::model::Model model = eomgen::description::parse_yaml(named_2r, "named_2r.yaml");
  eomgen::emit::ReportOptions options;
  options.duration = 0.1;
  const std::string tex = eomgen::emit::report_latex(model, options);
  for (const char* name : {"l_{c1}", "I_{zz,2}", "m_{1}", "L_{1}", "\\ell_{c,2}"}) {
    CAPTURE(name);
    CHECK(contains(tex, name));
  }
  CHECK(!contains(tex, "lc_{1}"));
  CHECK(!contains(tex, "I_zz"));
}

TEST_CASE("report: a parameter's latex: field names it in LaTeX, and LaTeX that cannot be a symbol is refused") {
  const eomgen::model::Model model = eomgen::description::parse_yaml(named_2r, "named_2r.yaml");
  CHECK(model.parameter("lc2")->symbol.get_TeX_name() == "\\ell_{c,2}");
  CHECK(model.parameter("lc1")->symbol.get_TeX_name() == "l_{c1}");
  const auto refused = [](const std::string& latex, const std::string& fragment) {
    CAPTURE(latex);
    std::string yaml = named_2r;
    const std::string old = "latex: '\\ell_{c,2}'";
    yaml.replace(yaml.find(old), old.size(), "latex: '" + latex + "'");
    try {
      eomgen::description::parse_yaml(yaml, "bad.yaml");
      FAIL_CHECK("accepted latex: " << latex);
    } catch (const eomgen::DescriptionError& e) {
      const std::string message = e.what();
      CAPTURE(message);
      CHECK(message.rfind("bad.yaml:7:", 0) == 0);
      CHECK(contains(message, "parameters.lc2.latex: "));
      CHECK(contains(message, fragment));
    }
  };
  // convert keeps it.
  {
    const eomgen::testing::Scratch scratch;
    const std::string in = scratch.write("named_2r.yaml", named_2r), out = (scratch.dir / "converted.yaml").string();
    REQUIRE(run(cli + " convert '" + in + "' -o '" + out + "'") == 0);
    const eomgen::model::Model back = eomgen::description::load(out);
    CHECK(back.parameter("lc2")->symbol.get_TeX_name() == "\\ell_{c,2}");
    CHECK(back.parameter("lc1")->symbol.get_TeX_name() == "l_{c1}");
    CHECK(!contains(read_text(out), "latex: 'l_{c1}'"));  // a name's own LaTeX is not written out
  }
  refused("\\input{secret}", "\\input is not allowed");
  refused("x_{1", "'{' is not closed");
  refused("x}", "'}' closes no '{'");
  refused("$x$", "'$' cannot appear");
  refused(" ", "found nothing");
}

TEST_CASE("report: units typeset upright, powers raised") {
  using eomgen::emit::unit_math;
  CHECK(unit_math("m/s^2") == "\\mathrm{m}/\\mathrm{s}^{2}");
  CHECK(unit_math("kg*m^2") == "\\mathrm{kg}\\,\\mathrm{m}^{2}");
  CHECK(unit_math("kg m^2") == "\\mathrm{kg}\\,\\mathrm{m}^{2}");
  CHECK(unit_math("N m s/rad") == "\\mathrm{N}\\,\\mathrm{m}\\,\\mathrm{s}/\\mathrm{rad}");
  CHECK(unit_math("m s^-1") == "\\mathrm{m}\\,\\mathrm{s}^{-1}");
  CHECK(unit_math("kg.m2") == "\\mathrm{kg}\\,\\mathrm{m}^{2}");
  CHECK(unit_math("m / s") == "\\mathrm{m}/\\mathrm{s}");
  CHECK(unit_math("kg") == "\\mathrm{kg}");
  CHECK(unit_math("1/s").empty());  // not a product of names: set as text
  CHECK(unit_math("m^").empty());
  CHECK(unit_math("").empty());
  const eomgen::testing::Scratch scratch;
  const std::string tex = report_source(scratch, "robots/planar_2r.yaml", "--duration 0.1");
  CHECK(contains(tex, "$\\mathrm{m}/\\mathrm{s}^{2}$"));
  CHECK(!contains(tex, "m/s^2"));
  CHECK(!contains(tex, "m/\\allowbreak{}s\\^{}2"));
}

TEST_CASE("report: the title block from --title, --author, --course and --date, and no folder of the description") {
  const eomgen::testing::Scratch scratch;
  const std::string robot = std::string(EOMGEN_SOURCE_DIR) + "/robots/planar_2r.yaml";
  const std::string tex = report_source(scratch, "'" + robot + "'",
                                        "--title 'Homework 3: a planar arm' --author 'Ada Müller' --course 'ME 599 Robot Dynamics' "
                                        "--date '2 March 2027' --duration 0.1");
  CHECK(contains(tex, "{\\LARGE\\bfseries Homework 3: a planar arm}"));
  CHECK(contains(tex, "{\\large Ada Müller}\\par"));
  CHECK(contains(tex, "ME 599 Robot Dynamics\\par"));
  CHECK(contains(tex, "2 March 2027\\par"));
  // The description by its file name: no folder anywhere.
  CHECK(contains(tex, "eomgen report planar\\_\\allowbreak{}2r.yaml"));
  CHECK(!contains(tex, EOMGEN_SOURCE_DIR));
  CHECK(!contains(tex, "/\\allowbreak{}robots"));
  // The defaults: the robot's name, today's date (SOURCE_DATE_EPOCH's when set), no author.
  const std::string defaults = report_source(scratch, "robots/planar_2r.yaml", "--duration 0.1", "SOURCE_DATE_EPOCH=31536000");
  CHECK(contains(defaults, "{\\LARGE\\bfseries planar\\_\\allowbreak{}2r: equations of motion}"));
  CHECK(contains(defaults, "1 January 1971\\par"));
  CHECK(!contains(defaults, "\\large "));
  CHECK(!contains(defaults, "robots/"));
  // --date '': no date.
  const std::string undated = report_source(scratch, "robots/planar_2r.yaml", "--date '' --duration 0.1", "SOURCE_DATE_EPOCH=31536000");
  CHECK(!contains(undated, "1971"));
  // The PDF: its text names the file, not the folder.
  REQUIRE(run(cli + " report '" + robot + "' --author 'Ada Müller' --duration 0.1 --quiet -o '" + (scratch.dir / "r.pdf").string() + "'") == 0);
  REQUIRE(run("pdftotext '" + (scratch.dir / "r.pdf").string() + "' '" + (scratch.dir / "r.txt").string() + "'") == 0);
  const std::string text = read_text(scratch.dir / "r.txt");
  CHECK(contains(text, "Ada M"));  // ü may come out decomposed
  CHECK(contains(text, "2r.yaml"));   // OT1's underscore is a rule, not a character
  CHECK(!contains(text, EOMGEN_SOURCE_DIR));
}

TEST_CASE("report: bad --title, --author, --course and --date values are one line each, nothing written") {
  const eomgen::testing::Scratch scratch;
  const std::string out = (scratch.dir / "r.pdf").string(), err = (scratch.dir / "err").string();
  const auto refused = [&](const std::string& arguments, const std::string& message) {
    CAPTURE(arguments);
    CHECK(run(cli + " report robots/planar_2r.yaml -o '" + out + "' " + arguments + " 2>'" + err + "'") == 2);
    CHECK(read_text(err) == message);
    CHECK(!std::filesystem::exists(out));
  };
  refused("--title ''", "eomgen: --title: expected a title, found nothing (leave --title out for the robot's name)\n");
  refused("--author \"$(printf 'Ada\\nLovelace')\"", "eomgen: --author: expected one line of text, found a line break\n");
  refused("--course \"$(printf 'ME\\001')\"", "eomgen: --course: expected text, found a control character\n");
  refused("--date \"$(printf '%0201d' 0)\"", "eomgen: --date: expected at most 200 characters, found 201\n");
}

TEST_CASE("report: a DH description's table of a, alpha, d, theta; none for the frames form") {
  const eomgen::testing::Scratch scratch;
  const std::string puma = report_source(scratch, "robots/puma560.yaml", "--duration 0.01");
  CHECK(contains(puma, "\\subsection*{Denavit--Hartenberg parameters}"));
  CHECK(contains(puma, "the standard convention"));
  // The PUMA's second row: a = 0.4318, alpha = 0, d = 0, theta = theta2.
  CHECK(contains(puma, "2 & joint2 & $0.4318$ & $0$ & $0$ & $q_{2}$ \\\\"));
  CHECK(contains(puma, "1 & joint1 & $0$ & $\\frac{\\pi}{2}$ & $0$ & $q_{1}$ \\\\"));
  const std::string planar = report_source(scratch, "robots/planar_2r.yaml", "--duration 0.01");
  CHECK(!contains(planar, "Denavit"));
}

TEST_CASE("report: the free swing stops where a joint reaches its limit, and the report says which and when") {
  eomgen::model::Model model = eomgen::testing::load_robot("planar_2r");
  model.joints[0].limits.lower = GiNaC::numeric(1, 5);  // theta1 falls from 0.5 rad: it reaches 0.2 rad
  eomgen::emit::ReportOptions options;
  options.duration = 3;
  const eomgen::emit::FreeSwing swing = eomgen::emit::simulate_free_swing(model, options);
  REQUIRE(swing.limit_joint == 0);
  CHECK(!swing.limit_upper);
  CHECK(swing.limit_value == doctest::Approx(0.2).epsilon(1e-12));
  CHECK(swing.limit_time > 0.1);
  CHECK(swing.limit_time < 1);
  CHECK(swing.t.back() == doctest::Approx(swing.limit_time).epsilon(1e-12));
  CHECK(std::abs(swing.q.back()[0] - 0.2) < 1e-6);  // at the limit, bisected to it
  CHECK(swing.relative_drift < 1e-8);
  const std::string tex = eomgen::emit::report_latex(model, options);
  CHECK(contains(tex, "\\textbf{The swing stops at a joint limit:} joint 1 (joint1, $\\theta_{1}$) reaches its lower limit"));
  CHECK(contains(tex, "% eomgen: joint 1 reached its lower limit at t = "));
  // Without the limit it swings the whole duration.
  const eomgen::emit::FreeSwing free = eomgen::emit::simulate_free_swing(eomgen::testing::load_robot("planar_2r"), options);
  CHECK(free.limit_joint == -1);
  CHECK(free.t.back() == doctest::Approx(3.0).epsilon(1e-12));
  // A start outside a limit: said so, and not stopped by it.
  options.q0 = {0.1, 0.5};
  const eomgen::emit::FreeSwing outside = eomgen::emit::simulate_free_swing(model, options);
  CHECK(outside.outside_at_start == std::vector<int>{0});
  CHECK(outside.limit_joint == -1);
  // The PUMA 560's swing, which ran joint 3 through its limits, stops at one.
  const eomgen::emit::FreeSwing puma = eomgen::emit::simulate_free_swing(eomgen::testing::load_robot("puma560"), eomgen::emit::ReportOptions{});
  CHECK(puma.limit_joint >= 0);
  for (const Eigen::VectorXd& q : puma.q) CHECK(q.cwiseAbs().maxCoeff() < 5);
}

TEST_CASE("report: above four joints a summary of the structured form, every intermediate with --full") {
  const eomgen::testing::Scratch scratch;
  const std::string summary = report_source(scratch, "robots/puma560.yaml", "");
  CHECK(contains(summary, "intermediate quantities, too many to read"));
  CHECK(contains(summary, "\\mathbf{M}(\\mathbf{q}_0) = "));
  const std::string full = report_source(scratch, "robots/puma560.yaml", "--full");
  CHECK(full.size() > 3 * summary.size());
  CHECK(contains(full, "-{}-{}full"));  // the command line in the subtitle
  if (!eomgen::testing::external_programs) return;  // pdflatex
  const std::string pdf = (scratch.dir / "r.pdf").string();
  REQUIRE(run(cli + " report robots/puma560.yaml --quiet -o '" + pdf + "'") == 0);
  const int short_pages = pages(scratch, pdf);
  REQUIRE(run(cli + " report robots/puma560.yaml --full --quiet -o '" + pdf + "'") == 0);
  const int long_pages = pages(scratch, pdf);
  MESSAGE("PUMA 560: " << short_pages << " pages summarized, " << long_pages << " with --full");
  CHECK(short_pages <= 10);
  CHECK(long_pages >= short_pages + 8);
}

namespace {

/// The number of times `part` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++count;
  return count;
}

}  // namespace

TEST_CASE("report: M, c and g once each: the derivation's last step states the form, the matrices follow") {
  const eomgen::testing::Scratch scratch;
  const std::string planar = report_source(scratch, "robots/planar_2r.yaml", "--duration 0.1");
  CHECK(occurrences(planar, "\\mathbf{M}(\\boldsymbol{\\theta}) = \\begin") == 1);
  CHECK(occurrences(planar, "\\mathbf{g}(\\boldsymbol{\\theta}) = \\begin") == 1);
  CHECK(occurrences(planar, "\\mathbf{c}(\\boldsymbol{\\theta}, \\dot{\\boldsymbol{\\theta}}) = \\begin") == 1);
  CHECK(occurrences(planar, "M_{11} &=") == 0);  // the derivation lists no entries
  CHECK(contains(planar, "{5. Gathered into the textbook form}"));
  const std::string elbow = report_source(scratch, "robots/elbow_3r.yaml", "--duration 0.1");
  for (const char* entry : {"M_{11} &=", "M_{23} &=", "c_{1} &=", "\\mathbf{g}(\\boldsymbol{\\theta}) = \\begin"}) {
    CAPTURE(entry);
    CHECK(occurrences(elbow, entry) == 1);
  }
  CHECK(occurrences(elbow, "g_{2} &=") == 0);
}

TEST_CASE("report: the sketch labels each joint's coordinate, each link's length and mass, none over another") {
  const eomgen::testing::Scratch scratch;
  struct Expected {
    const char* robot;
    std::vector<std::string> labels;
  };
  for (const Expected& e : {Expected{"planar_2r", {"$\\theta_{1}$", "$\\theta_{2}$", "$L_{1}$", "$L_{2}$", "$m_{1}$", "$m_{2}$"}},
                            Expected{"elbow_3r", {"$\\theta_{1}$", "$\\theta_{3}$", "$L_{1}$", "$L_{3}$", "$m_{1}$", "$m_{3}$"}},
                            Expected{"puma560", {"$q_{4}, q_{5}, q_{6}$", "$L_{3}$", "$m_{6}$", "tip"}}}) {
    CAPTURE(e.robot);
    const std::string tex = report_source(scratch, std::string("robots/") + e.robot + ".yaml", "--duration 0.01");
    // The labels: \node[tag] at (x,y) {text};
    struct Label {
      double x, y;
      std::string text;
    };
    std::vector<Label> labels;
    const std::regex node("\\\\node\\[tag\\] at \\(([-0-9.]+),([-0-9.]+)\\) \\{(.*)\\};");
    for (std::sregex_iterator it(tex.begin(), tex.end(), node), end; it != end; ++it)
      labels.push_back({std::stod((*it)[1]), std::stod((*it)[2]), (*it)[3]});
    for (const std::string& want : e.labels) {
      CAPTURE(want);
      CHECK(std::any_of(labels.begin(), labels.end(), [&](const Label& l) { return l.text == want; }));
    }
    // Apart: a line's height vertically, or half of both widths (0.12 cm a visible character, at
    // least) horizontally.
    const auto width = [](const std::string& t) {  // a command one character, braces and $ _ ^ none
      const std::string bare = std::regex_replace(std::regex_replace(t, std::regex("\\\\[a-zA-Z]+"), "x"), std::regex("[${}_^]"), "");
      return 0.13 * static_cast<double>(bare.size());
    };
    for (std::size_t a = 0; a < labels.size(); ++a)
      for (std::size_t b = a + 1; b < labels.size(); ++b) {
        CAPTURE(labels[a].text);
        CAPTURE(labels[b].text);
        const double dx = std::abs(labels[a].x - labels[b].x), dy = std::abs(labels[a].y - labels[b].y);
        CHECK((dy >= 0.26 || dx >= (width(labels[a].text) + width(labels[b].text)) / 2));
      }
  }
}

// ---- The page of --html, in a real browser ----

namespace {

/// One run of headless Chromium on `page` at URL fragment `fragment` with `arguments` (--dump-dom,
/// --screenshot=...), held to 60 s, its profile in the scratch directory; its exit status. The
/// virtual time budget lets the page's script run to its end before the DOM is dumped.
int chromium(const eomgen::testing::Scratch& scratch, const std::string& page, const std::string& fragment,
             const std::string& arguments, const std::string& output) {
  return run("timeout 60 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir='" +
             (scratch.dir / "profile").string() + "' --virtual-time-budget=2000 --window-size=1280,900 " + arguments +
             " 'file://" + page + fragment + "' >'" + output + "' 2>/dev/null");
}

/// The page's DOM after its script ran, at URL fragment `fragment` (#t=0.25).
std::string page_dom(const eomgen::testing::Scratch& scratch, const std::string& page, const std::string& fragment) {
  const std::string dom = (scratch.dir / "dom.html").string();
  REQUIRE(chromium(scratch, page, fragment, "--dump-dom", dom) == 0);
  return read_text(dom);
}

/// The value of attribute `name` of the element with id `id` in `dom`; REQUIREd to be there.
std::string attribute(const std::string& dom, const std::string& id, const std::string& name) {
  std::smatch tag;
  CAPTURE(id);
  CAPTURE(name);
  REQUIRE(std::regex_search(dom, tag, std::regex("<[a-z]+ [^>]*id=\"" + id + "\"[^>]*>")));
  const std::string element = tag.str();
  std::smatch value;
  REQUIRE(std::regex_search(element, value, std::regex(" " + name + "=\"([^\"]*)\"")));
  return value[1];
}

/// The body's attribute `name` in `dom`.
std::string body_attribute(const std::string& dom, const std::string& name) {
  std::smatch tag, value;
  REQUIRE(std::regex_search(dom, tag, std::regex("<body[^>]*>")));
  const std::string element = tag.str();
  CAPTURE(element);
  REQUIRE(std::regex_search(element, value, std::regex(" " + name + "=\"([^\"]*)\"")));
  return value[1];
}

/// The frame the page shows at time t: the nearest, the earlier of two as near.
std::size_t frame_at(const std::vector<double>& times, double t) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < times.size(); ++k)
    if (std::abs(times[k] - t) < std::abs(times[best] - t)) best = k;
  return best;
}

}  // namespace

TEST_CASE("report: --html writes a page that plays the swing in a browser, the arm where the simulation puts it" * eomgen::testing::external_programs_only) {
  // Chromium is part of the test's tools (scripts/install-deps.sh test): without it this fails.
  REQUIRE_MESSAGE(run("command -v chromium >/dev/null 2>&1") == 0, "chromium is not on PATH: scripts/install-deps.sh test installs it");
  const eomgen::testing::Scratch scratch;
  for (const std::string name : {"planar_2r", "elbow_3r"}) {
    CAPTURE(name);
    const std::string page = (scratch.dir / (name + ".html")).string();
    REQUIRE(run(cli + " report robots/" + name + ".yaml --html '" + page + "' --quiet") == 0);
    const std::string html = read_text(page);
    // Self-contained: nothing fetched from anywhere (the one address is SVG's namespace, a name).
    CHECK(!contains(std::regex_replace(html, std::regex("'http://www\\.w3\\.org/2000/svg'"), ""), "http"));
    for (const char* fetch : {"src=", "href=", "<link", "url(", "@import", "fetch(", "XMLHttpRequest", "//cdn"}) CHECK(!contains(html, fetch));
    // The frames the page plays, from the report's own code, and the swing they come from.
    const eomgen::model::Model model = eomgen::testing::load_robot(name);
    const eomgen::emit::SwingFrames frames = eomgen::emit::swing_frames(model, eomgen::emit::ReportOptions{});
    REQUIRE(frames.swing);
    REQUIRE(frames.t.size() > 100);
    CHECK(frames.t.size() <= eomgen::emit::max_page_frames);
    CHECK(frames.t.back() == doctest::Approx(frames.swing->t.back()).epsilon(1e-12));
    const int n = model.dof();
    double size = 0;
    for (const auto& joints : frames.joints)
      for (const Eigen::Vector2d& p : joints) size = std::max(size, p.norm());
    REQUIRE(size > 0);

    std::vector<std::vector<Eigen::Vector2d>> drawn;
    std::vector<std::string> screenshots;
    for (const double t : {0.25, 1.1}) {
      CAPTURE(t);
      const std::string fragment = fmt::format("#t={}", t);
      const std::string dom = page_dom(scratch, page, fragment);
      CHECK(body_attribute(dom, "data-ready") == "1");  // the script ran to its end
      CHECK(body_attribute(dom, "data-errors") == "0");
      const std::size_t k = frame_at(frames.t, t);
      CHECK(attribute(dom, "arm", "data-frame") == std::to_string(k));
      CHECK(std::stod(body_attribute(dom, "data-time")) == doctest::Approx(frames.t[k]).epsilon(1e-12));
      CHECK(std::abs(frames.t[k] - t) < 0.02);
      // Each joint drawn where the frame has it (the page keeps 6 significant digits).
      drawn.emplace_back();
      for (int i = 0; i < n; ++i) {
        CAPTURE(i);
        const Eigen::Vector2d p(std::stod(attribute(dom, "joint-" + std::to_string(i + 1), "cx")),
                                std::stod(attribute(dom, "joint-" + std::to_string(i + 1), "cy")));
        drawn.back().push_back(p);
        CHECK((p - frames.joints[k][static_cast<std::size_t>(i)]).norm() < 1e-5 * size);
      }
      // The 2R in its x-y plane: joint 2 at L1 (cos theta1, sin theta1), theta1 the swing's at that time.
      if (name == "planar_2r") {
        CHECK(frames.view == "the x-y plane, in which the chain lies");
        const double theta1 = frames.q[k][0];
        CHECK(std::abs(drawn.back()[1].x() - std::cos(theta1)) < 1e-5);
        CHECK(std::abs(drawn.back()[1].y() - std::sin(theta1)) < 1e-5);
        const Eigen::Vector2d tip(std::stod(attribute(dom, "tip-1", "cx")), std::stod(attribute(dom, "tip-1", "cy")));
        const double theta12 = theta1 + frames.q[k][1];
        CHECK((tip - Eigen::Vector2d(std::cos(theta1) + std::cos(theta12), std::sin(theta1) + std::sin(theta12))).norm() < 1e-5);
      }
      // The link lines end at the joints they join.
      CHECK(std::abs(std::stod(attribute(dom, "link-" + std::to_string(n - 1), "x2")) - drawn.back()[static_cast<std::size_t>(n - 1)].x()) <
            1e-9);
      CHECK(attribute(dom, "clock", "for") == "time");
      CHECK(contains(dom, fmt::format("t = {:.3f} s", frames.t[k])));
      const std::string png = (scratch.dir / fmt::format("{}_{}.png", name, screenshots.size())).string();
      CHECK(chromium(scratch, page, fragment, "--screenshot='" + png + "'", (scratch.dir / "screenshot.log").string()) == 0);
      const std::string bytes = read_text(png);
      CHECK(bytes.size() > 10000);
      CHECK(bytes.rfind("\x89PNG", 0) == 0);
      screenshots.push_back(bytes);
      if (const char* keep = std::getenv("EOMGEN_KEEP_SCREENSHOTS"))  // to look at them
        std::filesystem::copy_file(png, std::filesystem::path(keep) / std::filesystem::path(png).filename(),
                                   std::filesystem::copy_options::overwrite_existing);
    }
    // The arm moved between the two times, and the screenshots show it.
    double moved = 0;
    for (int i = 0; i < n; ++i) moved = std::max(moved, (drawn[0][static_cast<std::size_t>(i)] - drawn[1][static_cast<std::size_t>(i)]).norm());
    CHECK(moved > 0.01 * size);
    REQUIRE(screenshots.size() == 2);
    CHECK(screenshots[0] != screenshots[1]);
  }
}

TEST_CASE("report: the page shows hostile names as text, and its script runs without errors" * eomgen::testing::external_programs_only) {
  REQUIRE_MESSAGE(run("command -v chromium >/dev/null 2>&1") == 0, "chromium is not on PATH: scripts/install-deps.sh test installs it");
  const eomgen::testing::Scratch scratch;
  std::string yaml = named_2r;
  const std::string script = "</script><script>alert(1)</script>", quotes = "\"'&<>", comment = "<!-- x --> ]]>";
  yaml = std::regex_replace(yaml, std::regex("name: joint1"), "name: '" + script + "'");
  yaml = std::regex_replace(yaml, std::regex("name: joint2"), "name: '" + std::regex_replace(quotes, std::regex("'"), "''") + "'");
  yaml = std::regex_replace(yaml, std::regex("name: named_2r\n"), "name: named_2r\ndescription: '" + comment + " " + script + "'\n");
  yaml += "tip: {name: '<img src=x onerror=alert(1)>', xyz: [0.5, 0, 0]}\n";
  const std::string robot = scratch.write("hostile.yaml", yaml);
  const std::string page = (scratch.dir / "hostile.html").string();
  REQUIRE(run(cli + " report '" + robot + "' --html '" + page + "' --title '</title><script>alert(2)</script>' --quiet 2>/dev/null") == 0);
  const std::string html = read_text(page);
  // Our two scripts (the data and the player), none of the description's.
  const auto occurrences = [&](const std::string& part) {
    std::size_t count = 0;
    for (std::size_t at = html.find(part); at != std::string::npos; at = html.find(part, at + 1)) ++count;
    return count;
  };
  CHECK(occurrences("<script") == 2);
  CHECK(occurrences("</script>") == 2);
  CHECK(occurrences("<!--") == 1);  // the page's own comment at its top
  CHECK(!contains(html, "<img"));
  CHECK(!contains(html, "alert(1)</"));
  CHECK(contains(html, "&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt;"));
  CHECK(contains(html, "&quot;&#39;&amp;&lt;&gt;"));
  CHECK(contains(html, "&lt;/title&gt;&lt;script&gt;alert(2)&lt;/script&gt;"));
  // In the browser: the script ran to its end without an error, and the names are text.
  const std::string dom = page_dom(scratch, page, "#t=0.5");
  CHECK(body_attribute(dom, "data-ready") == "1");
  CHECK(body_attribute(dom, "data-errors") == "0");
  CHECK(!contains(dom, "<img"));
  CHECK(contains(dom, "&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt;"));
  // Without a time in the address the swing plays from its start.
  const std::string playing = page_dom(scratch, page, "");
  CHECK(body_attribute(playing, "data-ready") == "1");
  CHECK(body_attribute(playing, "data-errors") == "0");
  CHECK(contains(playing, "aria-label=\"play or pause the swing\">Pause</button>"));
  // The error count is no formality: a page whose frames do not parse counts its error, says so
  // on the page, and is not ready.
  const std::string broken = scratch.write("broken.html", std::regex_replace(html, std::regex("\"t\":\\[0,"), "\"t\":[x,"));
  REQUIRE(read_text(broken) != html);
  const std::string failed = page_dom(scratch, broken, "#t=0.5");
  CHECK(body_attribute(failed, "data-errors") == "1");
  CHECK(body_attribute(failed, "data-ready") == "0");
  CHECK(contains(failed, "The player stopped on an error: "));
}

TEST_CASE("report: --html alone or beside -o, and bad input refused with one line and nothing written") {
  const eomgen::testing::Scratch scratch;
  const std::string page = (scratch.dir / "r.html").string(), tex = (scratch.dir / "r.tex").string(), err = (scratch.dir / "err").string();
  // Both from one run: the page and the LaTeX source.
  REQUIRE(run(cli + " report robots/planar_2r.yaml -o '" + tex + "' --html '" + page + "' --quiet") == 0);
  CHECK(read_text(page).rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(contains(read_text(tex), "\\section{A free swing}"));
  // The same options give the same page.
  const std::string first = read_text(page);
  REQUIRE(run(cli + " report robots/planar_2r.yaml --html '" + page + "' --quiet") == 0);
  CHECK(read_text(page) == first);
  std::filesystem::remove(page);
  std::filesystem::remove(tex);
  const auto refused = [&](const std::string& arguments, const std::string& message) {
    CAPTURE(arguments);
    CHECK(run(cli + " report robots/planar_2r.yaml " + arguments + " 2>'" + err + "'") == 2);
    CHECK(read_text(err) == message);
    CHECK(entries(scratch.dir) == std::vector<std::string>{"err"});
  };
  refused("", "eomgen: report: expected -o FILE.pdf, --html FILE.html or both, found neither\n");
  refused("--html ''", "eomgen: --html: expected a file name, found ''\n");
  refused("--html '" + page + "' --latex", "eomgen: --latex: applies to -o (the PDF's LaTeX source)\n");
  refused("--html '" + page + "' -o '" + page + "'", "eomgen: --html: names the file -o writes (" + page + "); give each its own\n");
  refused("--html '" + page + "' --q0 0.1", "eomgen: --q0: expected 2 values (one per joint of planar_2r), found 1\n");
  refused("--html '" + page + "' --duration 0", "eomgen: --duration: expected a positive number of seconds, found 0\n");
  // A directory where the page would go: refused, nothing else written.
  std::filesystem::create_directory(scratch.dir / "dir.html");
  CHECK(run(cli + " report robots/planar_2r.yaml --html '" + (scratch.dir / "dir.html").string() + "' --quiet 2>'" + err + "'") != 0);
  CHECK(contains(read_text(err), "dir.html"));
  CHECK(std::filesystem::is_empty(scratch.dir / "dir.html"));
  // A floating base is not simulated: the page draws it at q0 and says why, and its player
  // takes the one frame.
  REQUIRE(run(cli + " report robots/ur5_floating.yaml --html '" + page + "' --quiet") == 0);
  const std::string floating = read_text(page);
  CHECK(contains(floating, "Not simulated: a floating base falls freely"));
  CHECK(contains(floating, "structured form"));
  if (!eomgen::testing::external_programs) return;  // Chromium
  REQUIRE_MESSAGE(run("command -v chromium >/dev/null 2>&1") == 0, "chromium is not on PATH: scripts/install-deps.sh test installs it");
  const std::string dom = page_dom(scratch, page, "");
  CHECK(body_attribute(dom, "data-ready") == "1");
  CHECK(body_attribute(dom, "data-errors") == "0");
  CHECK(attribute(dom, "arm", "data-frame") == "0");
}
