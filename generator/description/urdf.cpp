#include "description/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

#include "description/checks.hpp"
#include "description/input_file.hpp"
#include "description/names.hpp"
#include "description/tree.hpp"
#include "error.hpp"
#include "description/inertia.hpp"
#include "description/xml.hpp"
#include "description/yaml_description.hpp"
#include "eomgen/frames.hpp"

namespace eomgen::description {

namespace {

using model::ex;
using model::Location;
using tinyxml2::XMLElement;

// ---------------------------------------------------------------------------------------------
// Numbers as written

/// A double as an expression: exact zeros and integers stay exact (they simplify in the symbolic
/// engine), everything else is the shortest decimal that reads back to it.
ex num(double x) { return model::decimal(x); }

std::string format_double(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::vector<std::string> split_ws(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

/// True for a URDF joint type that is a joint type without position limits (continuous, a
/// revolute joint): its limit's lower and upper are not read.
bool without_limits(const char* urdf_type) {
  if (urdf_type == nullptr) return false;
  for (const model::JointTypeTraits& t : model::joint_types)
    if (t.urdf_unlimited != nullptr && std::string_view(urdf_type) == t.urdf_unlimited) return true;
  return false;
}

/// The URDF joint types that become a joint: "revolute, continuous, prismatic".
std::string moving_urdf_types() {
  std::string out;
  for (const model::JointTypeTraits& t : model::joint_types) {
    out += (out.empty() ? "" : ", ") + std::string(t.name);
    if (t.urdf_unlimited != nullptr) out += ", " + std::string(t.urdf_unlimited);
  }
  return out;
}

/// Every error of the importer goes through here.
struct Document {
  std::string path;
  LoadOptions options;
  std::vector<std::string> warnings;
  std::map<const XMLElement*, Eigen::Vector3d> rpy;          // every origin's angles, snapped under --snap-angles
  std::unique_ptr<XmlDocument> xml;
  const XMLElement* robot = nullptr;
  std::map<std::string, const XMLElement*> links, joints;
  std::vector<std::string> link_order;  // document order, for messages
  std::function<Location(const Location&)> locate;  // where the text's elements came from, if not from it

  Location at(const XMLElement* element) const {
    if (element == nullptr) return {path};
    return locate ? locate(xml->at(element)) : xml->at(element);
  }
  [[noreturn]] void fail(const XMLElement* element, const std::string& field, const std::string& message) const {
    throw DescriptionError(at(element), field, message);
  }

  /// A number attribute: nullopt when absent; an error when it is not a finite number (or, when
  /// `bounded`, beyond max_magnitude: every number the dynamics use).
  std::optional<double> number(const XMLElement* e, const char* attribute, const std::string& field,
                               bool bounded = true) const {
    if (e == nullptr) return std::nullopt;
    const char* text = e->Attribute(attribute);
    if (text == nullptr) return std::nullopt;
    const std::vector<std::string> words = split_ws(text);
    if (words.size() != 1) fail(e, field, "expected a number, found " + quote(text));
    const double x = parse(e, words[0], field, text);
    if (bounded)
      if (const auto problem = magnitude_problem(x)) fail(e, field, *problem);
    return x;
  }

  /// A vector attribute of three numbers (xyz, rpy): `fallback` when absent.
  Eigen::Vector3d vector3(const XMLElement* e, const char* attribute, const std::string& field,
                          const Eigen::Vector3d& fallback) const {
    if (e == nullptr) return fallback;
    const char* text = e->Attribute(attribute);
    if (text == nullptr) return fallback;
    const std::vector<std::string> words = split_ws(text);
    if (words.size() != 3) fail(e, field, "expected 3 numbers, found " + quote(text));
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = parse(e, words[static_cast<std::size_t>(k)], field, text);
    for (int k = 0; k < 3; ++k)
      if (const auto problem = magnitude_problem(v[k])) fail(e, field, *problem);
    return v;
  }

  /// An origin's roll-pitch-yaw, as index_document() read (and snapped) it.
  Eigen::Vector3d angles(const XMLElement* origin, const std::string& field) const {
    if (const auto it = rpy.find(origin); it != rpy.end()) return it->second;
    return vector3(origin, "rpy", field, Eigen::Vector3d::Zero());
  }

 private:
  double parse(const XMLElement* e, const std::string& word, const std::string& field, const char* text) const {
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0')
      fail(e, field, "expected a number, found " + quote(text));
    if (!std::isfinite(x)) fail(e, field, "expected a finite number, found " + quote(text));
    return x;
  }
};


// ---------------------------------------------------------------------------------------------
// Reading

/// Collects urdfdom's messages instead of printing them.
class LogCapture : public console_bridge::OutputHandler {
 public:
  LogCapture() { console_bridge::useOutputHandler(this); }
  ~LogCapture() override { console_bridge::restorePreviousOutputHandler(); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

/// The XML pass (description/xml.hpp: well-formedness and the nesting bound), the element index,
/// numbers, and the tree structure (urdfdom silently accepts a link that is the child of two joints).
void index_document(Document& doc, const std::string& text) {
  doc.xml = std::make_unique<XmlDocument>(doc.path, text);
  doc.robot = doc.xml->root();
  if (doc.robot == nullptr) throw DescriptionError({doc.path}, "", "empty file: expected a <robot> element");
  if (std::string(doc.robot->Name()) != "robot")
    doc.fail(doc.robot, "", "expected a <robot> element at the top, found <" + std::string(doc.robot->Name()) + ">");

  for (const XMLElement* e = doc.robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) doc.fail(e, "link.name", "expected a name attribute, found none");
    if (const auto problem = name_problem(name)) doc.fail(e, "link.name", *problem);
    if (doc.links.count(name))
      doc.fail(e, link_field(name, "name"),
               "expected unique link names, found a second link '" + std::string(name) + "' (the first is at line " +
                   std::to_string(doc.at(doc.links[name]).line) + ")");
    doc.links[name] = e;
    doc.link_order.push_back(name);
  }
  for (const XMLElement* e = doc.robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) doc.fail(e, "joint.name", "expected a name attribute, found none");
    if (const auto problem = name_problem(name)) doc.fail(e, "joint.name", *problem);
    if (doc.joints.count(name))
      doc.fail(e, joint_field(name, "name"),
               "expected unique joint names, found a second joint '" + std::string(name) + "' (the first is at line " +
                   std::to_string(doc.at(doc.joints[name]).line) + ")");
    doc.joints[name] = e;
  }

  // Every number urdfdom would read, so that a NaN or a typo gets a position and a field.
  for (const auto& [name, e] : doc.joints) {
    const XMLElement* origin = e->FirstChildElement("origin");
    doc.vector3(origin, "xyz", joint_field(name, "origin.xyz"), Eigen::Vector3d::Zero());
    doc.vector3(origin, "rpy", joint_field(name, "origin.rpy"), Eigen::Vector3d::Zero());
    doc.vector3(e->FirstChildElement("axis"), "xyz", joint_field(name, "axis"), Eigen::Vector3d::UnitX());
    const XMLElement* limit = e->FirstChildElement("limit");
    for (const char* a : {"lower", "upper", "velocity", "effort"})
      doc.number(limit, a, joint_field(name, std::string("limit.") + a), false);
    const XMLElement* dynamics = e->FirstChildElement("dynamics");
    for (const char* a : {"damping", "friction"}) doc.number(dynamics, a, joint_field(name, std::string("dynamics.") + a));
    const XMLElement* mimic = e->FirstChildElement("mimic");
    for (const char* a : {"multiplier", "offset"}) doc.number(mimic, a, joint_field(name, std::string("mimic.") + a));
  }
  for (const auto& [name, e] : doc.links) {
    const XMLElement* inertial = e->FirstChildElement("inertial");
    if (inertial == nullptr) continue;
    const XMLElement* origin = inertial->FirstChildElement("origin");
    doc.vector3(origin, "xyz", link_field(name, "inertial.origin.xyz"), Eigen::Vector3d::Zero());
    doc.vector3(origin, "rpy", link_field(name, "inertial.origin.rpy"), Eigen::Vector3d::Zero());
    doc.number(inertial->FirstChildElement("mass"), "value", link_field(name, "inertial.mass"));
    const XMLElement* inertia = inertial->FirstChildElement("inertia");
    for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
      doc.number(inertia, a, link_field(name, std::string("inertial.inertia.") + a));
  }

  // A tree: every link the child of at most one joint, and no cycle.
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  std::map<std::string, std::string> parent_link;   // child link -> parent link
  bool complete = true;                             // every joint names its parent and child
  for (const XMLElement* e = doc.robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const std::string name = e->Attribute("name");
    const XMLElement* child = e->FirstChildElement("child");
    const XMLElement* parent = e->FirstChildElement("parent");
    const char* child_name = child ? child->Attribute("link") : nullptr;
    const char* parent_name = parent ? parent->Attribute("link") : nullptr;
    if (child_name == nullptr || parent_name == nullptr) {  // urdfdom says so below
      complete = false;
      continue;
    }
    if (std::string(child_name) == parent_name)
      doc.fail(e, joint_field(name, "child"),
               "expected a tree, found a loop: link '" + std::string(child_name) + "' is its own parent");
    if (parent_joint.count(child_name))
      doc.fail(e, joint_field(name, "child"),
               "expected a tree, found a loop: link '" + std::string(child_name) + "' is the child of joint '" +
                   parent_joint[child_name] + "' and of joint '" + name + "'");
    parent_joint[child_name] = name;
    parent_link[child_name] = parent_name;
  }
  // Each link's walk towards the root stops at a link an earlier walk cleared: linear in all.
  std::set<std::string> cleared;
  for (const auto& entry : parent_link) {
    std::vector<std::string> walk{entry.first};
    std::set<std::string> on_walk{entry.first};
    for (auto up = parent_link.find(entry.first); up != parent_link.end() && !cleared.count(up->second);
         up = parent_link.find(up->second)) {
      if (!on_walk.insert(up->second).second) {
        const std::string& link = up->second;
        const std::string joint = parent_joint[link];
        doc.fail(doc.joints.count(joint) ? doc.joints[joint] : doc.robot, joint_field(joint, "child"),
                 "expected a tree, found a loop of joints through link '" + link + "'");
      }
      walk.push_back(up->second);
    }
    cleared.insert(walk.begin(), walk.end());
  }
  // One root: every link but one is some joint's child (urdfdom says "two root links" without a
  // place).
  std::vector<std::string> roots;
  for (const std::string& name : doc.link_order)
    if (!parent_link.count(name)) roots.push_back(name);
  if (complete && roots.size() > 1)
    doc.fail(doc.links.at(roots[1]), "link[" + roots[1] + "]",
             "expected one root link (a link that is no joint's child), found a second: '" + roots[1] +
                 "' besides '" + roots[0] + "' (line " + std::to_string(doc.at(doc.links.at(roots[0])).line) +
                 "); attach it with a joint");
}

std::optional<NumericBody> inertial_of(const Document& doc, const std::string& link, std::string* written);

/// In document order, what is checked on every joint and link of the file, in the modelled tree
/// or off it: origins' angles (snapped under --snap-angles), limits and friction, masses and inertias.
void check_elements(Document& doc) {
  AngleSnapper snapper(doc.options);
  const auto snap_origin = [&](const XMLElement* origin, const std::string& field) {
    if (origin == nullptr) return;
    Eigen::Vector3d rpy = doc.vector3(origin, "rpy", field, Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k) {
      const std::string at = field + "[" + std::to_string(k) + "]";
      if (const auto problem = angle_problem(rpy[k])) doc.fail(origin, at, *problem);
      rpy[k] = snapper.snap(rpy[k], doc.at(origin), at, doc.warnings);
    }
    doc.rpy[origin] = rpy;
  };
  for (const XMLElement* e = doc.robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    const char* name_attribute = e->Attribute("name");
    if (name_attribute == nullptr) continue;
    const std::string name = name_attribute;
    if (kind == "link" && doc.links.count(name) && doc.links.at(name) == e) {
      if (const XMLElement* inertial = e->FirstChildElement("inertial"))
        snap_origin(inertial->FirstChildElement("origin"), link_field(name, "inertial.origin.rpy"));
      inertial_of(doc, name, nullptr);  // its numbers, checked wherever the link is
    }
    if (kind != "joint" || !doc.joints.count(name) || doc.joints.at(name) != e) continue;
    snap_origin(e->FirstChildElement("origin"), joint_field(name, "origin.rpy"));
    const char* type = e->Attribute("type");
    JointValues v;
    const XMLElement* limit = e->FirstChildElement("limit");
    if (!without_limits(type)) {
      v.lower = doc.number(limit, "lower", joint_field(name, "limit.lower"), false);
      v.upper = doc.number(limit, "upper", joint_field(name, "limit.upper"), false);
    }
    v.velocity = doc.number(limit, "velocity", joint_field(name, "limit.velocity"), false);
    v.effort = doc.number(limit, "effort", joint_field(name, "limit.effort"), false);
    const XMLElement* dynamics = e->FirstChildElement("dynamics");
    v.viscous = doc.number(dynamics, "damping", joint_field(name, "dynamics.damping")).value_or(0.0);
    v.coulomb = doc.number(dynamics, "friction", joint_field(name, "dynamics.friction")).value_or(0.0);
    if (const auto problem = joint_values_problem(v)) {
      // The YAML reader's field names, in URDF's terms.
      const std::map<std::string, std::pair<const XMLElement*, std::string>> urdf_name = {
          {"limits", {limit, "limit"}},
          {"limits.velocity", {limit, "limit.velocity"}},
          {"limits.effort", {limit, "limit.effort"}},
          {"friction.viscous", {dynamics, "dynamics.damping"}},
          {"friction.coulomb", {dynamics, "dynamics.friction"}}};
      const auto& [element, field] = urdf_name.at(problem->field);
      doc.fail(element, joint_field(name, field), problem->message);
    }
    if (type && std::string(type) != "fixed")
      if (const auto problem = axis_problem(doc.vector3(e->FirstChildElement("axis"), "xyz", joint_field(name, "axis"),
                                                        Eigen::Vector3d::UnitX())))
        doc.fail(e, joint_field(name, "axis"), *problem);
  }
  snapper.finish(doc.warnings);
}

/// urdfdom's reading of the document (the tree the XML pass read, as text: never the file, see
/// description/xml.hpp); its error messages become one DescriptionError, placed at the first joint
/// or link they name.
urdf::ModelInterfaceSharedPtr parse_urdfdom(const Document& doc) {
  LogCapture capture;
  urdf::ModelInterfaceSharedPtr robot;
  try {
    robot = urdf::parseURDF(doc.xml->text());
  } catch (const std::exception& e) {
    capture.errors.push_back(e.what());
  }
  if (robot) return robot;
  std::string message;
  const XMLElement* where = doc.robot;
  bool placed = false;
  for (const std::string& m : capture.errors) {
    if (!message.empty()) message += "; ";
    message += m;
    for (std::size_t open = m.find('['); !placed && open != std::string::npos; open = m.find('[', open + 1)) {
      const std::size_t close = m.find(']', open);
      if (close == std::string::npos) break;
      const std::string name = m.substr(open + 1, close - open - 1);
      if (auto j = doc.joints.find(name); j != doc.joints.end()) where = j->second, placed = true;
      else if (auto l = doc.links.find(name); l != doc.links.end()) where = l->second, placed = true;
    }
  }
  if (message.empty()) message = "not a valid URDF";
  doc.fail(where, "", "urdfdom cannot read it: " + message);
}

// ---------------------------------------------------------------------------------------------
// Building the tree

using Transform = eomgen::Transform<double>;

Transform origin_of(const Document& doc, const XMLElement* element, const std::string& field) {
  const XMLElement* origin = element ? element->FirstChildElement("origin") : nullptr;
  const Eigen::Vector3d xyz = doc.vector3(origin, "xyz", field + ".xyz", Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = doc.angles(origin, field + ".rpy");
  return transform_xyz_rpy<double>(xyz, rpy);
}

model::Pose pose_of(const Document& doc, const XMLElement* element, const std::string& field) {
  const XMLElement* origin = element ? element->FirstChildElement("origin") : nullptr;
  const Eigen::Vector3d xyz = doc.vector3(origin, "xyz", field + ".xyz", Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = doc.angles(origin, field + ".rpy");
  model::Pose pose;
  pose.R = model::rotation_rpy(num(rpy[0]), num(rpy[1]), num(rpy[2]));
  pose.p = model::vec3(num(xyz[0]), num(xyz[1]), num(xyz[2]));
  return pose;
}

/// A link's <inertial> in the link frame, as written (the tree builder checks it if the link is
/// modelled); nullopt when the link has none. `written`: its inertia's numbers, for messages.
std::optional<NumericBody> inertial_of(const Document& doc, const std::string& link, std::string* written) {
  const XMLElement* element = doc.links.at(link);
  const XMLElement* inertial = element->FirstChildElement("inertial");
  if (inertial == nullptr) return std::nullopt;
  NumericBody body;
  body.mass = doc.number(inertial->FirstChildElement("mass"), "value", link_field(link, "inertial.mass")).value_or(0.0);
  if (body.mass < 0)
    doc.fail(element, link_field(link, "inertial.mass"),
             "expected a mass >= 0, found " + format_double(body.mass));
  const XMLElement* inertia = inertial->FirstChildElement("inertia");
  const auto moment = [&](const char* a) {
    return doc.number(inertia, a, link_field(link, std::string("inertial.inertia.") + a)).value_or(0.0);
  };
  Eigen::Matrix3d I;
  I << moment("ixx"), moment("ixy"), moment("ixz"), moment("ixy"), moment("iyy"), moment("iyz"), moment("ixz"),
      moment("iyz"), moment("izz");
  if (written != nullptr)
    *written = "mass " + model::shortest_decimal(body.mass) + " kg, ixx=" + model::shortest_decimal(I(0, 0)) +
               " iyy=" + model::shortest_decimal(I(1, 1)) + " izz=" + model::shortest_decimal(I(2, 2)) +
               " ixy=" + model::shortest_decimal(I(0, 1)) + " ixz=" + model::shortest_decimal(I(0, 2)) +
               " iyz=" + model::shortest_decimal(I(1, 2));
  const Transform T = origin_of(doc, inertial, link_field(link, "inertial.origin"));
  body.com = T.p;
  body.inertia = T.R.isIdentity(0) ? I : Eigen::Matrix3d(T.R * I * T.R.transpose());
  return body;
}


/// A link as the tree builder takes it: its body as written, and whether it is only a shape.
LinkSpec link_spec(const Document& doc, const std::string& name) {
  const XMLElement* element = doc.links.at(name);
  LinkSpec spec;
  spec.name = name;
  spec.where = doc.at(element);
  spec.field = link_field(name, "inertial");
  if (const auto body = inertial_of(doc, name, &spec.written)) spec.body = to_body(*body);
  const bool geometry = element->FirstChildElement("visual") || element->FirstChildElement("collision");
  spec.shape_only = geometry && (!spec.body || spec.body->mass.is_zero());
  return spec;
}

/// A joint's <axis>, made unit (URDF's default: x).
Eigen::Vector3d unit_axis(const Document& doc, const urdf::Joint& j) {
  const XMLElement* element = doc.joints.at(j.name);
  const Eigen::Vector3d axis =
      doc.vector3(element->FirstChildElement("axis"), "xyz", joint_field(j.name, "axis"), Eigen::Vector3d::UnitX());
  const double norm = axis.stableNorm();  // checked non-zero by check_elements()
  return norm == 1 ? axis : Eigen::Vector3d(axis / norm);
}

/// What every moving URDF joint has: its name, place, and <dynamics> damping and friction.
model::Joint joint_basics(const Document& doc, const urdf::Joint& j) {
  const XMLElement* element = doc.joints.at(j.name);
  model::Joint joint;
  joint.name = j.name;
  joint.where = doc.at(element);
  if (const XMLElement* dynamics = element->FirstChildElement("dynamics")) {
    joint.viscous = num(doc.number(dynamics, "damping", joint_field(j.name, "dynamics.damping")).value_or(0.0));
    joint.coulomb = num(doc.number(dynamics, "friction", joint_field(j.name, "dynamics.friction")).value_or(0.0));
  }
  return joint;
}

/// A planar joint's basics (the builder makes it three joints), and the normal of its plane: its
/// <axis>.
void planar_joint(const Document& doc, const urdf::Joint& j, JointSpec& spec) {
  spec.moving = joint_basics(doc, j);
  const Eigen::Vector3d n = unit_axis(doc, j);
  spec.planar = std::array<double, 3>{n.x(), n.y(), n.z()};
}

/// The model::Joint of a moving URDF joint: type, screw, friction, limits, name and place (the
/// tree builder adds its origin, parent and coordinate).
model::Joint moving_joint(const Document& doc, const urdf::Joint& j) {
  const XMLElement* element = doc.joints.at(j.name);
  const char* written = element->Attribute("type");
  const std::optional<model::JointType> moving = model::urdf_joint_type(written ? written : "");
  model::Joint joint = joint_basics(doc, j);
  joint.type = *moving;
  const Eigen::Vector3d u = unit_axis(doc, j);
  joint.screw = GiNaC::matrix(6, 1);
  for (unsigned k = 0; k < 3; ++k)
    joint.screw(model::traits(joint.type).rotation ? k : k + 3, 0) = num(u[static_cast<int>(k)]);  // a rotation's axis is the angular part
  if (const XMLElement* limit = element->FirstChildElement("limit")) {
    const auto value = [&](const char* a) -> std::optional<ex> {
      if (auto x = doc.number(limit, a, joint_field(j.name, std::string("limit.") + a))) return num(*x);
      return std::nullopt;
    };
    if (!without_limits(written)) {
      joint.limits.lower = value("lower");
      joint.limits.upper = value("upper");
    }
    joint.limits.velocity = value("velocity");
    joint.limits.effort = value("effort");
  }
  return joint;
}

/// A <mimic>: its joint, multiplier (1 when not given) and offset (0), checked as numbers.
JointSpec::MimicSpec mimic_of(const Document& doc, const std::string& joint) {
  const XMLElement* mimic = doc.joints.at(joint)->FirstChildElement("mimic");
  JointSpec::MimicSpec spec;
  const char* source = mimic->Attribute("joint");
  if (source == nullptr) doc.fail(mimic, joint_field(joint, "mimic.joint"), "expected the name of the joint it follows, found none");
  spec.joint = source;
  spec.where = doc.at(mimic);
  spec.multiplier = num(doc.number(mimic, "multiplier", joint_field(joint, "mimic.multiplier"), false).value_or(1.0));
  const double offset = doc.number(mimic, "offset", joint_field(joint, "mimic.offset")).value_or(0.0);
  if (const auto problem = angle_problem(offset)) doc.fail(mimic, joint_field(joint, "mimic.offset"), *problem);
  spec.offset = num(offset);
  return spec;
}

}  // namespace

model::Model load_urdf(const std::string& path, const std::optional<std::string>& tip_link) {
  LoadOptions options;
  options.tip = tip_link;
  return load_urdf(path, options);
}

model::Model load_urdf(const std::string& path, const LoadOptions& options) {
  return load_urdf_text(read_description_file(path), path, options);
}

model::Model load_urdf_text(const std::string& text, const std::string& path, const LoadOptions& options,
                            const std::function<model::Location(const model::Location&)>& locate) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
    throw DescriptionError({path}, "", "empty file: expected a URDF <robot> element");

  Document doc;
  doc.path = path;
  doc.options = options;
  doc.locate = locate;
  index_document(doc, text);
  check_elements(doc);
  const urdf::ModelInterfaceSharedPtr robot = parse_urdfdom(doc);
  const urdf::LinkConstSharedPtr root = robot->getRoot();

  // The tree as urdfdom orders it: each link's child joints in its order, links depth-first.
  TreeBuilder tree(doc.at(doc.robot), options, Summation::floating);
  for (const std::string& warning : doc.warnings) tree.warn(warning);
  std::vector<urdf::LinkConstSharedPtr> walk{root};
  while (!walk.empty()) {
    const urdf::LinkConstSharedPtr link = walk.back();
    walk.pop_back();
    if (link == root) tree.add_root(link_spec(doc, link->name));
    else tree.add_link(link_spec(doc, link->name));
    for (const urdf::JointSharedPtr& j : link->child_joints) {
      JointSpec spec;
      spec.name = j->name;
      spec.where = doc.at(doc.joints.at(j->name));
      spec.parent_link = link->name;
      spec.child_link = j->child_link_name;
      spec.origin = pose_of(doc, doc.joints.at(j->name), joint_field(j->name, "origin"));
      const char* type = doc.joints.at(j->name)->Attribute("type");
      if (j->type == urdf::Joint::PLANAR)
        planar_joint(doc, *j, spec);
      else if (j->type != urdf::Joint::FIXED && !model::urdf_joint_type(type ? type : ""))
        spec.unsupported = "expected " + moving_urdf_types() + ", planar or fixed inside the tree, found " + (type ? type : "") +
                           (j->type == urdf::Joint::FLOATING ? " (a floating base is the root link's, with --floating-base)" : "");
      else if (j->type != urdf::Joint::FIXED)
        spec.moving = moving_joint(doc, *j);
      if (j->mimic && spec.moving && !spec.planar) spec.mimic = mimic_of(doc, j->name);
      tree.add_joint(std::move(spec));
    }
    const auto& joints = link->child_joints;
    for (auto j = joints.rbegin(); j != joints.rend(); ++j)
      if (const auto child = robot->getLink((*j)->child_link_name)) walk.push_back(child);
  }

  model::Model m;
  // A vendor's name ("kinova-gen3") is made an identifier rather than refused: the file is not
  // the user's to edit, and --name chooses another.
  m.name = identifier_from(robot->getName(), "robot", IdentifierUse::robot);
  if (m.name != robot->getName()) {
    const auto problem = identifier_problem(robot->getName(), IdentifierUse::robot);
    tree.warn(warning_line(doc.at(doc.robot), "robot.name",
                           "the robot's name " + quote(robot->getName()) + ": " + problem.value_or("") +
                               " (it names the generated namespace, C prefix and MATLAB class); using " + quote(m.name) +
                               " (generate --name chooses another)"));
  }
  m.source = path;
  m.format = "URDF, read by urdfdom";
  m = tree.finish(std::move(m));

  // What the model leaves out: moving joints hanging off it.
  std::set<std::string> modelled;
  for (const model::Joint& joint : m.joints) modelled.insert(joint.name.raw());
  std::vector<std::string> skipped;
  for (const auto& [name, joint] : robot->joints_) {
    // A planar joint is modelled as NAME_x, NAME_y and NAME_yaw.
    const std::string modelled_as = joint->type == urdf::Joint::PLANAR ? name + "_yaw" : name;
    if (joint->type != urdf::Joint::FIXED && !modelled.count(modelled_as)) skipped.push_back(name);
  }
  std::vector<std::string> ends;
  for (const model::Frame& tip : m.tips) ends.push_back(tip.name.raw());
  const bool chain = m.is_chain() && m.tips.size() == 1;
  m.description = "Imported from the URDF robot " + robot->getName() + ": the " + (chain ? "chain" : "tree") +
                  " from link " + root->name + (ends.size() == 1 ? " to link " : " to links ") + listed(ends) +
                  (m.floating_base ? ", on link " + root->name + " as a floating base" : "") + ".";
  if (!skipped.empty())
    m.description = m.description.raw() + " Not modelled (off the " + (chain ? "chain" : "tree") + "): " + listed(skipped) + ".";
  return m;
}

}  // namespace eomgen::description
