// The URDF importer: the kinematic tree of a URDF file (or the sub-tree to chosen tip links) as a
// Model in the frames form, on a fixed base or, with --floating-base, on its root link set free.
//
// tinyxml2 reads the file (description/xml.hpp: well-formed, nested at most max_xml_depth deep),
// and urdfdom reads the tree it read (it is the reference reader of the format and rejects what ROS
// rejects); the tree also gives what urdfdom does not keep: the line and column of every element
// an error can be about, the roll-pitch-yaw angles as written, and which optional attributes were
// given at all.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// The tree from the root link, depth-first in document order: every moving joint (revolute and
/// continuous joints are revolute, prismatic joints prismatic) becomes a joint; fixed joints are
/// merged (the links they carry become part of the moving link above them, their origins compose
/// into the next joint's origin or a tip). Tips: one per moving joint that carries no other, the
/// link reached from its child link by fixed joints while there is just one way to go; with
/// options.tip ("A,B"), only the paths from the root to those links, and they are the tips, in
/// that order (a single link gives the chain to it). Without options.floating_base the root
/// link's body is welded to the world and dropped; with it, it is the Model's free base. Mimic
/// joints are independent joints (one warning names them).
/// Throws DescriptionError on anything it cannot model: malformed XML, floating or planar joints
/// in the tree, two root links, loops, unphysical inertias, zero axes, numbers that are not
/// finite. Every joint and link of the file is checked, in the tree or off it; what is only
/// slightly off (an inertia, see LoadOptions) is a warning in the model's `warnings`.
model::Model load_urdf(const std::string& path, const LoadOptions& options);
model::Model load_urdf(const std::string& path, const std::optional<std::string>& tip_link);

/// The same of URDF `text` that is not a file's own (the expansion of a xacro file): `path` names
/// it in messages, and `locate`, when given, says where an element at a line and column of the
/// text came from (its xacro source), for every message about an element.
model::Model load_urdf_text(const std::string& text, const std::string& path, const LoadOptions& options,
                            const std::function<model::Location(const model::Location&)>& locate = {});

}  // namespace eomgen::description
