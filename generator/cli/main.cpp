// The eomgen command line: a thin layer over eomgen_core. Bad input (an eomgen::Error, a usage
// error) is one line on stderr and exit status 2; anything else that escapes is a bug in eomgen,
// reported as such with status 70. Output files are written atomically (output.hpp), and
// stdout is checked.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <set>

#include "cli/identify.hpp"
#include "cli/output.hpp"
#include "cli/pdflatex.hpp"
#include "description/input_file.hpp"
#include "description/load.hpp"
#include "description/names.hpp"
#include "description/yaml_description.hpp"
#include "emit/yaml_writer.hpp"
#include "emit/check.hpp"
#include "emit/cpp/backend.hpp"
#include "emit/derivation.hpp"
#include "emit/backend.hpp"
#include "emit/newton_euler_print.hpp"
#include "emit/print.hpp"
#include "emit/report.hpp"
#include "error.hpp"
#include "info.hpp"
#include "symbolic/verify.hpp"
#include "description/mjcf_oracle.hpp"
#include "emit/escape.hpp"

#ifndef EOMGEN_VERSION
#define EOMGEN_VERSION "unknown"
#endif

namespace {

/// The stage of a long run on one line of stderr, once the run has taken a second; nothing when
/// stderr is not a terminal or with --quiet.
class Progress {
 public:
  Progress(std::string command, bool quiet) : command_(std::move(command)), enabled_(!quiet && isatty(STDERR_FILENO)) {}
  ~Progress() { clear(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// The callback for a stage; empty when progress is not shown.
  std::function<void(const std::string&)> callback() {
    if (!enabled_) return {};
    return [this](const std::string& stage) {
      if (std::chrono::steady_clock::now() - start_ < std::chrono::seconds(1)) return;
      std::cerr << "\r\033[K" << command_ << ": " << stage << std::flush;
      shown_ = true;
    };
  }
  void clear() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  std::string command_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// How long the closed form takes, as measured (print --closed-form, one core) on the robots of
/// robots/ and on the first n joints of robots/chain12.yaml. The time depends on the geometry as
/// much as on the joints: at five, 0.4 s for chain12's first five; at six, 0.4 s for the UR5,
/// 0.9 s for the PUMA 560, 26-28 s for chain12's first six; at seven, 36 s for chain12's first
/// seven, while the Panda's and the iiwa's had not finished after 50 s of CPU and 1-3 GB.
std::string closed_form_expected_time(int dof) {
  if (dof <= 5) return "";
  if (dof == 6) return "from a second to about half a minute";
  return "minutes to hours, and gigabytes of memory";
}

/// Above this many joints the closed form is refused unless --force.
constexpr int closed_form_refused_dof = 6;

/// Says how long the closed form will take when that is more than a few seconds, and refuses
/// it above closed_form_refused_dof joints unless `force`.
void announce_closed_form(const eomgen::model::Model& model, const std::string& command, bool force, bool quiet) {
  const int n = model.dof();
  const std::string expected = closed_form_expected_time(n);
  if (n > closed_form_refused_dof && !force)
    throw eomgen::UsageError(command + " --closed-form", model.name + " has " + std::to_string(n) +
                                                             " joints; its closed form is expected to take " + expected +
                                                             " (--force derives it anyway)");
  if (!expected.empty() && !quiet)
    std::cerr << "eomgen " << command << ": the closed form of " << n << " joints is expected to take " << expected
              << "\n";
}

/// The options of a load that change the model, as command-line words (for the banner).
std::vector<std::string> load_arguments(const eomgen::description::LoadOptions& options) {
  std::vector<std::string> out;
  if (options.tip) out.insert(out.end(), {"--tip", *options.tip});
  if (options.model) out.insert(out.end(), {"--model", *options.model});
  if (options.floating_base) out.push_back("--floating-base");
  if (options.planar_base) out.push_back("--planar-base");
  if (options.strict) out.push_back("--strict");
  if (options.repair_inertia) out.push_back("--repair-inertia");
  if (options.snap_angles) out.insert(out.end(), {"--snap-angles", eomgen::model::shortest_decimal(*options.snap_angles)});
  if (options.params) out.insert(out.end(), {"--param", *options.params});
  if (options.mimic == eomgen::description::MimicPolicy::independent) out.insert(out.end(), {"--mimic", "independent"});
  for (const std::string& a : options.xacro_args) out.insert(out.end(), {"--xacro-arg", a});
  for (const std::string& p : options.package_paths) out.insert(out.end(), {"--package-path", p});
  if (options.xacro) out.insert(out.end(), {"--xacro", *options.xacro});
  return out;
}

/// A usage error of CLI11 as one line on stderr (status 2); --help and --version print to stdout
/// (status 0).
int usage(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) {
    app.exit(e);
    eomgen::cli::flush_stdout();
    return 0;
  }
  std::string message = e.what();
  for (char& ch : message)
    if (ch == '\n') ch = ' ';
  while (!message.empty() && message.back() == ' ') message.pop_back();
  std::string help = "eomgen";
  for (const CLI::App* sub : app.get_subcommands()) help += " " + sub->get_name();
  std::cerr << "eomgen: " << message << " (" << help << " --help for usage)\n";
  return 2;
}

/// A comma-separated list of numbers (--q0 0.5,-1,2e-1); UsageError(option) for anything else.
std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value))
      throw eomgen::UsageError(option, "expected finite numbers separated by commas, found '" + item + "'");
    out.push_back(value);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

constexpr const char* tip_help =
    "URDF, SDF, MJCF: the tip links or frames (MJCF sites), comma-separated (A or A,B): model the paths from the root to "
    "them (default the whole tree)";

int run(int argc, char** argv) {
  // A test hook: an internal error before any work, so a test can see its status (70) and message.
  if (std::getenv("EOMGEN_TEST_INTERNAL_ERROR") != nullptr) throw std::logic_error("EOMGEN_TEST_INTERNAL_ERROR is set");
  CLI::App app{"eomgen: equations of motion of robot manipulators, derived from the Lagrangian"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "eomgen " EOMGEN_VERSION);
  std::string robot, output;
  std::string tip;
  bool quiet = false, force = false;

  auto* info = app.add_subcommand("info", "print the model: joints, parameters, masses, inertias, and M_{i,i-1}, A_i, G_i");
  info->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  info->add_option("--tip", tip, tip_help);

  auto* convert = app.add_subcommand("convert", "convert a description (e.g. a URDF) to eomgen's YAML (frames form)");
  convert->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  convert->add_option("-o,--output", output, "the YAML file to write")->required();
  convert->add_option("--tip", tip, tip_help);

  std::string format = "text", only;
  bool ascii = false, standalone = false, derivation = false;
  auto* print = app.add_subcommand("print", "print the closed-form equations of motion: M, c, C, g, tau, K, P");
  print->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  print->add_option("--format", format, "text, latex, markdown or json (default text)");
  print->add_option("--only", only, "a comma-separated subset of M,c,C,g,tau,K,P (default all)");
  print->add_flag("--ascii", ascii, "text: ASCII instead of Unicode");
  print->add_flag("--standalone", standalone, "latex: a complete document for pdflatex");
  bool closed_form = false, structured = false;
  print->add_flag("--closed-form", closed_form, "print the closed form also for more than 4 joints (it grows fast)");
  print->add_flag("--structured", structured,
                  "print the structured form (intermediate quantities, each once; the default above 4 joints)");
  print->add_flag("--derivation", derivation,
                  "the derivation step by step: positions, velocities, K_i, P_i, L, Lagrange's equations, M, c, g (text or latex)");
  bool base_parameters = false;
  print->add_flag("--base-parameters", base_parameters,
                  "the base parameters: the fewest combinations of the standard inertial parameters that determine tau");
  bool newton_euler = false, closed_form_matrices = false;
  std::string at_text;
  print->add_flag("--newton-euler", newton_euler,
                  "the recursive Newton-Euler algorithm step by step in the notes' twist-wrench form: T_{i,i-1}, V_i, Vdot_i, "
                  "F_i, tau_i, checked against Lagrange's tau (text, latex or markdown; up to 4 joints)");
  print->add_flag("--closed-form-matrices", closed_form_matrices,
                  "the notes' closed-form matrices W, L = (I - W)^-1, A, G and M = A^T L^T G L A, checked against M "
                  "(symbolic up to 3 joints; --at for numbers)");
  print->add_option("--at", at_text, "--closed-form-matrices at these joint values: q=Q1,Q2,... (the parameters at their defaults)");
  print->add_flag("--force", force, "--closed-form: derive it even above 6 joints (minutes to hours)");
  int digits = 0;
  print->add_option("--digits", digits,
                    "round decimals to N significant digits for reading (text, latex, markdown; a header keeps every digit)")
      ->check(CLI::Range(1, 17));
  print->add_flag("--quiet", quiet, "no expected time or progress on stderr");
  print->add_option("--tip", tip, tip_help);

  std::string q0_text;
  eomgen::emit::ReportOptions report_options;
  bool latex_source = false;
  auto* report = app.add_subcommand(
      "report", "a PDF to hand in or learn from: the robot, the derivation, M, c, C, g, tau, and a simulated free swing "
                "(--html: a page that plays the swing beside the equations)");
  report->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  report->add_option("-o,--output", output, "the PDF to write (a name ending in .tex: the LaTeX source)");
  std::string html_output;
  report->add_option("--html", html_output,
                     "an HTML page to write, with -o or without it: the free swing played beside M, c, g and tau (no network, "
                     "no other file)");
  report->add_option("--q0", q0_text,
                     "the free swing's start, one value per joint, comma-separated (rad, m; default 0.5 rad on each revolute joint)");
  report->add_option("--duration", report_options.duration, "the free swing's length in seconds (default 3)");
  report->add_option("--step", report_options.step, "the integrator's fixed step in seconds (default 0.001)");
  report->add_flag("--latex", latex_source, "write the LaTeX source instead of the PDF (pdflatex then not needed)");
  double pdflatex_timeout = eomgen::cli::default_pdflatex_timeout;
  report->add_option("--pdflatex-timeout", pdflatex_timeout,
                     "stop pdflatex after this many seconds (default 600): a report that takes longer is refused");
  report->add_flag("--quiet", quiet, "no progress on the terminal (shown for runs over a second)");
  report->add_option("--tip", tip, tip_help);
  report->add_option("--title", report_options.title, "the report's title (default: the robot's name and \"equations of motion\")");
  report->add_option("--author", report_options.author, "the author's name under the title (default: none)");
  report->add_option("--course", report_options.course, "the course under the author (default: none)");
  std::string report_date;
  report->add_option("--date", report_date, "the date under the title, as it is to be printed (default: today; '' for none)");
  report->add_flag("--full", report_options.full,
                   "above four joints: every intermediate quantity of the structured form (default: a summary)");

  int samples = 100;
  bool structured_only = false;
  auto* verify = app.add_subcommand("verify", "compare the symbolic equations with the numeric Newton-Euler reference at random states");
  verify->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  verify->add_option("--samples", samples, "how many random states (default 100)")->check(CLI::Range(1, 100000));
  auto* verify_closed = verify->add_flag("--closed-form", closed_form, "also the closed form above 4 joints (it grows fast)");
  verify->add_flag("--structured-only", structured_only, "only the structured form, whatever the number of joints")
      ->excludes(verify_closed);
  verify->add_flag("--force", force, "--closed-form: derive it even above 6 joints (minutes to hours)");
  verify->add_flag("--quiet", quiet, "no expected time or progress on stderr");
  verify->add_option("--tip", tip, tip_help);

  std::string name;
  bool stats = false;
  auto* generate = app.add_subcommand("generate", "emit the C++ header NAME.hpp: M, c, C, g, inverse and forward dynamics, energies");
  generate->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  generate->add_option("-o,--output", output, "the directory to write NAME.hpp into (created if missing)")->required();
  generate->add_option("--name", name, "the header's namespace and file name (default: the robot's name)");
  generate->add_flag("--stats", stats, "print the operation counts of each function");
  bool regressor = false;
  generate->add_flag("--regressor", regressor,
                     "also the dynamic regressor, the base regressor and the standard and base parameters (identification), "
                     "in any --lang");
  generate->add_flag("--quiet", quiet, "no progress on the terminal (shown for runs over a second)");
  std::string lang = "cpp";
  std::string languages;
  for (const eomgen::emit::Backend* b : eomgen::emit::backends()) languages += (languages.empty() ? "" : "; ") + b->name() + " (" + b->description() + ")";
  generate->add_option("--lang", lang, languages + "; all from the same routines");
  generate->add_option("--tip", tip, tip_help);
  std::string functions;
  generate->add_option("--functions", functions,
                       "only these functions of the header, comma-separated (mass_matrix,inverse_dynamics,...; default all): "
                       "a smaller header that compiles faster");

  eomgen::cli::IdentifyArguments identify_arguments;
  auto* identify = app.add_subcommand("identify", "fit the base parameters to a log of joint states and torques (least squares)");
  identify->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  identify->add_option("data", identify_arguments.data,
                       "the log: CSV with a header row, columns q1.., qd1.., qdd1.., tau1.. or q_JOINT, qd_JOINT, ...; "
                       "without qd and qdd, a column t (s) to estimate them from q")
      ->required();
  identify->add_option("--format", identify_arguments.format, "text or json (default text)")
      ->check(CLI::IsMember({"text", "json"}));
  identify->add_option("-o,--output", identify_arguments.output,
                       "write a copy of the description (YAML) with the values the log determines");
  identify->add_option("--cutoff", identify_arguments.cutoff,
                       "where the log has no qd, qdd columns: the cutoff (Hz) of the zero-phase low-pass filter of q and tau "
                       "before differentiation (default: a tenth of the sampling rate, at most 20 Hz)");
  identify->add_option("--weights", identify_arguments.weights,
                       "joint: each joint's rows weighted by 1/sigma of its residual in a first ordinary fit (default); "
                       "none: ordinary least squares")
      ->check(CLI::IsMember({"joint", "none"}));
  identify->add_option("--validate", identify_arguments.validate,
                       "FRACTION (0 to 1): fit on the log but its last FRACTION and report the torque error there, per joint; "
                       "or FILE: a second log to report it on");
  identify->add_option("--plot", identify_arguments.plot,
                       "FILE.pdf or FILE.png: measured against predicted torque, per joint, on the --validate samples (or the log)");
  identify->add_option("--friction", identify_arguments.friction_terms,
                       "fit these for every joint, comma-separated: viscous, coulomb, offset (a constant torque); "
                       "-o writes viscous and coulomb into the description")
      ->delimiter(',')
      ->check(CLI::IsMember({"viscous", "coulomb", "offset"}));
  identify->add_option("--coulomb-scale", identify_arguments.friction.coulomb_scale,
                       "Coulomb friction fitted as f_c tanh(qd / SCALE), sign(qd) smoothed near rest (rad/s or m/s; default 0.001; "
                       "0: the sign itself)")
      ->check(CLI::Range(0.0, 1e6));
  identify->add_flag("--physical", identify_arguments.physical,
                     "fit physically consistent parameters only (positive masses, inertias that satisfy the triangle inequality)");
  identify->add_option("--tip", tip, tip_help);

  eomgen::cli::ExciteArguments excite_arguments;
  auto* excite = app.add_subcommand(
      "excite", "write a trajectory for identification: Fourier series within the joint limits, optimised for the condition number");
  excite->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  excite->add_option("-o,--output", excite_arguments.output, "the CSV file to write: t, q1.., qd1.., qdd1..")->required();
  excite->add_option("--harmonics", excite_arguments.options.harmonics,
                     "harmonics per joint (default 5; at least 2, to start and end at rest)")
      ->check(CLI::Range(2, 50));
  excite->add_option("--period", excite_arguments.options.period, "the period in seconds, its inverse the base frequency (default 10)")
      ->check(CLI::Range(1e-3, 1e6));
  excite->add_option("--rate", excite_arguments.options.rate, "samples per second (default 100)")->check(CLI::Range(1e-3, 1e6));
  excite->add_option("--seed", excite_arguments.options.seed, "of the random starts: the same seed, the same trajectory (default 1)");
  std::string max_velocity, max_acceleration;
  excite->add_option("--max-velocity", max_velocity,
                     "the largest |qd| (rad/s, m/s): one value for every joint or one per joint, comma-separated; over the "
                     "description's velocity limits");
  excite->add_option("--max-acceleration", max_acceleration,
                     "the largest |qdd| (rad/s^2, m/s^2): one value for every joint or one per joint, comma-separated "
                     "(a description states none)");
  excite->add_option("--tip", tip, tip_help);

  std::string answers_file;
  std::vector<std::string> answer_options;
  bool check_ascii = false;
  auto* check = app.add_subcommand(
      "check", "compare hand-derived expressions (M11 = ..., c1 = ..., g1 = ..., K = ...) with the closed form, exactly");
  check->add_option("robot", robot, "robot description (YAML, URDF, xacro, SDF or MJCF)")->required();
  check->add_option("answers", answers_file,
                    "a file of answers, NAME = expression per line (M11, C12, c1, g1, tau1, K, P; # comments; docs/check.md)");
  check->add_option("--expr", answer_options, "one answer, 'NAME = expression' (repeatable; with or without the file)")
      ->allow_extra_args(false);
  check->add_flag("--ascii", check_ascii, "the expressions printed in ASCII (print --ascii's names) instead of Unicode");
  check->add_option("--tip", tip, tip_help);

  // How descriptions are loaded, on every subcommand.
  eomgen::description::LoadOptions load_options;
  double snap_angles = 0;
  std::string model_name;
  for (CLI::App* command : {info, convert, print, report, verify, generate, identify, excite, check}) {
    command->add_option("--model", model_name, "SDF: the model of a world file to load (a world with one model takes it)");
    command->add_flag("--floating-base", load_options.floating_base, "URDF, SDF: the root link is a free-floating base");
    command->add_flag("--planar-base", load_options.planar_base,
                      "URDF, SDF, MJCF: the root link moves in the x-y plane (joints base_x, base_y, base_yaw first)");
    command->add_flag("--strict", load_options.strict, "refuse inertias slightly off physical (loaded with a warning otherwise)");
    command->add_flag("--repair-inertia", load_options.repair_inertia,
                      "move inertias slightly off physical to the nearest physical ones (says how far)");
    command->add_option("--snap-angles", snap_angles, "make angles within TOL rad of a multiple of pi/2 exact (e.g. 1e-4)")
        ->check(CLI::Range(0.0, 0.1));
    command->add_option("--mimic", load_options.mimic,
                        "mimic joints (URDF <mimic>, a YAML's mimic:): coupled to their source, no degree of freedom of their "
                        "own (default), or independent joints")
        ->transform(CLI::CheckedTransformer(std::map<std::string, eomgen::description::MimicPolicy>{
            {"coupled", eomgen::description::MimicPolicy::coupled}, {"independent", eomgen::description::MimicPolicy::independent}}));
    command->add_option("--xacro-arg", load_options.xacro_args,
                        "xacro: an argument NAME:=VALUE for $(arg NAME), over the file's default (repeatable)")
        ->allow_extra_args(false);
    command->add_option("--package-path", load_options.package_paths,
                        "xacro: $(find PKG) is DIR, given as PKG=DIR (repeatable; else ROS_PACKAGE_PATH)")
        ->allow_extra_args(false);
    command->add_option("--xacro", load_options.xacro,
                        "xacro: 'builtin' for eomgen's expander, or the xacro program to run (default: xacro on PATH if "
                        "any, else eomgen's)");
  }
  // Run-time parameters: what the header's Params hold (and print and verify show symbolic).
  std::string params;
  for (CLI::App* command : {info, print, report, verify, generate})
    command->add_option("--param", params,
                        "keep these symbolic, comma-separated, defaults the description's values: a YAML's parameters, "
                        "payload.mass, payload.com, payload.inertia (a body on the tip frame), payload@FRAME.mass and the like (on "
                        "that tip frame), base.mass, base.com, base.inertia (a floating base), gravity, LINK.mass, "
                        "LINK.com, LINK.inertia (Params holds exactly these; a YAML's others are folded)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return usage(app, e);
  }

  eomgen::emit::PrintOptions print_options;
  if (*print) print_options = eomgen::emit::parse_print_options(format, only, ascii, standalone);
  print_options.closed_form = closed_form;
  print_options.structured = structured;
  print_options.digits = digits;
  if (*print && digits > 0 && print_options.format == eomgen::emit::Format::json)
    throw eomgen::UsageError("--digits", "applies to text, latex and markdown; JSON keeps every digit");
  if (*print && closed_form && structured)
    throw eomgen::UsageError("print", "--closed-form and --structured exclude each other");
  if (*print && (newton_euler || closed_form_matrices)) {
    const char* flag = newton_euler ? "--newton-euler" : "--closed-form-matrices";
    if (newton_euler && closed_form_matrices)
      throw eomgen::UsageError("print", "--newton-euler and --closed-form-matrices exclude each other");
    for (const auto& [other, set] : {std::pair{"--derivation", derivation}, std::pair{"--structured", structured},
                                     std::pair{"--closed-form", closed_form}, std::pair{"--base-parameters", base_parameters}})
      if (set) throw eomgen::UsageError("print", std::string(flag) + " and " + other + " exclude each other");
  }
  if (*print && print->count("--at") && !closed_form_matrices)
    throw eomgen::UsageError("--at", "applies to --closed-form-matrices");
  std::optional<std::set<std::string>> selected_functions;  // --functions, checked before any work
  if (*generate) {
    if (!name.empty())
      if (const auto problem = eomgen::description::identifier_problem(name, eomgen::description::IdentifierUse::robot))
        throw eomgen::UsageError("--name", *problem);
    if (generate->count("--functions")) selected_functions = eomgen::ir::parse_functions(functions);
    eomgen::cli::check_output_directory(output);
    eomgen::emit::backend(lang);  // a known language, checked before any work
  }
  const bool report_document = *report && report->count("--output") > 0;
  const bool report_pdf = report_document && !latex_source && std::filesystem::path(output).extension() != ".tex";
  if (*report) {
    // -o writes the PDF (or its LaTeX source), --html the page; either, or both from one run.
    if (report->count("--html") && html_output.empty()) throw eomgen::UsageError("--html", "expected a file name, found ''");
    if (!report_document && html_output.empty())
      throw eomgen::UsageError("report", "expected -o FILE.pdf, --html FILE.html or both, found neither");
    if (latex_source && !report_document) throw eomgen::UsageError("--latex", "applies to -o (the PDF's LaTeX source)");
    if (report_document && !html_output.empty() &&
        std::filesystem::absolute(output).lexically_normal() == std::filesystem::absolute(html_output).lexically_normal())
      throw eomgen::UsageError("--html", "names the file -o writes (" + output + "); give each its own");
    if (!q0_text.empty()) report_options.q0 = parse_numbers(q0_text, "--q0");
    report_options.title_given = report->count("--title") > 0;
    report_options.date = report_date;
    eomgen::emit::check_report_text(report_options);
    if (!(pdflatex_timeout > 0) || !std::isfinite(pdflatex_timeout))
      throw eomgen::UsageError("--pdflatex-timeout", fmt::format("expected a positive number of seconds, found {}", pdflatex_timeout));
    if (report_pdf) eomgen::cli::check_latex_tools(pdflatex_timeout);
  }
  if (*excite) {
    if (excite->count("--max-velocity")) excite_arguments.max_velocity = parse_numbers(max_velocity, "--max-velocity");
    if (excite->count("--max-acceleration"))
      excite_arguments.max_acceleration = parse_numbers(max_acceleration, "--max-acceleration");
  }
  if (*check && answers_file.empty() && answer_options.empty())
    throw eomgen::UsageError("check", "expected an ANSWERS file or --expr 'NAME = expression', found neither");
  eomgen::description::LoadOptions options = load_options;
  if (!tip.empty()) options.tip = tip;
  if (!model_name.empty()) options.model = model_name;
  if (snap_angles > 0) options.snap_angles = snap_angles;
  if (!params.empty()) options.params = params;
  const eomgen::model::Model model = eomgen::description::load(robot, options);
  for (const std::string& warning : model.warnings) std::cerr << warning << "\n";

  if (*info) {
    eomgen::cli::write_stdout(eomgen::cli::info_text(model));
  } else if (*convert) {
    eomgen::cli::write_atomically(output, eomgen::emit::write_yaml(model));
  } else if (*print) {
    const bool closed = !structured && (closed_form || (model.dof() <= eomgen::symbolic::closed_form_max_dof && !model.floating_base &&
                                                        !model.coupled()));
    if (newton_euler || closed_form_matrices) {
      Progress progress("eomgen print", quiet);
      print_options.progress = progress.callback();
      std::optional<std::vector<double>> at;
      if (print->count("--at")) at = eomgen::emit::parse_joint_values(at_text, model);
      const std::string text = newton_euler ? eomgen::emit::print_newton_euler(model, print_options)
                                            : eomgen::emit::print_closed_form_matrices(model, print_options, at);
      progress.clear();
      eomgen::cli::write_stdout(text);
      return 0;
    }
    if (closed) announce_closed_form(model, "print", force, quiet);
    if (base_parameters) {
      eomgen::cli::write_stdout(eomgen::emit::print_base_parameters(model, print_options.format, ascii));
      return 0;
    }
    Progress progress("eomgen print", quiet);
    print_options.progress = progress.callback();
    const std::string text = derivation ? eomgen::emit::print_closed_form_derivation(model, print_options)
                                        : eomgen::emit::print(model, print_options);
    progress.clear();
    eomgen::cli::write_stdout(text);
  } else if (*report) {
    eomgen::emit::check_report_options(model, report_options);
    report_options.source = robot;
    report_options.date = report->count("--date") ? report_date : eomgen::cli::today();
    report_options.arguments = load_arguments(options);
    if (!q0_text.empty()) report_options.arguments.insert(report_options.arguments.end(), {"--q0", q0_text});
    for (const auto& [flag, value] : {std::pair{"--duration", report_options.duration}, std::pair{"--step", report_options.step}})
      if (value != (flag == std::string("--duration") ? 3.0 : 1e-3))
        report_options.arguments.insert(report_options.arguments.end(), {flag, fmt::format("{}", value)});
    if (report_options.full) report_options.arguments.push_back("--full");
    Progress progress("eomgen report", quiet);
    report_options.progress = progress.callback();
    // Both made before either is written: a failure writes nothing.
    const std::string page = html_output.empty() ? "" : eomgen::emit::report_html(model, report_options);
    std::string text;
    if (report_document) {
      const std::string tex = eomgen::emit::report_latex(model, report_options);
      if (report_pdf && report_options.progress) report_options.progress("pdflatex");
      text = report_pdf ? eomgen::cli::compile_latex(tex, pdflatex_timeout) : tex;
    }
    progress.clear();
    if (!html_output.empty()) eomgen::cli::write_atomically(html_output, page);
    if (report_document) eomgen::cli::write_atomically(output, text);
  } else if (*generate) {
    const std::string source_text = eomgen::description::read_description_file(robot);
    eomgen::emit::HeaderOptions header_options{name, robot, source_text, load_arguments(options), regressor, {}};
    if (regressor) header_options.arguments.push_back("--regressor");
    header_options.functions = selected_functions;
    if (selected_functions) header_options.arguments.insert(header_options.arguments.end(), {"--functions", functions});
    Progress progress("eomgen generate", quiet);
    header_options.progress = progress.callback();
    if (lang != "cpp") header_options.arguments.insert(header_options.arguments.end(), {"--lang", lang});
    const eomgen::emit::Generated file = eomgen::emit::generate(model, header_options, eomgen::emit::backend(lang));
    progress.clear();
    for (const std::string& warning : file.warnings) std::cerr << "eomgen: warning: " << robot << ": " << warning << "\n";
    eomgen::cli::create_output_directory(output);
    eomgen::cli::write_atomically((std::filesystem::path(output) / file.file).string(), file.text);
    if (stats) eomgen::cli::write_stdout(eomgen::emit::stats_text(file));
  } else if (*identify) {
    eomgen::cli::run_identify(model, identify_arguments);
  } else if (*excite) {
    eomgen::cli::run_excite(model, excite_arguments);
  } else if (*check) {
    std::vector<eomgen::emit::AnswerInput> inputs;
    if (!answers_file.empty()) inputs.push_back(eomgen::emit::read_answer_file(answers_file));
    for (std::size_t k = 0; k < answer_options.size(); ++k)
      inputs.push_back({"--expr " + std::to_string(k + 1), answer_options[k], true});
    const eomgen::emit::CheckResult result = eomgen::emit::check(model, inputs, {check_ascii});
    eomgen::cli::write_stdout(result.text);
    return result.all_equal() ? 0 : 1;
  } else if (*verify) {
    using ClosedForm = eomgen::symbolic::VerifyOptions::ClosedForm;
    eomgen::symbolic::VerifyOptions verify_options;
    verify_options.closed_form = structured_only ? ClosedForm::never : closed_form ? ClosedForm::always : ClosedForm::up_to_max_dof;
    if (closed_form) announce_closed_form(model, "verify", force, quiet);
    Progress progress("eomgen verify", quiet);
    verify_options.progress = progress.callback();
    const eomgen::symbolic::VerifyResult result = eomgen::symbolic::verify(model, samples, verify_options);
    progress.clear();
    std::string text = result.text(model.name);
    std::string massless;
    for (const eomgen::model::Joint& j : model.joints)
      if (!j.inertial_given) massless += (massless.empty() ? "" : ", ") + eomgen::emit::escape::terminal(j.link_name);
    if (!massless.empty())
      text += "note: links with no inertial in the description, massless in both the equations and the reference: " +
              massless + "\n";
    // A model read from MJCF: MuJoCo's own dynamics of the file too, beside the runtime's.
    bool mujoco_passed = true;
    if (model.format.rfind("MJCF", 0) == 0) {
      const eomgen::description::MujocoComparison mujoco = eomgen::description::compare_with_mujoco(model, samples);
      text += mujoco.text();
      mujoco_passed = mujoco.passed();
    }
    eomgen::cli::write_stdout(text);
    return result.passed() && mujoco_passed ? 0 : 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const eomgen::DescriptionError& e) {  // starts with file:line:column
    std::cerr << e.what() << "\n";
    for (const std::string& line : e.details()) std::cerr << line << "\n";
    return 2;
  } catch (const eomgen::Error& e) {
    std::cerr << "eomgen: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "eomgen: out of memory\n";
    return 71;
  } catch (const std::exception& e) {
    // Not an eomgen::Error: a failed internal check or an error of a library no stage caught.
    std::cerr << "eomgen: internal error, please report: " << e.what() << "\n";
    return 70;
  }
}
