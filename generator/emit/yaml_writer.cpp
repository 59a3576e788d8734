#include "emit/yaml_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "description/yaml_description.hpp"
#include "emit/escape.hpp"
#include "error.hpp"

namespace eomgen::emit {

namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

// ---------------------------------------------------------------------------------------------
// Expressions

constexpr double kPi = 3.14159265358979323846;

enum Precedence { sum = 1, product = 2, power_ = 3, atom = 4 };

struct Printed {
  std::string text;
  int precedence;
};

Printed print(const ex& e);

std::string in_context(const ex& e, int context) {
  const Printed p = print(e);
  return p.precedence < context ? "(" + p.text + ")" : p.text;
}

std::string rational_text(const numeric& n) {
  std::ostringstream s;
  s << ex(n);
  return s.str();
}

Printed print_number(const numeric& n) {
  if (!n.is_real()) {
    std::ostringstream s;
    s << ex(n);
    return {s.str(), sum};
  }
  const bool negative = n < 0;
  if (n.is_integer()) return {rational_text(n), negative ? sum : atom};
  if (n.is_rational()) {
    std::ostringstream s;
    s << ex(n);
    return {s.str(), negative ? sum : product};
  }
  return {model::shortest_decimal(n.to_double()), negative ? sum : atom};
}

/// coefficient * numerator / denominator, with the coefficient's sign in front.
Printed print_product(numeric coefficient, const std::vector<ex>& numerator, const std::vector<ex>& denominator) {
  std::vector<std::string> top, bottom;
  std::vector<int> bottom_precedence;
  const bool negative = coefficient.is_real() && coefficient < 0;
  if (negative) coefficient = -coefficient;
  if (coefficient.is_rational()) {
    const numeric p = coefficient.numer(), q = coefficient.denom();
    if (p != 1) top.push_back(rational_text(p));
    if (q != 1) {
      bottom.push_back(rational_text(q));
      bottom_precedence.push_back(atom);
    }
  } else {
    top.push_back(in_context(coefficient, product));
  }
  for (const ex& f : numerator) top.push_back(in_context(f, product));
  for (const ex& f : denominator) {
    bottom.push_back(in_context(f, product));
    bottom_precedence.push_back(print(f).precedence);
  }
  std::string text;
  for (std::size_t i = 0; i < top.size(); ++i) text += (i ? "*" : "") + top[i];
  if (top.empty()) text = "1";
  if (bottom.size() == 1) {
    const bool plain = bottom_precedence.front() >= power_ || bottom.front().front() == '(';
    text += "/" + (plain ? bottom.front() : "(" + bottom.front() + ")");
  } else if (bottom.size() > 1) {
    std::string b;
    for (std::size_t i = 0; i < bottom.size(); ++i) b += (i ? "*" : "") + bottom[i];
    text += "/(" + b + ")";
  }
  const bool single = top.size() == 1 && bottom.empty() && numerator.size() == 1;
  if (negative) return {"-" + text, sum};
  return {text, single ? print(numerator.front()).precedence : product};
}

/// A factor with a negative rational exponent goes below the fraction bar.
bool split_factor(const ex& f, std::vector<ex>& numerator, std::vector<ex>& denominator) {
  if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_rational() &&
      ex_to<numeric>(f.op(1)) < 0) {
    denominator.push_back(GiNaC::pow(f.op(0), -f.op(1)));
    return true;
  }
  numerator.push_back(f);
  return false;
}

