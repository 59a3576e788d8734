#include "emit/report.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <filesystem>
#include <sstream>

#include "emit/escape.hpp"
#include "emit/derivation.hpp"
#include "emit/newton_euler_print.hpp"
#include "emit/expression_printer.hpp"
#include "emit/json.hpp"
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

void check_report_text(const ReportOptions& options) {
  for (const auto& [option, text] : {std::pair{"--title", &options.title}, std::pair{"--author", &options.author},
                                     std::pair{"--course", &options.course}, std::pair{"--date", &options.date}}) {
    for (const char c : *text)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        throw UsageError(option, c == '\n' || c == '\r' ? "expected one line of text, found a line break"
                                                         : "expected text, found a control character");
    if (text->size() > max_title_characters)
      throw UsageError(option, fmt::format("expected at most {} characters, found {}", max_title_characters, text->size()));
  }
  if (options.title_given && options.title.find_first_not_of(' ') == std::string::npos)
    throw UsageError("--title", "expected a title, found nothing (leave --title out for the robot's name)");
}

void check_report_options(const model::Model& model, const ReportOptions& options) {
  check_report_text(options);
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

FreeSwing simulate_free_swing(const model::Model& model, const ReportOptions& options, long samples) {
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
  const long stride = std::max(1L, s.steps / std::max(1L, samples));
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.q0.data(), n), qd = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  // The limits at the defaults; a joint whose start lies outside them is not stopped by them.
  const GiNaC::exmap values = model.defaults();
  std::vector<double> lower(static_cast<std::size_t>(n), -INFINITY), upper(static_cast<std::size_t>(n), INFINITY);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const model::Joint& j = model.joints[ui];
    if (j.limits.lower) lower[ui] = model::evaluate(*j.limits.lower, values);
    if (j.limits.upper) upper[ui] = model::evaluate(*j.limits.upper, values);
    if (q[i] < lower[ui] || q[i] > upper[ui]) {
      s.outside_at_start.push_back(i);
      lower[ui] = -INFINITY, upper[ui] = INFINITY;
    }
  }
  const double K0 = emitted.kinetic_energy(q, qd), P0 = emitted.potential_energy(q);
  s.energy = K0 + P0;
  const auto sample = [&](double t, double K, double P) {
    s.t.push_back(t);
    s.q.push_back(q);
    s.kinetic.push_back(K);
    s.potential.push_back(P);
    s.drift.push_back(K + P - s.energy);
  };
  sample(0, K0, P0);
  const auto qdd_of = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) { return emitted.forward_dynamics(x, xd, tau); };
  // One RK4 step of length dt from (x, xd), a1 the acceleration there.
  const auto rk4 = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd, const Eigen::VectorXd& a1, double dt,
                       Eigen::VectorXd& x_out, Eigen::VectorXd& xd_out) {
    const Eigen::VectorXd v2 = xd + dt / 2 * a1;
    const Eigen::VectorXd a2 = qdd_of(x + dt / 2 * xd, v2);
    const Eigen::VectorXd v3 = xd + dt / 2 * a2;
    const Eigen::VectorXd a3 = qdd_of(x + dt / 2 * v2, v3);
    const Eigen::VectorXd v4 = xd + dt * a3;
    const Eigen::VectorXd a4 = qdd_of(x + dt * v3, v4);
    x_out = x + dt / 6 * (xd + 2 * v2 + 2 * v3 + v4);
    xd_out = xd + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  };
  // The first joint past a limit in x, or -1.
  const auto past = [&](const Eigen::VectorXd& x) {
    for (int i = 0; i < n; ++i)
      if (x[i] < lower[static_cast<std::size_t>(i)] || x[i] > upper[static_cast<std::size_t>(i)]) return i;
    return -1;
  };
  for (long k = 0; k < s.steps; ++k) {
    const Eigen::VectorXd a1 = qdd_of(q, qd);
    const Eigen::VectorXd& reference = eomgen::aba(runtime, data, q, qd, tau);
    s.aba_difference = std::max(s.aba_difference, (a1 - reference).lpNorm<Eigen::Infinity>() /
                                                      std::max(1.0, reference.lpNorm<Eigen::Infinity>()));
    Eigen::VectorXd q_next, qd_next;
    rk4(q, qd, a1, h, q_next, qd_next);
    double t = static_cast<double>(k + 1) * h;
    bool stop = false;
    if (q_next.allFinite() && past(q_next) >= 0) {
      // Bisect the step for the moment the first joint reaches its limit.
      double inside = 0, outside = 1;
      while ((outside - inside) > 1e-9) {
        const double mid = (inside + outside) / 2;
        Eigen::VectorXd x, xd;
        rk4(q, qd, a1, mid * h, x, xd);
        (past(x) >= 0 ? outside : inside) = mid;
      }
      rk4(q, qd, a1, outside * h, q_next, qd_next);
      const int i = past(q_next);
      const auto ui = static_cast<std::size_t>(i);
      s.limit_joint = i;
      s.limit_upper = q_next[i] > upper[ui];
      s.limit_value = s.limit_upper ? upper[ui] : lower[ui];
      t = (static_cast<double>(k) + outside) * h;
      s.limit_time = t;
      stop = true;
    }
    q = q_next, qd = qd_next;
    if (!q.allFinite() || !qd.allFinite())
      throw EmitError("report: " + model.name, fmt::format("the free swing's state is not finite at t = {:.4g} s", t));
    const double K = emitted.kinetic_energy(q, qd), P = emitted.potential_energy(q);
    const double drift = K + P - s.energy;
    s.max_kinetic = std::max(s.max_kinetic, K);
    s.max_drift = std::max(s.max_drift, std::abs(drift));
    if (stop || (k + 1) % stride == 0 || k + 1 == s.steps) sample(t, K, P);
    if (stop) break;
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

}  // namespace

std::string unit_math(const std::string& unit) { return escape::latex_unit_math(model::Text(unit), cell_characters); }

