#include "model/model.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>


namespace eomgen::model {

std::string Location::str() const {
  if (line <= 0) return file;
  if (column <= 0) return file + ":" + std::to_string(line);
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::optional<JointType> joint_type_named(std::string_view name) {
  for (const JointTypeTraits& t : joint_types)
    if (name == t.name) return t.type;
  return std::nullopt;
}

std::optional<JointType> urdf_joint_type(std::string_view urdf_type) {
  for (const JointTypeTraits& t : joint_types)
    if (urdf_type == t.name || (t.urdf_unlimited != nullptr && urdf_type == t.urdf_unlimited)) return t.type;
  return std::nullopt;
}

Vec3 vec3(const ex& x, const ex& y, const ex& z) { return GiNaC::matrix(3, 1, GiNaC::lst{x, y, z}); }
Mat3 identity3() { return GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3)); }
Mat3 zero3() { return GiNaC::matrix(3, 3); }

namespace {
GiNaC::matrix simplified(const GiNaC::matrix& m) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < m.cols(); ++c) out(r, c) = m(r, c).expand();
  return out;
}
}  // namespace

Pose Pose::operator*(const Pose& o) const { return {simplified(R.mul(o.R)), simplified(R.mul(o.p).add(p))}; }

Pose Pose::inverse() const {
  const GiNaC::matrix Rt = R.transpose();
  return {Rt, simplified(Rt.mul(p).mul_scalar(-1))};
}

ex snap_right_angle(const ex& angle) {
  if (!GiNaC::is_a<GiNaC::numeric>(angle) || !GiNaC::ex_to<GiNaC::numeric>(angle).is_real()) return angle;
  const double x = GiNaC::ex_to<GiNaC::numeric>(angle).to_double();
  const double quarter = std::acos(-1.0) / 2;
  const double k = std::round(x / quarter);
  if (std::abs(x - k * quarter) >= right_angle_tolerance || std::abs(k) > 8) return angle;
  return GiNaC::numeric(static_cast<long>(k), 2) * GiNaC::Pi;
}

Mat3 rotation_about(int axis, const ex& angle_written) {
  const ex angle = snap_right_angle(angle_written);
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  switch (axis) {
    case 0: return GiNaC::matrix(3, 3, GiNaC::lst{1, 0, 0, 0, c, -s, 0, s, c});
    case 1: return GiNaC::matrix(3, 3, GiNaC::lst{c, 0, s, 0, 1, 0, -s, 0, c});
    default: return GiNaC::matrix(3, 3, GiNaC::lst{c, -s, 0, s, c, 0, 0, 0, 1});
  }
}

Mat3 rotation_rpy(const ex& roll, const ex& pitch, const ex& yaw) {
  return simplified(rotation_about(2, yaw).mul(rotation_about(1, pitch)).mul(rotation_about(0, roll)));
}

Pose screw_motion(const GiNaC::matrix& S, const ex& theta) {
  const Vec3 w = vec3(S(0, 0), S(1, 0), S(2, 0)), v = vec3(S(3, 0), S(4, 0), S(5, 0));
  if (w(0, 0).is_zero() && w(1, 0).is_zero() && w(2, 0).is_zero())
    return {identity3(), vec3(v(0, 0) * theta, v(1, 0) * theta, v(2, 0) * theta)};
  const GiNaC::matrix W(3, 3, GiNaC::lst{0, -w(2, 0), w(1, 0), w(2, 0), 0, -w(0, 0), -w(1, 0), w(0, 0), 0});
  const GiNaC::matrix W2 = W.mul(W);
  const ex s = GiNaC::sin(theta), c = GiNaC::cos(theta);
  const GiNaC::matrix R = identity3().add(W.mul_scalar(s)).add(W2.mul_scalar(1 - c));
  const GiNaC::matrix G = identity3().mul_scalar(theta).add(W.mul_scalar(1 - c)).add(W2.mul_scalar(theta - s));
  return Pose{simplified(R), simplified(G.mul(v))};
}

std::vector<Body> Joint::bodies() const {
  std::vector<Body> out{link};
  out.insert(out.end(), attached.begin(), attached.end());
  return out;
}

int Model::coordinates() const {
  return static_cast<int>(std::count_if(joints.begin(), joints.end(), [](const Joint& j) { return !j.mimic; }));
}

