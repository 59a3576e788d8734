// The MJCF reader (description/mjcf.hpp) and MuJoCo as an oracle (description/mjcf_oracle.hpp):
// every model of robots/mjcf (MuJoCo Menagerie's, robots/mjcf/SOURCES.md) against MuJoCo's own
// M, bias forces and inverse dynamics; the coordinates' mapping checked against MuJoCo's
// kinematics directly; sites as tips; joint equality couplings; several joints in a body, joint
// anchors and references; and what a file can get wrong: missing meshes, attributes of a later
// MuJoCo, ball joints, MuJoCo's own errors placed at their line.
#include <doctest/doctest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include "description/load.hpp"
#include "description/mjcf_oracle.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/scratch.hpp"

namespace fs = std::filesystem;
using eomgen::DescriptionError;
using eomgen::description::LoadOptions;
using eomgen::description::compare_with_mujoco;
using eomgen::description::load;

namespace {

std::string mjcf_path(const std::string& stem) {
  const fs::path path = fs::path(EOMGEN_SOURCE_DIR) / "robots" / "mjcf" / (stem + ".xml");
  REQUIRE_MESSAGE(fs::exists(path), path.string() << " is missing (robots/mjcf/SOURCES.md)");
  return path.string();
}

bool has_warning(const eomgen::model::Model& m, const std::string& part) {
  for (const std::string& w : m.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

/// The error load() throws for `path`; a test fails when it throws none.
DescriptionError load_error(const std::string& path) {
  try {
    load(path);
  } catch (const DescriptionError& e) {
    return e;
  }
  FAIL("expected a DescriptionError for " << path);
  throw;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// MuJoCo's model of a file, compiled here by MuJoCo itself (not by eomgen's reader).
std::unique_ptr<mjModel, ModelDeleter> mujoco_model(const std::string& path) {
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  REQUIRE_MESSAGE(m != nullptr, error);
  return m;
}

// A floating base with two joints in one body (anchored off the body's origin, one with a
// reference angle), a slide joint, and a site on the last body: what MJCF can say of a tree that
// Menagerie's models do not all say.
const char* const two_joint_body = R"(<mujoco model="two_joints">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0.3 -0.2 -9.7"/>
  <worldbody>
    <body name="base" pos="0 0 1">
      <freejoint name="root"/>
      <inertial mass="3" pos="0.01 0.02 -0.03" diaginertia="0.03 0.04 0.05"/>
      <body name="shoulder" pos="0.1 0.2 0" euler="10 20 30">
        <joint name="yaw" type="hinge" axis="0 0 1" pos="0.05 0 0"/>
        <joint name="pitch" type="hinge" axis="0 1 1" pos="0 0.03 0.02" ref="25" armature="0.02" damping="0.5"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.04" mass="1.2"/>
        <body name="slider" pos="0.3 0 0" quat="0.9 0.1 0.3 -0.2">
          <joint name="extend" type="slide" axis="1 0 0" ref="0.05" range="-0.1 0.2"/>
          <geom type="box" size="0.05 0.02 0.03" pos="0.02 0 0" mass="0.4"/>
          <site name="tool" pos="0.1 0.01 0" euler="0 90 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

}  // namespace

TEST_SUITE("mjcf") {

TEST_CASE("mjcf: every model of robots/mjcf loads with MuJoCo's joints and agrees with MuJoCo on 100 states") {
  struct Expected {
    const char* stem;
    int joints, coordinates;
    bool floating;
  };
  // The joints each model's file declares (hinge and slide), the fingers' coupling, the free joint.
  for (const Expected& e : {Expected{"panda_nohand", 7, 7, false}, Expected{"ur5e", 6, 6, false}, Expected{"panda", 9, 8, false},
                            Expected{"go2", 12, 12, true}, Expected{"h1", 19, 19, true}}) {
    CAPTURE(e.stem);
    const eomgen::model::Model m = load(mjcf_path(e.stem));
    CHECK(m.dof() == e.joints);
    CHECK(m.coordinates() == e.coordinates);
    CHECK(m.floating_base == e.floating);
    CHECK(m.format.find("MJCF, compiled by MuJoCo 2.2.2") == 0);
    // Copied without their meshes, which no inertia depends on: dropped, and said so.
    CHECK(has_warning(m, "mesh files are missing"));
    const auto result = compare_with_mujoco(m, 100);
    REQUIRE_MESSAGE(result.compared, result.why_not);
    CHECK(result.M <= 1e-9);
    CHECK(result.bias <= 1e-9);
    CHECK(result.inverse <= 1e-9);
  }
}

TEST_CASE("mjcf: per joint armature, damping, frictionloss, range and forcerange times gear, as MuJoCo compiled them") {
  // go2.xml: class go2 gives every joint damping 2, armature 0.01 and frictionloss 0.2; class
  // abduction the hips' range -1.0472 1.0472.
  const eomgen::model::Model m = load(mjcf_path("go2"));
  const GiNaC::exmap none;
  REQUIRE(m.joints.size() == 12);
  CHECK(m.joints[0].name.raw() == "FL_hip_joint");
  CHECK(eomgen::model::evaluate(*m.joints[0].limits.lower, none) == -1.0472);
  CHECK(eomgen::model::evaluate(*m.joints[0].limits.upper, none) == 1.0472);
  for (const auto& j : m.joints) {
    CAPTURE(j.name.raw());
    CHECK(eomgen::model::evaluate(j.armature, none) == 0.01);
    CHECK(eomgen::model::evaluate(j.viscous, none) == 2);
    CHECK(eomgen::model::evaluate(j.coulomb, none) == 0.2);
    REQUIRE(j.limits.lower);
    REQUIRE(j.limits.upper);
    CHECK(eomgen::model::evaluate(*j.limits.lower, none) < eomgen::model::evaluate(*j.limits.upper, none));
  }
  // ur5e.xml: class size3 gives forcerange -150 150 to the shoulder and elbow motors, size1 -28 28.
  const eomgen::model::Model ur5e = load(mjcf_path("ur5e"));
  REQUIRE(ur5e.joints.size() == 6);
  for (std::size_t i = 0; i < 6; ++i) {
    REQUIRE(ur5e.joints[i].limits.effort);
    CHECK(eomgen::model::evaluate(*ur5e.joints[i].limits.effort, none) == (i < 3 ? 150 : 28));
  }
}

TEST_CASE("mjcf: q and v map to MuJoCo's qpos and qvel as documented, checked against MuJoCo's kinematics") {
  eomgen::testing::Scratch scratch;
  const std::string path = scratch.write("two_joints.xml", two_joint_body);
  LoadOptions options;
  options.tip = "tool";
  const eomgen::model::Model m = eomgen::description::load(path, options);
  REQUIRE(m.floating_base);
  REQUIRE(m.dof() == 3);
  REQUIRE(m.tips.size() == 1);
  CHECK(m.tips.front().name.raw() == "tool");
  const eomgen::Model<double> rt = eomgen::model::to_runtime(m);
  eomgen::Data<double> data(rt);

  const auto mm = mujoco_model(path);
  const std::unique_ptr<mjData, DataDeleter> d(mj_makeData(mm.get()));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(m.nq()), v(m.nv());
    for (int k = 0; k < q.size(); ++k) q[k] = 2 * u(rng);
    q.segment<4>(3).normalize();
    for (int k = 0; k < v.size(); ++k) v[k] = u(rng);
    // docs/description-format.md: qpos = (p, w, x, y, z, joints); qvel = (R v_b, omega_b, joints).
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
    const double qpos[] = {q[0], q[1], q[2], q[6], q[3], q[4], q[5], q[7], q[8], q[9]};
    const Eigen::Vector3d linear = R * v.segment<3>(3);
    const double qvel[] = {linear[0], linear[1], linear[2], v[0], v[1], v[2], v[6], v[7], v[8]};
    std::copy(std::begin(qpos), std::end(qpos), d->qpos);
    std::copy(std::begin(qvel), std::end(qvel), d->qvel);
    mj_forward(mm.get(), d.get());
    const int site = mj_name2id(mm.get(), mjOBJ_SITE, "tool");
    const eomgen::Transform<double> T = eomgen::tip_pose(rt, data, q);
    const Eigen::Vector3d p_mj(d->site_xpos + 3 * site);
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_mj(d->site_xmat + 9 * site);
    CHECK((T.p - p_mj).norm() < 1e-12);
    CHECK((T.R - R_mj).norm() < 1e-12);
    // The kinetic energy: MuJoCo's 1/2 qvel^T M qvel (M with armature, as eomgen's).
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(mm->nv, mm->nv);
    mj_fullM(mm.get(), M.data(), d->qM);
    const Eigen::Map<const Eigen::VectorXd> w(qvel, mm->nv);
    const double K_mj = 0.5 * w.dot(M * w);
    CHECK(std::abs(eomgen::kinetic_energy(rt, data, q, v) - K_mj) < 1e-12 * std::max(1.0, K_mj));
  }
  const auto result = compare_with_mujoco(m, 100);
  // --tip tool is the whole tree here: compared.
  REQUIRE_MESSAGE(result.compared, result.why_not);
  CHECK(result.M <= 1e-9);
  CHECK(result.bias <= 1e-9);
  CHECK(result.inverse <= 1e-9);
  // Two joints in one body: a massless link between them, named after the body and the joint.
  CHECK(m.joints[0].link_name.raw() == "shoulder/yaw");
  CHECK(eomgen::model::evaluate(m.joints[0].link.mass, {}) == 0);
  CHECK(eomgen::model::evaluate(m.joints[1].link.mass, {}) == doctest::Approx(1.2).epsilon(1e-12));
  CHECK(eomgen::model::evaluate(m.gravity(1, 0), {}) == -0.2);
}

TEST_CASE("mjcf: a site is a tip, and the Panda's fingers are coupled by their joint equality") {
  LoadOptions options;
  options.tip = "attachment_site";
  const eomgen::model::Model arm = load(mjcf_path("panda_nohand"), options);
  REQUIRE(arm.tips.size() == 1);
  CHECK(arm.tips.front().name.raw() == "attachment_site");
  CHECK(arm.tips.front().link == 6);

  const eomgen::model::Model panda = load(mjcf_path("panda"));
  REQUIRE(panda.dof() == 9);
  const eomgen::model::Joint& finger = panda.joints[7];
  CHECK(finger.name.raw() == "finger_joint1");
  REQUIRE(finger.mimic);
  CHECK(panda.joints[static_cast<std::size_t>(finger.mimic->source)].name.raw() == "finger_joint2");
  CHECK(eomgen::model::evaluate(finger.mimic->multiplier, {}) == 1);
  CHECK(eomgen::model::evaluate(finger.mimic->offset, {}) == 0);
  // The tendon is not modelled, and one warning says so.
  CHECK(has_warning(panda, "not modelled"));
  CHECK(has_warning(panda, "tendon split"));

  // A coupling with a0, a1 and joint references: y - y0 = a0 + a1 (x - x0).
  eomgen::testing::Scratch scratch;
  const std::string path = scratch.write("coupled.xml", R"(<mujoco>
  <compiler angle="radian"/>
  <worldbody>
    <body name="a"><joint name="x" axis="0 1 0" ref="0.3"/><geom size="0.1" pos="0.2 0 0" mass="1"/>
      <body name="b" pos="0.3 0 0"><joint name="y" axis="0 1 0" ref="-0.2"/><geom size="0.1" pos="0.2 0 0" mass="1"/></body>
    </body>
  </worldbody>
  <equality><joint name="tie" joint1="y" joint2="x" polycoef="0.1 -2 0 0 0"/></equality>
</mujoco>
)");
  const eomgen::model::Model coupled = load(path);
  REQUIRE(coupled.dof() == 2);
  REQUIRE(coupled.joints[1].mimic);
  CHECK(eomgen::model::evaluate(coupled.joints[1].mimic->multiplier, {}) == -2);
  CHECK(eomgen::model::evaluate(coupled.joints[1].mimic->offset, {}) == doctest::Approx(-0.2 + 0.1 + 2 * 0.3).epsilon(1e-12));
  CHECK(coupled.joints[1].mimic->where.line == 8);
  const auto result = compare_with_mujoco(coupled, 100);
  REQUIRE_MESSAGE(result.compared, result.why_not);
  CHECK(result.M <= 1e-9);
  CHECK(result.inverse <= 1e-9);
}

TEST_CASE("mjcf: what a later MuJoCo reads and 2.2.2 does not is dropped with a note, or refused by name") {
  eomgen::testing::Scratch scratch;
  const std::string later = scratch.write("later.xml", R"(<mujoco model="later">
  <option integrator="implicitfast" timestep="0.001"/>
  <visual><global offwidth="1920"/></visual>
  <worldbody>
    <light pos="0 0 2"/>
    <body name="link"><joint name="j" actuatorfrcrange="-5 5"/><geom size="0.1" mass="1" rgba="1 0 0 1"/></body>
  </worldbody>
  <actuator><position joint="j" kp="10" inheritrange="1" forcerange="-3 3"/></actuator>
</mujoco>
)");
  const eomgen::model::Model m = load(later);
  CHECK(m.dof() == 1);
  std::size_t notes = 0;
  for (const std::string& w : m.warnings)
    if (w.find("dropped before MuJoCo 2.2.2 compiles the model") != std::string::npos) {
      ++notes;
      CHECK(w.rfind(later + ":1:1: warning:", 0) == 0);
      for (const char* part : {"option integrator", "option timestep", "<visual>", "lights and cameras", "joint actuatorfrcrange"})
        CHECK_MESSAGE(w.find(part) != std::string::npos, part << " in: " << w);
    }
  CHECK(notes == 1);
  REQUIRE(m.joints[0].limits.effort);
  CHECK(eomgen::model::evaluate(*m.joints[0].limits.effort, {}) == 3);

  // An attribute 2.2.2 does not know, where it may change the dynamics: refused, naming it.
  const std::string frame = scratch.write("frame.xml", "<mujoco>\n<worldbody>\n<body name=\"a\" gravcomp=\"1\">\n"
                                                       "<joint/><geom size=\"0.1\" mass=\"1\"/>\n"
                                                       "<body name=\"b\" newattribute=\"1\"><joint/><geom size=\"0.1\" mass=\"1\"/></body>\n"
                                                       "</body>\n</worldbody>\n</mujoco>\n");
  const DescriptionError e = load_error(frame);
  CHECK(e.where().file == frame);
  CHECK(e.where().line == 5);
  const std::string what = e.what();
  CHECK(what.find("newattribute") != std::string::npos);
  CHECK(what.find("MuJoCo 2.2.2") != std::string::npos);
}

TEST_CASE("mjcf: a missing mesh an inertia comes from is named, with the body and why") {
  eomgen::testing::Scratch scratch;
  const std::string path = scratch.write("meshes.xml", R"(<mujoco>
  <compiler meshdir="parts"/>
  <asset><mesh name="shell" file="shell.stl"/><mesh file="cover.obj"/></asset>
  <worldbody>
    <body name="stated"><joint/><inertial mass="1" pos="0 0 0" diaginertia="0.1 0.1 0.1"/><geom type="mesh" mesh="cover"/></body>
    <body name="from_geoms" pos="1 0 0"><joint/><geom type="mesh" mesh="shell"/></body>
  </worldbody>
</mujoco>
)");
  const DescriptionError e = load_error(path);
  CHECK(e.where().file == path);
  CHECK(e.where().line == 6);
  const std::string what = e.what();
  for (const char* part : {"shell.stl", "parts/shell.stl", "from_geoms", "<inertial>"})
    CHECK_MESSAGE(what.find(part) != std::string::npos, part << " in: " << what);
  CHECK(what.find("cover") == std::string::npos);  // its body states its inertial: no error for it

  // With the mesh there (a checkout as cloned, read from another folder), MuJoCo computes the
  // body's inertia from it: a 0.2 m cube of density 1000, 8 kg, I = m (0.2^2 + 0.2^2) / 12 (to the
  // float precision MuJoCo keeps a mesh's vertices in).
  fs::create_directories(scratch.dir / "parts");
  std::string cube;
  for (int k = 0; k < 8; ++k)
    cube += "v " + std::to_string(k & 1 ? 0.1 : -0.1) + " " + std::to_string(k & 2 ? 0.1 : -0.1) + " " +
            std::to_string(k & 4 ? 0.1 : -0.1) + "\n";
  for (const char* f : {"1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"}) cube += std::string("f ") + f + "\n";
  scratch.write("parts/shell.obj", cube);
  const std::string checkout = scratch.write("checkout.xml", R"(<mujoco>
  <compiler meshdir="parts"/>
  <asset><mesh name="shell" file="shell.obj"/></asset>
  <worldbody>
    <body name="from_geoms"><joint axis="1 0 0"/><geom type="mesh" mesh="shell" pos="0.3 0 0" density="1000"/></body>
  </worldbody>
</mujoco>
)");
  const eomgen::model::Model m = load(checkout);
  REQUIRE(m.dof() == 1);
  CHECK(eomgen::model::evaluate(m.joints[0].link.mass, {}) == doctest::Approx(8).epsilon(1e-6));
  CHECK(eomgen::model::evaluate(m.joints[0].link.inertia(0, 0), {}) == doctest::Approx(8 * 0.08 / 12).epsilon(1e-6));
  CHECK(eomgen::model::evaluate(m.joints[0].link.com(0, 0), {}) == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(!has_warning(m, "mesh files are missing"));
}

TEST_CASE("mjcf: a ball joint is refused by name; MuJoCo's own errors at their line, in an included file too") {
  eomgen::testing::Scratch scratch;
  const std::string ball = scratch.write("ball.xml", "<mujoco>\n<worldbody>\n<body name=\"a\">\n<joint name=\"hip\" type=\"ball\"/>\n"
                                                     "<geom size=\"0.1\" mass=\"1\"/>\n</body>\n</worldbody>\n</mujoco>\n");
  const DescriptionError b = load_error(ball);
  CHECK(b.where().line == 4);
  CHECK(std::string(b.what()).find("joint[hip]") != std::string::npos);
  CHECK(std::string(b.what()).find("ball joint") != std::string::npos);

  // Numbers MuJoCo compiles and the equations cannot hold: a mass of 1e300, and its inertia, inf.
  const std::string huge = scratch.write("huge.xml", "<mujoco>\n<worldbody>\n<body name=\"a\">\n<joint/>\n"
                                                     "<geom size=\"1e100\" mass=\"1e300\"/>\n</body>\n</worldbody>\n</mujoco>\n");
  const DescriptionError h = load_error(huge);
  CHECK(h.where().line == 3);
  CHECK(std::string(h.what()).find("body[a].inertial.mass") != std::string::npos);
  REQUIRE(h.details().size() == 1);
  CHECK(h.details().front().find("body[a].inertial.diaginertia") != std::string::npos);

  // range takes two numbers: MuJoCo says so of the line of the joint, in the file that has it
  // (autolimits, 2.2.2's false, set to later versions' true).
  scratch.write("arm.xml", "<mujoco>\n  <worldbody>\n    <body name=\"a\">\n      <joint range=\"1\"/>\n"
                           "      <geom size=\"0.1\" mass=\"1\"/>\n    </body>\n  </worldbody>\n</mujoco>\n");
  const std::string main = scratch.write("main.xml", "<mujoco model=\"m\">\n  <option timestep=\"0.01\"/>\n  <include file=\"arm.xml\"/>\n</mujoco>\n");
  const DescriptionError c = load_error(main);
  CHECK(c.where().file == (scratch.dir / "arm.xml").string());
  CHECK(c.where().line == 4);
  CHECK(std::string(c.what()).find("MuJoCo 2.2.2 cannot compile it") != std::string::npos);
  // Without the error, the included model loads, the main file's <option> dropped.
  scratch.write("arm.xml", "<mujoco>\n  <worldbody>\n    <body name=\"a\">\n      <joint range=\"-1 1\"/>\n"
                           "      <geom size=\"0.1\" mass=\"1\"/>\n    </body>\n  </worldbody>\n</mujoco>\n");
  const eomgen::model::Model m = load(main);
  CHECK(m.dof() == 1);
  CHECK(has_warning(m, "option timestep"));
  CHECK(has_warning(m, "compiler.autolimits"));
}

}  // TEST_SUITE("mjcf")