namespace {

/// unit_math() in running text or a table's cell: in math mode where it parses, as text otherwise.
std::string tex_unit(const model::Text& unit) {
  if (unit.empty()) return "";
  const std::string math = escape::latex_unit_math(unit, cell_characters);
  return math.empty() ? escape::latex_text(unit, cell_characters) : "$" + math + "$";
}

std::string joint_unit(const model::Joint& j) { return tex_unit(model::traits(j.type).unit); }

/// The units of the joint coordinates together, each once in the order of model::joint_types:
/// rad, m, or "rad, m" for a mix (rad without joints).
std::string coordinates_unit(const model::Model& model) {
  std::vector<std::string> units;
  for (const model::JointTypeTraits& t : model::joint_types) {
    const bool used = std::any_of(model.joints.begin(), model.joints.end(), [&](const model::Joint& j) { return j.type == t.type; });
    if (used && std::find(units.begin(), units.end(), t.unit) == units.end()) units.push_back(t.unit);
  }
  if (units.empty()) units.push_back(model::joint_types[0].unit);
  std::string out = tex_unit(units[0]);
  for (std::size_t k = 1; k < units.size(); ++k) out += ", " + tex_unit(units[k]);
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
    out += fmt::format("${}$ & ${}$ & {} & {} \\\\\n", p.print(par.symbol), tex_number(par.value), tex_unit(par.unit),
                       escape::latex_text(par.description));
  return out + "\\bottomrule\n\\end{tabular}}\n\\end{center}\n";
}

/// An angle (a DH row's, a revolute joint's limit): a multiple of pi with a denominator up to 36 as such (\frac{\pi}{2}), a
/// number otherwise, or the expression over the parameters.
std::string tex_angle(const ex& e, const ExpressionPrinter& p) {
  const ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return p.print(e);
  const double x = GiNaC::ex_to<GiNaC::numeric>(v).to_double(), pi = std::acos(-1.0);
  if (x == 0) return "0";
  for (int den = 1; den <= 36; ++den) {
    const double num = x / pi * den;
    if (std::abs(num - std::round(num)) > 1e-12 * std::max(1.0, std::abs(num))) continue;
    const long k = std::lround(num);
    const std::string sign = k < 0 ? "-" : "", top = std::abs(k) == 1 ? "\\pi" : std::to_string(std::abs(k)) + "\\pi";
    return den == 1 ? sign + top : sign + "\\frac{" + top + "}{" + std::to_string(den) + "}";
  }
  return tex_number(x);
}

std::string joints_table(const model::Model& model, const ExpressionPrinter& p) {
  std::string out = "\\begin{center}\\small\n\\fitwidth{\\begin{tabular}{llllll}\n\\toprule\n"
                    "joint & type & axis in $\\{j_i\\}$ & parent & origin in parent ($\\mathrm{m}$) & limits \\\\\n\\midrule\n";
  for (const model::Joint& j : model.joints) {
    const unsigned o = model::traits(j.type).rotation ? 0 : 3;  // the axis: the screw's angular or linear part
    const std::string axis = tex_vector({tex_value(j.screw(o, 0), p), tex_value(j.screw(o + 1, 0), p), tex_value(j.screw(o + 2, 0), p)});
    std::string limits = "--";
    const auto limit = [&](const ex& x) { return model::traits(j.type).rotation ? tex_angle(x, p) : tex_value(x, p); };
    const std::string lower = j.limits.lower ? limit(*j.limits.lower) : "-\\infty";
    const std::string upper = j.limits.upper ? limit(*j.limits.upper) : "\\infty";
    if (j.limits.lower || j.limits.upper)
      limits = lower == "-" + upper ? fmt::format("$\\pm {}$ {}", upper, joint_unit(j)) : fmt::format("$[{}, {}]$ {}", lower, upper, joint_unit(j));
    const std::string parent = j.parent < 0 ? (model.floating_base ? "base (floating)" : "base")
                                            : escape::latex_text(model.joints[static_cast<std::size_t>(j.parent)].name, cell_characters);
    out += fmt::format("{} (${}$) & {} & ${}$ & {} & ${}$ & {} \\\\\n", escape::latex_text(j.name, cell_characters), p.print(j.q),
                       model::traits(j.type).name, axis, parent, tex_vec3(j.origin.p, p), limits);
  }
  return out + "\\bottomrule\n\\end{tabular}}\n\\end{center}\n";
}

/// The Denavit-Hartenberg table of a description in the DH form: a, alpha, d, theta per joint,
/// the joint's coordinate in theta (revolute) or d (prismatic), its offset with it.
std::string dh_table(const model::Model& model, const ExpressionPrinter& p) {
  const bool dh = !model.joints.empty() && std::all_of(model.joints.begin(), model.joints.end(), [](const model::Joint& j) { return j.dh.has_value(); });
  if (!dh) return "";
  const bool modified = model.joints[0].dh->modified;
  std::string out = "\\subsection*{Denavit--Hartenberg parameters}\n";
  out += modified ? "The description gives the joints in Craig's modified convention: "
                    "${}^{i-1}\\mathbf{T}_{i} = \\mathrm{Rot}_x(\\alpha_{i-1})\\,\\mathrm{Trans}_x(a_{i-1})\\,\\mathrm{Rot}_z(\\theta_i)\\,"
                    "\\mathrm{Trans}_z(d_i)$, each joint moving about its own $z_i$.\n"
                  : "The description gives the joints in the standard convention: "
                    "${}^{i-1}\\mathbf{T}_{i} = \\mathrm{Rot}_z(\\theta_i)\\,\\mathrm{Trans}_z(d_i)\\,\\mathrm{Trans}_x(a_i)\\,"
                    "\\mathrm{Rot}_x(\\alpha_i)$, joint $i$ moving about $z_{i-1}$.\n";
  const std::string a_head = modified ? "$a_{i-1}$" : "$a_i$", alpha_head = modified ? "$\\alpha_{i-1}$" : "$\\alpha_i$";
  out += "\\begin{center}\\small\n\\fitwidth{\\begin{tabular}{rlllll}\n\\toprule\n$i$ & joint & " + a_head + " ($\\mathrm{m}$) & " +
         alpha_head + " ($\\mathrm{rad}$) & $d_i$ ($\\mathrm{m}$) & $\\theta_i$ ($\\mathrm{rad}$) \\\\\n\\midrule\n";
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const model::Joint& j = model.joints[i];
    const model::DhRow& r = *j.dh;
    const bool rotation = model::traits(j.type).rotation;
    // The coordinate where it enters, the constant part beside it.
    const auto with_coordinate = [&](const ex& constant, bool angle) {
      const ex c = constant + r.offset;
      const std::string q = p.print(j.q);
      const std::string rest = angle ? tex_angle(c, p) : tex_value(c, p);
      if (rest == "0") return q;
      return rest[0] == '-' ? q + " - " + rest.substr(1) : q + " + " + rest;
    };
    const std::string theta = rotation ? with_coordinate(r.theta, true) : tex_angle(r.theta, p);
    const std::string d = rotation ? tex_value(r.d, p) : with_coordinate(r.d, false);
    out += fmt::format("{} & {} & ${}$ & ${}$ & ${}$ & ${}$ \\\\\n", i + 1, escape::latex_text(j.name, cell_characters), tex_value(r.a, p),
                       tex_angle(r.alpha, p), d, theta);
  }
  return out + "\\bottomrule\n\\end{tabular}}\n\\end{center}\n";
}

std::string links_table(const model::Model& model, const ExpressionPrinter& p) {
  std::string out = "\\begin{center}\\small\n\\fitwidth{\\begin{tabular}{lllll}\n\\toprule\n"
                    "link & mass ($\\mathrm{kg}$) & centre of mass in $\\{j_i\\}$ ($\\mathrm{m}$) & $(I_{xx}, I_{yy}, I_{zz})$ ($\\mathrm{kg}\\,\\mathrm{m}^{2}$) & "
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
  std::vector<Eigen::Vector3d> coms;  // each link's centre of mass (its bodies together)
  std::vector<double> masses;         // each link's mass
};

/// From the runtime's forward kinematics: a tip frame at every joint frame's origin, beside the
/// model's own tips (a floating base at the origin of {0}). Built once for a model, so that the
/// page's thousand frames do not each convert the model again.
class ChainPoser {
 public:
  explicit ChainPoser(const model::Model& model)
      : model_(model), runtime_(model::to_runtime(framed(model))), data_(runtime_), values_(model.defaults()) {}

  ChainPose operator()(const std::vector<double>& q) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(runtime_.nq());
    if (model_.floating_base) x[6] = 1;  // the identity quaternion
    for (int i = 0; i < model_.dof(); ++i) x[runtime_.q_offset() + i] = q[static_cast<std::size_t>(i)];
    ChainPose pose;
    const int tips = static_cast<int>(model_.tips.size());
    for (int k = 0; k < tips; ++k) pose.tips.push_back(eomgen::tip_pose(runtime_, data_, x, k).p);
    for (int i = 0; i < model_.dof(); ++i) {
      const model::Joint& j = model_.joints[static_cast<std::size_t>(i)];
      const eomgen::Transform<double> T = eomgen::tip_pose(runtime_, data_, x, tips + i);
      Eigen::Matrix<double, 6, 1> S;
      for (unsigned k = 0; k < 6; ++k) S[k] = model::evaluate(j.screw(k, 0), values_);
      const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
      // A rotation where its axis passes closest to {j_i}'s origin (w x v, |w| = 1: a DH frame or
      // a product-of-exponentials home need not lie on the axis); a translation at the origin.
      const bool rotation = model::traits(j.type).rotation;
      pose.joints.push_back(rotation ? Eigen::Vector3d(T.p + T.R * w.cross(v)) : T.p);
      pose.axes.push_back(T.R * (rotation ? w : v).normalized());
      double mass = 0;
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      for (const model::Body& b : j.bodies()) {
        const double m = model::evaluate(b.mass, values_);
        mass += m;
        moment += m * model::evaluate_vec3(b.com, values_);
      }
      pose.masses.push_back(mass);
      pose.coms.push_back(T.p + T.R * (mass > 0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero()));
    }
    return pose;
  }

 private:
  static model::Model framed(const model::Model& model) {
    model::Model out = model;
    for (int i = 0; i < model.dof(); ++i) out.tips.push_back(model::Frame{"joint_frame", i, model::Pose{}});
    return out;
  }
  const model::Model& model_;
  eomgen::Model<double> runtime_;
  eomgen::Data<double> data_;
  GiNaC::exmap values_;
};

ChainPose chain_pose(const model::Model& model, const std::vector<double>& q) { return ChainPoser(model)(q); }

