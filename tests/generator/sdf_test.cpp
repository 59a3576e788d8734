// The SDF reader (description/sdf.hpp): real models against their robots' URDF (robots/sdf/SOURCES.md),
// and small files for what SDF says that URDF cannot: poses relative_to any frame, nested models,
// explicit frames, worlds of several models, universal joints, static models, and libsdformat's
// errors placed in the file.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "emit/yaml_writer.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using eomgen::description::LoadOptions;
using eomgen::testing::contains;
using eomgen::testing::Scratch;

namespace {

std::string sdf_path(const std::string& stem) { return std::string(EOMGEN_SOURCE_DIR) + "/robots/sdf/" + stem + ".sdf"; }

struct Agreement {
  double M = 0, h = 0, tau = 0;  // the worst differences, each relative to the larger of 1 and its state's largest entry
  double M_scale = 0, h_scale = 0, tau_scale = 0;  // the worst differences relative to the largest entry of all states
};

/// M (CRBA), h (q, qd) and tau (RNEA) of two models of one robot at `states` random states.
Agreement compare(const eomgen::model::Model& a, const eomgen::model::Model& b, int states) {
  REQUIRE(a.nq() == b.nq());
  REQUIRE(a.nv() == b.nv());
  const eomgen::Model<double> ra = eomgen::model::to_runtime(a), rb = eomgen::model::to_runtime(b);
  eomgen::Data<double> da(ra), db(rb);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Agreement worst;
  double largest[3] = {0, 0, 0}, differs[3] = {0, 0, 0};
  const auto relative = [&](const auto& x, const auto& y, int which) {
    largest[which] = std::max(largest[which], x.cwiseAbs().maxCoeff());
    differs[which] = std::max(differs[which], (x - y).cwiseAbs().maxCoeff());
    return (x - y).cwiseAbs().maxCoeff() / std::max(1.0, x.cwiseAbs().maxCoeff());
  };
  for (int s = 0; s < states; ++s) {
    Eigen::VectorXd q(a.nq()), qd(a.nv()), qdd(a.nv());
    for (int k = 0; k < q.size(); ++k) q[k] = 3 * u(rng);
    for (int k = 0; k < qd.size(); ++k) qd[k] = 2 * u(rng), qdd[k] = 5 * u(rng);
    if (a.floating_base) q.segment(3, 4).normalize();
    worst.M = std::max(worst.M, relative(Eigen::MatrixXd(eomgen::crba(ra, da, q)), Eigen::MatrixXd(eomgen::crba(rb, db, q)), 0));
    worst.h = std::max(worst.h, relative(Eigen::VectorXd(eomgen::nonlinear_effects(ra, da, q, qd)),
                                         Eigen::VectorXd(eomgen::nonlinear_effects(rb, db, q, qd)), 1));
    worst.tau = std::max(worst.tau, relative(Eigen::VectorXd(eomgen::rnea(ra, da, q, qd, qdd)),
                                             Eigen::VectorXd(eomgen::rnea(rb, db, q, qd, qdd)), 2));
  }
  worst.M_scale = differs[0] / largest[0];
  worst.h_scale = differs[1] / largest[1];
  worst.tau_scale = differs[2] / largest[2];
  return worst;
}

eomgen::DescriptionError load_error(const std::string& path, const LoadOptions& options = {}) {
  try {
    eomgen::description::load(path, options);
  } catch (const eomgen::DescriptionError& e) {
    return e;
  }
  FAIL("expected a DescriptionError for " << path);
  throw std::logic_error("unreachable");
}

std::string all_of(const eomgen::DescriptionError& e) {
  std::string out = e.what();
  for (const std::string& d : e.details()) out += "\n" + d;
  return out;
}

std::string inertial(double mass, const std::string& pose = "0 0 0 0 0 0") {
  return "<inertial><pose>" + pose + "</pose><mass>" + std::to_string(mass) +
         "</mass><inertia><ixx>0.02</ixx><iyy>0.03</iyy><izz>0.04</izz><ixy>0.001</ixy><ixz>0</ixz><iyz>0.002</iyz></inertia></inertial>";
}

std::string urdf_inertial(double mass, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0") {
  return "<inertial><origin xyz='" + xyz + "' rpy='" + rpy + "'/><mass value='" + std::to_string(mass) +
         "'/><inertia ixx='0.02' iyy='0.03' izz='0.04' ixy='0.001' ixz='0' iyz='0.002'/></inertial>";
}

}  // namespace

