// What the readers load with a warning and what they refuse, the same way for YAML and URDF:
// inertias slightly off physical (warning, --strict, --repair-inertia), angles near multiples of
// pi/2 (--snap-angles and its hint), names the structured form reserves, and hostile input
// (deep nesting, huge exact numbers, values that overflow the dynamics) refused with one line
// at the field instead of a crash or a hang. Deep and long inputs are built here, not committed
// (but for the one fuzz/regressions/urdf/ keeps, read from there).
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "description/checks.hpp"
#include "error.hpp"
#include "description/inertia.hpp"
#include "description/load.hpp"
#include "description/urdf.hpp"
#include "description/yaml_description.hpp"
#include "emit/yaml_writer.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

namespace fs = std::filesystem;
using namespace eomgen;
using description::LoadOptions;

namespace {

using testing::Scratch;

/// The message of the DescriptionError that loading throws ("" and a failure when none).
template <class Load>
std::string error_of(Load&& load) {
  try {
    load();
  } catch (const DescriptionError& e) {
    return e.what();
  }
  FAIL_CHECK("loaded without an error");
  return "";
}

using eomgen::testing::contains;

LoadOptions strict() {
  LoadOptions o;
  o.strict = true;
  return o;
}
LoadOptions repair() {
  LoadOptions o;
  o.repair_inertia = true;
  return o;
}
LoadOptions snap(double tolerance) {
  LoadOptions o;
  o.snap_angles = tolerance;
  return o;
}

/// A one-joint YAML robot whose link has the inertia `inertia` (a YAML map) and mass `mass`.
std::string one_joint_yaml(const std::string& inertia, const std::string& mass = "1", const std::string& extra = "") {
  return "name: r\n" + extra + "kinematics: frames\njoints:\n  - name: a\n    type: revolute\n    axis: [0, 0, 1]\n"
         "    link:\n      mass: " + mass + "\n      inertia: " + inertia + "\n";
}

/// A URDF of a base and one revolute joint; `links` and `joint_extra` are added as written.
std::string one_joint_urdf(const std::string& l1_inertia, const std::string& base_inertial = "",
                           const std::string& joint_extra = "", const std::string& robot_name = "r") {
  return "<robot name=\"" + robot_name + "\">\n<link name=\"base\">" + base_inertial +
         "</link>\n"
         "<link name=\"arm_1_link\"><inertial><mass value=\"1.563428\"/><origin xyz=\"0.061191 -0.022397 -0.012835\"/>\n"
         "  <inertia " + l1_inertia + "/></inertial></link>\n"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm_1_link\"/>" + joint_extra +
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n</robot>\n";
}

// TIAGo's arm_1_link as published (pal-robotics/tiago_robot at 9c460fb,
// tiago_description/urdf/arm/arm.urdf.xacro, Apache-2.0): its principal moments miss the triangle
// inequality by about 2% of the largest.
const std::string tiago_arm_1 = R"(ixx="0.002471" ixy="-0.001809" ixz="-0.001202" iyy="0.006132" iyz="0.000494" izz="0.006704")";

Eigen::Matrix3d numeric_inertia(const model::Model& m, int joint = 0) {
  return model::evaluate_mat3(m.joints.at(static_cast<std::size_t>(joint)).link.inertia, m.defaults());
}

}  // namespace

TEST_CASE("inertias slightly off physical: a warning by default, an error under --strict, repaired on request") {
  Scratch scratch;
  const std::string text = one_joint_urdf(tiago_arm_1);
  const std::string path = scratch.write("tiago_arm_1.urdf", text);
  const std::string where = path + ":3:1: warning: link[arm_1_link].inertial.inertia: ";

  const model::Model loaded = description::load(path);
  REQUIRE(loaded.warnings.size() == 1);
  const std::string& warning = loaded.warnings[0];
  CAPTURE(warning);
  CHECK(warning.rfind(where, 0) == 0);
  CHECK(contains(warning, "violates the triangle inequality"));
  CHECK(contains(warning, "missed by"));
  CHECK(warning.find('\n') == std::string::npos);
  // Loaded as written.
  CHECK(numeric_inertia(loaded)(0, 0) == doctest::Approx(0.002471).epsilon(1e-12));

  const std::string refused = error_of([&] { description::load(path, strict()); });
  CHECK(refused.rfind(path + ":3:1: link[arm_1_link].inertial.inertia: ", 0) == 0);
  CHECK(contains(refused, "--strict"));
  CHECK(contains(refused, "triangle inequality"));

  const model::Model repaired = description::load(path, repair());
  REQUIRE(repaired.warnings.size() == 2);
  CHECK(contains(repaired.warnings[0], "repaired"));
  CHECK(contains(repaired.warnings[0], "Frobenius distance"));
  // And what the repair does to M, at three states.
  CHECK(repaired.warnings[1].rfind(path + ": warning: --repair-inertia: the repairs change M by at most ", 0) == 0);
  CHECK(contains(repaired.warnings[1], "its largest entry is"));
  const Eigen::Matrix3d I = numeric_inertia(repaired);
  CHECK(description::check_inertia(I).verdict == description::InertiaCheck::Verdict::physical);
  // Near the original: moved by less than the 2% the moments were off.
  CHECK((I - numeric_inertia(loaded)).norm() < 0.03 * numeric_inertia(loaded).norm());
}

