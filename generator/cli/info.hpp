// `eomgen info`: the model as a person reads it.
#pragma once

#include <string>

#include "model/model.hpp"

namespace eomgen::cli {

std::string info_text(const model::Model& model);

}  // namespace eomgen::cli
