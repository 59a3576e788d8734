#include "description/yaml_description.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Dense>

#include <algorithm>
#include <functional>
#include <memory>
#include <cctype>
#include <regex>
#include <set>
#include <sstream>

#include "description/checks.hpp"
#include "description/expression.hpp"
#include "description/input_file.hpp"
#include "description/names.hpp"
#include "description/tree.hpp"
#include "error.hpp"
#include "description/inertia.hpp"

namespace eomgen::description {

using model::ex;
using model::Location;

namespace {

const std::set<std::string>& function_names() { return expression_functions(); }

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return quote(n.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

class Reader {
 public:
  Reader(std::string file, const LoadOptions& options) : file_(std::move(file)), options_(options), angles_(options) {
    symbols_["pi"] = GiNaC::Pi;
  }

  model::Model read(const YAML::Node& root) {
    if (root.IsNull()) throw DescriptionError({file_, 1, 1}, "", "empty file: expected a robot description (a map with name, kinematics, joints)");
    if (!root.IsMap()) fail(root, "", "expected a map with name, kinematics and joints, found " + describe(root));
    keys(root, "", {"name", "description", "parameters", "gravity", "kinematics", "convention", "base", "joints", "tip", "tips"});
    model::Model m;
    m.source = file_;
    m.format = "YAML (eomgen's own format), read by yaml-cpp";
    m.name = identifier(root["name"], "name", IdentifierUse::robot, scalar(require(root, "name", ""), "name"));
    if (root["description"]) m.description = scalar(root["description"], "description");
    if (root["parameters"]) read_parameters(root["parameters"], m);
    defaults_ = m.defaults();
    if (root["gravity"]) m.gravity = vector3(root["gravity"], "gravity");

    const YAML::Node kin = require(root, "kinematics", "");
    const std::string form = scalar(kin, "kinematics");
    if (form != "frames" && form != "dh" && form != "poe")
      fail(kin, "kinematics", "expected frames, dh or poe, found " + quote(form) + did_you_mean(form, {"frames", "dh", "poe"}));
    form_ = form;
    if (form == "dh") {
      const YAML::Node conv = require(root, "convention", "");
      const std::string c = scalar(conv, "convention");
      if (c != "standard" && c != "modified")
        fail(conv, "convention", "expected standard or modified, found " + quote(c) + did_you_mean(c, {"standard", "modified"}));
      modified_dh_ = c == "modified";
    } else if (root["convention"]) {
      fail(root["convention"], "convention", "applies to kinematics: dh only (this file is " + form + ")");
    }

    if (root["base"]) read_base(root["base"], m);
    // The tree builder sums each moving link's fixed links into it, resolves mimic joints and
    // checks the whole; this reader keeps what only the YAML has (DH, poe homes, its tips).
    LoadOptions tree_options = options_;
    tree_options.floating_base = m.floating_base;
    tree_ = std::make_unique<TreeBuilder>(Location{file_}, tree_options, Summation::exact, defaults_);
    root_link_ = m.base_name.empty() ? std::string("base") : m.base_name.raw();
    LinkSpec base;
    base.name = root_link_;
    base.where = root["base"] ? where(root["base"]) : Location{file_};
    base.field = "base.link";
    base.body = m.base;
    base.checked = true;
    tree_->add_root(base);
    const YAML::Node joints = require(root, "joints", "");
    if (!joints.IsSequence()) fail(joints, "joints", "expected a list of joints, found " + describe(joints));
    read_joints(joints, m);
    if (root["tip"] && root["tips"]) fail(root["tips"], "tips", "give either tip (one) or tips (a list), not both");
    if (root["tips"])
      read_tips(root["tips"], m);
    else
      default_tips(root["tip"], m);
    problems_.raise();
    angles_.finish(warnings_);
    for (const std::string& w : warnings_) tree_->warn(w);

    model::Model header = m;
    header.joints.clear();
    header.warnings.clear();
    model::Model built = tree_->finish(header);
    if (built.dof() != m.dof())
      throw std::logic_error("YAML reader: the tree builder found " + std::to_string(built.dof()) + " joints, the reader " +
                             std::to_string(m.dof()));
    for (int i = 0; i < m.dof(); ++i)
      if (built.joints[static_cast<std::size_t>(i)].name != m.joints[static_cast<std::size_t>(i)].name ||
          built.joints[static_cast<std::size_t>(i)].parent != m.joints[static_cast<std::size_t>(i)].parent)
        throw std::logic_error("YAML reader: the tree builder ordered joint " + std::to_string(i) + " differently");
    built.tips = m.tips;            // as the YAML states them (or its defaults)
    built.base_name = m.base_name;  // only when the file names it
    return built;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& message) const {
    throw DescriptionError(where(n), field, message);
  }
  Location where(const YAML::Node& n) const {
    const YAML::Mark mark = n.Mark();
    if (mark.line < 0) return {file_};
    return {file_, mark.line + 1, mark.column + 1};
  }

  /// Fails on a key that is not allowed (with a hint) or repeated.
  void keys(const YAML::Node& map, const std::string& field, const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, field, "expected a map, found " + describe(map));
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      const std::string path = field.empty() ? key : field + "." + key;
      if (!seen.insert(key).second) fail(kv.first, path, "duplicate key");
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(kv.first, path, "unknown field" + did_you_mean(key, allowed) + "; expected one of " + join(allowed));
    }
  }
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& field) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, field.empty() ? key : field + "." + key, "missing field");
    return n;
  }
  /// Every text the file gives goes through here: valid UTF-8, or refused where it is.
  std::string scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a single value, found " + describe(n));
    if (const auto problem = text_problem(n.Scalar())) fail(n, field, *problem);
    return n.Scalar();
  }

  /// A joint's, a link's or a frame's name (description/names.hpp).
  std::string name(const YAML::Node& n, const std::string& field) const {
    std::string text = scalar(n, field);
    if (const auto problem = name_problem(text)) fail(n, field, *problem);
    return text;
  }

  /// A name that becomes an identifier in the outputs.
  std::string identifier(const YAML::Node& n, const std::string& field, IdentifierUse use, const std::string& text) const {
    if (const auto problem = identifier_problem(text, use)) fail(n, field, *problem);
    return text;
  }

  /// A number or an expression over the parameters; it must evaluate to a finite real number.
  /// `bounded`: within max_magnitude (every number the dynamics use; limits need only be finite).
  ex expression(const YAML::Node& n, const std::string& field, bool bounded = true) const {
    const std::string text = scalar(n, field);
    static const std::regex word("[A-Za-z_][A-Za-z0-9_]*");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator(); ++it) {
      const std::string w = it->str();
      const auto pos = static_cast<std::size_t>(it->position());
      // Digits before a letter belong to a number such as 1e-3.
      if (pos > 0 && (std::isdigit(static_cast<unsigned char>(text[pos - 1])) || text[pos - 1] == '.')) continue;
      if (symbols_.count(w) || function_names().count(w)) continue;
      std::vector<std::string> names;
      for (const auto& s : symbols_) names.push_back(s.first);
      fail(n, field, "undefined parameter '" + w + "'" + did_you_mean(w, names) +
                         (names.size() > 1 ? "; parameters are " + join(names) : "; no parameters are defined"));
    }
    if (const auto problem = expression_problem(text)) fail(n, field, *problem);
    ex e;
    try {
      GiNaC::parser reader(symbols_, true);
      e = reader(text);
    } catch (const std::exception&) {
      fail(n, field, "expected a number or an expression over the parameters, found " + quote(text));
    }
    double value = 0;
    try {
      value = model::evaluate(e, defaults_);
    } catch (const std::exception& err) {  // a domain_error, or GiNaC's pole_error for 1/0
      fail(n, field, "expected a finite real number, found " + quote(text) + " (which " + err.what() + ")");
    }
    if (const auto problem = part_problem(e, defaults_))
      fail(n, field, problem->expected + ", found " + quote(text) + " (" + problem->detail + ")");
    if (bounded)
      if (const auto problem = magnitude_problem(value)) fail(n, field, *problem + " (" + quote(text) + ")");
    return e;
  }
  double number(const YAML::Node& n, const std::string& field) const {
    return model::evaluate(expression(n, field), defaults_);
  }
  /// An angle: snapped to a multiple of pi/2 under --snap-angles, counted for the hint otherwise.
  ex angle(const YAML::Node& n, const std::string& field) {
    const ex e = expression(n, field);
    if (const auto problem = angle_problem(model::evaluate(e, defaults_))) fail(n, field, *problem + " (" + quote(n.Scalar()) + ")");
    return angles_.snap(e, where(n), field, warnings_);
  }
  std::vector<ex> angles(const YAML::Node& n, const std::string& field) {
    std::vector<ex> out = list(n, field, 3);
    for (std::size_t k = 0; k < out.size(); ++k) {
      const std::string at = field + "[" + std::to_string(k) + "]";
      if (const auto problem = angle_problem(model::evaluate(out[k], defaults_))) fail(n[k], at, *problem + " (" + quote(n[k].Scalar()) + ")");
      out[k] = angles_.snap(out[k], where(n[k]), at, warnings_);
    }
    return out;
  }
  std::vector<ex> list(const YAML::Node& n, const std::string& field, std::size_t size) const {
    if (!n.IsSequence() || n.size() != size)
      fail(n, field, "expected a list of " + std::to_string(size) + " numbers, found " +
                         (n.IsSequence() ? "a list of " + std::to_string(n.size()) : describe(n)));
    std::vector<ex> out;
    for (std::size_t i = 0; i < size; ++i) out.push_back(expression(n[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
  model::Vec3 vector3(const YAML::Node& n, const std::string& field) const {
    const auto v = list(n, field, 3);
    return model::vec3(v[0], v[1], v[2]);
  }
  model::Vec3 nonzero_vector3(const YAML::Node& n, const std::string& field) const {
    const model::Vec3 v = vector3(n, field);
    if (const auto problem = axis_problem(model::evaluate_vec3(v, defaults_))) fail(n, field, *problem);
    return v;
  }
  /// A 3x3 rotation matrix, checked orthonormal with determinant +1.
  model::Mat3 rotation_matrix(const YAML::Node& n, const std::string& field, unsigned size = 3) const {
    if (!n.IsSequence() || n.size() != size) fail(n, field, "expected " + std::to_string(size) + " rows");
    model::Mat3 R(3, 3);
    for (unsigned r = 0; r < 3; ++r) {
      const auto row = list(n[r], field + "[" + std::to_string(r) + "]", size);
      for (unsigned c = 0; c < 3; ++c) R(r, c) = row[c];
    }
    const Eigen::Matrix3d Rn = model::evaluate_mat3(R, defaults_);
    const double off = (Rn.transpose() * Rn - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (off > 1e-6 || Rn.determinant() < 0) {
      std::ostringstream os;
      os << "expected a rotation (orthonormal, determinant +1), found a matrix with |R^T R - I| = " << off
         << " and determinant " << Rn.determinant();
      fail(n, field, os.str());
    }
    return R;
  }
  /// {rpy: [...]} or {matrix: [[...] x3]}.
  model::Mat3 rotation(const YAML::Node& n, const std::string& field) {
    keys(n, field, {"rpy", "matrix"});
    if (n["rpy"] && n["matrix"]) fail(n, field, "give either rpy or matrix, not both");
    if (n["matrix"]) return rotation_matrix(n["matrix"], field + ".matrix");
    if (n["rpy"]) {
      const auto rpy = angles(n["rpy"], field + ".rpy");
      return model::rotation_rpy(rpy[0], rpy[1], rpy[2]);
    }
    return model::identity3();
  }
  /// {xyz, rpy} or {matrix: 4x4 or 3x4}.
  model::Pose pose(const YAML::Node& n, const std::string& field, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> allowed = {"xyz", "rpy", "matrix"};
    allowed.insert(allowed.end(), extra.begin(), extra.end());
    keys(n, field, allowed);
    model::Pose p;
    if (n["matrix"]) {
      if (n["xyz"] || n["rpy"]) fail(n, field, "give either xyz/rpy or matrix, not both");
      const YAML::Node M = n["matrix"];
      if (!M.IsSequence() || (M.size() != 4 && M.size() != 3)) fail(M, field + ".matrix", "expected a 4x4 (or 3x4) matrix");
      model::Mat3 R(3, 3);
      for (unsigned r = 0; r < 3; ++r) {
        const auto row = list(M[r], field + ".matrix[" + std::to_string(r) + "]", 4);
        for (unsigned c = 0; c < 3; ++c) R(r, c) = row[c];
        p.p(r, 0) = row[3];
      }
      if (M.size() == 4) {
        const auto last = list(M[3], field + ".matrix[3]", 4);
        for (unsigned c = 0; c < 4; ++c)
          if (model::evaluate(last[c], defaults_) != (c == 3 ? 1.0 : 0.0))
            fail(M[3], field + ".matrix[3]", "expected the last row [0, 0, 0, 1]");
      }
      const Eigen::Matrix3d Rn = model::evaluate_mat3(R, defaults_);
      if ((Rn.transpose() * Rn - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || Rn.determinant() < 0)
        fail(M, field + ".matrix", "expected a rigid transform: its 3x3 block is not a rotation (orthonormal, determinant +1)");
      p.R = R;
      return p;
    }
    if (n["xyz"]) p.p = vector3(n["xyz"], field + ".xyz");
    if (n["rpy"]) {
      const auto rpy = angles(n["rpy"], field + ".rpy");
      p.R = model::rotation_rpy(rpy[0], rpy[1], rpy[2]);
    }
    return p;
  }

  void read_parameters(const YAML::Node& n, model::Model& m) {
    if (!n.IsMap()) fail(n, "parameters", "expected a map of name: default value, found " + describe(n));
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string field = "parameters." + one_line(kv.first.IsScalar() ? kv.first.Scalar() : "");
      const std::string name = scalar(kv.first, field);
      if (!seen.insert(name).second) fail(kv.first, field, "duplicate parameter");
      identifier(kv.first, field, IdentifierUse::member, name);
      if (name == "pi") fail(kv.first, field, "'pi' is predefined");
      model::Parameter p;
      p.name = name;
      p.symbol = model::make_symbol(name);
      p.where = where(kv.first);
      const YAML::Node v = kv.second;
      // (A yaml-cpp Node is a handle: assigning one to another overwrites the node, so none is reassigned.)
      if (v.IsMap()) {
        keys(v, field, {"value", "unit", "description", "latex"});
        if (v["unit"]) p.unit = scalar(v["unit"], field + ".unit");
        if (v["description"]) p.description = scalar(v["description"], field + ".description");
        if (v["latex"]) {
          const std::string tex = scalar(v["latex"], field + ".latex");
          const std::string problem = model::latex_symbol_problem(tex);
          if (!problem.empty()) fail(v["latex"], field + ".latex", problem);
          p.symbol = GiNaC::symbol(name, tex);
        }
      }
      const YAML::Node value = v.IsMap() ? require(v, "value", field) : v;
      // A default is a number or an expression over the parameters before it.
      defaults_ = m.defaults();
      p.value = number(value, v.IsMap() ? field + ".value" : field);
      m.parameters.push_back(p);
      symbols_[name] = p.symbol;
    }
  }

  model::Mat3 inertia(const YAML::Node& n, const std::string& field, const ex& mass) {
    if (n.IsScalar()) {
      if (n.Scalar() == "point") return model::zero3();
      fail(n, field, "expected point or a map (a tensor or a primitive), found " + quote(n.Scalar()));
    }
    static const std::vector<std::string> allowed = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz", "matrix", "rod",
                                                     "box", "cylinder", "sphere", "ellipsoid", "rotation"};
    keys(n, field, allowed);
    std::vector<std::string> given;
    for (const char* k : {"matrix", "rod", "box", "cylinder", "sphere", "ellipsoid"})
      if (n[k]) given.push_back(k);
    const bool tensor = n["ixx"] || n["iyy"] || n["izz"] || n["ixy"] || n["ixz"] || n["iyz"];
    if (given.size() + (tensor ? 1 : 0) > 1)
      fail(n, field, "give one inertia: a tensor (ixx ...), a matrix or one primitive; found " +
                         join(tensor ? (given.push_back("ixx..."), given) : given));
    model::Mat3 I = model::zero3();
    if (tensor) {
      const auto get = [&](const char* k) { return n[k] ? expression(n[k], field + "." + k) : ex(0); };
      I = GiNaC::matrix(3, 3, GiNaC::lst{get("ixx"), get("ixy"), get("ixz"), get("ixy"), get("iyy"), get("iyz"),
                                         get("ixz"), get("iyz"), get("izz")});
    } else if (n["matrix"]) {
      const YAML::Node M = n["matrix"];
      if (!M.IsSequence() || M.size() != 3) fail(M, field + ".matrix", "expected 3 rows");
      for (unsigned r = 0; r < 3; ++r) {
        const auto row = list(M[r], field + ".matrix[" + std::to_string(r) + "]", 3);
        for (unsigned c = 0; c < 3; ++c) I(r, c) = row[c];
      }
    } else if (!given.empty()) {
      const std::string shape = given.front();
      const YAML::Node s = n[shape];
      const std::string sf = field + "." + shape;
      const auto dim = [&](const char* k) {
        const ex d = expression(require(s, k, sf), sf + "." + k);
        if (model::evaluate(d, defaults_) < 0) fail(s[k], sf + "." + k, "expected a length >= 0");
        return d;
      };
      const auto axis_of = [&]() {
        if (!s["axis"]) return 2;
        const std::string a = scalar(s["axis"], sf + ".axis");
        if (a == "x") return 0;
        if (a == "y") return 1;
        if (a == "z") return 2;
        fail(s["axis"], sf + ".axis", "expected x, y or z, found " + quote(a));
      };
      if (shape == "rod") {
        keys(s, sf, {"length", "axis"});
        I = primitive_inertia(Primitive::rod, mass, {dim("length")}, axis_of());
      } else if (shape == "box") {
        keys(s, sf, {"size"});
        const auto d = list(require(s, "size", sf), sf + ".size", 3);
        I = primitive_inertia(Primitive::box, mass, d);
      } else if (shape == "cylinder") {
        keys(s, sf, {"radius", "length", "axis"});
        I = primitive_inertia(Primitive::cylinder, mass, {dim("radius"), dim("length")}, axis_of());
      } else if (shape == "sphere") {
        keys(s, sf, {"radius"});
        I = primitive_inertia(Primitive::sphere, mass, {dim("radius")});
      } else {
        keys(s, sf, {"semi_axes"});
        I = primitive_inertia(Primitive::ellipsoid, mass, list(require(s, "semi_axes", sf), sf + ".semi_axes", 3));
      }
    }
    if (n["rotation"]) I = rotate_inertia(rotation(n["rotation"], field + ".rotation"), I);
    if (const auto repaired = settle_inertia(model::evaluate_mat3(I, defaults_), where(n), field, "", options_, warnings_, problems_))
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned c = 0; c < 3; ++c) I(r, c) = model::decimal((*repaired)(r, c));
    return I;
  }

  ex mass(const YAML::Node& n, const std::string& field) const {
    const ex m = expression(n, field);
    const double v = model::evaluate(m, defaults_);
    if (v < 0) {
      std::ostringstream os;
      os << "expected a mass >= 0, found " << v;
      fail(n, field, os.str());
    }
    return m;
  }

  /// The link's body; a composite link's bodies each, before they are summed, in `parts`.
  model::Body link_body(const YAML::Node& n, const std::string& field, std::string& name,
                        std::vector<model::Joint::Part>* parts_out = nullptr) {
    keys(n, field, {"name", "mass", "com", "inertia", "bodies"});
    if (n["name"]) name = this->name(n["name"], field + ".name");
    if (n["bodies"]) {
      for (const char* k : {"mass", "com", "inertia"})
        if (n[k]) fail(n[k], field + "." + k, "a composite link states each body's mass and inertia under bodies, not here");
      const YAML::Node bodies = n["bodies"];
      if (!bodies.IsSequence() || bodies.size() == 0)
        fail(bodies, field + ".bodies", "expected a non-empty list of bodies, found " + describe(bodies));
      std::vector<model::Body> parts;
      for (std::size_t k = 0; k < bodies.size(); ++k) {
        const std::string bf = field + ".bodies[" + std::to_string(k) + "]";
        const YAML::Node b = bodies[k];
        keys(b, bf, {"name", "mass", "origin", "inertia"});
        model::Body body;
        body.mass = mass(require(b, "mass", bf), bf + ".mass");
        if (b["inertia"]) body.inertia = inertia(b["inertia"], bf + ".inertia", body.mass);
        const model::Pose at = b["origin"] ? pose(b["origin"], bf + ".origin") : model::Pose{};
        parts.push_back(transform_body(body, at));
        if (parts_out)
          parts_out->push_back({b["name"] ? scalar(b["name"], bf + ".name") : "body " + std::to_string(k + 1), parts.back()});
      }
      return combine(parts, defaults_);
    }
    model::Body body;
    if (n["mass"]) body.mass = mass(n["mass"], field + ".mass");
    if (n["com"]) body.com = vector3(n["com"], field + ".com");
    if (n["inertia"]) body.inertia = inertia(n["inertia"], field + ".inertia", body.mass);
    return body;
  }

  void read_joints(const YAML::Node& joints, model::Model& m) {
    std::set<std::string> names, links, coordinates;
    for (const auto& p : m.parameters) coordinates.insert(p.name);
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const YAML::Node j = joints[i];
      const std::string field = "joints[" + std::to_string(i) + "]";
      std::vector<std::string> allowed = {"name", "type", "coordinate", "offset", "friction", "armature", "limits", "link", "parent", "mimic"};
      if (form_ == "frames") allowed.insert(allowed.end(), {"origin", "axis"});
      if (form_ == "dh") allowed.insert(allowed.end(), {"a", "alpha", "d", "theta"});
      if (form_ == "poe") allowed.insert(allowed.end(), {"screw", "axis", "point", "pitch", "home"});
      keys(j, field, allowed);
      model::Joint joint;
      joint.where = where(j);
      joint.name = name(require(j, "name", field), field + ".name");
      if (joint.name == "base") fail(j["name"], field + ".name", "'base' names the base in parent: choose another joint name");
      if (!names.insert(joint.name.raw()).second) fail(j["name"], field + ".name", "duplicate joint name " + quote(joint.name.raw()));
      const Attachment at = parent_of(j, field, m);
      const std::string type = scalar(require(j, "type", field), field + ".type");
      const bool fixed = type == "fixed";
      if (const std::optional<model::JointType> named = model::joint_type_named(type)) {
        joint.type = *named;
      } else if (!(fixed && form_ == "frames")) {
        std::vector<std::string> types;
        for (const model::JointTypeTraits& t : model::joint_types) types.emplace_back(t.name);
        std::string expected;
        for (const std::string& t : types) expected += (expected.empty() ? "" : " or ") + t;
        types.emplace_back("fixed");
        fail(j["type"], field + ".type",
             "expected " + expected + (form_ == "frames" ? " or fixed" : "") + ", found " + quote(type) +
                 did_you_mean(type, types));
      }

      std::string link_name = joint.name.raw() + "_link";
      model::Body body;
      std::vector<model::Joint::Part> parts;
      if (j["link"]) body = link_body(j["link"], field + ".link", link_name, &parts);
      const YAML::Node link_node = j["link"] && j["link"]["name"] ? j["link"]["name"] : j["link"] ? j["link"] : j;
      if (!links.insert(link_name).second) fail(link_node, field + ".link.name", "duplicate link name '" + link_name + "'");
      if (link_name == root_link_)
        fail(link_node, field + ".link.name", "'" + link_name + "' names the base; choose another link name");
      LinkSpec link_spec;
      link_spec.name = link_name;
      link_spec.where = j["link"] ? where(j["link"]) : where(j);
      link_spec.field = field + ".link";
      link_spec.body = body;
      link_spec.checked = true;
      tree_->add_link(link_spec);
      const std::string carrier_link = at.joint < 0 ? root_link_ : m.joints[static_cast<std::size_t>(at.joint)].link_name.raw();

      if (fixed) {
        for (const char* k : {"axis", "coordinate", "offset", "friction", "armature", "limits", "mimic"})
          if (j[k]) fail(j[k], field + "." + k, "a fixed joint has no " + std::string(k));
        const model::Pose origin = j["origin"] ? pose(j["origin"], field + ".origin") : model::Pose{};
        const Attachment fixed_at{at.joint, at.offset * origin};
        // Placed on the moving link that carries it (the builder sums its body into that link's;
        // on a fixed base, the base is welded to the world and it does not move).
        tree_->add_joint(joint_spec(joint, carrier_link, link_name, fixed_at.offset));
        attach(joint.name.raw(), link_name, fixed_at);
        continue;
      }

      const std::string coordinate =
          j["coordinate"] ? scalar(j["coordinate"], field + ".coordinate") : "q" + std::to_string(m.joints.size() + 1);
      if (j["coordinate"]) identifier(j["coordinate"], field + ".coordinate", IdentifierUse::member, coordinate);
      if (!coordinates.insert(coordinate).second)
        fail(j["coordinate"] ? j["coordinate"] : j, field + ".coordinate",
             "'" + coordinate + "' is already a parameter or another joint's coordinate");
      model::make_joint_symbols(joint, coordinate);
      for (const GiNaC::symbol& s : {joint.qd, joint.qdd})
        if (!coordinates.insert(s.get_name()).second)
          fail(j, field + ".coordinate", "the velocity or acceleration name '" + s.get_name() + "' is already taken");
      const ex offset = !j["offset"] ? ex(0)
                        : model::traits(joint.type).rotation ? angle(j["offset"], field + ".offset")
                                                             : expression(j["offset"], field + ".offset");

      joint.parent = at.joint;
      if (form_ == "frames") {
        joint.origin = at.offset * (j["origin"] ? pose(j["origin"], field + ".origin") : model::Pose{});
        const model::Vec3 axis = unit(nonzero_vector3(require(j, "axis", field), field + ".axis"));
        set_screw(joint, axis);
      } else if (form_ == "dh") {
        const auto get = [&](const char* k) { return j[k] ? expression(j[k], field + "." + k) : ex(0); };
        const auto get_angle = [&](const char* k) { return j[k] ? angle(j[k], field + "." + k) : ex(0); };
        const ex a = get("a"), alpha = get_angle("alpha"), d = get("d"), theta = get_angle("theta");
        joint.dh = model::DhRow{a, alpha, d, theta, offset, modified_dh_};
        const model::Pose Rz{model::rotation_about(2, theta), model::vec3(0, 0, 0)};
        const model::Pose Tz{model::identity3(), model::vec3(0, 0, d)};
        const model::Pose Tx{model::identity3(), model::vec3(a, 0, 0)};
        const model::Pose Rx{model::rotation_about(0, alpha), model::vec3(0, 0, 0)};
        const model::Vec3 z = model::vec3(0, 0, 1);
        if (modified_dh_) {
          joint.origin = Rx * Tx * Rz * Tz;  // T_{i-1,i}; the joint moves about z_i
          set_screw(joint, z);
        } else {
          joint.origin = Rz * Tz * Tx * Rx;  // the joint moves about z_{i-1}: its screw, moved into {i}
          set_screw(joint, z);
          joint.screw = adjoint(joint.origin.inverse(), joint.screw);
        }
      } else {
        GiNaC::matrix S(6, 1);
        if (j["screw"]) {
          for (const char* k : {"axis", "point", "pitch"})
            if (j[k]) fail(j[k], field + "." + k, "give either screw or axis/point, not both");
          const auto s = list(j["screw"], field + ".screw", 6);
          for (unsigned k = 0; k < 6; ++k) S(k, 0) = s[k];
          check_screw(j["screw"], field + ".screw", S, joint.type);
        } else {
          const model::Vec3 w = unit(nonzero_vector3(require(j, "axis", field), field + ".axis"));
          if (!model::traits(joint.type).rotation) {
            if (j["point"] || j["pitch"])
              fail(j, field, "a " + std::string(model::traits(joint.type).name) + " joint's screw is its axis alone");
            for (unsigned k = 0; k < 3; ++k) S(k + 3, 0) = w(k, 0);
          } else {
            const model::Vec3 r = j["point"] ? vector3(j["point"], field + ".point") : model::vec3(0, 0, 0);
            const ex h = j["pitch"] ? expression(j["pitch"], field + ".pitch") : ex(0);
            const model::Vec3 v = cross(r, w);  // -w x r
            for (unsigned k = 0; k < 3; ++k) S(k, 0) = w(k, 0), S(k + 3, 0) = (v(k, 0) + h * w(k, 0)).expand();
          }
        }
        const model::Pose M_0i = pose(require(j, "home", field), field + ".home");
        joint.origin = home(at.joint).inverse() * M_0i;
        joint.screw = adjoint(M_0i.inverse(), S);
        homes_.push_back(M_0i);
      }
      if (offset != 0) joint.origin = joint.origin * model::screw_motion(joint.screw, offset);

      if (j["friction"]) {
        const YAML::Node f = j["friction"];
        keys(f, field + ".friction", {"viscous", "coulomb"});
        if (f["viscous"]) joint.viscous = expression(f["viscous"], field + ".friction.viscous");
        if (f["coulomb"]) joint.coulomb = expression(f["coulomb"], field + ".friction.coulomb");
      }
      if (j["armature"]) joint.armature = non_negative(j["armature"], field + ".armature");
      if (j["limits"]) read_limits(j["limits"], field + ".limits", joint);
      check_joint_values(j, field, joint);
      joint.link_name = link_name;
      joint.link = body;
      if (parts.size() > 1) joint.parts = parts;
      JointSpec spec = joint_spec(joint, carrier_link, link_name, joint.origin);
      spec.coordinate = coordinate;
      spec.moving = joint;
      if (j["mimic"]) spec.mimic = mimic(j["mimic"], field + ".mimic", joint);
      tree_->add_joint(spec);
      attach(joint.name.raw(), link_name, {m.dof(), model::Pose{}});
      m.joints.push_back(joint);
    }
    if (m.joints.empty()) fail(joints, "joints", "expected at least one moving joint");
  }

  /// The tree builder's joint from `parent` to `child` at `origin` (in the parent's frame), fixed
  /// until its moving part is set.
  static JointSpec joint_spec(const model::Joint& joint, const std::string& parent, const std::string& child,
                              const model::Pose& origin) {
    JointSpec spec;
    spec.name = joint.name.raw();
    spec.where = joint.where;
    spec.parent_link = parent;
    spec.child_link = child;
    spec.origin = origin;
    return spec;
  }

  /// `mimic: {joint: NAME, multiplier: x, offset: y}`: this joint's coordinate is multiplier
  /// times NAME's plus offset (the tree builder resolves NAME, chains and cycles).
  JointSpec::MimicSpec mimic(const YAML::Node& n, const std::string& field, const model::Joint& joint) {
    keys(n, field, {"joint", "multiplier", "offset"});
    JointSpec::MimicSpec spec;
    spec.joint = name(require(n, "joint", field), field + ".joint");
    spec.where = where(n);
    if (n["multiplier"]) spec.multiplier = expression(n["multiplier"], field + ".multiplier");
    if (n["offset"])
      spec.offset = model::traits(joint.type).rotation ? angle(n["offset"], field + ".offset") : expression(n["offset"], field + ".offset");
    return spec;
  }

  ex non_negative(const YAML::Node& n, const std::string& field) const {
    const ex e = expression(n, field);
    if (model::evaluate(e, defaults_) < 0) fail(n, field, "expected a value >= 0, found " + quote(n.Scalar()));
    return e;
  }

  void read_limits(const YAML::Node& n, const std::string& field, model::Joint& joint) const {
    keys(n, field, {"lower", "upper", "velocity", "effort"});
    for (const auto& [key, limit] : {std::pair{"lower", &joint.limits.lower}, std::pair{"upper", &joint.limits.upper},
                                     std::pair{"velocity", &joint.limits.velocity}, std::pair{"effort", &joint.limits.effort}})
      if (n[key]) *limit = expression(n[key], field + "." + key, false);
  }

  /// Limits and friction, by the checks the URDF reader applies too.
  void check_joint_values(const YAML::Node& j, const std::string& field, const model::Joint& joint) const {
    JointValues v;
    const auto value = [&](const std::optional<ex>& e) -> std::optional<double> {
      if (e) return model::evaluate(*e, defaults_);
      return std::nullopt;
    };
    v.lower = value(joint.limits.lower), v.upper = value(joint.limits.upper);
    v.velocity = value(joint.limits.velocity), v.effort = value(joint.limits.effort);
    v.viscous = model::evaluate(joint.viscous, defaults_), v.coulomb = model::evaluate(joint.coulomb, defaults_);
    const auto problem = joint_values_problem(v);
    if (!problem) return;
    // The node the field names: "limits.velocity" is j["limits"]["velocity"] (read through a
    // const node, which does not insert).
    std::vector<YAML::Node> path{j};
    for (std::size_t start = 0; start <= problem->field.size();) {
      const std::size_t dot = std::min(problem->field.find('.', start), problem->field.size());
      const YAML::Node& here = path.back();
      const YAML::Node next = here[problem->field.substr(start, dot - start)];
      if (!next) break;
      path.push_back(next);
      start = dot + 1;
    }
    fail(path.back(), field + "." + problem->field, problem->message);
  }

  /// Where a joint listed in the file sits: on the link of moving joint `joint` (-1: the base),
  /// its frame at `offset` in that joint's frame (the identity for a moving joint itself).
  struct Attachment {
    int joint = -1;
    model::Pose offset;
  };

  void attach(const std::string& joint_name, const std::string& link_name, const Attachment& at) {
    by_joint_[joint_name] = at;
    by_link_[link_name] = at;
    link_order_.emplace_back(link_name, at);
    last_ = at;
  }

  /// The joint's parent: `parent:` (a joint listed above, or base), else the joint listed just
  /// above. The parent must keep the joints in depth-first order: on the path from the base to
  /// the moving joint listed last.
  Attachment parent_of(const YAML::Node& j, const std::string& field, const model::Model& m) const {
    if (!j["parent"]) return last_;
    const YAML::Node n = j["parent"];
    if (form_ == "dh") fail(n, field + ".parent", "kinematics: dh describes a chain; a tree is written in the frames or poe form");
    const std::string name = scalar(n, field + ".parent");
    if (name == "base") return Attachment{};
    const auto found = by_joint_.find(name);
    if (found == by_joint_.end()) {
      std::vector<std::string> known;
      for (const auto& [k, v] : by_joint_) known.push_back(k);
      fail(n, field + ".parent", "expected base or the name of a joint listed above, found " + quote(name) + did_you_mean(name, known));
    }
    const Attachment at = found->second;
    const std::vector<int> path = m.dof() > 0 ? m.path_to(m.dof() - 1) : std::vector<int>{};
    if (at.joint >= 0 && std::find(path.begin(), path.end(), at.joint) == path.end())
      fail(n, field + ".parent",
           "joints are listed depth first (each subtree's joints together, right after its root): '" + name +
               "' is on a branch closed by joint " + quote(m.joints.back().name.raw()) + "; list this joint right after " + quote(name) +
               "'s subtree");
    return at;
  }

  /// poe: the home pose in {0} of a moving joint's frame (-1: the base).
  model::Pose home(int joint) const { return joint < 0 ? model::Pose{} : homes_.at(static_cast<std::size_t>(joint)); }

  /// A tip frame given in the file at `at` (poe: its pose in {0}; the others: in the frame the
  /// attachment names).
  model::Frame tip_at(const Attachment& at, const model::Pose& given, const std::string& name) const {
    const model::Pose pose = form_ == "poe" ? home(at.joint).inverse() * given : at.offset * given;
    return model::Frame{name, at.joint, pose};
  }

  void read_base(const YAML::Node& n, model::Model& m) {
    keys(n, "base", {"type", "link"});
    const std::string type = scalar(require(n, "type", "base"), "base.type");
    if (type != "fixed" && type != "floating")
      fail(n["type"], "base.type", "expected fixed or floating, found " + quote(type) + did_you_mean(type, {"fixed", "floating"}));
    if (type == "fixed") {
      if (n["link"]) fail(n["link"], "base.link", "a fixed base is welded to the world: its link does not move");
      return;
    }
    m.floating_base = true;
    std::string name = "base_link";
    m.base = link_body(require(n, "link", "base"), "base.link", name);
    if (n["link"].IsMap() && n["link"]["name"]) m.base_name = name;
  }

  /// `tip:` (one frame, in the frame of the joint listed last) or, without it, the default: a
  /// chain's tip {n+1} at the joint listed last; a tree's tips at each leaf, in the frame of the
  /// last joint listed on its link, named after that joint's link.
  void default_tips(const YAML::Node& n, model::Model& m) {
    if (n || m.is_chain()) {
      model::Pose given;
      std::string name;
      if (n) {
        given = pose(n, "tip", {"name"});
        if (n["name"]) name = this->name(n["name"], "tip.name");
      }
      // poe: `tip:` is a home pose in {0}; without it, the tip is the last link's frame.
      m.tips = {n ? tip_at(last_, given, name) : model::Frame{name, last_.joint, last_.offset}};
      return;
    }
    std::vector<bool> leaf(static_cast<std::size_t>(m.dof()), true);
    for (const auto& j : m.joints)
      if (j.parent >= 0) leaf[static_cast<std::size_t>(j.parent)] = false;
    m.tips.clear();
    for (int i = 0; i < m.dof(); ++i) {
      if (!leaf[static_cast<std::size_t>(i)]) continue;
      model::Frame tip{m.joints[static_cast<std::size_t>(i)].link_name, i, model::Pose{}};
      for (const auto& [link, at] : link_order_)
        if (at.joint == i) tip = {link, i, at.offset};
      m.tips.push_back(tip);
    }
  }

  void read_tips(const YAML::Node& n, model::Model& m) {
    if (!n.IsSequence() || n.size() == 0) fail(n, "tips", "expected a non-empty list of tip frames, found " + describe(n));
    m.tips.clear();
    std::set<std::string> names;
    for (std::size_t k = 0; k < n.size(); ++k) {
      const std::string field = "tips[" + std::to_string(k) + "]";
      const YAML::Node t = n[k];
      const model::Pose given = pose(t, field, {"name", "link"});
      const std::string link = scalar(require(t, "link", field), field + ".link");
      Attachment at;
      if (link != "base" && !(m.floating_base && link == m.base_name)) {
        const auto found = by_link_.find(link);
        if (found == by_link_.end()) {
          std::vector<std::string> known;
          for (const auto& [l, a] : by_link_) known.push_back(l);
          fail(t["link"], field + ".link", "expected base or the name of a link, found " + quote(link) + did_you_mean(link, known));
        }
        at = found->second;
      }
      const std::string name = t["name"] ? this->name(t["name"], field + ".name") : link;
      if (!names.insert(name).second) fail(t["name"] ? t["name"] : t, field + ".name", "duplicate tip name " + quote(name));
      m.tips.push_back(tip_at(at, given, name));
    }
  }

  void check_screw(const YAML::Node& n, const std::string& field, const GiNaC::matrix& S, model::JointType type) const {
    Eigen::Matrix<double, 6, 1> s;
    for (unsigned k = 0; k < 6; ++k) s[k] = model::evaluate(S(k, 0), defaults_);
    const double w = s.head<3>().norm(), v = s.tail<3>().norm();
    const model::JointTypeTraits& t = model::traits(type);
    if (t.rotation && std::abs(w - 1) > 1e-9)
      fail(n, field, "expected a " + std::string(t.name) + " screw with |omega| = 1, found |omega| = " + std::to_string(w));
    if (!t.rotation && (w > 1e-12 || std::abs(v - 1) > 1e-9))
      fail(n, field, "expected a " + std::string(t.name) + " screw (0, v) with |v| = 1, found |omega| = " + std::to_string(w) +
                         ", |v| = " + std::to_string(v));
  }

  static model::Vec3 unit(const model::Vec3& v) {
    const ex n2 = (v(0, 0) * v(0, 0) + v(1, 0) * v(1, 0) + v(2, 0) * v(2, 0)).expand();
    if (n2 == 1) return v;
    const ex n = GiNaC::sqrt(n2);
    return model::vec3((v(0, 0) / n).normal(), (v(1, 0) / n).normal(), (v(2, 0) / n).normal());
  }
  static model::Vec3 cross(const model::Vec3& a, const model::Vec3& b) {
    return model::vec3((a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0)).expand(), (a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0)).expand(),
                       (a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0)).expand());
  }
  /// The screw of a joint about (a rotation) or along (a translation) a unit axis through the origin.
  static void set_screw(model::Joint& joint, const model::Vec3& axis) {
    joint.screw = GiNaC::matrix(6, 1);
    const unsigned at = model::traits(joint.type).rotation ? 0 : 3;
    for (unsigned k = 0; k < 3; ++k) joint.screw(at + k, 0) = axis(k, 0);
  }
  /// [Ad_T] S = (R w, p x R w + R v).
  static GiNaC::matrix adjoint(const model::Pose& T, const GiNaC::matrix& S) {
    const model::Vec3 w = model::vec3(S(0, 0), S(1, 0), S(2, 0)), v = model::vec3(S(3, 0), S(4, 0), S(5, 0));
    const GiNaC::matrix Rw = T.R.mul(w), Rv = T.R.mul(v);
    const model::Vec3 pRw = cross(T.p, Rw);
    GiNaC::matrix out(6, 1);
    for (unsigned k = 0; k < 3; ++k) out(k, 0) = Rw(k, 0).expand(), out(k + 3, 0) = (pRw(k, 0) + Rv(k, 0)).expand();
    return out;
  }
  std::string file_;
  LoadOptions options_;
  AngleSnapper angles_;
  std::vector<std::string> warnings_;
  mutable Problems problems_;  // inertias refused, reported together at the end
  std::unique_ptr<TreeBuilder> tree_;
  std::string root_link_;      // the base's name in the tree builder
  GiNaC::symtab symbols_;
  GiNaC::exmap defaults_;
  std::string form_;
  bool modified_dh_ = false;
  std::map<std::string, Attachment> by_joint_, by_link_;  // every joint and link listed so far
  std::vector<std::pair<std::string, Attachment>> link_order_;  // the links in the order listed
  Attachment last_;                                      // the joint listed last
  std::vector<model::Pose> homes_;                       // poe: each moving joint's home pose in {0}
};


