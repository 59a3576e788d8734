// Five vendor robots (ANYmal C, B1 with a Z1 arm, iCub and Romeo on a free base; the PR2 on a
// fixed one), loaded by eomgen's URDF reader with their inertias as shipped, and their dynamics
// through the runtime compared with Pinocchio 3.7.0's at stored states: M, h, g, tau (RNEA) and
// ddq (ABA), and the total mass. The reference values and the URDFs are in tests/data/pinocchio
// (SOURCES.md there says where each comes from and how the values were made).
//
// The two sides order and state things differently, and the test maps one onto the other:
//   - joints: by name (Pinocchio's order is not eomgen's depth-first one);
//   - the free base: Pinocchio's v = (v_linear, omega), tau's base part (force, torque), both in
//     the base frame; eomgen's v = (omega_b, v_b) and (moment, force) in {b}: the same quantities,
//     the two halves swapped. q's base part is (p, quaternion x, y, z, w) on both sides;
//   - a continuous joint is (cos, sin) in Pinocchio's q; its angle is in the file's q_joint.
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"

namespace fs = std::filesystem;
using eomgen::DescriptionError;
using eomgen::description::LoadOptions;
using eomgen::description::MimicPolicy;

namespace {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

const fs::path data_dir = fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "pinocchio";

/// The reference file, read once (JSON is YAML).
const YAML::Node& reference() {
  static const YAML::Node root = [] {
    const fs::path path = data_dir / "pinocchio_vendor5.json";
    REQUIRE_MESSAGE(fs::exists(path), path.string() << " is missing (tests/data/pinocchio/SOURCES.md)");
    return YAML::LoadFile(path.string());
  }();
  return root;
}

VecX vector_of(const YAML::Node& node) {
  REQUIRE(node.IsSequence());
  VecX out(static_cast<Eigen::Index>(node.size()));
  for (std::size_t k = 0; k < node.size(); ++k) out[static_cast<Eigen::Index>(k)] = node[k].as<double>();
  return out;
}

MatX matrix_of(const YAML::Node& node) {
  REQUIRE(node.IsSequence());
  const auto rows = static_cast<Eigen::Index>(node.size());
  REQUIRE(rows > 0);
  const auto cols = static_cast<Eigen::Index>(node[0].size());
  MatX out(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const YAML::Node row = node[static_cast<std::size_t>(r)];
    REQUIRE(static_cast<Eigen::Index>(row.size()) == cols);
    for (Eigen::Index c = 0; c < cols; ++c) out(r, c) = row[static_cast<std::size_t>(c)].as<double>();
  }
  return out;
}

/// |x - ref|_max / max(1, |ref|_max): the reference file's measure.
double relative_error(const MatX& x, const MatX& ref) {
  REQUIRE(x.rows() == ref.rows());
  REQUIRE(x.cols() == ref.cols());
  return (x - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

LoadOptions options_for(bool floating) {
  LoadOptions options;
  options.floating_base = floating;
  options.mimic = MimicPolicy::independent;
  return options;
}

fs::path urdf_of(const YAML::Node& robot) { return data_dir / robot["urdf"].as<std::string>(); }

/// Where each entry of eomgen's v is in Pinocchio's: the base's halves swapped, each joint's
/// entry found by its name. Also the entry of Pinocchio's q_joint that holds each joint's angle.
struct Mapping {
  std::vector<Eigen::Index> v;
  std::vector<std::size_t> angle;
};

Mapping mapping(const eomgen::Model<double>& rt, const YAML::Node& robot, bool floating) {
  std::map<std::string, YAML::Node> by_name;
  for (const YAML::Node& j : robot["joints"]) by_name[j["name"].as<std::string>()] = j;
  Mapping out;
  if (floating) {
    for (Eigen::Index k = 0; k < 6; ++k) out.v.push_back(k < 3 ? k + 3 : k - 3);
    REQUIRE(by_name.count("root_joint") == 1);
    CHECK(by_name["root_joint"]["type"].as<std::string>() == "JointModelFreeFlyer");
    CHECK(by_name["root_joint"]["idx_q"].as<int>() == 0);
    CHECK(by_name["root_joint"]["idx_v"].as<int>() == 0);
  }
  const int offset = floating ? 6 : 0;
  std::set<Eigen::Index> used;
  for (const std::string& name : rt.joint_names) {
    CAPTURE(name);
    REQUIRE(by_name.count(name) == 1);
    const YAML::Node& j = by_name[name];
    REQUIRE(j["nv"].as<int>() == 1);
    const int idx_v = j["idx_v"].as<int>();
    REQUIRE(idx_v >= offset);
    out.v.push_back(idx_v);
    out.angle.push_back(static_cast<std::size_t>(idx_v - offset));
    used.insert(idx_v);
  }
  // Every one of Pinocchio's joints is one of eomgen's: the same robot, nothing left out.
  CHECK(by_name.size() == rt.joint_names.size() + (floating ? 1u : 0u));
  CHECK(used.size() == rt.joint_names.size());
  return out;
}

/// The links whose inertia a warning or an error line is about ("link[NAME].inertial...").
std::set<std::string> inertia_links(const std::string& line) {
  static const std::regex field(R"(link\[([^\]]+)\]\.inertial)");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), field); it != std::sregex_iterator(); ++it)
    out.insert((*it)[1].str());
  return out;
}

}  // namespace

