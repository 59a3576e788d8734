#include "emit/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "emit/escape.hpp"
#include "emit/derivation.hpp"
#include "emit/newton_euler_print.hpp"
#include "emit/expression_printer.hpp"
#include "emit/print.hpp"
#include "emit/template.hpp"
#include "eomgen/runtime.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "symbolic/structured.hpp"

#ifndef EOMGEN_VERSION
#define EOMGEN_VERSION "unknown"
#endif

namespace eomgen::emit {

/// The most characters of a name or a unit in a table's cell or a sketch's label, which cannot
/// break across lines.
constexpr std::size_t cell_characters = 40;

using GiNaC::ex;

// ---- Options -----------------------------------------------------------------------------------

std::vector<double> default_start(const model::Model& model) {
  std::vector<double> q0;
  const GiNaC::exmap values = model.defaults();
  for (const model::Joint& j : model.joints) {
    double q = model::traits(j.type).swing_start;
    if (j.limits.lower) q = std::max(q, model::evaluate(*j.limits.lower, values));
    if (j.limits.upper) q = std::min(q, model::evaluate(*j.limits.upper, values));
    q0.push_back(q);
  }
  return q0;
}

void check_report_options(const model::Model& model, const ReportOptions& options) {
  if (!options.q0.empty()) {
    if (options.q0.size() != static_cast<std::size_t>(model.dof()))
      throw UsageError("--q0", fmt::format("expected {} values (one per joint of {}), found {}", model.dof(), model.name,
                                           options.q0.size()));
    for (const double q : options.q0)
      if (!std::isfinite(q)) throw UsageError("--q0", fmt::format("expected finite numbers, found {}", q));
  }
  if (!std::isfinite(options.duration) || options.duration <= 0)
    throw UsageError("--duration", fmt::format("expected a positive number of seconds, found {}", options.duration));
  if (!std::isfinite(options.step) || options.step <= 0)
    throw UsageError("--step", fmt::format("expected a positive number of seconds, found {}", options.step));
  if (options.step > options.duration)
    throw UsageError("--step", fmt::format("{} s is longer than the duration, {} s", options.step,
                                           options.duration));
  if (options.duration / options.step > max_report_steps)
    throw UsageError("--step", fmt::format("{} s steps over {} s are more than {} steps", options.step,
                                           options.duration, max_report_steps));
}

model::Model without_friction(const model::Model& model) {
  model::Model out = model;
  for (model::Joint& j : out.joints) j.viscous = j.coulomb = 0;
  return out;
}

// ---- The emitted dynamics, evaluated ---------------------------------------------------------

EmittedDynamics::EmittedDynamics(const model::Model& model) : n_(model.dof()) {
  const std::string subject = "report: " + model.name;
  if (model.floating_base) throw EmitError(subject, "a floating base falls freely: the free swing is simulated for a fixed base only");
  if (n_ == 0) throw EmitError(subject, "expected at least one moving joint, found none");
  symbolic::StructuredEquations eq = symbolic::derive_structured(model);
  if (const std::optional<symbolic::Singularity> singular = symbolic::find_singularity(model, eq))
    throw EmitError(subject, "M is singular at the default parameters in " + escape::terminal(singular->text) + ": forward dynamics is not defined there");
  std::vector<GiNaC::symbol> tau_in;
  const std::vector<ir::Routine> routines = ir::header_routines(model, eq, tau_in);
  std::vector<GiNaC::symbol> symbols(eq.q.begin(), eq.q.end());
  symbols.insert(symbols.end(), eq.qd.begin(), eq.qd.end());
  symbols.insert(symbols.end(), tau_in.begin(), tau_in.end());
  inputs_.assign(3 * static_cast<std::size_t>(n_), 0.0);
  for (const model::Parameter& p : model.parameters) {
    symbols.push_back(p.symbol);
    inputs_.push_back(p.value);
  }
  for (const ir::Routine& r : routines) {
    if (r.name == "forward_dynamics") forward_ = std::make_unique<Evaluator>(r, symbols);
    if (r.name == "kinetic_energy") kinetic_ = std::make_unique<Evaluator>(r, symbols);
    if (r.name == "potential_energy") potential_ = std::make_unique<Evaluator>(r, symbols);
  }
  if (!forward_) throw EmitError(subject, "forward_dynamics is not emitted (a pivot of M's LDL^T is zero)");
  if (!kinetic_ || !potential_) throw std::logic_error("EmittedDynamics: the header has no energies");
}

double* EmittedDynamics::inputs(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  const auto n = static_cast<std::size_t>(n_);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    inputs_[k] = q[i];
    inputs_[n + k] = qd.size() ? qd[i] : 0.0;
    inputs_[2 * n + k] = tau.size() ? tau[i] : 0.0;
  }
  return inputs_.data();
}

Eigen::VectorXd EmittedDynamics::forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
  Eigen::VectorXd qdd(n_);
  forward_->evaluate(inputs(q, qd, tau), qdd.data());
  return qdd;
}

double EmittedDynamics::kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  double K = 0;
  kinetic_->evaluate(inputs(q, qd, {}), &K);
  return K;
}