TEST_CASE("a negative principal moment beyond rounding is not physical, however small: a warning, refused under --strict") {
  using Verdict = description::InertiaCheck::Verdict;
  // Beside moments of 1, -1e-10 is no rounding of a double; -1e-17 is (of the order of an ulp of 1).
  CHECK(description::check_inertia(Eigen::Vector3d(1, 1, -1e-10).asDiagonal()).verdict == Verdict::non_physical);
  CHECK(description::check_inertia(Eigen::Vector3d(1, 1, -1e-13).asDiagonal()).verdict == Verdict::non_physical);
  CHECK(description::check_inertia(Eigen::Vector3d(1, 1, -1e-17).asDiagonal()).verdict == Verdict::physical);
  CHECK(description::check_inertia(Eigen::Vector3d(1, 1, -0.5).asDiagonal()).verdict == Verdict::indefinite);
  const std::string yaml = one_joint_yaml("{ixx: 1, iyy: 1, izz: -1e-10}");
  const model::Model loaded = description::parse_yaml(yaml, "r.yaml");
  REQUIRE(loaded.warnings.size() == 1);
  CHECK(loaded.warnings[0] ==
        "r.yaml:9:16: warning: joints[0].link.inertia: the inertia is not positive semi-definite: principal moments -1e-10, 1, "
        "1, missed by 1e-10 (1e-08% of the largest principal moment); loaded as written (--repair-inertia moves it to the "
        "nearest physical inertia, --strict refuses it)");
  CHECK(error_of([&] { description::parse_yaml(yaml, "r.yaml", strict()); }) ==
        "r.yaml:9:16: joints[0].link.inertia: expected a physical inertia (--strict), found one that is not positive "
        "semi-definite: principal moments -1e-10, 1, 1, missed by 1e-10 (1e-08% of the largest principal moment)");
  const model::Model repaired = description::parse_yaml(yaml, "r.yaml", repair());
  CHECK(std::abs(numeric_inertia(repaired)(2, 2)) < 1e-15);
  CHECK(description::check_inertia(numeric_inertia(repaired)).verdict == Verdict::physical);
  // The same in a URDF.
  Scratch scratch;
  const std::string urdf = scratch.write("negative.urdf", one_joint_urdf(R"(ixx="1" iyy="1" izz="-1e-10" ixy="0" ixz="0" iyz="0")"));
  CHECK(contains(error_of([&] { description::load(urdf, strict()); }),
                 "link[arm_1_link].inertial.inertia: expected a physical inertia (--strict), found "));
  REQUIRE(description::load(urdf).warnings.size() == 1);
  // A rod turned by an rpy has a zero moment computed in floating point: physical, no warning.
  const model::Model rod = description::parse_yaml(
      one_joint_yaml("{rod: {length: 0.7, axis: z}, rotation: {rpy: [0.3, -1.2, 2.9]}}", "3.3"), "r.yaml", strict());
  CHECK(rod.warnings.empty());
}

TEST_CASE("the nearest physical inertia, by hand: moments (1, 1, 2.1) move to the plane l1 + l2 = l3") {
  // The projection of (1, 1, 2.1) onto x + y - z = 0 moves it by 0.1/3 along (1, 1, -1).
  const Eigen::Matrix3d I = Eigen::Vector3d(1, 1, 2.1).asDiagonal();
  const Eigen::Matrix3d nearest = description::nearest_physical_inertia(I);
  const Eigen::Matrix3d expected = Eigen::Vector3d(1 + 0.1 / 3, 1 + 0.1 / 3, 2.1 - 0.1 / 3).asDiagonal();
  CHECK((nearest - expected).norm() < 1e-12);
  // Rotated, the same: the principal axes are kept.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  CHECK((description::nearest_physical_inertia(R * I * R.transpose()) - R * expected * R.transpose()).norm() < 1e-12);
  // A negative moment goes to zero, and (0, 1, 1) is physical (a rod).
  const Eigen::Matrix3d negative = Eigen::Vector3d(-0.05, 1, 1).asDiagonal();
  CHECK((description::nearest_physical_inertia(negative) - Eigen::Matrix3d(Eigen::Vector3d(0, 1, 1).asDiagonal())).norm() <
        1e-12);
  // Physical ones are kept.
  const Eigen::Matrix3d box = Eigen::Vector3d(1, 2, 2.5).asDiagonal();
  CHECK((description::nearest_physical_inertia(box) - box).norm() < 1e-15);

  const model::Model m = description::parse_yaml(one_joint_yaml("{ixx: 1, iyy: 1, izz: 2.1}"), "r.yaml", repair());
  REQUIRE(m.warnings.size() == 1);
  CHECK(m.warnings[0].rfind("r.yaml:9:16: warning: joints[0].link.inertia: ", 0) == 0);
  CHECK((numeric_inertia(m) - expected).norm() < 1e-12);
}

TEST_CASE("inertias far off physical load as written with a warning, --strict lists them all, --repair-inertia takes any margin") {
  // 0.5 beside 0.01 and 0.01 (a CAD placeholder, a sensor cover): loaded as written, as Pinocchio does.
  const std::string yaml = one_joint_yaml("{ixx: 0.01, iyy: 0.01, izz: 0.5}");
  const model::Model loaded = description::parse_yaml(yaml, "r.yaml");
  REQUIRE(loaded.warnings.size() == 1);
  CHECK(loaded.warnings[0].rfind("r.yaml:9:16: warning: joints[0].link.inertia: the inertia violates the triangle inequality", 0) == 0);
  CHECK(contains(loaded.warnings[0], "0.01 + 0.01 < 0.5, missed by 0.48 (96% of the largest principal moment); loaded as written"));
  CHECK(numeric_inertia(loaded)(2, 2) == 0.5);
  CHECK(contains(error_of([&] { description::parse_yaml(yaml, "r.yaml", strict()); }), "expected a physical inertia (--strict)"));
  const model::Model repaired = description::parse_yaml(yaml, "r.yaml", repair());
  CHECK(description::check_inertia(numeric_inertia(repaired)).verdict == description::InertiaCheck::Verdict::physical);
  // Not symmetric: an error whatever the options.
  CHECK(contains(error_of([] {
                   description::parse_yaml(one_joint_yaml("{matrix: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}"), "r.yaml", repair());
                 }),
                 "not symmetric"));
  // A moment negative beyond rounding can make M indefinite: an error that says so, unless repaired.
  const std::string indefinite = one_joint_yaml("{ixx: 1, iyy: 1, izz: -0.5}");
  const std::string refused = error_of([&] { description::parse_yaml(indefinite, "r.yaml"); });
  CHECK(refused.rfind("r.yaml:9:16: joints[0].link.inertia: expected a physical inertia", 0) == 0);
  CHECK(contains(refused, "such a body can make M indefinite (--repair-inertia moves it to the nearest physical inertia)"));
  CHECK(numeric_inertia(description::parse_yaml(indefinite, "r.yaml", repair()))(2, 2) == doctest::Approx(0).epsilon(1e-12).scale(1));

  Scratch scratch;
  // A negative mass is refused on every link, in the model or not.
  const std::string base_negative = scratch.write(
      "base_negative.urdf",
      one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")", R"(<inertial><mass value="-3.7"/></inertial>)"));
  const std::string negative = error_of([&] { description::load(base_negative); });
  CHECK(negative.rfind(base_negative + ":2:1: link[base].inertial.mass: ", 0) == 0);
  CHECK(contains(negative, "found -3.7"));
  // Inertias are checked on the modelled bodies only: a base welded to the world is not one; set
  // free, it is.
  const std::string base_off = scratch.write(
      "base_off.urdf", one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")",
                                      R"(<inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0"/></inertial>)"));
  CHECK(description::load(base_off).warnings.empty());
  CHECK(description::load(base_off, strict()).warnings.empty());
  LoadOptions floating;
  floating.floating_base = true;
  const model::Model free_base = description::load(base_off, floating);
  REQUIRE(free_base.warnings.size() == 1);
  CHECK(contains(free_base.warnings[0], base_off + ":2:1: warning: link[base].inertial.inertia: the inertia violates"));
  // --strict: every offender in one error, the first its line and the others below it.
  const std::string both_off = scratch.write(
      "both_off.urdf", one_joint_urdf(tiago_arm_1, R"(<inertial><mass value="2"/><inertia ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0"/></inertial>)"));
  floating.strict = true;
  try {
    description::load(both_off, floating);
    FAIL("no DescriptionError under --strict");
  } catch (const DescriptionError& e) {
    const std::string message = e.what();
    CAPTURE(message);
    CHECK(message.rfind(both_off + ":2:1: link[base].inertial.inertia: expected a physical inertia (--strict)", 0) == 0);
    CHECK(contains(message, "(and 1 more errors, below)"));
    REQUIRE(e.details().size() == 1);
    CHECK(e.details()[0].rfind(both_off + ":3:1: error: link[arm_1_link].inertial.inertia: expected a physical inertia (--strict)", 0) == 0);
  }
}