TEST_CASE("sdf: Drake's iiwa14 SDF and the iiwa14 URDF give the same M, h and tau at 1000 states") {
  const eomgen::model::Model from_sdf = eomgen::description::load(sdf_path("iiwa14"));
  const eomgen::model::Model from_urdf = eomgen::description::load(eomgen::testing::urdf_path("iiwa14"));
  CHECK(from_sdf.format.rfind("SDF, read by libsdformat 12.", 0) == 0);
  REQUIRE(from_sdf.dof() == 7);
  for (int i = 0; i < 7; ++i) {
    CAPTURE(i);
    CHECK(from_sdf.joints[i].name.raw() == from_urdf.joints[i].name.raw());
    for (const auto& [s, u] : {std::pair{from_sdf.joints[i].limits.lower, from_urdf.joints[i].limits.lower},
                               std::pair{from_sdf.joints[i].limits.upper, from_urdf.joints[i].limits.upper},
                               std::pair{from_sdf.joints[i].limits.effort, from_urdf.joints[i].limits.effort},
                               std::pair{from_sdf.joints[i].limits.velocity, from_urdf.joints[i].limits.velocity}}) {
      REQUIRE(s.has_value());
      REQUIRE(u.has_value());
      CHECK(eomgen::model::evaluate(*s, {}) == doctest::Approx(eomgen::model::evaluate(*u, {})).epsilon(1e-12));
    }
  }
  // The URDF's joints have damping 0.5 that Drake's SDF removed (its comment says so): M, h and
  // tau of the rigid bodies are compared, friction aside.
  eomgen::model::Model urdf_rigid = from_urdf;
  for (auto& j : urdf_rigid.joints) j.viscous = 0, j.coulomb = 0;
  const Agreement a = compare(from_sdf, urdf_rigid, 1000);
  MESSAGE("iiwa14 SDF vs URDF, worst relative difference: M " << a.M << ", h " << a.h << ", tau " << a.tau);
  CHECK(a.M < 1e-9);
  CHECK(a.h < 1e-9);
  CHECK(a.tau < 1e-9);
}

TEST_CASE("sdf: Gazebo's UR10 (SDF 1.5, poses in the model frame) agrees with the UR10 URDF to its six digits") {
  const eomgen::model::Model from_sdf = eomgen::description::load(sdf_path("ur10"));
  const eomgen::model::Model from_urdf = eomgen::description::load(eomgen::testing::urdf_path("ur10"));
  REQUIRE(from_sdf.dof() == 6);
  // libsdformat renames a joint that shares its link's name (SDF 1.7 frames are unique).
  CHECK(from_sdf.joints[3].name.raw() == "wrist_1_joint");
  // Its inertias are the URDF's to six digits and its angles are 3.14159 and 1.57079 (2.7e-6 from
  // pi and pi/2): M, h and tau agree to that, not to the rounding of doubles. Relative to each
  // state's largest entry, that is up to 2e-4 where the arm stands upright and gravity's torques
  // are small; relative to the largest entry of all states, a few 1e-6.
  const Agreement a = compare(from_sdf, from_urdf, 1000);
  MESSAGE("UR10 SDF vs URDF, worst difference relative to the largest entry of all states: M " << a.M_scale << ", h "
                                                                                                << a.h_scale << ", tau " << a.tau_scale);
  CHECK(a.M_scale < 1e-5);
  CHECK(a.h_scale < 1e-5);
  CHECK(a.tau_scale < 1e-5);
  CHECK(a.M_scale > 1e-9);  // the rounding is seen: the two files are not the same numbers
}