double EmittedDynamics::potential_energy(const Eigen::VectorXd& q) {
  double P = 0;
  potential_->evaluate(inputs(q, {}, {}), &P);
  return P;
}

// ---- The free swing ----------------------------------------------------------------------------

FreeSwing simulate_free_swing(const model::Model& model, const ReportOptions& options) {
  check_report_options(model, options);
  const model::Model frictionless = without_friction(model);
  EmittedDynamics emitted(frictionless);
  const eomgen::Model<double> runtime = model::to_runtime(frictionless);
  eomgen::Data<double> data(runtime);
  const int n = model.dof();
  FreeSwing s;
  s.q0 = options.q0.empty() ? default_start(model) : options.q0;
  s.steps = std::max(1L, std::lround(options.duration / options.step));
  const double h = options.duration / static_cast<double>(s.steps);
  s.step = h;
  const long stride = std::max(1L, s.steps / 300);
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.q0.data(), n), qd = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  s.energy = emitted.kinetic_energy(q, qd) + emitted.potential_energy(q);
  const auto sample = [&](double t, double drift) {
    s.t.push_back(t);
    s.q.push_back(q);
    s.drift.push_back(drift);
  };
  sample(0, 0);
  const auto qdd_of = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) { return emitted.forward_dynamics(x, xd, tau); };
  for (long k = 0; k < s.steps; ++k) {
    const Eigen::VectorXd a1 = qdd_of(q, qd);
    const Eigen::VectorXd& reference = eomgen::aba(runtime, data, q, qd, tau);
    s.aba_difference = std::max(s.aba_difference, (a1 - reference).lpNorm<Eigen::Infinity>() /
                                                      std::max(1.0, reference.lpNorm<Eigen::Infinity>()));
    const Eigen::VectorXd v2 = qd + h / 2 * a1;
    const Eigen::VectorXd a2 = qdd_of(q + h / 2 * qd, v2);
    const Eigen::VectorXd v3 = qd + h / 2 * a2;
    const Eigen::VectorXd a3 = qdd_of(q + h / 2 * v2, v3);
    const Eigen::VectorXd v4 = qd + h * a3;
    const Eigen::VectorXd a4 = qdd_of(q + h * v3, v4);
    q += h / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    const double t = static_cast<double>(k + 1) * h;
    if (!q.allFinite() || !qd.allFinite())
      throw EmitError("report: " + model.name, fmt::format("the free swing's state is not finite at t = {:.4g} s", t));
    const double K = emitted.kinetic_energy(q, qd);
    const double drift = K + emitted.potential_energy(q) - s.energy;
    s.max_kinetic = std::max(s.max_kinetic, K);
    s.max_drift = std::max(s.max_drift, std::abs(drift));
    if ((k + 1) % stride == 0 || k + 1 == s.steps) sample(t, drift);
  }
  s.relative_drift = s.max_kinetic > 0 ? s.max_drift / s.max_kinetic : 0;
  return s;
}

// ---- The document ------------------------------------------------------------------------------

