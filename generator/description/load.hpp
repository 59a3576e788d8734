// One entry point for every description format: .yaml/.yml or .urdf, chosen by extension.
#pragma once

#include <optional>
#include <string>

#include "model/model.hpp"

namespace eomgen::description {

struct LoadOptions {
  std::optional<std::string> tip;  // URDF: the tip link where the tree branches
};

model::Model load(const std::string& path, const LoadOptions& options = {});

}  // namespace eomgen::description
