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

struct NumericBody {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// Every error of the importer goes through here.
struct Document {
  std::string path;
  LoadOptions options;
  std::vector<std::string> warnings;
  std::map<const XMLElement*, Eigen::Vector3d> rpy;          // every origin's angles, snapped under --snap-angles
  std::map<std::string, std::optional<NumericBody>> bodies;  // every link's <inertial>, checked
  std::unique_ptr<XmlDocument> xml;
  const XMLElement* robot = nullptr;
  std::map<std::string, const XMLElement*> links, joints;
  std::vector<std::string> link_order;  // document order, for messages

  Location at(const XMLElement* element) const {
    if (element == nullptr) return {path};
    return xml->at(element);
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

std::string joint_field(const std::string& name, const std::string& rest) { return "joint[" + name + "]." + rest; }
std::string link_field(const std::string& name, const std::string& rest) { return "link[" + name + "]." + rest; }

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

std::optional<NumericBody> inertial_of(const Document& doc, const std::string& link, std::vector<std::string>& warnings);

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
      doc.bodies[name] = inertial_of(doc, name, doc.warnings);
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

/// A link's <inertial>, checked (repaired under --repair-inertia), in the link frame; nullopt when
/// the link has none.
std::optional<NumericBody> inertial_of(const Document& doc, const std::string& link, std::vector<std::string>& warnings) {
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
  const std::string written = "ixx=" + format_double(I(0, 0)) + " iyy=" + format_double(I(1, 1)) + " izz=" +
                              format_double(I(2, 2)) + " ixy=" + format_double(I(0, 1)) + " ixz=" +
                              format_double(I(0, 2)) + " iyz=" + format_double(I(1, 2));
  if (const auto repaired = settle_inertia(I, doc.at(element), link_field(link, "inertial.inertia"), written,
                                           doc.options, warnings))
    I = *repaired;
  const Transform T = origin_of(doc, inertial, link_field(link, "inertial.origin"));
  body.com = T.p;
  body.inertia = T.R.isIdentity(0) ? I : Eigen::Matrix3d(T.R * I * T.R.transpose());
  return body;
}

bool is_zero(const NumericBody& b) { return b.mass == 0 && b.inertia.isZero(0); }

/// The bodies moved to a common frame, summed: mass, mass-weighted centre, Steiner's theorem.
NumericBody sum_bodies(const std::vector<NumericBody>& bodies) {
  std::vector<NumericBody> parts;
  for (const NumericBody& b : bodies)
    if (!is_zero(b)) parts.push_back(b);
  if (parts.empty()) return {};
  if (parts.size() == 1) return parts.front();  // as written, not rounded through m c / m
  NumericBody out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const NumericBody& b : parts) {
    out.mass += b.mass;
    moment += b.mass * b.com;
  }
  if (out.mass > 0) out.com = moment / out.mass;
  for (const NumericBody& b : parts) {
    const Eigen::Vector3d d = b.com - out.com;
    out.inertia += b.inertia + b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  out.inertia = (0.5 * (out.inertia + out.inertia.transpose())).eval();
  // Rounding left by the rotations and the sums (1e-19 where the parts cancel) is not a value
  // anyone wrote; zero it rather than carry it into the equations.
  const auto clean = [](auto& v) {
    const double scale = v.cwiseAbs().maxCoeff();
    for (Eigen::Index k = 0; k < v.size(); ++k)
      if (std::abs(v.data()[k]) < 1e-15 * scale) v.data()[k] = 0;
  };
  clean(out.com);
  clean(out.inertia);
  return out;
}

model::Body to_body(const NumericBody& b) {
  model::Body body;
  body.mass = num(b.mass);
  body.com = model::vec3(num(b.com[0]), num(b.com[1]), num(b.com[2]));
  body.inertia = model::zero3();
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) body.inertia(r, c) = num(b.inertia(static_cast<int>(r), static_cast<int>(c)));
  return body;
}



std::string few(const std::vector<std::string>& names, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < count; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > count) out += ", ... (" + std::to_string(names.size()) + " links)";
  return out;
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

/// The --tip list: link names separated by commas (blanks around a name ignored), each once.
std::vector<std::string> tip_names(const Document& doc, const std::string& list) {
  std::vector<std::string> names;
  for (std::size_t start = 0;;) {
    const std::size_t comma = list.find(',', start);
    std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!name.empty() && blank(name.back())) name.pop_back();
    name.erase(name.begin(), std::find_if_not(name.begin(), name.end(), blank));
    if (name.empty()) doc.fail(doc.robot, "--tip", "expected link names separated by commas, found " + quote(list));
    if (std::find(names.begin(), names.end(), name) != names.end())
      doc.fail(doc.robot, "--tip", "expected each link once, found '" + name + "' twice");
    names.push_back(name);
    if (comma == std::string::npos) return names;
    start = comma + 1;
  }
}

}  // namespace

model::Model load_urdf(const std::string& path, const std::optional<std::string>& tip_link) {
  LoadOptions options;
  options.tip = tip_link;
  return load_urdf(path, options);
}

