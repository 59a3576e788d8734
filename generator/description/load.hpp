// One entry point for every description format, told from the file's content (description/format.hpp).
#pragma once

#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// Warnings (an inertia slightly off, snapped angles) are in the model's `warnings`.
model::Model load(const std::string& path, const LoadOptions& options = {});

}  // namespace eomgen::description
