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
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "support/proof_states.hpp"
#include "support/regressor_check.hpp"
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

/// Y at s, from the DAG's numeric evaluator over all of Y's entries.
Eigen::MatrixXd evaluate_Y(const symbolic::Regressor& r, const symbolic::Dag::Evaluator& evaluator, const model::Model& m,
                           const State& s) {
  const std::vector<double> y = evaluator(values_at(r, m, s));
  Eigen::MatrixXd Y(r.Y.rows(), r.Y.cols());
  for (unsigned i = 0; i < r.Y.rows(); ++i)
    for (unsigned c = 0; c < r.Y.cols(); ++c) Y(i, c) = y[std::size_t{i} * r.Y.cols() + c];
  return Y;
}

std::vector<GiNaC::ex> entries_of(const symbolic::Regressor& r) {
  std::vector<GiNaC::ex> entries;
  for (unsigned i = 0; i < r.Y.rows(); ++i)
    for (unsigned c = 0; c < r.Y.cols(); ++c) entries.push_back(r.Y(i, c));
  return entries;
}

/// The runtime model of m with the standard parameters pi (support/regressor_check.hpp), by name.
testing::RuntimeWithPi runtime_with(const model::Model& m, const symbolic::Regressor& r, const Eigen::VectorXd& pi) {
  std::vector<const char*> names;
  for (const symbolic::StandardParameter& p : r.parameters) names.push_back(p.name.raw().c_str());
  return testing::runtime_with(m, names.data(), static_cast<int>(names.size()), pi);
}

Eigen::VectorXd description_pi(const symbolic::Regressor& r, const model::Model& m) {
  Eigen::VectorXd pi(static_cast<Eigen::Index>(r.parameters.size()));
  for (std::size_t c = 0; c < r.parameters.size(); ++c) pi[static_cast<Eigen::Index>(c)] = model::evaluate(r.parameters[c].value, m.defaults());
  return pi;
}

void check_regressor(const model::Model& m, int states) {
  const symbolic::Regressor r = symbolic::derive_regressor(m);
  REQUIRE(r.Y.rows() == static_cast<unsigned>(m.nv()));
  const symbolic::Dag::Evaluator evaluator(r.dag, entries_of(r));
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd pi0 = description_pi(r, m);
  Eigen::VectorXd pi_random(pi0.size());
  for (Eigen::Index k = 0; k < pi_random.size(); ++k) pi_random[k] = normal(rng);
  const symbolic::BaseParameters base = symbolic::base_parameters(r, m);
  const Eigen::MatrixXd K = symbolic::numeric_K(base, m);
  testing::RuntimeWithPi with_pi0 = runtime_with(m, r, pi0), with_random = runtime_with(m, r, pi_random);
  Data<double> data0(with_pi0.rt), data_random(with_random.rt);
  const auto runtime_tau = [](testing::RuntimeWithPi& w, Data<double>& data, const State& s) {
    return testing::runtime_torque(w, data, s.q, s.qd, s.qdd);
  };
  double worst = 0;
  for (int t = 0; t < states; ++t) {
    const State s = random_state(m, rng);
    const Eigen::MatrixXd Y = evaluate_Y(r, evaluator, m, s);
    Eigen::MatrixXd Yb(Y.rows(), static_cast<Eigen::Index>(base.independent.size()));
    for (std::size_t k = 0; k < base.independent.size(); ++k) Yb.col(static_cast<Eigen::Index>(k)) = Y.col(base.independent[k]);
    for (const auto& [pi, expected] : {std::pair{pi0, runtime_tau(with_pi0, data0, s)}, std::pair{pi_random, runtime_tau(with_random, data_random, s)}}) {
      const double scale = 1 + expected.cwiseAbs().maxCoeff();
      worst = std::max(worst, (Y * pi - expected).cwiseAbs().maxCoeff() / scale);
      worst = std::max(worst, (Yb * (K * pi) - expected).cwiseAbs().maxCoeff() / scale);
    }
  }
  MESSAGE(m.name << ": P = " << r.parameters.size() << ", B = " << base.independent.size() << ", worst relative error "
                 << worst << " over " << states << " states" << (base.exact ? " (exact grouping)" : " (float grouping)"));
  CHECK(worst < 1e-11);
}

}  // namespace

TEST_CASE("Y pi is the runtime's Newton-Euler torque, and Y_b K pi too, at 1,000 states for every robot in robots/ (under the sanitizers, 100 for one of each kind)" * doctest::test_suite("regressor")) {
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SOURCE_DIR) / "robots")) {
    if (e.path().extension() != ".yaml" || !testing::in_every_robot_loop(e.path().stem().string())) continue;
    CAPTURE(e.path().string());
    const model::Model m = description::load(e.path().string());
    check_regressor(m, testing::proof_states);
  }
}