/// How the sketch maps {0} to the page: onto a coordinate plane the chain lies in, or an
/// isometric view (x to the lower left, y to the lower right, z up).
struct Projection {
  bool isometric = true;
  int u = 0, v = 2;  // the plane's horizontal and vertical axes
  std::string text;  // for the caption
  std::string plain;  // the same as plain text, for the page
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
    out.plain = "an isometric view (z up)";
    return out;
  }
  out.isometric = false;
  const int a = (normal + 1) % 3, b = (normal + 2) % 3;
  const int first = std::min(a, b), second = std::max(a, b);
  // Gravity down the page where it lies in the plane; the later axis up otherwise.
  out.v = std::abs(gravity[first]) > std::abs(gravity[second]) ? first : second;
  out.u = out.v == first ? second : first;
  out.text = fmt::format("the ${}$-${}$ plane, in which the chain lies", names[out.u], names[out.v]);
  out.plain = fmt::format("the {}-{} plane, in which the chain lies", names[out.u], names[out.v]);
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
  std::string legend;
  out << "\\begin{tikzpicture}[>=stealth,\n"
         "  link/.style={line width=1.2pt},\n"
         "  joint/.style={circle, draw, fill=white, line width=0.8pt, inner sep=0pt, minimum size=2.4mm},\n"
         "  slider/.style={rectangle, draw, fill=white, line width=0.8pt, inner sep=0pt, minimum size=2.4mm},\n"
         "  tag/.style={font=\\scriptsize, inner sep=1pt}]\n";
  const auto page = [&](const Eigen::Vector3d& x) -> Eigen::Vector2d { return scale * project(x); };
  // What the labels must not cover: the lines drawn and the boxes placed (on the page, in cm).
  struct Box {
    Eigen::Vector2d lo, hi;
    bool overlaps(const Box& o) const { return (lo.array() < o.hi.array()).all() && (o.lo.array() < hi.array()).all(); }
    bool contains(const Eigen::Vector2d& x) const { return (lo.array() <= x.array()).all() && (x.array() <= hi.array()).all(); }
  };
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  std::vector<Box> boxes;
  std::vector<int> base_axes;  // the axes of {0} drawn, labelled with the rest
  const auto box_at = [](const Eigen::Vector2d& centre, const Eigen::Vector2d& half) { return Box{centre - half, centre + half}; };
  const auto segment = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) { segments.emplace_back(page(from), page(to)); };
  // The axes of {0} at the base.
  static const char* names = "xyz";
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = arrow * Eigen::Vector3d::Unit(a);
    if ((project(e) * scale).norm() < 0.05) continue;  // the plane's normal
    out << fmt::format("  \\draw[->, gray] {} -- {};\n", at(base), at(e));
    segment(base, e);
    base_axes.push_back(a);
  }
  // The chain: the links from the parent's joint origin, then the tips.
  const auto chain = [&](const ChainPose& c, const std::string& style) {
    for (int i = 0; i < n; ++i) {
      const int parent = model.joints[static_cast<std::size_t>(i)].parent;
      const Eigen::Vector3d from = parent < 0 ? base : c.joints[static_cast<std::size_t>(parent)];
      out << fmt::format("  \\draw[{}] {} -- {};\n", style, at(from), at(c.joints[static_cast<std::size_t>(i)]));
      segment(from, c.joints[static_cast<std::size_t>(i)]);
    }
    for (std::size_t k = 0; k < model.tips.size(); ++k) {
      const int link = model.tips[k].link;
      const Eigen::Vector3d from = link < 0 ? base : c.joints[static_cast<std::size_t>(link)];
      out << fmt::format("  \\draw[{}] {} -- {};\n", style, at(from), at(c.tips[k]));
      segment(from, c.tips[k]);
    }
  };
  if (moved) {
    chain(at_zero, "link, gray!45, dashed");
    for (int i = 0; i < n; ++i)
      out << fmt::format("  \\node[joint, draw=gray!45, minimum size=1.6mm] at {} {{}};\n", at(at_zero.joints[static_cast<std::size_t>(i)]));
  }
  out << fmt::format("  \\fill[gray!60] {} ++(-0.25,-0.12) rectangle ++(0.5,0.12);\n", at(base));
  boxes.push_back(box_at(page(base) + Eigen::Vector2d(0, -0.06), Eigen::Vector2d(0.27, 0.08)));
  chain(at_q0, "link");
  // The joints' axes, short arrows from their origins (a dot where the axis points out of the page).
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = at_q0.joints[static_cast<std::size_t>(i)];
    const Eigen::Vector3d tip = p + 0.6 * arrow * at_q0.axes[static_cast<std::size_t>(i)];
    if ((scale * (project(tip) - project(p))).norm() > 0.05) {
      out << fmt::format("  \\draw[->, blue!70!black] {} -- {};\n", at(p), at(tip));
      segment(p, tip);
    }
  }
  // The centres of mass of the links with mass: a small cross in a circle.
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!(at_q0.masses[ui] > 0)) continue;
    const std::string c = at(at_q0.coms[ui]);  // the centre-of-mass symbol: a circle, two quarters filled
    out << fmt::format("  \\draw[fill=white, line width=0.5pt] {0} circle (0.8mm);\n  \\fill {0} -- ++(0.8mm,0) arc (0:90:0.8mm) -- cycle;\n"
                       "  \\fill {0} -- ++(-0.8mm,0) arc (180:270:0.8mm) -- cycle;\n", c);
    boxes.push_back(box_at(page(at_q0.coms[ui]), Eigen::Vector2d(0.09, 0.09)));
  }
  // The joints (a dot where the axis points out of the page).
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Eigen::Vector3d& p = at_q0.joints[ui];
    const bool rotation = model::traits(model.joints[ui].type).rotation;  // a circle; a square for a translation
    const Eigen::Vector3d tip = p + 0.6 * arrow * at_q0.axes[ui];
    out << fmt::format("  \\node[{}] at {} {{}};\n", rotation ? "joint" : "slider", at(p));
    if ((page(tip) - page(p)).norm() <= 0.05) out << fmt::format("  \\fill {} circle (0.35mm);\n", at(p));
    boxes.push_back(box_at(page(p), Eigen::Vector2d(0.13, 0.13)));
  }
  // A label near `point`, where it covers no line and no other label: the first free place on
  // rings around it, tried from `preferred` (a direction) round both ways; the least covered
  // place if none is free.
  const auto visible_width = [](const std::string& tex) {
    double w = 0;
    for (std::size_t k = 0; k < tex.size(); ++k) {
      const char c = tex[k];
      if (c == '\\') {
        std::size_t e = k + 1;
        while (e < tex.size() && std::isalpha(static_cast<unsigned char>(tex[e]))) ++e;
        const std::string command = tex.substr(k + 1, e - k - 1);
        if (command != "mathrm" && command != "allowbreak" && command != "mathbf") w += 0.18;
        k = e - 1;
      } else if (c == '{' || c == '}' || c == '$' || c == '^' || c == '_') {
      } else {
        w += (c == ',' || c == ' ') ? 0.07 : 0.16;
      }
    }
    return w;
  };
  const auto covered = [&](const Box& b) {
    int count = 0;
    for (const Box& o : boxes) count += b.overlaps(o) ? 2 : 0;
    for (const auto& [u, v] : segments)
      for (int k = 0; k <= 24; ++k)
        if (b.contains(u + (v - u) * (k / 24.0))) {
          ++count;
          break;
        }
    return count;
  };
  const auto label = [&](const Eigen::Vector2d& point, Eigen::Vector2d preferred, const std::string& text,
                         const std::string& style = "tag") {
    const Eigen::Vector2d half(visible_width(text) / 2 + 0.05, 0.14);
    if (preferred.norm() < 1e-9) preferred = Eigen::Vector2d(1, 1);
    preferred.normalize();
    const double base_angle = std::atan2(preferred.y(), preferred.x()), pi = std::acos(-1.0);
    Box best{};
    Eigen::Vector2d best_centre = point;
    int best_count = 1 << 30;
    for (const double ring : {0.0, 0.15, 0.35, 0.6}) {
      for (int k = 0; k < 16 && best_count > 0; ++k) {
        const double angle = base_angle + (k % 2 ? 1 : -1) * ((k + 1) / 2) * pi / 8;
        const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
        // From the point's edge: as far as the box's half-extent along the direction, plus the ring.
        const double distance = std::abs(direction.x()) * half.x() + std::abs(direction.y()) * half.y() + 0.17 + ring;
        const Eigen::Vector2d centre = point + distance * direction;
        const Box b = box_at(centre, half);
        const int count = covered(b);
        if (count < best_count) best_count = count, best = b, best_centre = centre;
      }
      if (best_count == 0) break;
    }
    boxes.push_back(best);
    out << fmt::format("  \\node[{}] at ({:.3f},{:.3f}) {{{}}};\n", style, page_cm(best_centre.x()), page_cm(best_centre.y()), text);
  };
  const ExpressionPrinter printer(model, Style::latex);
  // Away from the drawing's middle: labels go outward.
  const Eigen::Vector2d middle = scale * (lo + hi) / 2;
  // The base's axes, beyond their arrows' heads where that is free.
  for (const int a : base_axes) {
    const Eigen::Vector3d e = arrow * Eigen::Vector3d::Unit(a);
    label(page(e), page(e) - page(base), fmt::format("${}_0$", names[a]), "tag, gray");
  }
  // The joints' coordinates; joints at one point (a wrist) share a label.
  std::vector<bool> labelled(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (labelled[ui]) continue;
    const Eigen::Vector2d p = page(at_q0.joints[ui]);
    std::string names_here;
    for (int k = i; k < n; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      if ((page(at_q0.joints[uk]) - p).norm() > 0.2) continue;
      labelled[uk] = true;
      names_here += (names_here.empty() ? "" : ", ") + printer.print(model.joints[uk].q);
    }
    label(p, p - middle, "$" + names_here + "$");
  }
  // The links' lengths, from a joint to the next (or to the tip), at their middles: L_i for the
  // link joint i moves, the first segment of it that shows.
  std::vector<std::string> lengths;
  std::vector<bool> length_labelled(static_cast<std::size_t>(n), false);
  const auto length_label = [&](int link, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const auto ul = static_cast<std::size_t>(link);
    if (link < 0 || length_labelled[ul] || (page(to) - page(from)).norm() < 0.5) return;
    length_labelled[ul] = true;
    const Eigen::Vector2d u = page(from), v = page(to), along = (v - u).normalized();
    const Eigen::Vector2d normal(-along.y(), along.x());
    const Eigen::Vector2d mid = (u + v) / 2;
    label(mid, (mid - middle).dot(normal) >= 0 ? normal : Eigen::Vector2d(-normal), fmt::format("$L_{{{}}}$", link + 1));
    lengths.push_back(fmt::format("$L_{{{}}} = {}$", link + 1, tex_number((to - from).norm(), 3)));
  };
  for (int i = 0; i < n; ++i) {
    const int parent = model.joints[static_cast<std::size_t>(i)].parent;
    if (parent >= 0) length_label(parent, at_q0.joints[static_cast<std::size_t>(parent)], at_q0.joints[static_cast<std::size_t>(i)]);
  }
  for (std::size_t k = 0; k < model.tips.size(); ++k) {
    const int link = model.tips[k].link;
    if (link >= 0) length_label(link, at_q0.joints[static_cast<std::size_t>(link)], at_q0.tips[k]);
  }
  // The masses at the centres of mass.
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!(at_q0.masses[ui] > 0)) continue;
    const Eigen::Vector2d c = page(at_q0.coms[ui]);
    label(c, c - middle, fmt::format("$m_{{{}}}$", i + 1));
  }
  // The tips.
  for (std::size_t k = 0; k < model.tips.size(); ++k) {
    const model::Text name = model.tips[k].name.empty() ? "tip" : model.tips[k].name;
    out << fmt::format("  \\fill {} circle (0.6mm);\n", at(at_q0.tips[k]));
    const Eigen::Vector2d t = page(at_q0.tips[k]);
    label(t, t - middle, escape::latex_text(name, cell_characters));
  }
  std::string masses;
  for (int i = 0; i < n; ++i)
    if (at_q0.masses[static_cast<std::size_t>(i)] > 0)
      masses += (masses.empty() ? "" : ", ") + fmt::format("$m_{{{}}} = {}$", i + 1, tex_number(at_q0.masses[static_cast<std::size_t>(i)], 3));
  std::string length_text;
  for (std::size_t k = 0; k < lengths.size(); ++k) length_text += (k ? ", " : "") + lengths[k];
  legend = fmt::format("$\\theta_i$ (or the joint's coordinate) marks joint $i$, "
                       "$L_i$ the length of link $i$ from joint $i$ to the next joint or the tip{}, and $m_i$ at a quartered "
                       "circle the centre of mass of link $i$, its mass{}.",
                       length_text.empty() ? "" : " (" + length_text + " m)", masses.empty() ? "" : " (" + masses + " kg)");
  // Gravity, beside the drawing.
  const Eigen::Vector3d g_unit = gravity.norm() > 0 ? Eigen::Vector3d(gravity.normalized()) : Eigen::Vector3d::Zero();
  const Eigen::Vector2d g_page = project(g_unit);
  std::string gravity_text;
  if (g_page.norm() > 0.05) {
    double right = scale * hi.x();
    for (const Box& b : boxes) right = std::max(right, b.hi.x());
    const Eigen::Vector2d start(right + 0.8, scale * hi.y());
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
                        "frame $\\{{0\\}}$ and the arrow $\\mathbf{{g}}$ gravity. {}{}",
                        tex_numbers(q0), coordinates_unit(model),
                        moved ? ", and at $\\mathbf{q} = \\mathbf{0}$ (grey, dashed)" : "", project.text, legend, gravity_text);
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
  out << fmt::format("{} has {} joint{} on a {} base, gravity $\\mathbf{{g}} = {}$ in the base frame $\\{{0\\}}$ ($\\mathrm{{m}}/\\mathrm{{s}}^{{2}}$), and the "
                     "tip frame{} {}. Each joint $i$ has a frame $\\{{j_i\\}}$ fixed in the link it moves; its origin is given in "
                     "the parent joint's frame at $\\mathbf{{q}} = \\mathbf{{0}}$.\n\n",
                     escape::latex_text(model.name), n, n == 1 ? "" : "s", model.floating_base ? "floating" : "fixed",
                     tex_vec3(model.gravity, p), model.tips.size() == 1 ? "" : "s", tips);
  out << parameters_table(model, p);
  out << "\\subsection*{Joints}\n" << joints_table(model, p);
  out << dh_table(model, p);
  out << "\\subsection*{Links}\n" << links_table(model, p);
  std::string caption;
  const std::string picture = sketch(model, q0, caption);
  out << "Figure~\\ref{fig:sketch} sketches the chain.\n"
      << "\\begin{figure}[htbp]\n\\centering\n" << picture << "\\caption{" << caption << "}\n\\label{fig:sketch}\n\\end{figure}\n";
  return out.str();
}