model::Model load_urdf(const std::string& path, const LoadOptions& options) {
  const std::string text = read_description_file(path);
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
    throw DescriptionError({path}, "", "empty file: expected a URDF <robot> element");

  Document doc;
  doc.path = path;
  doc.options = options;
  index_document(doc, text);
  check_elements(doc);
  const urdf::ModelInterfaceSharedPtr robot = parse_urdfdom(doc);
  const auto child_link = [&](const urdf::JointSharedPtr& j) { return robot->getLink(j->child_link_name); };
  const urdf::LinkConstSharedPtr root = robot->getRoot();

  // What is modelled: the whole tree, or the union of the paths from the root to the --tip links.
  std::vector<urdf::LinkConstSharedPtr> tip_links;
  if (options.tip)
    for (const std::string& name : tip_names(doc, *options.tip)) {
      const urdf::LinkConstSharedPtr link = robot->getLink(name);
      if (!link)
        doc.fail(doc.robot, "--tip",
                 "expected the name of a link, found '" + name + "'; the links are " + few(doc.link_order, 8));
      tip_links.push_back(link);
    }
  std::set<std::string> selected;
  for (const auto& tip : tip_links)
    for (urdf::LinkConstSharedPtr link = tip; link && selected.insert(link->name).second; link = link->getParent()) {
    }
  const auto in_tree = [&](const urdf::Link& link) { return tip_links.empty() || selected.count(link.name) > 0; };

  model::Model m;
  // A vendor's name ("kinova-gen3") is made an identifier rather than refused: the file is not
  // the user's to edit, and --name chooses another.
  m.name = identifier_from(robot->getName(), "robot", IdentifierUse::robot);
  if (m.name != robot->getName()) {
    const auto problem = identifier_problem(robot->getName(), IdentifierUse::robot);
    doc.warnings.push_back(warning_line(doc.at(doc.robot), "robot.name",
                                        "the robot's name " + quote(robot->getName()) + ": " + problem.value_or("") +
                                            " (it names the generated namespace, C prefix and MATLAB class); using " +
                                            quote(m.name) + " (generate --name chooses another)"));
  }
  m.source = path;

  // Links rigidly attached to a link (itself and everything below it through fixed joints, in the
  // modelled tree or off it), with their poses in its frame; in depth-first order, with an
  // explicit stack (a chain of 10,000 fixed joints is as deep).
  const auto collect = [&](const urdf::LinkConstSharedPtr& top) {
    std::vector<NumericBody> bodies;
    std::vector<std::pair<urdf::LinkConstSharedPtr, Transform>> stack{{top, Transform::identity()}};
    while (!stack.empty()) {
      const auto [link, T] = stack.back();
      stack.pop_back();
      if (const auto& b = doc.bodies.at(link->name)) {
        NumericBody moved = *b;
        moved.com = T.R * b->com + T.p;
        moved.inertia = T.R.isIdentity(0) ? b->inertia : Eigen::Matrix3d(T.R * b->inertia * T.R.transpose());
        bodies.push_back(moved);
      }
      const auto& joints = link->child_joints;
      for (auto j = joints.rbegin(); j != joints.rend(); ++j) {
        if ((*j)->type != urdf::Joint::FIXED) continue;
        if (const auto child = child_link(*j))
          stack.push_back({child, T * origin_of(doc, doc.joints.at((*j)->name), joint_field((*j)->name, "origin"))});
      }
    }
    return to_body(sum_bodies(bodies));
  };

  std::vector<std::string> mimics;  // "name (mimics other)"
  const XMLElement* first_mimic = nullptr;
  std::string first_mimic_joint;
  /// The Model joint of a moving URDF joint hanging from Model joint `parent` at `origin`.
  const auto moving_joint = [&](const urdf::Joint& j, int parent, const model::Pose& origin) {
    const XMLElement* element = doc.joints.at(j.name);
    const char* written = element->Attribute("type");
    const std::string type = written ? written : "";
    const std::optional<model::JointType> moving = model::urdf_joint_type(type);  // (fixed joints do not come here)
    if (!moving)
      doc.fail(element, joint_field(j.name, "type"),
               "expected " + moving_urdf_types() + " or fixed inside the tree, found " + type +
                   (j.type == urdf::Joint::FLOATING ? " (a floating base is the root link's, with --floating-base)" : ""));
    if (j.mimic) {
      mimics.push_back(j.name + " (mimics " + j.mimic->joint_name + ")");
      if (first_mimic == nullptr) first_mimic = element->FirstChildElement("mimic"), first_mimic_joint = j.name;
    }
    model::Joint joint;
    joint.parent = parent;
    joint.name = j.name;
    joint.where = doc.at(element);
    joint.link_name = j.child_link_name;
    joint.origin = origin;
    joint.type = *moving;

    const Eigen::Vector3d axis =
        doc.vector3(element->FirstChildElement("axis"), "xyz", joint_field(j.name, "axis"), Eigen::Vector3d::UnitX());
    const double norm = axis.stableNorm();  // checked non-zero by check_elements()
    const Eigen::Vector3d u = norm == 1 ? axis : Eigen::Vector3d(axis / norm);
    joint.screw = GiNaC::matrix(6, 1);
    for (unsigned k = 0; k < 3; ++k) {
      const ex a = num(u[static_cast<int>(k)]);
      joint.screw(model::traits(joint.type).rotation ? k : k + 3, 0) = a;  // a rotation's axis is the angular part
    }

    if (const XMLElement* dynamics = element->FirstChildElement("dynamics")) {
      joint.viscous = num(doc.number(dynamics, "damping", joint_field(j.name, "dynamics.damping")).value_or(0.0));
      joint.coulomb = num(doc.number(dynamics, "friction", joint_field(j.name, "dynamics.friction")).value_or(0.0));
    }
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
    if (const auto child = robot->getLink(j.child_link_name)) joint.link = collect(child);
    model::make_joint_symbols(joint, "q" + std::to_string(m.joints.size() + 1));
    return joint;
  };

  // Depth-first from the root, children in document order (urdfdom's child_joints): each moving
  // joint becomes the Model's next joint, so a parent comes before its children and a subtree's
  // joints are consecutive; a fixed joint places its child link on the link it hangs from.
  struct Placed {
    int carrier = -1;   // the Model joint whose link carries the link (-1: the base)
    model::Pose pose;   // the link's frame in {j_carrier} (in the root link's frame for -1)
  };
  struct Visit {
    urdf::LinkConstSharedPtr link;
    urdf::JointConstSharedPtr joint;  // the joint that reaches it; null for the root
    Placed from;                      // where its parent link is
  };
  std::map<std::string, Placed> placed;
  std::vector<Visit> stack{{root, nullptr, {}}};
  while (!stack.empty()) {
    const Visit visit = stack.back();
    stack.pop_back();
    Placed here = visit.from;
    if (visit.joint) {
      const urdf::Joint& j = *visit.joint;
      const model::Pose origin = visit.from.pose * pose_of(doc, doc.joints.at(j.name), joint_field(j.name, "origin"));
      if (j.type == urdf::Joint::FIXED) {
        here.pose = origin;
      } else {
        m.joints.push_back(moving_joint(j, visit.from.carrier, origin));
        here = {m.dof() - 1, model::Pose{}};
      }
    }
    placed[visit.link->name] = here;
    const auto& joints = visit.link->child_joints;
    for (auto j = joints.rbegin(); j != joints.rend(); ++j)
      if (const auto child = child_link(*j); child && in_tree(*child)) stack.push_back({child, *j, here});
  }

  std::vector<std::string> tip_list;
  for (const auto& tip : tip_links) tip_list.push_back(tip->name);
  if (m.joints.empty())
    doc.fail(doc.robot, options.tip ? "--tip" : "",
             "expected at least one moving joint between the root link " + root->name +
                 (tip_links.empty() ? " and the ends of its tree"
                                    : (tip_links.size() == 1 ? " and the tip link " : " and the tip links ") +
                                          listed(tip_list)) +
                 ", found none");

  // The tips: the --tip links in their order; by default, past each moving joint that carries no
  // other, the link reached by fixed joints while there is just one way to go.
  m.tips.clear();
  if (!tip_links.empty()) {
    for (const auto& tip : tip_links) m.tips.push_back({tip->name, placed.at(tip->name).carrier, placed.at(tip->name).pose});
  } else {
    std::vector<bool> carries(m.joints.size(), false);
    for (const model::Joint& joint : m.joints)
      if (joint.parent >= 0) carries[static_cast<std::size_t>(joint.parent)] = true;
    for (std::size_t i = 0; i < m.joints.size(); ++i) {
      if (carries[i]) continue;
      urdf::LinkConstSharedPtr link = robot->getLink(m.joints[i].link_name.raw());
      while (link->child_joints.size() == 1 && child_link(link->child_joints.front()))
        link = child_link(link->child_joints.front());
      m.tips.push_back({link->name, static_cast<int>(i), placed.at(link->name).pose});
    }
  }

  if (options.floating_base) {
    m.floating_base = true;
    m.base = collect(root);
    m.base_name = root->name;
  }
  std::vector<Place> places;
  for (const auto& joint : m.joints) places.push_back({doc.at(doc.links.at(joint.link_name.raw())), link_field(joint.link_name.raw(), "inertial")});
  check_model_values(m, places, Place{doc.at(doc.links.at(root->name)), link_field(root->name, "inertial")});
  if (!mimics.empty())
    doc.warnings.push_back(warning_line(doc.at(first_mimic), joint_field(first_mimic_joint, "mimic"),
                                        "modelled as independent joints, each with its own coordinate: " + listed(mimics)));
  m.warnings = doc.warnings;

  // What the model leaves out: moving joints hanging off it.
  std::set<std::string> modelled;
  for (const model::Joint& joint : m.joints) modelled.insert(joint.name.raw());
  std::vector<std::string> skipped;
  for (const auto& [name, joint] : robot->joints_)
    if (joint->type != urdf::Joint::FIXED && !modelled.count(name)) skipped.push_back(name);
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
