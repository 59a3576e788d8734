#include "symbolic/closed_form.hpp"

#include <stdexcept>
#include <string>

#include "error.hpp"
#include "symbolic/newton_euler.hpp"
#include "symbolic/structured.hpp"
#include "symbolic/trig.hpp"

namespace eomgen::symbolic {

using GiNaC::ex;

namespace {

struct Context {
  std::vector<GiNaC::symbol> angles;
  ex normal(const ex& e) const { return drop_float_noise_per_monomial(linearize_trig(e, angles)); }
  GiNaC::matrix normal(const GiNaC::matrix& m) const {
    GiNaC::matrix out(m.rows(), m.cols());
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = normal(m(r, k));
    return out;
  }
};

}  // namespace

using detail::dot;

Equations derive_closed_form(const model::Model& model, bool force, const Progress& progress) {
  const auto stage = [&](const std::string& what, int i, int n) {
    if (progress) progress(what + " " + std::to_string(i + 1) + "/" + std::to_string(n));
  };
  const int n = model.dof();
  if (n > closed_form_max_dof && !force)
    throw ModelError(model.name, "has " + std::to_string(n) + " joints; the closed form is derived for up to " +
                                         std::to_string(closed_form_max_dof) + " joints");
  check_derivable(model);
  if (model.floating_base)
    throw ModelError(model.name, "has a floating base; the closed form is derived for fixed bases (the structured form takes both)");
  if (model.coupled())
    throw ModelError(model.name, "has coupled joints (mimic); the closed form is derived for independent joints (the structured form "
                                 "takes both)");
  Equations eq;
  Context ctx;
  for (const auto& j : model.joints) {
    eq.q.push_back(j.q);
    eq.qd.push_back(j.qd);
    eq.qdd.push_back(j.qdd);
    eq.angles.push_back(j.q);
  }
  // Constant angles (a parameter phi) get a canonical sign too: cos(-phi) is printed cos(phi).
  for (const auto& p : model.parameters) eq.angles.push_back(p.symbol);
  ctx.angles = eq.angles;

  // Kinematics, base to tip: the pose of {j_i} in {0}, the centre of mass p_i in {0}, and the
  // angular velocity omega_i in {j_i}.
  // On a tree each link's pose and angular velocity come from its parent's.
  std::vector<model::Pose> T_0;
  std::vector<GiNaC::matrix> omegas;
  ex K = 0, P = 0;
  for (int i = 0; i < n; ++i) {
    stage("closed form: kinematics and energy of link", i, n);
    const model::Joint& j = model.joints[i];
    const auto up = static_cast<std::size_t>(j.parent);
    const model::Pose T_rel = j.origin * model::screw_motion(j.screw, j.q);
    const model::Pose T_0i_raw = (j.parent >= 0 ? T_0[up] : model::Pose{}) * T_rel;
    const model::Pose& T_0i = T_0.emplace_back(model::Pose{ctx.normal(T_0i_raw.R), ctx.normal(T_0i_raw.p)});
    const GiNaC::matrix w_axis = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    const GiNaC::matrix omega_p = j.parent >= 0 ? omegas[up] : model::vec3(0, 0, 0);
    const GiNaC::matrix& omega = omegas.emplace_back(ctx.normal(T_rel.R.transpose().mul(omega_p).add(w_axis.mul_scalar(j.qd))));
    // The centre of mass of each body of the link (the link's own first), its velocity, and
    // their energies.
    std::vector<GiNaC::matrix> ps, vs;
    ex K_i = j.armature * j.qd * j.qd / 2, P_i = 0;
    for (const model::Body& b : j.bodies()) {
      const GiNaC::matrix& p = ps.emplace_back(ctx.normal(T_0i.R.mul(b.com).add(T_0i.p)));
      GiNaC::matrix& v = vs.emplace_back(3, 1);
      for (unsigned r = 0; r < 3; ++r) {
        ex vr = 0;
        for (int k = 0; k <= i; ++k) vr += p(r, 0).diff(eq.q[k]) * eq.qd[k];
        v(r, 0) = vr;
      }
      K_i += b.mass * dot(v, v) / 2 + dot(omega, b.inertia.mul(omega)) / 2;
      P_i += -b.mass * dot(model.gravity, p);
    }
    K += K_i;
    P += P_i;
    eq.links.push_back({ps.front(), vs.front(), omega, K_i, P_i, T_0i});
  }
  eq.K = ctx.normal(K);
  eq.P = ctx.normal(P);

  eq.M = GiNaC::matrix(n, n);
  eq.g = GiNaC::matrix(n, 1);
  eq.friction = GiNaC::matrix(n, 1);
  for (int r = 0; r < n; ++r) {
    stage("closed form: M and g, row", r, n);
    const ex dK = eq.K.diff(eq.qd[r]);
    for (int k = 0; k < n; ++k) eq.M(r, k) = ctx.normal(dK.diff(eq.qd[k]));
    eq.g(r, 0) = ctx.normal(eq.P.diff(eq.q[r]));
    const auto& j = model.joints[r];
    eq.friction(r, 0) = j.viscous * j.qd + j.coulomb * GiNaC::csgn(j.qd);
  }
  // Christoffel symbols of the first kind: C_rk = sum_l 1/2 (dM_rk/dq_l + dM_rl/dq_k - dM_kl/dq_r) qd_l.
  eq.C = GiNaC::matrix(n, n);
  eq.c = GiNaC::matrix(n, 1);
  for (int r = 0; r < n; ++r) {
    stage("closed form: C and c, row", r, n);
    ex c_r = 0;
    for (int k = 0; k < n; ++k) {
      ex C_rk = 0;
      for (int l = 0; l < n; ++l)
        C_rk += (eq.M(r, k).diff(eq.q[l]) + eq.M(r, l).diff(eq.q[k]) - eq.M(k, l).diff(eq.q[r])) * eq.qd[l] / 2;
      eq.C(r, k) = ctx.normal(C_rk);
      c_r += eq.C(r, k) * eq.qd[k];
    }
    eq.c(r, 0) = ctx.normal(c_r);
  }
  // Lagrange's equations, L = K - P: tau_r = d/dt dL/dqd_r - dL/dq_r, with
  // d/dt = sum_k qd_k d/dq_k + qdd_k d/dqd_k.
  const ex L = eq.K - eq.P;
  eq.L = L;
  eq.tau = GiNaC::matrix(n, 1);
  for (int r = 0; r < n; ++r) {
    stage("closed form: Lagrange's equation", r, n);
    const ex p_r = L.diff(eq.qd[r]);
    ex dt = 0;
    for (int k = 0; k < n; ++k) dt += p_r.diff(eq.q[k]) * eq.qd[k] + p_r.diff(eq.qd[k]) * eq.qdd[k];
    const ex dL_dq = L.diff(eq.q[r]);
    eq.tau(r, 0) = ctx.normal(dt - dL_dq);
    eq.lagrange.push_back({p_r, dt, dL_dq});
  }
  return eq;
}

}  // namespace eomgen::symbolic
