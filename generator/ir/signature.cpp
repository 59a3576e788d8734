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
    case Input::beta: return "beta";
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
    case Input::beta: return Size::base_parameters;
    case Input::qd:
    case Input::qdd:
    case Input::tau: return Size::nv;
  }
  throw std::logic_error("ir::size: not an Input");
}

unsigned fixed_size(Size s) {
  switch (s) {
    case Size::six: return 6;
    case Size::four: return 4;
    case Size::three: return 3;
    case Size::one: return 1;
    case Size::nq:
    case Size::nv:
    case Size::parameters:
    case Size::base_parameters: return 0;
  }
  throw std::logic_error("ir::fixed_size: not a Size");
}

const std::vector<Signature>& header_signatures() {
  using I = Input;
  using Z = Size;
  const std::vector<Input> q{I::q}, q_qd{I::q, I::qd}, q_qd_qdd{I::q, I::qd, I::qdd}, q_qd_tau{I::q, I::qd, I::tau};
  static const std::vector<Signature> s{
      {"mass_matrix", "M(q): the mass matrix, symmetric positive definite.", "q: `Configuration<S>`, the others `Vector<S>`", q,
       {{"M", Z::nv, Z::nv}}},
      {"coriolis_vector", "c(q, qd) = C(q, qd) qd: Coriolis and centripetal torques.", "", q_qd, {{"c", Z::nv, Z::one}}},
      {"coriolis_matrix", "C(q, qd) of the Christoffel symbols of M (Mdot - 2C skew, c = C qd).",
       "Not defined on a floating base, whose velocities are quasi-velocities", q_qd, {{"C", Z::nv, Z::nv}}, true, false,
       Defined::fixed_base},
      {"gravity_vector", "g(q) = dP/dq: the torques that hold the robot against gravity.", "", q, {{"g", Z::nv, Z::one}}},
      {"inverse_dynamics", "tau = M qdd + c + g + friction.", "The header says which schedule on the DAG gave it", q_qd_qdd,
       {{"tau", Z::nv, Z::one}}},
      {"forward_dynamics", "qdd = M^-1 (tau - c - g - friction), by a straight-line LDL^T of M (a tree: L^T D L, no fill-in).",
       "Not defined where M is singular for any Params", q_qd_tau, {{"qdd", Z::nv, Z::one}}, true, false, Defined::regular_mass_matrix},
      {"kinetic_energy", "K(q, qd) = 1/2 qd^T M qd.", "", q_qd, {{"K", Z::one, Z::one}}},
      {"potential_energy", "P(q): gravity's potential energy, zero at the base origin.", "", q, {{"P", Z::one, Z::one}}},
      {"friction_torque", "Viscous and Coulomb friction: viscous qd + coulomb sign(qd).", "Zero when the description has no friction",
       {I::qd}, {{"tau_f", Z::nv, Z::one}}},
      {"tip_wrench_torque",
       "J_b(q)^T F_tip: the torques that hold the wrench F_tip at tip frame_names[Frame], in that frame.",
       "F_tip = (moment, force), applied by the tip to the environment", {I::q, I::F_tip}, {{"tau_tip", Z::nv, Z::one}}, true, true},
      {"nonlinear_effects", "h(q, qd) = c + g + friction, so that tau = M qdd + h.", "", q_qd, {{"h", Z::nv, Z::one}}},
      {"dynamics_terms", "{M, h}: mass_matrix and nonlinear_effects from one routine (the kinematics computed once).", "", q_qd,
       {{"M", Z::nv, Z::nv}, {"h", Z::nv, Z::one}}, true, false, Defined::always, "DynamicsTerms",
       "mass_matrix and nonlinear_effects together (dynamics_terms)."},
      {"inverse_dynamics_derivatives",
       "{d tau/d q, d tau/d qd} of inverse_dynamics at (q, qd, qdd) (d tau/d qdd is M; friction's sign term has none).",
       "Friction's viscous term is in d tau/d qd", q_qd_qdd, {{"dtau_dq", Z::nv, Z::nv}, {"dtau_dqd", Z::nv, Z::nv}}, true, false,
       Defined::always, "InverseDynamicsDerivatives", "The derivatives of inverse_dynamics (d tau/d qdd is M)."},
      {"forward_dynamics_derivatives",
       "{d qdd/d q, d qdd/d qd, d qdd/d tau = M^-1} of forward_dynamics at (q, qd, tau): -M^-1 d tau/d q and -M^-1 d tau/d qd at its qdd.",
       "Not defined where M is singular for any Params", q_qd_tau,
       {{"dqdd_dq", Z::nv, Z::nv}, {"dqdd_dqd", Z::nv, Z::nv}, {"dqdd_dtau", Z::nv, Z::nv}}, true, false,
       Defined::regular_mass_matrix, "ForwardDynamicsDerivatives", "The derivatives of forward_dynamics."},
      {"center_of_mass", "p_com(q): the centre of mass of the whole robot (every body, a floating base's too) in {0}.",
       "The origin for a robot without mass", q, {{"com", Z::three, Z::one}}},
      {"center_of_mass_jacobian", "J_com(q): the centre of mass's velocity in {0} is J_com qd.", "Zero for a robot without mass", q,
       {{"J_com", Z::three, Z::nv}}},
      {"centroidal_momentum_matrix",
       "A_G(q): h_G = A_G qd, the momentum (angular, linear) about the centre of mass in axes parallel to {0}.",
       "Its linear rows are the total mass times center_of_mass_jacobian", q, {{"A_G", Z::six, Z::nv}}},
      {"centroidal_momentum_bias", "Adot_G(q, qd) qd: the rate of h_G is A_G qdd + Adot_G qd.", "", q_qd,
       {{"Adot_qd", Z::six, Z::one}}},
      {"tip_pose", "T_{0,tip}(q): the pose of tip frame_names[Frame] in the base frame {0}.", "A 4 x 4 [R p; 0 1]", q,
       {{"T", Z::four, Z::four}}, true, true},
      {"body_jacobian",
       "J_b(q): the twist (omega, v) of tip frame_names[Frame] in itself is J_b qd; tip_wrench_torque is J_b^T F_tip.", "", q,
       {{"J_b", Z::six, Z::nv}}, true, true},
      {"space_jacobian", "J_s(q) = Ad_{T_{0,tip}} J_b: the tip's twist (omega, v) in {0} (the space twist) is J_s qd.", "", q,
       {{"J_s", Z::six, Z::nv}}, true, true},
      {"body_jacobian_dot_times_qd",
       "Jdot_b(q, qd) qd: the tip's bias acceleration, d/dt (J_b qd) = J_b qdd + Jdot_b qd.", "", q_qd, {{"Jdot_qd", Z::six, Z::one}},
       true, true},
      {"contact_jacobian", "J_c(q): the velocity in {0} of the point at tip frame_names[Frame]'s origin is J_c qd.",
       "R_{0,tip} times J_b's linear rows: a point contact's constraint J_c qd = 0", q, {{"J_c", Z::three, Z::nv}}, true, true},
      {"contact_jacobian_dot_times_qd", "Jdot_c(q, qd) qd: that point's acceleration in {0} is J_c qdd + Jdot_c qd.", "", q_qd,
       {{"Jdot_qd", Z::three, Z::one}}, true, true},
  };
  return s;
}

