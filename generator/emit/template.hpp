// Templates with `$name$` placeholders, as protobuf's compiler writes them (braces would clash
// with C++ and LaTeX), and the templates of templates/ compiled into eomgen.
//
// The rules:
//  - `$identifier$` (letters, digits, '_', not starting with a digit) is replaced by its variable;
//    `$$` is one '$'. A placeholder ends on its own line.
//  - A placeholder alone on its line after only indentation (spaces, tabs) takes a multi-line value
//    indented by that indentation on every line (an empty line of the value stays empty), and an
//    empty value removes the whole line. Anywhere else a value is inserted verbatim. Either way
//    the value's text is not scanned for placeholders.
//  - Every placeholder must have a variable and every variable must be used, or render() throws
//    EmitError: "template NAME:LINE:COLUMN: ..." (1-based; columns count UTF-8 characters).
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "error.hpp"

namespace eomgen::emit {

/// `text` with its placeholders replaced; `name` says which template an error is in.
std::string render(std::string_view name, std::string_view text, const std::map<std::string, std::string>& variables);

/// `text`, lines each ending in a newline, without its last newline: the value of a placeholder
/// alone on its line, which ends the last line itself (and removes its line for an empty value).
std::string template_lines(std::string text);

/// The template templates/NAME as compiled into eomgen; throws EmitError, listing the known names,
/// for an unknown one.
std::string_view embedded_template(std::string_view name);

/// Every template compiled into eomgen (the files of templates/, by path relative to it). Defined
/// in the embedded_templates.cpp that cmake/embed_templates.cmake writes at build time.
const std::map<std::string_view, std::string_view>& embedded_templates();

}  // namespace eomgen::emit
