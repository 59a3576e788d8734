// `eomgen generate --lang c|python|matlab`: the header's functions in C99, in Python with NumPy and
// in MATLAB / GNU Octave (one classdef of static methods), from the same routines (ir/routine.hpp)
// as the C++ header, each a thin back-end that spells the inputs, the numbers and the functions
// its way: straight-line code, the same names, the banner (source, sha256, conventions, operation
// counts).
#pragma once

#include <string>
#include <vector>

#include "emit/cpp_header.hpp"
#include "model/model.hpp"

namespace eomgen::emit {

enum class Language { cpp, c, python, matlab };

/// "cpp", "c", "python" or "matlab"; throws UsageError (--lang) for anything else.
Language parse_language(const std::string& text);

/// The files of a robot in `language` (not cpp: generate_header): NAME.h (C99, plain arrays, one
/// static inline function per routine, NAME_ prefixed), NAME.py (a module of functions of NumPy
/// arrays) or NAME.m (a classdef whose static methods are the functions, indices 1-based).
/// `options` as for generate_header: with `regressor`, also the regressor's functions and the
/// parameters' names (regressor_routines), after the others.
struct LanguageFile {
  std::string name;  // the file name, NAME.h, NAME.py or NAME.m
  std::string text;
  /// What the user should know (a singular M), one line each, as Header::warnings.
  std::vector<std::string> warnings;
};
LanguageFile generate_language(const model::Model& model, const HeaderOptions& options, Language language);

}  // namespace eomgen::emit
