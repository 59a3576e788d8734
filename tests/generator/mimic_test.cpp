// Coupled (mimic) joints: a joint whose coordinate is multiplier q_source + offset adds no degree
// of freedom, and every quantity of the robot is that of the same robot with the joint
// independent, contracted by the coupling Jacobian G: M_c = G^T M G, tau_c = G^T tau(G q + b,
// G qd, G qdd), J_c = J G. Proved for the runtime against the uncoupled runtime, for the structured
// form against the runtime (verify), and for the generated header, compiled with -Werror, against
// both the runtime and the uncoupled robot's header, on random states to 1e-9. The robots: a
// gripper's second finger (prismatic, on its own branch), a revolute joint at -0.5 times another
// plus 0.3 rad, a prismatic one at 0.5 times another less 0.1 m, a floating base, and a tree with
// two joints tied to one source and one tied to a later joint (tests/generator/coupled_models.hpp).
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "emit/yaml_writer.hpp"
#include "emit/cpp/backend.hpp"
#include "emit/print.hpp"
#include "emit/report.hpp"
#include "error.hpp"
#include "eomgen/runtime.hpp"
#include "generator/coupled_models.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
#include "support/robot_files.hpp"
#include "description/load.hpp"
#include "identify/excite.hpp"
#include "identify/identify.hpp"
#include "identify/log.hpp"
#include "support/scratch.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/regressor.hpp"
#include "symbolic/structured.hpp"
#include "symbolic/verify.hpp"

namespace {

using eomgen::testing::CoupledCase;
using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

/// ||a - b|| / max(||b||, 1e-6): relative, and absolute where the reference is near zero.
double relative(const Mat& a, const Mat& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return (a - b).norm() / std::max(b.norm(), 1e-6);
}

/// The worst relative error per quantity, reported and checked at the end.
struct Worst {
  std::map<std::string, double> of;
  void add(const std::string& what, double e) { of[what] = std::max(of[what], e); }
  void check(const std::string& robot, double tolerance) const {
    std::string text;
    for (const auto& [what, e] : of) text += fmt::format(" {} {:.2g}", what, e);
    MESSAGE(robot << ": worst relative error" << text);
    for (const auto& entry : of) {
      const std::string& quantity = entry.first;
      CAPTURE(quantity);
      CHECK(entry.second < tolerance);
    }
  }
};

}  // namespace

TEST_CASE("coupled joints: the Model maps each joint to its coordinate, and nv and nq count the independent ones") {
  const std::vector<CoupledCase> cases = eomgen::testing::coupled_cases();
  const eomgen::model::Model& panda = cases[0].coupled;
  REQUIRE(panda.dof() == 9);
  CHECK(panda.coordinates() == 8);
  CHECK(panda.nv() == 8);
  CHECK(panda.nq() == 8);
  CHECK(panda.coupled());
  CHECK(!cases[0].independent.coupled());
  CHECK(panda.coordinate(8) == panda.coordinate(7));  // the second finger follows the first
  CHECK(panda.coordinate(7) == 7);
  CHECK(panda.independent_joint(7) == 7);
  const eomgen::model::Model& torso = cases[4].coupled;
  // torso, left yaw, left pitch, left elbow (-> right yaw), right yaw, right pitch (-> left
  // pitch), right elbow (-> left pitch): four coordinates.
  REQUIRE(torso.dof() == 7);
  CHECK(torso.coordinates() == 4);
  const std::vector<int> coordinate = {0, 1, 2, 3, 3, 2, 2};
  for (int i = 0; i < torso.dof(); ++i) {
    CAPTURE(i);
    CHECK(torso.coordinate(i) == coordinate[static_cast<std::size_t>(i)]);
  }
  CHECK(torso.independent_joint(3) == 4);
  CHECK((torso.multiplier(6) - GiNaC::numeric(-1, 2)).is_zero());
  CHECK((torso.offset(6) - GiNaC::numeric(3, 10)).is_zero());
  const GiNaC::matrix G = torso.coupling();
  CHECK(G.rows() == 7);
  CHECK(G.cols() == 4);
  CHECK(G(3, 3).is_equal(-1));
  CHECK(G(5, 2).is_equal(1));
  CHECK(G(5, 1).is_zero());
  const eomgen::model::Model& floating = cases[3].coupled;
  CHECK(floating.nv() == 6 + 5);
  CHECK(floating.nq() == 7 + 5);
  // A joint coupled to a coupled joint is refused where the derivations start.
  eomgen::model::Model chained = torso;
  chained.joints[1].mimic = eomgen::model::Mimic{6, 1, 0, {}};
  try {
    eomgen::symbolic::derive_structured(chained);
    FAIL("a joint coupled to a coupled joint was derived");
  } catch (const eomgen::ModelError& e) {
    CHECK(std::string(e.what()).find("not an independent joint") != std::string::npos);
  }
}

