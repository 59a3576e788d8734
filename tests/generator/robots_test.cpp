// Every robot in robots/ and every URDF in robots/urdf loads, and the runtime model it
// gives has the properties of a rigid-body model. `eomgen info` prints each of them.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "description/load.hpp"
#include "support/properties.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"
#include "model/to_runtime.hpp"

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
    CHECK(rt.dof() == m.nv());
    // (A floating base's identities, nq != nv, are the runtime's tree tests'.)
    if (m.floating_base) continue;
    testing::check_mass_matrix_and_inverse(rt);
    testing::check_power_balance(rt);
  }
}

TEST_CASE("eomgen info works on every robot and every URDF") {
  std::vector<std::pair<std::string, std::optional<std::string>>> inputs;
  for (const auto& p : files(fs::path(EOMGEN_SOURCE_DIR) / "robots", ".yaml")) inputs.push_back({p, std::nullopt});
  for (const auto& p : files(fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf", ".urdf")) inputs.push_back({p, tip_for(p)});
  REQUIRE(inputs.size() >= eomgen::testing::vendor_arm_urdfs().size() + 1);  // with Solo-12
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const fs::path out = dir / "info.txt";
  for (const auto& input : inputs) {
    const std::string& path = input.first;
    const std::optional<std::string>& tip = input.second;
    CAPTURE(path);
    const std::string cmd = std::string(EOMGEN_CLI) + " info '" + path + "'" + (tip ? " --tip " + *tip : "") + " > '" +
                            out.string() + "' 2>/dev/null";
    CHECK(std::system(cmd.c_str()) == 0);
    // The model the library loads, as info prints it: its name and size, every joint and link.
    description::LoadOptions load_options;
    load_options.tip = tip;
    const model::Model m = description::load(path, load_options);
    const std::string text = testing::read_text(out);
    const std::string base = m.floating_base ? fmt::format(" on a floating base (nq = {}, nv = {})", m.nq(), m.nv()) : "";
    const std::string coupled = m.coupled() ? fmt::format(", {} of them independent", m.coordinates()) : "";
    CHECK(text.rfind(fmt::format("robot {} ({}): {} joints{}{}{}\n", m.name, path, m.dof(), m.is_chain() ? "" : " in a tree", coupled, base), 0) ==
          0);
    for (int k = 0; k < m.dof(); ++k) {
      const model::Joint& j = m.joints[static_cast<std::size_t>(k)];
      const std::string line = fmt::format("  {} {}: {}", k + 1, j.name.raw(), j.type == model::JointType::revolute ? "revolute" : "prismatic");
      CHECK_MESSAGE(text.find(line) != std::string::npos, line);
      // A tree's joints say which joint they hang from.
      const std::string on = m.is_chain() ? "" : j.parent < 0 ? ", on the base" : ", on joint " + std::to_string(j.parent + 1);
      CHECK_MESSAGE(text.find("moves link " + j.link_name.raw() + on + "\n") != std::string::npos, j.link_name.raw());
    }
  }
}

namespace {
Model<double> runtime_of(const std::string& path, std::optional<std::string> tip = std::nullopt) {
  description::LoadOptions options;
  options.tip = tip;
  return model::to_runtime(description::load(path, options));
}
}  // namespace

TEST_CASE("the YAML arms agree with the URDFs they were transcribed from") {
  const fs::path robots = fs::path(EOMGEN_SOURCE_DIR) / "robots", urdf = fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf";
  struct Pair {
    std::string yaml, urdf, tip;
  };
  for (const Pair& p : std::vector<Pair>{{"ur5.yaml", "ur5.urdf", "ee_link"},
                                         {"panda.yaml", "panda_arm.urdf", "panda_link8"},
                                         {"iiwa14.yaml", "iiwa14.urdf", "iiwa_link_ee"}}) {
    CAPTURE(p.yaml);
    testing::check_same_dynamics(runtime_of((robots / p.yaml).string()), runtime_of((urdf / p.urdf).string(), p.tip), 1e-12);
  }
}

TEST_CASE("the floating UR5 (robots/ur5_floating.yaml) is the URDF's UR5 on its base_link, loaded with --floating-base") {
  description::LoadOptions options;
  options.tip = "ee_link";
  options.floating_base = true;
  const model::Model yaml = description::load((fs::path(EOMGEN_SOURCE_DIR) / "robots" / "ur5_floating.yaml").string());
  const model::Model urdf = description::load((fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf" / "ur5.urdf").string(), options);
  REQUIRE(yaml.floating_base);
  CHECK(yaml.base_name == "base_link");
  CHECK(urdf.base_name == "world");  // the URDF's root link, base_link fixed to it and merged
  const Model<double> a = model::to_runtime(yaml), b = model::to_runtime(urdf);
  REQUIRE(a.nq() == 13);
  REQUIRE(b.nq() == 13);
  Data<double> da(a), db(b);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(13), qd(12), qdd(12);
    for (int i = 0; i < 13; ++i) q[i] = u(rng);
    q.segment<4>(3).normalize();
    for (int i = 0; i < 12; ++i) qd[i] = u(rng), qdd[i] = u(rng);
    CHECK(testing::rel_error(crba(a, da, q), crba(b, db, q)) < 1e-12);
    CHECK(testing::rel_error(rnea(a, da, q, qd, qdd), rnea(b, db, q, qd, qdd)) < 1e-12);
  }
}

TEST_CASE("the UR5 as DH gives the UR5 of the URDF") {
  // ur5_dh.yaml uses exact pi/2 where the URDF writes 1.57079632679 (4.9e-12 short of it).
  const fs::path robots = fs::path(EOMGEN_SOURCE_DIR) / "robots";
  testing::check_same_dynamics(runtime_of((robots / "ur5_dh.yaml").string()), runtime_of((robots / "ur5.yaml").string()), 1e-9);
}

TEST_CASE("eomgen convert writes a YAML description that loads back to the same robot") {
  const fs::path urdf = fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf";
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const fs::path out = dir / "converted.yaml";
  for (const std::string name : {"ur5", "panda_arm", "kinova_j2s6s200", "finger_edu"}) {
    CAPTURE(name);
    const std::string source = (urdf / (name + ".urdf")).string();
    fs::remove(out);
    const std::string cmd = std::string(EOMGEN_CLI) + " convert '" + source + "' -o '" + out.string() + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    testing::check_same_dynamics(runtime_of(out.string()), runtime_of(source), 1e-12);
  }
}