TEST_CASE("pinocchio: five vendor robots' M, h, g, tau and ddq match Pinocchio 3.7.0's") {
  const YAML::Node& robots = reference()["robots"];
  REQUIRE(robots.IsSequence());
  REQUIRE(robots.size() == 5);
  const double tolerance = 1e-9;  // relative, per quantity: the reference file's (its "tolerance")
  std::set<std::string> seen;
  for (const YAML::Node& robot : robots) {
    const std::string name = robot["name"].as<std::string>();
    const bool floating = robot["floating"].as<bool>();
    const fs::path path = urdf_of(robot);
    CAPTURE(name);
    seen.insert(name);
    REQUIRE(fs::exists(path));
    const eomgen::model::Model m = eomgen::description::load(path.string(), options_for(floating));
    const eomgen::Model<double> rt = eomgen::model::to_runtime(m);
    REQUIRE(rt.floating == floating);
    REQUIRE(rt.nv() == robot["nv"].as<int>());
    REQUIRE(static_cast<int>(rt.joint_names.size()) == rt.joints());
    for (int i = 0; i < rt.joints(); ++i) CHECK(rt.joint_names[static_cast<std::size_t>(i)] == m.joints[static_cast<std::size_t>(i)].name);
    const VecX gravity = vector_of(robot["gravity"]);
    REQUIRE(gravity.size() == 3);
    CHECK(rt.gravity.isApprox(gravity, 0.0));  // exactly (0, 0, -9.81) on both sides

    // The total mass: every body that moves (Pinocchio leaves out what is welded to the world,
    // as eomgen's fixed base does).
    double mass = floating ? rt.G_base.m : 0.0;
    for (const auto& G : rt.G) mass += G.m;
    const double reference_mass = robot["total_mass"].as<double>();
    const double mass_error = std::abs(mass - reference_mass) / reference_mass;
    MESSAGE(name << ": total mass " << mass << " kg, Pinocchio's " << reference_mass << " kg, relative error " << mass_error);
    CHECK(mass_error <= 1e-12);

    const Mapping map = mapping(rt, robot, floating);
    const auto nv = static_cast<Eigen::Index>(rt.nv());
    const auto to_eomgen = [&](const VecX& pin) {
      REQUIRE(pin.size() == nv);
      VecX out(nv);
      for (Eigen::Index k = 0; k < nv; ++k) out[k] = pin[map.v[static_cast<std::size_t>(k)]];
      return out;
    };
    const auto matrix_to_eomgen = [&](const MatX& pin) {
      REQUIRE(pin.rows() == nv);
      REQUIRE(pin.cols() == nv);
      MatX out(nv, nv);
      for (Eigen::Index r = 0; r < nv; ++r)
        for (Eigen::Index c = 0; c < nv; ++c) out(r, c) = pin(map.v[static_cast<std::size_t>(r)], map.v[static_cast<std::size_t>(c)]);
      return out;
    };

    eomgen::Data<double> data(rt);
    std::map<std::string, double> worst = {{"M", 0}, {"h", 0}, {"g", 0}, {"tau", 0}, {"ddq", 0}};
    const YAML::Node& states = robot["states"];
    REQUIRE(states.size() >= 3);
    for (std::size_t s = 0; s < states.size(); ++s) {
      CAPTURE(s);
      const YAML::Node& state = states[s];
      const VecX q_pin = vector_of(state["q"]);
      const VecX q_joint = vector_of(state["q_joint"]);
      REQUIRE(q_pin.size() == robot["nq"].as<int>());
      REQUIRE(q_joint.size() == rt.joints());
      VecX q(rt.nq());
      if (floating) q.head<7>() = q_pin.head<7>();
      for (int i = 0; i < rt.joints(); ++i) q[rt.q_offset() + i] = q_joint[static_cast<Eigen::Index>(map.angle[static_cast<std::size_t>(i)])];
      const VecX v = to_eomgen(vector_of(state["v"]));
      const VecX a = to_eomgen(vector_of(state["a"]));
      const VecX tau_in = to_eomgen(vector_of(state["tau_in"]));

      const MatX M = eomgen::crba(rt, data, q);
      const double eM = relative_error(M, matrix_to_eomgen(matrix_of(state["M"])));
      const VecX h = eomgen::rnea(rt, data, q, v, VecX::Zero(nv));
      const double eh = relative_error(h, to_eomgen(vector_of(state["h"])));
      const VecX g = eomgen::rnea(rt, data, q, VecX::Zero(nv), VecX::Zero(nv));
      const double eg = relative_error(g, to_eomgen(vector_of(state["g"])));
      const VecX tau = eomgen::rnea(rt, data, q, v, a);
      const double etau = relative_error(tau, to_eomgen(vector_of(state["tau"])));
      const VecX ddq = eomgen::aba(rt, data, q, v, tau_in);
      const double eddq = relative_error(ddq, to_eomgen(vector_of(state["ddq"])));
      CHECK(eM <= tolerance);
      CHECK(eh <= tolerance);
      CHECK(eg <= tolerance);
      CHECK(etau <= tolerance);
      CHECK(eddq <= tolerance);
      worst["M"] = std::max(worst["M"], eM);
      worst["h"] = std::max(worst["h"], eh);
      worst["g"] = std::max(worst["g"], eg);
      worst["tau"] = std::max(worst["tau"], etau);
      worst["ddq"] = std::max(worst["ddq"], eddq);
    }
    MESSAGE(name << " (" << rt.joints() << " joints, nv " << nv << ", " << states.size()
                 << " states): worst relative error M " << worst["M"] << ", h " << worst["h"] << ", g " << worst["g"]
                 << ", tau " << worst["tau"] << ", ddq " << worst["ddq"]);
  }
  CHECK(seen == std::set<std::string>{"anymal_c", "b1_z1", "icub", "pr2", "romeo_small"});
}