TEST_CASE("coupled joints: the runtime's every algorithm is the uncoupled runtime's, contracted by G") {
  for (const CoupledCase& c : eomgen::testing::coupled_cases()) {
    CAPTURE(c.name);
    const eomgen::Model<double> rt = eomgen::model::to_runtime(c.coupled), ru = eomgen::model::to_runtime(c.independent);
    eomgen::Data<double> dc(rt), du(ru);
    REQUIRE(rt.coupled());
    REQUIRE(rt.nv() == c.coupled.nv());
    REQUIRE(rt.nq() == c.coupled.nq());
    REQUIRE(ru.nv() == c.independent.nv());
    const Mat G = eomgen::testing::coupling_matrix(c.coupled);
    std::mt19937 rng(5);
    Worst worst;
    for (int s = 0; s < 25; ++s) {
      const eomgen::testing::CoupledState x = eomgen::testing::random_coupled_state(c.coupled, rng);
      const Vec q_j = eomgen::testing::joint_configuration(c.coupled, x.q), qd_j = G * x.qd, qdd_j = G * x.qdd;
      const Mat M = eomgen::crba(rt, dc, x.q), M_u = eomgen::crba(ru, du, q_j);
      worst.add("M", relative(M, G.transpose() * M_u * G));
      eomgen::Vec6<double> F;
      F << 1, -2, 3, 0.5, -1, 2;
      for (int tip = 0; tip < static_cast<int>(rt.tips.size()); ++tip)
        worst.add("tau", relative(eomgen::rnea(rt, dc, x.q, x.qd, x.qdd, F, tip),
                                  G.transpose() * eomgen::rnea(ru, du, q_j, qd_j, qdd_j, F, tip)));
      const Vec h = eomgen::nonlinear_effects(rt, dc, x.q, x.qd);
      worst.add("h", relative(h, G.transpose() * eomgen::nonlinear_effects(ru, du, q_j, qd_j)));
      worst.add("g", relative(eomgen::gravity_vector(rt, dc, x.q), G.transpose() * eomgen::gravity_vector(ru, du, q_j)));
      worst.add("c", relative(eomgen::coriolis_vector(rt, dc, x.q, x.qd), G.transpose() * eomgen::coriolis_vector(ru, du, q_j, qd_j)));
      worst.add("J^T F", relative(eomgen::tip_wrench_torque(rt, dc, x.q, F), G.transpose() * eomgen::tip_wrench_torque(ru, du, q_j, F)));
      if (!rt.floating) {
        const Mat C = eomgen::coriolis_matrix(rt, dc, x.q, x.qd);
        worst.add("C", relative(C, G.transpose() * eomgen::coriolis_matrix(ru, du, q_j, qd_j) * G));
        worst.add("C qd = c", relative(C * x.qd, eomgen::coriolis_vector(rt, dc, x.q, x.qd)));
      }
      // Forward dynamics, three ways, against (G^T M G)^-1 (tau - G^T h).
      const Vec tau = Vec::Random(rt.nv()) * 5;
      const Vec qdd = M.lu().solve(tau - h);
      worst.add("qdd (aba)", relative(eomgen::aba(rt, dc, x.q, x.qd, tau), qdd));
      worst.add("qdd (ldlt)", relative(eomgen::forward_dynamics(rt, dc, x.q, x.qd, tau), qdd));
      worst.add("qdd (ltl)", relative(eomgen::forward_dynamics_ltl(rt, dc, x.q, x.qd, tau), qdd));
      for (int tip = 0; tip < static_cast<int>(rt.tips.size()); ++tip) {
        worst.add("tip pose", relative(eomgen::tip_pose(rt, dc, x.q, tip).matrix(), eomgen::tip_pose(ru, du, q_j, tip).matrix()));
        eomgen::Matrix6X<double> J(6, rt.nv()), J_u(6, ru.nv()), Js(6, rt.nv()), Js_u(6, ru.nv());
        eomgen::body_jacobian(rt, dc, x.q, J, tip);
        eomgen::body_jacobian(ru, du, q_j, J_u, tip);
        worst.add("J_b", relative(J, J_u * G));
        eomgen::space_jacobian(rt, dc, x.q, Js, tip);
        eomgen::space_jacobian(ru, du, q_j, Js_u, tip);
        worst.add("J_s", relative(Js, Js_u * G));
      }
      worst.add("K", std::abs(eomgen::kinetic_energy(rt, dc, x.q, x.qd) - eomgen::kinetic_energy(ru, du, q_j, qd_j)) /
                         std::max(1.0, std::abs(eomgen::kinetic_energy(ru, du, q_j, qd_j))));
      worst.add("P", std::abs(eomgen::potential_energy(rt, dc, x.q) - eomgen::potential_energy(ru, du, q_j)) /
                         std::max(1.0, std::abs(eomgen::potential_energy(ru, du, q_j))));
      // The regressor: rows per coordinate, columns per body, and Y pi = tau.
      const Mat Y = eomgen::regressor(rt, dc, x.q, x.qd, x.qdd);
      REQUIRE(Y.rows() == rt.nv());
      REQUIRE(Y.cols() == 10 * rt.bodies());
      worst.add("Y", relative(Y, G.transpose() * eomgen::regressor(ru, du, q_j, qd_j, qdd_j)));
      const Vec armature = G.transpose() * (Vec(ru.joint_nv()) << Vec::Zero(ru.v_offset()), ru.armature).finished().asDiagonal() * G * x.qdd;
      worst.add("Y pi", relative(Y * eomgen::inertial_parameters(rt) + armature, eomgen::rnea(rt, dc, x.q, x.qd, x.qdd)));
      // Integration moves the coordinates; the joints follow them.
      Vec q_next(rt.nq()), q_next_u(ru.nq());
      eomgen::integrate<double>(rt, x.q, x.qd, 0.01, q_next);
      eomgen::integrate<double>(ru, q_j, qd_j, 0.01, q_next_u);
      worst.add("integrate", relative(eomgen::testing::joint_configuration(c.coupled, q_next), q_next_u));
    }
    worst.check(c.name, 1e-9);
    // Vectors of joint space are refused: the coordinates are what the algorithms take.
    if (rt.nv() != ru.nv())
      CHECK_THROWS_AS(eomgen::rnea(rt, dc, Vec::Zero(ru.nq()), Vec::Zero(ru.nv()), Vec::Zero(ru.nv())), std::invalid_argument);
    CHECK_THROWS_AS(eomgen::ltl_factor(rt, dc), std::invalid_argument);
  }
}