namespace {

/// x for LaTeX's math mode with at most `digits` significant digits: 0.5, -2.793, 10, 1500,
/// 1.5 \times 10^{-5}; written out where that takes fewer than `digits` digits before the point
/// and no more than four zeros after it (%g's rule), as a power of ten otherwise.
std::string tex_number(double x, int digits = 6) {
  if (!std::isfinite(x)) return std::isnan(x) ? "\\mathrm{NaN}" : x > 0 ? "\\infty" : "-\\infty";
  std::string s = model::shortest_decimal(x);
  if (s.size() > static_cast<std::size_t>(digits) + 2) s = fmt::format("{:.{}g}", x, digits);
  auto e = s.find('e');
  if (e == std::string::npos) return s;
  // shortest_decimal writes 10 as 1e+01 (its precision is the significant digits, 1): with as
  // many digits as the integer part needs, %g writes it out.
  const int exponent = std::stoi(s.substr(e + 1));
  if (exponent >= -4 && exponent < digits) {
    const int significant = static_cast<int>(std::count_if(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(e),
                                                           [](char c) { return c >= '0' && c <= '9'; }));
    s = fmt::format("{:.{}g}", x, std::max(significant, exponent + 1));
    e = s.find('e');
    if (e == std::string::npos) return s;
  }
  return s.substr(0, e) + " \\times 10^{" + std::to_string(std::stoi(s.substr(e + 1))) + "}";
}

/// tex_number() in running text: in math mode, where "\\times 10^{1}" is typeset.
std::string tex_text_number(double x, int digits = 6) { return "$" + tex_number(x, digits) + "$"; }

/// A value of the description as a table shows it: a number at most 6 digits long, or the
/// expression over the parameters.
std::string tex_value(const ex& e, const ExpressionPrinter& p) {
  const ex v = e.evalf();
  if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    return tex_number(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
  return p.print(e);
}

std::string tex_vector(const std::vector<std::string>& entries) {
  std::string out = "(";
  for (std::size_t k = 0; k < entries.size(); ++k) out += (k ? ",\\ " : "") + entries[k];
  return out + ")";
}

std::string tex_vec3(const model::Vec3& v, const ExpressionPrinter& p) {
  return tex_vector({tex_value(v(0, 0), p), tex_value(v(1, 0), p), tex_value(v(2, 0), p)});
}

std::string tex_numbers(const std::vector<double>& x, int digits = 4) {
  std::vector<std::string> entries;
  for (const double v : x) entries.push_back(tex_number(v, digits));
  return tex_vector(entries);
}

std::string joint_unit(const model::Joint& j) { return model::traits(j.type).unit; }

/// The units of the joint coordinates together, each once in the order of model::joint_types:
/// rad, m, or "rad, m" for a mix (rad without joints).
std::string coordinates_unit(const model::Model& model) {
  std::vector<std::string> units;
  for (const model::JointTypeTraits& t : model::joint_types) {
    const bool used = std::any_of(model.joints.begin(), model.joints.end(), [&](const model::Joint& j) { return j.type == t.type; });
    if (used && std::find(units.begin(), units.end(), t.unit) == units.end()) units.push_back(t.unit);
  }
  if (units.empty()) return model::joint_types[0].unit;
  std::string out = units[0];
  for (std::size_t k = 1; k < units.size(); ++k) out += ", " + units[k];
  return out;
}

/// A length on the page in cm, to a hundredth of a millimetre (never -0).
double page_cm(double x) {
  const double r = std::round(x * 1000) / 1000;
  return r == 0 ? 0.0 : r;
}

// ---- The robot: tables and sketch ----

std::string parameters_table(const model::Model& model, const ExpressionPrinter& p) {
  if (model.parameters.empty()) return "";
  std::string out = "The description's parameters, kept as symbols in the equations (their values are used in the tables, the "
                    "sketch and the free swing):\n\n\\begin{center}\\small\n\\fitwidth{\\begin{tabular}{lllp{8cm}}\n\\toprule\n"
                    "parameter & value & unit & meaning \\\\\n\\midrule\n";
  for (const model::Parameter& par : model.parameters)
    out += fmt::format("${}$ & ${}$ & {} & {} \\\\\n", p.print(par.symbol), tex_number(par.value), escape::latex_text(par.unit, cell_characters),
                       escape::latex_text(par.description));
  return out + "\\bottomrule\n\\end{tabular}}\n\\end{center}\n";
}

std::string joints_table(const model::Model& model, const ExpressionPrinter& p) {
  std::string out = "\\begin{center}\\small\n\\fitwidth{\\begin{tabular}{llllll}\n\\toprule\n"
                    "joint & type & axis in $\\{j_i\\}$ & parent & origin in parent (m) & limits \\\\\n\\midrule\n";
  for (const model::Joint& j : model.joints) {
    const unsigned o = model::traits(j.type).rotation ? 0 : 3;  // the axis: the screw's angular or linear part
    const std::string axis = tex_vector({tex_value(j.screw(o, 0), p), tex_value(j.screw(o + 1, 0), p), tex_value(j.screw(o + 2, 0), p)});
    std::string limits = "--";
    const std::string lower = j.limits.lower ? tex_value(*j.limits.lower, p) : "-\\infty";
    const std::string upper = j.limits.upper ? tex_value(*j.limits.upper, p) : "\\infty";
    if (j.limits.lower || j.limits.upper)
      limits = lower == "-" + upper ? fmt::format("$\\pm {}$ {}", upper, joint_unit(j)) : fmt::format("$[{}, {}]$ {}", lower, upper, joint_unit(j));
    const std::string parent = j.parent < 0 ? (model.floating_base ? "base (floating)" : "base")
                                            : escape::latex_text(model.joints[static_cast<std::size_t>(j.parent)].name, cell_characters);
    out += fmt::format("{} (${}$) & {} & ${}$ & {} & ${}$ & {} \\\\\n", escape::latex_text(j.name, cell_characters), p.print(j.q),
                       model::traits(j.type).name, axis, parent, tex_vec3(j.origin.p, p), limits);
  }
  return out + "\\bottomrule\n\\end{tabular}}\n\\end{center}\n";
}

std::string links_table(const model::Model& model, const ExpressionPrinter& p) {
  std::string out = "\\begin{center}\\small\n\\fitwidth{\\begin{tabular}{lllll}\n\\toprule\n"
                    "link & mass (kg) & centre of mass in $\\{j_i\\}$ (m) & $(I_{xx}, I_{yy}, I_{zz})$ (kg\\,m$^2$) & "
                    "$(I_{xy}, I_{xz}, I_{yz})$ \\\\\n\\midrule\n";
  const auto row = [&](const std::string& name, const model::Body& b) {
    const model::Mat3& I = b.inertia;
    out += fmt::format("{} & ${}$ & ${}$ & ${}$ & ${}$ \\\\\n", name, tex_value(b.mass, p), tex_vec3(b.com, p),
                       tex_vector({tex_value(I(0, 0), p), tex_value(I(1, 1), p), tex_value(I(2, 2), p)}),
                       tex_vector({tex_value(I(0, 1), p), tex_value(I(0, 2), p), tex_value(I(1, 2), p)}));
  };
  if (model.floating_base) row(model.base_name.empty() ? "base" : escape::latex_text(model.base_name, cell_characters), model.base);
  for (const model::Joint& j : model.joints) {
    row(escape::latex_text(j.link_name, cell_characters), j.link);
    for (std::size_t k = 0; k < j.attached.size(); ++k)
      row(fmt::format("{} (attached body {})", escape::latex_text(j.link_name, cell_characters), k + 1), j.attached[k]);
  }
  return out + "\\bottomrule\n\\end{tabular}}\n\\end{center}\n"
               "The inertia is about the centre of mass, in the axes of the joint frame $\\{j_i\\}$ of the joint that moves "
               "the link.\n";
}

/// The chain at one configuration, in {0}: the joints (points on their axes) and their axes, and
/// the tips.
struct ChainPose {
  std::vector<Eigen::Vector3d> joints, axes, tips;
};

/// From the runtime's forward kinematics: a tip frame at every joint frame's origin, beside the
/// model's own tips (a floating base at the origin of {0}).
ChainPose chain_pose(const model::Model& model, const std::vector<double>& q) {
  model::Model framed = model;
  for (int i = 0; i < model.dof(); ++i) framed.tips.push_back(model::Frame{"joint_frame", i, model::Pose{}});
  const eomgen::Model<double> runtime = model::to_runtime(framed);
  eomgen::Data<double> data(runtime);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(runtime.nq());
  if (model.floating_base) x[6] = 1;  // the identity quaternion
  for (int i = 0; i < model.dof(); ++i) x[runtime.q_offset() + i] = q[static_cast<std::size_t>(i)];
  const GiNaC::exmap values = model.defaults();
  ChainPose pose;
  const int tips = static_cast<int>(model.tips.size());
  for (int k = 0; k < tips; ++k) pose.tips.push_back(eomgen::tip_pose(runtime, data, x, k).p);
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const eomgen::Transform<double> T = eomgen::tip_pose(runtime, data, x, tips + i);
    Eigen::Matrix<double, 6, 1> S;
    for (unsigned k = 0; k < 6; ++k) S[k] = model::evaluate(j.screw(k, 0), values);
    const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
    // A rotation where its axis passes closest to {j_i}'s origin (w x v, |w| = 1: a DH frame or
    // a product-of-exponentials home need not lie on the axis); a translation at the origin.
    const bool rotation = model::traits(j.type).rotation;
    pose.joints.push_back(rotation ? Eigen::Vector3d(T.p + T.R * w.cross(v)) : T.p);
    pose.axes.push_back(T.R * (rotation ? w : v).normalized());
  }
  return pose;
}

/// How the sketch maps {0} to the page: onto a coordinate plane the chain lies in, or an
/// isometric view (x to the lower left, y to the lower right, z up).
struct Projection {
  bool isometric = true;
  int u = 0, v = 2;  // the plane's horizontal and vertical axes
  std::string text;  // for the caption
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const {
    if (!isometric) return {p[u], p[v]};
    const double c = std::sqrt(3.0) / 2;
    return {(p.y() - p.x()) * c, p.z() - (p.x() + p.y()) / 2};
  }
};

Projection choose_projection(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& gravity) {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // the base's origin included
  for (const Eigen::Vector3d& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3d extent = hi - lo;
  const double largest = extent.maxCoeff();
  static const char* names = "xyz";
  // The flattest axis: the normal of the plane the chain lies in, if it is flat.
  int normal = 0;
  for (int a = 1; a < 3; ++a)
    if (extent[a] < extent[normal] || (extent[a] == extent[normal] && std::abs(gravity[a]) < std::abs(gravity[normal]))) normal = a;
  Projection out;
  if (extent[normal] > 1e-9 * largest && largest > 0) {
    out.text = "an isometric view ($z$ up)";
    return out;
  }
  out.isometric = false;
  const int a = (normal + 1) % 3, b = (normal + 2) % 3;
  const int first = std::min(a, b), second = std::max(a, b);
  // Gravity down the page where it lies in the plane; the later axis up otherwise.
  out.v = std::abs(gravity[first]) > std::abs(gravity[second]) ? first : second;
  out.u = out.v == first ? second : first;
  out.text = fmt::format("the ${}$-${}$ plane, in which the chain lies", names[out.u], names[out.v]);
  return out;
}

/// The TikZ picture of the chain at q0 (black) and at q = 0 (grey, when q0 is not 0).
std::string sketch(const model::Model& model, const std::vector<double>& q0, std::string& caption) {
  const int n = model.dof();
  const ChainPose at_q0 = chain_pose(model, q0);
  const bool moved = std::any_of(q0.begin(), q0.end(), [](double x) { return x != 0; });
  const ChainPose at_zero = moved ? chain_pose(model, std::vector<double>(q0.size(), 0.0)) : at_q0;
  std::vector<Eigen::Vector3d> points;
  for (const ChainPose* c : {&at_q0, &at_zero}) {
    points.insert(points.end(), c->joints.begin(), c->joints.end());
    points.insert(points.end(), c->tips.begin(), c->tips.end());
  }
  const Eigen::Vector3d gravity = model::evaluate_vec3(model.gravity, model.defaults());
  const Projection project = choose_projection(points, gravity);
  double reach = 0;
  for (const Eigen::Vector3d& p : points) reach = std::max(reach, p.norm());
  if (reach == 0) reach = 1;
  const double arrow = 0.25 * reach;  // the axes' and the joint axes' length, in m
  // The page's scale: the drawing (with the base's axes) within 12 cm x 8 cm.
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  const auto extend = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d x = project(p);
    lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  };
  for (const Eigen::Vector3d& p : points) extend(p);
  for (int a = 0; a < 3; ++a) extend(arrow * Eigen::Vector3d::Unit(a));
  const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-9 * reach);
  const double scale = std::min(11.0 / size.x(), 7.0 / size.y());
  const auto at = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d x = scale * project(p);
    return fmt::format("({:.3f},{:.3f})", page_cm(x.x()), page_cm(x.y()));
  };
  const Eigen::Vector3d base = Eigen::Vector3d::Zero();
  std::ostringstream out;
  out << "\\begin{tikzpicture}[>=stealth,\n"
         "  link/.style={line width=1.2pt},\n"
         "  joint/.style={circle, draw, fill=white, line width=0.8pt, inner sep=0pt, minimum size=2.4mm},\n"
         "  slider/.style={rectangle, draw, fill=white, line width=0.8pt, inner sep=0pt, minimum size=2.4mm},\n"
         "  tag/.style={font=\\scriptsize, inner sep=1pt}]\n";
  // The axes of {0} at the base.
  static const char* names = "xyz";
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = arrow * Eigen::Vector3d::Unit(a);
    if ((project(e) * scale).norm() < 0.05) continue;  // the plane's normal
    out << fmt::format("  \\draw[->, gray] {} -- {} node[tag, pos=1.08] {{${}_0$}};\n", at(base), at(e), names[a]);
  }
  // The chain: the links from the parent's joint origin, then the tips.
  const auto chain = [&](const ChainPose& c, const std::string& style) {
    for (int i = 0; i < n; ++i) {
      const int parent = model.joints[static_cast<std::size_t>(i)].parent;
      out << fmt::format("  \\draw[{}] {} -- {};\n", style, at(parent < 0 ? base : c.joints[static_cast<std::size_t>(parent)]),
                         at(c.joints[static_cast<std::size_t>(i)]));
    }
    for (std::size_t k = 0; k < model.tips.size(); ++k) {
      const int link = model.tips[k].link;
      out << fmt::format("  \\draw[{}] {} -- {};\n", style, at(link < 0 ? base : c.joints[static_cast<std::size_t>(link)]),
                         at(c.tips[k]));
    }
  };
  if (moved) {
    chain(at_zero, "link, gray!45, dashed");
    for (int i = 0; i < n; ++i)
      out << fmt::format("  \\node[joint, draw=gray!45, minimum size=1.6mm] at {} {{}};\n", at(at_zero.joints[static_cast<std::size_t>(i)]));
  }
  out << fmt::format("  \\fill[gray!60] {} ++(-0.25,-0.12) rectangle ++(0.5,0.12);\n", at(base));
  chain(at_q0, "link");
  // The joints' axes, short arrows from their origins (a dot where the axis points out of the page).
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = at_q0.joints[static_cast<std::size_t>(i)];
    const Eigen::Vector3d tip = p + 0.6 * arrow * at_q0.axes[static_cast<std::size_t>(i)];
    if ((scale * (project(tip) - project(p))).norm() > 0.05) out << fmt::format("  \\draw[->, blue!70!black] {} -- {};\n", at(p), at(tip));
  }
  // A label beside a point of the page, away from the lines that leave it (to `neighbours`).
  const auto page = [&](const Eigen::Vector3d& x) -> Eigen::Vector2d { return scale * project(x); };
  const auto label = [&](const Eigen::Vector2d& point, const std::vector<Eigen::Vector2d>& neighbours, const std::string& text) {
    Eigen::Vector2d pull = Eigen::Vector2d::Zero(), along = Eigen::Vector2d::UnitX();
    for (const Eigen::Vector2d& x : neighbours)
      if ((x - point).norm() > 0.2) pull += (x - point).normalized(), along = (x - point).normalized();
    Eigen::Vector2d away = -pull;
    if (away.norm() < 0.3) away = Eigen::Vector2d(-along.y(), along.x()) * (along.x() < 0 ? -1.0 : 1.0);  // beside a straight line, above it
    away.normalize();
    const double angle = std::atan2(away.y(), away.x()) * 180 / std::acos(-1.0);
    const Eigen::Vector2d at_label = point + 0.18 * away;
    out << fmt::format("  \\node[tag, anchor={:.0f}] at ({:.3f},{:.3f}) {{{}}};\n", std::fmod(angle + 360 + 180, 360.0),
                       page_cm(at_label.x()), page_cm(at_label.y()), text);
  };
  // The joints (a dot where the axis points out of the page); joints at one point (a wrist)
  // share a label.
  std::vector<bool> labelled(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Eigen::Vector3d& p = at_q0.joints[ui];
    const bool rotation = model::traits(model.joints[ui].type).rotation;  // a circle; a square for a translation
    const Eigen::Vector3d tip = p + 0.6 * arrow * at_q0.axes[ui];
    out << fmt::format("  \\node[{}] at {} {{}};\n", rotation ? "joint" : "slider", at(p));
    if ((page(tip) - page(p)).norm() <= 0.05) out << fmt::format("  \\fill {} circle (0.35mm);\n", at(p));
  }
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (labelled[ui]) continue;
    const Eigen::Vector2d p = page(at_q0.joints[ui]);
    std::string names_here;
    std::vector<Eigen::Vector2d> neighbours;
    for (int k = i; k < n; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      if ((page(at_q0.joints[uk]) - p).norm() > 0.2) continue;
      labelled[uk] = true;
      names_here += (names_here.empty() ? "" : ", ") + escape::latex_text(model.joints[uk].name, cell_characters);
      const int parent = model.joints[uk].parent;
      neighbours.push_back(page(parent < 0 ? base : at_q0.joints[static_cast<std::size_t>(parent)]));
      neighbours.push_back(page(at_q0.joints[uk] + 0.6 * arrow * at_q0.axes[uk]));
      for (int c = 0; c < n; ++c)
        if (model.joints[static_cast<std::size_t>(c)].parent == k) neighbours.push_back(page(at_q0.joints[static_cast<std::size_t>(c)]));
      for (std::size_t t = 0; t < model.tips.size(); ++t)
        if (model.tips[t].link == k) neighbours.push_back(page(at_q0.tips[t]));
    }
    label(p, neighbours, names_here);
  }
  for (std::size_t k = 0; k < model.tips.size(); ++k) {
    const model::Text name = model.tips[k].name.empty() ? "tip" : model.tips[k].name;
    const int link = model.tips[k].link;
    out << fmt::format("  \\fill {} circle (0.6mm);\n", at(at_q0.tips[k]));
    label(page(at_q0.tips[k]), {page(link < 0 ? base : at_q0.joints[static_cast<std::size_t>(link)])}, escape::latex_text(name, cell_characters));
  }
  // Gravity, beside the drawing.
  const Eigen::Vector3d g_unit = gravity.norm() > 0 ? Eigen::Vector3d(gravity.normalized()) : Eigen::Vector3d::Zero();
  const Eigen::Vector2d g_page = project(g_unit);
  std::string gravity_text;
  if (g_page.norm() > 0.05) {
    const Eigen::Vector2d start(scale * hi.x() + 2.2, scale * hi.y());
    const Eigen::Vector2d end = start + 1.0 * g_page.normalized();
    out << fmt::format("  \\draw[->, line width=0.8pt] ({:.3f},{:.3f}) -- ({:.3f},{:.3f}) node[tag, right] {{$\\mathbf{{g}}$}};\n",
                       start.x(), start.y(), end.x(), end.y());
  } else if (gravity.norm() > 0) {
    gravity_text = " Gravity points straight out of the page.";
  }
  out << "\\end{tikzpicture}\n";
  caption = fmt::format("The chain at $\\mathbf{{q}}_0 = {}$ ({}){}, drawn from the runtime's forward kinematics in {}: circles are "
                        "the joints on their axes (squares prismatic joints), lines the links from joint to joint, blue arrows the "
                        "joints' axes (a dot in the circle: an axis out of the page), the grey axes those of the base "
                        "frame $\\{{0\\}}$ and the arrow $\\mathbf{{g}}$ gravity.{}",
                        tex_numbers(q0), coordinates_unit(model),
                        moved ? ", and at $\\mathbf{q} = \\mathbf{0}$ (grey, dashed)" : "", project.text, gravity_text);
  return out.str();
}