TEST_CASE("--snap-angles: CAD angles near multiples of pi/2 become exact, each snap reported; a hint without it") {
  const std::string yaml = R"(name: r
kinematics: frames
joints:
  - name: a
    type: revolute
    origin: {xyz: [0, 0, 0.1], rpy: [1.5708, 0, 3.14159]}
    axis: [0, 0, 1]
    link: {mass: 1, com: [0.1, 0, 0]}
)";
  const model::Model plain = description::parse_yaml(yaml, "r.yaml");
  REQUIRE(plain.warnings.size() == 1);  // one hint for both angles
  CHECK(plain.warnings[0].rfind("r.yaml:6:38: warning: joints[0].origin.rpy[0]: 2 angles are within 0.001", 0) == 0);
  CHECK(contains(plain.warnings[0], "--snap-angles"));
  CHECK(!plain.joints[0].origin.R(1, 1).is_zero());  // cos(1.5708), a decimal

  const model::Model snapped = description::parse_yaml(yaml, "r.yaml", snap(1e-4));
  REQUIRE(snapped.warnings.size() == 2);
  CHECK(snapped.warnings[0] == "r.yaml:6:38: warning: joints[0].origin.rpy[0]: snapped 1.5708 to pi/2 (--snap-angles 0.0001)");
  CHECK(snapped.warnings[1] == "r.yaml:6:49: warning: joints[0].origin.rpy[2]: snapped 3.14159 to pi (--snap-angles 0.0001)");
  // The rotation is exact: Rz(pi) Rx(pi/2).
  const GiNaC::matrix expected(3, 3, GiNaC::lst{-1, 0, 0, 0, 0, 1, 0, 1, 0});
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) CHECK((snapped.joints[0].origin.R(r, c) - expected(r, c)).is_zero());
  // A tolerance smaller than the error leaves the angle (and then hints nothing: it was asked).
  // (1.5708 is 3.7e-6 from pi/2, 3.14159 is 2.7e-6 from pi.)
  CHECK(description::parse_yaml(yaml, "r.yaml", snap(1e-6)).warnings.empty());

  // DH angles too.
  const std::string dh = R"(name: r
kinematics: dh
convention: standard
joints:
  - {name: a, type: revolute, a: 0.1, alpha: -1.5708, theta: 0}
)";
  const model::Model dh_snapped = description::parse_yaml(dh, "dh.yaml", snap(1e-4));
  REQUIRE(dh_snapped.warnings.size() == 1);
  CHECK(contains(dh_snapped.warnings[0], "joints[0].alpha: snapped -1.5708 to -pi/2"));

  // URDF origins, on and off the chain.
  Scratch scratch;
  const std::string urdf = scratch.write(
      "cad.urdf", one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")", "", R"(<origin rpy="0 1.5708 0"/>)"));
  const model::Model u = description::load(urdf, snap(1e-4));
  REQUIRE(u.warnings.size() == 1);
  CHECK(contains(u.warnings[0], "joint[j1].origin.rpy[1]: snapped 1.5708 to pi/2"));
  CHECK(u.joints[0].origin.R(0, 0).is_zero());
  CHECK(description::load(urdf).warnings.size() == 1);  // the hint
  CHECK(contains(description::load(urdf).warnings[0], "1 angle is within"));
}

TEST_CASE("a URDF robot name that is not an identifier is sanitized, with a warning") {
  Scratch scratch;
  const std::string path =
      scratch.write("named.urdf", one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")", "", "", "my robot-1"));
  const model::Model m = description::load(path);
  CHECK(m.name == "my_robot_1");
  REQUIRE(m.warnings.size() == 1);
  CHECK(m.warnings[0].rfind(path + ":1:1: warning: robot.name: ", 0) == 0);
  CHECK(contains(m.warnings[0], "'my robot-1'"));
  CHECK(contains(m.warnings[0], "'my_robot_1'"));
}