TEST_CASE("coupled joints: the structured form equals the runtime (verify), and a wrong coupling fails it") {
  for (const CoupledCase& c : eomgen::testing::coupled_cases()) {
    CAPTURE(c.name);
    const eomgen::symbolic::StructuredEquations eq = eomgen::symbolic::derive_structured(c.coupled);
    CHECK(eq.qd.size() == static_cast<std::size_t>(c.coupled.nv()));
    CHECK(eq.q.size() == static_cast<std::size_t>(c.coupled.nq()));
    CHECK(eq.M.rows() == static_cast<unsigned>(c.coupled.nv()));
    const eomgen::symbolic::VerifyResult r = eomgen::symbolic::verify(c.coupled, eq, 20, 11);
    MESSAGE(r.text(c.name));
    CHECK(r.passed());
    // The same equations against a runtime whose coupling differs: the comparison must see it.
    eomgen::model::Model other = c.coupled;
    for (eomgen::model::Joint& j : other.joints)
      if (j.mimic) j.mimic->multiplier = j.mimic->multiplier * GiNaC::numeric(9, 10);
    CHECK(!eomgen::symbolic::verify(other, eq, 5, 11).passed());
  }
}

TEST_CASE("coupled joints: the regressor's rows are per coordinate and Y pi is tau, base parameters included") {
  for (const CoupledCase& c : eomgen::testing::coupled_cases()) {
    CAPTURE(c.name);
    if (c.coupled.floating_base) continue;  // the floating base's regressor is the runtime's, above
    const eomgen::symbolic::Regressor reg = eomgen::symbolic::derive_regressor(c.coupled);
    REQUIRE(reg.Y.rows() == static_cast<unsigned>(c.coupled.nv()));
    const eomgen::symbolic::BaseParameters base = eomgen::symbolic::base_parameters(reg, c.coupled);
    CHECK(!base.independent.empty());
    std::vector<GiNaC::ex> entries;
    for (unsigned r = 0; r < reg.Y.rows(); ++r)
      for (unsigned k = 0; k < reg.Y.cols(); ++k) entries.push_back(reg.Y(r, k));
    const eomgen::symbolic::Dag::Evaluator evaluate(reg.dag, entries);
    const eomgen::Model<double> rt = eomgen::model::to_runtime(c.coupled);
    eomgen::Data<double> data(rt);
    const eomgen::testing::detail::Friction friction = eomgen::testing::detail::friction_of(c.coupled);
    Vec pi(reg.Y.cols());
    for (unsigned k = 0; k < reg.Y.cols(); ++k) pi[k] = eomgen::model::evaluate(reg.parameters[k].value, c.coupled.defaults());
    std::mt19937 rng(3);
    Worst worst;
    for (int s = 0; s < 10; ++s) {
      const eomgen::testing::CoupledState x = eomgen::testing::random_coupled_state(c.coupled, rng);
      GiNaC::exmap at = c.coupled.defaults();
      for (std::size_t k = 0; k < reg.q.size(); ++k) at[reg.q[k]] = x.q[static_cast<Eigen::Index>(k)];
      for (std::size_t k = 0; k < reg.qd.size(); ++k)
        at[reg.qd[k]] = x.qd[static_cast<Eigen::Index>(k)], at[reg.qdd[k]] = x.qdd[static_cast<Eigen::Index>(k)];
      const std::vector<double> v = evaluate(at);
      const Mat Y = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          v.data(), reg.Y.rows(), reg.Y.cols());
      worst.add("Y pi", relative(Y * pi, eomgen::rnea(rt, data, x.q, x.qd, x.qdd) + friction(x.qd)));
    }
    worst.check(c.name, 1e-9);
  }
}

