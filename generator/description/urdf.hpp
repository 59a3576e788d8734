// The URDF importer: a fixed-base serial chain of a URDF file as a Model in the frames form.
//
// urdfdom reads the file (it is the reference reader of the format and rejects what ROS rejects);
// TinyXML reads it a second time for what urdfdom does not keep: the line and column of every
// element an error can be about, the roll-pitch-yaw angles as written, and which optional
// attributes were given at all.
#pragma once

#include <optional>
#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// The chain from the root link to `tip_link` (default: the end of the only chain of moving
/// joints; a tree that branches needs a tip). revolute and continuous joints are revolute,
/// prismatic joints prismatic; fixed joints are merged (the links they carry become part of the
/// moving link before them, their origins compose into the next joint's origin or the tip).
/// Throws DescriptionError on anything it cannot model: malformed XML, floating, planar or mimic
/// joints on the chain, loops, unphysical inertias, zero axes, numbers that are not finite.
/// Every joint and link of the file is checked, on the chain or off it; what is only slightly off
/// (an inertia, see LoadOptions) is a warning in the model's `warnings`.
model::Model load_urdf(const std::string& path, const LoadOptions& options);
model::Model load_urdf(const std::string& path, const std::optional<std::string>& tip_link);

}  // namespace eomgen::description
