#include "symbolic/verify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <random>

#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"

namespace eomgen::symbolic {

bool VerifyResult::passed() const {
  return std::all_of(rows.begin(), rows.end(), [&](const Row& r) { return r.worst <= threshold; });
}

const VerifyResult::Row* VerifyResult::find(const std::string& form, const std::string& quantity) const {
  for (const Row& r : rows)
    if (r.form == form && r.quantity == quantity) return &r;
  return nullptr;
}

std::string VerifyResult::text(const std::string& robot) const {
  std::vector<std::string> forms, quantities;
  for (const Row& r : rows) {
    if (std::find(forms.begin(), forms.end(), r.form) == forms.end()) forms.push_back(r.form);
    if (std::find(quantities.begin(), quantities.end(), r.quantity) == quantities.end()) quantities.push_back(r.quantity);
  }
  std::string out = fmt::format("{}: the symbolic equations against the runtime (RNEA, CRBA), {} random states\n", robot, samples);
  out += fmt::format("  {:<22}", "worst relative error");
  for (const auto& f : forms) out += fmt::format("  {:<11}", f);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  out += "\n";
  for (const auto& q : quantities) {
    out += fmt::format("  {:<22}", q);
    for (const auto& f : forms) {
      const Row* r = find(f, q);
      out += r ? fmt::format("  {:<11.3g}", r->worst) : fmt::format("  {:<11}", "-");
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += "\n";
  }
  out += passed() ? fmt::format("PASS (every error <= {:.0e})\n", threshold)
                  : fmt::format("FAIL (threshold {:.0e})\n", threshold);
  return out;
}

namespace {

/// ||a - b|| / max(||b||, scale): relative to the reference, or to `scale` where the reference is
/// small beside the terms it is the sum of. c vanishes for a link turning about a vertical axis
/// through its own symmetry, and its computed value is then rounding noise of the size of
/// eps ||M|| ||qd||^2, which no relative test can pass; measured against that scale, an error in
/// c is still caught as soon as it matters. So for every quantity where the description's numbers
/// span many orders of magnitude (model::dynamics_scale): a joint 1e6 m up the axis of the one
/// before makes M_11 a sum of terms of 1e12 that cancel to 0.1, which double precision (the
/// runtime's as much as the equations') holds to 1e-4 only. For a robot of ordinary proportions
/// the scales are those of the results. The floor 1e-9 compares an exact zero absolutely.
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale = 0) {
  return (a - b).norm() / std::max({b.norm(), scale, 1e-9});
}

/// One random state: the joint values, a tip wrench, and the symbol values for GiNaC.
struct State {
  Eigen::VectorXd q, qd, qdd;
  Vec6<double> F_tip;
};

/// What a symbolic form gives at one state.
struct Quantities {
  Eigen::MatrixXd M, C;
  Eigen::VectorXd c, g, tau;
  std::vector<Eigen::VectorXd> tip;    // J_b^T F_tip per tip frame, where the form has it
  double K = 0, P = 0;
};

void compare(const model::Model& model, const std::string& form, int samples, unsigned seed,
             const std::function<Quantities(const State&)>& evaluate, VerifyResult& result) {
  const Model<double> rt = model::to_runtime(model);
  Data<double> data(rt);
  const int nq = model.nq(), nv = model.nv();
  const double range = 3.14159;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-range, range), rate(-2, 2), accel(-5, 5), wrench(-10, 10);
  // The sizes of the terms each quantity sums (a floating base's position is within `range` too).
  const GiNaC::exmap defaults = model.defaults();
  const model::DynamicsScale sizes = model::dynamics_scale(model, defaults, range);
  const double base_reach = model.floating_base ? range * std::sqrt(3.0) : 0.0;
  const double g_scale = model::evaluate_vec3(model.gravity, defaults).norm() * (sizes.mass_reach + sizes.mass * base_reach);
  const std::size_t first = result.rows.size();
  for (const char* q : {"M", "c", "C", "g", "tau", "J^T F_tip", "K", "P"}) result.rows.push_back({form, q, 0});
  bool has_tip = false;
  const auto worst = [&](std::size_t row, double e) {
    result.rows[first + row].worst = std::max(result.rows[first + row].worst, e);
  };
  for (int s = 0; s < samples; ++s) {
    State x{Eigen::VectorXd(nq), Eigen::VectorXd(nv), Eigen::VectorXd(nv), Vec6<double>()};
    for (int k = 0; k < nq; ++k) x.q[k] = angle(rng);
    if (model.floating_base) x.q.segment<4>(3).normalize();  // the base's unit quaternion
    for (int k = 0; k < nv; ++k) x.qd[k] = rate(rng), x.qdd[k] = accel(rng);
    for (int k = 0; k < 6; ++k) x.F_tip[k] = wrench(rng);
    const Quantities v = evaluate(x);
    const Eigen::MatrixXd M = crba(rt, data, x.q);
    // The size of the terms that M sums, and c (= C qd): the kinetic energy's scale over the rates.
    const double M_scale = std::max(M.norm(), sizes.inertia_from_base), M_qd = M_scale * x.qd.norm();
    worst(0, relative(v.M, M, sizes.inertia_from_base));
    worst(1, relative(v.c, coriolis_vector(rt, data, x.q, x.qd), M_qd * x.qd.norm()));
    if (!model.floating_base) worst(2, relative(v.C, coriolis_matrix(rt, data, x.q, x.qd), M_qd));
    worst(3, relative(v.g, gravity_vector(rt, data, x.q), g_scale));
    worst(4, relative(v.tau, rnea(rt, data, x.q, x.qd, x.qdd), M_scale * (x.qdd.norm() + x.qd.squaredNorm()) + g_scale));
    for (std::size_t t = 0; t < v.tip.size(); ++t) {
      has_tip = true;
      worst(5, relative(v.tip[t], tip_wrench_torque(rt, data, x.q, x.F_tip, static_cast<int>(t)),
                        x.F_tip.norm() * (1 + sizes.tip_reach[t] + base_reach)));
    }
    const double K = kinetic_energy(rt, data, x.q, x.qd), P = potential_energy(rt, data, x.q);
    worst(6, std::abs(v.K - K) / std::max({std::abs(K), M_scale * x.qd.squaredNorm(), 1e-9}));
    // P is defined up to a constant; both place the zero at the base origin.
    worst(7, std::abs(v.P - P) / std::max({std::abs(P), g_scale, 1e-9}));
  }
  if (!has_tip) result.rows.erase(result.rows.begin() + static_cast<std::ptrdiff_t>(first + 5));
  if (!model.floating_base) return;
  // No Coriolis matrix where the base's velocities are quasi-velocities (see StructuredEquations).
  result.rows.erase(result.rows.begin() + static_cast<std::ptrdiff_t>(first + 2));
}

GiNaC::exmap symbol_values(const model::Model& model, const std::vector<GiNaC::symbol>& q,
                           const std::vector<GiNaC::symbol>& qd, const std::vector<GiNaC::symbol>& qdd, const State& x) {
  GiNaC::exmap at = model.defaults();
  for (std::size_t k = 0; k < q.size(); ++k) at[q[k]] = x.q[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < qd.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    at[qd[k]] = x.qd[i], at[qdd[k]] = x.qdd[i];
  }
  return at;
}

}  // namespace

