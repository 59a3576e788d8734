// Reads a robot description in eomgen's YAML format (docs/description-format.md) into a Model.
// Every problem is a DescriptionError naming the file, line, column and field.
#pragma once

#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

model::Model load_yaml(const std::string& path, const LoadOptions& options = {});
/// The same from text already read; `path` is used in messages only.
model::Model parse_yaml(const std::string& text, const std::string& path, const LoadOptions& options = {});

}  // namespace eomgen::description
