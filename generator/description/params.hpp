// `--param`: the quantities a user keeps symbolic in the header's Params, to set at run time (a
// payload, gravity, a link's mass), applied to a loaded Model for every reader.
#pragma once

#include <string>

#include "model/model.hpp"

namespace eomgen::description {

/// Makes the named quantities (`spec`: comma-separated) parameters of the model, each with the
/// description's value as its default:
/// - a parameter of a YAML description, by its name;
/// - `payload.mass`, `payload.com`, `payload.inertia`: a rigid body added to the link of the tip
///   frame (the model's tips[0]), stated in that frame: mass (default 0), centre of mass (0) and
///   inertia about it (0), as payload_mass, payload_com_x.., payload_ixx..;
/// - `payload@FRAME.mass`, `.com`, `.inertia`: the same at the tip frame named FRAME (a foot, a
///   hand, any of the model's tips on a moving link), as payload_FRAME_mass..; one payload per
///   frame, so `payload.*` and `payload@TIP0.*` may not both be named;
/// - `base.mass`, `base.com`, `base.inertia` (or the base link's own name): a floating base's body,
///   in {b}, as base_mass, base_com_x.., base_ixx..;
/// - `gravity`: gravity_x, gravity_y, gravity_z in {0};
/// - `LINK.mass`, `LINK.com`, `LINK.inertia`: the body of a moving link as the model holds it
///   (the fixed links merged into it), as LINK_mass, LINK_com_x.., LINK_ixx...
/// The description's parameters not named are folded to their values: Params holds exactly the
/// named quantities. Throws DescriptionError (field --param) for a name that is none of these,
/// named twice, or whose parameter name clashes.
void apply_params(model::Model& model, const std::string& spec);

}  // namespace eomgen::description
