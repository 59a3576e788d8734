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

/// `text` as the value of a number field (a link's mass) of an otherwise valid YAML
/// description that defines the parameters a and b.
void read_expression(const std::string& text);

}  // namespace eomgen::fuzz
