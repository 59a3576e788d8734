// `eomgen print ROBOT --derivation`: the closed-form equations of motion derived step by step, as
// a student writes the derivation out (the notes' Lagrangian section):
//  1. each body's own centre of mass p_i in {0} (x_i, y_i, z_i; a component that is zero for every
//     body is left out), its velocity, and its angular velocity omega_i in its link's joint frame:
//     the bodies of a composite link each apart, never merged into one centre of mass;
//  2. K_i = 1/2 m_i v_i^T v_i + 1/2 omega_i^T I_i omega_i (+ rotor inertia), P_i = -m_i g^T p_i;
//  3. K = sum K_i, P = sum P_i, L = K - P printed as K's terms minus P's;
//  4. per joint: dL/dqd_i, d/dt dL/dqd_i, dL/dq_i, and Lagrange's equation
//     tau_i = d/dt dL/dqd_i - dL/dq_i;
//  5. the grouping into tau = M(q) qdd + c(q, qd) + g(q) (+ friction), as a matrix equation and
//     entry by entry.
// Every expression is in trigonometric normal form and grouped for reading (grouping.hpp), so
// each step reads as in a textbook; text (Unicode, or ASCII) and LaTeX; deterministic.
#pragma once

#include <string>
#include <vector>

#include "emit/print.hpp"
#include "model/model.hpp"
#include "symbolic/closed_form.hpp"

namespace eomgen::emit {

/// The expressions the derivation prints, each normalized and grouped for reading.
struct DerivationSteps {
  /// One body: a link's own, or each of a composite link's (model::Joint::parts), or an attached one.
  struct Body {
    model::Text name;   // the body's name (a composite link's part), or the link's
    int link = 0;       // the joint index of its link
    GiNaC::ex mass;
    GiNaC::matrix p, v, omega;  // 3 x 1: its centre of mass in {0}, its velocity, its link's angular velocity in {j_i}
    GiNaC::ex K, P;     // 1/2 m v^T v + 1/2 omega^T I omega (+ the joint's rotor inertia on a link's first body), -m g^T p
  };
  struct Joint {
    GiNaC::ex dL_dqd, ddt_dL_dqd, dL_dq;
    GiNaC::ex tau;  // d/dt dL/dqd - dL/dq
  };
  std::vector<Body> bodies;  // in joint order, each link's bodies in description order
  bool axes[3] = {false, false, false};  // x, y, z: printed when non-zero in some body's p or v
  GiNaC::ex K, P, L;
  std::vector<Joint> joints;
  GroupedEquations grouped;  // M, c, g, friction as `print` groups them
};

DerivationSteps derivation_steps(const model::Model& model, const symbolic::Equations& eq);

/// The derivation in options.format (text or latex; markdown and json throw EmitError),
/// options.ascii and options.standalone as for print_equations. options.only is ignored.
std::string print_derivation(const model::Model& model, const symbolic::Equations& eq, const PrintOptions& options);

/// Derives the closed form and prints its derivation; throws EmitError above
/// symbolic::closed_form_max_dof joints.
std::string print_closed_form_derivation(const model::Model& model, const PrintOptions& options);

}  // namespace eomgen::emit