TEST_CASE("coupled joints: the printouts and identification count the independent coordinates; the report refuses a coupling") {
  const std::vector<CoupledCase> cases = eomgen::testing::coupled_cases();
  const eomgen::model::Model& torso = cases[4].coupled;
  // The structured form is printed (the closed form is derived for independent joints only).
  eomgen::emit::PrintOptions options;
  options.format = eomgen::emit::Format::json;
  const std::string json = eomgen::emit::print(torso, options);
  CHECK(json.find("\"coordinates\": [\"q1\", \"q2\", \"q3\", \"q5\"]") != std::string::npos);
  options.format = eomgen::emit::Format::text;
  const std::string text = eomgen::emit::print(torso, options);
  CHECK(text.find("coordinates: q₁, q₂, q₃, q₅; q₄ = -q₅; q₆ = q₃; q₇ = -0.5 q₃ + 0.3\n") != std::string::npos);
  CHECK(text.find("s₄ = sin(-q₅)") != std::string::npos);
  CHECK_THROWS_AS(eomgen::symbolic::derive_closed_form(torso, true), eomgen::ModelError);
  CHECK_THROWS_AS(eomgen::emit::report_latex(torso, {}), eomgen::EmitError);
  // convert writes each tie as a YAML mimic:, which reads back to the same coupling.
  const eomgen::testing::Scratch scratch;
  const eomgen::model::Model back = eomgen::description::load(scratch.write("torso.yaml", eomgen::emit::write_yaml(torso)));
  REQUIRE(back.dof() == torso.dof());
  for (int i = 0; i < torso.dof(); ++i) {
    CAPTURE(i);
    CHECK(back.coordinate(i) == torso.coordinate(i));
    CHECK((back.multiplier(i) - torso.multiplier(i)).is_zero());
    CHECK((back.offset(i) - torso.offset(i)).is_zero());
  }
  // identify: a log's columns and the excitation's ranges per independent coordinate, a coupled
  // joint's limits narrowing its source's.
  const eomgen::model::Model& panda = cases[0].coupled;
  const eomgen::identify::LogColumns columns = eomgen::identify::log_columns(panda);
  CHECK(columns.q_names.size() == static_cast<std::size_t>(panda.nq()));
  CHECK(columns.v_names.size() == static_cast<std::size_t>(panda.nv()));
  eomgen::model::Model narrowed = panda;
  narrowed.joints[8].limits.upper = GiNaC::numeric(1, 50);
  const std::vector<eomgen::identify::JointRange> ranges = eomgen::identify::joint_ranges(narrowed);
  REQUIRE(ranges.size() == static_cast<std::size_t>(panda.coordinates()));
  CHECK(ranges[7].upper == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(eomgen::identify::joint_ranges(panda)[7].upper == doctest::Approx(eomgen::model::evaluate(*panda.joints[7].limits.upper, {})).epsilon(1e-12));
}

TEST_CASE("coupled joints: identify recovers a coupled gripper's base parameters from a log of its coordinates") {
  // An arm with a wrist and two fingers sliding apart on the hand, the second tied to the first.
  const eomgen::testing::Scratch scratch;
  const std::string yaml = R"(name: gripper_arm
gravity: [0, 0, -9.81]
kinematics: frames
joints:
  - name: yaw
    type: revolute
    axis: [0, 0, 1]
    link: {name: base_turn, mass: 2.0, com: [0.01, 0.02, 0.1], inertia: {ixx: 0.02, iyy: 0.03, izz: 0.01, ixy: 0.001, ixz: 0.002, iyz: 0.003}}
  - name: shoulder
    type: revolute
    origin: {xyz: [0, 0, 0.3]}
    axis: [0, 1, 0]
    link: {name: upper_arm, mass: 1.5, com: [0.2, 0.01, 0.02], inertia: {ixx: 0.004, iyy: 0.03, izz: 0.031, ixy: 0.001, ixz: 0.0005, iyz: 0.0002}}
  - name: elbow
    type: revolute
    origin: {xyz: [0.4, 0, 0]}
    axis: [0, 1, 0]
    link: {name: forearm, mass: 1.0, com: [0.15, 0.02, 0.01], inertia: {ixx: 0.002, iyy: 0.02, izz: 0.021, ixy: 0.0003, ixz: 0.0002, iyz: 0.0001}}
  - name: wrist
    type: revolute
    origin: {xyz: [0.3, 0, 0]}
    axis: [1, 0, 0]
    link: {name: hand, mass: 0.5, com: [0.05, 0.01, 0.02], inertia: {ixx: 0.001, iyy: 0.0012, izz: 0.0011, ixy: 0.0001, ixz: 0.0002, iyz: 0.00015}}
  - name: finger_1
    type: prismatic
    origin: {xyz: [0.1, 0.02, 0]}
    axis: [0, 1, 0]
    link: {name: finger_left, mass: 0.1, com: [0.02, 0.01, 0.003], inertia: {ixx: 0.00002, iyy: 0.00003, izz: 0.00004, ixy: 0.000001, ixz: 0.000002, iyz: 0.000003}}
  - name: finger_2
    parent: wrist
    type: prismatic
    origin: {xyz: [0.1, -0.02, 0]}
    axis: [0, -1, 0]
    link: {name: finger_right, mass: 0.12, com: [0.025, -0.01, 0.004], inertia: {ixx: 0.00003, iyy: 0.00002, izz: 0.00005, ixy: 0.000002, ixz: 0.000001, iyz: 0.000002}}
tips:
  - {name: between_fingers, link: hand, xyz: [0.15, 0, 0]}
)";
  const eomgen::model::Model independent = eomgen::description::load(scratch.write("gripper_arm.yaml", yaml));
  const eomgen::model::Model gripper = eomgen::testing::couple(independent, {{"finger_2", "finger_1", 1, 0}});
  REQUIRE(gripper.nv() == 5);
  eomgen::identify::FrictionOptions exact_sign;  // the runtime's Coulomb friction is f_c sign(qd)
  exact_sign.coulomb_scale = 0;
  const eomgen::identify::BaseRegressor base = eomgen::identify::base_regressor_function(gripper, exact_sign);
  const eomgen::identify::BaseRegressor base_independent = eomgen::identify::base_regressor_function(independent, exact_sign);
  // The fingers moving together leave fewer combinations to identify than fingers of their own.
  CHECK(base.names.size() < base_independent.names.size());
  const eomgen::symbolic::Regressor reg = eomgen::symbolic::derive_regressor(gripper);
  const eomgen::identify::BaseRegressorFunction on_dag =
      eomgen::identify::dag_base_regressor(reg, eomgen::symbolic::base_parameters(reg, gripper), gripper);
  const eomgen::Model<double> rt = eomgen::model::to_runtime(gripper);
  eomgen::Data<double> data(rt);
  const eomgen::testing::detail::Friction friction = eomgen::testing::detail::friction_of(gripper);
  // A log of random states, tau from the runtime: the fit is exact.
  const int samples = 200;
  eomgen::identify::Log log;
  log.file = "log.csv";
  log.q.resize(samples, gripper.nq());
  log.qd.resize(samples, gripper.nv());
  log.qdd.resize(samples, gripper.nv());
  log.tau.resize(samples, gripper.nv());
  std::mt19937 rng(41);
  double worst_dag = 0;
  for (int s = 0; s < samples; ++s) {
    const eomgen::testing::CoupledState x = eomgen::testing::random_coupled_state(gripper, rng);
    log.q.row(s) = x.q.transpose();
    log.qd.row(s) = x.qd.transpose();
    log.qdd.row(s) = x.qdd.transpose();
    log.tau.row(s) = (eomgen::rnea(rt, data, x.q, x.qd, x.qdd) + friction(x.qd)).transpose();
    log.lines.push_back(s + 2);
    if (s < 5) {
      Mat Y_b(gripper.nv(), static_cast<Eigen::Index>(base.names.size())), Y_dag = Y_b;
      base.evaluate(x.q, x.qd, x.qdd, Y_b);
      on_dag(x.q, x.qd, x.qdd, Y_dag);
      worst_dag = std::max(worst_dag, relative(Y_b, Y_dag));
    }
  }
  log.end_line = samples + 2;
  CHECK(worst_dag < 1e-12);
  const eomgen::identify::IdentifyResult fit = eomgen::identify::identify(log, base.evaluate, base.names, base.expressions);
  const Vec beta = base.K * eomgen::identify::standard_parameter_values(gripper, base.standard);
  MESSAGE("gripper_arm: " << base.names.size() << " base parameters (" << base_independent.names.size()
                          << " with the fingers independent), worst relative error " << relative(fit.value, beta)
                          << ", residual " << fit.residual_rms.norm());
  CHECK(fit.residual_rms.size() == gripper.nv());
  CHECK(relative(fit.value, beta) < 1e-9);
}

