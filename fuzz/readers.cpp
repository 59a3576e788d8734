#include "readers.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "description/mjcf.hpp"
#include "description/sdf.hpp"
#include "description/urdf.hpp"
#include "description/xacro.hpp"
#include "description/yaml_description.hpp"
#include "identify/log.hpp"
#include "model/to_runtime.hpp"

namespace eomgen::fuzz {

namespace {

/// An accepted description must also give finite numbers to the runtime.
void convert(const model::Model& m) { (void)model::to_runtime(m); }

/// `text` as a YAML double-quoted scalar that reads back as exactly `text` (NUL bytes included).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c >= 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

void read_yaml(const std::string& text, const std::string& path) { convert(description::parse_yaml(text, path)); }

void read_urdf(const std::string& path) { convert(description::load_urdf(path, std::nullopt)); }

void read_sdf(const std::string& path) { convert(description::load_sdf(path, {})); }
void read_xacro(const std::string& text, const std::string& path) {
  description::LoadOptions options;
  options.xacro = "builtin";
  const description::XacroExpansion expansion = description::expand_xacro_builtin(path, text, options);
  convert(description::load_urdf_text(expansion.text, "the expansion of " + path, options,
                                      [&](const model::Location& at) { return description::xacro_source(expansion, path, at); }));
}

void read_mjcf(const std::string& path) { convert(description::load_mjcf(path, {})); }

void read_log(const std::string& text) {
  identify::LogColumns columns;
  columns.q_names = {"", "shoulder"};
  columns.v_names = {"", "shoulder"};
  const identify::Log log = identify::parse_log(text, "log.csv", columns);
  const Eigen::Index n = log.samples();
  bool whole = n > 0 && log.q.cols() == 2 && log.qd.cols() == 2 && log.qdd.cols() == 2 && log.tau.cols() == 2 &&
               log.qd.rows() == n && log.qdd.rows() == n && log.tau.rows() == n &&
               log.lines.size() == static_cast<std::size_t>(n) && log.lines.back() < log.end_line;
  for (std::size_t i = 1; whole && i < log.lines.size(); ++i) whole = log.lines[i - 1] < log.lines[i];
  whole = whole && log.q.allFinite() && log.qd.allFinite() && log.qdd.allFinite() && log.tau.allFinite();
  if (!whole) throw std::logic_error("parse_log accepted a log it does not hold whole");
}

void read_expression(const std::string& text) {
  const std::string yaml =
      "name: fuzz\n"
      "parameters:\n"
      "  a: {value: 1.5}\n"
      "  b: {value: -0.25}\n"
      "kinematics: frames\n"
      "joints:\n"
      "  - name: j1\n"
      "    type: revolute\n"
      "    axis: [0, 0, 1]\n"
      "    link: {name: l1, mass: " + quoted(text) + ", com: [0.1, 0, 0], inertia: point}\n";
  read_yaml(yaml, "expression.yaml");
}

}  // namespace eomgen::fuzz
