#include "description/mjcf_oracle.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "description/mujoco_compile.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"

namespace eomgen::description {

namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// ||a - b|| / max(||b||, scale, 1e-9): relative to MuJoCo's value, or to the size of the terms
/// it sums where it is small beside them (see symbolic/verify.cpp).
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale) {
  return (a - b).norm() / std::max({b.norm(), scale, 1e-9});
}

}  // namespace

std::string MujocoComparison::text() const {
  if (!compared) return "MuJoCo: not compared: " + why_not + "\n";
  std::string out = fmt::format("the runtime against {} (constraints and passive forces off), {} random states\n",
                                mujoco::version(), samples);
  out += fmt::format("  {:<22}  {:.3g}\n", "M (mj_fullM)", M);
  out += fmt::format("  {:<22}  {:.3g}\n", "c + g (qfrc_bias)", bias);
  out += fmt::format("  {:<22}  {:.3g}\n", "tau (mj_inverse)", inverse);
  out += passed() ? fmt::format("PASS (every error <= {:.0e})\n", threshold) : fmt::format("FAIL (threshold {:.0e})\n", threshold);
  return out;
}

MujocoComparison compare_with_mujoco(const model::Model& model, int samples, unsigned seed) {
  const Model<double> rt = model::to_runtime(model, model.defaults());
  auto data = std::make_shared<Data<double>>(rt);
  DynamicsFunctions runtime;
  runtime.mass_matrix = [&rt, data](const Eigen::VectorXd& q) -> Eigen::MatrixXd { return crba(rt, *data, q); };
  runtime.bias = [&rt, data](const Eigen::VectorXd& q, const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return nonlinear_effects(rt, *data, q, v);
  };
  runtime.inverse_dynamics = [&rt, data](const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                         const Eigen::VectorXd& vd) -> Eigen::VectorXd { return rnea(rt, *data, q, v, vd); };
  return compare_with_mujoco(model, runtime, samples, seed);
}

MujocoComparison compare_with_mujoco(const model::Model& model, const DynamicsFunctions& functions, int samples,
                                     unsigned seed) {
  MujocoComparison result;
  if (model.format.rfind("MJCF", 0) != 0) {
    result.why_not = "the model is not read from MJCF";
    return result;
  }
  mujoco::Compiled compiled = mujoco::compile(model.source.raw());
  mjModel* m = compiled.model.get();
  m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_PASSIVE | mjDSBL_ACTUATION;
  const std::vector<std::string> names = mujoco::joint_names(*m);

  // eomgen's joints among MuJoCo's, by name; every moving joint of MuJoCo's among eomgen's.
  std::vector<int> jnt(model.joints.size(), -1);
  int free_joint = -1;
  std::size_t moving = 0;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) free_joint = j;
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    ++moving;
    for (std::size_t i = 0; i < model.joints.size(); ++i)
      if (model.joints[i].name.raw() == names[static_cast<std::size_t>(j)]) jnt[i] = j;
  }
  const bool all = std::find(jnt.begin(), jnt.end(), -1) == jnt.end() && moving == model.joints.size();
  if (!all || m->nv != static_cast<int>(moving) + (model.floating_base ? 6 : 0) || model.floating_base != (free_joint >= 0)) {
    result.why_not = "the model is a part of MuJoCo's (--tip), or has joints MuJoCo's has not";
    return result;
  }
  for (const model::Joint& j : model.joints)
    if (!j.attached.empty()) {
      result.why_not = "the model carries bodies MuJoCo's has not (--param payload)";
      return result;
    }

  const GiNaC::exmap defaults = model.defaults();
  const mujoco::Handlers quiet;  // MuJoCo's warnings (a singular M at some state) kept from stdout
  const std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m));
  const int nq = model.nq(), nv = model.nv(), o_q = model.floating_base ? 7 : 0, o_v = model.floating_base ? 6 : 0;
  std::vector<double> multiplier(model.joints.size()), offset(model.joints.size());
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    multiplier[i] = model::evaluate(model.multiplier(static_cast<int>(i)), defaults);
    offset[i] = model::evaluate(model.offset(static_cast<int>(i)), defaults);
  }

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), unit(-1, 1), rate(-2, 2), accel(-5, 5);
  Eigen::MatrixXd J(m->nv, nv), M_mj(m->nv, m->nv);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor dense(m->nv, m->nv);
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q(nq), v(nv), vd(nv);
    for (int k = 0; k < nq; ++k) q[k] = k < o_q ? unit(rng) : angle(rng);
    if (model.floating_base) q.segment<4>(3).normalize();
    for (int k = 0; k < nv; ++k) v[k] = rate(rng), vd[k] = accel(rng);

    J.setZero();
    Eigen::VectorXd qacc_extra = Eigen::VectorXd::Zero(m->nv);
    if (model.floating_base) {
      const int a = m->jnt_qposadr[free_joint], b = m->jnt_dofadr[free_joint];
      const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
      const Eigen::Matrix3d R = quat.toRotationMatrix();
      for (int k = 0; k < 3; ++k) d->qpos[a + k] = q[k];
      d->qpos[a + 3] = q[6];
      for (int k = 0; k < 3; ++k) d->qpos[a + 4 + k] = q[3 + k];
      J.block(b, 3, 3, 3) = R;
      J.block(b + 3, 0, 3, 3).setIdentity();
      qacc_extra.segment<3>(b) = R * v.head<3>().cross(v.segment<3>(3));
    }
    for (std::size_t i = 0; i < model.joints.size(); ++i) {
      const int j = jnt[i], c = model.coordinate(static_cast<int>(i));
      d->qpos[m->jnt_qposadr[j]] = multiplier[i] * q[o_q + c] + offset[i];
      J(m->jnt_dofadr[j], o_v + c) = multiplier[i];
    }
    const Eigen::VectorXd qvel = J * v, qacc = J * vd + qacc_extra;
    for (int k = 0; k < m->nv; ++k) d->qvel[k] = qvel[k];
    mj_forward(m, d.get());
    mj_fullM(m, dense.data(), d->qM);
    M_mj = dense;
    const Eigen::VectorXd bias_mj = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, m->nv);
    for (int k = 0; k < m->nv; ++k) d->qacc[k] = qacc[k];
    mj_inverse(m, d.get());
    const Eigen::VectorXd tau_mj = Eigen::Map<const Eigen::VectorXd>(d->qfrc_inverse, m->nv);

    const Eigen::MatrixXd M_ref = J.transpose() * M_mj * J;
    // eomgen's c + g is tau at vd = 0, where MuJoCo's qacc is qacc_extra (the base's linear
    // velocity turns with it): qfrc_bias + M qacc_extra.
    const Eigen::VectorXd bias_ref = J.transpose() * (bias_mj + M_mj * qacc_extra), tau_ref = J.transpose() * tau_mj;
    const Eigen::MatrixXd M = functions.mass_matrix(q);
    const Eigen::VectorXd bias = functions.bias(q, v), tau = functions.inverse_dynamics(q, v, vd);
    // The size of the terms the bias sums, gravity foremost: MuJoCo's bias forces.
    const double g_scale = (J.transpose() * bias_mj).norm();
    const double M_scale = M_ref.norm();
    result.M = std::max(result.M, relative(M, M_ref, M_scale));
    result.bias = std::max(result.bias, relative(bias, bias_ref, M_scale * v.squaredNorm() + g_scale));
    result.inverse = std::max(result.inverse, relative(tau, tau_ref, M_scale * (vd.norm() + v.squaredNorm()) + g_scale));
  }
  result.compared = true;
  result.samples = samples;
  return result;
}

}  // namespace eomgen::description
