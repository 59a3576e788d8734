#include "description/sdf.hpp"

#include <console_bridge/console.h>
#include <sdf/sdf.hh>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "description/checks.hpp"
#include "description/inertia.hpp"
#include "description/input_file.hpp"
#include "description/names.hpp"
#include "description/tree.hpp"
#include "description/xml.hpp"
#include "error.hpp"

namespace eomgen::description {

namespace {

using model::Location;

/// A rigid transform in doubles: x -> R x + p.
struct Rigid {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Rigid operator*(const Rigid& o) const { return {R * o.R, R * o.p + p}; }
  Rigid inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

Rigid rigid(const ignition::math::Pose3d& pose) {
  const ignition::math::Quaterniond& q = pose.Rot();
  Rigid out;
  out.R = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  out.p = Eigen::Vector3d(pose.Pos().X(), pose.Pos().Y(), pose.Pos().Z());
  return out;
}

Eigen::Vector3d vector(const ignition::math::Vector3d& v) { return {v.X(), v.Y(), v.Z()}; }

/// Entries that are rounding left by resolving and composing poses (6e-17 where a right angle
/// gives 0) set to zero, relative to the largest entry.
template <class M> M cleaned(M m) {
  const double scale = m.cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < m.size(); ++k)
    if (std::abs(m.data()[k]) <= 1e-14 * scale) m.data()[k] = 0;
  return m;
}

/// A position in metres with the rounding of composed poses (1e-17 where a pose gives 0) zeroed:
/// entries within 1e-14 of the larger of 1 m and its largest entry.
Eigen::Vector3d cleaned_position(Eigen::Vector3d p) {
  const double floor = 1e-14 * std::max(1.0, p.cwiseAbs().maxCoeff());
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k]) <= floor) p[k] = 0;
  return p;
}

/// A rotation within model::right_angle_tolerance of a signed permutation (the rotations of
/// right angles) as exactly that one, as the URDF reader snaps such angles; others cleaned.
Eigen::Matrix3d snapped(const Eigen::Matrix3d& R) {
  Eigen::Matrix3d exact = R.array().round().matrix();
  bool permutation = (R - exact).cwiseAbs().maxCoeff() <= model::right_angle_tolerance;
  for (int r = 0; r < 3 && permutation; ++r) permutation = exact.row(r).cwiseAbs().sum() == 1 && exact.col(r).cwiseAbs().sum() == 1;
  return permutation ? exact : cleaned(R);
}

model::Vec3 vec3(const Eigen::Vector3d& v) {
  return model::vec3(model::decimal(v[0]), model::decimal(v[1]), model::decimal(v[2]));
}

model::Pose pose_of(const Rigid& X) {
  model::Pose pose;
  const Eigen::Matrix3d R = snapped(X.R);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) pose.R(r, c) = model::decimal(R(static_cast<int>(r), static_cast<int>(c)));
  pose.p = vec3(cleaned_position(X.p));
  return pose;
}



/// The joint types of SDF that become joints, for messages.
constexpr const char* moving_sdf_types = "revolute, continuous, prismatic, universal, revolute2";

/// An SDF joint type's word, for messages.
std::string type_word(sdf::JointType type) {
  switch (type) {
    case sdf::JointType::BALL: return "ball";
    case sdf::JointType::CONTINUOUS: return "continuous";
    case sdf::JointType::FIXED: return "fixed";
    case sdf::JointType::GEARBOX: return "gearbox";
    case sdf::JointType::PRISMATIC: return "prismatic";
    case sdf::JointType::REVOLUTE: return "revolute";
    case sdf::JointType::REVOLUTE2: return "revolute2";
    case sdf::JointType::SCREW: return "screw";
    case sdf::JointType::UNIVERSAL: return "universal";
    case sdf::JointType::INVALID: break;
  }
  return "an invalid type";
}

// ---------------------------------------------------------------------------------------------
// The model flattened: every link, joint and frame of it and of its nested models, named as
// libsdformat scopes them ("arm::link") and placed in the top model's frame {M}.

struct FlatLink {
  std::string name;
  const sdf::Link* link = nullptr;  // null for "world"
  Rigid X;                          // the link's frame in {M}
  Location where;
};

struct FlatJoint {
  std::string name, parent, child;
  const sdf::Joint* joint = nullptr;
  Rigid X;                     // the joint's frame in {M}
  Rigid in_child;              // the joint's frame in the child link's, as libsdformat resolves it
  Eigen::Vector3d axis[2];     // <axis> and <axis2> in {M}, as written (not normalized)
  Location where;
};

struct FlatFrame {
  std::string name, body;
  Rigid X;
  Location where;
};

class Reader {
 public:
  Reader(const std::string& path, const LoadOptions& options) : path_(path), options_(options) {}

