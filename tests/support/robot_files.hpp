// The generator's tests: loading a description from robots/ by name.
#pragma once

#include <filesystem>
#include <string>

#include "description/load.hpp"

namespace eomgen::testing {

/// robots/NAME.yaml, loaded.
inline model::Model load_robot(const std::string& name) {
  return description::load((std::filesystem::path(EOMGEN_SOURCE_DIR) / "robots" / (name + ".yaml")).string());
}

}  // namespace eomgen::testing