std::string robot_section(const model::Model& model, const std::vector<double>& q0) {
  const ExpressionPrinter p(model, Style::latex);
  std::ostringstream out;
  const int n = model.dof();
  std::string tips;
  for (std::size_t k = 0; k < model.tips.size(); ++k)
    tips += (k ? ", " : "") + escape::latex_text(model.tips[k].name.empty() ? "tip" : model.tips[k].name, cell_characters) + " on " +
            escape::latex_text(model.link_name(model.tips[k].link), cell_characters);
  out << fmt::format("{} has {} joint{} on a {} base, gravity $\\mathbf{{g}} = {}$ in the base frame $\\{{0\\}}$ (m/s$^2$), and the "
                     "tip frame{} {}. Each joint $i$ has a frame $\\{{j_i\\}}$ fixed in the link it moves; its origin is given in "
                     "the parent joint's frame at $\\mathbf{{q}} = \\mathbf{{0}}$.\n\n",
                     escape::latex_text(model.name), n, n == 1 ? "" : "s", model.floating_base ? "floating" : "fixed",
                     tex_vec3(model.gravity, p), model.tips.size() == 1 ? "" : "s", tips);
  out << parameters_table(model, p);
  out << "\\subsection*{Joints}\n" << joints_table(model, p);
  out << "\\subsection*{Links}\n" << links_table(model, p);
  std::string caption;
  const std::string picture = sketch(model, q0, caption);
  out << "Figure~\\ref{fig:sketch} sketches the chain.\n"
      << "\\begin{figure}[htbp]\n\\centering\n" << picture << "\\caption{" << caption << "}\n\\label{fig:sketch}\n\\end{figure}\n";
  return out.str();
}

