// Texts written from the header's signatures alone (ir/signature.hpp): the docs' table of
// functions (docs/generated-header.md), the tests' instantiation of every function
// (tests/generated/instantiate.hpp) and the tests' binding of every function by name to the
// checks (tests/generated/bind.hpp). All are golden files that the tests compare with these, so
// that a new function in ir/signature.cpp reaches the docs and the tests.
#pragma once

#include <string>

namespace eomgen::emit {

/// The Markdown table "| function | returns |" of every function, a row each.
std::string function_table();

/// tests/generated/instantiate.hpp: the macro EOMGEN_INSTANTIATE_HEADER(ns) that instantiates
/// every function of header `ns` with S = double and S = float.
std::string instantiation_header();

/// tests/generated/bind.hpp: the macro EOMGEN_BIND_HEADER(ns) that defines
/// ns::bound_functions<double>(), every function of header `ns` by name over dynamic sizes.
std::string binding_header();

}  // namespace eomgen::emit