// ---- The equations ----

/// A path's file name: the report names no folder (a home folder, a build tree).
std::string file_name(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  return name.empty() ? path : name;
}

/// Above closed_form_max_dof joints, without --full: the structured form's size, and M(q0) and
/// g(q0) with the coordinates each entry depends on, from the runtime (crba, gravity_vector).
std::string structured_summary(const model::Model& model, const std::string& structured, const ReportOptions& options) {
  const ExpressionPrinter p(model, Style::latex);
  // Its intermediate quantities: one line each of its align environments, "t_{k} &= ...".
  std::size_t intermediates = 0;
  {
    std::istringstream lines(structured);
    std::string line;
    while (std::getline(lines, line)) {
      const std::size_t at = line.find_first_not_of(' ');
      if (at != std::string::npos && line.compare(at, 3, "t_{") == 0 && line.find("} &= ") != std::string::npos) ++intermediates;
    }
  }
  std::ostringstream out;
  out << fmt::format("They take {} intermediate quantities, too many to read with profit; they are left out here (the report "
                     "with \\texttt{{-{{}}-full}} prints every one, as does \\texttt{{eomgen print {} -{{}}-structured -{{}}-format latex}}). "
                     "What the equations say is summarized instead: $\\mathbf{{M}}$ and $\\mathbf{{g}}$ at $\\mathbf{{q}}_0$, evaluated "
                     "at the parameters' defaults, and the coordinates each of their entries depends on.\n",
                     intermediates, escape::latex_text(file_name(options.source.empty() ? model.name + ".yaml" : options.source)));
  const eomgen::Model<double> runtime = model::to_runtime(model);
  eomgen::Data<double> data(runtime);
  const int n = model.dof();
  const std::vector<double> q0 = options.q0.empty() ? default_start(model) : options.q0;
  const auto state = [&](const std::vector<double>& q) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(runtime.nq());
    if (model.floating_base) x[6] = 1;
    for (int i = 0; i < n; ++i) x[runtime.q_offset() + i] = q[static_cast<std::size_t>(i)];
    return x;
  };
  Eigen::MatrixXd M0 = eomgen::crba(runtime, data, state(q0));
  Eigen::VectorXd g0 = eomgen::gravity_vector(runtime, data, state(q0));
  // Round-off (1e-21 beside 3) printed as what it is, zero.
  const double M_max = M0.cwiseAbs().maxCoeff(), g_max = g0.cwiseAbs().maxCoeff();
  M0 = M0.unaryExpr([&](double x) { return std::abs(x) <= 1e-12 * M_max ? 0.0 : x; });
  g0 = g0.unaryExpr([&](double x) { return std::abs(x) <= 1e-12 * g_max ? 0.0 : x; });
  const auto o = static_cast<Eigen::Index>(runtime.nv() - n);  // a floating base's six first
  // Which coordinates each entry depends on: its change when one coordinate moves, at three
  // configurations (a change at none of them: independent).
  std::vector<std::vector<std::vector<int>>> M_depends(static_cast<std::size_t>(n), std::vector<std::vector<int>>(static_cast<std::size_t>(n)));
  std::vector<std::vector<int>> g_depends(static_cast<std::size_t>(n));
  const double scale_M = std::max(1e-300, M0.cwiseAbs().maxCoeff()), scale_g = std::max(1e-300, g0.cwiseAbs().maxCoeff());
  for (int j = 0; j < n; ++j) {
    std::vector<std::vector<bool>> changed(static_cast<std::size_t>(n), std::vector<bool>(static_cast<std::size_t>(n), false));
    std::vector<bool> g_changed(static_cast<std::size_t>(n), false);
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<double> a(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = 0.3 + 0.7 * trial + 0.41 * i;
      std::vector<double> b = a;
      b[static_cast<std::size_t>(j)] += 0.77;
      const Eigen::MatrixXd Ma = eomgen::crba(runtime, data, state(a));
      const Eigen::VectorXd ga = eomgen::gravity_vector(runtime, data, state(a));
      const Eigen::MatrixXd Mb = eomgen::crba(runtime, data, state(b));
      const Eigen::VectorXd gb = eomgen::gravity_vector(runtime, data, state(b));
      for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c)
          if (std::abs(Ma(o + r, o + c) - Mb(o + r, o + c)) > 1e-9 * scale_M) changed[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = true;
        if (std::abs(ga[o + r] - gb[o + r]) > 1e-9 * scale_g) g_changed[static_cast<std::size_t>(r)] = true;
      }
    }
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c)
        if (changed[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) M_depends[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].push_back(j);
      if (g_changed[static_cast<std::size_t>(r)]) g_depends[static_cast<std::size_t>(r)].push_back(j);
    }
  }
  const auto matrix = [&](const std::function<std::string(int, int)>& entry, int columns) {
    std::string m = "\\begin{pmatrix}\n";
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < columns; ++c) m += (c ? " & " : "") + entry(r, c);
      m += r + 1 < n ? " \\\\\n" : "\n";
    }
    return m + "\\end{pmatrix}";
  };
  const auto indices = [&](const std::vector<int>& js) {
    if (js.empty()) return std::string("\\cdot");
    std::string t;
    for (std::size_t k = 0; k < js.size(); ++k) t += (k ? "," : "") + std::to_string(js[k] + 1);
    return t;
  };
  out << "\\subsection*{The mass matrix and the gravity vector at $\\mathbf{q}_0$}\n";
  out << fmt::format("At $\\mathbf{{q}}_0 = {}$ ({}), in SI units (the entries of $\\mathbf{{M}}$ in $\\mathrm{{kg}}\\,\\mathrm{{m}}^{{2}}$ "
                     "between revolute joints, those of $\\mathbf{{g}}$ in $\\mathrm{{N}}\\,\\mathrm{{m}}$ for a revolute joint){}:\n",
                     tex_numbers(q0), coordinates_unit(model),
                     model.floating_base ? "; the joints' rows and columns, the floating base at rest at the origin of $\\{0\\}$" : "");
  out << "\\begin{center}\\fitwidth{$\\displaystyle\\mathbf{M}(\\mathbf{q}_0) = "
      << matrix([&](int r, int c) { return tex_number(M0(o + r, o + c), 4); }, n) << ",\\qquad \\mathbf{g}(\\mathbf{q}_0) = "
      << matrix([&](int r, int) { return tex_number(g0[o + r], 4); }, 1) << "$}\\end{center}\n";
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(M0.bottomRightCorner(n, n));
  out << fmt::format("$\\mathbf{{M}}(\\mathbf{{q}}_0)$ is symmetric and positive definite: its eigenvalues run from ${}$ to ${}$.\n\n",
                     tex_number(eigen.eigenvalues().minCoeff(), 3), tex_number(eigen.eigenvalues().maxCoeff(), 3));
  std::string coordinates;
  for (int j = 0; j < n; ++j) coordinates += (j ? ", " : "") + std::to_string(j + 1) + fmt::format(": ${}$", p.print(model.joints[static_cast<std::size_t>(j)].q));
  out << "Which coordinates each entry depends on (the indices $j$ of the $q_j$ that change it; a dot: a constant), "
         "found by moving one coordinate at a time:\n";
  out << "\\begin{center}\\fitwidth{$\\displaystyle\\mathbf{M}: "
      << matrix([&](int r, int c) { return indices(M_depends[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]); }, n)
      << ",\\qquad \\mathbf{g}: " << matrix([&](int r, int) { return indices(g_depends[static_cast<std::size_t>(r)]); }, 1)
      << "$}\\end{center}\n";
  out << "(the coordinates: " << coordinates << "). ";
  out << "No entry $M_{ik}$ depends on the coordinate of a joint $j$ that carries both joints $i$ and $k$ (in a chain: "
         "$j \\le \\min(i, k)$): moving it moves both joints' axes and everything beyond them rigidly.\n";
  return out.str();
}