TEST_CASE("sdf: poses relative_to other frames, nested models and explicit frames equal the URDF of the same arm") {
  Scratch scratch;
  // A 3-joint arm: link poses relative_to joints and to a frame, a joint's pose relative_to the
  // parent link, the last link in a nested model, an axis expressed in the model frame, a tool
  // frame attached to the nested link.
  const std::string sdf = scratch.write("arm.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9">
  <model name="arm">
    <link name="base">)" + inertial(3) + R"(</link>
    <frame name="shoulder_mount" attached_to="base"><pose>0 0 0.3 0 0 0.5</pose></frame>
    <joint name="j1" type="revolute">
      <pose relative_to="shoulder_mount"/>
      <parent>base</parent><child>l1</child>
      <axis><xyz>0 0 1</xyz><limit><lower>-2</lower><upper>2</upper><effort>40</effort><velocity>3</velocity></limit>
        <dynamics><damping>0.7</damping><friction>0.2</friction></dynamics></axis>
    </joint>
    <link name="l1"><pose relative_to="j1"/>)" + inertial(2, "0.1 0 0.05 0.3 0 0") + R"(</link>
    <joint name="j2" type="prismatic">
      <pose relative_to="l1">0.2 0 0 1.5707963267948966 0 0</pose>
      <parent>l1</parent><child>l2</child>
      <axis><xyz>0 0 1</xyz><limit><lower>0</lower><upper>0.4</upper></limit></axis>
    </joint>
    <link name="l2"><pose relative_to="j2"/>)" + inertial(1.5, "0 0.05 0 0 0 0") + R"(</link>
    <model name="wrist">
      <pose relative_to="l2">0 0 0.25 0 0 0</pose>
      <link name="hand">)" + inertial(0.8, "0 0 0.03 0 0 0") + R"(</link>
      <frame name="tool" attached_to="hand"><pose>0 0 0.1 0 0 0</pose></frame>
    </model>
    <joint name="j3" type="continuous">
      <parent>l2</parent><child>wrist::hand</child>
      <axis><xyz expressed_in="__model__">0 1 0</xyz></axis>
    </joint>
  </model>
</sdf>
)");
  // The same arm in URDF, its poses composed by hand: j3's axis, y in the model frame, is in
  // wrist::hand's frame R^T y with R = Rz(0.5) Rx(pi/2) (l2's rotation in the model frame).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d y = R.transpose() * Eigen::Vector3d::UnitY();
  char axis[100];
  std::snprintf(axis, sizeof axis, "%.17g %.17g %.17g", y[0], y[1], y[2]);
  const std::string urdf = scratch.write("arm.urdf", R"(<robot name="arm">
  <link name="base">)" + urdf_inertial(3) + R"(</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3" rpy="0 0 0.5"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="40" velocity="3"/><dynamics damping="0.7" friction="0.2"/></joint>
  <link name="l1">)" + urdf_inertial(2, "0.1 0 0.05", "0.3 0 0") + R"(</link>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0.2 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.4" effort="0" velocity="0"/></joint>
  <link name="l2">)" + urdf_inertial(1.5, "0 0.05 0") + R"(</link>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="wrist::hand"/><origin xyz="0 0 0.25"/>
    <axis xyz=")" + std::string(axis) + R"("/></joint>
  <link name="wrist::hand">)" + urdf_inertial(0.8, "0 0 0.03") + R"(</link>
  <joint name="tool_joint" type="fixed"><parent link="wrist::hand"/><child link="wrist::tool"/><origin xyz="0 0 0.1"/></joint>
  <link name="wrist::tool"/>
</robot>
)");
  const eomgen::model::Model from_sdf = eomgen::description::load(sdf);
  const eomgen::model::Model from_urdf = eomgen::description::load(urdf);
  REQUIRE(from_sdf.dof() == 3);
  CHECK(from_sdf.joints[1].type == eomgen::model::JointType::prismatic);
  CHECK(from_sdf.joints[2].link_name.raw() == "wrist::hand");
  CHECK(eomgen::model::evaluate(from_sdf.joints[0].viscous, {}) == 0.7);
  CHECK(eomgen::model::evaluate(from_sdf.joints[0].coulomb, {}) == 0.2);
  CHECK(eomgen::model::evaluate(*from_sdf.joints[0].limits.effort, {}) == 40);
  CHECK_FALSE(from_sdf.joints[2].limits.lower.has_value());  // continuous
  CHECK_FALSE(from_sdf.joints[1].limits.effort.has_value());  // SDF's -1: no limit
  REQUIRE(from_sdf.tips.size() == 1);
  CHECK(from_sdf.tips[0].name.raw() == "wrist::tool");  // the explicit frame is the default tip
  const Agreement a = compare(from_sdf, from_urdf, 200);
  CHECK(a.M < 1e-12);
  CHECK(a.h < 1e-12);
  CHECK(a.tau < 1e-12);
  // The tip frame's place: the same as the URDF's fixed link, at q = 0.
  const auto ts = eomgen::model::to_runtime(from_sdf), tu = eomgen::model::to_runtime(from_urdf);
  eomgen::Data<double> ds(ts), du(tu);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(3, 0.3);
  const auto Ts = eomgen::tip_pose(ts, ds, q), Tu = eomgen::tip_pose(tu, du, q);
  CHECK((Ts.p - Tu.p).norm() < 1e-12);
  CHECK((Ts.R - Tu.R).norm() < 1e-12);

  // --tip names the explicit frame, or a link; a frame there is not one is an error that lists them.
  LoadOptions options;
  options.tip = "l1";
  CHECK(eomgen::description::load(sdf, options).dof() == 1);
  options.tip = "shoulder_mont";
  CHECK(contains(all_of(load_error(sdf, options)), "did you mean 'shoulder_mount'?"));
}

