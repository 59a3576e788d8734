// Input at the edges: no moving joint (refused with one line), a chain of prismatic joints only
// (its header is also proved against the runtime in generated_test), numbers at the documented
// magnitude limit (description::max_magnitude) beside ordinary ones, and a 40-joint chain, whose
// generation must complete in bounded memory (in the `slow` suite: over ten minutes of CPU, so
// its ctest entry is registered only with -DEOMGEN_SLOW_TESTS=ON).
#include <doctest/doctest.h>
#include <sys/resource.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "error.hpp"
#include "description/load.hpp"
#include "description/synthetic.hpp"
#include "description/yaml_description.hpp"
#include "description/checks.hpp"
#include "emit/cpp/backend.hpp"
#include "emit/print.hpp"
#include "ir/routine.hpp"
#include "symbolic/structured.hpp"
#include "symbolic/verify.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using eomgen::testing::contains;
using eomgen::testing::read_text;
using eomgen::testing::run;
namespace fs = std::filesystem;

namespace {

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("no moving joint: YAML without joints and a URDF of fixed joints are refused, one line, no file") {
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  std::ofstream(dir / "none.yaml") << "name: nothing\nkinematics: frames\njoints: []\n";
  std::ofstream(dir / "welded.urdf")
      << "<robot name=\"welded\">\n  <link name=\"base\"/>\n"
         "  <link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
         "iyz=\"0\"/></inertial></link>\n"
         "  <joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>\n</robot>\n";
  for (const std::string file : {"none.yaml", "welded.urdf"}) {
    CAPTURE(file);
    const std::string err = (dir / "err.txt").string(), out = (dir / "out").string();
    CHECK(run("'" + std::string(EOMGEN_CLI) + "' generate '" + (dir / file).string() + "' -o '" + out + "' 2>'" + err + "'") == 2);
    const std::string message = read_text(err);
    CHECK(lines(message) == 1);
    CHECK(message.rfind((dir / file).string() + ":", 0) == 0);
    CHECK(contains(message, "at least one moving joint"));
    CHECK(!fs::exists(out));
  }
  // A Model made through the API with no joint: the emitter refuses it too.
  model::Model m = load_robot("planar_2r");
  m.joints.clear();
  CHECK_THROWS_WITH_AS(emit::generate_header(m, {}), "generate: planar_2r: expected at least one moving joint, found none",
                       EmitError);
}

TEST_CASE("a chain of prismatic joints only: M constant, c and C zero, every joint in metres") {
  const model::Model m = description::load(EOMGEN_SOURCE_DIR "/tests/data/extreme/prismatic_chain4.yaml");
  REQUIRE(m.dof() == 4);
  const emit::Header h = emit::generate_header(m, {"", m.source.raw(), "", {}, false, {}});
  CHECK(!h.singular);
  for (int k = 0; k < 4; ++k) CHECK(contains(h.text, fmt::format("//   q[{}] slide{} (prismatic, m)", k, k + 1)));
  symbolic::StructuredEquations eq = symbolic::derive_structured(m);
  std::vector<GiNaC::symbol> tau_in;
  for (const ir::Routine& r : ir::header_routines(m, eq, tau_in)) {
    CAPTURE(r.name);
    CHECK(r.ops().trig == 0);  // no angle anywhere
    const std::vector<GiNaC::ex> entries = ir::inline_routine(r);
    if (r.name == "mass_matrix")  // constant in q
      for (const GiNaC::ex& e : entries)
        for (const auto& j : m.joints) CHECK(!e.has(j.q));
    if (r.name == "potential_energy")  // linear in q
      for (const auto& j : m.joints) CHECK(entries.at(0).diff(j.q).expand().has(j.q) == false);
    if (r.name == "coriolis_vector" || r.name == "coriolis_matrix")
      for (const GiNaC::ex& e : entries) CHECK(e.is_zero());
  }
}

namespace {

/// A 3-joint arm of general geometry (rotated frames, every axis another way), its second link and
/// joint given by `link2` and `origin2`, and gravity `gravity`.
std::string arm3(const std::string& link2, const std::string& origin2, const std::string& gravity = "-9.81") {
  return fmt::format(R"(name: arm3
kinematics: frames
gravity: [0, 0, {}]
joints:
  - name: j1
    type: revolute
    origin: {{xyz: [0, 0, 0]}}
    axis: [0, 0, 1]
    link: {{name: l1, mass: 1, com: [0.2, 0.05, 0.1], inertia: {{ixx: 0.1, iyy: 0.12, izz: 0.09}}}}
  - name: j2
    type: revolute
    origin: {{xyz: [{}], rpy: [0.3, 0.2, 0.1]}}
    axis: [0, 1, 0]
    link: {{name: l2, {}}}
  - name: j3
    type: revolute
    origin: {{xyz: [0.3, 0, 0.1], rpy: [0.1, 0.4, 0]}}
    axis: [1, 0, 0]
    link: {{name: l3, mass: 0.5, com: [0.1, 0.02, 0], inertia: {{ixx: 0.01, iyy: 0.02, izz: 0.015}}}}
)",
                     gravity, origin2, link2);
}

}  // namespace

