#include "identify/identify.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "description/inertia.hpp"
#include "emit/expression_printer.hpp"
#include "emit/escape.hpp"
#include "emit/json.hpp"
#include "error.hpp"
#include "eomgen/regressor.hpp"
#include "model/to_runtime.hpp"
#include "identify/physical.hpp"

namespace eomgen::identify {

namespace {

/// pi of a body about {j_i}'s origin -> pi about the runtime's link frame, {j_i} moved to the
/// description's centre of mass d (linear in pi, any pi).
Eigen::Matrix<double, 10, 10> to_runtime_frame(const Eigen::Vector3d& d) {
  const Transform<double> moved{Eigen::Matrix3d::Identity(), d};
  Eigen::Matrix<double, 10, 10> T;
  for (int k = 0; k < 10; ++k)
    T.col(k) = inertial_parameters<double>(spatial_inertia_from_parameters<double>(Vec10<double>::Unit(k)).transformed_by(moved));
  return T;
}

}  // namespace

BaseRegressorFunction dag_base_regressor(const symbolic::Regressor& regressor, const symbolic::BaseParameters& base,
                                         const model::Model& model) {
  const auto reg = std::make_shared<const symbolic::Regressor>(regressor);
  std::vector<GiNaC::ex> entries;
  const unsigned nv = reg->Y.rows();
  for (unsigned i = 0; i < nv; ++i)
    for (const int c : base.independent) entries.push_back(reg->Y(i, static_cast<unsigned>(c)));
  const auto evaluator = std::make_shared<const symbolic::Dag::Evaluator>(reg->dag, entries);
  const GiNaC::exmap defaults = model.defaults();
  const auto B = static_cast<Eigen::Index>(base.independent.size());
  return [reg, evaluator, defaults, nv, B](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                           Eigen::MatrixXd& Y_b) {
    GiNaC::exmap values = defaults;
    for (std::size_t k = 0; k < reg->q.size(); ++k) values[reg->q[k]] = q[static_cast<Eigen::Index>(k)];
    for (std::size_t k = 0; k < reg->qd.size(); ++k) {
      values[reg->qd[k]] = qd[static_cast<Eigen::Index>(k)];
      values[reg->qdd[k]] = qdd[static_cast<Eigen::Index>(k)];
    }
    const std::vector<double> y = (*evaluator)(values);
    Y_b.resize(nv, B);
    for (unsigned i = 0; i < nv; ++i)
      for (Eigen::Index k = 0; k < B; ++k) Y_b(i, k) = y[static_cast<std::size_t>(i * B + k)];
  };
}

BaseRegressor base_regressor_function(const model::Model& model, const FrictionOptions& friction) {
  symbolic::RegressorOptions regressor_options;
  regressor_options.viscous = friction.viscous;
  regressor_options.coulomb = friction.coulomb;
  const symbolic::Regressor reg = symbolic::derive_regressor(model, regressor_options);
  const symbolic::BaseParameters base = symbolic::base_parameters(reg, model);
  BaseRegressor out;
  out.names = base.names;
  const emit::ExpressionPrinter printer(model, emit::Style::ascii);
  for (unsigned k = 0; k < base.K.rows(); ++k) {
    GiNaC::ex beta = 0;
    for (unsigned c = 0; c < base.K.cols(); ++c) beta += base.K(k, c) * reg.parameters[c].symbol;
    out.expressions.push_back(printer.print(beta));
  }
  out.standard = reg.parameters;
  out.K = symbolic::numeric_K(base, model);
  // Y_b from the runtime's numeric regressor (a microsecond a state, where the DAG's evaluator
  // takes a hundred): its body columns mapped from the runtime's link frames to the
  // description's, and the friction columns (qdd, qd, sign qd) of their joints.
  struct Column {
    int body = -1;                             // the body block of Y_rt, or -1: friction
    Eigen::Matrix<double, 10, 1> map = Eigen::Matrix<double, 10, 1>::Zero();  // Y_j column = Y_rt block * map
    int joint = 0;                             // friction: the joint
    double multiplier = 1;                     // friction: the joint's coupling (its qd = multiplier qd[row])
    symbolic::StandardParameter::Kind kind{};  // friction: armature, viscous or coulomb
  };
  const int first_link = model.floating_base ? 1 : 0, bodies = model.dof() + first_link;
  std::vector<Eigen::Matrix<double, 10, 10>> T;
  for (int b = 0; b < bodies; ++b)
    T.push_back(to_runtime_frame(b < first_link ? Eigen::Vector3d::Zero()
                                                : model::evaluate_vec3(model.joints[static_cast<std::size_t>(b - first_link)].link.com, model.defaults())));
  std::vector<Column> columns;
  for (const int c : base.independent) {
    const symbolic::StandardParameter& p = reg.parameters[static_cast<std::size_t>(c)];
    Column column;
    if (c < 10 * bodies) {
      column.body = c / 10;
      column.map = T[static_cast<std::size_t>(column.body)].col(c % 10);
    } else {
      column.joint = p.body;
      column.kind = p.kind;
      column.multiplier = model::evaluate(model.multiplier(p.body), model.defaults());
    }
    columns.push_back(column);
  }
  // The offsets: one per coordinate (a coupled joint's torque is its source's), each a base
  // parameter alone, K's identity block.
  if (friction.offset) {
    const auto B0 = out.K.rows(), P0 = out.K.cols(), coordinates = static_cast<Eigen::Index>(model.coordinates());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(B0 + coordinates, P0 + coordinates);
    K.topLeftCorner(B0, P0) = out.K;
    K.bottomRightCorner(coordinates, coordinates).setIdentity();
    out.K = K;
    int coordinate_index = 0;
    for (int i = 0; i < model.dof(); ++i) {
      if (model.coordinate(i) != coordinate_index) continue;  // a coupled joint: its source's coordinate
      const symbolic::StandardParameter p = symbolic::offset_parameter(model, i, coordinate_index);
      out.expressions.push_back(printer.print(p.symbol));
      out.names.push_back(p.name);
      out.standard.push_back(p);
      Column column;
      column.joint = i;
      column.kind = p.kind;
      columns.push_back(column);
      ++coordinate_index;
    }
  }
  out.single = single_standard_parameters(out.K);
  const auto rt = std::make_shared<const Model<double>>(model::to_runtime(model));
  const auto data = std::make_shared<Data<double>>(*rt);
  const int ov = model.nv() - model.coordinates();
  std::vector<int> coordinate;
  for (int i = 0; i < model.dof(); ++i) coordinate.push_back(model.coordinate(i));
  const double scale = friction.coulomb_scale;
  out.evaluate = [rt, data, columns, ov, coordinate, scale](const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                            const Eigen::VectorXd& qdd, Eigen::MatrixXd& Y_b) {
    const MatrixX<double>& Y = regressor(*rt, *data, q, qd, qdd);
    Y_b.setZero(Y.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const Column& c = columns[k];
      const auto col = static_cast<Eigen::Index>(k);
      if (c.body >= 0) {
        Y_b.col(col) = Y.middleCols<10>(10 * c.body) * c.map;
        continue;
      }
      // The joint's friction on its own rate, G^T'd into its coordinate's row.
      const Eigen::Index row = ov + coordinate[static_cast<std::size_t>(c.joint)];
      using Kind = symbolic::StandardParameter::Kind;
      const double a = c.multiplier, v = a * qd[row];
      const double sign = scale > 0 ? std::tanh(v / scale) : (v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0);
      Y_b(row, col) = c.kind == Kind::offset ? 1.0 : a * (c.kind == Kind::armature ? a * qdd[row] : c.kind == Kind::viscous ? v : sign);
    }
  };
  return out;
}

double condition_number(const Eigen::MatrixXd& W) {
  if (W.rows() < W.cols()) return std::numeric_limits<double>::infinity();
  // The singular values of W are those of R in W = Q R; R is B x B, W may have thousands of rows.
  const Eigen::MatrixXd R = Eigen::HouseholderQR<Eigen::MatrixXd>(W).matrixQR().topRows(W.cols()).triangularView<Eigen::Upper>();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
  const double smallest = sv(sv.size() - 1);
  if (!(smallest > sv(0) * std::numeric_limits<double>::epsilon())) return std::numeric_limits<double>::infinity();
  return sv(0) / smallest;
}

std::vector<int> single_standard_parameters(const Eigen::MatrixXd& K) {
  std::vector<int> single(static_cast<std::size_t>(K.rows()), -1);
  for (Eigen::Index k = 0; k < K.rows(); ++k) {
    const double tolerance = 1e-12 * std::max(1.0, K.row(k).lpNorm<Eigen::Infinity>());
    int nonzero = 0, column = -1;
    for (Eigen::Index j = 0; j < K.cols(); ++j) {
      if (std::abs(K(k, j)) <= tolerance) continue;
      ++nonzero;
      column = static_cast<int>(j);
    }
    if (nonzero == 1 && std::abs(K(k, column) - 1) <= tolerance) single[static_cast<std::size_t>(k)] = column;
  }
  return single;
}

namespace {

/// The names of `names` at `indices`, comma-separated.
std::string join_names(const std::vector<model::Text>& names, const std::vector<Eigen::Index>& indices) {
  std::string out;
  for (const Eigen::Index i : indices) out += (out.empty() ? "" : ", ") + emit::escape::terminal(names[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace

Eigen::VectorXd CompressedLog::squares(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) out(static_cast<Eigen::Index>(j)) = (joints[j] * x).squaredNorm();
  return out;
}

Eigen::VectorXd CompressedLog::joint_squares(const Eigen::VectorXd& beta) const {
  Eigen::VectorXd x(beta.size() + 1);
  x << beta, -1;
  return squares(x);
}

Eigen::VectorXd CompressedLog::residual_rms(const Eigen::VectorXd& beta) const {
  return (joint_squares(beta) / std::max<double>(static_cast<double>(samples), 1)).cwiseSqrt();
}

Eigen::VectorXd CompressedLog::difference_rms(const Eigen::VectorXd& delta) const {
  Eigen::VectorXd x(delta.size() + 1);
  x << delta, 0;
  return (squares(x) / std::max<double>(static_cast<double>(samples), 1)).cwiseSqrt();
}

Eigen::VectorXd CompressedLog::tau_squares() const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) out(static_cast<Eigen::Index>(j)) = joints[j].rightCols<1>().squaredNorm();
  return out;
}

Eigen::VectorXd CompressedLog::tau_rms() const { return (tau_squares() / std::max<double>(static_cast<double>(samples), 1)).cwiseSqrt(); }

namespace {

/// One joint's F_j while it is accumulated, over the columns its rows have touched so far.
class JointFactor {
 public:
  explicit JointFactor(Eigen::Index B) : B_(B), touched_(B, false) {}

