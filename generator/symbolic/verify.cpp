#include "symbolic/verify.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "eomgen/runtime.hpp"
#include "symbolic/closed_form.hpp"

namespace eomgen::symbolic {

bool VerifyResult::passed() const {
  return std::all_of(rows.begin(), rows.end(), [&](const Row& r) { return r.worst <= threshold; });
}

std::string VerifyResult::text(const std::string& robot) const {
  std::string out = fmt::format("{}: the closed form against the runtime (RNEA, CRBA), {} random states\n", robot, samples);
  for (const Row& r : rows) out += fmt::format("  {:<4} worst relative error {:.3g}\n", r.quantity, r.worst);
  out += passed() ? fmt::format("PASS (every error <= {:.0e})\n", threshold)
                  : fmt::format("FAIL (threshold {:.0e})\n", threshold);
  return out;
}

namespace {
/// ||a - b|| / ||b||, with ||b|| floored so that an exact zero compares absolutely.
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-9);
}
}  // namespace

VerifyResult verify(const model::Model& model, int samples, unsigned seed) {
  if (model.dof() > verify_max_dof)
    throw std::invalid_argument(fmt::format(
        "{} has {} joints: verify derives the closed form for up to {}; longer chains need the structured form, "
        "which is not written yet", model.name, model.dof(), verify_max_dof));
  return verify(model, derive_closed_form(model, true), samples, seed);
}

VerifyResult verify(const model::Model& model, const symbolic::Equations& eq, int samples, unsigned seed) {
  const Model<double> rt = model::to_runtime(model);
  Data<double> data(rt);
  const int n = model.dof();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2, 2), accel(-5, 5);
  VerifyResult result;
  result.samples = samples;
  result.rows = {{"M", 0}, {"c", 0}, {"C", 0}, {"g", 0}, {"tau", 0}, {"K", 0}, {"P", 0}};
  const auto worst = [&](std::size_t row, double e) { result.rows[row].worst = std::max(result.rows[row].worst, e); };
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    GiNaC::exmap at = model.defaults();
    for (int k = 0; k < n; ++k) {
      q[k] = angle(rng), qd[k] = rate(rng), qdd[k] = accel(rng);
      at[eq.q[k]] = q[k], at[eq.qd[k]] = qd[k], at[eq.qdd[k]] = qdd[k];
    }
    Eigen::MatrixXd M(n, n), C(n, n);
    Eigen::VectorXd c(n), g(n), tau(n);
    for (int r = 0; r < n; ++r) {
      for (int k = 0; k < n; ++k) {
        M(r, k) = model::evaluate(eq.M(r, k), at);
        C(r, k) = model::evaluate(eq.C(r, k), at);
      }
      c[r] = model::evaluate(eq.c(r, 0), at);
      g[r] = model::evaluate(eq.g(r, 0), at);
      tau[r] = model::evaluate(eq.tau(r, 0), at);
    }
    worst(0, relative(M, crba(rt, data, q)));
    worst(1, relative(c, coriolis_vector(rt, data, q, qd)));
    worst(2, relative(C, coriolis_matrix(rt, data, q, qd)));
    worst(3, relative(g, gravity_vector(rt, data, q)));
    worst(4, relative(tau, rnea(rt, data, q, qd, qdd)));
    const double K = kinetic_energy(rt, data, q, qd), P = potential_energy(rt, data, q);
    worst(5, std::abs(model::evaluate(eq.K, at) - K) / std::max(std::abs(K), 1e-9));
    // P is defined up to a constant; both place the zero at the base origin.
    worst(6, std::abs(model::evaluate(eq.P, at) - P) / std::max(std::abs(P), 1e-9));
  }
  return result;
}

}  // namespace eomgen::symbolic