TEST_CASE("pinocchio: the five vendor robots load with warnings, and --strict refuses every offending body at once") {
  for (const YAML::Node& robot : reference()["robots"]) {
    const std::string name = robot["name"].as<std::string>();
    const bool floating = robot["floating"].as<bool>();
    const std::string path = urdf_of(robot).string();
    CAPTURE(name);
    const eomgen::model::Model m = eomgen::description::load(path, options_for(floating));
    REQUIRE_FALSE(m.warnings.empty());
    // The inertias as shipped are taken with a warning each, every line naming the file first.
    std::set<std::string> offending;
    for (const std::string& w : m.warnings) {
      CAPTURE(w);
      CHECK(w.rfind(path + ":", 0) == 0);
      const std::set<std::string> links = inertia_links(w);
      offending.insert(links.begin(), links.end());
    }
    CHECK_FALSE(offending.empty());

    LoadOptions strict = options_for(floating);
    strict.strict = true;
    bool thrown = false;
    try {
      eomgen::description::load(path, strict);
    } catch (const DescriptionError& e) {
      thrown = true;
      const std::string what = e.what();
      CHECK(what.rfind(path + ":", 0) == 0);
      // The first offending body in the message, each further one in a detail line of its own:
      // every body the warnings name, none twice.
      std::set<std::string> refused = inertia_links(what);
      CHECK(refused.size() == 1);
      for (const std::string& d : e.details()) {
        CAPTURE(d);
        CHECK(d.rfind(path + ":", 0) == 0);
        const std::set<std::string> links = inertia_links(d);
        CHECK(links.size() == 1);
        for (const std::string& l : links) CHECK(refused.insert(l).second);
      }
      CHECK(refused == offending);
      if (offending.size() > 1) CHECK(e.details().size() == offending.size() - 1);
      MESSAGE(name << ": " << offending.size() << " bodies with a non-physical inertia; --strict names "
                   << refused.size() << " (the message and " << e.details().size() << " details)");
    }
    CHECK(thrown);
  }
}
