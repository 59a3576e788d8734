// `eomgen check`: a student's hand-derived expressions (M11 = ..., c1 = ..., K = ...) compared
// exactly with eomgen's closed form, in the trigonometric normal form (symbolic/trig.hpp), so that
// cos(a)^2 + sin(a)^2 is 1 and cos(2 a) is 2 cos(a)^2 - 1. For each answer: equal, or the
// difference, the terms missing, extra or with a wrong coefficient, and a state where the two
// differ. The answers' format is docs/check.md's.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen::emit {

/// Where answers come from: a file's text (`file` its path for messages, any number of lines), or
/// one --expr (`file` "--expr N", one answer).
struct AnswerInput {
  std::string file;
  std::string text;
  bool single = false;  // an --expr: exactly one NAME = expression, no comments
};

/// The answers of a file at `path`, read whole; a DescriptionError at the path if it cannot be read.
AnswerInput read_answer_file(const std::string& path);

struct CheckOptions {
  bool ascii = false;  // the output's expressions as print --ascii writes them
};

struct CheckResult {
  std::string text;  // the report, for stdout
  int answers = 0;
  int differing = 0;
  bool all_equal() const { return differing == 0; }
};

/// The names an answer may have for `model`: M11..Mnn, C11..Cnn, c1..cn, g1..gn, tau1..taun, K, P
/// (for more than 9 joints M1_10: row and column apart, as they may be for fewer too).
std::vector<std::string> answer_names(const model::Model& model);

/// Reads every answer of `inputs` (every problem of all of them is one DescriptionError, the
/// first its message and the others its details, before anything is derived: an unknown name, a
/// syntax error, a symbol the robot does not have, a name given twice), then compares each with
/// the closed form (symbolic::derive_closed_form: ModelError above its joints).
CheckResult check(const model::Model& model, const std::vector<AnswerInput>& inputs, const CheckOptions& options = {});

}  // namespace eomgen::emit