  /// Adds `rows` (full width: B columns of W_j, then tau_j).
  void add(const Eigen::MatrixXd& rows) {
    for (Eigen::Index c = 0; c < B_; ++c)
      if (!touched_[static_cast<std::size_t>(c)] && !rows.col(c).isZero(0)) {
        touched_[static_cast<std::size_t>(c)] = true;
        columns_.push_back(c);
      }
    const auto k = static_cast<Eigen::Index>(columns_.size());
    // F_j's rows over the old columns, the new ones zero there, then the block's rows.
    stacked_.setZero(F_.rows() + rows.rows(), k + 1);
    stacked_.topLeftCorner(F_.rows(), F_.cols() - (F_.cols() > 0 ? 1 : 0)) = F_.leftCols(std::max<Eigen::Index>(F_.cols() - 1, 0));
    if (F_.cols() > 0) stacked_.topRightCorner(F_.rows(), 1) = F_.rightCols<1>();
    for (Eigen::Index c = 0; c < k; ++c) stacked_.col(c).tail(rows.rows()) = rows.col(columns_[static_cast<std::size_t>(c)]);
    stacked_.col(k).tail(rows.rows()) = rows.col(B_);
    qr_.compute(stacked_);
    const Eigen::Index r = std::min(stacked_.rows(), k + 1);
    F_ = qr_.matrixQR().topRows(r).triangularView<Eigen::Upper>();
  }