TEST_CASE("a parameter or coordinate may be named like the structured form's own symbols (c1, s2, t0)") {
  // tests/data/names: the 2R's parameters c1, s2, t0, t3, t5 and coordinates c2, s1, which are
  // also the names of its sine and cosine leaves and of intermediate quantities. Kept symbolic,
  // they meet the DAG's own symbols in one expression; the structured form (symbol by symbol)
  // and the closed form must still agree with the runtime's Newton-Euler.
  const std::string path = std::string(EOMGEN_SOURCE_DIR) + "/tests/data/names/planar_2r_dag_names.yaml";
  CHECK_NOTHROW(description::load(path));
  CHECK(eomgen::testing::run(std::string(EOMGEN_CLI) + " verify '" + path + "' --param c1,s2,t0,t3,t5 --samples 200 --quiet >/dev/null") == 0);
  CHECK(eomgen::testing::run(std::string(EOMGEN_CLI) + " verify '" + path + "' --samples 200 --quiet >/dev/null") == 0);
  // What a person reads names the structured form's own symbols apart: its intermediate
  // quantities u0, u1, ... and its leaves sn1, cs1, ... where t, s and c are the description's.
  Scratch scratch;
  const std::string out = scratch.write("printed.txt", "");
  REQUIRE(eomgen::testing::run(std::string(EOMGEN_CLI) + " print '" + path + "' --structured --param c1,s2,t0,t3,t5 > '" + out + "'") == 0);
  // (after the head, whose list of parameters names the description's t0)
  const std::string whole = eomgen::testing::read_text(out), printed = whole.substr(whole.find("\n\n"));
  CHECK(contains(printed, "\n  sn\u2081 = sin(c\u2082)\n  cs\u2081 = cos(c\u2082)\n"));
  CHECK(contains(printed, "\n  u\u2080 = "));
  CHECK(!contains(printed, "\n  t\u2080 = "));
  CHECK(!contains(printed, "\n  c\u2081 = cos("));
  CHECK(!contains(printed, "\n  s\u2081 = sin("));
}

TEST_CASE("a value that is not real on the way is refused at load, with the field, even where it comes back real") {
  const auto refused = [](const std::string& mass, const std::string& extra = "") {
    return error_of([&] { description::parse_yaml(one_joint_yaml("point", mass, extra), "r.yaml"); });
  };
  const std::string rule = "; every value on the way must be, as the generated code computes in real numbers)";
  // Constants: i^2 = -1 is real, but the generated code cannot take the square root of -1.
  CHECK(refused("sqrt(-1)^2 + 2") ==
        "r.yaml:8:13: joints[0].link.mass: expected a finite real number, found 'sqrt(-1)^2 + 2' (sqrt(-1) is not real" + rule);
  CHECK(contains(refused("sqrt(-4)*sqrt(-4) + 5"), "(sqrt(-4) is not real" + rule));
  CHECK(contains(refused("abs(sqrt(-1))"), "(sqrt(-1) is not real" + rule));
  CHECK(contains(refused("exp(pi*sqrt(-1)) + 2"), "(sqrt(-1) is not real" + rule));
  CHECK(contains(refused("(-8)^(1/3)"), "((-8)^0.333333 is not real" + rule));
  CHECK(contains(refused("asin(2)"), "(asin(2) is not real" + rule));
  CHECK(contains(refused("acos(1 + 1/2)"), "(acos(1.5) is not real" + rule));
  CHECK(contains(refused("2 + 0*log(-3)"), "(log(-3) is not real" + rule));
  // Over the parameters: a part that is not real at their defaults, where the whole is.
  CHECK(refused("cos(sqrt(L))", "parameters: {L: -1}\n") ==
        "r.yaml:9:13: joints[0].link.mass: expected a finite real number, found 'cos(sqrt(L))' (sqrt(L) is 0+1.0*I at the "
        "parameters' defaults, not real" + rule);
  CHECK(contains(refused("sqrt(L)", "parameters: {L: -1}\n"), "found 'sqrt(L)' (which does not evaluate to a real number)"));
  // A parameter's own default, and any field, the same.
  CHECK(contains(error_of([] { description::parse_yaml(one_joint_yaml("point", "L", "parameters: {L: sqrt(-1)^2 + 3}\n"), "r.yaml"); }),
                 "r.yaml:2:17: parameters.L: expected a finite real number, found 'sqrt(-1)^2 + 3' (sqrt(-1) is not real"));
  const std::string dh = "name: r\nkinematics: dh\nconvention: standard\njoints:\n  - name: a\n    type: revolute\n"
                         "    a: 1\n    alpha: sqrt(-1)^2\n    link: {mass: 1, com: [0.5, 0, 0]}\n";
  CHECK(error_of([&] { description::parse_yaml(dh, "r.yaml"); }) ==
        "r.yaml:8:12: joints[0].alpha: expected a finite real number, found 'sqrt(-1)^2' (sqrt(-1) is not real" + rule);
  // Real throughout: kept as GiNaC keeps them.
  CHECK(description::parse_yaml(one_joint_yaml("point", "sqrt(2)^2"), "r.yaml").joints[0].link.mass == 2);
  CHECK(description::parse_yaml(one_joint_yaml("point", "sqrt(L)", "parameters: {L: 4}\n"), "r.yaml").joints.size() == 1);
  CHECK(description::parse_yaml(one_joint_yaml("point", "(-2)^3 + 9"), "r.yaml").joints[0].link.mass == 1);
  // On the command line: every command refuses it, generate as the others (it used to get as far
  // as the emitter, which said only that a complex number cannot be emitted).
  Scratch scratch;
  const std::string path = scratch.write("complex.yaml", dh);
  const std::string err = scratch.write("err", ""), out = (scratch.dir / "out").string();
  for (const std::string& command : std::vector<std::string>{"info", "print", "verify", "generate -o '" + out + "'"}) {
    CAPTURE(command);
    const std::string verb = command.substr(0, command.find(' '));
    const std::string rest = command.find(' ') == std::string::npos ? "" : command.substr(command.find(' '));
    CHECK(eomgen::testing::run("'" + std::string(EOMGEN_CLI) + "' " + verb + " '" + path + "'" + rest + " > /dev/null 2> '" + err + "'") == 2);
    CHECK(eomgen::testing::read_text(err) ==
          path + ":8:12: joints[0].alpha: expected a finite real number, found 'sqrt(-1)^2' (sqrt(-1) is not real" + rule + "\n");
  }
  CHECK(!fs::exists(out));
}

