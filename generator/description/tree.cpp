#include "description/tree.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "description/checks.hpp"
#include "description/inertia.hpp"
#include "description/names.hpp"
#include "eomgen/crba.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"

namespace eomgen::description {

namespace {

using model::ex;

// ---------------------------------------------------------------------------------------------
// Summing bodies fixed together

bool is_zero(const NumericBody& b) { return b.mass == 0 && b.inertia.isZero(0); }

/// Bodies in one frame summed in doubles: mass, mass-weighted centre, Steiner's theorem.
NumericBody sum_numeric(const std::vector<NumericBody>& bodies) {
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

/// A body stated in a link's frame, placed in the carrier's frame at `pose` (numerically: the
/// pose's rotation applied as the doubles it evaluates to).
NumericBody moved(const NumericBody& b, const model::Pose& pose, const GiNaC::exmap& values) {
  const Eigen::Matrix3d R = model::evaluate_mat3(pose.R, values);
  NumericBody out = b;
  out.com = R * b.com + model::evaluate_vec3(pose.p, values);
  out.inertia = R.isIdentity(0) ? b.inertia : Eigen::Matrix3d(R * b.inertia * R.transpose());
  return out;
}

bool is_identity(const model::Pose& pose) {
  for (unsigned r = 0; r < 3; ++r) {
    if (!pose.p(r, 0).is_zero()) return false;
    for (unsigned c = 0; c < 3; ++c)
      if (!(pose.R(r, c) - (r == c ? 1 : 0)).is_zero()) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Names, for messages

/// Names as lines of at most about 100 characters, indented: a list too long for one line.
std::vector<std::string> wrapped(const std::vector<std::string>& names) {
  std::vector<std::string> lines;
  std::string line;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string word = names[i] + (i + 1 < names.size() ? "," : "");
    if (!line.empty() && line.size() + 1 + word.size() > 100) lines.push_back(line), line.clear();
    line += (line.empty() ? "  " : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string g(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

}  // namespace

TreeBuilder::TreeBuilder(model::Location at, const LoadOptions& options, Summation summation, GiNaC::exmap defaults)
    : at_(at), file_(at.file), options_(options), summation_(summation), defaults_(std::move(defaults)) {}

void TreeBuilder::add_root(LinkSpec root) {
  links_.insert(links_.begin(), Link{std::move(root), -1, {}, {}});
}

void TreeBuilder::add_link(LinkSpec link) { links_.push_back(Link{std::move(link), -1, {}, {}}); }

void TreeBuilder::add_joint(JointSpec joint) { joints_.push_back(std::move(joint)); }

void TreeBuilder::add_frame(FrameSpec frame) { frames_.push_back(std::move(frame)); }

const TreeBuilder::Link& TreeBuilder::link(const std::string& name) const {
  for (const Link& l : links_)
    if (l.spec.name == name) return l;
  throw std::logic_error("TreeBuilder: no link " + name);
}

std::vector<std::string> TreeBuilder::frame_names() const {
  std::vector<std::pair<model::Location, std::string>> placed;
  for (const Link& l : links_) placed.emplace_back(l.spec.where, l.spec.name);
  for (const FrameSpec& f : frames_) placed.emplace_back(f.where, f.name);
  // In the order of the file, as a reader of it looks for them.
  std::stable_sort(placed.begin(), placed.end(), [](const auto& a, const auto& b) {
    return std::pair(a.first.line, a.first.column) < std::pair(b.first.line, b.first.column);
  });
  std::vector<std::string> names;
  for (const auto& [where, name] : placed) names.push_back(name);
  return names;
}

std::vector<std::string> TreeBuilder::tip_names(const std::string& list) const {
  const model::Location& at = at_;
  std::vector<std::string> names;
  for (std::size_t start = 0;;) {
    const std::size_t comma = list.find(',', start);
    std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!name.empty() && blank(name.back())) name.pop_back();
    name.erase(name.begin(), std::find_if_not(name.begin(), name.end(), blank));
    if (name.empty()) throw DescriptionError(at, "--tip", "expected link or frame names separated by commas, found " + quote(list));
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw DescriptionError(at, "--tip", "expected each frame once, found '" + name + "' twice");
    names.push_back(name);
    if (comma == std::string::npos) return names;
    start = comma + 1;
  }
}

model::Model TreeBuilder::finish(model::Model m) {
  Problems problems;
  if (links_.empty()) throw std::logic_error("TreeBuilder: no root");

  // The structure: each link's joints, by name.
  std::map<std::string, int> link_index;
  for (std::size_t k = 0; k < links_.size(); ++k) link_index[links_[k].spec.name] = static_cast<int>(k);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const JointSpec& spec = joints_[j];
    Link& parent = links_[static_cast<std::size_t>(link_index.at(spec.parent_link))];
    Link& child = links_[static_cast<std::size_t>(link_index.at(spec.child_link))];
    parent.child_joints.push_back(static_cast<int>(j));
    child.parent_joint = static_cast<int>(j);
  }
  std::map<std::string, std::pair<int, model::Location>> frame_of;  // frame name -> link index, where
  for (std::size_t k = 0; k < links_.size(); ++k) frame_of[links_[k].spec.name] = {static_cast<int>(k), links_[k].spec.where};
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    const FrameSpec& frame = frames_[f];
    if (const auto twice = frame_of.find(frame.name); twice != frame_of.end())
      problems.add(frame.where, "frame[" + frame.name + "]",
                   "expected a frame name no link or frame has, found '" + frame.name + "' again (first at " +
                       twice->second.second.str() + ")");
    frame_of[frame.name] = {link_index.at(frame.link), frame.where};
    links_[static_cast<std::size_t>(link_index.at(frame.link))].frames.push_back(static_cast<int>(f));
  }
  problems.raise();

  // What is modelled: the whole tree, or the union of the paths from the root to the --tip frames.
  std::vector<std::string> tips;
  std::set<int> selected;  // link indices
  if (options_.tip) {
    const std::vector<std::string> known = frame_names();
    for (const std::string& name : tip_names(*options_.tip)) {
      const auto found = frame_of.find(name);
      if (found == frame_of.end())
        throw DescriptionError(at_, "--tip",
                               "expected the name of a link or frame, found '" + name + "'" + did_you_mean(name, known) +
                                   "; the " + std::to_string(known.size()) + " links and frames are:",
                               wrapped(known));
      tips.push_back(name);
      for (int l = found->second.first; l >= 0 && selected.insert(l).second;) {
        const int j = links_[static_cast<std::size_t>(l)].parent_joint;
        l = j < 0 ? -1 : link_index.at(joints_[static_cast<std::size_t>(j)].parent_link);
      }
    }
  }
  const auto in_tree = [&](int l) { return tips.empty() || selected.count(l) > 0; };

  // Depth-first from the root, children in the order stated: each moving joint becomes the
  // Model's next joint; a fixed joint places its child link on the link it hangs from.
  struct Placed {
    int carrier = -1;   // the Model joint whose link carries the link (-1: the base)
    model::Pose pose;   // the link's frame in {j_carrier} (in the root link's frame for -1)
  };
  std::vector<Placed> placed(links_.size());
  std::vector<int> model_joint_of(joints_.size(), -1);
  std::vector<int> carried;  // every link placed, depth-first: the modelled ones and those fixed to them
  struct Visit {
    int link;
    Placed from;
    bool modelled;  // on the modelled tree; otherwise fixed to a modelled link, off the --tip paths
  };
  // Joints the builder makes (a planar joint's three, a planar base's): no link of the file's own
  // but the last, so none of them is reported massless.
  std::set<int> made;
  // Three joints of the model for a plane's motion: along e1, along e2, about n = e1 x e2, the
  // first at `origin` on `carrier`; returns the last (which carries the link).
  const auto add_plane = [&](const model::Joint& like, int carrier, const model::Pose& origin, const Eigen::Vector3d& n,
                             const std::string& link_name) {
    const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e1 = (a - a.dot(n) * n).normalized(), e2 = n.cross(e1);
    const Eigen::Vector3d plane_axes[3] = {e1, e2, n};
    const char* suffix[3] = {"_x", "_y", "_yaw"};
    for (int k = 0; k < 3; ++k) {
      model::Joint joint = like;
      joint.name = like.name.raw() + suffix[k];
      joint.type = k < 2 ? model::JointType::prismatic : model::JointType::revolute;
      joint.screw = GiNaC::matrix(6, 1);
      for (unsigned i = 0; i < 3; ++i)
        joint.screw(k < 2 ? i + 3 : i, 0) = model::decimal(plane_axes[k][static_cast<int>(i)]);
      // A planar joint's limits in a file are of the whole motion: none for its parts; its damping
      // and friction act on each.
      joint.limits = {};
      joint.parent = k == 0 ? carrier : m.dof() - 1;
      joint.origin = k == 0 ? origin : model::Pose{};
      joint.link_name = k == 2 ? link_name : link_name + suffix[k];
      model::make_joint_symbols(joint, "q" + std::to_string(m.joints.size() + 1));
      if (k < 2) made.insert(m.dof());
      m.joints.push_back(joint);
    }
    return m.dof() - 1;
  };
  Placed root_placed;
  if (options_.planar_base) {
    if (options_.floating_base)
      throw DescriptionError(at_, "--planar-base", "expected a planar or a floating base, found both (--floating-base, or the "
                                                   "description's own free joint)");
    for (const JointSpec& spec : joints_)
      for (const char* name : {"base_x", "base_y", "base_yaw"})
        if (spec.name == name)
          throw DescriptionError(spec.where, "--planar-base",
                                 std::string("the planar base's joints are base_x, base_y and base_yaw; the description has a joint ") + name);
    model::Joint base;
    base.name = "base";
    base.where = at_;
    root_placed.carrier = add_plane(base, -1, model::Pose{}, Eigen::Vector3d::UnitZ(), links_.front().spec.name);
  }
  std::vector<Visit> stack{{0, root_placed, true}};
  while (!stack.empty()) {
    const Visit visit = stack.back();
    stack.pop_back();
    const Link& here_link = links_[static_cast<std::size_t>(visit.link)];
    Placed here = visit.from;
    if (const int j = here_link.parent_joint; j >= 0) {
      const JointSpec& spec = joints_[static_cast<std::size_t>(j)];
      if (spec.unsupported) throw DescriptionError(spec.where, "joint[" + spec.name + "].type", *spec.unsupported);
      const model::Pose origin = is_identity(visit.from.pose) ? spec.origin : visit.from.pose * spec.origin;
      if (spec.planar) {
        const auto& n = *spec.planar;
        model_joint_of[static_cast<std::size_t>(j)] = add_plane(*spec.moving, visit.from.carrier, origin,
                                                                Eigen::Vector3d(n[0], n[1], n[2]), spec.child_link);
        here = {m.dof() - 1, model::Pose{}};
      } else if (!spec.moving) {
        here.pose = origin;
      } else {
        model::Joint joint = *spec.moving;
        joint.parent = visit.from.carrier;
        joint.origin = origin;
        joint.link_name = spec.child_link;
        if (spec.coordinate.empty()) model::make_joint_symbols(joint, "q" + std::to_string(m.joints.size() + 1));
        model_joint_of[static_cast<std::size_t>(j)] = m.dof();
        m.joints.push_back(joint);
        here = {m.dof() - 1, model::Pose{}};
      }
    }
    placed[static_cast<std::size_t>(visit.link)] = here;
    carried.push_back(visit.link);
    const auto& children = here_link.child_joints;
    for (auto c = children.rbegin(); c != children.rend(); ++c) {
      const JointSpec& spec = joints_[static_cast<std::size_t>(*c)];
      const int child = link_index.at(spec.child_link);
      // Off the modelled tree, the links fixed to a modelled link come along: they move with it.
      if (visit.modelled && in_tree(child)) stack.push_back({child, here, true});
      else if (!spec.moving && !spec.unsupported) stack.push_back({child, here, false});
    }
  }

  if (m.joints.empty())
    throw DescriptionError(at_, options_.tip ? "--tip" : "",
                           "expected at least one moving joint between the root link " + links_.front().spec.name +
                               (tips.empty() ? " and the ends of its tree"
                                             : (tips.size() == 1 ? " and the tip " : " and the tips ") + listed(tips)) +
                               ", found none");

  // The bodies of the modelled links, as vendors ship them: checked, summed into their carriers.
  const bool modelled_base = options_.floating_base;
  std::vector<std::vector<NumericBody>> numeric_parts(m.joints.size() + 1);  // [carrier + 1]
  std::vector<std::vector<model::Body>> exact_parts(m.joints.size() + 1);
  std::vector<bool> has_inertial(m.joints.size() + 1, false), lacks_inertial(m.joints.size() + 1, false);
  bool repaired = false;
  std::vector<std::vector<NumericBody>> written_parts(m.joints.size() + 1);
  for (const int l : carried) {
    const Link& link = links_[static_cast<std::size_t>(l)];
    const Placed& at = placed[static_cast<std::size_t>(l)];
    if (at.carrier < 0 && !modelled_base) continue;  // welded to the world: not part of the dynamics
    const std::size_t slot = static_cast<std::size_t>(at.carrier + 1);
    if (!link.spec.body) {
      lacks_inertial[slot] = true;
      continue;
    }
    has_inertial[slot] = true;
    model::Body body = *link.spec.body;
    NumericBody n = numeric(body, defaults_);
    written_parts[slot].push_back(moved(n, at.pose, defaults_));
    const std::optional<Eigen::Matrix3d> nearest =
        link.spec.checked ? std::nullopt
                          : settle_inertia(n.inertia, link.spec.where, link.spec.field + ".inertia", link.spec.written,
                                           options_, warnings_, problems);
    if (nearest) {
      n.inertia = *nearest;
      repaired = true;
      body.inertia = to_body(n).inertia;
    }
    if (summation_ == Summation::floating)
      numeric_parts[slot].push_back(nearest ? moved(n, at.pose, defaults_) : written_parts[slot].back());
    else if (link.parent_joint < 0 || joints_[static_cast<std::size_t>(link.parent_joint)].moving)
      exact_parts[slot].push_back(body);  // the carrier's own link, in its own frame
    else
      exact_parts[slot].push_back(transform_body(body, at.pose));
  }
  const auto summed = [&](std::size_t slot) {
    if (summation_ == Summation::floating) return to_body(sum_numeric(numeric_parts[slot]));
    if (exact_parts[slot].empty()) return model::Body{};
    return combine(exact_parts[slot], defaults_);
  };
  for (std::size_t i = 0; i < m.joints.size(); ++i) m.joints[i].link = summed(i + 1);
  if (modelled_base) {
    m.floating_base = true;
    m.base = summed(0);
    m.base_name = links_.front().spec.name;
  }

  // Links that move and have no inertial anywhere in their rigid group: massless in the model.
  std::vector<std::string> massless;
  for (std::size_t i = 0; i < m.joints.size(); ++i)
    if (!has_inertial[i + 1] && !made.count(static_cast<int>(i))) {
      massless.push_back(m.joints[i].link_name.raw());
      m.joints[i].inertial_given = false;
    }
  if (!massless.empty()) {
    double mass = modelled_base ? model::evaluate(m.base.mass, defaults_) : 0;
    for (const model::Joint& j : m.joints) mass += model::evaluate(j.link.mass, defaults_);
    const model::Location where = link(massless.front()).spec.where;
    warn(warning_line(where, "link[" + massless.front() + "]",
                      std::to_string(massless.size()) + " of the " + std::to_string(m.joints.size()) +
                          " moving links have no inertial and are massless in the model (its mass, " + g(mass) +
                          " kg, is the other links'): " + listed(massless)));
  }

  // Mimic joints: coupled to their source, or independent with one warning.
  std::map<std::string, int> joint_named;
  for (std::size_t i = 0; i < m.joints.size(); ++i) joint_named[m.joints[i].name.raw()] = static_cast<int>(i);
  std::vector<std::string> independent;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const JointSpec& spec = joints_[j];
    const int i = model_joint_of[j];
    if (!spec.mimic || i < 0) continue;
    const std::string field = "joint[" + spec.name + "].mimic";
    if (options_.mimic == MimicPolicy::independent) {
      independent.push_back(spec.name + " (mimics " + spec.mimic->joint + ")");
      continue;
    }
    const double multiplier = model::evaluate(spec.mimic->multiplier, defaults_);
    if (multiplier == 0 || !std::isfinite(multiplier))
      problems.add(spec.mimic->where, field + ".multiplier", "expected a finite multiplier other than 0, found " + g(multiplier));
    if (spec.mimic->joint == spec.name) {
      problems.add(spec.mimic->where, field, "expected another joint, found the joint itself");
      continue;
    }
    const auto source = joint_named.find(spec.mimic->joint);
    if (source == joint_named.end()) {
      std::vector<std::string> names;
      for (const auto& [name, k] : joint_named) names.push_back(name);
      bool fixed = false;
      for (const JointSpec& other : joints_)
        if (other.name == spec.mimic->joint) fixed = true;
      problems.add(spec.mimic->where, field,
                   fixed ? "expected a moving joint of the model, found '" + spec.mimic->joint +
                               "', which is fixed or off the modelled tree"
                         : "expected the name of a joint, found '" + spec.mimic->joint + "'" +
                               did_you_mean(spec.mimic->joint, names));
      continue;
    }
    m.joints[static_cast<std::size_t>(i)].mimic = model::Mimic{source->second, spec.mimic->multiplier, spec.mimic->offset, spec.mimic->where};
  }
  // A mimic of a mimic: the chain followed to its independent end; a cycle refused.
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    model::Joint& joint = m.joints[i];
    if (!joint.mimic) continue;
    std::vector<int> path{static_cast<int>(i)};
    ex multiplier = joint.mimic->multiplier, offset = joint.mimic->offset;
    int source = joint.mimic->source;
    bool cycle = false;
    while (const auto& next = m.joints[static_cast<std::size_t>(source)].mimic) {
      if (std::find(path.begin(), path.end(), source) != path.end()) {
        cycle = true;
        break;
      }
      path.push_back(source);
      offset = multiplier * next->offset + offset;
      multiplier = multiplier * next->multiplier;
      source = next->source;
    }
    if (cycle) {
      std::vector<std::string> names;
      for (const int k : path) names.push_back(m.joints[static_cast<std::size_t>(k)].name.raw());
      names.push_back(m.joints[static_cast<std::size_t>(source)].name.raw());
      std::string loop;
      for (const std::string& n : names) loop += (loop.empty() ? "" : " -> ") + n;
      problems.add(joint.mimic->where, "joint[" + joint.name.raw() + "].mimic",
                   "expected mimic joints that end at an independent joint, found a cycle: " + loop);
      continue;
    }
    joint.mimic->multiplier = multiplier.expand();
    joint.mimic->offset = offset.expand();
    joint.mimic->source = source;
  }
  // A coordinate that moves nothing because the description leaves inertials out: M's row and
  // column are zero at every q, said here at load. (A coupled joint's bodies count for its
  // source. Masses written as zero, or parameters that are zero by default, are the symbolic
  // engine's to find: it knows whether M is singular for every parameter value.)
  std::vector<std::string> singular;
  std::optional<model::Location> singular_at;
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    if (m.joints[i].mimic) continue;
    std::vector<std::string> links;
    bool moves_something = model::evaluate(m.joints[i].armature, defaults_) != 0, left_out = false;
    for (std::size_t top = 0; top < m.joints.size(); ++top) {
      const bool moved_by_i = top == i || (m.joints[top].mimic && m.joints[top].mimic->source == static_cast<int>(i));
      if (!moved_by_i) continue;
      for (const int k : m.subtree(static_cast<int>(top))) {
        const model::Joint& j = m.joints[static_cast<std::size_t>(k)];
        const NumericBody b = numeric(j.link, defaults_);
        const bool rotates = model::traits(m.joints[i].type).rotation;  // a translation moves mass only
        if (b.mass != 0 || (rotates && !b.inertia.isZero(0))) moves_something = true;
        links.push_back(j.link_name.raw());
        if (lacks_inertial[static_cast<std::size_t>(k) + 1]) left_out = true;
      }
    }
    if (moves_something || !left_out) continue;
    singular.push_back(m.joints[i].name.raw() + " (" + listed(links) + ")");
    if (!singular_at) singular_at = m.joints[i].where;
  }
  if (!singular.empty())
    warn(warning_line(*singular_at, "",
                      "M is singular at every q: " + std::to_string(singular.size()) +
                          (singular.size() == 1 ? " joint moves" : " joints move") +
                          " only massless links (inertials left out), without armature: " + listed(singular) +
                          "; forward dynamics is left out of a header; give the links inertials, or model less (--tip)"));
  problems.raise();
  if (!independent.empty()) {
    const JointSpec* first = nullptr;
    for (const JointSpec& spec : joints_)
      if (spec.mimic && !first) first = &spec;
    warn(warning_line(first->mimic->where, "joint[" + first->name + "].mimic",
                      "modelled as independent joints, each with its own coordinate: " + listed(independent)));
  }

