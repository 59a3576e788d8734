// The eomgen command line: a thin layer over eomgen_core. Every error is one line on stderr and
// exit status 2; output files are written atomically.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "error.hpp"
#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "description/yaml_writer.hpp"
#include "emit/cpp_header.hpp"
#include "emit/derivation.hpp"
#include "emit/print.hpp"
#include "info.hpp"
#include "symbolic/verify.hpp"

namespace {

/// Writes `text` to `path` through a temporary file in the same directory and a rename, so a
/// failed run leaves no partial file.
void write_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw eomgen::IoError(path, std::string("cannot write: ") + std::strerror(errno));
    out << text;
    if (!out.flush()) throw eomgen::IoError(path, std::string("cannot write: ") + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp);
    throw eomgen::IoError(path, "cannot write: " + ec.message());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"eomgen: equations of motion of robot manipulators, derived from the Lagrangian"};
  app.require_subcommand(1);
  std::string robot, output;
  std::string tip;

  auto* info = app.add_subcommand("info", "print the model: joints, parameters, masses, inertias, and M_{i,i-1}, A_i, G_i");
  info->add_option("robot", robot, "robot description (.yaml or .urdf)")->required();
  info->add_option("--tip", tip, "URDF: the tip link of the chain where the tree branches");

  auto* convert = app.add_subcommand("convert", "convert a description (e.g. a URDF) to eomgen's YAML (frames form)");
  convert->add_option("robot", robot, "robot description (.yaml or .urdf)")->required();
  convert->add_option("-o,--output", output, "the YAML file to write")->required();
  convert->add_option("--tip", tip, "URDF: the tip link of the chain where the tree branches");

  std::string format = "text", only;
  bool ascii = false, standalone = false, derivation = false;
  auto* print = app.add_subcommand("print", "print the closed-form equations of motion: M, c, C, g, tau, K, P");
  print->add_option("robot", robot, "robot description (.yaml or .urdf)")->required();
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
  print->add_option("--tip", tip, "URDF: the tip link of the chain where the tree branches");

  int samples = 100;
  auto* verify = app.add_subcommand("verify", "compare the symbolic equations with the numeric Newton-Euler reference at random states");
  verify->add_option("robot", robot, "robot description (.yaml or .urdf)")->required();
  verify->add_option("--samples", samples, "how many random states (default 100)")->check(CLI::Range(1, 100000));
  verify->add_option("--tip", tip, "URDF: the tip link of the chain where the tree branches");

  std::string name;
  bool stats = false;
  auto* generate = app.add_subcommand("generate", "emit the C++ header NAME.hpp: M, c, C, g, inverse and forward dynamics, energies");
  generate->add_option("robot", robot, "robot description (.yaml or .urdf)")->required();
  generate->add_option("-o,--output", output, "the directory to write NAME.hpp into (created if missing)")->required();
  generate->add_option("--name", name, "the header's namespace and file name (default: the robot's name)");
  generate->add_flag("--stats", stats, "print the operation counts of each function");
  bool quiet = false;
  generate->add_flag("--quiet", quiet, "no progress on the terminal (shown for runs over a second)");
  generate->add_option("--tip", tip, "URDF: the tip link of the chain where the tree branches");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    eomgen::emit::PrintOptions print_options;
    if (*print) print_options = eomgen::emit::parse_print_options(format, only, ascii, standalone);
    print_options.closed_form = closed_form;
    print_options.structured = structured;
    if (closed_form && structured) throw eomgen::UsageError("print", "--closed-form and --structured exclude each other");
    eomgen::description::LoadOptions options;
    if (!tip.empty()) options.tip = tip;
    const eomgen::model::Model model = eomgen::description::load(robot, options);
    if (*info) {
      std::cout << eomgen::cli::info_text(model);
    } else if (*convert) {
      write_atomically(output, eomgen::description::write_yaml(model));
    } else if (*print) {
      std::cout << (derivation ? eomgen::emit::print_closed_form_derivation(model, print_options)
                               : eomgen::emit::print(model, print_options));
    } else if (*generate) {
      if (!name.empty() && !eomgen::description::is_identifier(name))
        throw eomgen::UsageError("--name", "expected a C++ identifier, found '" + name + "'");
      if (!name.empty() && eomgen::description::is_cpp_keyword(name))
        throw eomgen::UsageError("--name", "'" + name + "' is a C++ keyword");
      std::ifstream in(robot, std::ios::binary);
      const std::string source_text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      // Progress on a terminal, once a run has taken a second: the stage, on one line.
      const auto start = std::chrono::steady_clock::now();
      bool shown = false;
      eomgen::emit::HeaderOptions header_options{name, robot, source_text, {}};
      if (!quiet && isatty(STDERR_FILENO))
        header_options.progress = [&](const std::string& stage) {
          if (std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) return;
          std::cerr << "\r\033[Keomgen generate: " << stage << std::flush;
          shown = true;
        };
      const eomgen::emit::Header header = eomgen::emit::generate_header(model, header_options);
      if (shown) std::cerr << "\r\033[K" << std::flush;
      std::filesystem::create_directories(output);
      write_atomically((std::filesystem::path(output) / (header.name + ".hpp")).string(), header.text);
      if (stats) std::cout << eomgen::emit::stats_text(header);
    } else if (*verify) {
      const eomgen::symbolic::VerifyResult result = eomgen::symbolic::verify(model, samples);
      std::cout << result.text(model.name);
      return result.passed() ? 0 : 1;
    }
    return 0;
  } catch (const eomgen::DescriptionError& e) {  // starts with file:line:column
    std::cerr << e.what() << "\n";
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