TEST_CASE("sdf: a world's model: --model chooses among several, one is taken unasked, the world's gravity in the base frame") {
  Scratch scratch;
  const std::string pendulum = R"(
      <link name="base"/>
      <joint name="hinge" type="revolute"><parent>base</parent><child>bob</child><axis><xyz>1 0 0</xyz></axis></joint>
      <link name="bob"><pose>0 0 -1 0 0 0</pose>)" + inertial(1) + "</link>";
  const std::string two = scratch.write("two.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><world name="lab"><gravity>0 0 -3.7</gravity>
  <model name="pendulum"><pose>0 0 2 0 1.5707963267948966 0</pose>)" + pendulum + R"(</model>
  <model name="pendulum2"><pose>0 0 2 0 1.5707963267948966 0</pose>
    <joint name="fix" type="fixed"><parent>world</parent><child>base</child></joint>)" + pendulum + R"(</model>
</world></sdf>
)");
  const auto several = load_error(two);
  CHECK(contains(several.what(), "--model"));
  CHECK(contains(several.what(), "pendulum, pendulum2"));
  LoadOptions options;
  options.model = "pendulm";
  CHECK(contains(load_error(two, options).what(), "did you mean 'pendulum'?"));
  options.model = "pendulum";
  const eomgen::model::Model m = eomgen::description::load(two, options);
  REQUIRE(m.dof() == 1);
  CHECK(contains(m.description.raw(), "of the world lab"));
  // The model stands on the world, pitched by pi/2: the world's -3.7 z is +3.7 x in its base frame.
  const Eigen::Vector3d g = eomgen::model::evaluate_vec3(m.gravity, {});
  CHECK((g - Eigen::Vector3d(3.7, 0, 0)).norm() < 1e-15);
  // Joined to the world, the world's frame is the base frame: its gravity as the world states it;
  // and such a model cannot float.
  options.model = "pendulum2";
  const eomgen::model::Model joined = eomgen::description::load(two, options);
  CHECK((eomgen::model::evaluate_vec3(joined.gravity, {}) - Eigen::Vector3d(0, 0, -3.7)).norm() == 0);
  CHECK(joined.joints[0].origin.p(2, 0) == 2);  // the model's pose in the world
  options.floating_base = true;
  CHECK(contains(load_error(two, options).what(), "joint 'fix' to the world"));

  // A world of one model takes it; without <gravity>, (0, 0, -9.81).
  const std::string one = scratch.write("one.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><world name="lab"><model name="pendulum">)" + pendulum + R"(</model></world></sdf>
)");
  const eomgen::model::Model alone = eomgen::description::load(one);
  CHECK((eomgen::model::evaluate_vec3(alone.gravity, {}) - Eigen::Vector3d(0, 0, -9.81)).norm() == 0);
  // --model applies to SDF only.
  LoadOptions urdf_options;
  urdf_options.model = "x";
  CHECK(contains(load_error(eomgen::testing::urdf_path("ur5"), urdf_options).what(), "applies to SDF files only"));
}