// ---- The equations ----

std::string equations_section(const model::Model& model, const ReportOptions& options) {
  PrintOptions print_options;
  print_options.format = Format::latex;
  print_options.only = {Quantity::M, Quantity::c, Quantity::C, Quantity::g, Quantity::tau};
  print_options.progress = options.progress;
  print_options.latex_heading = "subsubsection*";
  const bool closed = model.dof() <= symbolic::closed_form_max_dof && !model.floating_base;
  std::ostringstream out;
  if (!closed) {
    out << fmt::format("With {} joints{} the closed form grows too large to read, so the equations are given in the structured "
                       "form, as \\texttt{{eomgen print}} gives them above {} joints: the intermediate quantities $t_k$ (and the "
                       "sines $s_i$ and cosines $c_i$ of the coordinates), each computed once from earlier ones, then $\\mathbf{{M}}$, "
                       "$\\mathbf{{c}}$, $\\mathbf{{C}}$, $\\mathbf{{g}}$ and $\\boldsymbol{{\\tau}}$ over them. Substituting the $t_k$ "
                       "back gives the closed form.\n",
                       model.dof(), model.floating_base ? " and a floating base" : "", symbolic::closed_form_max_dof);
    print_options.structured = true;
    out << print_structured(model, print_options);
    return out.str();
  }
  const symbolic::Equations eq = symbolic::derive_closed_form(model, false, options.progress);
  out << "\\subsection{The derivation step by step}\n"
         "From the Lagrangian $\\mathcal{L} = \\mathcal{K} - \\mathcal{P}$, Lagrange's equations "
         "$\\tau_i = \\frac{d}{dt} \\frac{\\partial \\mathcal{L}}{\\partial \\dot{q}_i} - \\frac{\\partial \\mathcal{L}}{\\partial q_i}$.\n";
  out << print_derivation(model, eq, print_options);
  out << newton_euler_latex_section(model, options.progress);
  out << "\\subsection{The equations of motion}\n";
  out << print_equations(model, eq, print_options);
  return out.str();
}

