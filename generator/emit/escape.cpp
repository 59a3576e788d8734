#include "emit/escape.hpp"

#include <cctype>
#include <cstdio>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "error.hpp"

namespace eomgen::emit::escape {

namespace {

using model::CodePoint;

std::string printf_text(const char* format, unsigned value) {
  char buf[24];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

/// Calls `each(code point, its bytes)` for every code point of `text`; an invalid byte comes as
/// one with valid == false.
template <class Each>
void for_each_code_point(std::string_view text, Each each) {
  for (std::size_t at = 0; at < text.size();) {
    const CodePoint c = model::decode_utf8(text, at);
    each(c, text.substr(at, c.length));
    at += c.length;
  }
}

/// The escape a comment shows for what it cannot hold: \n, \t, \r, \xNN for the other controls
/// and for invalid bytes, <U+XXXX> for format and separator characters.
std::string shown(const CodePoint& c) {
  if (!c.valid) return printf_text("\\x%02x", static_cast<unsigned>(c.value));
  if (c.value == '\n') return "\\n";
  if (c.value == '\t') return "\\t";
  if (c.value == '\r') return "\\r";
  if (c.value < 0x80) return printf_text("\\x%02x", static_cast<unsigned>(c.value));
  return "<" + model::code_point_name(c.value) + ">";
}

/// One line of comment text: every character as it is but what shown() escapes.
std::string comment_line(std::string_view text) {
  std::string out;
  for_each_code_point(text, [&](const CodePoint& c, std::string_view bytes) {
    out += !c.valid || model::is_hidden(c.value) ? shown(c) : std::string(bytes);
  });
  return out;
}

std::string python_escapes(const model::Text& text) {
  std::string out;
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view bytes) {
    if (!c.valid) out += "\\ufffd";
    else if (c.value == '\\') out += "\\\\";
    else if (c.value == '"') out += "\\\"";
    else if (c.value == '\n') out += "\\n";
    else if (c.value == '\t') out += "\\t";
    else if (c.value == '\r') out += "\\r";
    else if (!model::is_hidden(c.value)) out += bytes;
    else if (c.value < 0x100) out += printf_text("\\x%02x", static_cast<unsigned>(c.value));
    else if (c.value < 0x10000) out += printf_text("\\u%04x", static_cast<unsigned>(c.value));
    else out += printf_text("\\U%08x", static_cast<unsigned>(c.value));
  });
  return out;
}

}  // namespace

std::string c_comment(const model::Text& text) {
  std::string out = comment_line(text.raw());
  // "*/" would end a block comment and "/*" draws -Wcomment; "??" may start a trigraph (C with
  // -std=c99 reads ??/ as a backslash); a backslash at the end splices the next line in.
  std::string safe;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char ch = out[k];
    const char next = k + 1 < out.size() ? out[k + 1] : '\0';
    if ((ch == '*' && next == '/') || (ch == '/' && next == '*')) safe += std::string(1, ch) + " ";
    else if (ch == '?' && next == '?') safe += "? ";
    else safe += ch;
  }
  if (!safe.empty() && safe.back() == '\\') safe += "x5c";  // the backslash shown as \x5c, not a splice
  return safe;
}

std::string c_string(const model::Text& text) {
  std::string out = "\"";
  for (const char ch : text.raw()) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"') out += "\\\"";
    else if (ch == '\\') out += "\\\\";
    else if (ch == '?') out += "\\?";  // no trigraph
    else if (ch == '\n') out += "\\n";
    else if (ch == '\t') out += "\\t";
    else if (ch == '\r') out += "\\r";
    else if (u < 0x20 || u == 0x7f) out += printf_text("\\%03o", u);
    else out += ch;
  }
  // Non-ASCII: valid code points the compiler may show as they are stay; a hidden one (a
  // bidirectional override draws g++'s -Wbidi-chars) or an invalid byte becomes octal escapes,
  // which keep the bytes and cannot run on into a following digit, as \x would.
  std::string safe;
  for_each_code_point(out, [&](const CodePoint& c, std::string_view bytes) {
    if (c.valid && !(c.value >= 0x80 && model::is_hidden(c.value))) return void(safe += bytes);
    for (const char b : bytes) safe += printf_text("\\%03o", static_cast<unsigned char>(b));
  });
  return safe + "\"";
}

std::string python_string(const model::Text& text) { return "\"" + python_escapes(text) + "\""; }