TEST_CASE("sdf: a universal joint is two revolute joints through a massless cross, as a URDF writes it") {
  Scratch scratch;
  const std::string sdf = scratch.write("u.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><model name="gimbal">
  <link name="base">)" + inertial(2) + R"(</link>
  <link name="arm"><pose>0 0 0.5 0 0 0</pose>)" + inertial(1, "0 0 0.2 0 0 0") + R"(</link>
  <joint name="u" type="universal"><pose>0 0 -0.1 0 0 0</pose><parent>base</parent><child>arm</child>
    <axis><xyz>1 0 0</xyz><limit><lower>-1</lower><upper>1</upper></limit></axis>
    <axis2><xyz>0 1 0</xyz><limit><lower>-0.5</lower><upper>0.5</upper></limit></axis2></joint>
</model></sdf>
)");
  // The joint's centre is 0.1 below the arm's frame: the URDF puts its frames there.
  const std::string urdf = scratch.write("u.urdf", R"(<robot name="gimbal">
  <link name="base">)" + urdf_inertial(2) + R"(</link>
  <joint name="a" type="revolute"><parent link="base"/><child link="cross"/><origin xyz="0 0 0.4"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="0" velocity="0"/></joint>
  <link name="cross"/>
  <joint name="b" type="revolute"><parent link="cross"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="0" velocity="0"/></joint>
  <link name="arm">)" + urdf_inertial(1, "0 0 0.3") + R"(</link>
</robot>
)");
  const eomgen::model::Model m = eomgen::description::load(sdf);
  REQUIRE(m.dof() == 2);
  CHECK(m.joints[0].name.raw() == "u::axis");
  CHECK(m.joints[1].name.raw() == "u::axis2");
  CHECK(m.joints[0].link_name.raw() == "u::cross");
  CHECK(eomgen::model::evaluate(*m.joints[1].limits.upper, {}) == 0.5);
  CHECK(m.warnings.empty());
  const Agreement a = compare(m, eomgen::description::load(urdf), 200);
  CHECK(a.M < 1e-12);
  CHECK(a.h < 1e-12);
  CHECK(a.tau < 1e-12);
  // The axes pass 0.1 below the arm's frame: screws (w, r x w) without a pitch, which convert's
  // frames form takes (it moves the frame onto the axis).
  CHECK(eomgen::model::evaluate(m.joints[0].screw(4, 0), {}) == doctest::Approx(-0.1).epsilon(1e-14));  // (0, 0, -0.1) x (1, 0, 0)
  CHECK_NOTHROW(eomgen::emit::write_yaml(m));
}