std::string equations_section(const model::Model& model, const ReportOptions& options) {
  PrintOptions print_options;
  print_options.format = Format::latex;
  print_options.only = {Quantity::M, Quantity::c, Quantity::C, Quantity::g, Quantity::tau};
  print_options.progress = options.progress;
  print_options.latex_heading = "subsubsection*";
  const bool closed = model.dof() <= symbolic::closed_form_max_dof && !model.floating_base;
  std::ostringstream out;
  if (!closed) {
    print_options.structured = true;
    const std::string structured = print_structured(model, print_options);
    const std::string intro = fmt::format(
        "With {} joints{} the closed form grows too large to read (it grows exponentially with the joints), so the equations "
        "are derived in the structured form, as \\texttt{{eomgen print}} gives them above {} joints: intermediate quantities "
        "$t_k$ (and the sines $s_i$ and cosines $c_i$ of the coordinates), each computed once from earlier ones, then "
        "$\\mathbf{{M}}$, $\\mathbf{{c}}$, $\\mathbf{{C}}$, $\\mathbf{{g}}$ and $\\boldsymbol{{\\tau}}$ over them. Substituting "
        "the $t_k$ back gives the closed form.",
        model.dof(), model.floating_base ? " and a floating base" : "", symbolic::closed_form_max_dof);
    if (options.full) {
      out << intro << "\n" << structured;
      return out.str();
    }
    out << intro << " " << structured_summary(model, structured, options) << "\n";
    return out.str();
  }
  const symbolic::Equations eq = symbolic::derive_closed_form(model, false, options.progress);
  out << "\\subsection{The derivation step by step}\n"
         "From the Lagrangian $\\mathcal{L} = \\mathcal{K} - \\mathcal{P}$, Lagrange's equations "
         "$\\tau_i = \\frac{d}{dt} \\frac{\\partial \\mathcal{L}}{\\partial \\dot{q}_i} - \\frac{\\partial \\mathcal{L}}{\\partial q_i}$.\n";
  PrintOptions derivation_options = print_options;
  derivation_options.gathered_entries = false;  // M, c and g once: as matrices in the next subsection
  derivation_options.head = false;              // the description and the parameters are the report's first section
  out << print_derivation(model, eq, derivation_options);
  out << "\\subsection{The equations of motion}\n"
         "Gathered into matrices, Lagrange's equations above give $\\mathbf{M}$, $\\mathbf{c}$ and $\\mathbf{g}$; with "
         "$\\mathbf{C}$ (so that $\\mathbf{c} = \\mathbf{C}\\dot{\\mathbf{q}}$) and $\\boldsymbol{\\tau}$ written out:\n";
  out << print_equations(model, eq, print_options);
  out << newton_euler_latex_section(model, options.progress);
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
  const double end = s.t.back();  // the duration, or the moment a joint reached a limit
  const auto joint_text = [&](int i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    return fmt::format("joint {} ({}, ${}$)", i + 1, escape::latex_text(j.name, cell_characters), p.print(j.q));
  };
  std::ostringstream out;
  out << fmt::format("% eomgen: relative energy drift {:.3e}, ABA difference {:.3e}\n", s.relative_drift, s.aba_difference);
  if (s.limit_joint >= 0)
    out << fmt::format("% eomgen: joint {} reached its {} limit at t = {:.6g} s\n", s.limit_joint + 1, s.limit_upper ? "upper" : "lower",
                       s.limit_time);
  out << fmt::format(
      "The robot is let go at rest from $\\mathbf{{q}}_0 = {}$ ({}) with no joint torques, $\\boldsymbol{{\\tau}} = \\mathbf{{0}}$, "
      "for {} s under gravity{}. The equations are integrated by the classical fourth-order Runge-Kutta method with a fixed step "
      "of {} s ({} steps), using the header's own \\texttt{{forward\\_dynamics}} (the routine \\texttt{{eomgen generate}} emits, "
      "evaluated with doubles), which at the start of every step agreed with the runtime's articulated-body algorithm to a "
      "relative ${}$.\n\n",
      tex_numbers(s.q0), options.q0.empty() ? "the default: 0.5 rad on each revolute joint, 0 on each prismatic one, within the limits"
                                            : coordinates_unit(model),
      tex_text_number(options.duration), model.has_friction() ? "; the description's friction is left out, so that the total energy is conserved" : "",
      tex_text_number(s.step), s.steps, tex_number(s.aba_difference, 2));
  // The joint limits: the swing stops at the first one reached.
  const bool limited = std::any_of(model.joints.begin(), model.joints.end(),
                                   [](const model::Joint& j) { return j.limits.lower || j.limits.upper; });
  if (s.limit_joint >= 0) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(s.limit_joint)];
    out << fmt::format("\\textbf{{The swing stops at a joint limit:}} {} reaches its {} limit, ${} = {}$ {}, at $t = {}$ s, "
                       "where the real robot would hit its stop. The simulation, which has no model of the stop, ends there; the "
                       "plots show the swing up to that moment.\n\n",
                       joint_text(s.limit_joint), s.limit_upper ? "upper" : "lower", p.print(j.q), tex_number(s.limit_value, 4),
                       joint_unit(j), tex_number(s.limit_time, 4));
  } else if (limited) {
    out << "No joint reaches its limits during the swing.\n\n";
  } else {
    out << "The description sets no joint limits: every joint swings freely.\n\n";
  }
  for (const int i : s.outside_at_start)
    out << fmt::format("Note: $\\mathbf{{q}}_0$ puts {} outside its limits; the swing is not stopped for it.\n\n", joint_text(i));
  out << fmt::format("The total energy $E = \\mathcal{{K}} + \\mathcal{{P}}$ (the header's \\texttt{{kinetic\\_energy}} and "
                     "\\texttt{{potential\\_energy}}) starts at $E(0) = {}$ J. With no torque and no friction it is conserved: "
                     "$\\mathcal{{K}}$ and $\\mathcal{{P}}$ trade energy while their sum stays put, and its "
                     "drift $E(t) - E(0)$ is the integration's error: at most ${}$ J, ",
                     tex_number(s.energy, 6), tex_number(s.max_drift, 2));
  if (s.max_kinetic > 0)
    out << fmt::format("a relative drift of ${}$ of the largest kinetic energy of the swing (${}$ J).", tex_number(s.relative_drift, 2),
                       tex_number(s.max_kinetic, 4));
  else
    out << "and the robot does not move: $\\mathbf{q}_0$ is an equilibrium.";
  out << " Figure~\\ref{fig:swing} shows the joint coordinates and Figure~\\ref{fig:energy} the energies.\n";
  // Colours apart for up to eight joints, dashed for the next eight.
  const std::string colours = "blue, red, green!55!black, orange, violet, cyan!70!black, black, brown";
  std::string cycle;
  for (const char* dash : {"solid", "dashed"}) {
    std::stringstream list(colours);
    std::string colour;
    while (std::getline(list, colour, ',')) cycle += fmt::format("{{{}, {}}},", colour.substr(colour.find_first_not_of(' ')), dash);
  }
  cycle.pop_back();
  const std::string xmax = model::shortest_decimal(end);
  out << "\\begin{figure}[htbp]\n\\centering\n\\begin{tikzpicture}\n\\begin{axis}[width=0.92\\linewidth, height=7cm, "
      << fmt::format("xlabel={{$t$ (s)}}, ylabel={{joint coordinates ({})}}, ", coordinates_unit(model))
      << "xmin=0, xmax=" << xmax
      << ", grid=major, no markers, scaled x ticks=false, xticklabel style={/pgf/number format/fixed, /pgf/number format/precision=3}, cycle list={" << cycle << "}, legend style={at={(0.5,-0.18)}, anchor=north, legend columns="
      << std::min(n, 8) << ", font=\\small}, every axis plot/.append style={thick}]\n";
  for (int i = 0; i < n; ++i) {
    out << "\\addplot coordinates {\n" << plot_coordinates(s, [&](std::size_t k) { return s.q[k][i]; }) << "};\n";
    out << "\\addlegendentry{$" << p.print(model.joints[static_cast<std::size_t>(i)].q) << "$}\n";
  }
  out << "\\end{axis}\n\\end{tikzpicture}\n\\caption{The free swing from $\\mathbf{q}_0$ at rest: the joint coordinates"
      << (s.limit_joint >= 0 ? fmt::format(", until {} reaches its {} limit at $t = {}$ s", joint_text(s.limit_joint),
                                           s.limit_upper ? "upper" : "lower", tex_number(s.limit_time, 4))
                             : std::string())
      << ".}\n\\label{fig:swing}\n\\end{figure}\n";
  // The energies, and the drift below them.
  const bool flat = s.max_drift == 0;
  out << "\\begin{figure}[htbp]\n\\centering\n\\begin{tikzpicture}\n\\begin{axis}[width=0.92\\linewidth, height=6.5cm, "
         "xlabel={$t$ (s)}, ylabel={energy (J)}, xmin=0, xmax="
      << xmax << ", grid=major, no markers, scaled x ticks=false, xticklabel style={/pgf/number format/fixed, /pgf/number format/precision=3}, legend style={at={(0.5,-0.2)}, anchor=north, legend columns=3, font=\\small}, "
                 "every axis plot/.append style={thick}]\n";
  out << "\\addplot[red] coordinates {\n" << plot_coordinates(s, [&](std::size_t k) { return s.kinetic[k]; }) << "};\n"
      << "\\addlegendentry{$\\mathcal{K}$ (kinetic)}\n";
  out << "\\addplot[blue] coordinates {\n" << plot_coordinates(s, [&](std::size_t k) { return s.potential[k]; }) << "};\n"
      << "\\addlegendentry{$\\mathcal{P}$ (potential)}\n";
  out << "\\addplot[black, dashed] coordinates {\n"
      << plot_coordinates(s, [&](std::size_t k) { return s.kinetic[k] + s.potential[k]; }) << "};\n"
      << "\\addlegendentry{$E = \\mathcal{K} + \\mathcal{P}$}\n";
  out << "\\end{axis}\n\\end{tikzpicture}\n\n\\medskip\n";
  out << "\\begin{tikzpicture}\n\\begin{axis}[width=0.92\\linewidth, height=4.5cm, xlabel={$t$ (s)}, "
         "ylabel={$E(t) - E(0)$ (J)}, xmin=0, xmax="
      << xmax << (flat ? ", ymin=-1, ymax=1" : "") << ", grid=major, no markers, scaled x ticks=false, xticklabel style={/pgf/number format/fixed, /pgf/number format/precision=3}, every axis plot/.append style={thick, blue}]\n";
  out << "\\addplot coordinates {\n" << plot_coordinates(s, [&](std::size_t k) { return s.drift[k]; }) << "};\n";
  out << "\\end{axis}\n\\end{tikzpicture}\n\\caption{The energies over the swing: the kinetic energy $\\mathcal{K}$, the potential "
         "energy $\\mathcal{P}$ and their sum $E$ (top), and the drift of $E$, $E(t) - E(0)$, the integration's error "
         "(bottom).}\n\\label{fig:energy}\n\\end{figure}\n";
  return out.str();
}

