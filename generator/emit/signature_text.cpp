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

/// An input's fixed-size type in the header: Configuration<S>, Wrench<S> or Vector<S>.
const char* input_type(ir::Input in) {
  const ir::Size size = ir::size(in);
  if (size == ir::Size::base_parameters) return "BaseParameterVector<S>";
  return size == ir::Size::nq ? "Configuration<S>" : size == ir::Size::six ? "Wrench<S>" : "Vector<S>";
}

/// A header file of `head` and the macro `define` whose body is `lines`, the backslashes aligned.
std::string macro_file(const std::string& head, const std::string& define, const std::vector<std::string>& lines) {
  std::size_t width = define.size() + 8;
  for (const std::string& l : lines) width = std::max(width, l.size());
  std::string out = head + "#define " + define;
  out += std::string(width + 3 - ("#define " + define).size(), ' ') + "\\\n";
  for (std::size_t k = 0; k < lines.size(); ++k)
    out += "  " + lines[k] + (k + 1 < lines.size() ? std::string(width - lines[k].size(), ' ') + " \\" : "") + "\n";
  return out;
}

/// The body of a macro that defines ns::FUNCTION<S>(), the functions of `signatures` by name.
std::vector<std::string> binding_lines(const std::vector<ir::Signature>& signatures, const std::string& function) {
  std::vector<std::string> lines{
      "namespace ns {",
      "template <class S, class P = Params>",
      "std::vector<eomgen::testing::BoundFunction> " + function + "([[maybe_unused]] const P& p = P{}) {",
      "  using eomgen::testing::as_mat;",
      "  using X = std::vector<Eigen::VectorXd>;",
      "  using R = std::vector<Eigen::MatrixXd>;",
      "  std::vector<eomgen::testing::BoundFunction> all;",
  };
  for (const ir::Signature& s : signatures) {
    // The inputs converted to the header's fixed-size types, in the signature's order.
    std::string args;
    std::string sizes;
    for (std::size_t k = 0; k < s.inputs.size(); ++k) {
      args += fmt::format("{}{}(x[{}])", k ? ", " : "", input_type(s.inputs[k]), k);
      const ir::Size z = ir::size(s.inputs[k]);
      sizes += (k ? ", " : "") + std::string(z == ir::Size::nq ? "nq" : z == ir::Size::nv ? "nv" : std::to_string(ir::fixed_size(z)));
    }
    // The Params (or a Prepared) the functions are bound at.
    const std::string capture = s.params ? "[p]" : "[]";
    if (s.params) args += ", p";
    std::string results;
    for (const ir::Result& r : s.results)
      results += fmt::format("{}as_mat(r{})", results.empty() ? "" : ", ", s.results.size() > 1 ? "." + r.name : "");
    // A function defined under a condition: the statement under `if constexpr`, indented.
    std::string indent = "  ";
    if (s.defined_if != ir::Defined::always) {
      lines.push_back(fmt::format("  if constexpr ({})", ir::header_condition(s.defined_if)));
      indent = "    ";
    }
    std::string names;
    for (const ir::Result& r : s.results) names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", r.name);
    const std::string head =
        fmt::format("{}all.push_back({{\"{}\", {}, {{{}}}, ", indent, s.name, s.per_frame ? "true" : "false", names);
    if (s.per_frame) {
      lines.push_back(head + capture + "(int frame, const X& x) {");
      lines.push_back(indent + "  return eomgen::testing::at_frame<num_frames>(frame, [&](auto k) -> R {");
      lines.push_back(fmt::format("{}    const auto r = {}<decltype(k)::value>({});", indent, s.name, args));
      lines.push_back(fmt::format("{}    return {{{}}};", indent, results));
      lines.push_back(indent + "  });");
    } else {
      lines.push_back(head + capture + "(int, const X& x) -> R {");
      lines.push_back(fmt::format("{}  const auto r = {}({});", indent, s.name, args));
      lines.push_back(fmt::format("{}  return {{{}}};", indent, results));
    }
    lines.push_back(indent + "}, {" + sizes + "}});");
  }
  lines.insert(lines.end(), {"  return all;", "}", "}"});
  return lines;
}