TEST_CASE("sdf: static and floating models, ball joints on and off the tree, links without <inertial>") {
  Scratch scratch;
  const auto file = [&](const std::string& name, const std::string& extra, const std::string& second_type) {
    return scratch.write(name, R"(<?xml version="1.0"?>
<sdf version="1.9"><model name="m">)" + extra + R"(
  <link name="base">)" + inertial(2) + R"(</link>
  <link name="l1"><pose>0 0 0.5 0 0 0</pose>)" + inertial(1) + R"(</link>
  <link name="l2"><pose>0.3 0 0.5 0 0 0</pose>)" + inertial(1) + R"(</link>
  <link name="bare"><pose>0 0 1 0 0 0</pose></link>
  <joint name="j1" type="revolute"><parent>base</parent><child>l1</child><axis><xyz>0 1 0</xyz></axis></joint>
  <joint name="j2" type=")" + second_type + R"("><parent>base</parent><child>l2</child><axis><xyz>0 1 0</xyz></axis></joint>
  <joint name="j3" type="fixed"><parent>l1</parent><child>bare</child></joint>
</model></sdf>
)");
  };
  const std::string plain = file("plain.sdf", "", "revolute");
  const eomgen::model::Model fixed = eomgen::description::load(plain);
  CHECK(fixed.dof() == 2);
  CHECK_FALSE(fixed.floating_base);
  // "bare" has no <inertial>: libsdformat's default body, 1 kg, summed into l1, with a warning.
  CHECK(eomgen::model::evaluate(fixed.joints[0].link.mass, {}) == doctest::Approx(2).epsilon(1e-12));
  bool warned = false;
  for (const std::string& w : fixed.warnings) warned = warned || contains(w, "SDF's default body, 1 kg");
  CHECK(warned);
  LoadOptions floating;
  floating.floating_base = true;
  const eomgen::model::Model free = eomgen::description::load(plain, floating);
  CHECK(free.floating_base);
  CHECK(free.nq() == 9);
  CHECK(eomgen::model::evaluate(free.base.mass, {}) == doctest::Approx(2).epsilon(1e-12));

  const std::string fixed_static = file("static.sdf", "<static>true</static>", "revolute");
  CHECK_FALSE(eomgen::description::load(fixed_static).floating_base);
  CHECK(contains(load_error(fixed_static, floating).what(), "<static>true</static>"));

  // A ball joint on the tree is an error naming it, at its line; off the --tip path it is left out.
  const std::string ball = file("ball.sdf", "", "ball");
  const auto error = load_error(ball);
  CHECK(contains(error.what(), "ball.sdf:8: joint[j2].type"));
  CHECK(contains(error.what(), "found ball"));
  LoadOptions tip;
  tip.tip = "l1";
  const eomgen::model::Model chain = eomgen::description::load(ball, tip);
  CHECK(chain.dof() == 1);
  CHECK(contains(chain.description.raw(), "Not modelled (off the chain): j2"));
}

