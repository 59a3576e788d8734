// xacro, ROS's XML macro language for URDF, expanded to URDF text for the URDF reader.
//
// Two expanders: ROS's own `xacro` program, the reference implementation, when it is on PATH (run
// without a shell, with an argument vector, its stderr kept for the message, killed after a
// timeout); otherwise eomgen's built-in expander, which covers the core of the language and
// refuses the rest by name, at the file and line where it is written:
//   properties (value, block, default, remove, scope parent/global, lazy evaluation with a cycle
//   named), ${} expressions in a Python subset evaluated here (numbers, strings, lists, dicts,
//   + - * / // % **, comparisons, in, and/or/not, x if c else y, indexing, dotted access, pi and the
//   math functions, xacro.load_yaml), $${ escaping, macros (parameters, defaults p:=v, p:=^, p:=^|v,
//   *block and **block arguments, insert_block, nested and recursive calls, xacro:call), include
//   (relative to the including file, $(find PKG)), if/unless, element/attribute, arg with
//   $(arg NAME), $(find PKG), $(env X), $(optenv X default), $(eval EXPR), $(dirname), $(cwd).
// Bounds keep a hostile file from hanging or exhausting memory: macro nesting, include nesting (a
// file that includes itself), property chains, steps of evaluation, the text computed and the
// size of the output.
#pragma once

#include <string>
#include <vector>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

constexpr int max_xacro_macro_depth = 100;        // macro calls inside macro calls
constexpr int max_xacro_include_depth = 32;       // includes inside includes
constexpr long max_xacro_steps = 1'000'000;       // elements, texts and expressions evaluated
constexpr std::size_t max_xacro_output = 64 << 20;  // bytes of URDF text
constexpr double xacro_timeout_seconds = 60;      // for ROS's xacro program

/// A description in xacro expanded to URDF.
struct XacroExpansion {
  std::string text;  // the URDF
  /// Where each line of `text` came from (index line - 1): the xacro source of the element that
  /// starts on it; empty for the expansion of ROS's xacro, whose output keeps no such map.
  std::vector<model::Location> line_source;
  /// "ROS's xacro (PATH)" or "eomgen's built-in expander".
  std::string expander;
};

/// The expansion of the xacro file `path` (whose contents are `text`): by options.xacro's choice,
/// else by ROS's xacro when `xacro` is on PATH, else by the built-in expander. Throws a
/// DescriptionError for what cannot be expanded: a construct outside the built-in subset (named,
/// with its file:line), an undefined property, macro or argument, a bound exceeded, ROS's xacro
/// failing (its message).
XacroExpansion expand_xacro(const std::string& path, const std::string& text, const LoadOptions& options);

/// The Model of the xacro file `path` (contents `text`): its expansion read by the URDF reader,
/// each error placed at the xacro source of the element it is about (xacro_source).
model::Model load_xacro(const std::string& path, const std::string& text, const LoadOptions& options);

/// The built-in expander alone.
XacroExpansion expand_xacro_builtin(const std::string& path, const std::string& text, const LoadOptions& options);

/// ROS's xacro `program` run on `path` with the options' arguments (ROS_PACKAGE_PATH set from
/// --package-path for its $(find)), killed after `timeout_seconds`.
XacroExpansion run_xacro_program(const std::string& program, const std::string& path, const LoadOptions& options,
                                 double timeout_seconds = xacro_timeout_seconds);

/// The `xacro` executable on PATH, or "" when there is none.
std::string find_xacro_program();

/// Where an element of the expansion at `at` (a line and column of its text) came from: its
/// xacro source when the expansion kept it, else "the expansion of PATH" at that line.
model::Location xacro_source(const XacroExpansion& expansion, const std::string& path, const model::Location& at);

}  // namespace eomgen::description
