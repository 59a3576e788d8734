// A singular mass matrix (a massless distal link, a URDF link without <inertial>, a massless
// subtree) is no error: `generate` emits what is defined, and forward_dynamics is left out where M
// is singular for any parameter values (a call fails to compile, saying which joints and links),
// or kept and documented where M is singular only at the defaults (a mass parameter that is 0).
#include <doctest/doctest.h>

#include <filesystem>

#include "description/load.hpp"
#include "emit/cpp/backend.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using eomgen::testing::contains;
using eomgen::testing::read_text;
using eomgen::testing::run;
namespace fs = std::filesystem;

namespace {

const fs::path singular_dir = fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "singular";

emit::Header generate(const model::Model& m) { return emit::generate_header(m, {"", m.source.raw(), "", {}, false, {}}); }

}  // namespace

TEST_CASE("a massless last link: M_22 = 0 for any parameters, forward_dynamics left out with the reason") {
  const model::Model m = description::load((singular_dir / "planar_2r_massless_link2.yaml").string());
  const emit::Header h = generate(m);
  REQUIRE(h.singular);
  CHECK(h.singular->joints == std::vector<int>{1});
  CHECK(h.singular->every_parameter);
  CHECK(h.singular->text == "joint joint2 (link2 has no mass)");
  REQUIRE(h.warnings.size() == 1);
  CHECK(contains(h.warnings[0], "joint joint2 (link2 has no mass) for any parameter values: forward_dynamics is not defined (a call to it fails to compile and says why)"));
  CHECK(contains(h.text, "constexpr bool has_forward_dynamics = false;"));
  CHECK(contains(h.text, "constexpr bool mass_matrix_singular = true;"));
  CHECK(contains(h.text, "static_assert(sizeof(S) == 0, \"forward_dynamics: M is singular in joint joint2 (link2 has no mass)"));
  CHECK(contains(h.text, "//   forward_dynamics             not defined: M is singular\n"));
  CHECK(contains(h.text, "//   forward_dynamics_derivatives not defined: M is singular\n"));
  // Everything else is there, with its code.
  for (const char* f : {"mass_matrix", "coriolis_vector", "coriolis_matrix", "gravity_vector", "inverse_dynamics",
                        "kinetic_energy", "potential_energy", "friction_torque", "tip_wrench_torque"}) {
    CAPTURE(f);
    CHECK(std::count_if(h.stats.begin(), h.stats.end(), [&](const emit::RoutineStats& s) { return s.name == f; }) == 1);
  }
  CHECK(std::none_of(h.stats.begin(), h.stats.end(), [](const emit::RoutineStats& s) { return s.name == "forward_dynamics"; }));
}

TEST_CASE("a mass parameter whose default is 0: singular at the defaults only, forward_dynamics kept and documented") {
  const model::Model m = description::load((singular_dir / "planar_2r_m2_zero.yaml").string());
  const emit::Header h = generate(m);
  REQUIRE(h.singular);
  CHECK(h.singular->joints == std::vector<int>{1});
  CHECK_FALSE(h.singular->every_parameter);
  REQUIRE(h.warnings.size() == 1);
  CHECK(contains(h.warnings[0], "M is singular at the default parameters in joint joint2 (link2 has no mass)"));
  CHECK(contains(h.text, "constexpr bool has_forward_dynamics = true;"));
  CHECK(contains(h.text, "constexpr bool mass_matrix_singular = true;"));
  CHECK(contains(h.text, "/// M is singular at the default Params in joint joint2 (link2 has no mass): set them first"));
  CHECK(!contains(h.text, "static_assert(sizeof(S) == 0"));  // no function that fails to compile
  // With m2 = 1 it is the notes' 2R, whose header has forward dynamics and no word of a singular M.
  model::Model regular = m;
  for (auto& p : regular.parameters)
    if (p.name == "m2") p.value = 1;
  const emit::Header r = generate(regular);
  CHECK(!r.singular);
  CHECK(r.warnings.empty());
  CHECK(contains(r.text, "constexpr bool mass_matrix_singular = false;"));
}

TEST_CASE("URDFs: a last link without <inertial>, and a massless subtree (the Model's links cleared)") {
  const model::Model ur5 = description::load((singular_dir / "ur5_no_wrist3_inertial.urdf").string());
  const emit::Header h = generate(ur5);
  REQUIRE(h.singular);
  CHECK(h.singular->joints == std::vector<int>{5});
  CHECK(h.singular->every_parameter);
  CHECK(h.singular->text == "joint wrist_3_joint (wrist_3_link has no mass)");

  // The last three links massless: their three joints move nothing.
  model::Model wrist = description::load((fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf" / "ur5.urdf").string());
  REQUIRE(wrist.dof() == 6);
  CHECK(!generate(wrist).singular);
  for (int k = 3; k < 6; ++k) wrist.joints[k].link = model::Body{};
  const emit::Header w = generate(wrist);
  REQUIRE(w.singular);
  CHECK(w.singular->joints == std::vector<int>{3, 4, 5});
  CHECK(w.singular->text ==
        "joints wrist_1_joint, wrist_2_joint, wrist_3_joint (wrist_1_link, wrist_2_link, wrist_3_link have no mass)");
  // An armature on each of those joints makes M regular again.
  for (int k = 3; k < 6; ++k) wrist.joints[k].armature = GiNaC::numeric(1, 100);
  CHECK(!generate(wrist).singular);
}

TEST_CASE("a link with mass but none about its joint's axis: a point mass on the axis of the last joint") {
  model::Model m = load_robot("planar_2r");
  m.joints[1].link.com = model::vec3(0, 0, 0);  // link 2's point mass on joint 2's axis
  const emit::Header h = generate(m);
  REQUIRE(h.singular);
  CHECK(h.singular->joints == std::vector<int>{1});
  CHECK(h.singular->every_parameter);
  CHECK(h.singular->text == "joint joint2 (the links it moves have no inertia about its axis)");
}

TEST_CASE("no robot of robots/ has a singular M") {
  for (const char* name : {"planar_2r", "scara", "puma560", "stanford_arm", "cartesian_ppp"}) {
    CAPTURE(name);
    CHECK(!generate(load_robot(name)).singular);
  }
}

TEST_CASE("generate on the command line: a singular M exits 0 with one warning naming the joint and link") {
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string err = (dir / "stderr").string();
  CHECK(run(std::string(EOMGEN_CLI) + " generate '" + (singular_dir / "planar_2r_massless_link2.yaml").string() + "' -o '" +
            dir.string() + "' 2>'" + err + "'") == 0);
  const std::string message = read_text(err);
  CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  CHECK(contains(message, "eomgen: warning: "));
  CHECK(contains(message, "M is singular in joint joint2 (link2 has no mass)"));
  CHECK(contains(read_text(dir / "planar_2r_massless_link2.hpp"), "constexpr bool has_forward_dynamics = false;"));
}
