// Real robots of robots/urdf as their vendors ship them (robots/urdf/SOURCES.md): the Go2's feet
// as the default tips and as a --tip list, and robots whose grippers and hands tie joints with
// <mimic> (Talos, a G1 with Inspire hands, a Kinova Gen3 with a Robotiq 2F-85, the PR2), loaded
// with those joints independent and every one of them named in the one warning that says so.
#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <random>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"

namespace fs = std::filesystem;
using eomgen::description::LoadOptions;
using eomgen::description::MimicPolicy;

namespace {

using eomgen::testing::tip_names;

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

TEST_CASE("vendor urdf: the mimic robots coupled equal G^T M G and G^T tau of their uncoupled models, G from the file's ties") {
  struct Robot {
    const char* file;
    bool floating;
  };
  const std::string pr2 = std::string(EOMGEN_SOURCE_DIR) + "/tests/data/pinocchio/urdf/pr2.urdf";
  for (const auto& [file, floating] : {Robot{"talos_full_v2", true}, Robot{"g1_29dof_inspire_hand_dfq", true},
                                       Robot{"gen3_robotiq_2f_85", false}, Robot{"", false}}) {
    const std::string path = *file ? eomgen::testing::urdf_path(file) : pr2;
    CAPTURE(path);
    LoadOptions options;
    options.floating_base = floating;
    const eomgen::model::Model coupled = eomgen::description::load(path, options);
    options.mimic = MimicPolicy::independent;
    const eomgen::model::Model independent = eomgen::description::load(path, options);
    REQUIRE(coupled.dof() == independent.dof());
    const int ties = coupled.dof() - coupled.coordinates();
    CHECK(ties == mimic_elements(eomgen::testing::read_text(path)));
    CHECK(coupled.nv() == independent.nv() - ties);
    // G, from the file's ties as the reader resolved them: joint i at multiplier(i) of coordinate(i).
    const int base = floating ? 6 : 0;
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(independent.nv(), coupled.nv());
    G.topLeftCorner(base, base).setIdentity();
    Eigen::VectorXd offset = Eigen::VectorXd::Zero(independent.nv());
    for (int i = 0; i < coupled.dof(); ++i) {
      G(base + i, base + coupled.coordinate(i)) = eomgen::model::evaluate(coupled.multiplier(i), {});
      offset[base + i] = eomgen::model::evaluate(coupled.offset(i), {});
    }
    const eomgen::Model<double> rc = eomgen::model::to_runtime(coupled), ri = eomgen::model::to_runtime(independent);
    eomgen::Data<double> dc(rc), di(ri);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst_M = 0, worst_tau = 0, worst_qdd = 0;
    for (int s = 0; s < 5; ++s) {
      Eigen::VectorXd q(coupled.nq()), qd(coupled.nv()), qdd(coupled.nv());
      for (int k = 0; k < q.size(); ++k) q[k] = u(rng);
      for (int k = 0; k < qd.size(); ++k) qd[k] = 2 * u(rng), qdd[k] = 5 * u(rng);
      if (floating) q.segment(3, 4).normalize();
      // The independent model's q: the base's seven entries, then every joint's angle.
      Eigen::VectorXd q_joints(independent.nq());
      q_joints.head(floating ? 7 : 0) = q.head(floating ? 7 : 0);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(coupled.nv());
      x.tail(coupled.nv() - base) = q.tail(coupled.nv() - base);
      q_joints.tail(independent.dof()) = (G * x + offset).tail(independent.dof());
      const Eigen::MatrixXd M = eomgen::crba(ri, di, q_joints);
      const Eigen::MatrixXd Mc = eomgen::crba(rc, dc, q);
      worst_M = std::max(worst_M, (Mc - G.transpose() * M * G).cwiseAbs().maxCoeff() / std::max(1.0, Mc.cwiseAbs().maxCoeff()));
      const Eigen::VectorXd tau = eomgen::rnea(ri, di, q_joints, G * qd, G * qdd);
      const Eigen::VectorXd tau_c = eomgen::rnea(rc, dc, q, qd, qdd);
      worst_tau = std::max(worst_tau, (tau_c - G.transpose() * tau).cwiseAbs().maxCoeff() / std::max(1.0, tau_c.cwiseAbs().maxCoeff()));
      // Forward dynamics closes the loop: the coupled M and h give back qdd.
      const Eigen::VectorXd back = eomgen::aba(rc, dc, q, qd, tau_c);
      worst_qdd = std::max(worst_qdd, (back - qdd).cwiseAbs().maxCoeff() / std::max(1.0, qdd.cwiseAbs().maxCoeff()));
    }
    MESSAGE(path << ": " << ties << " ties, nv " << coupled.nv() << "; worst relative error of M " << worst_M << ", tau "
                 << worst_tau << ", qdd " << worst_qdd);
    CHECK(worst_M < 1e-12);
    CHECK(worst_tau < 1e-12);
    CHECK(worst_qdd < 1e-8);
  }
}
