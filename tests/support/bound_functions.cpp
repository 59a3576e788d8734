#include "support/bound_functions.hpp"

#include <random>
#include <stdexcept>
#include <tuple>

namespace eomgen::testing {

namespace {

template <class R>
R result(const Mat& m);
template <>
Mat result<Mat>(const Mat& m) {
  return m;
}
template <>
Vec result<Vec>(const Mat& m) {
  if (m.cols() != 1) throw std::logic_error("bound function: a vector result has " + std::to_string(m.cols()) + " columns");
  return m.col(0);
}
template <>
double result<double>(const Mat& m) {
  if (m.size() != 1) throw std::logic_error("bound function: a scalar result has " + std::to_string(m.size()) + " entries");
  return m(0, 0);
}

/// A function of one result as the checks' callback; empty where the header does not define it.
template <class R, class... A>
std::function<R(const A&...)> single(const BoundFunction* f, int frame = 0) {
  if (f == nullptr) return {};
  return [call = f->call, frame](const A&... a) -> R { return result<R>(call(frame, {a...}).at(0)); };
}

/// `name`, which must return `results` in that order: the checks' callbacks assume it.
const BoundFunction* take(BoundFunctions& bound, const std::string& name, const std::vector<std::string>& results) {
  const BoundFunction* f = bound.take(name);
  if (f != nullptr && f->results != results)
    throw std::logic_error("bound function " + name + ": its results are not the ones the checks take");
  return f;
}

}  // namespace

std::vector<std::pair<std::string, double>> differences(const std::vector<BoundFunction>& a, const std::vector<BoundFunction>& b,
                                                        int num_frames, bool floating_base, int states) {
  if (a.size() != b.size()) throw std::logic_error("differences: the two bindings differ in their functions");
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t f = 0; f < a.size(); ++f) {
    if (a[f].name != b[f].name) throw std::logic_error("differences: " + a[f].name + " against " + b[f].name);
    double worst = 0;
    for (int frame = 0; frame < (a[f].per_frame ? num_frames : 1); ++frame)
      for (int k = 0; k < states; ++k) {
        std::vector<Vec> x;
        for (const int n : a[f].input_sizes) x.push_back(Vec::NullaryExpr(n, [&] { return u(rng); }));
        // q: the first input of nq entries, where a floating base's quaternion is q[3..6].
        if (floating_base && !x.empty() && x[0].size() >= 7) x[0].segment<4>(3).normalize();
        const std::vector<Mat> ra = a[f].call(frame, x), rb = b[f].call(frame, x);
        for (std::size_t r = 0; r < ra.size(); ++r) {
          const double e = (ra[r] - rb[r]).norm() / std::max(1.0, ra[r].norm());
          worst = std::isnan(e) ? e : std::max(worst, e);
        }
      }
    out.emplace_back(a[f].name, worst);
  }
  return out;
}

BoundFunctions::BoundFunctions(std::vector<BoundFunction> functions, int num_frames)
    : functions_(std::move(functions)), taken_(functions_.size(), false), num_frames_(num_frames) {}

const BoundFunction* BoundFunctions::take(const std::string& name) {
  for (std::size_t k = 0; k < functions_.size(); ++k)
    if (functions_[k].name == name) {
      taken_[k] = true;
      return &functions_[k];
    }
  return nullptr;
}

std::vector<std::string> BoundFunctions::untaken() const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < functions_.size(); ++k)
    if (!taken_[k]) out.push_back(functions_[k].name);
  return out;
}

HeaderFunctions header_functions(BoundFunctions& bound) {
  HeaderFunctions h;
  h.mass_matrix = single<Mat, Vec>(take(bound, "mass_matrix", {"M"}));
  h.coriolis_vector = single<Vec, Vec, Vec>(take(bound, "coriolis_vector", {"c"}));
  h.coriolis_matrix = single<Mat, Vec, Vec>(take(bound, "coriolis_matrix", {"C"}));
  h.gravity_vector = single<Vec, Vec>(take(bound, "gravity_vector", {"g"}));
  h.inverse_dynamics = single<Vec, Vec, Vec, Vec>(take(bound, "inverse_dynamics", {"tau"}));
  h.forward_dynamics = single<Vec, Vec, Vec, Vec>(take(bound, "forward_dynamics", {"qdd"}));
  h.kinetic_energy = single<double, Vec, Vec>(take(bound, "kinetic_energy", {"K"}));
  h.potential_energy = single<double, Vec>(take(bound, "potential_energy", {"P"}));
  h.friction_torque = single<Vec, Vec>(take(bound, "friction_torque", {"tau_f"}));
  h.center_of_mass = single<Vec, Vec>(take(bound, "center_of_mass", {"com"}));
  const BoundFunction* tip_wrench_torque = take(bound, "tip_wrench_torque", {"tau_tip"});
  for (int k = 0; k < bound.num_frames(); ++k) h.tip_wrench_torque.push_back(single<Vec, Vec, Vec>(tip_wrench_torque, k));
  return h;
}

