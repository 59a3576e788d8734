// Every robot in robots/ and every URDF in ../shared/robots/urdf loads, and the runtime model it
// gives has the properties of a rigid-body model. `eomgen info` prints each of them.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>

#include "description/load.hpp"
#include "support/properties.hpp"

using namespace eomgen;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> files(const fs::path& dir, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}
/// The chain to take where a URDF's tree branches.
std::optional<std::string> tip_for(const std::string& urdf) {
  if (urdf.find("panda_with_fingers") != std::string::npos) return "panda_leftfinger";
  return std::nullopt;
}
}  // namespace

TEST_CASE("every robot description in robots/ loads and its runtime model is a rigid-body model") {
  const auto robots = files(fs::path(EOMGEN_SOURCE_DIR) / "robots", ".yaml");
  REQUIRE(robots.size() >= 10);
  for (const auto& path : robots) {
    CAPTURE(path);
    const model::Model m = description::load(path);
    const Model<double> rt = model::to_runtime(m);
    CHECK(rt.dof() == m.dof());
    testing::check_mass_matrix_and_inverse(rt);
    testing::check_power_balance(rt);
  }
}

TEST_CASE("eomgen info works on every robot and every URDF") {
  std::vector<std::pair<std::string, std::optional<std::string>>> inputs;
  for (const auto& p : files(fs::path(EOMGEN_SOURCE_DIR) / "robots", ".yaml")) inputs.push_back({p, std::nullopt});
  for (const auto& p : files(fs::path(EOMGEN_SHARED_DIR) / "robots" / "urdf", ".urdf")) inputs.push_back({p, tip_for(p)});
  const fs::path out = fs::temp_directory_path() / "eomgen_info_test.txt";
  for (const auto& [path, tip] : inputs) {
    CAPTURE(path);
    const std::string cmd = std::string(EOMGEN_CLI) + " info '" + path + "'" + (tip ? " --tip " + *tip : "") + " > '" +
                            out.string() + "' 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
    CHECK(fs::file_size(out) > 200);
  }
  fs::remove(out);
}