TEST_CASE("sin, cos and tan of an argument too large to evaluate reliably are refused, and so are such angles") {
  const auto refused = [](const std::string& mass, const std::string& extra = "") {
    return error_of([&] { description::parse_yaml(one_joint_yaml("point", mass, extra), "r.yaml"); });
  };
  // GiNaC's floating point made sin(1e100) 0, a mass that loaded (it is -0.37).
  CHECK(refused("sin(1e100)") ==
        "r.yaml:8:13: joints[0].link.mass: expected the argument of sin to be at most 1e+06 in magnitude, found 'sin(1e100)' "
        "(the argument of sin is 1e+100; beyond 1e+06, its rounding to floating point moves it by more than 1e-10, and sin of "
        "it is the rounding's)");
  CHECK(contains(refused("1 + cos(10^100)"), "expected the argument of cos to be at most 1e+06 in magnitude"));
  CHECK(contains(refused("2 + tan(-3e7)"), "(the argument of tan is -3e+07; beyond 1e+06"));
  // Over a parameter, at its default.
  CHECK(refused("2 + sin(a)", "parameters: {a: 1e20}\n") ==
        "r.yaml:9:13: joints[0].link.mass: expected the argument of sin to be at most 1e+06 in magnitude, found '2 + sin(a)' "
        "(sin(a) at the parameters' defaults: the argument of sin is 1e+20; beyond 1e+06, its rounding to floating point moves "
        "it by more than 1e-10, and sin of it is the rounding's)");
  // Within the bound, evaluated as written (sin(1e5) = 0.0357487979720165...).
  const model::Model fine = description::parse_yaml(one_joint_yaml("point", "1 + sin(1e5)"), "r.yaml");
  CHECK(model::evaluate(fine.joints[0].link.mass, fine.defaults()) == doctest::Approx(1.0357487979720165).epsilon(1e-15));
  // Angles become sines and cosines: the same bound, in the YAML (rpy, DH alpha) and the URDF.
  const std::string angle = "expected an angle of at most 1e+06 rad in magnitude (beyond, its rounding to floating point moves "
                            "it by more than 1e-10 rad, and its sine and cosine are the rounding's), found ";
  CHECK(error_of([] {
          description::parse_yaml("name: r\nparameters: {a: 1e25}\nkinematics: frames\njoints:\n  - {name: j, type: revolute, "
                                  "axis: [0, 0, 1], origin: {rpy: [0, a, 0]}, link: {mass: 1}}\n",
                                  "r.yaml");
        }) == "r.yaml:5:66: joints[0].origin.rpy[1]: " + angle + "1e+25 ('a')");
  CHECK(error_of([] {
          description::parse_yaml(
              "name: r\nkinematics: dh\nconvention: standard\njoints:\n  - {name: j, type: revolute, alpha: 1e7, link: {mass: 1}}\n",
              "r.yaml");
        }) == "r.yaml:5:38: joints[0].alpha: " + angle + "1e+07 ('1e7')");
  Scratch scratch;
  const std::string urdf = scratch.write(
      "far.urdf", one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")", "", R"(<origin rpy="0 0 -1e20"/>)"));
  CHECK(error_of([&] { description::load(urdf); }) == urdf + ":5:81: joint[j1].origin.rpy[2]: " + angle + "-1e+20");
  CHECK(description::parse_yaml("name: r\nkinematics: frames\njoints:\n  - {name: j, type: revolute, axis: [0, 0, 1], "
                                "origin: {rpy: [0, 1000, 0]}, link: {mass: 1}}\n",
                                "r.yaml")
            .joints.size() == 1);
}

TEST_CASE("hostile expressions are refused before GiNaC's parser sees them, quickly, with the field") {
  const auto refused = [](const std::string& mass) {
    return error_of([&] { description::parse_yaml(one_joint_yaml("point", mass), "r.yaml"); });
  };
  // Deep nesting (GiNaC's parser recursed once per level and overflowed the stack).
  const std::string parens = refused(std::string(400, '(') + "1" + std::string(400, ')'));
  CHECK(parens.rfind("r.yaml:8:13: joints[0].link.mass: expected an expression nested at most 50 deep", 0) == 0);
  CHECK(contains(refused(std::string(600, '-') + "1"), "nested at most 50 deep"));
  CHECK(contains(refused("sin(" + std::string(100, '(') + "1" + std::string(100, ')') + ")"), "nested at most"));
  // Long text.
  CHECK(contains(refused(std::string(20000, '-') + "1"), "expected an expression of at most 1000 characters, found 20001"));
  // Shallow nesting is fine.
  CHECK(description::parse_yaml(one_joint_yaml("point", "((((2))))/(-(-4))"), "r.yaml").joints[0].link.mass == GiNaC::numeric(1, 2));
  // Exact numbers that would take forever (2^(2^40) did not finish; 10^(10^8) took 15 s).
  CHECK(contains(refused("2^(2^40)"), "expected an exact value of at most 100000 bits"));
  CHECK(contains(refused("10^(10^8)"), "expected an exact value of at most 100000 bits"));
  CHECK(contains(refused("(1000001/1000000)^100000"), "expected an exact value of at most"));  // e^0.1, in 5e6 bits
  CHECK(contains(refused("1/((3^1000)^1000)"), "(which overflows a double)"));
  // What overflows a double in floating point, even where GiNaC would keep it exact or symbolic.
  CHECK(contains(refused("exp(2^1000)"), "expected a finite real number, found 'exp(2^1000)' (which overflows a double)"));
  // Braces (GiNaC's lists) are not expressions.
  CHECK(contains(refused("\"{{{1}}}\""), "expected a number or an expression over the parameters, found '{{{1}}}'"));
  // A power of a parameter is bounded (it may be expanded).
  CHECK(contains(error_of([] {
                   description::parse_yaml(one_joint_yaml("point", "(m + 1)^1000000", "parameters: {m: 1}\n"), "r.yaml");
                 }),
                 "expected an exponent of at most 16 on an expression over the parameters"));
  // Small exact powers stay exact.
  CHECK(description::parse_yaml(one_joint_yaml("point", "2^10/1024"), "r.yaml").joints[0].link.mass == 1);
}