ControllerFunctions controller_functions(BoundFunctions& bound) {
  ControllerFunctions c;
  c.nonlinear_effects = single<Vec, Vec, Vec>(take(bound, "nonlinear_effects", {"h"}));
  if (const BoundFunction* f = take(bound, "dynamics_terms", {"M", "h"}))
    c.dynamics_terms = [call = f->call](const Vec& q, const Vec& qd) {
      const std::vector<Mat> r = call(0, {q, qd});
      return std::pair<Mat, Vec>{r.at(0), result<Vec>(r.at(1))};
    };
  if (const BoundFunction* f = take(bound, "inverse_dynamics_derivatives", {"dtau_dq", "dtau_dqd"}))
    c.inverse_dynamics_derivatives = [call = f->call](const Vec& q, const Vec& qd, const Vec& qdd) {
      const std::vector<Mat> r = call(0, {q, qd, qdd});
      return std::pair<Mat, Mat>{r.at(0), r.at(1)};
    };
  if (const BoundFunction* f = take(bound, "forward_dynamics_derivatives", {"dqdd_dq", "dqdd_dqd", "dqdd_dtau"}))
    c.forward_dynamics_derivatives = [call = f->call](const Vec& q, const Vec& qd, const Vec& tau) {
      const std::vector<Mat> r = call(0, {q, qd, tau});
      return std::tuple<Mat, Mat, Mat>{r.at(0), r.at(1), r.at(2)};
    };
  const BoundFunction* pose = take(bound, "tip_pose", {"T"});
  const BoundFunction* body_jacobian = take(bound, "body_jacobian", {"J_b"});
  const BoundFunction* space_jacobian = take(bound, "space_jacobian", {"J_s"});
  const BoundFunction* bias = take(bound, "body_jacobian_dot_times_qd", {"Jdot_qd"});
  const BoundFunction* wrench_torque = take(bound, "tip_wrench_torque", {"tau_tip"});
  for (int k = 0; k < bound.num_frames(); ++k) {
    ControllerFunctions::Tip t;
    t.pose = single<Mat, Vec>(pose, k);
    t.body_jacobian = single<Mat, Vec>(body_jacobian, k);
    t.space_jacobian = single<Mat, Vec>(space_jacobian, k);
    t.body_jacobian_dot_times_qd = single<Vec, Vec, Vec>(bias, k);
    t.wrench_torque = single<Vec, Vec, Vec>(wrench_torque, k);
    c.tips.push_back(t);
  }
  return c;
}

MomentumFunctions momentum_functions(BoundFunctions& bound) {
  MomentumFunctions m;
  m.center_of_mass_jacobian = single<Mat, Vec>(take(bound, "center_of_mass_jacobian", {"J_com"}));
  m.centroidal_momentum_matrix = single<Mat, Vec>(take(bound, "centroidal_momentum_matrix", {"A_G"}));
  m.centroidal_momentum_bias = single<Vec, Vec, Vec>(take(bound, "centroidal_momentum_bias", {"Adot_qd"}));
  const BoundFunction* jacobian = take(bound, "contact_jacobian", {"J_c"});
  const BoundFunction* bias = take(bound, "contact_jacobian_dot_times_qd", {"Jdot_qd"});
  for (int k = 0; k < bound.num_frames(); ++k)
    m.contacts.push_back({single<Mat, Vec>(jacobian, k), single<Vec, Vec, Vec>(bias, k)});
  return m;
}

void take_regressor_functions(BoundFunctions& bound, RegressorFunctions& r) {
  r.regressor = single<Mat, Vec, Vec, Vec>(take(bound, "regressor", {"Y"}));
  r.base_regressor = single<Mat, Vec, Vec, Vec>(take(bound, "base_regressor", {"Y"}));
}

}  // namespace eomgen::testing
