// Text that a description gives: joint, link and frame names, descriptions, units, the path it
// was read from. A description is untrusted input, so such text is a type of its own: it has no
// conversion to std::string and no formatter, and it reaches an output only through one of the
// escaping functions of emit/escape.hpp, one per output context (a C++ comment, a Python string,
// LaTeX, ...). Anything else reads it with raw(): comparisons, lookups, the readers themselves.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace eomgen::model {

class Text {
 public:
  Text() = default;
  Text(std::string text) : text_(std::move(text)) {}  // NOLINT: every reader builds it from what it read
  Text(const char* text) : text_(text) {}             // NOLINT
  /// The text as read. Not for an output: emit/escape.hpp is the way there.
  const std::string& raw() const { return text_; }
  bool empty() const { return text_.empty(); }
  std::size_t size() const { return text_.size(); }

  friend bool operator==(const Text& a, const Text& b) { return a.text_ == b.text_; }
  friend bool operator!=(const Text& a, const Text& b) { return a.text_ != b.text_; }
  friend bool operator==(const Text& a, const std::string& b) { return a.text_ == b; }
  friend bool operator!=(const Text& a, const std::string& b) { return a.text_ != b; }
  friend bool operator==(const Text& a, const char* b) { return a.text_ == b; }
  friend bool operator!=(const Text& a, const char* b) { return a.text_ != b; }
  friend bool operator<(const Text& a, const Text& b) { return a.text_ < b.text_; }

  /// Text joined to text, or to the program's own words, is still text from the description.
  friend Text operator+(const Text& a, const Text& b) { return Text(a.text_ + b.text_); }
  friend Text operator+(const Text& a, const std::string& b) { return Text(a.text_ + b); }
  friend Text operator+(const std::string& a, const Text& b) { return Text(a + b.text_); }
  friend Text operator+(const Text& a, const char* b) { return Text(a.text_ + b); }
  friend Text operator+(const char* a, const Text& b) { return Text(a + b.text_); }
  Text& operator+=(const Text& b) { return text_ += b.text_, *this; }

 private:
  std::string text_;
};

/// One step through UTF-8 text: the code point at a byte offset and how many bytes it takes, or
/// an invalid byte (a stray continuation, an overlong form, a surrogate, beyond U+10FFFF, cut
/// short), which takes one byte.
struct CodePoint {
  char32_t value = 0;
  std::size_t length = 1;
  bool valid = false;
};
CodePoint decode_utf8(std::string_view text, std::size_t at);

/// The byte offset of the first byte that is not valid UTF-8, or npos.
std::size_t invalid_utf8_at(std::string_view text);

/// A code point that must not reach a reader's eyes as it is: a C0 or C1 control, DEL, or a
/// format or separator character (the bidirectional overrides and isolates, zero-width
/// characters, U+2028 and U+2029, the byte-order mark, the interlinear annotations, the tags),
/// and the noncharacters U+FFFE and U+FFFF. Text with one prints differently from what it is.
bool is_hidden(char32_t c);

/// "U+202E": how messages and escapes name a code point.
std::string code_point_name(char32_t c);

}  // namespace eomgen::model
