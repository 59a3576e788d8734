// `eomgen report ROBOT -o report.pdf`: one document a student can hand in or learn from, in
// LaTeX for pdflatex (templates/report.tex; the command line compiles it, cli/pdflatex.hpp):
//  0. a title block: the title, author, course and date of ReportOptions, and the command that
//     made it, which names the description by its file name only;
//  1. the description: the parameters (units typeset), joints and links as tables, a DH table
//     for a description in the DH form, and a sketch of the chain at q0 (and at q = 0, in grey)
//     drawn with TikZ from the runtime's forward kinematics, each joint labelled with its
//     coordinate, each link with L_i and m_i at its centre of mass, no label over another;
//  2. the derivation step by step (derivation.hpp) and M, c, C, g and tau (print.hpp) up to
//     symbolic::closed_form_max_dof joints, each once; above that a summary of the structured
//     form (M(q0), g(q0), what each entry depends on), or all of it with ReportOptions::full;
//  3. a free swing (pgfplots): from q0 at rest, no torque, under gravity, friction left out,
//     integrated by fixed-step RK4 over the header's own forward_dynamics routine (evaluated by
//     emit::Evaluator, checked at every step against the runtime's ABA) until the duration ends or
//     a joint reaches a limit, the joint angles, K, P and E = K + P, and the drift of E (the
//     header's kinetic_energy and potential_energy).
// With --html, one HTML page plays the swing beside the equations (report_html). docs/report.md
// describes the document and the page. Deterministic: the same model and options give the same
// bytes.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emit/cpp/backend.hpp"
#include "emit/evaluator.hpp"
#include "model/model.hpp"
#include "symbolic/closed_form.hpp"

namespace eomgen::emit {

struct ReportOptions {
  std::vector<double> q0;  // the start of the free swing (one per joint); empty: default_start()
  double duration = 3;     // s
  double step = 1e-3;      // s, RK4's fixed step
  std::string source;      // the description's path (the report names its file name only)
  /// The title block: the title (empty: "NAME: equations of motion"), the author and the course
  /// (empty: left out), and the date as it is to be printed (empty: none; the command line
  /// gives today's date unless --date is given).
  std::string title, author, course, date;
  bool title_given = false;  // --title was given (it must not be empty then)
  /// Above symbolic::closed_form_max_dof joints the report summarizes the structured form (its
  /// size, M(q0), g(q0), what each entry depends on); true: every intermediate quantity.
  bool full = false;
  /// The command-line options besides -o that changed the model or the swing, for the report's
  /// "made with" line.
  std::vector<std::string> arguments;
  symbolic::Progress progress;  // told each stage
};

/// The free swing's start without --q0: each joint type's swing_start (model::joint_types: 0.5
/// rad on every revolute joint and 0 on every prismatic one), moved into the joint's limits where
/// it lies outside them.
std::vector<double> default_start(const model::Model& model);

/// Throws UsageError for options the report cannot use: a q0 of another size than the joints or
/// not finite, a duration or step not positive and finite, a step longer than the duration, or
/// more than max_report_steps steps; a title, author, course or date longer than
/// max_title_characters or with a line break or control character, or an empty --title.
constexpr double max_report_steps = 1e6;
constexpr std::size_t max_title_characters = 200;
void check_report_options(const model::Model& model, const ReportOptions& options);
/// The checks of check_report_options on the title, author, course and date alone (before the
/// description is read).
void check_report_text(const ReportOptions& options);

/// The model with every joint's viscous and Coulomb friction removed (a conservative system).
model::Model without_friction(const model::Model& model);

/// The header's forward_dynamics, kinetic_energy and potential_energy (ir::header_routines) at the
/// parameters' defaults, evaluated with doubles by emit::Evaluator. Fixed-base models; throws
/// EmitError for a floating base, and where the header would not define forward_dynamics or M
/// is singular at the defaults.
class EmittedDynamics {
 public:
  explicit EmittedDynamics(const model::Model& model);
  Eigen::VectorXd forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau);
  double kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  double potential_energy(const Eigen::VectorXd& q);