std::string python_docstring(const model::Text& text) { return python_escapes(text); }

std::string python_comment(const model::Text& text) { return comment_line(text.raw()); }

std::string matlab_string(const model::Text& text) {
  // A character vector cannot hold an escape: what it cannot show is concatenated in as char(N).
  std::string out, run;
  int pieces = 0;
  const auto flush = [&] {
    if (run.empty()) return;
    out += (pieces++ ? " '" : "'") + run + "'";
    run.clear();
  };
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view bytes) {
    if (c.valid && !model::is_hidden(c.value)) {
      run += c.value == '\'' ? std::string("''") : std::string(bytes);
      return;
    }
    flush();
    out += (pieces++ ? " " : "") + printf_text("char(%u)", c.valid ? static_cast<unsigned>(c.value) : 0xfffdu);
  });
  flush();
  if (pieces == 0) return "''";
  if (pieces == 1 && out.front() == '\'') return out;
  return "[" + out + "]";
}

std::string matlab_comment(const model::Text& text) {
  // "%{" or "%}" alone on a line opens or closes a block comment; the comment's own "% " before
  // the text keeps any text from being alone on its line.
  return comment_line(text.raw());
}

std::string latex_text(const model::Text& text) {
  std::string out;
  int run = 0;  // characters since the last place a line may break
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view bytes) {
    const char32_t v = c.value;
    bool breaks = false;
    if (!c.valid || v >= 0x80 || model::is_hidden(v)) {
      // pdflatex's default fonts have no glyph for most of Unicode; the code point is named instead.
      out += "\\texttt{<" + (c.valid ? model::code_point_name(v) : printf_text("0x%02X", static_cast<unsigned>(v))) +
             ">}\\allowbreak{}";
      breaks = true;
    } else {
      switch (static_cast<char>(v)) {
        // A name (ur5_robot.urdf) or a path may break after _ and /: a line never runs off the page.
        case '_': out += "\\_\\allowbreak{}"; breaks = true; break;
        case '/': out += "/\\allowbreak{}"; breaks = true; break;
        case '%': case '&': case '#': case '$': case '{': case '}': out += "\\" + std::string(bytes); break;
        case '\\': out += "\\textbackslash{}"; break;
        case '^': out += "\\^{}"; break;
        case '~': out += "\\~{}"; break;
        case '<': out += "\\textless{}"; break;
        case '>': out += "\\textgreater{}"; break;
        case '|': out += "\\textbar{}"; break;
        case '"': out += "\\texttt{\\char34}"; break;  // OT1 has no straight quote but in typewriter type
        case '-': out += "-{}"; break;  // no -- or --- ligature
        case ' ': out += ' '; breaks = true; break;
        default: out += bytes;
      }
    }
    run = breaks ? 0 : run + 1;
    if (run >= 16) out += "\\allowbreak{}", run = 0;
  });
  return out;
}

std::string latex_text(const model::Text& text, std::size_t max_characters) {
  std::size_t at = 0, characters = 0;
  const std::string& s = text.raw();
  while (at < s.size() && characters < max_characters) at += model::decode_utf8(s, at).length, ++characters;
  if (at == s.size()) return latex_text(text);
  return latex_text(s.substr(0, at)) + "\\ldots{}";
}

std::string latex_unit_math(const model::Text& text, std::size_t max_characters) {
  const std::string& unit = text.raw();
  if (unit.size() > max_characters) return "";
  std::string out;
  std::size_t k = 0;
  const auto is_letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  const auto is_digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  bool expect_name = true;
  while (k < unit.size()) {
    const char c = unit[k];
    if (is_letter(c) && expect_name) {
      std::size_t e = k;
      while (e < unit.size() && is_letter(unit[e])) ++e;
      out += "\\mathrm{" + unit.substr(k, e - k) + "}";
      k = e;
      // An exponent: ^2, ^-1, ^(-2), ^{-2}, or digits right after the name (m2).
      std::string exponent;
      if (k < unit.size() && unit[k] == '^') {
        ++k;
        const char close = k < unit.size() && unit[k] == '(' ? ')' : k < unit.size() && unit[k] == '{' ? '}' : 0;
        if (close) ++k;
        const std::size_t start = k;
        if (k < unit.size() && unit[k] == '-') ++k;
        while (k < unit.size() && is_digit(unit[k])) ++k;
        if (k == start || !is_digit(unit[k - 1])) return "";
        exponent = unit.substr(start, k - start);
        if (close) {
          if (k >= unit.size() || unit[k] != close) return "";
          ++k;
        }
      } else {
        const std::size_t start = k;
        while (k < unit.size() && is_digit(unit[k])) ++k;
        exponent = unit.substr(start, k - start);
      }
      if (!exponent.empty()) out += "^{" + exponent + "}";
      expect_name = false;
    } else if (!expect_name && (c == ' ' || c == '*' || c == '.')) {
      while (k < unit.size() && (unit[k] == ' ' || unit[k] == '*' || unit[k] == '.')) ++k;
      if (k < unit.size() && unit[k] == '/') continue;  // m / s
      out += "\\,";
      expect_name = true;
    } else if (!expect_name && c == '/') {
      ++k;
      while (k < unit.size() && unit[k] == ' ') ++k;
      out += "/";
      expect_name = true;
    } else {
      return "";
    }
  }
  return expect_name ? "" : out;
}

