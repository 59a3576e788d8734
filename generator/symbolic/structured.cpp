#include "symbolic/structured.hpp"

#include <string>

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

ex dot(const matrix& a, const matrix& b) {
  ex s = 0;
  for (unsigned k = 0; k < 3; ++k) s += a(k, 0) * b(k, 0);
  return s;
}

matrix cross(const matrix& a, const matrix& b) {
  return model::vec3(a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0), a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0),
                     a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0));
}

/// A joint frame {j_i} in {j_{i-1}} on the DAG.
struct Frame {
  matrix R, p;
};

/// The notes' recursive Newton-Euler on the DAG, in the joint frames {j_i} (twists V = (omega, v)
/// of the frame origin, spatial inertias about it):
///   V_i = Ad_{T_{i,i-1}} V_{i-1} + S_i qd_i,  Vd_i = Ad_{T_{i,i-1}} Vd_{i-1} + ad_{V_i} S_i qd_i + S_i qdd_i,
///   Vd_0 = (0, -gravity);  F_i = Ad_{T_{i+1,i}}^T F_{i+1} + G_i Vd_i - ad_{V_i}^T G_i V_i;
///   tau_i = S_i^T F_i + armature_i qdd_i.
matrix newton_euler(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, const matrix& gravity) {
  const auto n = static_cast<unsigned>(model.dof());
  const matrix zero = model::vec3(0, 0, 0);
  matrix w = zero, v = zero, wd = zero, vd = dag.node(gravity.mul_scalar(-1));
  std::vector<matrix> f(n), m(n);
  for (unsigned i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[i];
    const matrix Rt = frames[i].R.transpose();
    const matrix& p = frames[i].p;
    const matrix sw = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    const matrix sv = model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0));
    // Ad_{T_{i,i-1}} (w, v) = (R^T w, R^T (v + w x p)).
    const matrix w_in = dag.node(Rt.mul(w));
    const matrix v_in = dag.node(Rt.mul(v.add(cross(w, p))));
    const matrix wd_in = dag.node(Rt.mul(wd));
    const matrix vd_in = dag.node(Rt.mul(vd.add(cross(wd, p))));
    w = dag.node(w_in.add(sw.mul_scalar(j.qd)));
    v = dag.node(v_in.add(sv.mul_scalar(j.qd)));
    // ad_{V_i} S qd = (w x sw, w x sv + v x sw) qd.
    wd = dag.node(wd_in.add(cross(w, sw).mul_scalar(j.qd)).add(sw.mul_scalar(j.qdd)));
    vd = dag.node(vd_in.add(cross(w, sv).add(cross(v, sw)).mul_scalar(j.qd)).add(sv.mul_scalar(j.qdd)));
    // G about the frame origin: I_o = I_c + m (|c|^2 1 - c c^T), h = m c; G V = (I_o w + h x v, m v - h x w).
    const matrix& c = j.link.com;
    const ex mass = j.link.mass;
    matrix I_o(3, 3);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k)
        I_o(r, k) = dag.node(j.link.inertia(r, k) + mass * ((r == k ? dot(c, c) : ex(0)) - c(r, 0) * c(k, 0)));
    const matrix h = dag.node(c.mul_scalar(mass));
    const matrix P_w = dag.node(I_o.mul(w).add(cross(h, v)));
    const matrix P_v = dag.node(v.mul_scalar(mass).sub(cross(h, w)));
    // G Vd - ad_V^T G V = (I_o wd + h x vd + w x P_w + v x P_v, m vd - h x wd + w x P_v).
    m[i] = dag.node(I_o.mul(wd).add(cross(h, vd)).add(cross(w, P_w)).add(cross(v, P_v)));
    f[i] = dag.node(vd.mul_scalar(mass).sub(cross(h, wd)).add(cross(w, P_v)));
  }
  matrix tau(n, 1);
  matrix f_next = zero, m_next = zero;
  for (unsigned ii = n; ii-- > 0;) {
    const model::Joint& j = model.joints[ii];
    // The wrench of link i+1 in {j_i}: f = R f', m = R m' + p x (R f').
    matrix f_i = f[ii], m_i = m[ii];
    if (ii + 1 < n) {
      const matrix Rf = dag.node(frames[ii + 1].R.mul(f_next));
      f_i = dag.node(f_i.add(Rf));
      m_i = dag.node(m_i.add(frames[ii + 1].R.mul(m_next)).add(cross(frames[ii + 1].p, Rf)));
    }
    tau(ii, 0) = dag.node(j.screw(0, 0) * m_i(0, 0) + j.screw(1, 0) * m_i(1, 0) + j.screw(2, 0) * m_i(2, 0) +
                          j.screw(3, 0) * f_i(0, 0) + j.screw(4, 0) * f_i(1, 0) + j.screw(5, 0) * f_i(2, 0) +
                          j.armature * j.qdd);
    f_next = f_i, m_next = m_i;
  }
  return tau;
}

}  // namespace

