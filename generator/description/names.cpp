#include "description/names.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>
#include <vector>

#include "description/checks.hpp"
#include "model/text.hpp"

namespace eomgen::description {

namespace {

#include "description/platform_names.inc"

struct Reserved {
  const char* word;
  const char* why;
};

// Keywords, and the words each language treats as one where a name would go.
constexpr const char* cpp_keywords[] = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
    "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
    "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
    "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
    "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
    "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
    "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
    "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
    "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
// C's beyond C++'s, and the macros of its standard headers that read as keywords.
constexpr const char* c_keywords[] = {"restrict", "complex", "imaginary", "noreturn", "I"};
constexpr const char* python_keywords[] = {"False", "None",   "True",    "and",      "as",     "assert", "async",
                                           "await", "break",  "class",   "continue", "def",    "del",    "elif",
                                           "else",  "except", "finally", "for",      "from",   "global", "if",
                                           "import", "in",    "is",      "lambda",   "nonlocal", "not",  "or",
                                           "pass",  "raise",  "return",  "try",      "while",  "with",   "yield"};
constexpr const char* matlab_keywords[] = {"break", "case", "catch", "classdef", "continue", "else", "elseif",
                                           "end", "for", "function", "global", "if", "otherwise", "parfor",
                                           "persistent", "return", "spmd", "switch", "try", "while"};
// What the emitted code itself names where a parameter's field lives: the scalar type of C++'s
// ParamsOf<S> and the struct itself, Python's self.
constexpr const char* member_names[] = {"S", "ParamsOf", "self"};
// What the emitted code names beside the robot's namespace, module or class: the libraries it
// uses, and the functions the MATLAB class calls (a class of that name would shadow them).
constexpr const char* robot_names[] = {"std", "Eigen", "eomgen", "main", "np", "numpy", "math",
                                       "sin", "cos", "tan", "sqrt", "abs", "sign", "power", "exp", "log", "atan2",
                                       "zeros", "ones", "error", "numel", "isempty", "nargin", "struct", "double"};

template <std::size_t N>
bool in(const char* const (&words)[N], std::string_view w) {
  return std::any_of(std::begin(words), std::end(words), [&](const char* k) { return w == k; });
}

bool platform_macro(std::string_view w) {
  static const std::set<std::string_view> set(std::begin(platform_macros), std::end(platform_macros));
  return set.count(w) > 0;
}
bool platform_global(std::string_view w) {
  static const std::set<std::string_view> set(std::begin(platform_globals), std::end(platform_globals));
  return set.count(w) > 0;
}

/// Why `w`, a well-formed identifier, is taken, or nullptr.
const char* reserved(std::string_view w, IdentifierUse use) {
  if (in(cpp_keywords, w)) return "a C++ keyword";
  if (in(c_keywords, w)) return "a C keyword or a macro of its standard headers";
  if (in(python_keywords, w)) return "a Python keyword";
  if (in(matlab_keywords, w)) return "a MATLAB keyword";
  if (platform_macro(w)) return "a macro of the C and C++ headers that the emitted code includes";
  if (use == IdentifierUse::member && in(member_names, w)) return "a name the emitted Params already takes";
  if (use == IdentifierUse::robot) {
    if (in(robot_names, w)) return "a name the emitted code already uses beside the robot's";
    if (platform_global(w)) return "a name of the global namespace of the C++ header's includes";
  }
  return nullptr;
}

std::string byte_at(std::string_view text, std::size_t at) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "the byte 0x%02x at offset %zu", static_cast<unsigned char>(text[at]), at);
  return buf;
}

bool word_character(char ch) {
  const auto u = static_cast<unsigned char>(ch);
  return u < 128 && (std::isalnum(u) || ch == '_');
}

}  // namespace

std::optional<std::string> identifier_problem(std::string_view name, IdentifierUse use) {
  const std::string expected = "expected an identifier of every output language (ASCII letters, digits and '_', a letter first, "
                               "no '__', at most " + std::to_string(max_identifier_length) + " characters)";
  if (name.empty()) return expected + ", found an empty name";
  const std::string found = ", found " + quote(std::string(name));
  if (!std::all_of(name.begin(), name.end(), word_character) || !std::isalpha(static_cast<unsigned char>(name[0])) ||
      name.find("__") != std::string_view::npos)
    return expected + found;
  if (name.size() > max_identifier_length) return expected + found + " (" + std::to_string(name.size()) + " characters)";
  if (const char* why = reserved(name, use)) return "expected a name that no output takes already" + found + ", " + why;
  return std::nullopt;
}

std::string identifier_from(std::string_view name, std::string_view prefix, IdentifierUse use) {
  if (!identifier_problem(name, use)) return std::string(name);  // a good name is kept as it is ("gen3_")
  std::string out;
  for (const char ch : name) {
    const char c = word_character(ch) ? ch : '_';
    if (c == '_' && (out.empty() || out.back() == '_')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty()) out = prefix;
  else if (!std::isalpha(static_cast<unsigned char>(out[0]))) out = std::string(prefix) + "_" + out;
  if (out.size() > max_identifier_length) out.resize(max_identifier_length);
  while (out.back() == '_') out.pop_back();
  if (reserved(out, use)) {
    const std::string suffix = "_" + std::string(prefix);
    if (out.size() + suffix.size() > max_identifier_length) out.resize(max_identifier_length - suffix.size());
    out += suffix;
  }
  return out;
}

std::optional<std::string> name_problem(std::string_view name) {
  if (const auto at = model::invalid_utf8_at(name); at != std::string_view::npos)
    return "expected a name in UTF-8, found " + byte_at(name, at) + ", which is not";
  for (std::size_t at = 0; at < name.size();) {
    const model::CodePoint c = model::decode_utf8(name, at);
    if (model::is_hidden(c.value))
      return "expected a name without control, format or separator characters (it would print as another), found " +
             model::code_point_name(c.value) + " at offset " + std::to_string(at);
    at += c.length;
  }
  return std::nullopt;
}

std::optional<std::string> text_problem(std::string_view text) {
  if (const auto at = model::invalid_utf8_at(text); at != std::string_view::npos)
    return "expected text in UTF-8, found " + byte_at(text, at) + ", which is not";
  return std::nullopt;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& n : names) {
    const std::size_t d = edit_distance(lower(word), lower(n));
    if (d < best_d) best_d = d, best = n;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

}  // namespace eomgen::description