TEST_CASE("numbers at the magnitude limit beside ordinary ones: print, generate and verify all hold") {
  REQUIRE(description::max_magnitude == 1e30);
  const std::string link = "mass: 1, com: [0.3, 0.1, 0.05], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}";
  struct Case {
    const char* what;
    std::string yaml;
  };
  const std::vector<Case> cases = {
      {"a joint 1e30 m away", arm3(link, "1e30, 0.1, 0.2")},
      {"a joint 1e30 m up the axis of the one before", arm3(link, "0.4, 0.1, 1e30")},
      {"a mass of 1e30", arm3("mass: 1e30, com: [0.3, 0.1, 0.05], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}", "0.4, 0.1, 0.2")},
      {"an inertia of 1e30", arm3("mass: 1, com: [0.3, 0.1, 0.05], inertia: {ixx: 1e30, iyy: 1e30, izz: 1e30}", "0.4, 0.1, 0.2")},
      {"gravity of 1e30", arm3(link, "0.4, 0.1, 0.2", "1e30")},
      // m c^2 is at most 1e30 (the inertia about the joint frame): 1e15 m for 1 kg.
      {"a centre of mass 1e15 m out", arm3("mass: 1, com: [1e15, 0.1, 0.05], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}", "0.4, 0.1, 0.2")},
      {"a mass of 1e-30", arm3("mass: 1e-30, com: [0.3, 0.1, 0.05], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}", "0.4, 0.1, 0.2")},
  };
  for (const Case& c : cases) {
    CAPTURE(std::string(c.what));
    const model::Model m = description::parse_yaml(c.yaml, "arm3.yaml");
    // print: the closed form, its grouped tau checked against Lagrange's equations.
    emit::PrintOptions ascii;
    ascii.ascii = true;
    std::string text;
    CHECK_NOTHROW(text = emit::print(m, ascii));
    CHECK(contains(text, "M(q), the mass matrix:"));
    // generate: M is regular (each pivot against its own terms, not M_11's), forward dynamics emitted.
    const emit::Header h = emit::generate_header(m, {"", m.source.raw(), "", {}, false, {}});
    CHECK(!h.singular);
    CHECK(h.warnings.empty());
    CHECK(contains(h.text, "constexpr bool has_forward_dynamics = true;"));
    // verify: both forms agree with the runtime.
    const symbolic::VerifyResult v = symbolic::verify(m, 20);
    CAPTURE(v.text(m.name));
    CHECK(v.passed());
    CHECK(v.find("closed form", "M") != nullptr);
  }
}

TEST_CASE("a 40-joint chain: generate completes, in bounded memory" * doctest::test_suite("slow")) {
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  std::ofstream(dir / "chain40.yaml") << description::synthetic_chain_yaml(40);
  REQUIRE(run("'" + std::string(EOMGEN_CLI) + "' generate '" + (dir / "chain40.yaml").string() + "' -o '" + dir.string() +
              "' --quiet") == 0);
  // The largest resident set of any child this process has waited for (the slow suite runs alone
  // in its process, so that is eomgen's), in kilobytes.
  rusage usage{};
  REQUIRE(getrusage(RUSAGE_CHILDREN, &usage) == 0);
  MESSAGE("eomgen generate chain40: peak resident memory " << usage.ru_maxrss / 1024 << " MB");
  CHECK(usage.ru_maxrss < 2L * 1024 * 1024);
  const std::string header = read_text(dir / "chain40.hpp");
  CHECK(contains(header, "constexpr int nv = 40;"));
  CHECK(contains(header, "constexpr int num_joints = 40;"));
  CHECK(contains(header, "constexpr bool has_forward_dynamics = true;"));
  CHECK(contains(header, "constexpr bool mass_matrix_singular = false;"));
  for (const char* f : {"mass_matrix", "inverse_dynamics", "forward_dynamics", "tip_wrench_torque"}) {
    CAPTURE(f);
    CHECK(contains(header, std::string(" ") + f + "(const Eigen::MatrixBase<Q>& q"));
  }
}