std::string markdown_text(const model::Text& text) {
  std::string out;
  const auto add = [&](std::string_view bytes) {
    for (const char ch : bytes) {
      if (static_cast<unsigned char>(ch) < 0x80 && std::ispunct(static_cast<unsigned char>(ch))) out += '\\';
      out += ch;
    }
  };
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view bytes) {
    const char32_t v = c.value;
    if (c.valid && (v == '\n' || v == '\t' || v == '\r')) out += ' ';
    else if (!c.valid || model::is_hidden(v)) add(shown(c));
    else add(bytes);
  });
  return out;
}

std::string json_string(const model::Text& text) {
  std::string out = "\"";
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view bytes) {
    const char32_t v = c.value;
    if (!c.valid) out += "\\ufffd";
    else if (v == '"') out += "\\\"";
    else if (v == '\\') out += "\\\\";
    else if (v == '\n') out += "\\n";
    else if (v == '\t') out += "\\t";
    else if (v == '\r') out += "\\r";
    else if (v == '\b') out += "\\b";
    else if (v == '\f') out += "\\f";
    else if (!model::is_hidden(v)) out += bytes;
    else if (v < 0x10000) out += printf_text("\\u%04x", static_cast<unsigned>(v));
    else {
      const auto w = static_cast<unsigned>(v) - 0x10000;  // a surrogate pair
      out += printf_text("\\u%04x", 0xd800 + (w >> 10)) + printf_text("\\u%04x", 0xdc00 + (w & 0x3ff));
    }
  });
  return out + "\"";
}

std::string html_text(const model::Text& text) {
  std::string out;
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view bytes) {
    const char32_t v = c.value;
    // A hidden character is shown as its escape, itself escaped: <U+202E> must not read as a tag.
    const std::string shown_text = !c.valid || (model::is_hidden(v) && v != '\n' && v != '\t' && v != '\r') ? shown(c) : "";
    for (const char ch : shown_text.empty() ? bytes : std::string_view(shown_text)) {
      switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        case '\n': case '\t': case '\r': out += ' '; break;
        default: out += ch;
      }
    }
  });
  return out;
}

std::string html_attribute(const model::Text& text) {
  // html_text already turns both quotes into references: a quoted value cannot end early.
  return html_text(text);
}

std::string script_json(std::string_view json) {
  std::string out;
  for_each_code_point(json, [&](const CodePoint& c, std::string_view bytes) {
    if (c.valid && c.value == '<') out += "\\u003c";
    else if (c.valid && c.value == '>') out += "\\u003e";
    else if (c.valid && c.value == '&') out += "\\u0026";
    else if (c.valid && (c.value == 0x2028 || c.value == 0x2029)) out += printf_text("\\u%04x", static_cast<unsigned>(c.value));
    else if (!c.valid) out += "\\ufffd";  // the program's JSON is UTF-8: this is not reached
    else out += bytes;
  });
  return out;
}

void yaml(YAML::Emitter& out, const model::Text& text) {
  bool plain = true;
  for_each_code_point(text.raw(), [&](const CodePoint& c, std::string_view) { plain = plain && c.valid && !model::is_hidden(c.value); });
  if (plain) {
    out << text.raw();
    return;
  }
  out.SetOutputCharset(YAML::EscapeNonAscii);
  out << YAML::DoubleQuoted << text.raw();
  out.SetOutputCharset(YAML::EmitNonAscii);
}

std::string terminal(const model::Text& text) { return one_line(text.raw()); }

}  // namespace eomgen::emit::escape
