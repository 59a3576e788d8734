// The symbolic regressor and base parameters (symbolic/regressor.hpp): Y pi is the runtime's
// Newton-Euler torque plus friction for the description's pi and for random, non-physical pi;
// the base parameters group it exactly; the PUMA 560's count is the published one.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <Eigen/Dense>
#include <filesystem>
#include <random>

#include "description/load.hpp"
#include "emit/print.hpp"
#include "eomgen/rnea.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"
#include "symbolic/regressor.hpp"

using namespace eomgen;
namespace fs = std::filesystem;

namespace {

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State random_state(const model::Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  State s{Eigen::VectorXd(m.nq()), Eigen::VectorXd(m.nv()), Eigen::VectorXd(m.nv())};
  for (int k = 0; k < m.nq(); ++k) s.q[k] = u(rng);
  for (int k = 0; k < m.nv(); ++k) s.qd[k] = u(rng), s.qdd[k] = u(rng);
  if (m.floating_base) s.q.segment<4>(3).normalize();
  return s;
}

GiNaC::exmap values_at(const symbolic::Regressor& r, const model::Model& m, const State& s) {
  GiNaC::exmap v = m.defaults();
  for (std::size_t k = 0; k < r.q.size(); ++k) v[r.q[k]] = s.q[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < r.qd.size(); ++k) {
    v[r.qd[k]] = s.qd[static_cast<Eigen::Index>(k)];
    v[r.qdd[k]] = s.qdd[static_cast<Eigen::Index>(k)];
  }
  return v;
}

/// Y at s, from the DAG's numeric evaluator.
Eigen::MatrixXd evaluate_Y(const symbolic::Regressor& r, const model::Model& m, const State& s) {
  std::vector<GiNaC::ex> entries;
  for (unsigned i = 0; i < r.Y.rows(); ++i)
    for (unsigned c = 0; c < r.Y.cols(); ++c) entries.push_back(r.Y(i, c));
  const std::vector<double> y = symbolic::Dag::Evaluator(r.dag, entries)(values_at(r, m, s));
  Eigen::MatrixXd Y(r.Y.rows(), r.Y.cols());
  for (unsigned i = 0; i < r.Y.rows(); ++i)
    for (unsigned c = 0; c < r.Y.cols(); ++c) Y(i, c) = y[std::size_t{i} * r.Y.cols() + c];
  return Y;
}

/// The runtime's tau with the bodies' standard parameters replaced by pi (and friction added).
Eigen::VectorXd runtime_tau(const model::Model& m, const symbolic::Regressor& r, const Eigen::VectorXd& pi, const State& s) {
  Model<double> rt = model::to_runtime(m);
  const auto body = [&](int b) -> SpatialInertia<double>& { return b < 0 ? rt.G_base : rt.G[static_cast<std::size_t>(b)]; };
  Eigen::VectorXd viscous = Eigen::VectorXd::Zero(m.dof()), coulomb = Eigen::VectorXd::Zero(m.dof());
  rt.armature.setZero();
  for (std::size_t c = 0; c < r.parameters.size(); ++c) {
    const symbolic::StandardParameter& p = r.parameters[c];
    const double x = pi[static_cast<Eigen::Index>(c)];
    using K = symbolic::StandardParameter::Kind;
    switch (p.kind) {
      case K::mass: body(p.body).m = x; break;
      case K::first_moment_x: body(p.body).h[0] = x; break;
      case K::first_moment_y: body(p.body).h[1] = x; break;
      case K::first_moment_z: body(p.body).h[2] = x; break;
      case K::Ixx: body(p.body).I(0, 0) = x; break;
      case K::Ixy: body(p.body).I(0, 1) = body(p.body).I(1, 0) = x; break;
      case K::Iyy: body(p.body).I(1, 1) = x; break;
      case K::Ixz: body(p.body).I(0, 2) = body(p.body).I(2, 0) = x; break;
      case K::Iyz: body(p.body).I(1, 2) = body(p.body).I(2, 1) = x; break;
      case K::Izz: body(p.body).I(2, 2) = x; break;
      case K::armature: rt.armature[p.body] = x; break;
      case K::viscous: viscous[p.body] = x; break;
      case K::coulomb: coulomb[p.body] = x; break;
    }
  }
  // The runtime's link frame {i} is {j_i} moved to the description's centre of mass d: there
  // h' = h - m d and I' = I + [h][d] + [d][h] - m [d][d] (for any pi, physical or not).
  for (int i = 0; i < m.dof(); ++i) {
    SpatialInertia<double>& G = rt.G[static_cast<std::size_t>(i)];
    const Eigen::Vector3d d = model::evaluate_vec3(m.joints[static_cast<std::size_t>(i)].link.com, m.defaults());
    const Eigen::Matrix3d D = skew<double>(d), H = skew<double>(G.h);
    G.I = G.I + H * D + D * H - G.m * D * D;
    G.h = G.h - G.m * d;
  }
  Data<double> data(rt);
  Eigen::VectorXd tau = rnea(rt, data, s.q, s.qd, s.qdd);
  const int ov = m.nv() - m.dof();
  for (int i = 0; i < m.dof(); ++i) {
    const double v = s.qd[ov + i];
    tau[ov + i] += viscous[i] * v + coulomb[i] * (v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0);
  }
  return tau;
}

Eigen::VectorXd description_pi(const symbolic::Regressor& r, const model::Model& m) {
  Eigen::VectorXd pi(static_cast<Eigen::Index>(r.parameters.size()));
  for (std::size_t c = 0; c < r.parameters.size(); ++c) pi[static_cast<Eigen::Index>(c)] = model::evaluate(r.parameters[c].value, m.defaults());
  return pi;
}

void check_regressor(const model::Model& m, int states) {
  const symbolic::Regressor r = symbolic::derive_regressor(m);
  REQUIRE(r.Y.rows() == static_cast<unsigned>(m.nv()));
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd pi0 = description_pi(r, m);
  Eigen::VectorXd pi_random(pi0.size());
  for (Eigen::Index k = 0; k < pi_random.size(); ++k) pi_random[k] = normal(rng);
  const symbolic::BaseParameters base = symbolic::base_parameters(r, m);
  const Eigen::MatrixXd K = symbolic::numeric_K(base, m);
  double worst = 0;
  for (int t = 0; t < states; ++t) {
    const State s = random_state(m, rng);
    const Eigen::MatrixXd Y = evaluate_Y(r, m, s);
    Eigen::MatrixXd Yb(Y.rows(), static_cast<Eigen::Index>(base.independent.size()));
    for (std::size_t k = 0; k < base.independent.size(); ++k) Yb.col(static_cast<Eigen::Index>(k)) = Y.col(base.independent[k]);
    for (const Eigen::VectorXd& pi : {pi0, pi_random}) {
      const Eigen::VectorXd expected = runtime_tau(m, r, pi, s);
      const double scale = 1 + expected.cwiseAbs().maxCoeff();
      worst = std::max(worst, (Y * pi - expected).cwiseAbs().maxCoeff() / scale);
      worst = std::max(worst, (Yb * (K * pi) - expected).cwiseAbs().maxCoeff() / scale);
    }
  }
  MESSAGE(m.name << ": P = " << r.parameters.size() << ", B = " << base.independent.size() << ", worst relative error "
                 << worst << (base.exact ? " (exact grouping)" : " (float grouping)"));
  CHECK(worst < 1e-11);
}

}  // namespace