Printed print(const ex& e) {
  if (is_a<numeric>(e)) return print_number(ex_to<numeric>(e));
  if (is_a<GiNaC::symbol>(e)) return {ex_to<GiNaC::symbol>(e).get_name(), atom};
  if (is_a<GiNaC::constant>(e)) {
    if (e.is_equal(GiNaC::Pi)) return {"pi", atom};
    std::ostringstream s;
    s << e;
    return {s.str(), atom};
  }
  if (is_a<GiNaC::add>(e)) {
    std::string text;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const std::string term = in_context(e.op(i), sum);
      if (i == 0) text = term;
      else if (!term.empty() && term[0] == '-') text += " - " + term.substr(1);
      else text += " + " + term;
    }
    return {text, sum};
  }
  if (is_a<GiNaC::mul>(e)) {
    numeric coefficient = 1;
    std::vector<ex> numerator, denominator;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex f = e.op(i);
      if (is_a<numeric>(f)) coefficient *= ex_to<numeric>(f);
      else split_factor(f, numerator, denominator);
    }
    return print_product(coefficient, numerator, denominator);
  }
  if (is_a<GiNaC::power>(e)) {
    const ex base = e.op(0), exponent = e.op(1);
    if (exponent.is_equal(numeric(1, 2))) return {"sqrt(" + print(base).text + ")", atom};
    std::vector<ex> numerator, denominator;
    if (split_factor(e, numerator, denominator)) return print_product(1, numerator, denominator);
    return {in_context(base, atom) + "^" + in_context(exponent, atom), power_};
  }
  if (is_a<GiNaC::function>(e)) {
    std::string text = ex_to<GiNaC::function>(e).get_name() + "(";
    for (std::size_t i = 0; i < e.nops(); ++i) text += (i ? ", " : "") + print(e.op(i)).text;
    return {text + ")", atom};
  }
  std::ostringstream s;
  s << e;
  return {s.str(), sum};
}

// ---------------------------------------------------------------------------------------------
// Rotations as roll-pitch-yaw

bool has_symbols(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_symbols(e.op(i))) return true;
  return false;
}
bool has_floats(const ex& e) {
  if (is_a<numeric>(e)) return !ex_to<numeric>(e).is_rational();
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_floats(e.op(i))) return true;
  return false;
}

bool same_rotation(const model::Mat3& a, const model::Mat3& b) {
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      if (!(a(r, c) - b(r, c)).expand().normal().is_zero()) return false;
  return true;
}

/// Roll, pitch, yaw of R = Rz(y) Ry(p) Rx(r). The pitch from the first column, the yaw from it
/// unless the pitch is +-pi/2 (then the yaw is 0 and the roll takes the whole turn), and the roll
/// from what is left, so that the three reproduce R even close to that gimbal case.
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  const double c = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), c);
  const double yaw = c < 1e-12 ? 0.0 : std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d rest = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix()
                                   .transpose() *
                               R;
  const double roll = std::atan2(rest(2, 1) - rest(1, 2), rest(1, 1) + rest(2, 2));
  return {roll, pitch, yaw};
}

/// An angle that is a simple multiple of pi, exactly, when R is exact and that multiple fits.
ex exact_angle(double angle) {
  for (int d : {1, 2, 3, 4, 6, 12}) {
    const double k = angle / kPi * d;
    const double kr = std::round(k);
    if (std::abs(k - kr) < 1e-9) return numeric(static_cast<long>(kr), d) * GiNaC::Pi;
  }
  return numeric(angle);
}

std::vector<ex> rpy_text(const model::Mat3& R, const std::string& what) {
  bool symbolic = false, floats = false;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) {
      symbolic = symbolic || has_symbols(R(r, c));
      floats = floats || has_floats(R(r, c));
    }
  if (!symbolic) {
    Eigen::Matrix3d Rn;
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned c = 0; c < 3; ++c)
        Rn(static_cast<int>(r), static_cast<int>(c)) = ex_to<numeric>(R(r, c).evalf()).to_double();
    const Eigen::Vector3d a = rpy_of(Rn);
    if (!floats) {
      const std::vector<ex> exact = {exact_angle(a[0]), exact_angle(a[1]), exact_angle(a[2])};
      if (same_rotation(model::rotation_rpy(exact[0], exact[1], exact[2]), R)) return exact;
    }
    return {numeric(a[0]), numeric(a[1]), numeric(a[2])};
  }
  // Symbolic: the angles are among the arguments of the sines and cosines in R.
  std::set<ex, GiNaC::ex_is_less> candidates = {0, GiNaC::Pi / 2, -GiNaC::Pi / 2, GiNaC::Pi};
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) {
      GiNaC::exset found;
      R(r, c).find(GiNaC::sin(GiNaC::wild()), found);
      R(r, c).find(GiNaC::cos(GiNaC::wild()), found);
      for (const ex& f : found) {
        candidates.insert(f.op(0));
        candidates.insert(-f.op(0));
      }
    }
  for (const ex& roll : candidates)
    for (const ex& pitch : candidates)
      for (const ex& yaw : candidates)
        if (same_rotation(model::rotation_rpy(roll, pitch, yaw), R)) return {roll, pitch, yaw};
  throw EmitError("convert", "the rotation of " + what +
                                     " is symbolic and not a roll-pitch-yaw of the model's angles");
}

