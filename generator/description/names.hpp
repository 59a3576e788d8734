// The one policy for the names and the text a description gives, checked once, by both readers
// (and by the options that add names, --name and --param), when a description is loaded.
//
// - Names of joints, links and frames reach the outputs as strings and comments only, escaped for
//   each (emit/escape.hpp). They must be valid UTF-8 without control, format or separator
//   characters (a newline, a bidirectional override): such a name is refused at its place,
//   since it prints as something else than what it is and --tip or --param could not name it.
// - Names that become identifiers in an output (the robot's: the C++ namespace, the C prefix, the
//   MATLAB class; the parameters': fields of Params in every language; the coordinates) must be
//   identifiers in every output language at once: see identifier_problem.
// - Free text (the descriptions of the robot and of parameters, units) may hold anything but
//   invalid UTF-8: every output escapes it for its context.
#pragma once

#include <optional>
#include <string>
#include <vector>
#include <string_view>

namespace eomgen::description {

/// Where an identifier lives in the outputs, which decides what it must not clash with.
enum class IdentifierUse {
  robot,   // the C++ namespace (global scope), the C functions' prefix, the MATLAB class
  member,  // a field of Params (C++, C, Python, MATLAB); a coordinate
};

/// The longest identifier every output takes (MATLAB's namelengthmax).
constexpr std::size_t max_identifier_length = 63;

/// Why `name` cannot be an identifier in every output language, or nothing: it must be ASCII
/// letters, digits and '_', start with a letter, hold no "__" (C++ reserves those), be at most
/// max_identifier_length long, and not be a keyword of C++, C, Python or MATLAB, nor an
/// object-like macro of the headers the emitted code includes, nor a name the emitted code itself
/// takes in that scope (Eigen, std, S, self, ...); a robot's name neither a name of the global
/// namespace there (sin, time) nor a function the MATLAB class calls.
std::optional<std::string> identifier_problem(std::string_view name, IdentifierUse use);
inline bool is_identifier(std::string_view name, IdentifierUse use = IdentifierUse::member) {
  return !identifier_problem(name, use);
}

/// `name` made an identifier that identifier_problem accepts: other characters as '_', runs of
/// '_' as one, no '_' at either end, `prefix` + '_' before a leading digit or for an empty name,
/// cut to max_identifier_length, and "_" + prefix after a reserved word ("std" -> "std_robot").
std::string identifier_from(std::string_view name, std::string_view prefix, IdentifierUse use = IdentifierUse::member);

/// Why `name` cannot name a joint, a link or a frame, or nothing (see above).
std::optional<std::string> name_problem(std::string_view name);

/// Why `text` cannot be free text of a description (invalid UTF-8), or nothing.
std::optional<std::string> text_problem(std::string_view text);

/// " (did you mean 'x'?)" for the name nearest to `word` (Levenshtein distance, case aside) within
/// a third of its length (two edits at least), or "" when none is that near: the hint of every
/// message about a name or a word that is not one of those allowed.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& names);

}  // namespace eomgen::description