TEST_CASE("Y pi is the runtime's Newton-Euler torque, and Y_b K pi too, for every robot in robots/") {
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SOURCE_DIR) / "robots")) {
    if (e.path().extension() != ".yaml") continue;
    CAPTURE(e.path().string());
    const model::Model m = description::load(e.path().string());
    check_regressor(m, 20);
  }
}

TEST_CASE("Y pi is the runtime's torque for every shared URDF as a whole tree, and for Solo-12 on its floating base") {
  std::vector<std::pair<std::string, bool>> inputs;
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SHARED_DIR) / "robots" / "urdf"))
    if (e.path().extension() == ".urdf") inputs.emplace_back(e.path().string(), false);
  inputs.emplace_back((fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf" / "solo12.urdf").string(), true);
  inputs.emplace_back((fs::path(EOMGEN_SHARED_DIR) / "robots" / "urdf" / "ur5.urdf").string(), true);
  for (const auto& [path, floating] : inputs) {
    CAPTURE(path);
    description::LoadOptions options;
    options.floating_base = floating;
    const model::Model m = description::load(path, options);
    check_regressor(m, 10);
  }
}

TEST_CASE("the PUMA 560 without friction has the published 36 base parameters of its 60") {
  model::Model m = testing::load_robot("puma560");
  for (model::Joint& j : m.joints) j.armature = j.viscous = j.coulomb = 0;
  const symbolic::Regressor r = symbolic::derive_regressor(m);
  CHECK(r.parameters.size() == 60);
  const symbolic::BaseParameters base = symbolic::base_parameters(r, m);
  CHECK(base.independent.size() == 36);
  CHECK(base.exact);
  // Link 1 turns about the fixed vertical axis: only its inertia about that axis (regrouped with
  // the links beyond) is identifiable; its mass and first moments are not.
  CHECK(base.names.front() == "link1.IyyR");
}

TEST_CASE("eomgen print --base-parameters: the PUMA 560's as printed (a reviewed golden file), and as JSON") {
  const model::Model puma = testing::load_robot("puma560");
  testing::check_data_golden("base_parameters/puma560.txt", emit::print_base_parameters(puma, emit::Format::text));
  testing::check_data_golden("base_parameters/planar_2r.tex", emit::print_base_parameters(testing::load_robot("planar_2r"), emit::Format::latex));
  // The JSON names are the header's base_parameter_names, in order, with an expression each.
  const symbolic::Regressor r = symbolic::derive_regressor(puma);
  const symbolic::BaseParameters base = symbolic::base_parameters(r, puma);
  const std::string json = emit::print_base_parameters(puma, emit::Format::json);
  std::size_t at = 0;
  for (const std::string& name : base.names) {
    at = json.find("{\"name\": \"" + name + "\", \"expression\": \"", at);
    CHECK_MESSAGE(at != std::string::npos, name);
  }
  CHECK(testing::contains(json, "\"count\": 52"));
  // A symbolic description's lengths stay symbols in K (checked at other values of them too).
  const model::Model two_r = testing::load_robot("planar_2r");
  const symbolic::Regressor r2 = symbolic::derive_regressor(two_r);
  const symbolic::BaseParameters b2 = symbolic::base_parameters(r2, two_r);
  CHECK(b2.geometry_symbols);
  CHECK_FALSE(base.geometry_symbols);
}
