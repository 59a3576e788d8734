#include "ir/signature.hpp"

#include <stdexcept>

namespace eomgen::ir {

const char* name(Input in) {
  switch (in) {
    case Input::q: return "q";
    case Input::qd: return "qd";
    case Input::qdd: return "qdd";
    case Input::tau: return "tau";
    case Input::F_tip: return "F_tip";
  }
  throw std::logic_error("ir::name: not an Input");
}

const char* header_condition(Defined d) {
  switch (d) {
    case Defined::always: return "";
    case Defined::fixed_base: return "!floating_base";
    case Defined::regular_mass_matrix: return "has_forward_dynamics";
  }
  throw std::logic_error("ir::header_condition: not a Defined");
}

Size size(Input in) {
  switch (in) {
    case Input::q: return Size::nq;
    case Input::F_tip: return Size::six;
    case Input::qd:
    case Input::qdd:
    case Input::tau: return Size::nv;
  }
  throw std::logic_error("ir::size: not an Input");
}

const std::vector<Signature>& header_signatures() {
  static const std::vector<Signature> s{
      {"mass_matrix", "M(q): the mass matrix, symmetric positive definite.", "q: `Configuration<S>`, the others `Vector<S>`",
       "Matrix<S>", {Input::q}},
      {"coriolis_vector", "c(q, qd) = C(q, qd) qd: Coriolis and centripetal torques.", "", "Vector<S>", {Input::q, Input::qd}},
      {"coriolis_matrix", "C(q, qd) of the Christoffel symbols of M (Mdot - 2C skew, c = C qd).",
       "Not defined on a floating base, whose velocities are quasi-velocities", "Matrix<S>", {Input::q, Input::qd}, true, false,
       Defined::fixed_base},
      {"gravity_vector", "g(q) = dP/dq: the torques that hold the robot against gravity.", "", "Vector<S>", {Input::q}},
      {"inverse_dynamics", "tau = M qdd + c + g + friction.", "The header says which schedule on the DAG gave it",
       "Vector<S>", {Input::q, Input::qd, Input::qdd}},
      {"forward_dynamics", "qdd = M^-1 (tau - c - g - friction), by a straight-line LDL^T of M (a tree: L^T D L, no fill-in).",
       "Not defined where M is singular for any Params", "Vector<S>", {Input::q, Input::qd, Input::tau}, true, false, Defined::regular_mass_matrix},
      {"kinetic_energy", "K(q, qd) = 1/2 qd^T M qd.", "", "S", {Input::q, Input::qd}},
      {"potential_energy", "P(q): gravity's potential energy, zero at the base origin.", "", "S", {Input::q}},
      {"friction_torque", "Viscous and Coulomb friction: viscous qd + coulomb sign(qd).",
       "Zero when the description has no friction", "Vector<S>", {Input::qd}},
      {"tip_wrench_torque",
       "J_b(q)^T F_tip: the torques that hold the wrench F_tip at tip frame_names[Frame], in that frame.",
       "F_tip = (moment, force), applied by the tip to the environment", "Vector<S>", {Input::q, Input::F_tip}, true, true},
      {"nonlinear_effects", "h(q, qd) = c + g + friction, so that tau = M qdd + h.", "", "Vector<S>", {Input::q, Input::qd}},
      {"dynamics_terms", "{M, h}: mass_matrix and nonlinear_effects from one routine (the kinematics computed once).", "",
       "DynamicsTerms<S>", {Input::q, Input::qd}},
      {"inverse_dynamics_derivatives",
       "{d tau/d q, d tau/d qd} of inverse_dynamics at (q, qd, qdd) (d tau/d qdd is M; friction's sign term has none).",
       "Friction's viscous term is in d tau/d qd", "InverseDynamicsDerivatives<S>", {Input::q, Input::qd, Input::qdd}},
      {"forward_dynamics_derivatives",
       "{d qdd/d q, d qdd/d qd, d qdd/d tau = M^-1} of forward_dynamics at (q, qd, tau): -M^-1 d tau/d q and -M^-1 d tau/d qd at its qdd.",
       "Not defined where M is singular for any Params", "ForwardDynamicsDerivatives<S>", {Input::q, Input::qd, Input::tau}, true, false,
       Defined::regular_mass_matrix},
      {"tip_pose", "T_{0,tip}(q): the pose of tip frame_names[Frame] in the base frame {0}.", "A 4 x 4 [R p; 0 1]", "Pose<S>",
       {Input::q}, true, true},
      {"body_jacobian",
       "J_b(q): the twist (omega, v) of tip frame_names[Frame] in itself is J_b qd; tip_wrench_torque is J_b^T F_tip.", "",
       "Jacobian<S>", {Input::q}, true, true},
      {"space_jacobian", "J_s(q) = Ad_{T_{0,tip}} J_b: the tip's twist (omega, v) in {0} (the space twist) is J_s qd.", "",
       "Jacobian<S>", {Input::q}, true, true},
      {"body_jacobian_dot_times_qd",
       "Jdot_b(q, qd) qd: the tip's bias acceleration, d/dt (J_b qd) = J_b qdd + Jdot_b qd.", "", "Twist<S>", {Input::q, Input::qd},
       true, true},
  };
  return s;
}

const std::vector<Signature>& regressor_signatures() {
  static const std::vector<Signature> s{
      {"regressor", "Y(q, qd, qdd): tau = Y pi (with friction), linear in the standard parameters pi of parameter_names.", "",
       "Eigen::Matrix<S, dof, num_parameters>", {Input::q, Input::qd, Input::qdd}, false},
      {"base_regressor", "Y_b(q, qd, qdd): tau = Y_b beta, beta = base_parameters(pi); Y_b is Y's columns of base_parameter_names.", "",
       "Eigen::Matrix<S, dof, num_base_parameters>", {Input::q, Input::qd, Input::qdd}, false},
  };
  return s;
}

const Signature& signature(const std::string& name) {
  for (const Signature& s : header_signatures())
    if (s.name == name) return s;
  throw std::logic_error("ir::signature: the header has no function " + name);
}

const std::vector<ResultStruct>& result_structs() {
  static const std::vector<ResultStruct> s{
      {"DynamicsTerms", "mass_matrix and nonlinear_effects together (dynamics_terms).", {{"Matrix<S>", "M"}, {"Vector<S>", "h"}}},
      {"InverseDynamicsDerivatives", "The derivatives of inverse_dynamics (d tau/d qdd is M).",
       {{"Matrix<S>", "dtau_dq"}, {"Matrix<S>", "dtau_dqd"}}},
      {"ForwardDynamicsDerivatives", "The derivatives of forward_dynamics.",
       {{"Matrix<S>", "dqdd_dq"}, {"Matrix<S>", "dqdd_dqd"}, {"Matrix<S>", "dqdd_dtau"}}},
  };
  return s;
}

const ResultStruct* result_struct(const Signature& s) {
  for (const ResultStruct& r : result_structs())
    if (s.result == r.name + "<S>") return &r;
  return nullptr;
}

}  // namespace eomgen::ir