  /// The file's XML, checked and indexed by name for the messages that carry no line.
  void index(const std::string& text) {
    xml_ = std::make_unique<XmlDocument>(path_, text);
    std::vector<const tinyxml2::XMLElement*> walk;
    if (xml_->root()) walk.push_back(xml_->root());
    while (!walk.empty()) {
      const tinyxml2::XMLElement* e = walk.back();
      walk.pop_back();
      if (const char* name = e->Attribute("name")) named_.emplace(name, e);
      for (const tinyxml2::XMLElement* c = e->LastChildElement(); c; c = c->PreviousSiblingElement()) walk.push_back(c);
    }
  }

  Location at(const sdf::ElementPtr& element) const {
    if (!element) return {path_};
    const std::string& file = element->FilePath();
    return {file.empty() || file == path_ ? path_ : file, element->LineNumber().value_or(0), 0};
  }

  /// Where libsdformat's message is about: its line when it gives one, else the element of this
  /// file whose name it gives in brackets ("joint with name[elbow]"), else the file.
  Location place(const sdf::Error& error) const {
    if (error.LineNumber()) {
      const std::string file = error.FilePath().value_or(path_);
      return {file.empty() ? path_ : file, *error.LineNumber(), 0};
    }
    const std::string m = error.Message();
    for (std::size_t open = m.find('['); open != std::string::npos; open = m.find('[', open + 1)) {
      const std::size_t close = m.find(']', open);
      if (close == std::string::npos) break;
      std::string name = m.substr(open + 1, close - open - 1);
      if (const std::size_t scope = name.rfind("::"); scope != std::string::npos) name = name.substr(scope + 2);
      if (const auto found = named_.find(name); found != named_.end()) return xml_->at(found->second);
    }
    return {path_};
  }

  const std::string& path() const { return path_; }
  /// The world's <include>s libsdformat could not find ("file:line: URI"), each a warning unless
  /// the model asked for is not in the world.
  std::vector<std::string> missing_includes;
  const LoadOptions& options() const { return options_; }
  Problems problems;
  std::vector<std::string> warnings;

  /// A pose resolved by libsdformat (`to`: a frame of the element's scope, "" its default).
  Rigid resolve(const sdf::SemanticPose& pose, const std::string& to, const sdf::ElementPtr& element,
                const std::string& field) {
    ignition::math::Pose3d resolved;
    const sdf::Errors errors = pose.Resolve(resolved, to);
    for (const sdf::Error& e : errors) problems.add(at(element), field, "libsdformat cannot resolve the pose: " + e.Message());
    return rigid(resolved);
  }

  /// The links, joints and frames of `model` (and of the models nested in it), `prefix` before
  /// their names, `X` the model's frame in {M}.
  void flatten(const sdf::Model& model, const std::string& prefix, const Rigid& X) {
    for (uint64_t k = 0; k < model.LinkCount(); ++k) {
      const sdf::Link* link = model.LinkByIndex(k);
      const std::string name = prefix + link->Name();
      check_name(link->Name(), link->Element(), "link.name");
      links.push_back({name, link, X * resolve(link->SemanticPose(), "__model__", link->Element(), link_field(name, "pose")),
                       at(link->Element())});
    }
    for (uint64_t k = 0; k < model.JointCount(); ++k) {
      const sdf::Joint* joint = model.JointByIndex(k);
      FlatJoint flat;
      flat.name = prefix + joint->Name();
      flat.joint = joint;
      flat.where = at(joint->Element());
      check_name(joint->Name(), joint->Element(), "joint.name");
      std::string parent, child;
      for (const sdf::Error& e : joint->ResolveParentLink(parent)) problems.add(flat.where, joint_field(flat.name, "parent"), e.Message());
      for (const sdf::Error& e : joint->ResolveChildLink(child)) problems.add(flat.where, joint_field(flat.name, "child"), e.Message());
      flat.parent = parent == "world" ? parent : prefix + parent;
      flat.child = prefix + child;
      flat.X = X * resolve(joint->SemanticPose(), "__model__", joint->Element(), joint_field(flat.name, "pose"));
      flat.in_child = resolve(joint->SemanticPose(), "", joint->Element(), joint_field(flat.name, "pose"));  // its default: the child
      for (unsigned a = 0; a < 2; ++a) {
        flat.axis[a] = Eigen::Vector3d::UnitZ();
        const sdf::JointAxis* axis = joint->Axis(a);
        if (axis == nullptr) continue;
        ignition::math::Vector3d xyz;
        for (const sdf::Error& e : axis->ResolveXyz(xyz, "__model__"))
          problems.add(at(axis->Element()), joint_field(flat.name, a ? "axis2.xyz" : "axis.xyz"), e.Message());
        flat.axis[a] = X.R * vector(xyz);
      }
      joints.push_back(flat);
    }
    for (uint64_t k = 0; k < model.FrameCount(); ++k) {
      const sdf::Frame* frame = model.FrameByIndex(k);
      FlatFrame flat;
      flat.name = prefix + frame->Name();
      flat.where = at(frame->Element());
      check_name(frame->Name(), frame->Element(), "frame.name");
      std::string body;
      for (const sdf::Error& e : frame->ResolveAttachedToBody(body))
        problems.add(flat.where, "frame[" + flat.name + "].attached_to", e.Message());
      flat.body = body == "world" ? body : prefix + body;
      flat.X = X * resolve(frame->SemanticPose(), "__model__", frame->Element(), "frame[" + flat.name + "].pose");
      frames.push_back(flat);
    }
    for (uint64_t k = 0; k < model.ModelCount(); ++k) {
      const sdf::Model* nested = model.ModelByIndex(k);
      check_name(nested->Name(), nested->Element(), "model.name");
      const Rigid X_nested = X * resolve(nested->SemanticPose(), "", nested->Element(), "model[" + prefix + nested->Name() + "].pose");
      flatten(*nested, prefix + nested->Name() + "::", X_nested);
    }
  }

