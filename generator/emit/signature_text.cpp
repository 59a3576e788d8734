#include "emit/signature_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "ir/signature.hpp"

namespace eomgen::emit {

namespace {

/// `name<Frame = 0>(q, qd, p = {})`.
std::string call_text(const ir::Signature& s) {
  std::string args;
  for (const ir::Input in : s.inputs) args += (args.empty() ? "" : ", ") + std::string(ir::name(in));
  if (s.params) args += args.empty() ? "p = {}" : ", p = {}";
  return s.name + (s.per_frame ? "<Frame = 0>" : "") + "(" + args + ")";
}

}  // namespace

std::string function_table() {
  std::string out = "| function | returns |\n|---|---|\n";
  for (const ir::Signature& s : ir::header_signatures()) {
    std::string text = s.doc;
    if (!s.details.empty()) text += " " + s.details + ".";
    // A table cell holds no unescaped bar.
    std::string cell;
    for (const char ch : text) cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
    out += fmt::format("| `{}` | {} |\n", call_text(s), cell);
  }
  return out;
}

std::string instantiation_header() {
  std::vector<std::string> lines{
      "namespace ns {",
      "template <class S>",
      "S instantiate_every_function() {",
      "  [[maybe_unused]] const Configuration<S> q = Configuration<S>::Zero();",
      "  [[maybe_unused]] const Vector<S> v = Vector<S>::Zero();",
      "  [[maybe_unused]] const Wrench<S> F = Wrench<S>::Zero();",
      "  S sum = S(0);",
  };
  for (const ir::Signature& s : ir::header_signatures()) {
    std::string args;
    for (const ir::Input in : s.inputs) {
      // The instantiation's three arguments, one per size.
      const ir::Size size = ir::size(in);
      args += std::string(args.empty() ? "" : ", ") + (size == ir::Size::nq ? "q" : size == ir::Size::six ? "F" : "v");
    }
    std::string value = s.name + "(" + args + ")";
    if (s.results.size() > 1) value += "." + s.results.front().name;
    if (!s.scalar()) value += ".sum()";
    lines.push_back(s.defined_if == ir::Defined::always
                        ? fmt::format("  sum += {};", value)
                        : fmt::format("  if constexpr ({}) sum += {};", ir::header_condition(s.defined_if), value));
  }
  lines.insert(lines.end(), {"  return sum;", "}", "template double instantiate_every_function<double>();",
                             "template float instantiate_every_function<float>();", "}"});
  std::size_t width = 0;
  for (const std::string& l : lines) width = std::max(width, l.size());
  std::string out =
      "// Every function of a generated header instantiated with S = double and S = float, so that the\n"
      "// compiler checks (and warns about) every body, and that the constants, written S(...), take\n"
      "// no double into a float computation (-Wconversion). Frame 0 for the functions of a tip frame\n"
      "// (the header tests call them at every frame).\n"
      "//\n"
      "// Written by eomgen::emit::instantiation_header() from the header's signatures\n"
      "// (generator/ir/signature.cpp); the generator's tests compare it and EOMGEN_UPDATE_GOLDEN=1\n"
      "// rewrites it.\n"
      "#pragma once\n\n"
      "#define EOMGEN_INSTANTIATE_HEADER(ns)";
  out += std::string(width + 3 - std::string("#define EOMGEN_INSTANTIATE_HEADER(ns)").size(), ' ') + "\\\n";
  for (std::size_t k = 0; k < lines.size(); ++k)
    out += "  " + lines[k] + (k + 1 < lines.size() ? std::string(width - lines[k].size(), ' ') + " \\" : "") + "\n";
  return out;
}

}  // namespace eomgen::emit