// ---------------------------------------------------------------------------------------------
// The document

YAML::Emitter& operator<<(YAML::Emitter& out, const ex& e) { return out << expression_text(e); }

void vector3(YAML::Emitter& out, const ex& x, const ex& y, const ex& z) {
  out << YAML::Flow << YAML::BeginSeq << x << y << z << YAML::EndSeq;
}
void vector3(YAML::Emitter& out, const GiNaC::matrix& v) { vector3(out, v(0, 0), v(1, 0), v(2, 0)); }
void vector3(YAML::Emitter& out, const std::vector<ex>& v) { vector3(out, v[0], v[1], v[2]); }

bool zero(const ex& e) { return e.is_zero(); }
bool zero_vec(const GiNaC::matrix& v) {
  for (unsigned k = 0; k < v.rows(); ++k)
    if (!zero(v(k, 0).expand())) return false;
  return true;
}

void pose(YAML::Emitter& out, const model::Pose& p, const std::string& what) {
  out << YAML::Key << "xyz" << YAML::Value;
  vector3(out, p.p);
  out << YAML::Key << "rpy" << YAML::Value;
  vector3(out, rpy_text(p.R, what));
}

/// A link: name, mass, centre of mass (`com`, in the frame it is stated in) and inertia.
void link(YAML::Emitter& out, const model::Text& name, const model::Body& body, const model::Vec3& com) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value;
  emit::escape::yaml(out, name);
  out << YAML::Key << "mass" << YAML::Value << body.mass;
  out << YAML::Key << "com" << YAML::Value;
  vector3(out, com);
  const model::Mat3& I = body.inertia;
  out << YAML::Key << "inertia" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "ixx" << YAML::Value << I(0, 0) << YAML::Key << "iyy" << YAML::Value << I(1, 1);
  out << YAML::Key << "izz" << YAML::Value << I(2, 2) << YAML::Key << "ixy" << YAML::Value << I(0, 1);
  out << YAML::Key << "ixz" << YAML::Value << I(0, 2) << YAML::Key << "iyz" << YAML::Value << I(1, 2);
  out << YAML::EndMap;
  out << YAML::EndMap;
}

}  // namespace

std::string expression_text(const ex& e) { return print(e).text; }

