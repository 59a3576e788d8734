// --param (description/params.hpp): which quantities become parameters, with what defaults and
// names; the description's others folded; a payload kept apart from the link's body and merged
// right by to_runtime; and every wrong name refused in one line, by the library and the CLI.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "description/inertia.hpp"
#include "description/load.hpp"
#include "emit/cpp/backend.hpp"
#include "error.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

namespace {

using eomgen::model::Model;
using eomgen::testing::contains;

Model load(const std::string& path, const std::string& params) {
  eomgen::description::LoadOptions options;
  options.params = params;
  return eomgen::description::load(path, options);
}

std::vector<std::string> names(const Model& m) {
  std::vector<std::string> out;
  for (const auto& p : m.parameters) out.push_back(p.name);
  return out;
}

const std::string ur5 = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/ur5.urdf";

/// The message of the DescriptionError that loading with `params` throws ("" if none).
std::string error_of(const std::string& path, const std::string& params) {
  try {
    load(path, params);
  } catch (const eomgen::DescriptionError& e) {
    CHECK(e.field() == "--param");
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("--param: the named quantities become parameters in the order named, the YAML's others folded") {
  const Model m = load("robots/planar_2r.yaml", "payload.mass,m2,gravity");
  CHECK(names(m) == std::vector<std::string>{"payload_mass", "m2", "gravity_x", "gravity_y", "gravity_z"});
  CHECK(m.parameter("gravity_y")->value == doctest::Approx(-9.81).epsilon(1e-12));
  CHECK(m.parameter("payload_mass")->value == 0);
  CHECK(m.parameter("payload_mass")->unit == "kg");
  // m1, l1 and l2 are numbers now; m2 is still the symbol.
  const Model plain = eomgen::description::load("robots/planar_2r.yaml");
  REQUIRE(plain.parameter("m1"));
  CHECK(!m.joints[0].link.mass.has(plain.parameter("m1")->symbol));
  CHECK(GiNaC::is_a<GiNaC::numeric>(m.joints[0].link.mass));
  CHECK(m.joints[1].link.mass.is_equal(m.parameter("m2")->symbol));
  CHECK(GiNaC::is_a<GiNaC::numeric>(m.joints[1].origin.p(0, 0)));
  // The payload: one body attached to the tip's link, its mass the parameter.
  REQUIRE(m.joints[1].attached.size() == 1);
  CHECK(m.joints[1].attached[0].mass.is_equal(m.parameter("payload_mass")->symbol));
  CHECK(m.gravity(1, 0).is_equal(m.parameter("gravity_y")->symbol));
  // At the defaults, the same robot.
  eomgen::Model<double> a = eomgen::model::to_runtime(m), b = eomgen::model::to_runtime(plain);
  eomgen::Data<double> da(a), db(b);
  const Eigen::Vector2d q(0.3, -1.1), qd(0.7, 0.2), qdd(-0.4, 1.3);
  CHECK(eomgen::testing::rel_error(eomgen::rnea(a, da, q, qd, qdd), eomgen::rnea(b, db, q, qd, qdd)) < 1e-14);
}

TEST_CASE("--param: a payload's mass, centre and inertia merge like a body on the tip link") {
  const Model m = load(ur5, "payload.mass,payload.com,payload.inertia");
  CHECK(names(m).size() == 10);
  CHECK(m.parameter("payload_com_z"));
  CHECK(m.parameter("payload_iyz"));
  // to_runtime at a payload: the link's mass grows by it, its centre moves toward it.
  GiNaC::exmap values = m.defaults();
  values[m.parameter("payload_mass")->symbol] = 2.0;
  values[m.parameter("payload_com_z")->symbol] = 0.1;
  values[m.parameter("payload_izz")->symbol] = 0.01;
  const eomgen::Model<double> with = eomgen::model::to_runtime(m, values), without = eomgen::model::to_runtime(m);
  const auto last = static_cast<std::size_t>(m.dof() - 1);
  CHECK(with.G[last].m == doctest::Approx(without.G[last].m + 2.0).epsilon(1e-12));
  // And like the loaders' own merge of two bodies (description::combine, Steiner's theorem): the
  // same M and g with the payload folded into the link's body by hand.
  Model folded = eomgen::description::load(ur5);
  eomgen::model::Body payload;
  payload.mass = 2;
  payload.com = eomgen::model::vec3(0, 0, GiNaC::numeric(1, 10));
  payload.inertia = eomgen::model::zero3();
  payload.inertia(2, 2) = GiNaC::numeric(1, 100);
  eomgen::model::Body& link = folded.joints[last].link;
  link = eomgen::description::combine({link, eomgen::description::transform_body(payload, folded.tips[0].pose)}, folded.defaults());
  const eomgen::Model<double> by_hand = eomgen::model::to_runtime(folded);
  eomgen::Data<double> d1(with), d2(by_hand);
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -1.2, 0.8, 2.1, -0.4, 1.7).finished();
  CHECK(eomgen::testing::rel_error(eomgen::crba(with, d1, q), eomgen::crba(by_hand, d2, q)) < 1e-12);
  CHECK(eomgen::testing::rel_error(eomgen::gravity_vector(with, d1, q), eomgen::gravity_vector(by_hand, d2, q)) < 1e-12);
}

TEST_CASE("--param: LINK.mass, LINK.com and LINK.inertia make a moving link's body parameters") {
  const Model m = load(ur5, "wrist_3_link.mass,forearm_link.com,forearm_link.inertia");
  CHECK(names(m) == std::vector<std::string>{"wrist_3_link_mass", "forearm_link_com_x", "forearm_link_com_y", "forearm_link_com_z",
                                            "forearm_link_ixx", "forearm_link_ixy", "forearm_link_ixz", "forearm_link_iyy",
                                            "forearm_link_iyz", "forearm_link_izz"});
  CHECK(m.parameter("wrist_3_link_mass")->value == doctest::Approx(0.1879).epsilon(1e-12));
  CHECK(m.parameter("forearm_link_com_z")->value == doctest::Approx(0.25).epsilon(1e-12));
  const Model plain = eomgen::description::load(ur5);
  CHECK(m.parameter("forearm_link_izz")->value == doctest::Approx(eomgen::model::evaluate(plain.joints[2].link.inertia(2, 2), {})).epsilon(1e-12));
}

TEST_CASE("--param: base.* makes a floating base's body parameters, payload@FRAME.* a payload at any tip frame") {
  eomgen::description::LoadOptions options;
  options.floating_base = true;
  options.params = "base.mass,base.com,payload@HR_FOOT.mass,payload@FL_FOOT.mass,payload@HR_FOOT.com";
  const std::string solo = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/solo12.urdf";
  const Model m = eomgen::description::load(solo, options);
  CHECK(names(m) == std::vector<std::string>{"base_mass", "base_com_x", "base_com_y", "base_com_z", "payload_HR_FOOT_mass",
                                            "payload_FL_FOOT_mass", "payload_HR_FOOT_com_x", "payload_HR_FOOT_com_y",
                                            "payload_HR_FOOT_com_z"});
  options.params.reset();
  const Model plain = eomgen::description::load(solo, options);
  CHECK(m.parameter("base_mass")->value == doctest::Approx(eomgen::model::evaluate(plain.base.mass, {})).epsilon(1e-12));
  CHECK(m.base.mass.is_equal(m.parameter("base_mass")->symbol));
  CHECK(contains(m.parameter("payload_HR_FOOT_mass")->description.raw(), "in tip frame HR_FOOT on link HR_LOWER_LEG"));
  // Each payload on its foot's link; at the defaults (no payload) the same robot.
  const auto link_of = [&](const std::string& frame) {
    for (const auto& t : m.tips)
      if (t.name.raw() == frame) return static_cast<std::size_t>(t.link);
    FAIL("no tip frame " << frame);
    return std::size_t{0};
  };
  CHECK(m.joints[link_of("HR_FOOT")].attached.size() == 1);
  CHECK(m.joints[link_of("FL_FOOT")].attached.size() == 1);
  eomgen::Model<double> a = eomgen::model::to_runtime(m), b = eomgen::model::to_runtime(plain);
  eomgen::Data<double> da(a), db(b);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(19, 0.3), qd = Eigen::VectorXd::Constant(18, -0.7), qdd = Eigen::VectorXd::Constant(18, 0.4);
  q.segment<4>(3) = Eigen::Vector4d(0.1, -0.2, 0.3, 0.9).normalized();
  CHECK(eomgen::testing::rel_error(eomgen::rnea(a, da, q, qd, qdd), eomgen::rnea(b, db, q, qd, qdd)) < 1e-14);
  // A trunk of 2 kg: the base's mass in the runtime model, the robot's total mass grown by the difference.
  GiNaC::exmap values = m.defaults();
  values[m.parameter("base_mass")->symbol] = 2.0;
  values[m.parameter("payload_FL_FOOT_mass")->symbol] = 0.5;
  const eomgen::Model<double> heavy = eomgen::model::to_runtime(m, values);
  CHECK(heavy.G_base.m == doctest::Approx(2.0).epsilon(1e-15));
  CHECK(eomgen::total_mass(heavy) == doctest::Approx(eomgen::total_mass(b) + 2.0 - b.G_base.m + 0.5).epsilon(1e-14));
}

TEST_CASE("--param: base.* and payload@FRAME.* refused where they mean nothing, each in one line") {
  const std::string solo = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/solo12.urdf";
  const auto floating_error = [&](const std::string& params) {
    eomgen::description::LoadOptions options;
    options.floating_base = true;
    options.params = params;
    try {
      eomgen::description::load(solo, options);
    } catch (const eomgen::DescriptionError& e) {
      CHECK(e.field() == "--param");
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(contains(error_of(ur5, "base.mass"), "'base.mass': the base is fixed (no --floating-base), so its body moves nothing"));
  CHECK(contains(floating_error("payload@NOPE.mass"), "no tip frame is named 'NOPE'; the tip frames are FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT"));
  CHECK(contains(floating_error("payload.mass,payload@FL_FOOT.com"), "payload and payload@FL_FOOT name the same tip frame"));
  CHECK(contains(floating_error("base.size"), "'base.size': a body's quantity is mass, com or inertia, found 'size'"));
  CHECK(contains(floating_error("payload@FR_FOOT.com"), "payload@FR_FOOT.com and payload@FR_FOOT.inertia need payload@FR_FOOT.mass too"));
  CHECK(contains(floating_error("trunk.mass"), "base.mass, base.com, base.inertia (the floating base)"));
  CHECK(contains(floating_error("trunk.mass"), "payload@FRAME.mass"));
  // The base link by its own name is the floating base.
  CHECK(floating_error("base_link.mass").empty());
}

TEST_CASE("--param: a wrong name is refused in one line that says what it may be") {
  CHECK(contains(error_of(ur5, "payload.mas"), "'payload.mas': a body's quantity is mass, com or inertia, found 'mas'"));
  CHECK(contains(error_of(ur5, "payloads.mass"), "'payloads.mass' is none of payload.mass, payload.com, payload.inertia (at tip frame tool0)"));
  CHECK(contains(error_of(ur5, "payloads.mass"), "wrist_3_link"));  // the links it may name
  CHECK(!contains(error_of(ur5, "payloads.mass"), "base.mass"));   // a fixed base has no body to name
  CHECK(contains(error_of("robots/planar_2r.yaml", "m3"), "the description's parameters (m1, m2, L1, L2, g)"));
  CHECK(contains(error_of(ur5, "wrist_3_link.size"), "a body's quantity is mass, com or inertia, found 'size'"));
  CHECK(contains(error_of(ur5, "gravity,gravity"), "'gravity' is named twice"));
  CHECK(contains(error_of(ur5, "gravity,,payload.mass"), "an empty name"));
  CHECK(contains(error_of(ur5, "payload.com"), "need payload.mass too"));
  CHECK(contains(error_of(ur5, ""), "an empty name"));
}

TEST_CASE("--param: a generated header's Params hold exactly the named fields, as S, and the banner says how") {
  const Model m = load(ur5, "payload.mass,gravity");
  eomgen::emit::HeaderOptions options;
  options.name = "ur5p";
  options.source = "ur5.urdf";
  options.arguments = {"--param", "payload.mass,gravity"};
  const std::string text = eomgen::emit::generate_header(m, options).text;
  CHECK(contains(text, "template <class S> struct ParamsOf {\n  using Scalar = S;\n  S payload_mass = S(0.0);  // kg: the payload's mass, in tip frame tool0 on link wrist_3_link\n"));
  CHECK(contains(text, "  S gravity_z = S(-9.81);"));
  CHECK(contains(text, "using Params = ParamsOf<double>;"));
  CHECK(contains(text, "eomgen generate ur5.urdf --param payload.mass,gravity --name ur5p -o DIR"));
  CHECK(contains(text, "at the default Params"));  // gravity in the banner
  CHECK(contains(text, "S(p.payload_mass)"));
}

#ifdef EOMGEN_CLI
TEST_CASE("cli: --param with a wrong name exits 2 with one line and writes nothing") {
  const eomgen::testing::Scratch scratch;
  const std::string out = (scratch.dir / "out").string(), err = (scratch.dir / "err").string();
  const int status = eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' generate '" + ur5 + "' --param payloads.mass -o '" + out +
                                          "' 2>'" + err + "'");
  CHECK(status == 2);
  const std::string message = eomgen::testing::read_text(err);
  CHECK(std::count(message.begin(), message.end(), '\n') == 1);
  CHECK(contains(message, "--param: 'payloads.mass' is none of"));
  CHECK(!std::filesystem::exists(out + "/ur5.hpp"));
  // print shows the equations in the payload's symbol.
  const std::string text = (scratch.dir / "print").string();
  REQUIRE(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' print robots/planar_2r.yaml --param payload.mass --only M >'" + text + "'") == 0);
  CHECK(contains(eomgen::testing::read_text(text), "payload_mass"));
}
#endif