TEST_CASE("Y pi is the runtime's torque at 1,000 states (100 under the sanitizers) for every vendor arm's URDF as a whole tree, and for Solo-12 and the UR5 on floating bases" * doctest::test_suite("regressor")) {
  std::vector<std::pair<std::string, bool>> inputs;
  for (const std::string& path : eomgen::testing::vendor_arm_urdfs()) inputs.emplace_back(path, false);
  inputs.emplace_back(eomgen::testing::urdf_path("solo12"), true);
  inputs.emplace_back(eomgen::testing::urdf_path("ur5"), true);
  // Not a structured binding: clang 14 cannot capture one (CAPTURE).
  for (const auto& input : inputs) {
    const std::string& path = input.first;
    CAPTURE(path);
    description::LoadOptions options;
    options.floating_base = input.second;
    const model::Model m = description::load(path, options);
    check_regressor(m, testing::proof_states);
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
  for (const eomgen::model::Text& name : base.names) {
    at = json.find("{\"name\": \"" + name.raw() + "\", \"expression\": \"", at);
    CHECK_MESSAGE(at != std::string::npos, name.raw());
  }
  CHECK(testing::contains(json, "\"count\": 52"));
  // A symbolic description's lengths stay symbols in K (checked at other values of them too).
  const model::Model two_r = testing::load_robot("planar_2r");
  const symbolic::Regressor r2 = symbolic::derive_regressor(two_r);
  const symbolic::BaseParameters b2 = symbolic::base_parameters(r2, two_r);
  CHECK(b2.geometry_symbols);
  CHECK_FALSE(base.geometry_symbols);
}

TEST_CASE("the base parameters against an independent computation: the runtime's numeric regressor, stacked, by SVD" * doctest::test_suite("long")) {
  // The runtime's Y (in its link frames, mapped to the description's column by column, friction
  // columns added) over 60 random states: its numeric rank is the count of base parameters, and
  // its columns are the kept ones times K, so Y_b spans Y's column space.
  std::vector<model::Model> models{testing::load_robot("puma560"), testing::load_robot("ur5"), testing::load_robot("torso_two_arms"),
                                   testing::load_robot("scara")};
  description::LoadOptions floating;
  floating.floating_base = true;
  models.push_back(description::load((fs::path(EOMGEN_SOURCE_DIR) / "robots" / "urdf" / "solo12.urdf").string(), floating));
  for (const model::Model& m : models) {
    CAPTURE(m.name);
    const symbolic::Regressor r = symbolic::derive_regressor(m);
    const symbolic::BaseParameters base = symbolic::base_parameters(r, m);
    const Eigen::MatrixXd K = symbolic::numeric_K(base, m);
    const Model<double> rt = model::to_runtime(m);
    Data<double> data(rt);
    const int first_link = m.floating_base ? 1 : 0, bodies = m.dof() + first_link, ov = m.nv() - m.dof();
    const auto P = static_cast<Eigen::Index>(r.parameters.size());
    std::vector<Eigen::Matrix<double, 10, 10>> T;  // description-frame pi -> runtime-frame pi
    for (int b = 0; b < bodies; ++b) {
      const Eigen::Vector3d d = b < first_link ? Eigen::Vector3d::Zero()
                                               : model::evaluate_vec3(m.joints[static_cast<std::size_t>(b - first_link)].link.com, m.defaults());
      Eigen::Matrix<double, 10, 10> Tb;
      for (int k = 0; k < 10; ++k)
        Tb.col(k) = inertial_parameters<double>(
            spatial_inertia_from_parameters<double>(Vec10<double>::Unit(k)).transformed_by({Eigen::Matrix3d::Identity(), d}));
      T.push_back(Tb);
    }
    std::mt19937 rng(31);
    const int states = 60;
    Eigen::MatrixXd W(states * m.nv(), P);
    for (int t = 0; t < states; ++t) {
      const State s = random_state(m, rng);
      const MatrixX<double>& Y_rt = regressor(rt, data, s.q, s.qd, s.qdd);
      Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(m.nv(), P);
      for (int b = 0; b < bodies; ++b) Y.middleCols<10>(10 * b) = Y_rt.middleCols<10>(10 * b) * T[static_cast<std::size_t>(b)];
      for (Eigen::Index c = 10 * bodies; c < P; ++c) {
        const symbolic::StandardParameter& p = r.parameters[static_cast<std::size_t>(c)];
        const double v = s.qd[ov + p.body];
        using Kind = symbolic::StandardParameter::Kind;
        Y(ov + p.body, c) = p.kind == Kind::armature ? s.qdd[ov + p.body] : p.kind == Kind::viscous ? v : (v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0);
      }
      W.middleRows(t * m.nv(), m.nv()) = Y;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(W);
    const Eigen::VectorXd sigma = svd.singularValues();
    const auto rank = (sigma.array() > 1e-9 * sigma[0]).count();
    CHECK(rank == static_cast<Eigen::Index>(base.independent.size()));
    Eigen::MatrixXd W_b(W.rows(), static_cast<Eigen::Index>(base.independent.size()));
    for (std::size_t k = 0; k < base.independent.size(); ++k) W_b.col(static_cast<Eigen::Index>(k)) = W.col(base.independent[k]);
    CHECK((W - W_b * K).cwiseAbs().maxCoeff() <= 1e-9 * W.cwiseAbs().maxCoeff());
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd_b(W_b);
    CHECK(svd_b.singularValues().tail<1>()[0] > 1e-9 * svd_b.singularValues()[0]);  // the kept columns are independent
  }
}