/// Counts the documents yaml-cpp's parser reports and notes where the second one starts: at its
/// first node (as YAML::LoadAll's node would say), else at its start.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark second = YAML::Mark::null_mark();
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { node(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (documents == 2 && !seen_node_) second = mark, seen_node_ = true;
  }
  bool seen_node_ = false;
};

}  // namespace

model::Model parse_yaml(const std::string& text, const std::string& path, const LoadOptions& options) {
  YAML::Node document;
  try {
    document = YAML::Load(text);
    // A second document (YAML::Load would silently drop it). Not YAML::LoadAll: on some
    // malformed text (a stray ',') yaml-cpp 0.7's parser reports empty documents forever without
    // reading on, and LoadAll collects them until memory runs out. Two steps are enough here.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    if (parser.HandleNextDocument(counter) && parser.HandleNextDocument(counter)) {
      const YAML::Mark& mark = counter.second;
      throw DescriptionError(mark.is_null() ? Location{path} : Location{path, mark.line + 1, mark.column + 1}, "",
                             "expected one YAML document, found a second one (or text that is not YAML)");
    }
  } catch (const YAML::Exception& e) {
    throw DescriptionError({path, e.mark.line + 1, e.mark.column + 1}, "", "malformed YAML: " + e.msg);
  }
  return Reader(path, options).read(document);
}

model::Model load_yaml(const std::string& path, const LoadOptions& options) {
  return parse_yaml(read_description_file(path), path, options);
}

}  // namespace eomgen::description
