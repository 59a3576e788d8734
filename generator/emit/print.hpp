// `eomgen print`: the closed-form equations of motion for people (text, LaTeX, Markdown) and for
// programs (JSON, expressions in GiNaC's syntax). docs/print-formats.md describes the formats.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "error.hpp"
#include "model/model.hpp"
#include "symbolic/closed_form.hpp"

namespace eomgen::emit {

using eomgen::EmitError;

enum class Format { text, latex, markdown, json };
enum class Quantity { M, c, C, g, tau, K, P };

struct PrintOptions {
  Format format = Format::text;
  std::vector<Quantity> only{Quantity::M, Quantity::c, Quantity::C, Quantity::g,
                             Quantity::tau, Quantity::K, Quantity::P};  // printed in this order
  bool ascii = false;       // text: ASCII instead of Unicode
  bool standalone = false;  // latex: a complete document
  /// latex, not standalone: the command that sets each heading ("subsubsection*" gives
  /// \subsubsection*{Mass matrix}) for a document that includes the fragment (eomgen report);
  /// empty: the headings are comments.
  std::string latex_heading;
  bool closed_form = false; // print the closed form also above symbolic::closed_form_max_dof joints
  bool structured = false;  // print the structured form whatever the number of joints
  int digits = 0;           // > 0: decimals rounded to that many significant digits, for reading
  /// --derivation: its last step lists M, c and g entry by entry; false: it states the form
  /// only, for a document that prints the matrices next (eomgen report prints each once).
  bool gathered_entries = true;
  /// --derivation in LaTeX: the description's text and its parameters first; false for a document
  /// that states them itself (eomgen report).
  bool head = true;
  symbolic::Progress progress;  // told each stage of the closed form's derivation
};

/// The options from the command line's strings: format "text|latex|markdown|json", only a
/// comma-separated list of M, c, C, g, tau, K, P (empty: all). Throws EmitError.
PrintOptions parse_print_options(const std::string& format, const std::string& only, bool ascii, bool standalone);

/// The equations grouped for reading (grouping.hpp), every entry checked equal to the engine's.
struct GroupedEquations {
  GiNaC::matrix M, C, c, g, friction;
  GiNaC::ex K, P;
};
GroupedEquations group_equations(const model::Model& model, const symbolic::Equations& eq);

/// The printed equations. Deterministic: the same model gives the same bytes.
std::string print_equations(const model::Model& model, const symbolic::Equations& eq, const PrintOptions& options);

/// Derives the closed form and prints it; throws EmitError above symbolic::closed_form_max_dof
/// joints unless options.closed_form.
std::string print_closed_form(const model::Model& model, const PrintOptions& options);

/// The structured form (symbolic/structured.hpp): the intermediate quantities, each once, and
/// M, c, C, g, tau, K, P over them. Any number of joints.
std::string print_structured(const model::Model& model, const PrintOptions& options);

/// What `eomgen print` prints: the closed form up to symbolic::closed_form_max_dof joints (or
/// beyond with options.closed_form), the structured form above that or with options.structured.
std::string print(const model::Model& model, const PrintOptions& options);

/// `eomgen print --base-parameters`: each base parameter as its combination of the standard
/// parameters (symbolic/regressor.hpp), the count, and the standard parameters in none.
std::string print_base_parameters(const model::Model& model, Format format, bool ascii = false);

}  // namespace eomgen::emit