std::string command_line(const ReportOptions& options) {
  std::string out = "eomgen report " + file_name(options.source);
  for (const std::string& a : options.arguments) out += " " + (a.find('/') != std::string::npos ? file_name(a) : a);
  return out;
}

/// Text of the title block: as latex_text, but the letters of Latin-1 and Latin Extended-A
/// (Müller, Łukasz) kept as they are, for pdflatex's UTF-8 input to set as accented letters.
std::string title_text(const std::string& text) {
  std::string out, ascii;
  for (std::size_t at = 0; at < text.size();) {
    const model::CodePoint c = model::decode_utf8(text, at);
    const std::string bytes = text.substr(at, c.length);
    at += c.length;
    const bool latin = c.valid && c.value >= 0xC0 && c.value <= 0x17F && c.value != 0xD7 && c.value != 0xF7;
    if (!latin) {
      ascii += bytes;
      continue;
    }
    out += escape::latex_text(ascii) + bytes;
    ascii.clear();
  }
  return out + escape::latex_text(ascii);
}

}  // namespace

namespace {

/// Throws EmitError for a model the report cannot describe: no moving joint, or coupled joints.
void check_report_model(const model::Model& model) {
  if (model.dof() == 0) throw EmitError("report: " + model.name, "expected at least one moving joint, found none");
  // The report's sketch, free swing and tables are per joint, each its own coordinate.
  if (model.coupled())
    throw EmitError("report: " + model.name, "has coupled joints (mimic); the report is written for robots whose joints are "
                                             "independent (load it with its mimic joints independent)");
}

}  // namespace

