// Parameter identification: the base parameters beta that best explain a log's torques,
// tau = Y_b(q, qd, qdd) beta, by linear least squares over the stacked base regressor
//   W = [Y_b(state_1); ...; Y_b(state_n)],  min_beta ||W beta - tau||,
// solved by Householder QR with column pivoting (never the normal equations, which square the
// condition number), of W compressed joint by joint as the log is read (CompressedLog: memory
// and the final QR independent of the log's length). With r the residual, m = n nv the rows and B the base parameters,
//   sigma^2 = ||r||^2 / (m - B),  cov(beta) = sigma^2 (W^T W)^-1 = sigma^2 P R^-1 R^-T P^T,
// the standard errors the square roots of its diagonal.
//
// The regressor is a callback (numeric, one state at a time), so that this file depends neither
// on how Y_b is derived nor on how it is evaluated.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

#include "identify/log.hpp"
#include "model/model.hpp"
#include "symbolic/regressor.hpp"

namespace eomgen::identify {

/// Y_b at one state: fills Y_b (nv x B, sized by the caller) for q (nq), qd and qdd (nv).
using BaseRegressorFunction = std::function<void(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd, Eigen::MatrixXd& Y_b)>;

/// What identification needs to know of a robot's base parameters.
struct BaseRegressor {
  std::vector<model::Text> names;        // B, as the header's base_parameter_names
  std::vector<std::string> expressions;  // B, each beta_k as a combination of standard parameters
  std::vector<symbolic::StandardParameter> standard;  // P, in the regressor's order
  Eigen::MatrixXd K;  // B x P: beta = K pi at the description's parameters (symbolic::numeric_K)
  /// B: the standard parameter that beta_k is alone (single_standard_parameters), or -1.
  std::vector<int> single;
  BaseRegressorFunction evaluate;
};

/// Coulomb friction's sign smoothed over this speed (rad/s or m/s) by default: see FrictionOptions.
constexpr double default_coulomb_scale = 1e-3;

/// What the fit adds to the description's parameters (identify --friction), and how it models
/// Coulomb friction.
struct FrictionOptions {
  /// A column for every joint, not only where the description gives one: viscous friction
  /// (f_v qd), Coulomb friction (f_c sign qd), and a constant torque offset (a sensor's bias,
  /// which no description holds).
  bool viscous = false, coulomb = false, offset = false;
  /// Coulomb friction fitted as f_c tanh(qd / coulomb_scale): sign(qd) smoothed near zero speed,
  /// where a log's velocity is mostly noise (at |qd| = 3 scales the two differ by 0.5%); 0: the
  /// sign itself, as the generated header has it.
  double coulomb_scale = default_coulomb_scale;
};

/// The base regressor of `model`: names and grouping from the symbolic base parameters
/// (symbolic/regressor.hpp), Y_b evaluated by the runtime's numeric regressor, with the
/// columns `friction` adds (each offset its own base parameter, after the others).
BaseRegressor base_regressor_function(const model::Model& model, const FrictionOptions& friction = {});

/// Y_b evaluated on the symbolic regressor's DAG instead: slower, the independent check of the
/// runtime path above.
BaseRegressorFunction dag_base_regressor(const symbolic::Regressor& regressor, const symbolic::BaseParameters& base,
                                         const model::Model& model);

/// Per row of K (beta = K pi, B x P): the column j where beta_k = pi_j alone (one nonzero entry,
/// equal to 1), or -1 where beta_k combines several standard parameters.
std::vector<int> single_standard_parameters(const Eigen::MatrixXd& K);

/// The condition number of W (largest over smallest singular value; infinity when rank-deficient).
double condition_number(const Eigen::MatrixXd& W);

/// Above this condition number of W, identify() warns that the log does not excite the robot.
constexpr double condition_warning_threshold = 1e4;
/// A column of W whose pivot in the QR is below this fraction of the largest pivot is taken as
/// a combination of the others: the log does not determine that base parameter.
constexpr double rank_tolerance = 1e-10;

/// For identify --physical: the base parameters' definition and the description's standard
/// parameters, which settle what the log leaves open (physical.hpp).
struct PhysicalConstraint {
  Eigen::MatrixXd K;                                   // B x P: beta = K pi
  std::vector<symbolic::StandardParameter> standard;  // P
  Eigen::VectorXd prior;                               // P: the description's pi
};

/// A log's least-squares problem min ||W beta - tau||, compressed joint by joint: for joint j,
/// with W_j and tau_j its n rows (one per sample), a matrix F_j of B + 1 columns (the last
/// tau's) and at most B + 1 rows with F_j^T F_j = [W_j tau_j]^T [W_j tau_j]. So any residual
/// is ||W_j beta - tau_j|| = ||F_j [beta; -1]||, a weighting of joint j scales F_j, and the
/// stacked F_j have W's singular values: the fit needs nothing else of the log. F_j is
/// accumulated by QR updates over blocks of samples (each block's rows stacked under F_j and
/// triangularised again, Golub and Van Loan sec. 6.5), so memory does not grow with the log,
/// and only over the columns that joint's rows touch (a distal joint's rows have few).
struct CompressedLog {
  Eigen::Index samples = 0;
  std::vector<Eigen::MatrixXd> joints;  // nv
  /// Each joint's ||F_j x||^2 for x of B + 1 entries: [beta; -1] gives the residual's squares,
  /// [delta beta; 0] those of the torques delta beta adds.
  Eigen::VectorXd squares(const Eigen::VectorXd& x) const;
  /// The residual's squares of beta, joint by joint, and their RMS over the samples.
  Eigen::VectorXd joint_squares(const Eigen::VectorXd& beta) const;
  Eigen::VectorXd residual_rms(const Eigen::VectorXd& beta) const;
  /// The RMS of the torques Y_b delta, joint by joint.
  Eigen::VectorXd difference_rms(const Eigen::VectorXd& delta) const;
  /// Each joint's sum of tau^2, and tau's RMS.
  Eigen::VectorXd tau_squares() const;
  Eigen::VectorXd tau_rms() const;
};

/// Called now and then while a log is compressed: samples done, of the total.
using Progress = std::function<void(Eigen::Index done, Eigen::Index total)>;

/// The compressed problem of `log`'s samples [first, first + count) (count < 0: to the end),
/// with `B` base parameters. Throws a DescriptionError at a sample where Y_b is not finite.
CompressedLog compress(const Log& log, const BaseRegressorFunction& base_regressor, Eigen::Index B, Eigen::Index first = 0,
                       Eigen::Index count = -1, const Progress& progress = {});

/// How identify() fits.
struct FitOptions {
  /// Weighted least squares (Khalil and Dombre 2002, ch. 12): each joint's rows scaled by 1 / sigma_j, sigma_j
  /// the standard deviation of its residual in a first, ordinary fit, so that a noisy joint
  /// counts for less and the standard errors hold for joints of unequal noise. Off: ordinary
  /// least squares. An exact fit (every residual at round-off) is not weighted.
  bool weighted = true;
  /// Told how far the compression of the log has come (a log of a million samples takes seconds).
  Progress progress;
};

struct IdentifyResult {
  std::vector<model::Text> names;  // B
  std::vector<std::string> expressions;  // B
  Eigen::VectorXd value;         // B: the estimates of beta
  /// B: sqrt of diag(sigma^2 (W_w^T W_w)^-1), sigma^2 the weighted residual's mean square over
  /// m - B; for a physical fit linearized (the same at its residual: an upper bound where a
  /// consistency constraint is active)
  Eigen::VectorXd std_error;
  Eigen::VectorXd standard_value;  // P: a physical fit's pi, empty otherwise
  Eigen::VectorXd residual_rms;  // nv: the RMS of tau's residual, joint by joint
  /// nv: each joint's sigma_j of the first, ordinary fit, by which its rows were divided; empty
  /// where the fit is not weighted (FitOptions, or an exact fit).
  Eigen::VectorXd joint_sigma;
  double condition_number = 0;   // of W, the ratio of its largest to its smallest singular value
  int samples = 0;
  /// A (B x B) with ||A (beta' - beta)||^2 the growth of the fit's (weighted) sum of squares
  /// at another beta': how far the log lets beta move (R P^T of the fit's QR).
  Eigen::MatrixXd fit_factor;
  CompressedLog compressed;      // the log's problem, unweighted: torques of another beta'
  std::vector<std::string> warnings;  // one line each, the log's file first
};

/// The least-squares fit of `log` (names, expressions: B each; qd and qdd given or estimated,
/// rates.hpp), weighted as `options` say; with `physical`, over physically
/// consistent standard parameters only (physical_fit), beta = K pi. Throws a DescriptionError when
/// the log cannot determine beta: fewer samples than base parameters (at the end of the file), or
/// a W of rank below B (naming the base parameters the log does not excite), or a fit that
/// degenerates (an estimate, standard error, residual or the condition number not finite: what
/// is returned is always finite).
IdentifyResult identify(const Log& log, const BaseRegressorFunction& base_regressor,
                        const std::vector<model::Text>& names, const std::vector<std::string>& expressions,
                        const PhysicalConstraint* physical = nullptr, const FitOptions& options = {});

/// How well base parameters predict the torques of a log (identify --validate).
struct Validation {
  std::string file;
  int samples = 0;
  Eigen::VectorXd error_rms, tau_rms;  // nv: the torque error's RMS, and the measured torque's
  /// Each joint's error as a percentage of its torque's RMS.
  Eigen::VectorXd percent() const;
};

/// The torques Y_b beta of `log`'s samples against its tau, joint by joint (compressed, as the fit is).
Validation validate(const Log& log, const BaseRegressorFunction& base_regressor, const Eigen::VectorXd& beta,
                    const Progress& progress = {});

/// The samples [first, first + count) of `log`, named as it is.
Log log_part(const Log& log, Eigen::Index first, Eigen::Index count);

/// Y_b beta at each of `log`'s samples: a row per sample (the plot's predicted torques).
Eigen::MatrixXd predicted_torques(const Log& log, const BaseRegressorFunction& base_regressor, const Eigen::VectorXd& beta);

/// The fit as a table for people (name, expression, estimate, std error, relative std error),
/// then the residual RMS per joint (labelled with `joint_labels`, nv of them) and the condition number.
std::string identify_text(const IdentifyResult& result, const std::vector<std::string>& joint_labels,
                          const Validation* validation = nullptr);

/// The fit as JSON: {"base_parameters": [{"name", "expression", "value", "std_error"}, ...],
/// "residual_rms": [...], "joint_sigma": [...] or null (not weighted), "condition_number": x}.
/// With a validation, also "validation": {"file", "samples", "error_rms": [...], "tau_rms": [...]}.
std::string identify_json(const IdentifyResult& result, const Validation* validation = nullptr);

/// A body's standard parameters, Pinocchio's order: (m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy,
/// I_xz, I_yz, I_zz) with I about the origin of the body's frame, at `values`.
Eigen::Matrix<double, 10, 1> standard_parameters(const model::Body& body, const GiNaC::exmap& values);

/// The body of standard parameters pi (mass m = pi_0 > 0): c = h / m and the inertia about c,
/// I_c = I_o - m (|c|^2 1 - c c^T).
model::Body body_of(const Eigen::Matrix<double, 10, 1>& pi);

/// The values of `standard` in `model` (at its parameters' defaults): each body's ten standard
/// parameters, each joint's armature and friction coefficients.
Eigen::VectorXd standard_parameter_values(const model::Model& model, const std::vector<symbolic::StandardParameter>& standard);

/// A description that keeps the fit (identify -o): its standard parameters, and what they owe to
/// the log and what to the description.
struct KeptFit {
  Eigen::VectorXd pi;              // P: physically consistent
  bool reproduces = false;         // K pi = beta to 1e-9 of beta's largest magnitude
  double beta_error = 0;           // max |K pi - beta|
  /// nv: where it does not reproduce the fit, the RMS over the log of the torques' difference
  /// Y_b (K pi - beta), joint by joint; and each joint's torque RMS, to compare.
  Eigen::VectorXd torque_difference_rms, tau_rms;
  std::vector<model::Text> determined;  // alone in a base parameter: the log's estimate
  std::vector<model::Text> combined;    // in combinations: split as near the description as physics allows
  std::vector<model::Text> described;   // in no base parameter (no effect on the torques): the description's
  std::vector<model::Text> moved;       // in no base parameter, but moved to keep its body physical
};

/// The physically consistent standard parameters nearest the description's (`constraint.prior`)
/// whose base parameters are the fit's beta (closest_consistent); where none are, the consistent
/// ones whose torques are nearest the fit's over the log (physical_fit on the fit's factor),
/// with how far their torques are.
KeptFit keep_fit(const IdentifyResult& result, const PhysicalConstraint& constraint);

/// What apply_identified() did.
struct AppliedParameters {
  std::vector<model::Text> determined;    // standard parameters set from the log
  std::vector<model::Text> undetermined;  // kept at the description's values
  std::vector<model::Text> not_written;   // fitted, but a description has no place for them (offsets)
  std::vector<std::string> warnings;      // bodies or joints left as described, and why
};

/// Sets in `model` each standard parameter that a base parameter is alone (single[k] >= 0) to
/// its estimate beta[k], the others keeping the description's values: per body, its standard
/// parameters with those replaced, made a body again (body_of), each number that changed written
/// as a decimal and the rest kept as the description's expressions. A body that would not be
/// physical (mass <= 0, an inertia not positive semi-definite or against the triangle inequality)
/// or a negative armature or friction coefficient is left as described, with a warning.
AppliedParameters apply_identified(model::Model& model, const std::vector<symbolic::StandardParameter>& standard,
                                   const std::vector<int>& single, const Eigen::VectorXd& beta);

}  // namespace eomgen::identify
