// JSON text for the emitters that write it (print --format json, identify --format json).
#pragma once

#include <string>

namespace eomgen::emit {

/// s as a JSON string (RFC 8259): quote and backslash escaped, every control character as \n,
/// \t, ... or \u00XX; other bytes (UTF-8) as they are.
std::string json_string(const std::string& s);

/// x as a JSON number: the shortest decimal that reads back to it; null when x is not finite
/// (JSON has no infinity or NaN).
std::string json_number(double x);

}  // namespace eomgen::emit
