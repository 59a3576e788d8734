// `eomgen generate`: the C++ header of a robot, from its structured form through the IR
// (ir/routine.hpp), templates/cpp/header.hpp and the support code of templates/cpp/header_support.hpp.
// The header depends only on Eigen and the standard library; its routines are straight-line code
// without allocation or exceptions, templated on the scalar.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "emit/backend.hpp"
#include "model/model.hpp"

namespace eomgen::emit {

/// The C++ header of `model` (backend("cpp")): NAME.hpp with the banner, Params, the result
/// structs, the support code, and every function of the table templated on the scalar.
using Header = Generated;
Header generate_header(const model::Model& model, const HeaderOptions& options);

}  // namespace eomgen::emit