namespace {

/// The driver's text: per state (read from stdin: q, qd, qdd, tau of the coupled robot, then q,
/// qd, qdd of the uncoupled one in joint space), each function of both headers as a line of its
/// name and values (row-major).
std::string driver_text(const CoupledCase& c) {
  const std::string C = c.name, U = c.name + "_independent";
  std::string d = fmt::format("#include <cstdio>\n#include <iostream>\n#include \"{0}.hpp\"\n#include \"{1}.hpp\"\n", C, U);
  d += "template <class D> void put(const char* name, const Eigen::MatrixBase<D>& x) {\n"
       "  std::printf(\"%s\", name);\n"
       "  for (Eigen::Index r = 0; r < x.rows(); ++r)\n"
       "    for (Eigen::Index k = 0; k < x.cols(); ++k) std::printf(\" %.17g\", static_cast<double>(x(r, k)));\n"
       "  std::printf(\"\\n\");\n}\n"
       "void put(const char* name, double x) { std::printf(\"%s %.17g\\n\", name, x); }\n"
       "template <class V> bool read(V& v) {\n"
       "  for (Eigen::Index k = 0; k < v.size(); ++k)\n    if (!(std::cin >> v[k])) return false;\n  return true;\n}\n";
  d += fmt::format("int main() {{\n  namespace c = {0};\n  namespace u = {1};\n", C, U);
  d += "  c::Configuration<double> q;\n  c::Vector<double> qd, qdd, tau;\n  u::Configuration<double> qj;\n  u::Vector<double> qdj, qddj;\n"
       "  c::Wrench<double> F;\n  F << 1, -2, 3, 0.5, -1, 2;\n"
       "  while (read(q) && read(qd) && read(qdd) && read(tau) && read(qj) && read(qdj) && read(qddj)) {\n";
  for (const char* h : {"c", "u"}) {
    const std::string x = h, Q = x == "c" ? "q" : "qj", Qd = x == "c" ? "qd" : "qdj", Qdd = x == "c" ? "qdd" : "qddj";
    const auto line = [&](const std::string& name, const std::string& call) {
      d += fmt::format("    put(\"{0}.{1}\", {0}::{2});\n", x, name, call);
    };
    line("M", "mass_matrix(" + Q + ")");
    line("tau", "inverse_dynamics(" + Q + ", " + Qd + ", " + Qdd + ")");
    line("h", "nonlinear_effects(" + Q + ", " + Qd + ")");
    line("g", "gravity_vector(" + Q + ")");
    line("c", "coriolis_vector(" + Q + ", " + Qd + ")");
    if (!c.coupled.floating_base) line("C", "coriolis_matrix(" + Q + ", " + Qd + ")");
    line("K", "kinetic_energy(" + Q + ", " + Qd + ")");
    line("P", "potential_energy(" + Q + ")");
    line("friction", "friction_torque(" + Qd + ")");
    line("T", "tip_pose<0>(" + Q + ")");
    line("J_b", "body_jacobian<0>(" + Q + ")");
    line("J_s", "space_jacobian<0>(" + Q + ")");
    line("Jdot_qd", "body_jacobian_dot_times_qd<0>(" + Q + ", " + Qd + ")");
    line("J^T F", "tip_wrench_torque<0>(" + Q + ", F)");
    line("dtau_dq", "inverse_dynamics_derivatives(" + Q + ", " + Qd + ", " + Qdd + ").dtau_dq");
    line("dtau_dqd", "inverse_dynamics_derivatives(" + Q + ", " + Qd + ", " + Qdd + ").dtau_dqd");
    const auto terms = fmt::format("{}::dynamics_terms({}, {})", x, Q, Qd);
    d += fmt::format("    put(\"{0}.terms.M\", {1}.M);\n    put(\"{0}.terms.h\", {1}.h);\n", x, terms);
  }
  // The coupled header's forward dynamics, its derivatives (with d tau/d q at the qdd it gives),
  // and its regressor.
  d += "    const c::Vector<double> fd = c::forward_dynamics(q, qd, tau);\n    put(\"c.fd\", fd);\n"
       "    const auto f = c::forward_dynamics_derivatives(q, qd, tau);\n"
       "    put(\"c.dqdd_dq\", f.dqdd_dq);\n    put(\"c.dqdd_dqd\", f.dqdd_dqd);\n    put(\"c.dqdd_dtau\", f.dqdd_dtau);\n"
       "    const auto at = c::inverse_dynamics_derivatives(q, qd, fd);\n    put(\"c.fd.dtau_dq\", at.dtau_dq);\n"
       "    put(\"c.fd.dtau_dqd\", at.dtau_dqd);\n"
       "    put(\"c.Y pi\", c::regressor(q, qd, qdd) * c::standard_parameters());\n"
       "    put(\"c.Y_b beta\", c::base_regressor(q, qd, qdd) * c::base_parameters(c::standard_parameters()));\n"
       "    std::printf(\"end\\n\");\n  }\n}\n";
  return d;
}

using Values = std::map<std::string, Vec>;

std::vector<Values> parse_values(const std::string& text) {
  std::vector<Values> out(1);
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line == "end") {
      out.emplace_back();
      continue;
    }
    // The name's words (it may have spaces), then the numbers.
    std::istringstream in(line);
    std::vector<double> numbers;
    std::string name;
    for (std::string word; in >> word;) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size() || (numbers.empty() && word.find_first_of("0123456789") == std::string::npos)) {
        REQUIRE(numbers.empty());
        name += (name.empty() ? "" : " ") + word;
        continue;
      }
      numbers.push_back(x);
    }
    out.back()[name] = Eigen::Map<const Vec>(numbers.data(), static_cast<Eigen::Index>(numbers.size()));
  }
  out.pop_back();
  return out;
}

