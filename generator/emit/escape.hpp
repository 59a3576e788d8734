// The one way a description's text (model::Text: names, descriptions, units, the source path)
// enters an output: one function per context, each making any text inert there. A name that
// becomes an identifier is checked when loaded instead (description/names.hpp).
//
// What every function guarantees, for any bytes:
//  - the result is valid UTF-8 (an invalid byte is escaped or written as U+FFFD);
//  - it holds no control, format or separator character as it is (newlines, NUL, bidirectional
//    overrides, U+2028: model::is_hidden), so it stays on its line and reads as what it is;
//  - it cannot end its context (close a comment or a string, start a command) or change its
//    meaning (trigraphs, line splices, LaTeX commands).
// A comment shows an escape (\n, \x01, <U+202E>) where a character was; a string literal keeps the
// text's exact value where the language can say it.
#pragma once

#include <string>
#include <string_view>

#include "model/text.hpp"

namespace YAML {
class Emitter;
}

namespace eomgen::emit::escape {

/// Text inside a C or C++ comment, `// ...` or `/* ... */`, on one line: no "*/" or "/*", no
/// trigraph, no backslash at its end (a line splice).
std::string c_comment(const model::Text& text);
/// A C or C++ string literal with its quotes: "...", its value the text's bytes exactly.
std::string c_string(const model::Text& text);

/// A Python string literal with its quotes: "...", its value the text as Unicode.
std::string python_string(const model::Text& text);
/// Text inside a Python docstring ("""...""", not raw): the same escapes as python_string.
std::string python_docstring(const model::Text& text);
/// Text inside a Python `# ...` comment, on one line.
std::string python_comment(const model::Text& text);

/// A MATLAB character vector with its quotes: 'it''s', with char(10) and the like concatenated
/// in, ['a' char(10) 'b'], where the text has a control character.
std::string matlab_string(const model::Text& text);
/// Text inside a MATLAB `% ...` comment, on one line.
std::string matlab_comment(const model::Text& text);

/// Text for LaTeX's text mode: its special characters as commands, characters pdflatex's
/// default fonts lack as <U+XXXX> in typewriter type, and a break allowed at least every 16
/// characters, so that no name runs off the page.
std::string latex_text(const model::Text& text);
/// The same, cut after `max_characters` characters with an ellipsis: for a table's cell or a
/// sketch's label, where a box cannot break (the full text is in the description).
std::string latex_text(const model::Text& text, std::size_t max_characters);
/// A unit as a description writes it (kg, m/s^2, kg*m^2, N m s/rad, kg.m2) for LaTeX's math mode,
/// its names upright and its powers raised: m/s^2 -> \mathrm{m}/\mathrm{s}^{2}; "" where the
/// text is not a product of powers of names or is longer than `max_characters` (set it as text).
std::string latex_unit_math(const model::Text& unit, std::size_t max_characters);

/// Text for Markdown (CommonMark), on one line: every ASCII punctuation character backslashed, so
/// that no emphasis, code, link, heading or HTML starts; a newline as a space.
std::string markdown_text(const model::Text& text);

/// A JSON string with its quotes (RFC 8259).
std::string json_string(const model::Text& text);

/// Text for HTML's element content (a <p>, a <pre>, a <title>, an SVG <title>; never <script> or
/// <style>, whose content is not parsed for references): &, <, >, " and ' as character
/// references, so that no tag, comment or reference starts; a newline, tab or carriage return as
/// a space, and any other hidden character shown as its escape (<U+202E>, \x01).
std::string html_text(const model::Text& text);
/// The same for an attribute's value in double or single quotes: aria-label="...".
std::string html_attribute(const model::Text& text);
/// JSON (the program's own, written with json_string and json_number) for a <script> element:
/// every <, > and & as \u003c, \u003e, \u0026 (inside a JSON string, the only place they can
/// be, they read back as themselves), so that neither </script> nor <!-- can occur in it; and
/// U+2028 and U+2029 as \u2028 and \u2029, which older JavaScript does not take in a string.
std::string script_json(std::string_view json);

/// Text as a YAML scalar, written to `out` (yaml-cpp quotes what a plain scalar cannot hold):
/// text with a control, format or separator character, or not UTF-8, double-quoted with every
/// character beyond printable ASCII escaped, so that it reads back as it was and shows nothing
/// hidden.
void yaml(YAML::Emitter& out, const model::Text& text);

/// Text for a terminal message: one line (error.hpp's one_line).
std::string terminal(const model::Text& text);

}  // namespace eomgen::emit::escape