TEST_CASE("values that overflow the dynamics are refused at load, with the field, derived ones included") {
  const auto refused = [](const std::string& yaml) { return error_of([&] { description::parse_yaml(yaml, "r.yaml"); }); };
  CHECK(refused(one_joint_yaml("point", "m1", "parameters: {m1: 1e308}\n"))
            .rfind("r.yaml:2:18: parameters.m1: expected a magnitude of at most 1e+30", 0) == 0);
  const std::string com = refused(
      "name: r\nkinematics: frames\njoints:\n  - {name: a, type: revolute, axis: [0, 0, 1], link: {mass: 1, com: [1e200, 0, 0]}}\n");
  CHECK(contains(com, "joints[0].link.com[0]: expected a magnitude of at most 1e+30"));
  // Each value within bounds, their product not: the body the dynamics use is checked.
  const std::string derived = refused(
      "name: r\nkinematics: frames\njoints:\n  - {name: a, type: revolute, axis: [0, 0, 1], link: {mass: 1e20, com: [1e15, 0, 0]}}\n");
  CHECK(derived.rfind("r.yaml:4:54: joints[0].link: the mass times the centre of mass: expected a magnitude of at most", 0) == 0);

  Scratch scratch;
  // Two 1e308 masses merged through a fixed joint gave "Junk after number: +"inf"".
  const std::string merged = scratch.write("merged.urdf", R"(<robot name="r">
<link name="base"/>
<link name="l1"><inertial><mass value="1e308"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<link name="l2"><inertial><mass value="1e308"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
<joint name="f" type="fixed"><parent link="l1"/><child link="l2"/></joint>
</robot>
)");
  CHECK(error_of([&] { description::load(merged); }).rfind(merged + ":3:27: link[l1].inertial.mass: expected a magnitude", 0) == 0);
  const std::string merged_derived = scratch.write("merged_derived.urdf", R"(<robot name="r">
<link name="base"/>
<link name="l1"><inertial><mass value="1e29"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<link name="l2"><inertial><mass value="1e29"/><origin xyz="1e20 0 0"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
<joint name="f" type="fixed"><parent link="l1"/><child link="l2"/></joint>
</robot>
)");
  CHECK(error_of([&] { description::load(merged_derived); }).rfind(merged_derived + ":3:1: link[l1].inertial: ", 0) == 0);
}

TEST_CASE("URDF is checked like YAML: limits, friction, axes; convert never writes a YAML eomgen refuses") {
  Scratch scratch;
  const std::string physical = R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")";
  const auto urdf_error = [&](const std::string& name, const std::string& joint) {
    std::string text = one_joint_urdf(physical);
    const std::string limit = R"(<limit lower="-1" upper="1" effort="10" velocity="1"/>)";
    text.replace(text.find(limit), limit.size(), joint);
    const std::string path = scratch.write(name + ".urdf", text);
    return error_of([&] { description::load(path); });
  };
  CHECK(contains(urdf_error("reversed", R"(<limit lower="1" upper="-1" effort="10" velocity="1"/>)"),
                 "joint[j1].limit: expected lower <= upper, found lower 1 > upper -1"));
  CHECK(contains(urdf_error("velocity", R"(<limit lower="-1" upper="1" effort="10" velocity="-1"/>)"),
                 "joint[j1].limit.velocity: expected a value >= 0, found -1"));
  CHECK(contains(urdf_error("effort", R"(<limit lower="-1" upper="1" effort="-10" velocity="1"/>)"),
                 "joint[j1].limit.effort: expected a value >= 0, found -10"));
  CHECK(contains(urdf_error("damping", R"(<limit lower="-1" upper="1" effort="10" velocity="1"/><dynamics damping="-0.5"/>)"),
                 "joint[j1].dynamics.damping: expected a value >= 0, found -0.5"));
  CHECK(contains(urdf_error("friction", R"(<limit lower="-1" upper="1" effort="10" velocity="1"/><dynamics friction="-1"/>)"),
                 "joint[j1].dynamics.friction: expected a value >= 0, found -1"));
  // An axis of norm 1e200 overflowed to a zero axis; one of 1e-200 underflows.
  const auto axis_error = [&](const std::string& name, const std::string& axis) {
    std::string text = one_joint_urdf(physical);
    text.replace(text.find("<axis xyz=\"0 0 1\"/>"), 19, "<axis xyz=\"" + axis + "\"/>");
    const std::string path = scratch.write(name + ".urdf", text);
    return error_of([&] { description::load(path); });
  };
  CHECK(contains(axis_error("huge_axis", "0 0 1e200"), "joint[j1].axis: expected a magnitude of at most 1e+30"));
  CHECK(contains(axis_error("tiny_axis", "0 0 1e-200"), "joint[j1].axis: expected an axis of non-zero length"));
  // A joint off the chain is checked too.
  std::string off_chain = one_joint_urdf(physical);
  off_chain.insert(off_chain.find("</robot>"),
                   "<link name=\"side\"/><joint name=\"side_joint\" type=\"fixed\"><parent link=\"base\"/>"
                   "<child link=\"side\"/><limit lower=\"2\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n");
  const std::string off_path = scratch.write("off_chain.urdf", off_chain);
  CHECK(contains(error_of([&] { description::load(off_path); }), "joint[side_joint].limit: expected lower <= upper"));

  // Everything the URDF reader accepts, convert writes as a YAML the YAML reader accepts: an
  // inertia slightly off stays slightly off (the same warning), a repaired one is physical.
  const std::string tiago = scratch.write("tiago.urdf", one_joint_urdf(tiago_arm_1));
  const model::Model as_written = description::load(tiago);
  const model::Model back = description::parse_yaml(emit::write_yaml(as_written), "converted.yaml");
  REQUIRE(back.warnings.size() == 1);
  CHECK(contains(back.warnings[0], "converted.yaml:15:16: warning: joints[0].link.inertia: the inertia violates the triangle inequality"));
  CHECK(description::parse_yaml(emit::write_yaml(description::load(tiago, repair())), "converted.yaml").warnings.empty());
  for (const std::string& path : eomgen::testing::vendor_arm_urdfs()) {
    if (fs::path(path).stem() == "panda_with_fingers") continue;
    CAPTURE(path);
    const model::Model from_urdf = description::load(path);
    CHECK_NOTHROW(description::parse_yaml(emit::write_yaml(from_urdf), "converted.yaml"));
  }
}