  // The tips: the --tip frames in their order; by default, the leaf frames of each moving link
  // that carries no other moving joint: the links fixed below it that carry no further link, and
  // named frames. Shapes (geometry, no mass) count only where there is nothing else: a Go2's
  // calf has its foot and a collision capsule, a UR5's wrist tool0 and ee_link (a box of no
  // mass). A link with nothing fixed below it is its own tip.
  const auto frame_at = [&](const std::string& name) {
    const int l = frame_of.at(name).first;
    const Placed& at = placed[static_cast<std::size_t>(l)];
    for (const int f : links_[static_cast<std::size_t>(l)].frames)
      if (frames_[static_cast<std::size_t>(f)].name == name) return model::Frame{name, at.carrier, at.pose * frames_[static_cast<std::size_t>(f)].pose};
    return model::Frame{name, at.carrier, at.pose};
  };
  m.tips.clear();
  if (!tips.empty()) {
    for (const std::string& name : tips) m.tips.push_back(frame_at(name));
  } else {
    std::vector<bool> carries(m.joints.size(), false);
    for (const model::Joint& joint : m.joints)
      if (joint.parent >= 0) carries[static_cast<std::size_t>(joint.parent)] = true;
    for (std::size_t i = 0; i < m.joints.size(); ++i) {
      if (carries[i]) continue;
      std::vector<std::string> leaves, shapes;
      const int top = link_index.at(m.joints[i].link_name.raw());
      std::vector<int> walk{top};
      while (!walk.empty()) {
        const int l = walk.back();
        walk.pop_back();
        const Link& here = links_[static_cast<std::size_t>(l)];
        for (const int f : here.frames) leaves.push_back(frames_[static_cast<std::size_t>(f)].name);
        std::vector<int> fixed_children;
        for (const int c : here.child_joints)
          if (!joints_[static_cast<std::size_t>(c)].moving && !joints_[static_cast<std::size_t>(c)].unsupported)
            fixed_children.push_back(link_index.at(joints_[static_cast<std::size_t>(c)].child_link));
        if (fixed_children.empty() && l != top) (here.spec.shape_only ? shapes : leaves).push_back(here.spec.name);
        for (auto c = fixed_children.rbegin(); c != fixed_children.rend(); ++c) walk.push_back(*c);
      }
      if (leaves.empty()) leaves = shapes;  // a flange written with a collision sphere is still the flange
      if (leaves.empty()) leaves.push_back(m.joints[i].link_name.raw());
      for (const std::string& name : leaves) m.tips.push_back(frame_at(name));
    }
  }

