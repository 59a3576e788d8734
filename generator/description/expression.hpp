// The description's expression syntax (numbers, named symbols, + - * / ^, parentheses, sin, cos,
// tan, asin, acos, atan, sqrt, exp, log, abs; GiNaC's parser behind checks.hpp's bounds) for text
// that is not a description's field (`eomgen check`'s answers): where a refused text goes wrong,
// so that a message can point at the column.
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>

namespace eomgen::description {

/// The functions an expression may call.
const std::set<std::string>& expression_functions();

/// What expression_problem() refuses in `text`, and where: the byte offset at which the bounds'
/// reading stopped (the unexpected character or the end, for a syntax error).
struct ExpressionProblem {
  bool syntax = false;  // the grammar, not a bound: `message` is then expression_problem's general one
  std::string message;  // "expected ..., found ..."
  std::size_t offset = 0;
};
std::optional<ExpressionProblem> expression_problem_at(const std::string& text);

}  // namespace eomgen::description
