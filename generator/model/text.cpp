#include "model/text.hpp"

#include <cstdio>

namespace eomgen::model {

CodePoint decode_utf8(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return {lead, 1, true};
  std::size_t length = 0;
  char32_t value = 0, least = 0;
  if ((lead & 0xe0) == 0xc0) length = 2, value = lead & 0x1f, least = 0x80;
  else if ((lead & 0xf0) == 0xe0) length = 3, value = lead & 0x0f, least = 0x800;
  else if ((lead & 0xf8) == 0xf0) length = 4, value = lead & 0x07, least = 0x10000;
  else return {lead, 1, false};
  if (at + length > text.size()) return {lead, 1, false};
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xc0) != 0x80) return {lead, 1, false};
    value = (value << 6) | (byte(k) & 0x3f);
  }
  if (value < least || value > 0x10ffff || (value >= 0xd800 && value <= 0xdfff)) return {lead, 1, false};
  return {value, length, true};
}

std::size_t invalid_utf8_at(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const CodePoint c = decode_utf8(text, at);
    if (!c.valid) return at;
    at += c.length;
  }
  return std::string_view::npos;
}

bool is_hidden(char32_t c) {
  if (c < 0x20 || (c >= 0x7f && c <= 0x9f)) return true;  // C0, DEL, C1
  struct Range {
    char32_t first, last;
  };
  // Unicode's format characters (general category Cf), the line and paragraph separators and
  // the noncharacters that end the Basic Multilingual Plane.
  static constexpr Range hidden[] = {
      {0x00ad, 0x00ad},   {0x0600, 0x0605},   {0x061c, 0x061c},   {0x06dd, 0x06dd},   {0x070f, 0x070f},
      {0x0890, 0x0891},   {0x08e2, 0x08e2},   {0x180e, 0x180e},   {0x200b, 0x200f},   {0x2028, 0x202e},
      {0x2060, 0x2064},   {0x2066, 0x206f},   {0xfeff, 0xfeff},   {0xfff9, 0xfffb},   {0xfffe, 0xffff},
      {0x110bd, 0x110bd}, {0x110cd, 0x110cd}, {0x13430, 0x1343f}, {0x1bca0, 0x1bca3}, {0x1d173, 0x1d17a},
      {0xe0001, 0xe0001}, {0xe0020, 0xe007f},
  };
  for (const Range& r : hidden)
    if (c >= r.first && c <= r.last) return true;
  return false;
}

std::string code_point_name(char32_t c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
  return buf;
}

}  // namespace eomgen::model