  /// F_j over all B + 1 columns.
  Eigen::MatrixXd full() const {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(F_.rows(), B_ + 1);
    for (std::size_t c = 0; c < columns_.size(); ++c) out.col(columns_[c]) = F_.col(static_cast<Eigen::Index>(c));
    if (F_.cols() > 0) out.col(B_) = F_.rightCols<1>();
    return out;
  }

 private:
  Eigen::Index B_;
  std::vector<bool> touched_;
  std::vector<Eigen::Index> columns_;  // F_'s columns but the last: those of W they are
  Eigen::MatrixXd F_, stacked_;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
};

/// Samples per QR update: large enough that re-triangularising F_j (B + 1 rows) costs little
/// beside the block, small enough that a block's rows stay in cache.
constexpr Eigen::Index block_samples = 512;

}  // namespace

CompressedLog compress(const Log& log, const BaseRegressorFunction& base_regressor, Eigen::Index B, Eigen::Index first,
                       Eigen::Index count, const Progress& progress) {
  const Eigen::Index nv = log.nv(), end = count < 0 ? log.samples() : std::min<Eigen::Index>(first + count, log.samples());
  std::vector<JointFactor> factors(static_cast<std::size_t>(nv), JointFactor(B));
  std::vector<Eigen::MatrixXd> blocks(static_cast<std::size_t>(nv), Eigen::MatrixXd(block_samples, B + 1));
  Eigen::MatrixXd Y_b(nv, B);
  Eigen::VectorXd q, qd, qdd;
  for (Eigen::Index from = first; from < end; from += block_samples) {
    const Eigen::Index size = std::min(block_samples, end - from);
    for (Eigen::Index s = 0; s < size; ++s) {
      q = log.q.row(from + s).transpose();
      qd = log.qd.row(from + s).transpose();
      qdd = log.qdd.row(from + s).transpose();
      Y_b.setZero();
      base_regressor(q, qd, qdd, Y_b);
      if (!Y_b.allFinite())
        throw DescriptionError(model::Location{log.file, log.lines[static_cast<std::size_t>(from + s)], 1}, "",
                               "the base regressor is not finite at this sample's state");
      for (Eigen::Index j = 0; j < nv; ++j) {
        Eigen::MatrixXd& block = blocks[static_cast<std::size_t>(j)];
        block.row(s).head(B) = Y_b.row(j);
        block(s, B) = log.tau(from + s, j);
      }
    }
    for (Eigen::Index j = 0; j < nv; ++j) factors[static_cast<std::size_t>(j)].add(blocks[static_cast<std::size_t>(j)].topRows(size));
    if (progress) progress(from + size - first, end - first);
  }
  CompressedLog out;
  out.samples = std::max<Eigen::Index>(end - first, 0);
  for (const JointFactor& factor : factors) out.joints.push_back(factor.full());
  return out;
}

IdentifyResult identify(const Log& log, const BaseRegressorFunction& base_regressor, const std::vector<model::Text>& names,
                        const std::vector<std::string>& expressions, const PhysicalConstraint* physical, const FitOptions& options) {
  if (names.size() != expressions.size()) throw std::logic_error("identify: as many expressions as base parameters");
  if (!log.has_qd || !log.has_qdd) throw std::logic_error("identify: a log's missing rates are estimated first (estimate_rates)");
  const auto B = static_cast<Eigen::Index>(names.size());
  const Eigen::Index nv = log.nv(), n = log.samples();
  if (B == 0) throw std::logic_error("identify: no base parameters");

  // Enough samples: at least one per base parameter, and more equations than unknowns (for sigma).
  const Eigen::Index needed = std::max(B, B / std::max<Eigen::Index>(nv, 1) + 1);
  if (n < needed)
    throw DescriptionError(model::Location{log.file, log.end_line, 1}, "",
                           "expected at least " + std::to_string(needed) + " samples to fit " + std::to_string(B) +
                               " base parameters, found " + std::to_string(n));

  // The problem compressed joint by joint, then the joints' factors stacked: W and tau of few
  // rows with the log's least squares (the weights scale each joint's rows).
  CompressedLog compressed = compress(log, base_regressor, B, 0, -1, options.progress);
  const Eigen::Index m = n * nv;
  const auto stacked = [&](const Eigen::VectorXd& weight) {
    Eigen::Index rows = 0;
    for (const Eigen::MatrixXd& F : compressed.joints) rows += F.rows();
    // At least B + 1 rows (zero ones where columns go untouched), as the QR below reads R's B x B.
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(std::max(rows, B + 1), B + 1);
    Eigen::Index row = 0;
    for (Eigen::Index j = 0; j < nv; ++j) {
      const Eigen::MatrixXd& F = compressed.joints[static_cast<std::size_t>(j)];
      out.middleRows(row, F.rows()) = weight(j) * F;
      row += F.rows();
    }
    return out;
  };

  // Every number of the fit finite: the log's bounds keep the regressor's products far from
  // overflow, but a fit of such numbers can still lose itself (a residual past 1e154 squares to
  // infinity); then there is no estimate to give.
  const auto degenerate = [&](const std::string& what) {
    return DescriptionError(model::Location{log.file}, "",
                            "the fit degenerates: " + what +
                                " is not finite (the log's torques and states are too large or too far apart in "
                                "scale for double precision); no estimate is given");
  };
  const Eigen::MatrixXd ordinary_problem = stacked(Eigen::VectorXd::Ones(nv));
  if (!ordinary_problem.allFinite()) throw degenerate("the QR decomposition of the stacked regressor");
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(ordinary_problem.leftCols(B));
  qr.setThreshold(rank_tolerance);
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(B, B).triangularView<Eigen::Upper>();
  if (!R.allFinite()) throw degenerate("the QR decomposition of the stacked regressor");
  const double condition = condition_number(R);  // W's: R's singular values are W's
  const auto& permutation = qr.colsPermutation().indices();  // W P = Q R: column j of W P is W's permutation(j)

  if (qr.rank() < B) {
    std::vector<Eigen::Index> unexcited;
    for (Eigen::Index j = qr.rank(); j < B; ++j) unexcited.push_back(permutation(j));
    std::sort(unexcited.begin(), unexcited.end());
    throw DescriptionError(
        model::Location{log.file}, "",
        fmt::format("the log does not determine the base parameter{} {}: {} of the others in the stacked "
                    "regressor (rank {} of {}, condition number {:.3g}); eomgen excite writes a trajectory that excites "
                    "every one",
                    unexcited.size() == 1 ? "" : "s", join_names(names, unexcited),
                    unexcited.size() == 1 ? "its column is a combination" : "their columns are combinations", qr.rank(), B, condition));
  }

  IdentifyResult result;
  result.names = names;
  result.expressions = expressions;
  result.samples = static_cast<int>(n);
  result.condition_number = condition;

  // Weighted least squares: sigma_j from the ordinary fit, its m - B degrees of freedom shared
  // among the joints by their rows (n each); rows of joint j divided by sigma_j. A joint whose
  // residual is at round-off beside the others' keeps a weight of at most 1e6 times theirs.
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(nv);
  const Eigen::VectorXd ordinary = qr.solve(ordinary_problem.col(B));
  if (options.weighted) {
    const Eigen::VectorXd squares = compressed.joint_squares(ordinary);
    const double scale = std::sqrt(compressed.tau_squares().sum() / static_cast<double>(m));
    Eigen::VectorXd sigma = (squares * (static_cast<double>(m) / (static_cast<double>(m - B) * static_cast<double>(n)))).cwiseSqrt();
    if (sigma.maxCoeff() > 1e-12 * std::max(scale, 1e-300)) {
      sigma = sigma.cwiseMax(1e-6 * sigma.maxCoeff());
      weight = sigma.cwiseInverse();
      result.joint_sigma = sigma;
    }
  }
  const bool weighted = result.joint_sigma.size() > 0;
  const Eigen::MatrixXd weighted_problem = weighted ? stacked(weight) : Eigen::MatrixXd();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_weighted;
  if (weighted) {
    qr_weighted.setThreshold(rank_tolerance);
    qr_weighted.compute(weighted_problem.leftCols(B));
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& fit_qr = weighted ? qr_weighted : qr;
  const Eigen::VectorXd fit_tau = (weighted ? weighted_problem : ordinary_problem).col(B);
  const Eigen::MatrixXd R_fit = fit_qr.matrixR().topLeftCorner(B, B).triangularView<Eigen::Upper>();
  if (!R_fit.allFinite()) throw degenerate("the QR decomposition of the weighted regressor");
  const auto& fit_permutation = fit_qr.colsPermutation().indices();
  result.fit_factor = R_fit * fit_qr.colsPermutation().transpose();
  if (physical == nullptr) {
    result.value = weighted ? Eigen::VectorXd(fit_qr.solve(fit_tau)) : ordinary;
  } else {
    // ||W beta - tau||^2 = ||R P^T beta - (Q^T tau)_B||^2 + a constant: the fit needs only R and Q^T tau.
    const Eigen::MatrixXd& A = result.fit_factor;
    const Eigen::VectorXd z = (fit_qr.householderQ().transpose() * fit_tau).head(B);
    if (physical->K.rows() != B) throw std::logic_error("identify: K must have a row per base parameter");
    result.standard_value = physical_fit(A, z, physical->K, physical->standard, physical->prior);
    result.value = physical->K * result.standard_value;
  }
  const Eigen::VectorXd squares = compressed.joint_squares(result.value);
  result.std_error.resize(B);
  {
    // Of the fit as solved: sigma^2 (W_w^T W_w)^-1 with W_w the weighted W (W itself unweighted).
    // For a physical fit, linearized: the same covariance at its own residual, exact where no
    // consistency constraint is active at the solution, an upper bound where one is (a
    // constraint only narrows the estimate).
    const double sigma = std::sqrt(squares.dot(weight.cwiseAbs2()) / static_cast<double>(m - B));
    // diag((W^T W)^-1) = diag(P R^-1 R^-T P^T): row j of R^-1 belongs to W's column permutation(j).
    const Eigen::MatrixXd R_inv = R_fit.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(B, B));
    for (Eigen::Index j = 0; j < B; ++j) result.std_error(fit_permutation(j)) = sigma * R_inv.row(j).norm();
  }
  result.residual_rms = (squares / static_cast<double>(n)).cwiseSqrt();
  for (Eigen::Index k = 0; k < B; ++k) {
    if (!std::isfinite(result.value(k))) throw degenerate("the estimate of " + emit::escape::terminal(names[static_cast<std::size_t>(k)]));
    if (!std::isfinite(result.std_error(k)))
      throw degenerate("the standard error of " + emit::escape::terminal(names[static_cast<std::size_t>(k)]));
  }
  if (!result.standard_value.allFinite()) throw degenerate("a standard parameter of the physically consistent fit");
  for (Eigen::Index i = 0; i < nv; ++i)
    if (!std::isfinite(result.residual_rms(i))) throw degenerate(fmt::format("the residual RMS of tau{}", i + 1));
  if (!std::isfinite(condition)) throw degenerate("the condition number of the stacked regressor");
  result.compressed = std::move(compressed);
  if (condition > condition_warning_threshold)
    result.warnings.push_back(fmt::format(
        "{}: the trajectory does not excite the robot enough: condition number {:.3g} of the stacked regressor (above "
        "{:g}); eomgen excite writes a better one",
        log.file, condition, condition_warning_threshold));
  return result;
}

KeptFit keep_fit(const IdentifyResult& result, const PhysicalConstraint& constraint) {
  const Eigen::VectorXd& beta = result.value;
  const ConsistentSplit split = closest_consistent(beta, constraint.K, constraint.standard, constraint.prior);
  KeptFit kept;
  kept.pi = split.pi;
  kept.reproduces = split.reproduces;
  if (!split.reproduces) kept.pi = physical_fit(result.fit_factor, result.fit_factor * beta, constraint.K, constraint.standard, constraint.prior);
  const Eigen::VectorXd difference = constraint.K * kept.pi - beta;
  kept.beta_error = difference.cwiseAbs().maxCoeff();
  kept.torque_difference_rms = result.compressed.difference_rms(difference);
  kept.tau_rms = result.compressed.tau_rms();

  const std::vector<int> single = single_standard_parameters(constraint.K);
  std::vector<bool> alone(constraint.standard.size(), false);
  for (const int j : single)
    if (j >= 0) alone[static_cast<std::size_t>(j)] = true;
  const Eigen::VectorXd scale = parameter_scales(constraint.standard, constraint.prior);
  for (std::size_t j = 0; j < constraint.standard.size(); ++j) {
    const auto at = static_cast<Eigen::Index>(j);
    const model::Text& name = constraint.standard[j].name;
    if (alone[j]) kept.determined.push_back(name);
    else if (constraint.K.col(at).cwiseAbs().maxCoeff() > 1e-12) kept.combined.push_back(name);
    else if (std::abs(kept.pi(at) - constraint.prior(at)) <= 1e-9 * scale(at)) kept.described.push_back(name);
    else kept.moved.push_back(name);
  }
  return kept;
}

Eigen::VectorXd Validation::percent() const { return 100 * error_rms.cwiseQuotient(tau_rms.cwiseMax(1e-300)); }

Validation validate(const Log& log, const BaseRegressorFunction& base_regressor, const Eigen::VectorXd& beta, const Progress& progress) {
  const CompressedLog compressed = compress(log, base_regressor, beta.size(), 0, -1, progress);
  Validation out;
  out.file = log.file;
  out.samples = log.samples();
  out.error_rms = compressed.residual_rms(beta);
  out.tau_rms = compressed.tau_rms();
  return out;
}

Log log_part(const Log& log, Eigen::Index first, Eigen::Index count) {
  Log out = log;
  const auto rows = [&](const Eigen::MatrixXd& x) { return x.size() == 0 ? x : Eigen::MatrixXd(x.middleRows(first, count)); };
  out.q = rows(log.q);
  out.qd = rows(log.qd);
  out.qdd = rows(log.qdd);
  out.tau = rows(log.tau);
  if (log.t.size() > 0) out.t = log.t.segment(first, count);
  out.lines.assign(log.lines.begin() + first, log.lines.begin() + first + count);
  if (!log.t_columns.empty()) out.t_columns.assign(log.t_columns.begin() + first, log.t_columns.begin() + first + count);
  out.end_line = first + count < log.samples() ? log.lines[static_cast<std::size_t>(first + count)] : log.end_line;
  return out;
}

Eigen::MatrixXd predicted_torques(const Log& log, const BaseRegressorFunction& base_regressor, const Eigen::VectorXd& beta) {
  Eigen::MatrixXd out(log.samples(), log.nv()), Y_b(log.nv(), beta.size());
  for (Eigen::Index s = 0; s < log.samples(); ++s) {
    Y_b.setZero();
    base_regressor(log.q.row(s).transpose(), log.qd.row(s).transpose(), log.qdd.row(s).transpose(), Y_b);
    out.row(s) = (Y_b * beta).transpose();
  }
  return out;
}

std::string identify_text(const IdentifyResult& result, const std::vector<std::string>& joint_labels, const Validation* validation) {
  const std::size_t B = result.names.size();
  std::vector<std::array<std::string, 5>> rows;
  rows.push_back({"base parameter", "expression", "estimate", "std error", "rel. std error"});
  for (std::size_t k = 0; k < B; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double value = result.value(i), error = result.std_error(i);
    const bool known = std::isfinite(error);
    rows.push_back({emit::escape::terminal(result.names[k]), result.expressions[k], fmt::format("{:.6g}", value), known ? fmt::format("{:.3g}", error) : "-",
                    known && value != 0 ? fmt::format("{:.3g} %", 100 * error / std::abs(value)) : "-"});
  }
  std::array<std::size_t, 5> width{};
  for (const auto& row : rows)
    for (std::size_t c = 0; c < 5; ++c) width[c] = std::max(width[c], row[c].size());
  std::string out = fmt::format("{} base parameters from {} samples\n\n", B, result.samples);
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < 5; ++c) {
      // Names and expressions to the left, numbers to the right.
      if (c < 2) line += fmt::format("{:<{}}", row[c], width[c]);
      else line += fmt::format("{:>{}}", row[c], width[c]);
      if (c < 4) line += "  ";
    }
    out += line + "\n";
  }
  out += "\nresidual RMS:";
  for (Eigen::Index i = 0; i < result.residual_rms.size(); ++i)
    out += fmt::format("{} {} {:.3g}", i ? "," : "", joint_labels[static_cast<std::size_t>(i)], result.residual_rms(i));
  if (result.joint_sigma.size() > 0) {
    out += "\nweighted least squares, each joint's rows by 1/sigma (sigma of a first ordinary fit's residual):";
    for (Eigen::Index i = 0; i < result.joint_sigma.size(); ++i)
      out += fmt::format("{} {} {:.3g}", i ? "," : "", joint_labels[static_cast<std::size_t>(i)], result.joint_sigma(i));
  }
  if (result.compressed.samples > 0) {
    const Eigen::VectorXd tau_rms = result.compressed.tau_rms();
    out += "\nresidual RMS, % of each joint's torque RMS:";
    for (Eigen::Index i = 0; i < result.residual_rms.size(); ++i)
      out += fmt::format("{} {} {:.3g}%", i ? "," : "", joint_labels[static_cast<std::size_t>(i)],
                         100 * result.residual_rms(i) / std::max(tau_rms(i), 1e-300));
  }
  if (result.standard_value.size() > 0)
    out += "\nstandard errors of the physical fit linearized: the free fit's covariance at its residual (an upper bound where a "
           "consistency constraint is active)";
  out += fmt::format("\ncondition number: {:.4g}\n", result.condition_number);
  if (validation != nullptr) {
    out += fmt::format("\nvalidation on {} ({} samples), torque error RMS per joint (% of its torque RMS):", validation->file, validation->samples);
    const Eigen::VectorXd percent = validation->percent();
    for (Eigen::Index i = 0; i < validation->error_rms.size(); ++i)
      out += fmt::format("{} {} {:.3g} ({:.3g}%)", i ? "," : "", joint_labels[static_cast<std::size_t>(i)], validation->error_rms(i), percent(i));
    out += "\n";
  }
  return out;
}