VerifyResult verify(const model::Model& model, int samples, const VerifyOptions& options, unsigned seed) {
  const auto stage = [&](const std::string& what) {
    if (options.progress) options.progress(what);
  };
  stage("deriving the structured form (" + std::to_string(model.dof()) + " joints)");
  const StructuredEquations structured = derive_structured(model);
  stage("comparing the structured form at " + std::to_string(samples) + " states");
  VerifyResult result = verify(model, structured, samples, seed);
  using ClosedForm = VerifyOptions::ClosedForm;
  if (options.closed_form == ClosedForm::always ||
      (options.closed_form == ClosedForm::up_to_max_dof && model.dof() <= verify_closed_form_max_dof && !model.floating_base &&
       !model.coupled())) {
    const Equations eq = derive_closed_form(model, true, options.progress);
    stage("comparing the closed form at " + std::to_string(samples) + " states");
    VerifyResult closed = verify(model, eq, samples, seed);
    closed.rows.insert(closed.rows.end(), result.rows.begin(), result.rows.end());
    return closed;
  }
  return result;
}

VerifyResult verify(const model::Model& model, const Equations& eq, int samples, unsigned seed) {
  const auto n = static_cast<unsigned>(model.dof());
  VerifyResult result;
  result.samples = samples;
  compare(model, "closed form", samples, seed, [&](const State& x) {
    const GiNaC::exmap at = symbol_values(model, eq.q, eq.qd, eq.qdd, x);
    Quantities v{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n),
                 {}, model::evaluate(eq.K, at), model::evaluate(eq.P, at)};
    for (unsigned r = 0; r < n; ++r) {
      for (unsigned k = 0; k < n; ++k) {
        v.M(r, k) = model::evaluate(eq.M(r, k), at);
        v.C(r, k) = model::evaluate(eq.C(r, k), at);
      }
      v.c[r] = model::evaluate(eq.c(r, 0), at);
      v.g[r] = model::evaluate(eq.g(r, 0), at);
      v.tau[r] = model::evaluate(eq.tau(r, 0), at);
    }
    return v;
  }, result);
  return result;
}

VerifyResult verify(const model::Model& model, const StructuredEquations& eq, int samples, unsigned seed) {
  const auto n = static_cast<unsigned>(model.nv());
  // Every output in one evaluator, so the shared nodes are computed once per state.
  std::vector<GiNaC::ex> outputs{eq.K, eq.P};
  for (unsigned r = 0; r < n; ++r) {
    for (unsigned k = 0; k < n; ++k) outputs.push_back(eq.M(r, k)), outputs.push_back(eq.C(r, k));
    for (const GiNaC::matrix* m : {&eq.c, &eq.g, &eq.tau}) outputs.push_back((*m)(r, 0));
  }
  for (const GiNaC::matrix& tip : eq.tip)
    for (unsigned r = 0; r < n; ++r) outputs.push_back(tip(r, 0));
  const Dag::Evaluator evaluate(eq.dag, outputs);
  VerifyResult result;
  result.samples = samples;
  compare(model, "structured", samples, seed, [&](const State& x) {
    GiNaC::exmap at = symbol_values(model, eq.q, eq.qd, eq.qdd, x);
    for (int k = 0; k < 6; ++k) at[eq.F_tip[static_cast<std::size_t>(k)]] = x.F_tip[k];
    const std::vector<double> values = evaluate(at);
    Quantities v{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n),
                 std::vector<Eigen::VectorXd>(eq.tip.size(), Eigen::VectorXd(n)), values[0], values[1]};
    std::size_t o = 2;
    for (unsigned r = 0; r < n; ++r) {
      for (unsigned k = 0; k < n; ++k) v.M(r, k) = values[o++], v.C(r, k) = values[o++];
      v.c[r] = values[o++], v.g[r] = values[o++], v.tau[r] = values[o++];
    }
    for (Eigen::VectorXd& tip : v.tip)
      for (unsigned r = 0; r < n; ++r) tip[r] = values[o++];
    return v;
  }, result);
  return result;
}

}  // namespace eomgen::symbolic
