#include "emit/json.hpp"

#include <cmath>
#include <cstdio>

#include "model/model.hpp"

namespace eomgen::emit {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto byte = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (byte < 0x20 || byte == 0x7f) {
          char code[8];
          std::snprintf(code, sizeof code, "\\u%04x", byte);
          out += code;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double x) { return std::isfinite(x) ? model::shortest_decimal(x) : "null"; }

}  // namespace eomgen::emit