  std::vector<Place> places;
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    // A joint the builder made (a plane's x and y) has no link of the file's: its place is the
    // joint's own, in the file.
    if (made.count(static_cast<int>(i))) {
      places.push_back({m.joints[i].where, "joint[" + m.joints[i].name.raw() + "]"});
      continue;
    }
    const LinkSpec& spec = link(m.joints[i].link_name.raw()).spec;
    places.push_back({spec.where, spec.field});
  }
  check_model_values(m, places, Place{links_.front().spec.where, links_.front().spec.field});

  // What the repairs did to M: its largest entry, and the largest change, at q = 0 and two more states.
  if (repaired) {
    model::Model as_written = m;
    for (std::size_t i = 0; i < m.joints.size(); ++i) as_written.joints[i].link = to_body(sum_numeric(written_parts[i + 1]));
    if (modelled_base) as_written.base = to_body(sum_numeric(written_parts[0]));
    model::Model fixed_model = m;
    for (model::Model* each : {&as_written, &fixed_model})
      for (model::Joint& j : each->joints) j.mimic.reset();  // M of every joint, coupled or not
    const auto before = model::to_runtime(as_written, defaults_), after = model::to_runtime(fixed_model, defaults_);
    eomgen::Data<double> data_before(before), data_after(after);
    double largest = 0, change = 0;
    for (int s = 0; s < 3; ++s) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(before.nq());
      if (modelled_base) q[6] = 1;
      for (int k = modelled_base ? 7 : 0; k < q.size(); ++k) q[k] = s == 0 ? 0.0 : std::sin(1.7 * k + s);
      const Eigen::MatrixXd Mb = eomgen::crba(before, data_before, q);
      const Eigen::MatrixXd Ma = eomgen::crba(after, data_after, q);
      largest = std::max(largest, Mb.cwiseAbs().maxCoeff());
      change = std::max(change, (Ma - Mb).cwiseAbs().maxCoeff());
    }
    warn(warning_line({file_}, "--repair-inertia",
                      "the repairs change M by at most " + g(change) + " (its largest entry is " + g(largest) + ", " +
                          g(largest > 0 ? 100 * change / largest : 0) + "%), at q = 0 and two other states"));
  }

  m.warnings.insert(m.warnings.end(), warnings_.begin(), warnings_.end());
  return m;
}

}  // namespace eomgen::description
