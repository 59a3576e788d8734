// One entry point for every description format: .yaml/.yml or .urdf, chosen by extension.
#pragma once

#include <string>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// Warnings (an inertia slightly off, snapped angles) are in the model's `warnings`.
model::Model load(const std::string& path, const LoadOptions& options = {});

}  // namespace eomgen::description
