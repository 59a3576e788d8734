// Real robots of robots/urdf as their vendors ship them (robots/urdf/SOURCES.md): the Go2's feet
// as the default tips and as a --tip list, and robots whose grippers and hands tie joints with
// <mimic> (Talos, a G1 with Inspire hands, a Kinova Gen3 with a Robotiq 2F-85, the PR2), loaded
// with those joints independent and every one of them named in the one warning that says so.
#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "support/robot_files.hpp"

namespace fs = std::filesystem;
using eomgen::description::LoadOptions;
using eomgen::description::MimicPolicy;

namespace {

std::vector<std::string> tip_names(const eomgen::model::Model& m) {
  std::vector<std::string> out;
  for (const auto& t : m.tips) out.push_back(t.name.raw());
  return out;
}

/// The <mimic> elements of a URDF's text outside comments (not <mimicJoint> and the like, which a
/// Gazebo plugin's parameters use): a scan of the text, independent of the reader.
int mimic_elements(const std::string& text) {
  int count = 0;
  for (std::size_t at = 0; at < text.size();) {
    if (text.compare(at, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", at + 4);
      if (end == std::string::npos) break;
      at = end + 3;
      continue;
    }
    if (text.compare(at, 6, "<mimic") == 0 && at + 6 < text.size()) {
      const char next = text[at + 6];
      if (next == ' ' || next == '\t' || next == '\n' || next == '\r' || next == '/' || next == '>') ++count;
    }
    ++at;
  }
  return count;
}

/// The joints the mimic warning names ("... modelled as independent joints, each with its own
/// coordinate: a (mimics b), c (mimics b)"), after checking there is exactly one such warning.
std::vector<std::string> mimic_warning_joints(const eomgen::model::Model& m) {
  const std::string marker = "modelled as independent joints, each with its own coordinate: ";
  std::vector<std::string> lines;
  for (const std::string& w : m.warnings)
    if (w.find("modelled as independent joints") != std::string::npos) lines.push_back(w);
  REQUIRE(lines.size() == 1);
  const std::size_t start = lines.front().find(marker);
  REQUIRE(start != std::string::npos);
  const std::string list = lines.front().substr(start + marker.size());
  std::vector<std::string> out;
  for (std::size_t at = 0; at < list.size();) {
    std::size_t end = list.find(", ", at);
    if (end == std::string::npos) end = list.size();
    const std::string item = list.substr(at, end - at);
    out.push_back(item.substr(0, item.find(" (mimics ")));
    at = end + 2;
  }
  return out;
}

}  // namespace

TEST_CASE("vendor urdf: the Go2 on a floating base has 12 joints and its four feet as tips") {
  LoadOptions options;
  options.floating_base = true;
  const eomgen::model::Model m = eomgen::description::load(eomgen::testing::urdf_path("go2"), options);
  CHECK(m.floating_base);
  CHECK(m.dof() == 12);
  CHECK(m.nv() == 18);
  CHECK(tip_names(m) == std::vector<std::string>{"FL_foot", "FR_foot", "RL_foot", "RR_foot"});

  options.tip = "FL_foot,RR_foot";
  const eomgen::model::Model two = eomgen::description::load(eomgen::testing::urdf_path("go2"), options);
  CHECK(tip_names(two) == std::vector<std::string>{"FL_foot", "RR_foot"});
  CHECK(two.dof() == 6);  // the two legs to those feet, three joints each
}

TEST_CASE("vendor urdf: robots with mimic joints load, each <mimic> joint named once in the one warning") {
  struct Robot {
    fs::path path;
    bool floating;
    int joints;  // the moving joints of the file, every mimic joint one of them
  };
  const fs::path source = EOMGEN_SOURCE_DIR;
  const std::vector<Robot> robots = {
      {eomgen::testing::urdf_path("talos_full_v2"), true, 44},
      {eomgen::testing::urdf_path("g1_29dof_inspire_hand_dfq"), true, 53},
      {eomgen::testing::urdf_path("gen3_robotiq_2f_85"), false, 13},
      {source / "tests" / "data" / "pinocchio" / "urdf" / "pr2.urdf", false, 30},
  };
  for (const Robot& robot : robots) {
    CAPTURE(robot.path.string());
    REQUIRE(fs::exists(robot.path));
    const std::string text = eomgen::testing::read_text(robot.path);
    const int in_file = mimic_elements(text);
    REQUIRE(in_file > 0);
    LoadOptions options;
    options.floating_base = robot.floating;
    options.mimic = MimicPolicy::independent;
    const eomgen::model::Model m = eomgen::description::load(robot.path.string(), options);
    CHECK(m.floating_base == robot.floating);
    CHECK(m.dof() == robot.joints);
    const std::vector<std::string> named = mimic_warning_joints(m);
    MESSAGE(robot.path.filename().string() << ": " << m.dof() << " joints, " << in_file << " with <mimic>");
    CHECK(static_cast<int>(named.size()) == in_file);
    // Each named once, each a joint of the model, each carrying a <mimic> in the file.
    const std::set<std::string> distinct(named.begin(), named.end());
    CHECK(distinct.size() == named.size());
    std::set<std::string> joints;
    for (const auto& j : m.joints) joints.insert(j.name.raw());
    for (const std::string& name : named) {
      CAPTURE(name);
      CHECK(joints.count(name) == 1);
      // Some element <joint name="NAME"> up to its </joint> holds the <mimic> (a ros2_control
      // block may name the joint too).
      bool tied = false;
      const std::string open = "<joint name=\"" + name + "\"";
      for (std::size_t at = text.find(open); at != std::string::npos && !tied; at = text.find(open, at + 1)) {
        const std::size_t end = text.find("</joint>", at);
        tied = end != std::string::npos && text.substr(at, end - at).find("<mimic ") != std::string::npos;
      }
      CHECK(tied);
    }
  }
}
