// The generator's tests: loading a description from robots/ by name, reading files, running the CLI.
#pragma once

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "description/load.hpp"

namespace eomgen::testing {

/// Whether the tests run the programs outside eomgen on what eomgen wrote: the compilers, Python
/// with NumPy, GNU Octave, pdflatex and Chromium. Not under the sanitizers (EOMGEN_TESTS_SANITIZED),
/// which do not look into those programs: the g++ build runs them all on the same outputs, and the
/// sanitized build still runs every eomgen command that writes them (hostile_test.cpp writes every
/// output of every hostile robot there), which is what its sanitizers look into.
constexpr bool external_programs = !EOMGEN_TESTS_SANITIZED;
/// A test case whose substance is such a program's run: skipped under the sanitizers.
inline const doctest::skip external_programs_only{!external_programs};

/// robots/NAME.yaml, loaded.
inline model::Model load_robot(const std::string& name) {
  return description::load((std::filesystem::path(EOMGEN_SOURCE_DIR) / "robots" / (name + ".yaml")).string());
}

/// Whether a loop over every YAML robot of robots/ takes robots/STEM.yaml. Under the sanitizers
/// (EOMGEN_TESTS_SANITIZED), one robot of each kind: the notes' symbolic 2R, revolute and
/// prismatic (planar_rp), prismatic only (cartesian_ppp), standard DH with friction and armature
/// (puma560), a tree (torso_two_arms), compound bodies, a floating base (ur5_floating). The others
/// are chains of the same code paths, which the sanitizers see on these; the g++ build runs all.
inline bool in_every_robot_loop(const std::string& stem) {
#if EOMGEN_TESTS_SANITIZED
  for (const char* kind : {"planar_2r", "planar_rp", "cartesian_ppp", "puma560", "torso_two_arms", "compound_body", "ur5_floating"})
    if (stem == kind) return true;
  return false;
#else
  (void)stem;
  return true;
#endif
}

/// robots/urdf/STEM.urdf, REQUIREd to exist: a test whose data file is missing fails.
inline std::string urdf_path(const std::string& stem) {
  const std::filesystem::path path = std::filesystem::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf" / (stem + ".urdf");
  REQUIRE_MESSAGE(std::filesystem::exists(path), path.string() << " is missing (robots/urdf/SOURCES.md)");
  return path.string();
}

/// The vendor arms of robots/urdf (cmake/robot_files.cmake's list, comma-separated in EOMGEN_VENDOR_ARMS), each path REQUIREd to exist.
inline std::vector<std::string> vendor_arm_urdfs() {
  std::vector<std::string> out;
  std::istringstream list(EOMGEN_VENDOR_ARMS);
  for (std::string stem; std::getline(list, stem, ',');) out.push_back(urdf_path(stem));
  REQUIRE(out.size() >= 12);
  return out;
}

/// The whole content of a file ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// Compares `text` with the golden file at `path`, or rewrites the file when the environment has
/// EOMGEN_UPDATE_GOLDEN=1 (a reviewer then reads the diff).
inline void check_golden(const std::filesystem::path& path, const std::string& text) {
  const char* update = std::getenv("EOMGEN_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    MESSAGE("rewrote " << path.string());
  }
  REQUIRE_MESSAGE(std::filesystem::exists(path), path.string() << " is missing; run with EOMGEN_UPDATE_GOLDEN=1");
  CHECK_MESSAGE(read_text(path) == text,
                path.filename().string() << " differs from the output; review, then rewrite with EOMGEN_UPDATE_GOLDEN=1");
}

/// check_golden() for a file of tests/data.
inline void check_data_golden(const std::string& file, const std::string& text) {
  check_golden(std::filesystem::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / file, text);
}

/// True if `part` occurs in `text`.
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The names of a model's tip frames, in order.
inline std::vector<std::string> tip_names(const model::Model& m) {
  std::vector<std::string> out;
  for (const model::Frame& t : m.tips) out.push_back(t.name.raw());
  return out;
}

/// Runs a shell command; its exit status, or -1 when it did not exit normally.
inline int run(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace eomgen::testing