// ---- The free swing ----

std::string plot_coordinates(const FreeSwing& s, const std::function<double(std::size_t)>& y) {
  std::string out;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    out += fmt::format("({:.5g},{:.6g})", s.t[k], y(k));
    out += (k + 1) % 6 == 0 ? "\n" : " ";
  }
  return out;
}

std::string swing_section(const model::Model& model, const ReportOptions& options) {
  if (model.floating_base)
    return "Not simulated: a floating base falls freely under gravity, and the report simulates fixed-base models only.\n";
  std::optional<FreeSwing> swing;
  try {
    swing = simulate_free_swing(model, options);
  } catch (const EmitError& e) {
    return "Not simulated: " + escape::latex_text(e.what()) + ".\n";
  }
  const FreeSwing& s = *swing;
  const ExpressionPrinter p(model, Style::latex);
  const int n = model.dof();
  std::ostringstream out;
  out << fmt::format("% eomgen: relative energy drift {:.3e}, ABA difference {:.3e}\n", s.relative_drift, s.aba_difference);
  out << fmt::format(
      "The robot is let go at rest from $\\mathbf{{q}}_0 = {}$ ({}) with no joint torques, $\\boldsymbol{{\\tau}} = \\mathbf{{0}}$, "
      "for {} s under gravity{}. The equations are integrated by the classical fourth-order Runge-Kutta method with a fixed step "
      "of {} s ({} steps), using the header's own \\texttt{{forward\\_dynamics}} (the routine \\texttt{{eomgen generate}} emits, "
      "evaluated with doubles), which at the start of every step agreed with the runtime's articulated-body algorithm to a "
      "relative ${}$. Joint limits are not enforced.\n\n",
      tex_numbers(s.q0), options.q0.empty() ? "the default: 0.5 rad on each revolute joint, 0 on each prismatic one, within the limits"
                                            : coordinates_unit(model),
      tex_text_number(options.duration), model.has_friction() ? "; the description's friction is left out, so that the total energy is conserved" : "",
      tex_text_number(s.step), s.steps, tex_number(s.aba_difference, 2));
  // The text, then one figure: the joint coordinates above the energy's drift.
  out << fmt::format("The total energy $E = \\mathcal{{K}} + \\mathcal{{P}}$ (the header's \\texttt{{kinetic\\_energy}} and "
                     "\\texttt{{potential\\_energy}}) starts at $E(0) = {}$ J. With no torque and no friction it is conserved, so its "
                     "drift $E(t) - E(0)$ is the integration's error: at most ${}$ J, ",
                     tex_number(s.energy, 6), tex_number(s.max_drift, 2));
  if (s.max_kinetic > 0)
    out << fmt::format("a relative drift of ${}$ of the largest kinetic energy of the swing (${}$ J).", tex_number(s.relative_drift, 2),
                       tex_number(s.max_kinetic, 4));
  else
    out << "and the robot does not move: $\\mathbf{q}_0$ is an equilibrium.";
  out << " Figure~\\ref{fig:swing} shows the swing.\n";
  // Colours apart for up to eight joints, dashed for the next eight.
  const std::string colours = "blue, red, green!55!black, orange, violet, cyan!70!black, black, brown";
  std::string cycle;
  for (const char* dash : {"solid", "dashed"}) {
    std::stringstream list(colours);
    std::string colour;
    while (std::getline(list, colour, ',')) cycle += fmt::format("{{{}, {}}},", colour.substr(colour.find_first_not_of(' ')), dash);
  }
  cycle.pop_back();
  out << "\\begin{figure}[htbp]\n\\centering\n\\begin{tikzpicture}\n\\begin{axis}[width=0.92\\linewidth, height=6.5cm, "
      << fmt::format("ylabel={{joint coordinates ({})}}, ", coordinates_unit(model))
      << "xmin=0, xmax=" << model::shortest_decimal(options.duration)
      << ", grid=major, no markers, cycle list={" << cycle << "}, legend style={at={(0.5,-0.12)}, anchor=north, legend columns="
      << std::min(n, 8) << ", font=\\small}, every axis plot/.append style={thick}]\n";
  for (int i = 0; i < n; ++i) {
    out << "\\addplot coordinates {\n" << plot_coordinates(s, [&](std::size_t k) { return s.q[k][i]; }) << "};\n";
    out << "\\addlegendentry{$" << p.print(model.joints[static_cast<std::size_t>(i)].q) << "$}\n";
  }
  out << "\\end{axis}\n\\end{tikzpicture}\n\n\\medskip\n";
  const bool flat = s.max_drift == 0;
  out << "\\begin{tikzpicture}\n\\begin{axis}[width=0.92\\linewidth, height=5cm, xlabel={$t$ (s)}, "
         "ylabel={$E(t) - E(0)$ (J)}, xmin=0, xmax="
      << model::shortest_decimal(options.duration) << (flat ? ", ymin=-1, ymax=1" : "")
      << ", grid=major, no markers, every axis plot/.append style={thick, blue}]\n";
  out << "\\addplot coordinates {\n" << plot_coordinates(s, [&](std::size_t k) { return s.drift[k]; }) << "};\n";
  out << "\\end{axis}\n\\end{tikzpicture}\n\\caption{The free swing from $\\mathbf{q}_0$ at rest: the joint coordinates (top) and "
         "the drift of the total energy, $E(t) - E(0)$, the integration's error (bottom).}\n\\label{fig:swing}\n\\end{figure}\n";
  return out.str();
}

