// `eomgen verify`: both symbolic forms of every robot pass against the runtime, and a wrong
// equation does not.
#include <doctest/doctest.h>

#include <filesystem>

#include "symbolic/verify.hpp"
#include "description/load.hpp"
#include "support/robot_files.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
namespace fs = std::filesystem;


TEST_CASE("verify passes on every robot: the structured form always, the closed form up to four joints") {
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SOURCE_DIR) / "robots")) {
    const model::Model m = description::load(e.path().string());
    CAPTURE(m.name);
    const symbolic::VerifyResult r = symbolic::verify(m, 20);
    CHECK(r.passed());
    // closed form: M c C g tau K P; structured: the same and J^T F_tip.
    CHECK(r.rows.size() == (m.dof() <= symbolic::verify_closed_form_max_dof ? 15u : 8u));
    CHECK(r.find("structured", "J^T F_tip") != nullptr);
    CHECK((r.find("closed form", "M") != nullptr) == (m.dof() <= symbolic::verify_closed_form_max_dof));
    for (const auto& row : r.rows) CHECK(row.worst < 1e-12);
  }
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