std::string identify_json(const IdentifyResult& result, const Validation* validation) {
  std::string out = "{\n  \"base_parameters\": [";
  for (std::size_t k = 0; k < result.names.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    out += (k ? ",\n    " : "\n    ");
    out += "{\"name\": " + emit::escape::json_string(result.names[k]) + ", \"expression\": " + emit::escape::json_string(result.expressions[k]) +
           ", \"value\": " + emit::json_number(result.value(i)) + ", \"std_error\": " + emit::json_number(result.std_error(i)) +
           "}";
  }
  out += result.names.empty() ? "],\n" : "\n  ],\n";
  out += "  \"residual_rms\": [";
  for (Eigen::Index i = 0; i < result.residual_rms.size(); ++i)
    out += (i ? ", " : "") + emit::json_number(result.residual_rms(i));
  out += "],\n  \"joint_sigma\": ";
  if (result.joint_sigma.size() == 0) out += "null";
  else {
    out += "[";
    for (Eigen::Index i = 0; i < result.joint_sigma.size(); ++i) out += (i ? ", " : "") + emit::json_number(result.joint_sigma(i));
    out += "]";
  }
  out += ",\n  \"condition_number\": " + emit::json_number(result.condition_number);
  if (validation != nullptr) {
    const auto array = [](const Eigen::VectorXd& x) {
      std::string a = "[";
      for (Eigen::Index i = 0; i < x.size(); ++i) a += (i ? ", " : "") + emit::json_number(x(i));
      return a + "]";
    };
    out += ",\n  \"validation\": {\"file\": " + emit::escape::json_string(model::Text(validation->file)) +
           ", \"samples\": " + std::to_string(validation->samples) + ", \"error_rms\": " + array(validation->error_rms) +
           ", \"tau_rms\": " + array(validation->tau_rms) + "}";
  }
  out += "\n}\n";
  return out;
}

