// The generator's errors. Each is one line: where, which field, what was expected, what was found.
// main() catches them once, prints the message and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

#include "model/model.hpp"

namespace eomgen {

/// A description (YAML or URDF) that is wrong: "file:line:column: field.path: message".
class DescriptionError : public std::runtime_error {
 public:
  DescriptionError(const model::Location& where, const std::string& field, const std::string& message)
      : std::runtime_error(format(where, field, message)), where_(where), field_(field) {}
  const model::Location& where() const { return where_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const model::Location& where, const std::string& field, const std::string& message) {
    std::string out = where.str() + ": ";
    if (!field.empty()) out += field + ": ";
    return out + message;
  }
  model::Location where_;
  std::string field_;
};

/// A model that is valid as text but not as a robot (a failed consistency check).
class ModelError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What an emitter cannot do (bad options, a robot too large for a form, a template that does
/// not match its variables): one line.
class EmitError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace eomgen
