// The generator's tests: loading a description from robots/ by name, reading files, running the CLI.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "description/load.hpp"

namespace eomgen::testing {

/// robots/NAME.yaml, loaded.
inline model::Model load_robot(const std::string& name) {
  return description::load((std::filesystem::path(EOMGEN_SOURCE_DIR) / "robots" / (name + ".yaml")).string());
}

/// The whole content of a file ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Runs a shell command; its exit status, or -1 when it did not exit normally.
inline int run(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace eomgen::testing