TEST_CASE("convert of a DH robot whose frames form would break the bounds: refused at the joint, nothing written") {
  // Standard DH with a = 1e30: the link's frame {1} is 1e30 m from joint 1's axis, within the
  // bounds; the frames form moves the joint frame onto the axis, the centre of mass 1e30 m out
  // and the inertia about the frame to 1e60.
  const std::string dh = R"(name: far
kinematics: dh
convention: standard
joints:
  - name: j1
    type: revolute
    a: 1e30
    link: {name: l1, mass: 1, com: [0.5, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
  - name: j2
    type: revolute
    a: 1
    link: {name: l2, mass: 1, com: [0.5, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}}
)";
  Scratch scratch;
  const std::string path = scratch.write("far.yaml", dh);
  const model::Model m = description::load(path);  // the DH description itself is within the bounds
  const std::string expected = path + ":5:5: as eomgen's YAML (the frames form, each joint frame on its axis) this robot would be "
                                      "refused: joints[0].link: the inertia about the joint frame: expected a magnitude of at most "
                                      "1e+30 (the equations of motion would overflow), found 1e+60";
  CHECK(error_of([&] { emit::write_yaml(m); }) == expected);
  const std::string out = (scratch.dir / "far_frames.yaml").string(), err = (scratch.dir / "err").string();
  CHECK(testing::run("'" + std::string(EOMGEN_CLI) + "' convert '" + path + "' -o '" + out + "' 2>'" + err + "'") == 2);
  CHECK(testing::read_text(err) == expected + "\n");
  CHECK(!fs::exists(out));
  // Within what the frames form can hold (a = 1e10: the inertia about the joint frame 1e20), it
  // converts, and what it writes loads.
  std::string near = dh;
  near.replace(near.find("1e30"), 4, "1e10");
  const model::Model m_near = description::parse_yaml(near, "near.yaml");
  CHECK_NOTHROW(description::parse_yaml(emit::write_yaml(m_near), "converted.yaml"));
}

TEST_CASE("URDFs that crashed or took minutes: deep nesting, long fixed chains") {
  Scratch scratch;
  // 30,000 nested elements overflowed TinyXML's recursion; tinyxml2 stops at the element 99 deep
  // (the 98th <a>), whose content it would read next.
  std::string deep = "<robot name=\"r\">\n";
  for (int k = 0; k < 30000; ++k) deep += "<a>";
  for (int k = 0; k < 30000; ++k) deep += "</a>";
  deep += "</robot>\n";
  const std::string deep_path = scratch.write("deep.urdf", deep);
  const std::string message = error_of([&] { description::load(deep_path); });
  CHECK(message == deep_path + ":2:292: expected elements nested at most 64 deep (a URDF has a few levels), found an "
                               "element nested 99 deep");
  // Between 64 and tinyxml2's bound, the first element too deep, by name.
  std::string deeper = "<robot name=\"r\">\n";
  for (int k = 2; k < 65; ++k) deeper += "<a>";
  deeper += "\n\t<b/>";
  for (int k = 2; k < 65; ++k) deeper += "</a>";
  const std::string deeper_path = scratch.write("deeper.urdf", deeper + "</robot>\n");
  CHECK(error_of([&] { description::load(deeper_path); }) ==
        deeper_path + ":3:2: expected elements nested at most 64 deep (a URDF has a few levels), found <b> nested 65 deep");
  // 64 levels are read (and urdfdom finds no link).
  std::string deep_enough = "<robot name=\"r\">";
  for (int k = 2; k <= 64; ++k) deep_enough += "<a>";
  for (int k = 2; k <= 64; ++k) deep_enough += "</a>";
  const std::string deep_enough_path = scratch.write("deep_enough.urdf", deep_enough + "</robot>\n");
  CHECK(contains(error_of([&] { description::load(deep_enough_path); }), "urdfdom cannot read it: No link elements"));
  // Comments and attributes with '>' do not count as nesting.
  const std::string commented = scratch.write(
      "commented.urdf", "<!-- <a><a><a> -->\n" + one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")"));
  CHECK_NOTHROW(description::load(commented));

  // One revolute joint, then 3,000 fixed ones: the recursive merge overflowed the stack (at 10,000)
  // after a quadratic loop check.
  std::string chain = "<robot name=\"r\">\n<link name=\"base\"/>\n";
  const std::string inertial = R"(<inertial><mass value="0.001"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>)";
  chain += "<link name=\"l0\">" + inertial + "</link>\n";
  chain += R"(<joint name="j0" type="continuous"><parent link="base"/><child link="l0"/><axis xyz="0 0 1"/></joint>)" "\n";
  const int fixed = 3000;
  for (int k = 1; k <= fixed; ++k)
    chain += "<link name=\"l" + std::to_string(k) + "\">" + inertial + "</link><joint name=\"f" + std::to_string(k) +
             "\" type=\"fixed\"><parent link=\"l" + std::to_string(k - 1) + "\"/><child link=\"l" + std::to_string(k) +
             "\"/><origin xyz=\"0 0 0.001\"/></joint>\n";
  chain += "</robot>\n";
  const std::string chain_path = scratch.write("fixed_chain.urdf", chain);
  const model::Model m = description::load(chain_path);
  REQUIRE(m.dof() == 1);
  const GiNaC::exmap values = m.defaults();
  CHECK(model::evaluate(m.joints[0].link.mass, values) == doctest::Approx(0.001 * (fixed + 1)).epsilon(1e-12));
  // The centre of mass of equal masses at 0, 0.001, ..., 3 m: halfway.
  CHECK(model::evaluate(m.joints[0].link.com(2, 0), values) == doctest::Approx(0.001 * fixed / 2).epsilon(1e-9));
}

/// `unit` `count` times.
std::string times(const std::string& unit, int count) {
  std::string out;
  out.reserve(unit.size() * static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) out += unit;
  return out;
}