  std::vector<FlatLink> links;
  std::vector<FlatJoint> joints;
  std::vector<FlatFrame> frames;

 private:
  void check_name(const std::string& name, const sdf::ElementPtr& element, const std::string& field) {
    if (const auto problem = name_problem(name)) problems.add(at(element), field, *problem);
  }

  std::string path_;
  LoadOptions options_;
  std::unique_ptr<XmlDocument> xml_;
  std::multimap<std::string, const tinyxml2::XMLElement*> named_;
};

/// The directories model:// URIs are found in: GZ_SIM_RESOURCE_PATH, IGN_GAZEBO_RESOURCE_PATH and
/// SDF_PATH, as Gazebo finds them.
std::vector<std::string> model_paths() {
  std::vector<std::string> out;
  for (const char* variable : {"GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "SDF_PATH"}) {
    const char* value = std::getenv(variable);
    if (value == nullptr) continue;
    const std::string list = value;
    for (std::size_t start = 0; start <= list.size();) {
      const std::size_t colon = std::min(list.find(':', start), list.size());
      if (colon > start) out.push_back(list.substr(start, colon - start));
      start = colon + 1;
    }
  }
  return out;
}

/// How deep <include>s may nest (a world including a robot including its gripper is three).
constexpr int max_include_depth = 16;

/// The files libsdformat will read for the <include>s of `text` (the file `path`), checked before
/// it reads them: each a regular file (a FIFO or a device would block it), well-formed and within
/// max_xml_depth (description/xml.hpp), and no <include> cycle or nesting beyond
/// max_include_depth (libsdformat follows either until it runs out of stack). A URI that cannot
/// be found here is left to libsdformat, which says so.
void check_includes(const std::string& path, const std::string& text, std::vector<std::string>& stack) {
  namespace fs = std::filesystem;
  const XmlDocument xml(path, text);
  std::vector<const tinyxml2::XMLElement*> walk;
  if (xml.root()) walk.push_back(xml.root());
  const fs::path dir = fs::path(path).parent_path();
  while (!walk.empty()) {
    const tinyxml2::XMLElement* e = walk.back();
    walk.pop_back();
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk.push_back(c);
    if (std::string(e->Name()) != "include") continue;
    const tinyxml2::XMLElement* uri_element = e->FirstChildElement("uri");
    const char* written = uri_element ? uri_element->GetText() : nullptr;
    if (written == nullptr) continue;
    std::string uri = written;
    uri.erase(0, uri.find_first_not_of(" \t\r\n"));
    uri.erase(uri.find_last_not_of(" \t\r\n") + 1);
    std::vector<fs::path> candidates;
    if (uri.rfind("model://", 0) == 0) {
      for (const std::string& root : model_paths()) candidates.push_back(fs::path(root) / uri.substr(8));
    } else if (uri.find("://") == std::string::npos || uri.rfind("file://", 0) == 0) {
      const fs::path file = uri.rfind("file://", 0) == 0 ? fs::path(uri.substr(7)) : fs::path(uri);
      candidates.push_back(file.is_absolute() ? file : dir / file);
    }
    const Location where = xml.at(uri_element);
    for (const fs::path& candidate : candidates) {
      std::error_code ec;
      const fs::file_status status = fs::status(candidate, ec);
      if (ec || !fs::exists(status)) continue;
      std::vector<fs::path> files;
      if (fs::is_directory(status)) {
        // A model's directory: libsdformat reads its model.config, then the <sdf> files it names.
        const fs::path config = candidate / "model.config";
        if (!fs::exists(config, ec)) break;
        std::string config_text;
        if (const auto problem = read_input_file(config.string(), false, config_text))
          throw DescriptionError(where, "include.uri", config.string() + " " + problem->why);
        const XmlDocument model_config(config.string(), config_text);
        for (const tinyxml2::XMLElement* m = model_config.root(); m; m = nullptr)
          for (const tinyxml2::XMLElement* f = m->FirstChildElement("sdf"); f; f = f->NextSiblingElement("sdf"))
            if (f->GetText()) files.push_back(candidate / f->GetText());
      } else {
        files.push_back(candidate);
      }
      for (const fs::path& file : files) {
        const std::string name = fs::weakly_canonical(file, ec).string();
        if (std::find(stack.begin(), stack.end(), name) != stack.end())
          throw DescriptionError(where, "include.uri", "expected includes that end, found a cycle: " + quote(uri) + " includes " +
                                                           quote(file.string()) + " again");
        if (stack.size() >= static_cast<std::size_t>(max_include_depth))
          throw DescriptionError(where, "include.uri", "expected <include>s nested at most " + std::to_string(max_include_depth) +
                                                           " deep, found more");
        std::string included;
        if (const auto problem = read_input_file(file.string(), false, included))
          throw DescriptionError(where, "include.uri", quote(file.string()) + ": " + problem->why);
        stack.push_back(name);
        check_includes(file.string(), included, stack);
        stack.pop_back();
      }
      break;  // libsdformat takes the first it finds
    }
  }
}

/// The ParserConfig of a load: model:// URIs found in model_paths().
sdf::ParserConfig parser_config() {
  sdf::ParserConfig config;
  for (const std::string& dir : model_paths()) config.AddURIPath("model://", dir);
  return config;
}

/// Silences urdfdom, which libsdformat calls for an included URDF, during a load: libsdformat
/// reports what it could not read itself.
class QuietUrdfdom : public console_bridge::OutputHandler {
 public:
  QuietUrdfdom() { console_bridge::useOutputHandler(this); }
  ~QuietUrdfdom() override { console_bridge::restorePreviousOutputHandler(); }
  QuietUrdfdom(const QuietUrdfdom&) = delete;
  QuietUrdfdom& operator=(const QuietUrdfdom&) = delete;
  void log(const std::string&, console_bridge::LogLevel, const char*, int) override {}
};

/// libsdformat's errors as problems. An inertia it finds invalid is left to the tree builder's
/// policy (tree.hpp), which loads a body slightly off physical with a warning; an <include> of a
/// world's other model that cannot be found is a warning when another model is loaded.
void add_errors(Reader& reader, const sdf::Errors& errors) {
  for (const sdf::Error& e : errors) {
    if (e.Code() == sdf::ErrorCode::LINK_INERTIA_INVALID) continue;
    const std::string xml_path = e.XmlPath().value_or("");
    const bool world_include = xml_path.rfind("/sdf/world", 0) == 0 && xml_path.find("/model") == std::string::npos &&
                               xml_path.find("/include") != std::string::npos;
    if (e.Code() == sdf::ErrorCode::URI_LOOKUP && world_include) {
      reader.missing_includes.push_back(reader.place(e).str() + ": " + e.Message());
      reader.warnings.push_back(warning_line(reader.place(e), "include",
                                             e.Message() + " (a model of the world beside the one loaded; left out)"));
      continue;
    }
    std::string message = "libsdformat: " + e.Message();
    if (e.Code() == sdf::ErrorCode::URI_LOOKUP)
      message += " (an <include> is found through GZ_SIM_RESOURCE_PATH, IGN_GAZEBO_RESOURCE_PATH or SDF_PATH; "
                 "a Fuel or other URI is not fetched)";
    reader.problems.add(reader.place(e), "", message);
  }
}

/// The model to load: the file's, or the world's one (or --model's).
const sdf::Model* chosen_model(const Reader& reader, const sdf::Root& root, const sdf::World** world) {
  const std::optional<std::string>& wanted = reader.options().model;
  const Location file{reader.path()};
  if (const sdf::Model* model = root.Model()) {
    if (wanted && *wanted != model->Name())
      throw DescriptionError(file, "--model",
                             "expected the name of a model of the file, found '" + *wanted + "'" +
                                 did_you_mean(*wanted, {model->Name()}) + "; the file's one model is '" + model->Name() + "'");
    return model;
  }
  std::vector<std::string> names;
  std::vector<std::pair<const sdf::World*, const sdf::Model*>> models;
  for (uint64_t w = 0; w < root.WorldCount(); ++w)
    for (uint64_t m = 0; m < root.WorldByIndex(w)->ModelCount(); ++m) {
      models.emplace_back(root.WorldByIndex(w), root.WorldByIndex(w)->ModelByIndex(m));
      names.push_back(models.back().second->Name());
    }
  // A model asked for, or the only one, may be behind an <include> that could not be found.
  const std::string unfound =
      reader.missing_includes.empty()
          ? ""
          : "; " + std::to_string(reader.missing_includes.size()) +
                " <include>s could not be found (model:// is looked up in GZ_SIM_RESOURCE_PATH, IGN_GAZEBO_RESOURCE_PATH "
                "and SDF_PATH):";
  if (root.WorldCount() == 0) throw DescriptionError(file, "", "expected a <model> or a <world> in the <sdf>, found neither");
  if (models.empty()) throw DescriptionError(file, "", "expected a <model> in the <world>, found none" + unfound, reader.missing_includes);
  if (wanted) {
    for (const auto& [w, m] : models)
      if (m->Name() == *wanted) return *world = w, m;
    throw DescriptionError(file, "--model",
                           "expected the name of a model of the world, found '" + *wanted + "'" +
                               did_you_mean(*wanted, names) + "; its " + std::to_string(names.size()) +
                               (names.size() == 1 ? " model is " : " models are ") + listed(names) + unfound,
                           reader.missing_includes);
  }
  if (models.size() > 1)
    throw DescriptionError(file, "--model",
                           "expected a world with one model, or --model naming one, found " + std::to_string(models.size()) +
                               " models: " + listed(names));
  *world = models.front().first;
  return models.front().second;
}

/// A link's body from its <inertial> (libsdformat's defaults, 1 kg and a unit inertia, where the
/// link has none, as Gazebo simulates it), in the link's frame.
LinkSpec link_spec(Reader& reader, const FlatLink& link) {
  LinkSpec spec;
  spec.name = link.name;
  spec.where = link.where;
  spec.field = link_field(link.name, "inertial");
  if (link.link == nullptr) return spec;  // "world": welded, no body
  const ignition::math::Inertiald& inertial = link.link->Inertial();
  const ignition::math::MassMatrix3d& mass = inertial.MassMatrix();
  const Eigen::Vector3d d = vector(mass.DiagonalMoments()), o = vector(mass.OffDiagonalMoments());  // ixy, ixz, iyz
  Eigen::Matrix3d I;
  I << d[0], o[0], o[1], o[0], d[1], o[2], o[1], o[2], d[2];
  NumericBody body;
  body.mass = mass.Mass();
  const Rigid X = rigid(inertial.Pose());
  for (const double x : {body.mass, X.p[0], X.p[1], X.p[2], d[0], d[1], d[2], o[0], o[1], o[2]})
    if (const auto problem = magnitude_problem(x)) {
      reader.problems.add(link.where, spec.field, *problem);
      return spec;
    }
  if (body.mass < 0) reader.problems.add(link.where, spec.field + ".mass", "expected a mass >= 0, found " + model::shortest_decimal(body.mass));
  body.com = cleaned_position(X.p);
  const Eigen::Matrix3d R = snapped(X.R);
  body.inertia = R.isIdentity(0) ? I : Eigen::Matrix3d(R * I * R.transpose());
  spec.written = "mass " + model::shortest_decimal(body.mass) + " kg, ixx=" + model::shortest_decimal(d[0]) +
                 " iyy=" + model::shortest_decimal(d[1]) + " izz=" + model::shortest_decimal(d[2]) +
                 " ixy=" + model::shortest_decimal(o[0]) + " ixz=" + model::shortest_decimal(o[1]) +
                 " iyz=" + model::shortest_decimal(o[2]);
  spec.body = to_body(body);
  const bool geometry = link.link->VisualCount() > 0 || link.link->CollisionCount() > 0;
  spec.shape_only = geometry && body.mass == 0;
  return spec;
}

/// A moving joint about (or along) `axis` (in {M}) through the joint frame's origin, stated in
/// the child link's frame, with the limits and dynamics of its <axis> (index `a`).
model::Joint moving_joint(Reader& reader, const FlatJoint& flat, const Rigid& X_child, unsigned a,
                          model::JointType type, const std::string& name) {
  const sdf::JointAxis* axis = flat.joint->Axis(a);
  const std::string field = joint_field(flat.name, a ? "axis2" : "axis");
  const Location where = axis ? reader.at(axis->Element()) : flat.where;
  model::Joint joint;
  joint.name = name;
  joint.where = flat.where;
  joint.type = type;
  joint.screw = GiNaC::matrix(6, 1);
  if (const auto problem = axis_problem(flat.axis[a])) {
    reader.problems.add(where, field + ".xyz", *problem);
    return joint;
  }
  const Eigen::Vector3d u = cleaned(Eigen::Vector3d(X_child.R.transpose() * flat.axis[a].normalized()));
  const bool rotation = model::traits(type).rotation;
  for (unsigned k = 0; k < 3; ++k) joint.screw(rotation ? k : k + 3, 0) = model::decimal(u[static_cast<int>(k)]);
  // A rotation about a line through the joint frame's origin r (in the child's frame), which need
  // not be the child's origin: v = r x w, computed from the decimals of r and w exactly, so that
  // the screw has no pitch (w . v = 0) in any form.
  const Eigen::Vector3d r = cleaned_position(flat.in_child.p);
  if (rotation && !r.isZero(0)) {
    const model::Vec3 rr = vec3(r);
    const auto w = [&](unsigned k) { return joint.screw(k, 0); };
    joint.screw(3, 0) = (rr(1, 0) * w(2) - rr(2, 0) * w(1)).expand();
    joint.screw(4, 0) = (rr(2, 0) * w(0) - rr(0, 0) * w(2)).expand();
    joint.screw(5, 0) = (rr(0, 0) * w(1) - rr(1, 0) * w(0)).expand();
  }
  if (axis == nullptr) return joint;

  JointValues v;
  if (flat.joint->Type() != sdf::JointType::CONTINUOUS) {
    // SDF writes "no limit" as +-1e16, its defaults.
    if (std::abs(axis->Lower()) < 1e16) v.lower = axis->Lower();
    if (std::abs(axis->Upper()) < 1e16) v.upper = axis->Upper();
  }
  // A negative effort or velocity is SDF's "no limit" (its default, -1).
  if (std::isfinite(axis->Effort()) && axis->Effort() >= 0) v.effort = axis->Effort();
  if (std::isfinite(axis->MaxVelocity()) && axis->MaxVelocity() >= 0) v.velocity = axis->MaxVelocity();
  v.viscous = axis->Damping();
  v.coulomb = axis->Friction();
  for (const auto& [x, what] : {std::pair{v.viscous, "dynamics.damping"}, std::pair{v.coulomb, "dynamics.friction"}})
    if (const auto problem = magnitude_problem(x)) {
      reader.problems.add(where, field + "." + what, *problem);
      return joint;
    }
  if (const auto problem = joint_values_problem(v)) {
    const std::map<std::string, std::string> sdf_name = {{"limits", "limit"},
                                                          {"limits.velocity", "limit.velocity"},
                                                          {"limits.effort", "limit.effort"},
                                                          {"friction.viscous", "dynamics.damping"},
                                                          {"friction.coulomb", "dynamics.friction"}};
    const auto named = sdf_name.find(problem->field);
    reader.problems.add(where, field + "." + (named == sdf_name.end() ? problem->field : named->second), problem->message);
    return joint;
  }
  const auto value = [](const std::optional<double>& x) -> std::optional<model::ex> {
    if (x) return model::ex(model::decimal(*x));
    return std::nullopt;
  };
  joint.limits.lower = value(v.lower);
  joint.limits.upper = value(v.upper);
  joint.limits.effort = value(v.effort);
  joint.limits.velocity = value(v.velocity);
  joint.viscous = model::decimal(v.viscous);
  joint.coulomb = model::decimal(v.coulomb);
  if (axis->SpringStiffness() != 0)
    reader.warnings.push_back(warning_line(where, field + ".dynamics.spring_stiffness",
                                           "a spring of " + model::shortest_decimal(axis->SpringStiffness()) +
                                               " is not modelled: the equations have no joint springs"));
  return joint;
}

}  // namespace

