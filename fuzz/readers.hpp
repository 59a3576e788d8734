// What the fuzz targets feed their input to, shared with the regression test that replays the
// inputs kept in fuzz/regressions/: each either returns (the input was accepted and the Model
// converts to the numeric runtime) or throws DescriptionError. Anything else is a bug.
#pragma once

#include <string>

namespace eomgen::fuzz {

/// `text` as a YAML description; `path` is used in messages only.
void read_yaml(const std::string& text, const std::string& path);

/// The URDF file at `path`.
void read_urdf(const std::string& path);
/// `text` as a xacro file at `path` (whose folder its includes are relative to), expanded by the
/// built-in expander and read as URDF.
void read_xacro(const std::string& text, const std::string& path);

/// The SDF file at `path`.
void read_sdf(const std::string& path);

/// The MJCF file at `path` (MuJoCo compiles it; what it includes is read beside it).
void read_mjcf(const std::string& path);

/// `text` as an identification log (identify's CSV reader) of a model with a free entry and a
/// joint named `shoulder`: columns q1, q2 or q_shoulder, qd1, ... An accepted log must hold as
/// many rows of each quantity as it has samples, each a finite number.
void read_log(const std::string& text);

/// `text` as the value of a number field (a link's mass) of an otherwise valid YAML
/// description that defines the parameters a and b.
void read_expression(const std::string& text);

}  // namespace eomgen::fuzz