Eigen::Matrix<double, 10, 1> standard_parameters(const model::Body& body, const GiNaC::exmap& values) {
  const double m = model::evaluate(body.mass, values);
  const Eigen::Vector3d c = model::evaluate_vec3(body.com, values);
  const Eigen::Matrix3d I_c = model::evaluate_mat3(body.inertia, values);
  const Eigen::Matrix3d I_o = I_c + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  Eigen::Matrix<double, 10, 1> pi;
  pi << m, m * c.x(), m * c.y(), m * c.z(), I_o(0, 0), I_o(0, 1), I_o(1, 1), I_o(0, 2), I_o(1, 2), I_o(2, 2);
  return pi;
}

Eigen::VectorXd standard_parameter_values(const model::Model& model, const std::vector<symbolic::StandardParameter>& standard) {
  using Kind = symbolic::StandardParameter::Kind;
  const GiNaC::exmap values = model.defaults();
  Eigen::VectorXd pi(static_cast<Eigen::Index>(standard.size()));
  for (std::size_t j = 0; j < standard.size(); ++j) {
    const symbolic::StandardParameter& p = standard[j];
    const auto kind = static_cast<int>(p.kind);
    const auto at = static_cast<Eigen::Index>(j);
    if (kind < 10) {
      const model::Body& body = p.body < 0 ? model.base : model.joints.at(static_cast<std::size_t>(p.body)).link;
      pi(at) = standard_parameters(body, values)(kind);
    } else {
      const model::Joint& joint = model.joints.at(static_cast<std::size_t>(p.body));
      if (p.kind == Kind::offset) pi(at) = 0;  // no description has one
      else pi(at) = model::evaluate(p.kind == Kind::armature ? joint.armature : p.kind == Kind::viscous ? joint.viscous : joint.coulomb, values);
    }
  }
  return pi;
}