 private:
  double* inputs(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau);
  int n_ = 0;
  std::vector<double> inputs_;  // q, qd, tau, then the parameters' defaults
  std::unique_ptr<Evaluator> forward_, kinetic_, potential_;
};

/// The free swing, sampled for the plots (about 300 samples).
struct FreeSwing {
  std::vector<double> q0;
  double step = 0;
  long steps = 0;
  std::vector<double> t;               // s
  std::vector<Eigen::VectorXd> q;      // at t
  std::vector<double> drift;           // E(t) - E(0), J
  std::vector<double> kinetic, potential;  // K(t), P(t) at t, J
  double energy = 0;                   // E(0) = P(q0), J
  double max_kinetic = 0;              // the largest K on the swing, J
  double max_drift = 0;                // max |E(t) - E(0)| over every step, J
  /// max_drift / max_kinetic: the drift against the energy the swing exchanges (0 at rest).
  double relative_drift = 0;
  /// The largest |qdd - aba(q, qd, 0)|_inf / max(1, |aba|_inf) at the steps' starts.
  double aba_difference = 0;
  /// The swing stops at the first step that takes a joint past one of its limits (the limits at
  /// the parameters' defaults): the joint, the limit it reached and when, found by bisecting the
  /// step (to 1e-9 of it); the last sample is there. joint < 0: no limit was reached.
  int limit_joint = -1;
  bool limit_upper = false;
  double limit_value = 0, limit_time = 0;
  /// The joints whose q0 lies outside their limits (--q0): the swing is not stopped for them.
  std::vector<int> outside_at_start;
};

/// The free swing of `model` without friction, from `options` (q0, duration, step), sampled
/// about `samples` times (every steps / samples steps, and at the end). Throws EmitError as
/// EmittedDynamics, and where the state stops being finite.
FreeSwing simulate_free_swing(const model::Model& model, const ReportOptions& options, long samples = 300);

/// The free swing as the page of report_html plays it: its frames (the swing sampled 60 times a
/// second of it, 300 to 1000 times, and at most max_page_frames frames kept), and at each the
/// points the report's sketch draws, projected as the sketch projects them (onto the plane the
/// chain lies in during the whole swing, or the isometric view), in m: each joint on its axis
/// and each tip. The base's origin projects to (0, 0).
constexpr std::size_t max_page_frames = 2000;
struct SwingFrames {
  std::optional<FreeSwing> swing;  // empty where the swing is not simulated: the frames are q0 alone then
  std::string not_simulated;       // why not (a floating base, a singular M), one line
  std::vector<double> t;           // s
  std::vector<Eigen::VectorXd> q;  // at t
  std::vector<double> kinetic, potential;                 // J, at t (0 where not simulated)
  std::vector<std::vector<Eigen::Vector2d>> joints, tips;  // [frame][joint], [frame][tip]
  std::string view;                // the projection in words: "the x-y plane, in which the chain lies"
};
SwingFrames swing_frames(const model::Model& model, const ReportOptions& options);

/// A unit as a description writes it (kg, m/s^2, kg*m^2, N m s/rad, kg.m2) in LaTeX's math mode,
/// its names upright and its powers raised: m/s^2 -> \mathrm{m}/\mathrm{s}^{2}, kg m^2 ->
/// \mathrm{kg}\,\mathrm{m}^{2}; "" where the text is not a product of powers of names (the
/// report sets it as text then).
std::string unit_math(const std::string& unit);

/// The report as a LaTeX document for pdflatex with amsmath, booktabs, geometry, TikZ and pgfplots.
std::string report_latex(const model::Model& model, const ReportOptions& options);

/// The report as one HTML page that needs nothing else (templates/report/page.html: no network,
/// no other file): the free swing of swing_frames() played in SVG, with a play/pause button, a
/// time slider and charts of the joint coordinates and of K, P and E, beside M, c, g and tau as
/// `eomgen print` writes them in text (the structured form above symbolic::closed_form_max_dof
/// joints). The URL's fragment #t=SECONDS shows that time, paused. Every description's text goes
/// through escape::html_text, the frames' JSON through escape::script_json. Deterministic.
std::string report_html(const model::Model& model, const ReportOptions& options);

}  // namespace eomgen::emit