/// A row-major printed matrix.
Mat as_matrix(const Vec& v, Eigen::Index rows) {
  REQUIRE(v.size() % rows == 0);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), rows, v.size() / rows);
}

}  // namespace

TEST_CASE("coupled joints: the generated header, compiled with -Werror, equals the runtime and the uncoupled robot's header through G" *
          doctest::test_suite("mimic") * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const CoupledCase& c : eomgen::testing::coupled_cases()) {
    CAPTURE(c.name);
    eomgen::emit::HeaderOptions coupled_options;
    coupled_options.name = c.name;
    coupled_options.source = c.name;
    coupled_options.regressor = true;
    const eomgen::emit::Header coupled = eomgen::emit::generate_header(c.coupled, coupled_options);
    CHECK(coupled.text.find(fmt::format("constexpr int nv = {};", c.coupled.nv())) != std::string::npos);
    CHECK(coupled.text.find("constexpr bool has_forward_dynamics = true;") != std::string::npos);
    // Each coupled joint a comment line of its tie.
    const std::map<std::string, std::string> tie = {
        {"panda_gripper", "//   coupled: panda_finger_joint2 = panda_finger_joint1 (prismatic, m, no entry of its own)\n"},
        {"ur5_coupled_wrist", "//   coupled: wrist_1_joint = -0.5 elbow_joint + 0.3 (revolute, rad, no entry of its own)\n"},
        {"cartesian_coupled", "//   coupled: joint3 = 0.5 joint1 - 0.1 (prismatic, m, no entry of its own)\n"},
        {"ur5_floating_coupled", "//   coupled: elbow_joint = -0.5 shoulder_lift_joint + 0.3 (revolute, rad, no entry of its own)\n"},
        {"torso_coupled", "//   coupled: left_elbow = -right_shoulder_yaw (revolute, rad, no entry of its own)\n"}};
    CHECK(coupled.text.find(tie.at(c.name)) != std::string::npos);
    scratch.write(c.name + ".hpp", coupled.text);
    eomgen::emit::HeaderOptions independent_options;
    independent_options.name = c.name + "_independent";
    independent_options.source = c.name;
    scratch.write(c.name + "_independent.hpp", eomgen::emit::generate_header(c.independent, independent_options).text);
    const std::string source = scratch.write(c.name + "_driver.cpp", driver_text(c));
    const std::string exe = (scratch.dir / (c.name + "_driver")).string();
    REQUIRE(eomgen::testing::run("g++ -std=c++17 -O0 -Wall -Wextra -Wpedantic -Werror -I/usr/include/eigen3 -I'" + scratch.dir.string() +
                                 "' '" + source + "' -o '" + exe + "'") == 0);

    const Mat G = eomgen::testing::coupling_matrix(c.coupled);
    const eomgen::Model<double> rt = eomgen::model::to_runtime(c.coupled);
    eomgen::Data<double> data(rt);
    const eomgen::testing::detail::Friction friction = eomgen::testing::detail::friction_of(c.coupled);
    std::mt19937 rng(23);
    std::vector<eomgen::testing::CoupledState> states;
    std::vector<Vec> taus;
    std::ostringstream in;
    in.precision(17);
    for (int s = 0; s < 20; ++s) {
      const eomgen::testing::CoupledState x = eomgen::testing::random_coupled_state(c.coupled, rng);
      const Vec tau = Vec::Random(c.coupled.nv()) * 5;
      const Vec q_j = eomgen::testing::joint_configuration(c.coupled, x.q), qd_j = G * x.qd, qdd_j = G * x.qdd;
      for (const Vec* v : {&x.q, &x.qd, &x.qdd, &tau, &q_j, &qd_j, &qdd_j})
        for (Eigen::Index k = 0; k < v->size(); ++k) in << (*v)[k] << ' ';
      in << '\n';
      states.push_back(x);
      taus.push_back(tau);
    }
    const std::string input = scratch.write(c.name + ".states", in.str()), output = (scratch.dir / (c.name + ".out")).string();
    REQUIRE(eomgen::testing::run("'" + exe + "' <'" + input + "' >'" + output + "'") == 0);
    const std::vector<Values> values = parse_values(eomgen::testing::read_text(output));
    REQUIRE(values.size() == states.size());

    const Eigen::Index nv = c.coupled.nv();
    Worst worst;
    for (std::size_t s = 0; s < states.size(); ++s) {
      const eomgen::testing::CoupledState& x = states[s];
      const Values& v = values[s];
      const auto got = [&](const std::string& name) -> const Vec& {
        const auto it = v.find(name);
        REQUIRE_MESSAGE(it != v.end(), name << " is missing from the driver's output");
        return it->second;
      };
      const Mat M = as_matrix(got("c.M"), nv);
      // (a) Against the runtime of the coupled robot.
      worst.add("M", relative(M, eomgen::crba(rt, data, x.q)));
      worst.add("tau", relative(got("c.tau"), eomgen::rnea(rt, data, x.q, x.qd, x.qdd) + friction(x.qd)));
      worst.add("h", relative(got("c.h"), eomgen::nonlinear_effects(rt, data, x.q, x.qd) + friction(x.qd)));
      worst.add("g", relative(got("c.g"), eomgen::gravity_vector(rt, data, x.q)));
      worst.add("c", relative(got("c.c"), eomgen::coriolis_vector(rt, data, x.q, x.qd)));
      if (!c.coupled.floating_base)
        worst.add("C", relative(as_matrix(got("c.C"), nv), eomgen::coriolis_matrix(rt, data, x.q, x.qd)));
      worst.add("K", relative(got("c.K"), Vec::Constant(1, eomgen::kinetic_energy(rt, data, x.q, x.qd))));
      worst.add("P", relative(got("c.P"), Vec::Constant(1, eomgen::potential_energy(rt, data, x.q))));
      worst.add("tip pose", relative(as_matrix(got("c.T"), 4), eomgen::tip_pose(rt, data, x.q).matrix()));
      eomgen::Matrix6X<double> J(6, nv);
      eomgen::body_jacobian(rt, data, x.q, J);
      worst.add("J_b", relative(as_matrix(got("c.J_b"), 6), J));
      eomgen::space_jacobian(rt, data, x.q, J);
      worst.add("J_s", relative(as_matrix(got("c.J_s"), 6), J));
      eomgen::Vec6<double> F;
      F << 1, -2, 3, 0.5, -1, 2;
      worst.add("J^T F", relative(got("c.J^T F"), eomgen::tip_wrench_torque(rt, data, x.q, F)));
      worst.add("qdd", relative(got("c.fd"), eomgen::forward_dynamics(rt, data, x.q, x.qd, Vec(taus[s] - friction(x.qd)))));
      worst.add("dynamics_terms", relative(as_matrix(got("c.terms.M"), nv), M) + relative(got("c.terms.h"), got("c.h")));
      worst.add("Y pi", relative(got("c.Y pi"), got("c.tau")));
      worst.add("Y_b beta", relative(got("c.Y_b beta"), got("c.tau")));
      // (b) Against the uncoupled robot's header, contracted by G.
      const Eigen::Index nj = G.rows();
      worst.add("G^T M G", relative(M, G.transpose() * as_matrix(got("u.M"), nj) * G));
      worst.add("G^T tau", relative(got("c.tau"), G.transpose() * got("u.tau")));
      worst.add("G^T h", relative(got("c.h"), G.transpose() * got("u.h")));
      worst.add("G^T friction", relative(got("c.friction"), G.transpose() * got("u.friction")));
      if (!c.coupled.floating_base)
        worst.add("G^T C G", relative(as_matrix(got("c.C"), nv), G.transpose() * as_matrix(got("u.C"), nj) * G));
      worst.add("J_b G", relative(as_matrix(got("c.J_b"), 6), as_matrix(got("u.J_b"), 6) * G));
      worst.add("Jdot qd", relative(got("c.Jdot_qd"), got("u.Jdot_qd")));
      worst.add("K, P", relative(got("c.K"), got("u.K")) + relative(got("c.P"), got("u.P")));
      worst.add("G^T dtau/dq G", relative(as_matrix(got("c.dtau_dq"), nv), G.transpose() * as_matrix(got("u.dtau_dq"), nj) * G));
      worst.add("G^T dtau/dqd G", relative(as_matrix(got("c.dtau_dqd"), nv), G.transpose() * as_matrix(got("u.dtau_dqd"), nj) * G));
      // (c) Forward dynamics' derivatives: d qdd/d x = -M^-1 d tau/d x at its qdd, d qdd/d tau = M^-1.
      worst.add("M dqdd/dq", relative(M * as_matrix(got("c.dqdd_dq"), nv), -as_matrix(got("c.fd.dtau_dq"), nv)));
      worst.add("M dqdd/dqd", relative(M * as_matrix(got("c.dqdd_dqd"), nv), -as_matrix(got("c.fd.dtau_dqd"), nv)));
      worst.add("M dqdd/dtau", relative(M * as_matrix(got("c.dqdd_dtau"), nv), Mat::Identity(nv, nv)));
    }
    worst.check(c.name, 1e-9);
  }
}

