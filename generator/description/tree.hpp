// The tree builder every reader feeds: a reader walks its own syntax and states links (each with
// its body as written, or none), the joints between them (moving or fixed) and named frames; the
// builder makes the Model. It holds what is the same for every format:
//   - what is modelled: the whole tree, or the paths from the root to the --tip frames;
//   - depth-first order (children in the order the reader stated them);
//   - the fixed-link merge: a link reached by fixed joints is summed into the moving link above it
//     (Steiner's theorem) and stays a named frame, usable as a tip;
//   - the default tips: the leaf frames of each link that carries no other moving joint;
//   - the floating base (the root link and what is fixed to it);
//   - mimic joints, coupled or independent (LoadOptions::mimic);
//   - the policy for bodies as vendors ship them, on the modelled bodies only (see finish());
//   - every problem of one description in one run: warnings in Model::warnings, errors in one
//     DescriptionError whose details list the others.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// Names for a reader's messages: "a, b, c"; a URDF or SDF joint's or link's field, joint[NAME].REST.
inline std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}
inline std::string joint_field(const std::string& name, const std::string& rest) { return "joint[" + name + "]." + rest; }
inline std::string link_field(const std::string& name, const std::string& rest) { return "link[" + name + "]." + rest; }

/// A link as the reader found it. Its frame is the frame of the joint that reaches it (for the
/// root, the base frame); its body is stated in that frame.
struct LinkSpec {
  std::string name;
  model::Location where;       // the link, for messages
  std::string field;           // the body's field in the reader's terms: "link[arm].inertial", "joints[2].link"
  std::optional<model::Body> body;  // none: the description gives no inertial
  /// Only geometry (a visual or collision shape) and no mass: a shape, not a frame anyone wants as
  /// a default tip (a calf's collision capsule beside its foot, a UR5's ee_link beside tool0).
  bool shape_only = false;
  std::string written;         // the inertia as written ("ixx=... iyy=..."), for messages; "" when the place says it
  /// The reader applied the inertia policy (settle_inertia) where it read the inertia, to place
  /// its messages at the tensor itself.
  bool checked = false;
};

/// A joint between two links: `origin` is the child link's frame in the parent link's frame at
/// q = 0. For a moving joint, `joint` holds its type, screw (in the child's frame), limits,
/// friction, armature, name and place; its origin, parent, link and symbols are the builder's.
struct JointSpec {
  std::string parent_link, child_link;
  model::Pose origin;
  std::optional<model::Joint> moving;  // none: a fixed joint (or an unsupported one)
  /// A planar joint (URDF's `planar`): the unit normal of its plane, in the child's frame. The
  /// builder makes it three joints of the model, NAME_x and NAME_y (prismatic along the plane's
  /// axes) then NAME_yaw (revolute about the normal), the child link on the last; `moving` holds
  /// its name, place, limits and friction, given to the three.
  std::optional<std::array<double, 3>> planar;
  /// A joint the generator cannot model (a floating or planar joint inside the tree): the error,
  /// raised only if the joint is on the modelled tree. Off it, it and what hangs from it are left out.
  std::optional<std::string> unsupported;
  std::string name;
  /// The coordinate's name (YAML `coordinate:`), its symbols made by the reader; "" gives q1, q2,
  /// ... in depth-first order.
  std::string coordinate;
  model::Location where;
  /// URDF <mimic>, a YAML joint's `mimic:`: q = multiplier q_joint + offset.
  struct MimicSpec {
    std::string joint;
    model::ex multiplier = 1, offset = 0;
    model::Location where;
  };
  std::optional<MimicSpec> mimic;
};

/// A named frame fixed in a link (a site, a tool point), besides the links themselves.
struct FrameSpec {
  std::string name, link;
  model::Pose pose;  // in the link's frame
  model::Location where;
};

/// How bodies fixed together are summed. exact: symbolically (GiNaC), so a description's
/// parameters stay parameters. floating: in doubles, each result the shortest decimal that reads
/// back (numbers read from a binary source, where exact sums of 17-digit decimals would only
/// print long).
enum class Summation { exact, floating };

class TreeBuilder {
 public:
  /// `at`: where an error about the options (--tip) is placed (a URDF's <robot> element).
  TreeBuilder(model::Location at, const LoadOptions& options, Summation summation, GiNaC::exmap defaults = {});
  void add_root(LinkSpec root);
  void add_link(LinkSpec link);
  void add_joint(JointSpec joint);
  void add_frame(FrameSpec frame);
  /// Warnings the reader found on the way, kept in order before the builder's.
  void warn(std::string line) { warnings_.push_back(std::move(line)); }

  /// The Model: `base` gives what the reader knows beyond the tree (name, description, source,
  /// parameters, gravity). `options.tip` names links or frames; `options.floating_base` frees
  /// the root link. Coordinates without symbols are named q1, q2, ... in depth-first order.
  ///
  /// The bodies of the modelled links (the moving links, what is fixed to them, and a floating
  /// base) are checked as vendors ship them, the way Pinocchio and MuJoCo load them:
  ///   - a body off the triangle inequality (at any margin: dummy links with every entry 1e-6,
  ///     sensor covers, CAD placeholders) loads as written, one warning each;
  ///   - a principal moment negative beyond inertia_tolerance of the largest is an error: such
  ///     a body can make M indefinite;
  ///   - `--strict` refuses every body that is not physical, all in one error;
  ///   - `--repair-inertia` moves each to the nearest physical inertia, reporting each change and
  ///     what the changes do to the largest entry of M;
  ///   - moving links with no inertial are listed in one warning;
  ///   - a joint that moves no mass, no inertia and no armature makes M singular for every q:
  ///     an error naming the joints and their links.
  model::Model finish(model::Model base);

 private:
  struct Link {
    LinkSpec spec;
    int parent_joint = -1;          // index into joints_, -1 for the root
    std::vector<int> child_joints;  // in the order stated
    std::vector<int> frames;        // index into frames_
  };
  const Link& link(const std::string& name) const;
  std::vector<std::string> tip_names(const std::string& list) const;
  std::vector<std::string> frame_names() const;

  model::Location at_;
  std::string file_;
  LoadOptions options_;
  Summation summation_;
  GiNaC::exmap defaults_;
  std::vector<Link> links_;
  std::vector<JointSpec> joints_;
  std::vector<FrameSpec> frames_;
  std::vector<std::string> warnings_;
};

}  // namespace eomgen::description
