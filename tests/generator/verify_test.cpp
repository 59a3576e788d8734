// `eomgen verify`: the closed form of every small robot passes against the runtime, and a wrong
// equation does not.
#include <doctest/doctest.h>

#include <filesystem>

#include "symbolic/verify.hpp"
#include "description/load.hpp"
#include "support/robot_files.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
namespace fs = std::filesystem;


TEST_CASE("verify passes on every robot of up to six joints, and refuses longer chains") {
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SOURCE_DIR) / "robots")) {
    const model::Model m = description::load(e.path().string());
    CAPTURE(m.name);
    if (m.dof() > symbolic::verify_max_dof) {
      CHECK_THROWS_AS(symbolic::verify(m, 1), std::invalid_argument);
      continue;
    }
    const symbolic::VerifyResult r = symbolic::verify(m, 20);
    CHECK(r.passed());
    CHECK(r.rows.size() == 7);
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
  CHECK(r.text(m.name).find("FAIL") != std::string::npos);
}
