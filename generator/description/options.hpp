// How a description is loaded: the choices a user makes on the command line (--tip, --model,
// --floating-base, --strict, --repair-inertia, --snap-angles, --param, --mimic, the xacro
// options), shared by every reader.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace eomgen::description {

/// What a mimic joint (URDF <mimic>, a YAML joint's `mimic:`) becomes.
enum class MimicPolicy {
  coupled,      // its coordinate tied to its source's (model::Mimic): no degree of freedom of its own
  independent,  // a joint of its own, the tie ignored (one warning names such joints)
};

struct LoadOptions {
  /// URDF, SDF: the tip links or frames, comma-separated ("A" or "A,B"): the sub-tree of the paths from the root
  /// to them, tips in that order; unset, the whole tree.
  std::optional<std::string> tip;
  /// SDF: the model of a world file to load (a world with one model takes it unasked).
  std::optional<std::string> model;
  /// URDF, SDF: the root link is a free-floating base body (a YAML states it with `base:`).
  bool floating_base = false;
  /// URDF, SDF, MJCF: the root link moves in the base frame's x-y plane, on three joints of the
  /// model before the description's: base_x and base_y (prismatic along {0}'s x and y) and base_yaw
  /// (revolute about z), a mobile manipulator's base. nq = nv = 3 + the joints.
  bool planar_base = false;
  /// Refuse what is otherwise loaded with a warning (an inertia slightly off physical).
  bool strict = false;
  /// Move an inertia that is slightly off physical to the nearest physical one (and say how far).
  bool repair_inertia = false;
  /// Angles within this many radians of a multiple of pi/2 become that multiple exactly (each
  /// snap reported as a warning); unset, only a hint is given when such angles are seen.
  std::optional<double> snap_angles;
  /// The quantities kept symbolic as parameters, comma-separated (description/params.hpp): the
  /// description's parameters named, payload.mass/com/inertia, gravity, LINK.mass/com/inertia.
  /// Unset, the description's own parameters.
  std::optional<std::string> params;
  /// Mimic joints: coupled (no degree of freedom of their own), or `--mimic independent`.
  MimicPolicy mimic = MimicPolicy::coupled;
  /// xacro: the arguments given on the command line (--xacro-arg NAME:=VALUE), in order, a later
  /// one of the same name winning; they override the file's `xacro:arg` defaults.
  std::vector<std::string> xacro_args;
  /// xacro's $(find PKG): PKG=DIR each (--package-path), looked at before ROS_PACKAGE_PATH.
  std::vector<std::string> package_paths;
  /// xacro: "builtin" for eomgen's expander, or the path of a xacro program; unset, ROS's xacro
  /// when it is on PATH, else eomgen's.
  std::optional<std::string> xacro;
};

}  // namespace eomgen::description