int Model::coordinate(int joint) const {
  const Joint& j = joints.at(static_cast<std::size_t>(joint));
  const int own = j.mimic ? j.mimic->source : joint;
  if (own < 0 || own >= dof() || joints[static_cast<std::size_t>(own)].mimic)
    throw std::logic_error("Model::coordinate: joint " + std::to_string(joint + 1) + " is coupled to no independent joint");
  return static_cast<int>(std::count_if(joints.begin(), joints.begin() + own, [](const Joint& k) { return !k.mimic; }));
}

std::vector<int> Model::velocity_parents() const {
  const int base_entries = floating_base ? 6 : 0, n = nv();
  // linked[a][b]: entries a and b of v move a common body, so M(a, b) may be nonzero; then the
  // fill-in of the elimination from the last entry up.
  std::vector<std::vector<char>> linked(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(n), 0));
  const auto link = [&](int a, int b) {
    linked[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = 1;
    linked[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = 1;
  };
  for (int a = 0; a < base_entries; ++a)
    for (int b = 0; b < n; ++b) link(a, b);
  // Two joints move a common body where one is on the other's path to the base.
  for (int i = 0; i < dof(); ++i)
    for (int j : path_to(i)) link(base_entries + coordinate(i), base_entries + coordinate(j));
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  for (int k = n - 1; k >= 0; --k) {
    std::vector<int> row;
    for (int j = 0; j < k; ++j)
      if (linked[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]) row.push_back(j);
    if (row.empty()) continue;
    parent[static_cast<std::size_t>(k)] = row.back();
    for (int a : row)
      for (int b : row) link(a, b);
  }
  return parent;
}

ex Model::multiplier(int joint) const {
  const Joint& j = joints.at(static_cast<std::size_t>(joint));
  return j.mimic ? j.mimic->multiplier : ex(1);
}

ex Model::offset(int joint) const {
  const Joint& j = joints.at(static_cast<std::size_t>(joint));
  return j.mimic ? j.mimic->offset : ex(0);
}

int Model::independent_joint(int k) const {
  for (int i = 0, seen = 0; i < dof(); ++i)
    if (!joints[static_cast<std::size_t>(i)].mimic && seen++ == k) return i;
  throw std::logic_error("Model::independent_joint: no coordinate " + std::to_string(k));
}

bool Model::coupled() const {
  return std::any_of(joints.begin(), joints.end(), [](const Joint& j) { return j.mimic.has_value(); });
}

GiNaC::matrix Model::coupling() const {
  GiNaC::matrix G(static_cast<unsigned>(dof()), static_cast<unsigned>(coordinates()));
  for (int i = 0; i < dof(); ++i) G(static_cast<unsigned>(i), static_cast<unsigned>(coordinate(i))) = multiplier(i);
  return G;
}

bool Model::is_chain() const {
  for (int i = 0; i < dof(); ++i)
    if (joints[static_cast<std::size_t>(i)].parent != i - 1) return false;
  return true;
}

bool Model::depth_first() const {
  for (int i = 0; i < dof(); ++i) {
    const int p = joints[static_cast<std::size_t>(i)].parent;
    int a = i - 1;
    while (a >= 0 && a != p) a = joints[static_cast<std::size_t>(a)].parent;
    if (p < -1 || a != p) return false;
  }
  if (tips.empty()) return false;
  for (const Frame& t : tips)
    if (t.link < -1 || t.link >= dof()) return false;
  return true;
}

Text Model::link_name(int i) const { return i < 0 ? "the base" : joints[static_cast<std::size_t>(i)].link_name; }

std::vector<int> Model::subtree(int i) const {
  std::vector<int> below{i};
  for (int k = i + 1; k < dof(); ++k) {
    const std::vector<int> path = path_to(k);
    if (std::find(path.begin(), path.end(), i) == path.end()) break;
    below.push_back(k);
  }
  return below;
}

std::vector<int> Model::path_to(int i) const {
  std::vector<int> path;
  for (int k = i; k >= 0; k = joints[static_cast<std::size_t>(k)].parent) path.insert(path.begin(), k);
  return path;
}

bool Model::has_friction() const {
  for (const auto& j : joints)
    if (!j.viscous.is_zero() || !j.coulomb.is_zero()) return true;
  return false;
}

GiNaC::exmap Model::defaults() const {
  GiNaC::exmap values;
  for (const auto& p : parameters) values[p.symbol] = GiNaC::numeric(p.value);
  return values;
}

const Parameter* Model::parameter(const std::string& parameter_name) const {
  for (const auto& p : parameters)
    if (p.name == parameter_name) return &p;
  return nullptr;
}

namespace {
const std::set<std::string>& greek() {
  static const std::set<std::string> names = {"alpha", "beta",  "gamma", "delta", "epsilon", "zeta",  "eta",
                                              "theta", "iota",  "kappa", "lambda", "mu",     "nu",    "xi",
                                              "rho",   "sigma", "tau",   "upsilon", "phi",   "chi",   "psi",
                                              "omega", "Gamma", "Delta", "Theta", "Lambda",  "Xi",    "Pi",
                                              "Sigma", "Phi",   "Psi",   "Omega"};
  return names;
}
std::string latex_base(const std::string& base) { return greek().count(base) ? "\\" + base : base; }

/// Splits "theta12" into ("theta", "12") and "L_1" into ("L", "1").
std::pair<std::string, std::string> split_index(const std::string& name) {
  std::size_t end = name.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  std::string base = name.substr(0, end), index = name.substr(end);
  if (!index.empty() && !base.empty() && base.back() == '_') base.pop_back();
  if (base.empty()) return {name, ""};
  return {base, index};
}
}  // namespace

std::string latex_name(const std::string& base, const std::string& index, int dots) {
  std::string s = latex_base(base);
  if (dots == 1) s = "\\dot{" + s + "}";
  if (dots == 2) s = "\\ddot{" + s + "}";
  if (!index.empty()) s += "_{" + index + "}";
  return s;
}

namespace {
/// A word of a subscript: Greek by name, upright from three letters, its trailing digits apart
/// by a comma (zz2 -> zz,2).
std::string subscript_word(const std::string& word) {
  const auto [letters, digits] = split_index(word);
  std::string out = letters;
  if (greek().count(letters)) out = "\\" + letters;
  else if (letters.size() >= 3) out = "\\mathrm{" + letters + "}";
  return digits.empty() ? out : out + "," + digits;
}
}  // namespace

std::string symbol_latex(const std::string& name) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : name + "_") {
    if (c != '_') {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  if (words.empty()) return name;
  // The first word: a Greek letter's name or one letter, the rest of its letters and its digits
  // the first subscript (lc1 -> l, c1; theta2 -> \theta, 2); a word of four letters or more
  // (mass) is a name of its own, upright.
  const auto [letters, digits] = split_index(words[0]);
  std::string symbol, first;
  if (greek().count(letters)) {
    symbol = "\\" + letters, first = digits;
  } else {
    if (letters.size() >= 4) {
      symbol = "\\mathrm{" + letters + "}", first = digits;
    } else {
      // lc1 -> l_{c1}; Izz2 -> I_{zz,2}
      const std::string rest = letters.substr(1);
      symbol = letters.substr(0, 1), first = rest.size() >= 2 && !digits.empty() ? rest + "," + digits : rest + digits;
    }
  }
  std::vector<std::string> subscripts;
  if (!first.empty()) subscripts.push_back(first);
  for (std::size_t k = 1; k < words.size(); ++k) subscripts.push_back(subscript_word(words[k]));
  if (subscripts.empty()) return symbol;
  std::string out = symbol + "_{";
  for (std::size_t k = 0; k < subscripts.size(); ++k) out += (k ? "," : "") + subscripts[k];
  return out + "}";
}

std::string latex_symbol_problem(const std::string& tex) {
  if (tex.find_first_not_of(" \t") == std::string::npos) return "expected LaTeX for math mode, found nothing";
  if (tex.size() > 64) return "expected at most 64 characters of LaTeX, found " + std::to_string(tex.size());
  int depth = 0;
  for (const char c : tex) {
    if (c == '\n' || c == '\r' || static_cast<unsigned char>(c) < 0x20) return "expected one line of LaTeX";
    if (std::string("$%#&~").find(c) != std::string::npos)
      return std::string("'") + c + "' cannot appear in a symbol's LaTeX (math mode, one symbol)";
    if (c == '{') ++depth;
    if (c == '}' && --depth < 0) return "a '}' closes no '{'";
  }
  if (depth != 0) return "a '{' is not closed";
  // It becomes LaTeX in print's and the report's outputs, so only a small vocabulary of math is
  // allowed: letters, digits, punctuation, and the control words below (no command that could
  // read, write or define anything).
  static const std::set<std::string> allowed = {
      "alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta", "theta", "vartheta", "iota",
      "kappa", "lambda", "mu", "nu", "xi", "pi", "varpi", "rho", "varrho", "sigma", "varsigma", "tau", "upsilon",
      "phi", "varphi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon",
      "Phi", "Psi", "Omega", "ell", "mathrm", "mathit", "mathbf", "mathsf", "mathcal", "boldsymbol", "bar", "hat",
      "tilde", "dot", "ddot", "vec", "prime", "text"};
  for (std::size_t k = 0; k < tex.size(); ++k) {
    const char c = tex[k];
    if (c != '\\') {
      if (!std::isalnum(static_cast<unsigned char>(c)) && std::string(" _^{},'.+-()[]|/*=<>:;!").find(c) == std::string::npos)
        return std::string("'") + c + "' cannot appear in a symbol's LaTeX (letters, digits and _ ^ { } , ' . + - only)";
      continue;
    }
    std::size_t e = k + 1;
    while (e < tex.size() && std::isalpha(static_cast<unsigned char>(tex[e]))) ++e;
    const std::string command = tex.substr(k + 1, e - k - 1);
    if (command.empty()) {
      // \, \; \! and \  (spacing) only
      if (e < tex.size() && std::string(",;! ").find(tex[e]) != std::string::npos) {
        k = e;
        continue;
      }
      return "a backslash must start a control word (a Greek letter, \\mathrm, ...) or a space (\\,)";
    }
    if (!allowed.count(command))
      return "\\" + command + " is not allowed in a symbol's LaTeX (Greek letters, \\ell, \\mathrm, \\mathbf, \\bar, \\hat, \\dot, ... only)";
    k = e - 1;
  }
  return "";
}

GiNaC::symbol make_symbol(const std::string& name) { return GiNaC::symbol(name, symbol_latex(name)); }

void make_joint_symbols(Joint& joint, const std::string& coordinate) {
  const auto [base, index] = split_index(coordinate);
  joint.q = GiNaC::symbol(coordinate, latex_name(base, index, 0));
  joint.qd = GiNaC::symbol(base + "d" + index, latex_name(base, index, 1));
  joint.qdd = GiNaC::symbol(base + "dd" + index, latex_name(base, index, 2));
}

std::string shortest_decimal(double x) {
  if (x == 0) return "0";  // also -0
  char buf[40];
  if (!std::isfinite(x)) {
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }
  // The fewest significant digits that read back to x: those of the shortest round-trip form
  // (std::to_chars), leading and trailing zeros aside; then printf's %g at that precision, which
  // rounds x correctly and so reads back too.
  const std::to_chars_result shortest = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  int digits = 0, pending_zeros = 0;
  for (const char* c = buf; c < shortest.ptr && *c != 'e'; ++c) {
    if (*c < '0' || *c > '9') continue;
    if (*c == '0') {
      if (digits > 0) ++pending_zeros;
    } else {
      digits += pending_zeros + 1;
      pending_zeros = 0;
    }
  }
  // %g at precision p writes an exponent from 10^p on ("1e+01" for 10 at p = 1): below 10^6, as
  // %g does at its default precision, the digits before the point are kept ("10", "150").
  const char* e = std::find(static_cast<const char*>(buf), static_cast<const char*>(shortest.ptr), 'e');
  int exponent = 0;  // to_chars writes no terminating NUL: the exponent is read up to its end
  if (e < shortest.ptr) std::from_chars(e + (e[1] == '+' ? 2 : 1), shortest.ptr, exponent);
  const int precision = exponent >= 0 && exponent < 6 ? std::max(digits, exponent + 1) : std::max(digits, 1);
  std::snprintf(buf, sizeof buf, "%.*g", precision, x);
  return buf;
}

GiNaC::numeric decimal(double x) {
  if (!std::isfinite(x)) throw std::logic_error("decimal(): not finite; the readers refuse such values");
  if (x == std::floor(x) && std::abs(x) < 1e15) return GiNaC::numeric(static_cast<long>(x));
  return GiNaC::numeric(shortest_decimal(x).c_str());
}

double evaluate(const ex& e, const GiNaC::exmap& values) {
  const ex v = e.subs(values).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw std::domain_error("does not evaluate to a real number");
  const double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  if (!std::isfinite(d)) throw std::domain_error("is not finite");
  return d;
}

Eigen::Vector3d evaluate_vec3(const Vec3& v, const GiNaC::exmap& values) {
  return {evaluate(v(0, 0), values), evaluate(v(1, 0), values), evaluate(v(2, 0), values)};
}

std::string affine_text(double a, const std::string& x, double b) {
  std::string out = a == 1 ? x : a == -1 ? "-" + x : shortest_decimal(a) + " " + x;
  if (b != 0) out += (b < 0 ? " - " : " + ") + shortest_decimal(std::abs(b));
  return out;
}

Eigen::Matrix3d evaluate_mat3(const Mat3& m, const GiNaC::exmap& values) {
  Eigen::Matrix3d out;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) out(r, c) = evaluate(m(r, c), values);
  return out;
}

