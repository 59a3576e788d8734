// The closed form of the equations of motion, for people: the Lagrangian expanded and
// differentiated symbolically, every trigonometric product folded (trig.hpp), so that
//   tau = M(q) qdd + c(q, qd) + g(q)  (+ friction, + J^T F_tip in the structured form to come)
// reads as a textbook writes it. Its size grows exponentially with the number of joints; it is
// meant for small chains (the notes' examples, up to about four joints).
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen::symbolic {

/// Told the name of each stage of a long derivation, for progress on a terminal.
using Progress = std::function<void(const std::string&)>;

/// One link's intermediate results, for the step-by-step derivation (emit/derivation.hpp). p and
/// omega are in trigonometric normal form; v, K, P are as computed (pass them through
/// linearize_trig for the normal form).
struct LinkTerms {
  GiNaC::matrix p;      // 3 x 1: the centre of mass in {0}
  GiNaC::matrix v;      // 3 x 1: its velocity in {0}, sum_k dp/dq_k qd_k
  GiNaC::matrix omega;  // 3 x 1: the link's angular velocity in its joint frame {j_i}
  GiNaC::ex K, P;       // the link's kinetic energy (with the joint's rotor inertia) and potential energy
  model::Pose T;        // the link's joint frame {j_i} in {0}, in trigonometric normal form
};

/// One joint's terms of Lagrange's equation, as computed (not normalized).
struct LagrangeTerms {
  GiNaC::ex dL_dqd;      // dL/dqd_i
  GiNaC::ex ddt_dL_dqd;  // d/dt dL/dqd_i
  GiNaC::ex dL_dq;       // dL/dq_i
};

struct Equations {
  std::vector<GiNaC::symbol> q, qd, qdd;  // the joints' symbols, in joint order
  std::vector<GiNaC::symbol> angles;      // the sign convention of the trig normal form: q, then the parameters
  GiNaC::ex K, P;                         // kinetic and potential energy
  GiNaC::matrix M, C;                     // n x n: mass matrix, Coriolis matrix (c = C qd, Mdot - 2C skew)
  GiNaC::matrix c, g, tau;                // n x 1: Coriolis and centripetal terms, gravity, Lagrange's equations
  GiNaC::matrix friction;                 // n x 1: viscous qd + Coulomb sign(qd)
  // The derivation's intermediate steps: K = sum K_i, P = sum P_i, L = K - P, and
  // tau_i = d/dt dL/dqd_i - dL/dq_i.
  std::vector<LinkTerms> links;           // in joint order
  GiNaC::ex L;                            // K - P
  std::vector<LagrangeTerms> lagrange;    // in joint order
};

/// The number of joints above which derive_closed_form refuses (the expansion would not finish
/// in reasonable time).
constexpr int closed_form_max_dof = 4;

/// Derives K, P, M = d2K/dqd2, g = dP/dq, C and c from the Christoffel symbols of M, and
/// tau_i = d/dt dL/dqd_i - dL/dq_i, all in trigonometric normal form. Throws ModelError
/// above closed_form_max_dof joints unless `force`. `progress` is told each stage ("closed form: M
/// and g, row 3/6"): the derivation grows fast with the joints.
Equations derive_closed_form(const model::Model& model, bool force = false, const Progress& progress = {});

}  // namespace eomgen::symbolic
