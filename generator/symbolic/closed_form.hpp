// The closed form of the equations of motion, for people: the Lagrangian expanded and
// differentiated symbolically, every trigonometric product folded (trig.hpp), so that
//   tau = M(q) qdd + c(q, qd) + g(q)  (+ friction, + J^T F_tip in the structured form to come)
// reads as a textbook writes it. Its size grows exponentially with the number of joints; it is
// meant for small chains (the notes' examples, up to about four joints).
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "model/model.hpp"

namespace eomgen::symbolic {

struct Equations {
  std::vector<GiNaC::symbol> q, qd, qdd;  // the joints' symbols, in joint order
  GiNaC::ex K, P;                         // kinetic and potential energy
  GiNaC::matrix M, C;                     // n x n: mass matrix, Coriolis matrix (c = C qd, Mdot - 2C skew)
  GiNaC::matrix c, g, tau;                // n x 1: Coriolis and centripetal terms, gravity, Lagrange's equations
  GiNaC::matrix friction;                 // n x 1: viscous qd + Coulomb sign(qd)
};

/// The number of joints above which derive_closed_form refuses (the expansion would not finish
/// in reasonable time).
constexpr int closed_form_max_dof = 4;

/// Derives K, P, M = d2K/dqd2, g = dP/dq, C and c from the Christoffel symbols of M, and
/// tau_i = d/dt dL/dqd_i - dL/dq_i, all in trigonometric normal form. Throws std::invalid_argument
/// above closed_form_max_dof joints unless `force`.
Equations derive_closed_form(const model::Model& model, bool force = false);

}  // namespace eomgen::symbolic
