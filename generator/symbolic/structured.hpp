// The structured form of the equations of motion, for code and for chains of any length: every
// quantity a node of a DAG (dag.hpp), derived from the Lagrangian without expanding it.
//
//   kinematics  base to tip, in each joint frame {j_i}: omega_i = R^T omega_{i-1} + w_i qd_i,
//               v_i = R^T (v_{i-1} + omega_{i-1} x p) + v_i^axis qd_i (R, p: {j_i} in {j_{i-1}}),
//               the gravity vector in {j_i} and the height g . p_{0,i}, one recursion each;
//   energies    K = sum 1/2 (m |v_i + omega_i x c_i|^2 + omega_i^T I_i omega_i + armature qd_i^2),
//               P = -sum m_i g . p_{com,i};
//   dynamics    one reverse sweep of K gives every dK/dqd and dK/dq, the forward time derivative of
//               dK/dqd adds d/dt: tau = d/dt(dK/dqd) - dK/dq + dP/dq (Lagrange's equations, O(n)
//               in operations); g = dP/dq; c = tau(q, qd, 0) - g; M_rk = d(dK/dqd_r)/dqd_k;
//               C_rk = 1/2 dc_r/dqd_k (c = C qd with the Christoffel symbols, Mdot - 2C skew);
//               the tip wrench's torques J_b^T F_tip = d(F_tip . V_tip)/dqd;
//   and tau once more by the notes' recursive Newton-Euler on the same DAG.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "model/model.hpp"
#include "symbolic/dag.hpp"

namespace eomgen::symbolic {

struct StructuredEquations {
  Dag dag;                                // owns every node below
  /// q: the configuration (nq); qd, qdd: velocity and acceleration (nv). The joints' symbols in
  /// joint order, after a floating base's: its position in {0} and unit quaternion (x, y, z, w),
  /// its twist (omega, v) in {b} and that twist's rate.
  std::vector<GiNaC::symbol> q, qd, qdd;
  std::vector<GiNaC::symbol> F_tip;       // the tip wrench (m, f) in the tip frame {n+1}
  GiNaC::ex K, P;                         // kinetic and potential energy
  GiNaC::matrix M, C;                     // nv x nv
  /// False for a floating base: C is not derived there (zero), as Christoffel symbols need true
  /// velocities and the base's are quasi-velocities.
  bool has_coriolis_matrix = true;
  GiNaC::matrix c, g, tau;                // nv x 1; tau = M qdd + c + g (no friction, no tip wrench)
  GiNaC::matrix friction;                 // nv x 1: viscous qd + Coulomb sign(qd), outside the DAG
  std::vector<GiNaC::matrix> tip;         // per tip frame, nv x 1: J_b^T F_tip (F_tip in that frame)
  /// tau again, by the notes' recursive Newton-Euler on the same DAG (Khalil's customized
  /// Newton-Euler): a second schedule; the emitter takes the one with fewer operations.
  GiNaC::matrix tau_newton_euler;
  GiNaC::matrix c_newton_euler, g_newton_euler;  // its passes with qdd = 0 and no gravity; qd = qdd = 0
  GiNaC::matrix h_newton_euler;                  // c + g: its pass with qdd = 0
  /// M by the composite-rigid-body algorithm on the same DAG (O(n^2): one entry per ancestor pair),
  /// a third schedule for M.
  GiNaC::matrix M_composite;
  /// Per tip frame: its pose T_{0,tip} = (R, p) in {0} and its twist V_tip = (omega, v) in
  /// itself, 6 x 1, linear in qd (so J_b = dV_tip/dqd).
  struct TipKinematics {
    GiNaC::matrix R, p, V;
  };
  std::vector<TipKinematics> tip_kinematics;
  /// The total mass (a floating base's too) and the centre of mass in {0} (3 x 1; the origin for
  /// a robot without mass).
  GiNaC::ex total_mass;
  GiNaC::matrix center_of_mass{3, 1};
  /// What is linear in qd and read in {0} is held in axes parallel to {b}, the base's frame, with
  /// R_0b and the base's angular velocity omega_b in {b} (I and 0 on a fixed base): its rate is
  /// R_0b (omega_b x x_b + sum_k dx_b/dq_k qd_k) over the joints' coordinates, as the base's pose
  /// is not a variable of the DAG.
  GiNaC::matrix R_0b{3, 3}, omega_b{3, 1};
  /// The centre of mass in {b} (3 x 1); the whole robot's spatial momentum (angular, linear)
  /// about {b}'s origin in {b}'s axes as B qd (momentum_rows, 6 x nv: a floating base's six rows
  /// of M), and its rate at qdd = 0 without gravity (momentum_rate, 6 x 1: the wrench the robot
  /// takes from its base then).
  GiNaC::matrix com_b{3, 1}, momentum_rows, momentum_rate{6, 1};
  /// Per tip frame: the velocity of its origin, in {b}'s axes, 3 x 1.
  std::vector<GiNaC::matrix> tip_velocity_b;
  /// A floating base's gravity in {b}, R_0b^T gravity (3 x 1; zero for a fixed base): the only way
  /// tau depends on the base's orientation.
  GiNaC::matrix gravity_base{3, 1};
};

/// Throws a ModelError if `model` is not one the derivations take: joints out of depth-first order.
void check_derivable(const model::Model& model);

/// Derives the structured form of `model`. Polynomial in the number of joints.
StructuredEquations derive_structured(const model::Model& model);

}  // namespace eomgen::symbolic