StructuredEquations derive_structured(const model::Model& model) {
  const int n = model.dof();
  StructuredEquations eq;
  Dag& dag = eq.dag;
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    eq.q.push_back(j.q);
    eq.qd.push_back(j.qd);
    eq.qdd.push_back(j.qdd);
    dag.add_joint(j.q, j.qd, j.qdd, j.type == model::JointType::revolute, std::to_string(i + 1));
  }
  const char* wrench_names[] = {"F_tip_mx", "F_tip_my", "F_tip_mz", "F_tip_fx", "F_tip_fy", "F_tip_fz"};
  const char* wrench_latex[] = {"m_{x}", "m_{y}", "m_{z}", "f_{x}", "f_{y}", "f_{z}"};
  for (int k = 0; k < 6; ++k)
    eq.F_tip.emplace_back(wrench_names[k], std::string("F^{\\mathrm{tip}}_{") + wrench_latex[k] + "}");

  // Kinematics, base to tip, in each joint frame {j_i}; the base is at rest.
  matrix omega = model::vec3(0, 0, 0), v = model::vec3(0, 0, 0);
  matrix gravity = dag.node(model.gravity);  // the gravity vector in {j_i}
  ex height = 0;                             // g . p_{0,i}: the origin of {j_i} against gravity
  ex K = 0, P = 0;
  std::vector<Frame> frames;
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const model::Pose T = j.origin * model::screw_motion(j.screw, j.q);  // {j_i} in {j_{i-1}}
    matrix R_leaves(3, 3), p(3, 1);
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned k = 0; k < 3; ++k) R_leaves(r, k) = dag.node(dag.to_leaves(T.R(r, k).expand()));
      p(r, 0) = dag.node(dag.to_leaves(T.p(r, 0).expand()));
    }
    frames.push_back({R_leaves, p});
    const matrix Rt = R_leaves.transpose();
    height = dag.node(height + dot(gravity, p));
    gravity = dag.node(Rt.mul(gravity));
    const matrix w_axis = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    const matrix v_axis = model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0));
    v = dag.node(Rt.mul(v.add(cross(omega, p))).add(v_axis.mul_scalar(j.qd)));
    omega = dag.node(Rt.mul(omega).add(w_axis.mul_scalar(j.qd)));
    const matrix v_com = dag.node(v.add(cross(omega, j.link.com)));
    const ex K_i = dag.node(j.link.mass * dot(v_com, v_com) / 2 + dot(omega, j.link.inertia.mul(omega)) / 2 +
                            j.armature * j.qd * j.qd / 2);
    const ex P_i = dag.node(-j.link.mass * (height + dot(gravity, j.link.com)));
    K += K_i;
    P += P_i;
  }
  eq.K = dag.node(K);
  eq.P = dag.node(P);

  // The tip twist in {n+1} and the virtual power of the tip wrench.
  const matrix Rt_tip = model.tip().pose.R.transpose();
  const matrix omega_tip = dag.node(Rt_tip.mul(omega));
  const matrix v_tip = dag.node(Rt_tip.mul(v.add(cross(omega, model.tip().pose.p))));
  ex power = 0;
  for (unsigned k = 0; k < 3; ++k) power += eq.F_tip[k] * omega_tip(k, 0) + eq.F_tip[k + 3] * v_tip(k, 0);
  power = dag.node(power);

  // Lagrange's equations by one reverse sweep of K and one forward time derivative.
  std::vector<GiNaC::symbol> q_and_qd = eq.q;
  q_and_qd.insert(q_and_qd.end(), eq.qd.begin(), eq.qd.end());
  const std::vector<ex> dK = dag.gradient(eq.K, q_and_qd);
  const std::vector<ex> dP = dag.gradient(eq.P, eq.q);
  const std::vector<ex> dW = dag.gradient(power, eq.qd);
  std::vector<ex> inertial;  // d/dt dK/dqd - dK/dq = M qdd + c
  eq.g = matrix(n, 1);
  eq.tau = matrix(n, 1);
  eq.tip = matrix(n, 1);
  eq.friction = matrix(n, 1);
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<unsigned>(i);
    inertial.push_back(dag.node(dag.time_derivative(dK[u + static_cast<unsigned>(n)]) - dK[u]));
    eq.g(u, 0) = dP[u];
    eq.tau(u, 0) = dag.node(inertial.back() + dP[u]);
    eq.tip(u, 0) = dW[u];
    const model::Joint& j = model.joints[u];
    eq.friction(u, 0) = j.viscous * j.qd + j.coulomb * GiNaC::csgn(j.qd);
  }
  eq.tau_newton_euler = newton_euler(model, dag, frames, model.gravity);
  GiNaC::exmap at_rest, still;  // qdd = 0; qd = qdd = 0
  for (int k = 0; k < n; ++k) {
    at_rest[eq.qdd[static_cast<unsigned>(k)]] = 0;
    still[eq.qdd[static_cast<unsigned>(k)]] = 0;
    still[eq.qd[static_cast<unsigned>(k)]] = 0;
  }
  {
    const matrix no_gravity = newton_euler(model, dag, frames, model::vec3(0, 0, 0));
    std::vector<ex> tau_ne, c_ne;
    for (int k = 0; k < n; ++k) {
      tau_ne.push_back(eq.tau_newton_euler(static_cast<unsigned>(k), 0));
      c_ne.push_back(no_gravity(static_cast<unsigned>(k), 0));
    }
    const std::vector<ex> c = dag.substitute(c_ne, at_rest), g = dag.substitute(tau_ne, still),
                          h = dag.substitute(tau_ne, at_rest);
    eq.c_newton_euler = matrix(static_cast<unsigned>(n), 1);
    eq.g_newton_euler = matrix(static_cast<unsigned>(n), 1);
    eq.h_newton_euler = matrix(static_cast<unsigned>(n), 1);
    for (int k = 0; k < n; ++k) {
      const auto u = static_cast<unsigned>(k);
      eq.c_newton_euler(u, 0) = c[u], eq.g_newton_euler(u, 0) = g[u], eq.h_newton_euler(u, 0) = h[u];
    }
  }
  const std::vector<ex> c = dag.substitute(inertial, at_rest);
  eq.c = matrix(n, 1);
  eq.M = matrix(n, n);
  eq.C = matrix(n, n);
  for (int r = 0; r < n; ++r) {
    const auto ur = static_cast<unsigned>(r);
    eq.c(ur, 0) = c[ur];
    for (int k = r; k < n; ++k) {
      const auto uk = static_cast<unsigned>(k);
      eq.M(ur, uk) = eq.M(uk, ur) = dag.diff(dK[ur + static_cast<unsigned>(n)], eq.qd[uk]);
    }
    for (int k = 0; k < n; ++k) eq.C(ur, static_cast<unsigned>(k)) = dag.node(dag.diff(c[ur], eq.qd[static_cast<unsigned>(k)]) / 2);
  }
  return eq;
}

}  // namespace eomgen::symbolic