TEST_CASE("coupled joints: --mimic coupled|independent on the command line, coupled by default, in the banner's command") {
  const eomgen::testing::Scratch scratch;
  const std::string cli = EOMGEN_CLI, urdf = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/panda_with_fingers.urdf";
  const auto run = [&](const std::string& args) {
    const std::string out = (scratch.dir / "out.txt").string();
    REQUIRE(eomgen::testing::run("'" + cli + "' " + args + " >'" + out + "' 2>&1") == 0);
    return eomgen::testing::read_text(out);
  };
  const std::string coupled = run("info '" + urdf + "'"), also_coupled = run("info '" + urdf + "' --mimic coupled");
  CHECK(coupled.find("9 joints in a tree, 8 of them independent") != std::string::npos);
  CHECK(coupled.find("      coupled: q9 = q8 (joint 8's coordinate, no degree of freedom of its own)\n") != std::string::npos);
  CHECK(also_coupled == coupled);
  const std::string independent = run("info '" + urdf + "' --mimic independent");
  CHECK(independent.find("9 joints in a tree\n") != std::string::npos);
  CHECK(independent.find("coupled:") == std::string::npos);
  CHECK(independent.find("modelled as independent joints, each with its own coordinate: panda_finger_joint2") != std::string::npos);
  const std::string dir = scratch.dir.string();
  run("generate '" + urdf + "' --name fingers -o '" + dir + "' --functions mass_matrix --quiet");
  run("generate '" + urdf + "' --name fingers_independent -o '" + dir + "' --functions mass_matrix --mimic independent --quiet");
  const std::string header = eomgen::testing::read_text(scratch.dir / "fingers.hpp");
  const std::string header_independent = eomgen::testing::read_text(scratch.dir / "fingers_independent.hpp");
  CHECK(header.find("constexpr int nv = 8;") != std::string::npos);
  CHECK(header.find("--mimic") == std::string::npos);
  CHECK(header_independent.find("constexpr int nv = 9;") != std::string::npos);
  CHECK(header_independent.find(" --mimic independent") != std::string::npos);
  const std::string wrong = (scratch.dir / "wrong.txt").string();
  CHECK(eomgen::testing::run("'" + cli + "' info '" + urdf + "' --mimic sometimes >'" + wrong + "' 2>&1") != 0);
  CHECK(eomgen::testing::read_text(wrong).find("--mimic") != std::string::npos);
}