/// The body of a macro that defines ns::FUNCTION<S>(q, v, F): for every function of `signatures`
/// the header defines, the largest difference between its _batch form and itself state by state
/// (eomgen::testing::batch_error), at the columns of q (nq x N), v (nv x 3N: the velocity inputs
/// in turn) and F (6 x N). A function of a tip frame at frame 0.
std::vector<std::string> batch_lines(const std::vector<ir::Signature>& signatures, const std::string& function) {
  std::vector<std::string> lines{
      "namespace ns {",
      "template <class S>",
      "std::vector<std::pair<std::string, double>> " + function +
          "(const Eigen::Matrix<S, nq, Eigen::Dynamic>& q, [[maybe_unused]] const Eigen::Matrix<S, nv, Eigen::Dynamic>& v,",
      "    [[maybe_unused]] const Eigen::Matrix<S, 6, Eigen::Dynamic>& F) {",
      "  using eomgen::testing::flat;",
      "  const Eigen::Index n = q.cols();",
      "  std::vector<std::pair<std::string, double>> all;",
  };
  for (const ir::Signature& s : signatures) {
    std::string batch_args, args;
    int velocity = 0;
    for (const ir::Input in : s.inputs) {
      const ir::Size size = ir::size(in);
      std::string whole;
      if (size == ir::Size::nq) whole = "q";
      else if (size == ir::Size::six) whole = "F";
      else whole = fmt::format("v.middleCols({} * n, n)", velocity++);
      batch_args += (batch_args.empty() ? "" : ", ") + whole;
      args += fmt::format("{}{}({}.col(j))", args.empty() ? "" : ", ", input_type(in), whole);
    }
    std::string results;
    for (const ir::Result& r : s.results) results += fmt::format("{}r{}", results.empty() ? "" : ", ", s.results.size() > 1 ? "." + r.name : "");
    const std::string frame = s.per_frame ? "<0>" : "";
    std::string indent = "  ";
    if (s.defined_if != ir::Defined::always) {
      lines.push_back(fmt::format("  if constexpr ({})", ir::header_condition(s.defined_if)));
      indent = "    ";
    }
    lines.push_back(fmt::format("{}all.push_back({{\"{}\", eomgen::testing::batch_error({}_batch{}({}), [&](Eigen::Index j) {{", indent, s.name,
                                s.name, frame, batch_args));
    lines.push_back(fmt::format("{}  const auto r = {}{}({});", indent, s.name, frame, args));
    lines.push_back(fmt::format("{}  return flat<S>({});", indent, results));
    lines.push_back(indent + "})});");
  }
  lines.insert(lines.end(), {"  return all;", "}", "}"});
  return lines;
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
  for (const ir::Composite& c : ir::composite_functions()) out += fmt::format("| `{}` | {}. |\n", c.call, c.doc);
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
  lines.push_back("  sum += total_mass<ParamsOf<S>>();");
  // The contact functions, at frame 0 listed twice (redundant contacts) and at none.
  lines.insert(lines.end(), {"  if constexpr (has_contact_dynamics) {",
                             "    sum += contact_forward_dynamics<0, 0>(q, v, v).lambda.sum() + contact_forward_dynamics<>(q, v, v).qdd.sum();",
                             "    sum += impulse_dynamics<0, 0>(q, v, S(0)).impulse.sum();",
                             "    sum += operational_space_inertia_inverse(q).sum() + operational_space_inertia(q).sum();", "  }"});
  lines.insert(lines.end(), {"  return sum;", "}", "template double instantiate_every_function<double>();",
                             "template float instantiate_every_function<float>();", "}"});
  return macro_file(
      "// Every function of a generated header instantiated with S = double and S = float, so that the\n"
      "// compiler checks (and warns about) every body, and that the constants, written S(...), take\n"
      "// no double into a float computation (-Wconversion). Frame 0 for the functions of a tip frame\n"
      "// (the header tests call them at every frame).\n"
      "//\n"
      "// Written by eomgen::emit::instantiation_header() from the header's signatures\n"
      "// (generator/ir/signature.cpp); the generator's tests compare it and EOMGEN_UPDATE_GOLDEN=1\n"
      "// rewrites it.\n"
      "#pragma once\n\n",
      "EOMGEN_INSTANTIATE_HEADER(ns)", lines);
}

std::string binding_header() {
  return macro_file(
      "// Every function of a generated header at double, by name, over dynamic sizes: the macro\n"
      "// EOMGEN_BIND_HEADER(ns) defines ns::bound_functions<double>(p), at Params or a Prepared p (the\n"
      "// default Params if none), with the sizes of each function's inputs, which each header's test hands\n"
      "// to the checks (support/bound_functions.hpp). The checks take each function by name, and one\n"
      "// that no check takes fails the test, so that a function added to the signatures is checked.\n"
      "// The inputs reach the header as its fixed-size types, the results return as matrices (a\n"
      "// scalar 1 x 1, a struct's members in order). A template, so that what the header does not\n"
      "// define (if constexpr) is never instantiated.\n"
      "//\n"
      "// Written by eomgen::emit::binding_header() from the header's signatures\n"
      "// (generator/ir/signature.cpp); the generator's tests compare it and EOMGEN_UPDATE_GOLDEN=1\n"
      "// rewrites it.\n"
      "#pragma once\n\n"
      "#include <Eigen/Core>\n"
      "#include <string>\n"
      "#include <utility>\n"
      "#include <vector>\n\n"
      "#include \"support/bound_functions.hpp\"\n\n",
      "EOMGEN_BIND_HEADER(ns)", binding_lines(ir::header_signatures(), "bound_functions")) +
         macro_file("\n// The functions --regressor adds, the same way: ns::bound_regressor_functions<double>().\n",
                    "EOMGEN_BIND_REGRESSOR(ns)", binding_lines(ir::regressor_signatures(), "bound_regressor_functions")) +
         macro_file("\n// Every function's batch form (NAME_batch) against the function itself, state by state:\n"
                    "// ns::batch_errors<S>(q, v, F), and ns::regressor_batch_errors<S>(q, v, F) for --regressor's.\n",
                    "EOMGEN_BIND_BATCHES(ns)", batch_lines(ir::header_signatures(), "batch_errors")) +
         macro_file("\n", "EOMGEN_BIND_REGRESSOR_BATCHES(ns)", batch_lines(ir::regressor_signatures(), "regressor_batch_errors"));
}

}  // namespace eomgen::emit
