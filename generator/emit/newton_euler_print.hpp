// `eomgen print --newton-euler` and `eomgen print --closed-form-matrices`: the notes' recursive
// Newton-Euler algorithm in twist-wrench form, and its closed (matrix) form, symbolically.
//
// The notes' frames: {0} the base, {i} at the centre of mass of link i, aligned with the joint
// frame {j_i} (as the runtime and `eomgen info` place them); M_{i,i-1} is {i-1} in {i} at
// theta = 0, A_i the screw of joint i in {i}, G_i the spatial inertia of link i in {i}. Then
//   T_{i,i-1} = e^{-[A_i] theta_i} M_{i,i-1}
//   V_i  = [Ad_{T_{i,i-1}}] V_{i-1} + A_i thetad_i                       (V_0 = 0)
//   Vd_i = [Ad_{T_{i,i-1}}] Vd_{i-1} + [ad_{V_i}] A_i thetad_i + A_i thetadd_i   (Vd_0 = (0, -g))
//   F_i  = sum over the children c of [Ad_{T_{c,i}}]^T F_c + G_i Vd_i - [ad_{V_i}]^T G_i V_i
//   tau_i = F_i^T A_i   (+ the rotor inertia's I_a thetadd_i)
// and in matrix form W(theta) (the [Ad_{T_{i,i-1}}] below the diagonal), L = (I - W)^-1, the
// stacked, block-diagonal A and G, and M = A^T L^T G L A. Every entry is in trigonometric normal
// form (symbolic/trig.hpp) and grouped for reading (emit/grouping.hpp), and both results are
// checked against the closed form's Lagrange equations before they are printed: a difference is
// a bug in eomgen (std::logic_error, exit status 70).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "emit/print.hpp"
#include "model/model.hpp"

namespace eomgen::emit {

/// The most joints print_closed_form_matrices writes symbolically (above: --at numbers).
constexpr int closed_form_matrices_max_dof = 3;

/// The notes' per-link quantities of a fixed-base model without coupled joints.
struct NotesLink {
  int parent = -1;          // lambda(i), 0-based; -1 the base
  model::Pose M;            // M_{i,lambda(i)}: {lambda(i)} in {i} at theta = 0
  GiNaC::matrix A{6, 1};    // A_i
  GiNaC::matrix G{6, 6};    // G_i
};
/// Throws EmitError for a floating base or coupled joints (the notes' fixed chains and trees only).
std::vector<NotesLink> notes_links(const model::Model& model);

/// The recursive Newton-Euler algorithm's quantities, per link, in normal form (not grouped).
struct NewtonEulerSteps {
  std::vector<model::Pose> T;        // T_{i,lambda(i)}(theta)
  std::vector<GiNaC::matrix> V, Vd, F;  // 6 x 1 each, in {i}
  GiNaC::matrix tau{0, 0};           // n x 1, with the rotor inertias' I_a thetadd
};
/// Symbolic, over the model's symbols (no tip wrench).
NewtonEulerSteps newton_euler_steps(const model::Model& model, const std::vector<NotesLink>& links);

/// The matrices of the closed form, in normal form.
struct ClosedFormMatrices {
  GiNaC::matrix W, L, A, G;  // 6n x 6n, 6n x 6n, 6n x n, 6n x 6n
  std::vector<model::Pose> T;  // T_{i,lambda(i)}(theta)
  GiNaC::matrix M;           // A^T L^T G L A, plus the rotor inertias on the diagonal
};
/// Symbolic, over the model's symbols.
ClosedFormMatrices closed_form_matrices(const model::Model& model, const std::vector<NotesLink>& links);

/// `--at q=0.1,0.2,...`: one finite number per joint. Throws UsageError naming --at, saying what
/// was expected and what was found.
std::vector<double> parse_joint_values(const std::string& text, const model::Model& model);

/// print --newton-euler in options.format (text, latex, markdown; json throws EmitError); throws
/// EmitError above symbolic::closed_form_max_dof joints.
std::string print_newton_euler(const model::Model& model, const PrintOptions& options);

/// The same as a LaTeX section of a document (the report): headings set by `heading` ("subsection"),
/// its steps by `subheading` ("subsubsection*").
std::string newton_euler_latex_section(const model::Model& model, const symbolic::Progress& progress = {},
                                       const std::string& heading = "subsection",
                                       const std::string& subheading = "subsubsection*");

/// print --closed-form-matrices: symbolic up to closed_form_matrices_max_dof joints, or at the
/// joint values `at` (any number of joints; the parameters at their defaults). Throws EmitError
/// above that many joints without `at`, and for json.
std::string print_closed_form_matrices(const model::Model& model, const PrintOptions& options,
                                       const std::optional<std::vector<double>>& at = std::nullopt);

}  // namespace eomgen::emit
