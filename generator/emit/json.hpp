// JSON numbers for the emitters that write JSON (print --format json, identify --format json);
// strings are escape::json_string's.
#pragma once

#include <string>

namespace eomgen::emit {

/// x as a JSON number: the shortest decimal that reads back to it; null when x is not finite
/// (JSON has no infinity or NaN).
std::string json_number(double x);

}  // namespace eomgen::emit