std::string report_latex(const model::Model& model, const ReportOptions& options) {
  check_report_options(model, options);
  check_report_model(model);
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
  std::string byline;
  if (!options.author.empty()) byline += "{\\large " + title_text(options.author) + "}\\par\n";
  if (!options.course.empty()) byline += title_text(options.course) + "\\par\n";
  if (!options.date.empty()) byline += title_text(options.date) + "\\par\n";
  const std::string title = options.title.empty() ? escape::latex_text(model.name) + ": equations of motion" : title_text(options.title);
  return render("report.tex", embedded_template("report.tex"),
                {{"name", model.name},
                 {"title", title},
                 {"byline", byline.empty() ? "" : "\\medskip\n" + byline},
                 {"subtitle", "Made by eomgen " EOMGEN_VERSION " with \\texttt{" + escape::latex_text(command_line(options)) + "}"},
                 {"introduction", introduction},
                 {"robot", robot_body},
                 {"equations", equations_body},
                 {"swing", swing}});
}


// ---- The page ----------------------------------------------------------------------------------

SwingFrames swing_frames(const model::Model& model, const ReportOptions& options) {
  check_report_options(model, options);
  SwingFrames out;
  if (model.floating_base) {
    out.not_simulated = "a floating base falls freely under gravity, and the report simulates fixed-base models only";
  } else {
    // About 60 frames a second of the swing plays smoothly; 300 to 1000 samples keep a short
    // swing's curves and a long one's page small.
    const long samples = std::clamp(std::lround(60 * options.duration), 300L, 1000L);
    try {
      out.swing = simulate_free_swing(model, options, samples);
    } catch (const EmitError& e) {
      out.not_simulated = escape::terminal(e.what());
    }
  }
  if (out.swing) {
    const FreeSwing& s = *out.swing;
    // At most max_page_frames of the samples, spread evenly, the first and the last among them.
    const std::size_t count = s.t.size(), kept = std::min(count, max_page_frames);
    for (std::size_t k = 0; k < kept; ++k) {
      const std::size_t at = kept == 1 ? 0 : k * (count - 1) / (kept - 1);
      out.t.push_back(s.t[at]);
      out.q.push_back(s.q[at]);
      out.kinetic.push_back(s.kinetic[at]);
      out.potential.push_back(s.potential[at]);
    }
  } else {
    const std::vector<double> q0 = options.q0.empty() ? default_start(model) : options.q0;
    out.t.push_back(0);
    out.q.push_back(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(q0.data(), static_cast<Eigen::Index>(q0.size()))));
    out.kinetic.push_back(0);
    out.potential.push_back(0);
  }
  ChainPoser pose(model);
  std::vector<ChainPose> poses;
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::VectorXd& q : out.q) {
    poses.push_back(pose(std::vector<double>(q.data(), q.data() + q.size())));
    points.insert(points.end(), poses.back().joints.begin(), poses.back().joints.end());
    points.insert(points.end(), poses.back().tips.begin(), poses.back().tips.end());
  }
  // The sketch's projection, chosen over the whole swing: a chain that stays in a plane is drawn in it.
  const Projection project = choose_projection(points, model::evaluate_vec3(model.gravity, model.defaults()));
  out.view = project.plain;
  for (const ChainPose& c : poses) {
    out.joints.emplace_back();
    out.tips.emplace_back();
    for (const Eigen::Vector3d& p : c.joints) out.joints.back().push_back(project(p));
    for (const Eigen::Vector3d& p : c.tips) out.tips.back().push_back(project(p));
  }
  return out;
}

namespace {

/// A number of the page (a coordinate, an energy) to 6 significant digits: finer than a screen
/// shows, and half the bytes of every digit.
std::string page_number(double x) { return json_number(std::isfinite(x) ? std::strtod(fmt::format("{:.6g}", x).c_str(), nullptr) : x); }

/// Text of several lines for a <pre>: each line through escape::html_text, which keeps none, in
/// a span of its own, so that a long line wraps under its own start.
std::string html_lines(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  std::string line;
  for (bool first = true; std::getline(lines, line); first = false)
    out += (first ? "" : "\n") + std::string("<span class=\"line\">") + escape::html_text(line) + "</span>";
  return out;
}

/// The joints' colours on the page's chart of coordinates (and in its legend), in turn.
const std::vector<std::string>& page_colours() {
  static const std::vector<std::string> colours{"#1f4e9a", "#c0392b", "#2e7d32", "#e67e22", "#7b3fa0", "#00838f", "#5d4037", "#616161"};
  return colours;
}

}  // namespace