model::Model load_sdf(const std::string& path, const LoadOptions& options) {
  Reader reader(path, options);
  const std::string text = read_description_file(path);
  reader.index(text);
  std::vector<std::string> stack{std::filesystem::weakly_canonical(path).string()};
  check_includes(path, text, stack);

  sdf::Console::Instance()->SetQuiet(true);
  sdf::Root root;
  sdf::Errors errors;
  try {
    const QuietUrdfdom quiet;
    errors = root.Load(path, parser_config());
  } catch (const std::exception& e) {
    throw DescriptionError({path}, "", std::string("libsdformat cannot read it: ") + e.what());
  }
  add_errors(reader, errors);
  reader.problems.raise();

  const sdf::World* world = nullptr;
  const sdf::Model* top = chosen_model(reader, root, &world);
  const Location model_at = reader.at(top->Element());
  const Rigid X_world_model = world ? reader.resolve(top->SemanticPose(), "", top->Element(), "model.pose") : Rigid{};
  reader.flatten(*top, "", Rigid{});
  reader.problems.raise();

  // The tree: each link the child of one joint at most; the root the link no joint reaches
  // ("world" when a joint hangs the model from it), found from the canonical link.
  std::map<std::string, std::size_t> link_index;
  for (std::size_t k = 0; k < reader.links.size(); ++k) link_index[reader.links[k].name] = k;
  std::map<std::string, std::size_t> parent_joint;  // child link -> joint index
  std::string world_joint;
  for (std::size_t j = 0; j < reader.joints.size(); ++j) {
    const FlatJoint& joint = reader.joints[j];
    if (joint.parent == "world" && world_joint.empty()) world_joint = joint.name;
    if (const auto twice = parent_joint.find(joint.child); twice != parent_joint.end())
      reader.problems.add(joint.where, joint_field(joint.name, "child"),
                          "expected a tree, found a loop: link '" + joint.child + "' is the child of joint '" +
                              reader.joints[twice->second].name + "' and of joint '" + joint.name + "'");
    else
      parent_joint[joint.child] = j;
  }
  reader.problems.raise();
  if (!world_joint.empty()) {
    reader.links.insert(reader.links.begin(), FlatLink{"world", nullptr, X_world_model.inverse(), model_at});
    for (std::size_t k = 0; k < reader.links.size(); ++k) link_index[reader.links[k].name] = k;
  }
  std::string root_name = world_joint.empty() ? top->CanonicalLinkAndRelativeName().second : "world";
  if (root_name.empty() && !reader.links.empty()) root_name = reader.links.front().name;
  if (root_name.empty()) throw DescriptionError(model_at, "model[" + top->Name() + "]", "expected a model with a link, found none");
  std::set<std::string> seen{root_name};
  for (auto up = parent_joint.find(root_name); up != parent_joint.end(); up = parent_joint.find(root_name)) {
    root_name = reader.joints[up->second].parent;
    if (!seen.insert(root_name).second)
      throw DescriptionError(reader.joints[up->second].where, joint_field(reader.joints[up->second].name, "parent"),
                             "expected a tree, found a loop of joints through link '" + root_name + "'");
  }
  const bool fixed_base = top->Static() || !world_joint.empty();
  if (options.floating_base && fixed_base)
    throw DescriptionError(model_at, "--floating-base",
                           top->Static() ? "applies to a model that is not static, found <static>true</static>"
                                         : "applies to a model that is not joined to the world, found joint '" + world_joint +
                                               "' to the world");

  // Depth-first from the root, each link's child joints in document order.
  std::map<std::string, std::vector<std::size_t>> children;  // parent link -> joints
  for (std::size_t j = 0; j < reader.joints.size(); ++j) children[reader.joints[j].parent].push_back(j);
  TreeBuilder tree(model_at, options, Summation::floating);
  for (const std::string& warning : reader.warnings) tree.warn(warning);
  reader.warnings.clear();
  std::set<std::string> reached;
  std::vector<std::string> defaulted;  // links without <inertial>
  const auto spec_of = [&](const FlatLink& link) {
    // The root's body is welded to the world unless it floats: its default is not said.
    const bool welded = link.name == root_name && !options.floating_base;
    if (link.link && !welded && !link.link->Element()->HasElement("inertial")) defaulted.push_back(link.name);
    return link_spec(reader, link);
  };
  std::vector<std::string> walk{root_name};
  while (!walk.empty()) {
    const std::string name = walk.back();
    walk.pop_back();
    reached.insert(name);
    const FlatLink& link = reader.links[link_index.at(name)];
    if (name == root_name) tree.add_root(spec_of(link));
    else tree.add_link(spec_of(link));
    const std::vector<std::size_t>& below = children[name];
    for (const std::size_t j : below) {
      const FlatJoint& flat = reader.joints[j];
      if (!link_index.count(flat.child))  // libsdformat resolves a joint's child to a link; said in case it does not
        throw DescriptionError(flat.where, joint_field(flat.name, "child"), "expected a link, found " + quote(flat.child));
      const FlatLink& child = reader.links[link_index.at(flat.child)];
      JointSpec spec;
      spec.name = flat.name;
      spec.where = flat.where;
      spec.parent_link = name;
      spec.child_link = flat.child;
      spec.origin = pose_of(link.X.inverse() * child.X);
      const sdf::JointType type = flat.joint->Type();
      if (type == sdf::JointType::REVOLUTE || type == sdf::JointType::CONTINUOUS)
        spec.moving = moving_joint(reader, flat, child.X, 0, model::JointType::revolute, flat.name);
      else if (type == sdf::JointType::PRISMATIC)
        spec.moving = moving_joint(reader, flat, child.X, 0, model::JointType::prismatic, flat.name);
      else if (type == sdf::JointType::UNIVERSAL || type == sdf::JointType::REVOLUTE2) {
        // Two revolute joints through a massless cross, which is where the child is at q = 0:
        // the first about <axis>, fixed in the parent; the second about <axis2>, fixed in the child.
        LinkSpec cross;
        cross.name = flat.name + "::cross";
        cross.where = flat.where;
        cross.field = joint_field(flat.name, "cross");
        cross.body = model::Body{};
        cross.checked = true;
        tree.add_link(cross);
        spec.child_link = cross.name;
        spec.moving = moving_joint(reader, flat, child.X, 0, model::JointType::revolute, flat.name + "::axis");
        spec.name = flat.name + "::axis";
        JointSpec second;
        second.name = flat.name + "::axis2";
        second.where = flat.where;
        second.parent_link = cross.name;
        second.child_link = flat.child;
        second.moving = moving_joint(reader, flat, child.X, 1, model::JointType::revolute, second.name);
        tree.add_joint(std::move(spec));
        tree.add_joint(std::move(second));
        continue;
      } else if (type != sdf::JointType::FIXED)
        spec.unsupported = std::string("expected ") + moving_sdf_types + " or fixed inside the tree, found " + type_word(type) +
                           " (eomgen models joints of one coordinate each; a universal joint as two)";
      tree.add_joint(std::move(spec));
    }
    for (auto j = below.rbegin(); j != below.rend(); ++j) walk.push_back(reader.joints[*j].child);
  }
  reader.problems.raise();

  for (const FlatFrame& frame : reader.frames) {
    if (!reached.count(frame.body)) continue;
    tree.add_frame({frame.name, frame.body, pose_of(reader.links[link_index.at(frame.body)].X.inverse() * frame.X), frame.where});
  }
  std::vector<std::string> free_links;
  for (const FlatLink& link : reader.links)
    if (!reached.count(link.name)) free_links.push_back(link.name);
  if (!free_links.empty())
    tree.warn(warning_line(reader.links[link_index.at(free_links.front())].where, "link[" + free_links.front() + "]",
                           std::to_string(free_links.size()) + " links are joined to no joint of the tree from link " +
                               root_name + " (free bodies in Gazebo), left out: " + listed(free_links)));
  if (!defaulted.empty())
    tree.warn(warning_line(reader.links[link_index.at(defaulted.front())].where, "link[" + defaulted.front() + "]",
                           std::to_string(defaulted.size()) +
                               " links have no <inertial> and take SDF's default body, 1 kg with a unit inertia, as Gazebo "
                               "simulates them: " + listed(defaulted)));

  model::Model m;
  m.name = identifier_from(top->Name(), "robot", IdentifierUse::robot);
  if (m.name != top->Name()) {
    const auto problem = identifier_problem(top->Name(), IdentifierUse::robot);
    tree.warn(warning_line(model_at, "model.name",
                           "the model's name " + quote(top->Name()) + ": " + problem.value_or("") +
                               " (it names the generated namespace, C prefix and MATLAB class); using " + quote(m.name) +
                               " (generate --name chooses another)"));
  }
  m.source = path;
  m.format = std::string("SDF, read by libsdformat ") + SDF_VERSION_FULL;

  // Gravity in the root link's frame: the world's when the file states it.
  const Rigid X_world_root = X_world_model * reader.links[link_index.at(root_name)].X;
  const sdf::ElementPtr gravity = world && world->Element() ? world->Element()->FindElement("gravity") : nullptr;
  const bool stated = gravity && gravity->GetExplicitlySetInFile();  // libsdformat adds it, -9.8, when absent
  const Eigen::Vector3d g_world = stated ? vector(world->Gravity()) : Eigen::Vector3d(0, 0, -9.81);
  for (int k = 0; k < 3; ++k)
    if (const auto problem = magnitude_problem(g_world[k]))
      throw DescriptionError(reader.at(gravity), "world.gravity", *problem);
  const Eigen::Matrix3d R_root = snapped(X_world_root.R);
  if (stated || !R_root.isIdentity(0)) m.gravity = vec3(cleaned(Eigen::Vector3d(R_root.transpose() * g_world)));

  m = tree.finish(std::move(m));

  std::set<std::string> modelled;
  for (const model::Joint& joint : m.joints) modelled.insert(joint.name.raw());
  std::vector<std::string> skipped;
  for (const FlatJoint& joint : reader.joints) {
    const sdf::JointType type = joint.joint->Type();
    const bool two = type == sdf::JointType::UNIVERSAL || type == sdf::JointType::REVOLUTE2;
    if (type != sdf::JointType::FIXED && !modelled.count(two ? joint.name + "::axis" : joint.name)) skipped.push_back(joint.name);
  }
  std::vector<std::string> ends;
  for (const model::Frame& tip : m.tips) ends.push_back(tip.name.raw());
  const bool chain = m.is_chain() && m.tips.size() == 1;
  m.description = "Imported from the SDF model " + top->Name() + (world ? " of the world " + world->Name() : "") + ": the " +
                  (chain ? "chain" : "tree") + " from link " + root_name + " to " + listed(ends) +
                  (m.floating_base ? ", on link " + root_name + " as a floating base" : "") +
                  (top->Static() ? " (a static model: its base is fixed)" : "") + ".";
  if (!skipped.empty())
    m.description = m.description.raw() + " Not modelled (off the " + (chain ? "chain" : "tree") + "): " + listed(skipped) + ".";
  return m;
}

}  // namespace eomgen::description