TEST_CASE("URDFs 100,000 levels deep, wherever the nesting hides: one error line, exit status 2, no crash") {
  // TinyXML 1 (urdfdom's parser) reads nested elements by recursion and overflowed the stack on
  // each of these while the files it reads were the files themselves. Where the levels are
  // elements of the XML, they are refused at the bound, whatever markup is around them; where they
  // are inside a node (a processing instruction, a comment, CDATA, an attribute value), or where
  // only TinyXML would have nested them (a character reference or a UTF-8 lead byte that runs over
  // an end tag), they are no levels and the file is read as XML reads it.
  const int n = 100000;
  struct DeepCase {
    const char* what;
    std::string text;
    bool levels;  // the 100,000 levels are elements: the message is the depth bound
  };
  const std::string robot = "<robot name=\"r\">";
  const std::vector<DeepCase> cases = {
      {"plain elements", robot + times("<a>", n) + times("</a>", n) + "</robot>", true},
      {"after a processing instruction with '>'",
       "<?xml version=\"1.0\"?><?pi > <a> ?>" + robot + times("<a>", n) + times("</a>", n) + "</robot>", true},
      {"a comment with tags at every level", robot + times("<a><!-- --> <a> <!-- > </a> -->", n) + "</robot>", true},
      {"CDATA with an end tag at every level", robot + times("<a><![CDATA[</a>]]>", n) + "</robot>", true},
      {"a DOCTYPE whose internal subset holds them (the tag ends at the first '>')",
       "<!DOCTYPE robot [ <!ENTITY e \"" + times("<a>", n) + "\"> ]><robot/>", true},
      {"attribute values with '<' and '>' at every level",
       robot + times("<a x=\"</a>\" y='<!--' z=\">\">", n) + "</robot>", true},
      {"inside a processing instruction that TinyXML ends at the first '>'",
       "<?xml version=\"1.0\"?><?pi > " + times("<a>", n) + " ?><robot/>", false},
      {"inside a comment", "<!-- " + times("<a>", n) + " --><robot/>", false},
      {"inside CDATA", "<robot><![CDATA[" + times("<a>", n) + "]]></robot>", false},
      {"inside an attribute value", "<robot name=\"" + times("<a>", n) + "\"/>", false},
      {"siblings that a character reference runs together for TinyXML",
       "<robot>" + times("<a>&#x</a>x1;", n) + "</robot>", false},
      {"siblings that a UTF-8 lead byte runs together for TinyXML", "<robot>" + times("<a>\xf0</a>", n) + "</robot>", false},
  };
  Scratch scratch;
  const std::string bound = "expected elements nested at most 64 deep (a URDF has a few levels)";
  for (const DeepCase& c : cases) {
    CAPTURE(std::string(c.what));
    const std::string path = scratch.write("deep.urdf", c.text);
    const std::string message = error_of([&] { description::load(path); });
    CAPTURE(message);
    CHECK(message.rfind(path + ":1:", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
    CHECK(contains(message, bound) == c.levels);
    const std::string err = (scratch.dir / "err.txt").string();
    CHECK(testing::run("'" + std::string(EOMGEN_CLI) + "' info '" + path + "' >/dev/null 2>'" + err + "'") == 2);
    CHECK(testing::read_text(err) == message + "\n");
  }
  // Levels that are no elements are no levels: around a robot, it loads.
  const std::string arm = one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")");
  for (const std::string& text :
       {"<?xml version=\"1.0\"?><?pi > " + times("<a>", n) + " ?>" + arm,
        std::string(arm).insert(arm.find("<link"), times("<a>&#x</a>x1;", n) + times("<a>\xf0</a>", n))}) {
    const std::string path = scratch.write("hidden.urdf", text);
    CHECK(description::load(path).dof() == 1);
  }
  // The processing instruction as a kept file (fuzz/regressions/urdf/, replayed by the fuzz
  // regressions test too): 300 KB.
  const std::string kept =
      std::string(EOMGEN_SOURCE_DIR) + "/fuzz/regressions/urdf/segv-processing-instruction-ends-at-first-gt";
  REQUIRE(testing::read_text(kept) == cases[6].text);
  CHECK(testing::run("'" + std::string(EOMGEN_CLI) + "' info '" + kept + "' >/dev/null 2>&1") == 2);
}

TEST_CASE("messages quote what they found on one line, non-printable bytes escaped") {
  CHECK(description::quote(std::string("a\0b\nc", 5)) == "'a\\x00b\\nc'");
  CHECK(description::quote(std::string(100, 'x')) == "'" + std::string(60, 'x') + "...'");
  const std::string message = error_of([] {
    description::parse_yaml(std::string("name: r\nkinematics: frames\njoints:\n  - {name: a, type: \"revo\\x01lute\", axis: [0, 0, 1]}\n"),
                            "r.yaml");
  });
  CHECK(message.find('\n') == std::string::npos);
  CHECK(contains(message, "found 'revo\\x01lute'"));
  Scratch scratch;
  std::string text = one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")");
  text.replace(text.find("<axis xyz=\"0 0 1\"/>"), 19, std::string("<axis xyz=\"0 0 1\x01\n2\"/>"));
  const std::string path = scratch.write("control.urdf", text);
  const std::string urdf_message = error_of([&] { description::load(path); });
  CHECK(urdf_message.find('\n') == std::string::npos);
  CHECK(contains(urdf_message, "found '0 0 1\\x01\\n2'"));
  // A link named with a newline is refused where it is named, on one line.
  std::string named = one_joint_urdf(R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0")");
  named.replace(named.find("<link name=\"base\">"), 18, "<link name=\"base\"><inertial><mass value=\"-1\"/></inertial>");
  named.replace(named.find("\"base\""), 6, "\"ba&#10;se\"");
  named.replace(named.find("<parent link=\"base\"/>"), 21, "<parent link=\"ba&#10;se\"/>");
  const std::string named_path = scratch.write("named.urdf", named);
  const std::string named_message = error_of([&] { description::load(named_path); });
  CHECK(named_message.find('\n') == std::string::npos);
  CHECK(contains(named_message, "link.name: expected a name without control, format or separator characters (it would print "
                                "as another), found U+000A at offset 2"));
}

#ifdef EOMGEN_CLI
TEST_CASE("the CLI prints each warning on one line of stderr and goes on; --strict refuses") {
  Scratch scratch;
  const std::string robot = scratch.write("tiago.urdf", one_joint_urdf(tiago_arm_1));
  const std::string out = (scratch.dir / "out.txt").string(), err = (scratch.dir / "err.txt").string();
  const std::string cli = std::string("'") + EOMGEN_CLI + "'";
  for (const std::string command : {"info", "print --only g"}) {
    CAPTURE(command);
    CHECK(testing::run(cli + " " + command + " '" + robot + "' >'" + out + "' 2>'" + err + "'") == 0);
    const std::string warning = testing::read_text(err);
    CHECK(warning.rfind(robot + ":3:1: warning: link[arm_1_link].inertial.inertia: ", 0) == 0);
    CHECK(warning.find('\n') == warning.size() - 1);
    CHECK(!testing::read_text(out).empty());
  }
  CHECK(testing::run(cli + " info --strict '" + robot + "' >'" + out + "' 2>'" + err + "'") == 2);
  CHECK(contains(testing::read_text(err), "--strict"));
  CHECK(testing::run(cli + " generate --repair-inertia '" + robot + "' -o '" + scratch.dir.string() + "' >'" + out + "' 2>'" +
                     err + "'") == 0);
  CHECK(contains(testing::read_text(err), "repaired"));
  CHECK(fs::exists(scratch.dir / "r.hpp"));
  CHECK(testing::run(cli + " info --snap-angles 1e-4 '" + robot + "' >'" + out + "' 2>'" + err + "'") == 0);
}
#endif
