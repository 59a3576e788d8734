// LaTeX that fits the page. A display wider than the text runs off the page (or stops pdflatex:
// "Dimension too large"), so a long expression is printed over the lines of an align*: its terms
// fill a line up to line_width, and a term wider than a line that holds a sum in parentheses,
// m_{4} (a + b + ... + z), is broken inside them, "m_{4} (a", "+ b", ..., "+ z)", as a textbook
// breaks it, keeping the factor. Widths are estimated from the LaTeX source (latex_width): about
// 4.5pt a unit, so the article's 345pt are some 77 units and A4 with 2 cm margins some 105.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "emit/expression_printer.hpp"

namespace eomgen::emit {

/// The widest row of an align*, label included, in latex_width units: the article's text less a
/// margin for the estimate's error (pdflatex's log checked by the tests: no overfull \hbox).
constexpr std::size_t latex_row_width = 68;
/// The widest line of terms after a short label (M_{12} &=, \tau_{1} &=).
constexpr std::size_t latex_line_width = latex_row_width - 8;

/// The width of LaTeX math as typeset, roughly, in characters: braces, spaces and script markers
/// count nothing, nor do the control words that only decorate (\dot, \mathbf, \left, ...);
/// function names count their letters, other control words (\theta) one, + - = two.
std::size_t latex_width(const std::string& s);

/// The terms with each one wider than `limit` broken inside its widest parenthesized sum (at
/// brace depth 0, not a function's argument, not \left( ... \right)), recursively, into pieces
/// that latex_lines joins like terms: the first piece carries the term's sign and the opening
/// parenthesis, the last the closing one. A term with no such sum stays whole.
std::vector<SignedTerm> split_wide_terms(const std::vector<SignedTerm>& terms, std::size_t limit = latex_line_width);

/// The terms joined with + and -, a new line ("\\ &\quad + ...") before a term that would make the
/// line wider than `limit`, and before the first term if `new_line`; "0" for no terms.
std::string latex_lines(const std::vector<SignedTerm>& terms, bool new_line, std::size_t limit = latex_line_width);

/// The right-hand side of an align* row whose labels (the widest of the align*'s, as its column
/// is that wide) are `label_width` wide: the terms on one line if the row fits latex_row_width,
/// else latex_lines(split_wide_terms(terms)) within what the label leaves.
std::string latex_fitted(const std::vector<SignedTerm>& terms, std::size_t label_width = 4);

/// True if an expression of this width, after a label of `label_width`, fits on one line.
bool latex_fits(std::size_t width, std::size_t label_width = 4);

}  // namespace eomgen::emit
