// The generator's errors: bad input, never a bug. Each is one line that starts with its subject
// (the file and field, the option, the path written, the robot), then says what was expected and
// what was found. main() prints it and exits with status 2; anything else that escapes a stage
// (std::logic_error, a GiNaC error) is a bug in eomgen and exits with status 70.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

/// `text` with what would break a one-line message or hide in it escaped: \n, \t, \r, \x00 for
/// the other controls and for bytes that are not UTF-8, <U+202E> for format and separator
/// characters (a name or a value in a file may hold any of them; other UTF-8 is kept).
inline std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    const model::CodePoint c = model::decode_utf8(text, at);
    const char32_t v = c.value;
    char buf[16];
    if (c.valid && !model::is_hidden(v)) out.append(text, at, c.length);
    else if (v == '\n') out += "\\n";
    else if (v == '\t') out += "\\t";
    else if (v == '\r') out += "\\r";
    else if (!c.valid || v < 0x80) std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(v)), out += buf;
    else out += "<" + model::code_point_name(v) + ">";
    at += c.length;
  }
  return out;
}

/// The base of every error that input (a description, an option, an output path) can cause. Its
/// text is one line whatever the subject and the message hold.
class Error : public std::runtime_error {
 public:
  Error(const std::string& subject, const std::string& message)
      : std::runtime_error(one_line(subject.empty() ? message : subject + ": " + message)), subject_(subject) {}
  /// What the message is about: "file:line:column: field", "--name", a path, a robot's name.
  const std::string& subject() const { return subject_; }

 private:
  std::string subject_;
};

/// A description (YAML or URDF) that is wrong: "file:line:column: field.path: message".
class DescriptionError : public Error {
 public:
  DescriptionError(const model::Location& where, const std::string& field, const std::string& message)
      : Error(where.str() + (field.empty() ? "" : ": " + field), message), where_(where), field_(field) {}
  /// The same, with more lines that belong to it: the other problems of one run ("file:line:column:
  /// error: field: message" each), or a list too long for one line. Each is one line too.
  DescriptionError(const model::Location& where, const std::string& field, const std::string& message,
                   const std::vector<std::string>& details)
      : DescriptionError(where, field, message) {
    for (const std::string& d : details) details_.push_back(one_line(d));
  }
  const model::Location& where() const { return where_; }
  const std::string& field() const { return field_; }
  const std::vector<std::string>& details() const { return details_; }

 private:
  model::Location where_;
  std::string field_;
  std::vector<std::string> details_;
};

/// A valid description of a robot the derivation cannot take (too many joints for a form); the
/// subject is the robot's name or the part concerned.
class ModelError : public Error {
  using Error::Error;
};

/// What an emitter cannot do (bad options, a robot too large for a form, a template that does
/// not match its variables); the subject names the command, the option or the template.
class EmitError : public Error {
  using Error::Error;
};

/// A command-line option that is wrong; the subject is the option.
class UsageError : public Error {
  using Error::Error;
};

/// A file that cannot be read or written; the subject is its path, the message says why.
class IoError : public Error {
  using Error::Error;
};

}  // namespace eomgen