std::string command_line(const ReportOptions& options) {
  std::string out = "eomgen report " + options.source;
  for (const std::string& a : options.arguments) out += " " + a;
  return out;
}

}  // namespace

std::string report_latex(const model::Model& model, const ReportOptions& options) {
  check_report_options(model, options);
  if (model.dof() == 0) throw EmitError("report: " + model.name, "expected at least one moving joint, found none");
  // The report's sketch, free swing and tables are per joint, each its own coordinate.
  if (model.coupled())
    throw EmitError("report: " + model.name, "has coupled joints (mimic); the report is written for robots whose joints are "
                                             "independent (load it with its mimic joints independent)");
  const std::vector<double> q0 = options.q0.empty() ? default_start(model) : options.q0;
  if (options.progress) options.progress("the description");
  const std::string robot = robot_section(model, q0);
  if (options.progress) options.progress("the equations");
  const std::string equations = equations_section(model, options);
  if (options.progress) options.progress("the free swing");
  std::string swing = swing_section(model, options);
  std::string introduction =
      (model.description.empty() ? "" : escape::latex_text(model.description) + "\n\n") +
      "This report derives the equations of motion of the robot from its Lagrangian, "
      "$\\boldsymbol{\\tau} = \\mathbf{M}(\\mathbf{q})\\ddot{\\mathbf{q}} + \\mathbf{c}(\\mathbf{q}, \\dot{\\mathbf{q}}) + "
      "\\mathbf{g}(\\mathbf{q})$" +
      (model.has_friction() ? " (plus friction)" : "") +
      ", and checks them numerically by a free swing. SI units throughout (m, kg, s, rad).";
  std::string equations_body = equations, robot_body = robot;
  for (std::string* s : {&robot_body, &equations_body, &swing, &introduction})
    while (!s->empty() && s->back() == '\n') s->pop_back();
  return render("report.tex", embedded_template("report.tex"),
                {{"name", model.name},
                 {"title", escape::latex_text(model.name) + ": equations of motion"},
                 {"subtitle", "Made by eomgen " EOMGEN_VERSION " with \\texttt{" + escape::latex_text(command_line(options)) + "}"},
                 {"introduction", introduction},
                 {"robot", robot_body},
                 {"equations", equations_body},
                 {"swing", swing}});
}

}  // namespace eomgen::emit