namespace {

/// I_o of standard parameters, symmetric.
Eigen::Matrix3d inertia_about_origin(const Eigen::Matrix<double, 10, 1>& pi) {
  Eigen::Matrix3d I;
  I << pi(4), pi(5), pi(7),  //
      pi(5), pi(6), pi(8),   //
      pi(7), pi(8), pi(9);
  return I;
}

/// The inertia about the centre of mass of standard parameters with m > 0.
Eigen::Matrix3d inertia_about_com(const Eigen::Matrix<double, 10, 1>& pi) {
  const double m = pi(0);
  const Eigen::Vector3d h = pi.segment<3>(1);
  return inertia_about_origin(pi) - (h.squaredNorm() * Eigen::Matrix3d::Identity() - h * h.transpose()) / m;
}

}  // namespace

model::Body body_of(const Eigen::Matrix<double, 10, 1>& pi) {
  if (!(pi(0) > 0)) throw std::logic_error("body_of: the mass must be positive");
  const Eigen::Vector3d c = pi.segment<3>(1) / pi(0);
  const Eigen::Matrix3d I = inertia_about_com(pi);
  model::Body body;
  body.mass = model::decimal(pi(0));
  body.com = model::vec3(model::decimal(c.x()), model::decimal(c.y()), model::decimal(c.z()));
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned col = 0; col < 3; ++col) body.inertia(r, col) = model::decimal(I(r, col));
  return body;
}

