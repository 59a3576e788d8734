// `eomgen verify`: both symbolic forms of every robot pass against the runtime, and a wrong
// equation does not.
#include <doctest/doctest.h>

#include <filesystem>

#include "symbolic/verify.hpp"
#include "description/load.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
namespace fs = std::filesystem;


TEST_CASE("verify passes on every robot: the structured form always, the closed form up to four joints") {
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SOURCE_DIR) / "robots")) {
    if (e.path().extension() != ".yaml") continue;  // robots/urdf/ holds URDFs of trees
    if (!testing::in_every_robot_loop(e.path().stem().string())) continue;
    const model::Model m = description::load(e.path().string());
    CAPTURE(m.name);
    const symbolic::VerifyResult r = symbolic::verify(m, 20);
    CHECK(r.passed());
    // closed form: M c C g tau K P; structured: the same and J^T F_tip (without C on a floating
    // base, which has no closed form either).
    CHECK(r.rows.size() == (m.floating_base ? 7u : m.dof() <= symbolic::verify_closed_form_max_dof ? 15u : 8u));
    CHECK(r.find("structured", "J^T F_tip") != nullptr);
    CHECK((r.find("closed form", "M") != nullptr) == (m.dof() <= symbolic::verify_closed_form_max_dof));
    for (const auto& row : r.rows) CHECK(row.worst < 1e-12);
  }
}

TEST_CASE("verify passes a link turning about a vertical axis, whose c is zero and the runtime's rounding noise") {
  // One link of TIAGo's arm (pal-robotics/tiago_robot, arm_1_link's inertial) about z: c = 0
  // exactly, and the runtime's c is ~1e-18, the rounding of terms of size ||M|| ||qd||^2.
  const eomgen::testing::Scratch scratch;
  const std::string urdf = scratch.write("one_link.urdf", R"(<robot name="one_link">
  <link name="base"/>
  <link name="arm_1_link"><inertial><mass value="1.563428"/><origin xyz="0.061191 -0.022397 -0.012835"/>
    <inertia ixx="0.002471" ixy="0" ixz="0" iyy="0.006132" iyz="0" izz="0.0067"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm_1_link"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)");
  const model::Model m = description::load(urdf);
  const symbolic::VerifyResult r = symbolic::verify(m, 100);
  CHECK(r.passed());
  REQUIRE(r.find("structured", "c") != nullptr);
  CHECK(r.find("structured", "c")->worst < 1e-14);
  // A c that is wrong by a tenth of its terms' size is still caught.
  symbolic::Equations eq = symbolic::derive_closed_form(m);
  eq.c(0, 0) = eq.c(0, 0) + eq.qd[0] * eq.qd[0] / 1000;
  CHECK(!symbolic::verify(m, eq, 10).passed());
}

TEST_CASE("verify fails when one term of the equations is wrong") {
  const model::Model m = load_robot("planar_2r");
  symbolic::Equations eq = symbolic::derive_closed_form(m);
  REQUIRE(symbolic::verify(m, eq, 10).passed());
  // A Coriolis term with the wrong factor (the classic slip: 2 thetad1 thetad2 -> thetad1 thetad2).
  eq.c(0, 0) = eq.c(0, 0).subs(eq.qd[1] == eq.qd[1] / 2);
  const symbolic::VerifyResult r = symbolic::verify(m, eq, 10);
  CHECK(!r.passed());
  CHECK(r.rows[1].quantity == "c");
  CHECK(r.rows[1].worst > 1e-3);
  CHECK(r.rows[0].worst < 1e-12);  // M is untouched
  CHECK(r.text(m.name).find("FAIL") != std::string::npos);
}

TEST_CASE("verify fails when a node of the structured form is wrong") {
  const model::Model m = load_robot("puma560");
  symbolic::StructuredEquations s = symbolic::derive_structured(m);
  REQUIRE(symbolic::verify(m, s, 5).passed());
  s.g(1, 0) = s.dag.node(s.g(1, 0) * GiNaC::numeric(1001, 1000));
  const symbolic::VerifyResult r = symbolic::verify(m, s, 5);
  CHECK(!r.passed());
  CHECK(r.find("structured", "g")->worst > 1e-4);
  CHECK(r.find("structured", "M")->worst < 1e-12);
}
