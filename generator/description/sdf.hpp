// The SDF importer: one model of an SDF file (Gazebo's format) as a Model in the frames form, read
// by libsdformat, Gazebo's own parser, with the frame semantics of SDF 1.7 and later (poses
// relative_to any frame, resolved by libsdformat, never read from the raw strings; files of older
// versions are converted by it).
//
// tinyxml2 reads the file first (description/xml.hpp: well-formed, nested at most max_xml_depth
// deep), which also places libsdformat's messages that carry no line at the element they name.
#pragma once

#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// The model of an SDF file: the file's <model>, or the <model> of its <world> (options.model
/// names it; a world with one model takes it). Its links, nested models' links included (named
/// "nested::link"), form the tree from its root link (the one no joint is the child of; "world"
/// when a joint hangs the model from the world), depth-first in document order: revolute,
/// continuous and prismatic joints become joints, fixed ones are merged (tree.hpp), universal and
/// revolute2 joints become two revolute joints with a massless link "NAME::cross" between them
/// ("NAME::axis", then "NAME::axis2"); explicit <frame>s are named frames, usable as tips. A static
/// model, and a model joined to the world, have a fixed base; otherwise the root link is welded
/// to the world unless options.floating_base. Gravity is the world's when the file states it,
/// else (0, 0, -9.81), in the root link's frame.
/// Throws DescriptionError on what it cannot model, libsdformat's errors among them, all of one
/// file in one error (its details); what is only slightly off is a warning in `warnings`.
model::Model load_sdf(const std::string& path, const LoadOptions& options);

}  // namespace eomgen::description