DynamicsScale dynamics_scale(const Model& model, const GiNaC::exmap& values, double travel) {
  const int ov = model.nv() - model.coordinates();
  DynamicsScale out;
  out.inertia.assign(static_cast<std::size_t>(model.nv()), 0.0);
  // Each joint's origin, its axis (a unit vector; a prismatic joint's direction) and the point of
  // its axis closest to {j_i}'s origin, r = w x v (zero where the axis passes through it).
  std::vector<Eigen::Vector3d> origin(model.joints.size()), axis(model.joints.size()), point(model.joints.size());
  // A coupled joint's terms enter its coordinate's entry times the square of its multiplier.
  const auto lever = [&](int i) {
    const double a = evaluate(model.multiplier(i), values);
    return a * a;
  };
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& j = model.joints[i];
    origin[i] = evaluate_vec3(j.origin.p, values);
    Eigen::Matrix<double, 6, 1> S;
    for (unsigned k = 0; k < 6; ++k) S[k] = evaluate(j.screw(k, 0), values);
    const bool rotation = traits(j.type).rotation;
    axis[i] = (rotation ? S.head<3>() : S.tail<3>()).normalized();
    point[i] = rotation ? Eigen::Vector3d(S.head<3>().cross(S.tail<3>())) : Eigen::Vector3d::Zero();
    out.inertia[static_cast<std::size_t>(ov + model.coordinate(static_cast<int>(i)))] +=
        std::abs(evaluate(j.armature, values)) * lever(static_cast<int>(i));
  }
  // A body's centre of mass in the frame of each joint that moves it: the vector `near` (fixed in
  // that frame) plus at most `far` more (turned by the joints between). Its distance from that
  // joint's axis is at most |near| off the axis plus `far`: what the joint's M entry squares.
  const auto add = [&](const Body& b, int link) {
    const double m = std::abs(evaluate(b.mass, values)), I = evaluate_mat3(b.inertia, values).norm();
    Eigen::Vector3d near = evaluate_vec3(b.com, values);
    double far = 0;
    for (int i = link; i >= 0; i = model.joints[static_cast<std::size_t>(i)].parent) {
      const auto k = static_cast<std::size_t>(i);
      const bool rotation = traits(model.joints[k].type).rotation;
      const Eigen::Vector3d x = near - point[k];
      const double off_axis = (x - x.dot(axis[k]) * axis[k]).norm() + far;
      // A rotation's entry sums m |x_perp|^2, a translation's m: its lever arm is 1.
      out.inertia[static_cast<std::size_t>(ov + model.coordinate(i))] += (rotation ? m * off_axis * off_axis + I : m) * lever(i);
      far += near.norm() + 2 * point[k].norm() + (rotation ? 0.0 : travel);
      near = origin[k];
    }
    const double reach = near.norm() + far;
    out.inertia_from_base += m * reach * reach + I;
    out.mass_reach += m * reach;
    out.mass += m;
  };
  if (model.floating_base) add(model.base, -1);
  for (std::size_t i = 0; i < model.joints.size(); ++i)
    for (const Body& b : model.joints[i].bodies()) add(b, static_cast<int>(i));
  for (int k = 0; k < ov; ++k) out.inertia[static_cast<std::size_t>(k)] = out.inertia_from_base + out.mass;
  // A tip's way from the base, also to and back from each link's centre of mass on it (where the
  // runtime states the link's frame, model/to_runtime.hpp).
  for (const Frame& tip : model.tips) {
    double reach = evaluate_vec3(tip.pose.p, values).norm();
    for (int i = tip.link; i >= 0; i = model.joints[static_cast<std::size_t>(i)].parent) {
      const auto k = static_cast<std::size_t>(i);
      reach += origin[k].norm() + 2 * point[k].norm() + (traits(model.joints[k].type).rotation ? 0.0 : travel) +
               2 * evaluate_vec3(model.joints[k].link.com, values).norm();
    }
    out.tip_reach.push_back(reach);
  }
  return out;
}

}  // namespace eomgen::model