const std::vector<Signature>& regressor_signatures() {
  using I = Input;
  using Z = Size;
  static const std::vector<Signature> s{
      {"regressor", "Y(q, qd, qdd): tau = Y pi (with friction), linear in the standard parameters pi of parameter_names.", "",
       {I::q, I::qd, I::qdd}, {{"Y", Z::nv, Z::parameters}}, false},
      {"base_regressor", "Y_b(q, qd, qdd): tau = Y_b beta, beta = base_parameters(pi); Y_b is Y's columns of base_parameter_names.", "",
       {I::q, I::qd, I::qdd}, {{"Y", Z::nv, Z::base_parameters}}, false},
  };
  return s;
}

const Signature& inverse_dynamics_base_signature() {
  using I = Input;
  using Z = Size;
  static const Signature s{"inverse_dynamics_base",
                           "tau(q, qd, qdd) over the base parameters beta (base_parameters(pi), or identify's fit): Y_b beta by Newton-Euler.",
                           "",
                           {I::q, I::qd, I::qdd, I::beta},
                           {{"tau", Z::nv, Z::one}},
                           false};
  return s;
}

const std::vector<std::string>& composite_uses() {
  static const std::vector<std::string> u{"mass_matrix", "dynamics_terms", "body_jacobian", "contact_jacobian",
                                          "contact_jacobian_dot_times_qd"};
  return u;
}

const std::vector<Composite>& composite_functions() {
  static const std::vector<Composite> c{
      {"total_mass", "total_mass(p = {})", "The robot's mass in kg: every body's, a floating base's too. A constant, or a function of Params"},
      {"contact_forward_dynamics", "contact_forward_dynamics<Frames...>(q, qd, tau, baumgarte = 0, p = {})",
       "{qdd, lambda}: forward dynamics under rigid point contacts at the tip frames Frames..., M qdd + h = tau + J^T lambda and "
       "J qdd + Jdot qd (+ 2 baumgarte J qd) = 0; lambda is the ground's force on the robot, 3 per frame in {0}. Redundant contacts "
       "get a damped solution (below). C++ only",
       composite_uses()},
      {"impulse_dynamics", "impulse_dynamics<Frames...>(q, qd_minus, restitution, p = {})",
       "{qd_plus, impulse}: rigid point contacts struck at qd_minus, M (qd_plus - qd_minus) = J^T impulse and J qd_plus = "
       "-restitution J qd_minus. C++ only",
       composite_uses()},
      {"operational_space_inertia_inverse", "operational_space_inertia_inverse<Frame = 0>(q, p = {})",
       "Lambda^-1 = J_b M^-1 J_b^T: 6 x 6 in the tip's frame, angular first. Defined where Lambda is not. C++ only",
       composite_uses()},
      {"operational_space_inertia", "operational_space_inertia<Frame = 0>(q, p = {})",
       "Lambda = (J_b M^-1 J_b^T)^-1, Khatib's operational-space inertia at the tip; a pseudo-inverse where J_b loses rank. C++ only",
       composite_uses()},
  };
  return c;
}

const Signature& signature(const std::string& name) {
  for (const Signature& s : header_signatures())
    if (s.name == name) return s;
  throw std::logic_error("ir::signature: the header has no function " + name);
}

std::vector<const Signature*> result_structs() {
  std::vector<const Signature*> out;
  for (const Signature& s : header_signatures())
    if (!s.result_struct.empty()) out.push_back(&s);
  return out;
}

}  // namespace eomgen::ir