TEST_CASE("coupled joints: a YAML's mimic with a multiplier over the parameters stays symbolic, and Params sets it") {
  const eomgen::testing::Scratch scratch;
  const std::string yaml = R"(name: tied_arm
parameters:
  k: {value: 0.7, description: "the third joint's ratio to the second"}
kinematics: frames
joints:
  - name: j1
    type: revolute
    axis: [0, 0, 1]
    link: {name: l1, mass: 2.0, com: [0.1, 0, 0.05], inertia: {ixx: 0.02, iyy: 0.03, izz: 0.01}}
  - name: j2
    type: revolute
    origin: {xyz: [0, 0, 0.3]}
    axis: [0, 1, 0]
    link: {name: l2, mass: 1.5, com: [0.2, 0.01, 0], inertia: {ixx: 0.004, iyy: 0.03, izz: 0.031}}
  - name: j3
    type: revolute
    origin: {xyz: [0.4, 0, 0]}
    axis: [0, 1, 0]
    mimic: {joint: j2, multiplier: k, offset: 0.1}
    link: {name: l3, mass: 1.0, com: [0.15, 0, 0.01], inertia: {ixx: 0.002, iyy: 0.02, izz: 0.021}}
)";
  const eomgen::model::Model m = eomgen::description::load(scratch.write("tied_arm.yaml", yaml));
  REQUIRE(m.joints[2].mimic);
  CHECK(m.nv() == 2);
  CHECK(!GiNaC::is_a<GiNaC::numeric>(m.joints[2].mimic->multiplier));
  const eomgen::symbolic::VerifyResult r = eomgen::symbolic::verify(m, 20);
  CHECK(r.passed());
  // At another k the equations follow it: the same description with k = 0.4 written in.
  eomgen::model::Model at = m;
  at.parameters[0].value = 0.4;
  CHECK(eomgen::symbolic::verify(at, 10).passed());
  const eomgen::symbolic::Regressor reg = eomgen::symbolic::derive_regressor(m);
  CHECK(!eomgen::symbolic::base_parameters(reg, m).independent.empty());
  eomgen::emit::HeaderOptions options;
  options.regressor = true;
  const std::string header = eomgen::emit::generate_header(m, options).text;
  CHECK(header.find("S(p.k)") != std::string::npos);
  CHECK(header.find("//   coupled: j3 = 0.7 j2 + 0.1 (revolute, rad, no entry of its own)") != std::string::npos);
}