std::string write_yaml(const model::Model& m) {
  // The frames form puts a rotation's axis through the joint frame's origin: a screw whose line
  // misses it moves the frame onto the line (the closest point r = w x v), which shifts the
  // centre of mass, the origins of the joints it carries and the tips on its link by -r. A screw
  // with a pitch has no frames form.
  std::vector<model::Pose> origins;
  std::vector<model::Vec3> axes, coms;
  std::vector<model::Pose> tips;
  for (const model::Frame& t : m.tips) tips.push_back(t.pose);
  for (const model::Joint& j : m.joints) {
    origins.push_back(j.origin);
    coms.push_back(j.link.com);
  }
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const model::Joint& j = m.joints[i];
    const model::Vec3 w = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    const model::Vec3 v = model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0));
    if (!model::traits(j.type).rotation) {  // the frames form's axis is the translation's direction
      if (!zero_vec(w))
        throw EmitError("convert", "joint " + emit::escape::terminal(j.name) + " is " + model::traits(j.type).name + " with a rotation");
      axes.push_back(v);
      continue;
    }
    axes.push_back(w);
    if (zero_vec(v)) continue;
    const ex pitch = (w(0, 0) * v(0, 0) + w(1, 0) * v(1, 0) + w(2, 0) * v(2, 0)).expand().normal();
    if (!pitch.is_zero())
      throw EmitError("convert", "joint " + emit::escape::terminal(j.name) + " has a screw with a pitch; the frames form has none");
    const model::Vec3 r = model::vec3((w(1, 0) * v(2, 0) - w(2, 0) * v(1, 0)).expand(),
                                      (w(2, 0) * v(0, 0) - w(0, 0) * v(2, 0)).expand(),
                                      (w(0, 0) * v(1, 0) - w(1, 0) * v(0, 0)).expand());
    const model::Pose back{model::identity3(), r.mul_scalar(-1)};
    origins[i] = origins[i] * model::Pose{model::identity3(), r};
    coms[i] = coms[i].sub(r);
    for (std::size_t k = i + 1; k < m.joints.size(); ++k)
      if (m.joints[k].parent == static_cast<int>(i)) origins[k] = back * origins[k];
    for (std::size_t t = 0; t < m.tips.size(); ++t)
      if (m.tips[t].link == static_cast<int>(i)) tips[t] = back * tips[t];
  }
  const auto link_name = [&](int i) {
    if (i < 0) return model::Text("base");
    const model::Joint& j = m.joints[static_cast<std::size_t>(i)];
    return j.link_name.empty() ? j.name + "_link" : j.link_name;
  };

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << m.name;
  if (!m.description.empty()) {
    out << YAML::Key << "description" << YAML::Value;
    emit::escape::yaml(out, m.description);
  }
  if (!m.parameters.empty()) {
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
    for (const model::Parameter& p : m.parameters) {
      out << YAML::Key << p.name << YAML::Value;
      if (p.unit.empty() && p.description.empty() && p.latex.empty()) {
        out << model::shortest_decimal(p.value);
        continue;
      }
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value << model::shortest_decimal(p.value);
      if (!p.unit.empty()) {
        out << YAML::Key << "unit" << YAML::Value;
        emit::escape::yaml(out, p.unit);
      }
      if (!p.description.empty()) {
        out << YAML::Key << "description" << YAML::Value;
        emit::escape::yaml(out, p.description);
      }
      if (!p.latex.empty()) {
        out << YAML::Key << "latex" << YAML::Value;
        emit::escape::yaml(out, model::Text(p.latex));
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "gravity" << YAML::Value;
  vector3(out, m.gravity);
  out << YAML::Key << "kinematics" << YAML::Value << "frames";
  if (m.floating_base) {
    // Its link by the description's name (a URDF's root link); `base` where it gave none.
    out << YAML::Key << "base" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << "floating";
    out << YAML::Key << "link" << YAML::Value;
    link(out, m.base_name.empty() ? model::Text("base") : m.base_name, m.base, m.base.com);
    out << YAML::EndMap;
  }
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const model::Joint& j = m.joints[i];
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value;
    emit::escape::yaml(out, j.name);
    if (j.parent != static_cast<int>(i) - 1) {  // a tree: not the joint listed just above
      out << YAML::Key << "parent" << YAML::Value;
      emit::escape::yaml(out, j.parent < 0 ? model::Text("base") : m.joints[static_cast<std::size_t>(j.parent)].name);
    }
    out << YAML::Key << "type" << YAML::Value << model::traits(j.type).name;
    if (j.q.get_name() != "q" + std::to_string(i + 1)) out << YAML::Key << "coordinate" << YAML::Value << j.q.get_name();
    out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginMap;
    pose(out, origins[i], "joint " + emit::escape::terminal(j.name) + "'s origin");
    out << YAML::EndMap;
    out << YAML::Key << "axis" << YAML::Value;
    vector3(out, axes[i]);
    if (!zero(j.viscous) || !zero(j.coulomb)) {
      out << YAML::Key << "friction" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (!zero(j.viscous)) out << YAML::Key << "viscous" << YAML::Value << j.viscous;
      if (!zero(j.coulomb)) out << YAML::Key << "coulomb" << YAML::Value << j.coulomb;
      out << YAML::EndMap;
    }
    if (!zero(j.armature)) out << YAML::Key << "armature" << YAML::Value << j.armature;
    const model::Limits& l = j.limits;
    if (l.lower || l.upper || l.velocity || l.effort) {
      out << YAML::Key << "limits" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (l.lower) out << YAML::Key << "lower" << YAML::Value << *l.lower;
      if (l.upper) out << YAML::Key << "upper" << YAML::Value << *l.upper;
      if (l.velocity) out << YAML::Key << "velocity" << YAML::Value << *l.velocity;
      if (l.effort) out << YAML::Key << "effort" << YAML::Value << *l.effort;
      out << YAML::EndMap;
    }
    if (j.mimic) {  // a coupled joint: its source, as resolved at load
      out << YAML::Key << "mimic" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "joint" << YAML::Value;
      emit::escape::yaml(out, m.joints[static_cast<std::size_t>(j.mimic->source)].name);
      if (!(j.mimic->multiplier - 1).is_zero()) out << YAML::Key << "multiplier" << YAML::Value << j.mimic->multiplier;
      if (!zero(j.mimic->offset)) out << YAML::Key << "offset" << YAML::Value << j.mimic->offset;
      out << YAML::EndMap;
    }
    out << YAML::Key << "link" << YAML::Value;
    link(out, link_name(static_cast<int>(i)), j.link, coms[i]);
    out << YAML::EndMap;  // joint
  }
  out << YAML::EndSeq;
  // One tip on the last link is `tip:`; several, or one elsewhere, a list of frames in links.
  if (m.tips.size() == 1 && m.tip().link == m.dof() - 1) {
    const model::Pose& tip = tips.front();
    const bool identity_tip = zero_vec(tip.p) && same_rotation(tip.R, model::identity3());
    if (!m.tip().name.empty() || !identity_tip) {
      out << YAML::Key << "tip" << YAML::Value << YAML::BeginMap;
      if (!m.tip().name.empty()) {
        out << YAML::Key << "name" << YAML::Value;
        emit::escape::yaml(out, m.tip().name);
      }
      pose(out, tip, "the tip");
      out << YAML::EndMap;
    }
  } else {
    out << YAML::Key << "tips" << YAML::Value << YAML::BeginSeq;
    for (std::size_t t = 0; t < m.tips.size(); ++t) {
      const model::Frame& tip = m.tips[t];
      const model::Text name = !tip.name.empty() ? tip.name : "tip" + std::to_string(t + 1);
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value;
      emit::escape::yaml(out, name);
      out << YAML::Key << "link" << YAML::Value;
      emit::escape::yaml(out, link_name(tip.link));
      pose(out, tips[t], "tip " + emit::escape::terminal(name));
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("write_yaml: " + out.GetLastError());
  std::string text = std::string(out.c_str()) + "\n";
  // What is written loads: moving a joint frame onto its axis (a DH frame 1e30 m from it) can
  // take a centre of mass, and the inertia about the frame, past the bounds the readers check.
  try {
    description::parse_yaml(text, "the YAML written");
  } catch (const DescriptionError& e) {
    model::Location where{emit::escape::terminal(m.source)};
    const std::string& field = e.field();
    if (field.rfind("joints[", 0) == 0) {
      const std::size_t index = std::strtoul(field.c_str() + 7, nullptr, 10);
      if (index < m.joints.size() && !m.joints[index].where.file.empty()) where = m.joints[index].where;
    }
    const std::string what = e.what();
    const std::string message = what.size() > e.subject().size() + 2 ? what.substr(e.subject().size() + 2) : what;
    throw DescriptionError(where, "",
                           "as eomgen's YAML (the frames form, each joint frame on its axis) this robot would be refused: " +
                               (field.empty() ? "" : field + ": ") + message);
  }
  return text;
}

}  // namespace eomgen::emit
