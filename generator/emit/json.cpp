#include "emit/json.hpp"

#include <cmath>
#include <cstdio>

#include "model/model.hpp"

namespace eomgen::emit {

std::string json_number(double x) { return std::isfinite(x) ? model::shortest_decimal(x) : "null"; }

}  // namespace eomgen::emit
