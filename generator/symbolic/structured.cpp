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
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const model::Pose T = j.origin * model::screw_motion(j.screw, j.q);  // {j_i} in {j_{i-1}}
    matrix R_leaves(3, 3), p(3, 1);
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned k = 0; k < 3; ++k) R_leaves(r, k) = dag.node(dag.to_leaves(T.R(r, k).expand()));
      p(r, 0) = dag.node(dag.to_leaves(T.p(r, 0).expand()));
    }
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
  const matrix Rt_tip = model.tip.R.transpose();
  const matrix omega_tip = dag.node(Rt_tip.mul(omega));
  const matrix v_tip = dag.node(Rt_tip.mul(v.add(cross(omega, model.tip.p))));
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
  GiNaC::exmap at_rest;
  for (const auto& a : eq.qdd) at_rest[a] = 0;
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