TEST_CASE("sdf: libsdformat's errors, and the reader's, come all in one run at their lines") {
  Scratch scratch;
  const std::string bad = scratch.write("bad.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><model name="m">
  <link name="base"/>
  <link name="l1"/>
  <joint name="j1" type="revolute"><parent>base</parent><child>nothere</child></joint>
  <joint name="j2" type="revolute"><parent>base</parent><child>l1</child></joint>
  <include><uri>model://no_such_model_anywhere</uri></include>
</model></sdf>
)");
  const auto e = load_error(bad);
  const std::string text = all_of(e);
  CHECK(contains(text, "bad.sdf:5"));  // j1, placed by its name: libsdformat gives no line
  CHECK(contains(text, "nothere"));
  CHECK(contains(text, "bad.sdf:7"));  // the include, at libsdformat's line
  CHECK(contains(text, "model://no_such_model_anywhere"));
  CHECK(e.details().size() >= 2);

  // The reader's own: a limit upside down and a negative damping, both reported.
  const std::string values = scratch.write("values.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><model name="m">
  <link name="base"/>
  <link name="l1">)" + inertial(1) + R"(</link>
  <link name="l2">)" + inertial(1) + R"(</link>
  <joint name="j1" type="revolute"><parent>base</parent><child>l1</child>
    <axis><xyz>0 0 1</xyz><limit><lower>1</lower><upper>-1</upper></limit></axis></joint>
  <joint name="j2" type="revolute"><parent>l1</parent><child>l2</child>
    <axis><xyz>0 0 1</xyz><dynamics><damping>-1</damping></dynamics></axis></joint>
</model></sdf>
)");
  const std::string both = all_of(load_error(values));
  CHECK(contains(both, "values.sdf:7: joint[j1].axis.limit"));
  CHECK(contains(both, "values.sdf:9: error: joint[j2].axis.dynamics.damping"));

  // Not XML at all: tinyxml2's place.
  CHECK(contains(load_error(scratch.write("broken.sdf", "<sdf version='1.9'><model name='m'>\n<link>\n</sdf>")).what(),
                 "broken.sdf:"));
}

TEST_CASE("sdf: an <include> of model://NAME is found through SDF_PATH; a world's that is not is named") {
  Scratch scratch;
  std::filesystem::create_directories(scratch.dir / "models" / "pendulum");
  scratch.write("models/pendulum/model.config", "<?xml version='1.0'?><model><name>p</name><sdf version='1.9'>model.sdf</sdf></model>\n");
  scratch.write("models/pendulum/model.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><model name="pendulum"><link name="base"/>
<link name="bob"><pose>0 0 -1 0 0 0</pose>)" + inertial(1) + R"(</link>
<joint name="hinge" type="revolute"><parent>base</parent><child>bob</child><axis><xyz>1 0 0</xyz></axis></joint></model></sdf>
)");
  const std::string robot = scratch.write("robot.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><model name="robot"><link name="root">)" + inertial(3) + R"(</link>
  <include><uri>model://pendulum</uri><name>arm</name><pose>0 0 1 0 0 0</pose></include>
  <joint name="mount" type="fixed"><parent>root</parent><child>arm::base</child></joint>
</model></sdf>
)");
  const std::string world = scratch.write("world.sdf", R"(<?xml version="1.0"?>
<sdf version="1.9"><world name="w">
  <include><uri>model://no_such_robot</uri></include>
</world></sdf>
)");
  const char* before = std::getenv("SDF_PATH");
  const std::string saved = before ? before : "";
  ::setenv("SDF_PATH", (scratch.dir / "models").c_str(), 1);
  const eomgen::model::Model m = eomgen::description::load(robot);
  const eomgen::DescriptionError missing = load_error(world);
  if (before) ::setenv("SDF_PATH", saved.c_str(), 1);
  else ::unsetenv("SDF_PATH");
  REQUIRE(m.dof() == 1);
  CHECK(m.joints[0].name.raw() == "arm::hinge");
  CHECK(m.tips[0].name.raw() == "arm::bob");
  CHECK(m.joints[0].origin.p(2, 0) == 0);  // the include 1 up, the bob (the hinge's child) 1 below its base
  // The included file's links are placed in that file (its line 2 holds the base).
  bool placed = false;
  for (const std::string& w : m.warnings) placed = placed || contains(w, "model.sdf:2: warning: link[arm::base]");
  CHECK(placed);
  CHECK(contains(missing.what(), "expected a <model> in the <world>, found none; 1 <include>s could not be found"));
  REQUIRE(missing.details().size() == 1);
  CHECK(contains(missing.details()[0], "world.sdf:3: Unable to find uri[model://no_such_robot]"));
}