std::string report_html(const model::Model& model, const ReportOptions& options) {
  check_report_options(model, options);
  check_report_model(model);
  const int n = model.dof();
  if (options.progress) options.progress("the free swing");
  const SwingFrames frames = swing_frames(model, options);
  const std::size_t count = frames.t.size();

  // The arm: a line per link from its parent's joint (or the base) to its joint and from a tip's
  // link to the tip, as the sketch draws them; the joints as circles, the tips as dots, the tips'
  // paths over the swing as faint lines.
  std::vector<std::pair<int, int>> links;  // point indices: the joints, then the tips; -1 the base
  for (int i = 0; i < n; ++i) links.emplace_back(model.joints[static_cast<std::size_t>(i)].parent, i);
  for (std::size_t k = 0; k < model.tips.size(); ++k) links.emplace_back(model.tips[k].link, n + static_cast<int>(k));
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  for (std::size_t f = 0; f < count; ++f) {
    for (const Eigen::Vector2d& p : frames.joints[f]) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    for (const Eigen::Vector2d& p : frames.tips[f]) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double size = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-3});
  const double radius = 0.03 * size, margin = 0.08 * size + radius;
  const auto at = [&](std::size_t f, int index) -> Eigen::Vector2d {
    if (index < 0) return Eigen::Vector2d::Zero();
    return index < n ? frames.joints[f][static_cast<std::size_t>(index)] : frames.tips[f][static_cast<std::size_t>(index - n)];
  };
  const ExpressionPrinter unicode(model, Style::unicode);
  std::ostringstream arm;
  // The base under its origin, and the chain at q = 0 is left out: the page shows motion, the
  // PDF's sketch the rest pose.
  arm << fmt::format("<rect class=\"base\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>\n", page_number(-2 * radius),
                     page_number(-radius), page_number(4 * radius), page_number(radius));
  const std::size_t traced = model.tips.empty() ? 1 : model.tips.size();
  for (std::size_t k = 0; k < traced && count > 1; ++k) {
    std::string trace;
    for (std::size_t f = 0; f < count; ++f) {
      const Eigen::Vector2d p = model.tips.empty() ? at(f, n - 1) : frames.tips[f][k];
      trace += (f ? " " : "") + page_number(p.x()) + "," + page_number(p.y());
    }
    arm << "<polyline class=\"trace\" points=\"" << trace << "\"/>\n";
  }
  for (std::size_t l = 0; l < links.size(); ++l) {
    const Eigen::Vector2d a = at(0, links[l].first), b = at(0, links[l].second);
    arm << fmt::format("<line class=\"link\" id=\"link-{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", l, page_number(a.x()),
                       page_number(a.y()), page_number(b.x()), page_number(b.y()));
  }
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const Eigen::Vector2d p = at(0, i);
    arm << fmt::format("<circle class=\"joint\" id=\"joint-{}\" cx=\"{}\" cy=\"{}\" r=\"{}\"><title>joint {}: {} ({})</title></circle>\n",
                       i + 1, page_number(p.x()), page_number(p.y()), page_number(radius), i + 1, escape::html_text(j.name),
                       escape::html_text(unicode.print(j.q)));
  }
  for (std::size_t k = 0; k < model.tips.size(); ++k) {
    const Eigen::Vector2d p = at(0, n + static_cast<int>(k));
    arm << fmt::format("<circle class=\"tip\" id=\"tip-{}\" cx=\"{}\" cy=\"{}\" r=\"{}\"><title>{}</title></circle>\n", k + 1,
                       page_number(p.x()), page_number(p.y()), page_number(0.6 * radius),
                       escape::html_text(model.tips[k].name.empty() ? "tip" : model.tips[k].name));
  }
  std::string arm_text = arm.str();
  arm_text.pop_back();  // the template's line ends the last element
  // The view box in SVG's coordinates, whose y runs down: the drawing's group flips it.
  const std::string view_box = fmt::format("{} {} {} {}", page_number(lo.x() - margin), page_number(-(hi.y() + margin)),
                                           page_number(hi.x() - lo.x() + 2 * margin), page_number(hi.y() - lo.y() + 2 * margin));

  // The frames as JSON: the points (x, y of each joint, then of each tip), the coordinates and the energies.
  std::string json = "{\"joints\":" + std::to_string(n) + ",\"tips\":" + std::to_string(model.tips.size()) + ",\"links\":[";
  for (std::size_t l = 0; l < links.size(); ++l) json += fmt::format("{}[{},{}]", l ? "," : "", links[l].first, links[l].second);
  json += "],\"colours\":[";
  for (std::size_t c = 0; c < page_colours().size(); ++c) json += (c ? "," : "") + escape::json_string(page_colours()[c]);
  const auto series = [&](const char* name, const std::function<std::string(std::size_t)>& value) {
    json += std::string("],\"") + name + "\":[";
    for (std::size_t f = 0; f < count; ++f) json += (f ? "," : "") + value(f);
  };
  series("t", [&](std::size_t f) { return json_number(frames.t[f]); });
  series("points", [&](std::size_t f) {
    std::string row = "[";
    for (int index = 0; index < n + static_cast<int>(model.tips.size()); ++index) {
      const Eigen::Vector2d p = at(f, index);
      row += (index ? "," : "") + page_number(p.x()) + "," + page_number(p.y());
    }
    return row + "]";
  });
  series("q", [&](std::size_t f) {
    std::string row = "[";
    for (int i = 0; i < n; ++i) row += (i ? "," : "") + page_number(frames.q[f][i]);
    return row + "]";
  });
  series("K", [&](std::size_t f) { return page_number(frames.kinetic[f]); });
  series("P", [&](std::size_t f) { return page_number(frames.potential[f]); });
  json += "]}";

  // The legend of the coordinates' chart.
  std::string legend;
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    legend += fmt::format("{}<li><span style=\"background: {}\"></span>{} ({}, {})</li>", i ? "\n" : "",
                          page_colours()[static_cast<std::size_t>(i) % page_colours().size()], escape::html_text(unicode.print(j.q)),
                          escape::html_text(j.name), model::traits(j.type).unit);
  }

  // What the swing is, in a sentence or two.
  const std::vector<double> q0 = options.q0.empty() ? default_start(model) : options.q0;
  std::string start;
  for (std::size_t i = 0; i < q0.size(); ++i) start += (i ? ", " : "") + fmt::format("{:.4g}", q0[i]);
  std::string note;
  if (frames.swing) {
    const FreeSwing& s = *frames.swing;
    note = fmt::format("Let go at rest from q₀ = ({}) with no joint torques, under gravity{}, integrated by fourth-order Runge-Kutta "
                       "with a fixed step of {:.4g} s over the header's own forward_dynamics; drawn in {}. The relative energy "
                       "drift is {:.2g}.",
                       start, model.has_friction() ? ", friction left out" : "", s.step, frames.view, s.relative_drift);
    if (s.limit_joint >= 0)
      note += fmt::format(" The swing stops at t = {:.4g} s, where joint {} ({}) reaches its {} limit.", s.limit_time, s.limit_joint + 1,
                          escape::html_text(model.joints[static_cast<std::size_t>(s.limit_joint)].name),
                          s.limit_upper ? "upper" : "lower");
  } else {
    note = "Not simulated: " + escape::html_text(frames.not_simulated) + ". The robot is drawn at q₀ = (" + start + "), in " +
           frames.view + ".";
  }

  // The equations as `eomgen print` writes them in text.
  if (options.progress) options.progress("the equations");
  PrintOptions print_options;
  print_options.format = Format::text;
  print_options.only = {Quantity::M, Quantity::c, Quantity::g, Quantity::tau};
  print_options.progress = options.progress;
  const bool closed = n <= symbolic::closed_form_max_dof && !model.floating_base;
  const std::string equations = closed ? print_closed_form(model, print_options) : print_structured(model, print_options);
  const std::string equations_note =
      closed ? "M, c, g and τ in closed form, as <code>eomgen print</code> writes them (the PDF report has the derivation step by step)."
             : fmt::format("With {} joints{} the closed form grows too large to read: the structured form, as <code>eomgen print "
                           "--structured</code> writes it, intermediate quantities each computed once from earlier ones, then M, c, "
                           "g and τ over them.",
                           n, model.floating_base ? " and a floating base" : "");

  std::string byline;
  for (const std::string* text : {&options.author, &options.course, &options.date})
    if (!text->empty()) byline += (byline.empty() ? "" : " · ") + escape::html_text(*text);
  const std::string title = options.title.empty() ? model.name + ": equations of motion" : options.title;
  return render("report/page.html", embedded_template("report/page.html"),
                {{"title", escape::html_text(title)},
                 {"byline", byline.empty() ? "" : "<p class=\"byline\">" + byline + "</p>"},
                 {"subtitle", "Made by eomgen " EOMGEN_VERSION " with <code>" + escape::html_text(command_line(options)) + "</code>"},
                 {"description", model.description.empty() ? "" : "<p class=\"description\">" + escape::html_text(model.description) + "</p>"},
                 {"view_box", view_box},
                 {"arm_label", escape::html_attribute(model.name + " in " + frames.view)},
                 {"arm", arm_text},
                 {"end", json_number(frames.t.back())},
                 {"swing_note", note},
                 {"coordinates_legend", legend},
                 {"equations_note", equations_note},
                 {"equations", html_lines(equations)},
                 {"data", escape::script_json(json)}});
}

}  // namespace eomgen::emit
