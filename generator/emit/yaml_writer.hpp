// A Model written back as a description: the `kinematics: frames` form of
// docs/description-format.md (what `eomgen convert robot.urdf -o robot.yaml` writes).
#pragma once

#include <string>

#include "model/model.hpp"

namespace eomgen::emit {

/// The frames-form YAML of a model. Expressions keep their parameters; float numbers are written
/// with the fewest digits that read back to the same double. The same model always gives the
/// same text. Throws EmitError for what the frames form cannot state (a screw with a
/// pitch, a symbolic rotation that is not a roll-pitch-yaw of the model's angles), and a
/// DescriptionError at the joint concerned where the text would not load (parse_yaml): a joint
/// frame moved onto its axis takes the link's numbers with it, past the readers' bounds.
std::string write_yaml(const model::Model& m);

/// One expression as the description format writes it (`pi`, `m1/2`, `0.1`), for messages too.
std::string expression_text(const model::ex& e);

}  // namespace eomgen::emit