AppliedParameters apply_identified(model::Model& model, const std::vector<symbolic::StandardParameter>& standard,
                                   const std::vector<int>& single, const Eigen::VectorXd& beta) {
  using Kind = symbolic::StandardParameter::Kind;
  if (single.size() != static_cast<std::size_t>(beta.size())) throw std::logic_error("apply_identified: one index per estimate");
  std::vector<int> estimate_of(standard.size(), -1);  // standard parameter -> the base parameter it is alone
  for (std::size_t k = 0; k < single.size(); ++k)
    if (single[k] >= 0) estimate_of.at(static_cast<std::size_t>(single[k])) = static_cast<int>(k);

  const GiNaC::exmap values = model.defaults();
  AppliedParameters applied;
  std::vector<bool> is_applied(standard.size(), false);
  const auto body_at = [&](int body) -> model::Body& {
    return body < 0 ? model.base : model.joints.at(static_cast<std::size_t>(body)).link;
  };
  const auto body_name = [&](int body) { return body < 0 ? std::string("the base") : emit::escape::terminal(model.joints[static_cast<std::size_t>(body)].link_name); };

  // The bodies: their standard parameters with the estimates in, made a body again.
  for (int body = model.floating_base ? -1 : 0; body < model.dof(); ++body) {
    model::Body& described = body_at(body);
    const Eigen::Matrix<double, 10, 1> pi_described = standard_parameters(described, values);
    Eigen::Matrix<double, 10, 1> pi = pi_described;
    std::vector<std::size_t> set;
    for (std::size_t j = 0; j < standard.size(); ++j) {
      const auto kind = static_cast<int>(standard[j].kind);
      if (standard[j].body != body || kind >= 10 || estimate_of[j] < 0) continue;
      pi(kind) = beta(estimate_of[j]);
      set.push_back(j);
    }
    if (set.empty()) continue;
    if (!(pi(0) > 0)) {
      applied.warnings.push_back(fmt::format("{}: kept as described: the estimated mass {:.6g} is not positive", body_name(body), pi(0)));
      continue;
    }
    const description::InertiaCheck check = description::check_inertia(inertia_about_com(pi));
    if (check.verdict != description::InertiaCheck::Verdict::physical) {
      applied.warnings.push_back(fmt::format("{}: kept as described: with the estimates its inertia is not physical ({})",
                                             body_name(body), check.problem));
      continue;
    }
    // Each number that changed becomes the estimate's; the others stay the description's expressions.
    const model::Body estimated = body_of(pi);
    const double inertia_scale = inertia_about_origin(pi).cwiseAbs().maxCoeff();
    const auto changed = [](double a, double b, double scale) { return std::abs(a - b) > 1e-12 * scale; };
    if (changed(pi(0), pi_described(0), std::abs(pi(0)))) described.mass = estimated.mass;
    const Eigen::Vector3d c_new = pi.segment<3>(1) / pi(0);
    const Eigen::Vector3d c_old = model::evaluate_vec3(described.com, values);
    for (unsigned r = 0; r < 3; ++r)
      if (changed(c_new(r), c_old(r), std::max(c_new.cwiseAbs().maxCoeff(), c_old.cwiseAbs().maxCoeff())))
        described.com(r, 0) = estimated.com(r, 0);
    const Eigen::Matrix3d I_new = inertia_about_com(pi);
    const Eigen::Matrix3d I_old = model::evaluate_mat3(described.inertia, values);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned col = 0; col < 3; ++col)
        if (changed(I_new(r, col), I_old(r, col), inertia_scale)) described.inertia(r, col) = estimated.inertia(r, col);
    for (const std::size_t j : set) is_applied[j] = true;
  }

  // Armature and friction, joint by joint.
  for (std::size_t j = 0; j < standard.size(); ++j) {
    const auto kind = standard[j].kind;
    if (static_cast<int>(kind) < 10 || estimate_of[j] < 0) continue;
    const double value = beta(estimate_of[j]);
    if (kind == Kind::offset) {
      applied.not_written.push_back(standard[j].name);
      continue;
    }
    model::Joint& joint = model.joints.at(static_cast<std::size_t>(standard[j].body));
    if (value < 0) {
      applied.warnings.push_back(fmt::format("{}: kept as described: the estimate {:.6g} is negative", emit::escape::terminal(standard[j].name), value));
      continue;
    }
    (kind == Kind::armature ? joint.armature : kind == Kind::viscous ? joint.viscous : joint.coulomb) = model::decimal(value);
    is_applied[j] = true;
  }

  for (std::size_t j = 0; j < standard.size(); ++j) {
    if (standard[j].kind == Kind::offset) continue;
    if (is_applied[j]) applied.determined.push_back(standard[j].name);
    else if (estimate_of[j] < 0) applied.undetermined.push_back(standard[j].name);
  }
  return applied;
}

}  // namespace eomgen::identify
