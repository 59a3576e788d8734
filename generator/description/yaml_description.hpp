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

/// True for a C identifier that is not a C++ keyword (nor one of the names eomgen reserves).
bool is_identifier(const std::string& name);
bool is_cpp_keyword(const std::string& name);
/// `name` as the start of a C identifier: other characters (and non-ASCII bytes) as '_', and
/// `prefix` for an empty name or before a leading digit ("2dof" -> "robot_2dof").
std::string identifier_from(const std::string& name, const std::string& prefix);

}  // namespace eomgen::description
