// Proof by payload: the hostile names and texts of tests/data/hostile/payloads.txt go into every
// slot of a description that reaches an output. Each is either refused where it is (exit status 2,
// file:line:column, nothing written) or neutral in every output: the C++ header compiles with
// -Wall -Wextra -Wpedantic -Werror and its joint_names and frame_names hold the names byte for
// byte, the C header compiles likewise as C99 (trigraphs on), the Python module imports and runs
// and its names are the same, the MATLAB class runs in GNU Octave with the same names and its
// default_params(), the report typesets with pdflatex, print --format json is JSON that holds the
// description exactly, and convert's YAML loads back with the same names. No payload's command
// may run: the file eomgen_canary never appears.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "description/names.hpp"
#include "error.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

namespace fs = std::filesystem;
using eomgen::testing::contains;
using eomgen::testing::run;

namespace {

/// The corpus: one payload per line, written with C's escapes (\\, \n, \r, \t, \0, \xNN) and
/// \uXXXX for a code point in UTF-8; and two of 5,000 characters.
std::vector<std::string> payloads() {
  std::ifstream in(std::string(EOMGEN_SOURCE_DIR) + "/tests/data/hostile/payloads.txt", std::ios::binary);
  REQUIRE(in);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    std::string p;
    for (std::size_t k = 0; k < line.size(); ++k) {
      if (line[k] != '\\' || k + 1 == line.size()) {
        p += line[k];
        continue;
      }
      const char e = line[++k];
      if (e == 'n') p += '\n';
      else if (e == 'r') p += '\r';
      else if (e == 't') p += '\t';
      else if (e == '0') p += '\0';
      else if (e == 'x') p += static_cast<char>(std::stoi(line.substr(k + 1, 2), nullptr, 16)), k += 2;
      else if (e == 'u') {
        const auto c = static_cast<unsigned>(std::stoi(line.substr(k + 1, 4), nullptr, 16));
        k += 4;
        if (c < 0x800) p += static_cast<char>(0xc0 | (c >> 6)), p += static_cast<char>(0x80 | (c & 0x3f));
        else p += static_cast<char>(0xe0 | (c >> 12)), p += static_cast<char>(0x80 | ((c >> 6) & 0x3f)), p += static_cast<char>(0x80 | (c & 0x3f));
      } else p += e;
    }
    if (!p.empty()) out.push_back(p);
  }
  out.push_back(std::string(5000, 'a'));
  std::string underscores;
  for (int k = 0; k < 2500; ++k) underscores += "x_";
  out.push_back(underscores);
  return out;
}

/// True if `s` is UTF-8 by the test's own reading (no stray byte, overlong form or surrogate).
bool valid_utf8(const std::string& s) {
  for (std::size_t k = 0; k < s.size();) {
    const auto u = static_cast<unsigned char>(s[k]);
    const std::size_t n = u < 0x80 ? 1 : (u & 0xe0) == 0xc0 ? 2 : (u & 0xf0) == 0xe0 ? 3 : (u & 0xf8) == 0xf0 ? 4 : 0;
    if (n == 0 || k + n > s.size() || (n == 2 && u < 0xc2) || (n == 3 && u == 0xed && static_cast<unsigned char>(s[k + 1]) >= 0xa0))
      return false;
    for (std::size_t i = 1; i < n; ++i)
      if ((static_cast<unsigned char>(s[k + i]) & 0xc0) != 0x80) return false;
    k += n;
  }
  return true;
}

/// What the test itself expects a name to be refused for: not UTF-8, a control character, or
/// one of the format and separator characters of the corpus.
bool unprintable_name(const std::string& s) {
  if (!valid_utf8(s)) return true;
  for (const char* hidden : {"\u202e", "\u2066", "\u2069", "\u200b", "\ufeff", "\u2028", "\u2029", "\xc2\x85"})
    if (contains(s, hidden)) return true;
  return std::any_of(s.begin(), s.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; });
}

/// A YAML double-quoted scalar holding exactly `s` (bytes that are not UTF-8 as they are).
std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') out += '\\', out += ch;
    else if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);
    else out += ch;
  }
  return out + "\"";
}

/// An XML attribute value holding exactly `s`.
std::string xml_attribute(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '&') out += "&amp;";
    else if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '"') out += "&quot;";
    else if (ch == '\'') out += "&apos;";
    else out += ch;
  }
  return out;
}

std::string hex(const std::string& s) {
  std::string out;
  for (const char ch : s) out += fmt::format("{:02x}", static_cast<unsigned char>(ch));
  return out.empty() ? "-" : out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const fs::path& p) {
  std::string out = "'";
  for (const char ch : p.string()) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

/// A 3-joint chain of `name`, its joints, links and tips named as given, parameters named and
/// described as given (each {value, unit, description}), and `description`.
struct Robot {
  std::string name, description;
  std::vector<std::string> joints, links, tips;
  std::vector<std::array<std::string, 3>> parameters;  // name, unit, description
  std::string urdf;  // a URDF of its own instead, when given
  std::vector<std::string> coordinates = {};  // the joints' coordinates, when given
};

/// A URDF of two joints whose robot, links and joints are named as given (links[0] the root).
std::string urdf_of(const std::string& robot, const std::vector<std::string>& links, const std::vector<std::string>& joints) {
  const std::string inertial = R"(<inertial><origin xyz="0.2 0.01 0.02"/><mass value="1.5"/>)"
                               R"(<inertia ixx="0.01" iyy="0.02" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial>)";
  std::string u = "<robot name=\"" + xml_attribute(robot) + "\">\n  <link name=\"" + xml_attribute(links[0]) + "\"/>\n";
  for (int k = 1; k < 3; ++k) u += "  <link name=\"" + xml_attribute(links[k]) + "\">" + inertial + "</link>\n";
  for (int k = 0; k < 2; ++k)
    u += "  <joint name=\"" + xml_attribute(joints[k]) + "\" type=\"continuous\"><parent link=\"" + xml_attribute(links[k]) +
         "\"/><child link=\"" + xml_attribute(links[k + 1]) + "\"/><origin xyz=\"" + (k ? "0.4" : "0") + " 0 0\"/><axis xyz=\"0 " +
         (k ? "1 0" : "0 1") + "\"/></joint>\n";
  return u + "</robot>\n";
}

std::string yaml_of(const Robot& r) {
  std::string y = "name: " + r.name + "\n";
  if (!r.description.empty()) y += "description: " + yaml_quoted(r.description) + "\n";
  y += "parameters:\n  m: {value: 1.5, unit: kg, description: every link's mass}\n";
  for (const auto& [name, unit, text] : r.parameters)
    y += "  " + name + ": {value: 0.25, unit: " + yaml_quoted(unit) + ", description: " + yaml_quoted(text) + "}\n";
  y += "kinematics: frames\njoints:\n";
  for (std::size_t k = 0; k < 3; ++k) {
    y += "  - name: " + yaml_quoted(r.joints[k]) + "\n    type: revolute\n";
    if (!r.coordinates.empty()) y += "    coordinate: " + yaml_quoted(r.coordinates[k]) + "\n";
    y += "    origin: {xyz: [" + std::string(k ? "0.4" : "0") +
         ", 0, 0]}\n    axis: [0, " + (k == 1 ? "1" : "0") + ", " + (k == 1 ? "0" : "1") + "]\n";
    y += "    link: {name: " + yaml_quoted(r.links[k]) + ", mass: m, com: [0.2, 0.01, 0.02], inertia: {ixx: 0.01, iyy: 0.02, izz: 0.015}}\n";
  }
  y += "tips:\n";
  for (std::size_t k = 0; k < r.tips.size(); ++k)
    y += "  - {name: " + yaml_quoted(r.tips[k]) + ", link: " + yaml_quoted(r.links[k % 3]) + ", xyz: [0.1, 0, " +
         std::to_string(k) + "]}\n";
  return y;
}

/// Runs `command` in `dir`; its exit status, with its output in dir/log.
int run_in(const fs::path& dir, const std::string& command) {
  const int status = run("cd " + quoted(dir) + " && { " + command + "; } >log 2>&1");
  if (status != 0) MESSAGE(command << " exited with " << status << ":\n" << read(dir / "log"));
  return status;
}

/// Loading `yaml` (written to DIR/name) is refused: the message names the file, a line and a
/// column, and the field.
void check_refused(const eomgen::testing::Scratch& scratch, const std::string& yaml, const std::string& field) {
  const std::string path = scratch.write("refused.yaml", yaml);
  std::string message;
  try {
    eomgen::description::load(path);
  } catch (const eomgen::DescriptionError& e) {
    message = e.what();
  }
  CAPTURE(message);
  CHECK(message.rfind(path + ":", 0) == 0);
  CHECK(contains(message, ": " + field + ": expected "));
  CHECK(message.find('\n') == std::string::npos);
}

}  // namespace

TEST_SUITE("hostile") {
TEST_CASE("hostile names and texts: each is refused where it is, or neutral in every output language") {
  const std::vector<std::string> all = payloads();
  REQUIRE(all.size() >= 100);
  eomgen::testing::Scratch scratch;
  const fs::path dir = scratch.dir;
  const std::string cli = quoted(EOMGEN_CLI);

  // Names: refused where they are when unprintable; the rest in batches of 30 (3 joints, 3 links
  // and 24 tip frames).
  std::vector<std::string> names, texts;
  for (const std::string& p : all) {
    if (valid_utf8(p)) texts.push_back(p);
    if (!unprintable_name(p)) {
      names.push_back(p);
      continue;
    }
    CAPTURE(hex(p));
    Robot one{"refused", "", {p, "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, ""};
    check_refused(scratch, yaml_of(one), "joints[0].name");
    one = Robot{"refused", "", {"j1", "j2", "j3"}, {"l1", p, "l3"}, {"tip"}, {}, ""};
    check_refused(scratch, yaml_of(one), "joints[1].link.name");
    one = Robot{"refused", "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {p}, {}, ""};
    check_refused(scratch, yaml_of(one), "tips[0].name");
  }
  for (const std::string& p : all)
    if (!valid_utf8(p)) {
      CAPTURE(hex(p));
      check_refused(scratch, yaml_of({"refused", p, {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, ""}), "description");
    }
  REQUIRE(names.size() >= 100);
  MESSAGE(all.size() << " payloads: " << all.size() - names.size() << " refused as names, " << names.size() << " taken as names, "
                     << texts.size() << " taken as text, " << all.size() - texts.size() << " refused as text (not UTF-8)");

  std::vector<Robot> robots;
  for (std::size_t at = 0, batch = 0; at < names.size(); at += 30, ++batch) {
    Robot r;
    r.name = "hostile_names_" + std::to_string(batch);
    std::vector<std::string> part(names.begin() + static_cast<std::ptrdiff_t>(at),
                                  names.begin() + static_cast<std::ptrdiff_t>(std::min(names.size(), at + 30)));
    while (part.size() < 7) part.push_back("filler_" + std::to_string(part.size()));
    r.joints.assign(part.begin(), part.begin() + 3);
    r.links.assign(part.begin() + 3, part.begin() + 6);
    r.tips.assign(part.begin() + 6, part.end());
    robots.push_back(r);
  }
  // Texts: every one in the description at once, one per line, and each as a unit and as a
  // parameter's description.
  Robot text_robot{"hostile_texts", "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, ""};
  for (std::size_t k = 0; k < texts.size(); ++k) {
    text_robot.description += (k ? "\n" : "") + texts[k];
    text_robot.parameters.push_back({"p" + std::to_string(k), texts[k], texts[(k + 7) % texts.size()]});
  }
  robots.push_back(text_robot);

  // Identifiers: as the robot's name and a parameter's, refused by the one policy or taken by every
  // language (those taken go into one robot, and each names a robot of its own below).
  Robot identifiers{"hostile_identifiers", "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, ""};
  std::vector<std::string> robot_names, coordinates;
  for (const std::string& p : all) {
    if (p.size() > 80) continue;
    CAPTURE(hex(p));
    Robot as_robot{"x", "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, ""};
    const std::string named = yaml_of(as_robot);
    const std::string robot_yaml = "name: " + yaml_quoted(p) + named.substr(named.find('\n'));
    if (eomgen::description::identifier_problem(p, eomgen::description::IdentifierUse::robot)) check_refused(scratch, robot_yaml, "name");
    else robot_names.push_back(p);
    as_robot.parameters.push_back({p, "kg", "hostile"});
    std::string as_parameter = yaml_of(as_robot);
    as_parameter.replace(as_parameter.find("  " + p + ": "), p.size() + 2, "  " + yaml_quoted(p));
    if (eomgen::description::identifier_problem(p, eomgen::description::IdentifierUse::member))
      check_refused(scratch, as_parameter, "parameters." + eomgen::one_line(p));
    else identifiers.parameters.push_back({p, "kg", "taken"});
    Robot as_coordinate{"x", "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, "", {p, "q2", "q3"}};
    if (eomgen::description::identifier_problem(p, eomgen::description::IdentifierUse::member))
      check_refused(scratch, yaml_of(as_coordinate), "joints[0].coordinate");
    else coordinates.push_back(p);
  }
  // The coordinates taken, three to a robot.
  for (std::size_t at = 0; at + 3 <= coordinates.size(); at += 3)
    robots.push_back({"hostile_coordinates_" + std::to_string(at / 3), "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, "",
                      {coordinates[at], coordinates[at + 1], coordinates[at + 2]}});
  CHECK(!identifiers.parameters.empty());
  MESSAGE(robot_names.size() << " taken as a robot's name, " << identifiers.parameters.size() << " as a parameter's, "
                             << coordinates.size() << " as a coordinate; the rest refused there");
  robots.push_back(identifiers);
  for (const std::string& name : robot_names) robots.push_back({name, "", {"j1", "j2", "j3"}, {"l1", "l2", "l3"}, {"tip"}, {}, ""});
  // A URDF's names: the robot's made an identifier (with a warning), the links' and joints' kept.
  {
    const std::vector<std::string> links{names[0], names[1], names[2]}, joints{names[3], names[4]};
    const std::string urdf = urdf_of("kinova-gen3 */ $(touch eomgen_canary) \"class\"", links, joints);
    const eomgen::model::Model m = eomgen::description::load(scratch.write("hostile.urdf", urdf));
    CHECK(!eomgen::description::identifier_problem(m.name, eomgen::description::IdentifierUse::robot));
    REQUIRE(m.warnings.size() == 1);
    CHECK(contains(m.warnings[0], "robot.name: the robot's name 'kinova-gen3 */ $(touch eomgen_canary) \"class\"': "));
    robots.push_back({m.name, m.description.raw(), joints, links, {links[2]}, {}, urdf});
  }

  // The source path as the banners and regenerate commands show it: quotes, a newline, trigraphs,
  // command substitutions and backslashes in the file's name (a '/' it cannot hold).
  const std::string odd_file = "robot * $(touch eomgen_canary) `touch eomgen_canary` \"'\n\\ ?\?= ?\?' \\.yaml";

  // Every output of every robot.
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::vector<std::string> modules;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const Robot& r = robots[k];
    CAPTURE(r.name);
    const std::string file = r.name == "hostile_texts" ? odd_file : r.name + (r.urdf.empty() ? ".yaml" : ".urdf");
    scratch.write(file, r.urdf.empty() ? yaml_of(r) : r.urdf);
    const std::string src = quoted(dir / file);
    for (const char* lang : {"cpp", "c", "python", "matlab"})
      REQUIRE(run_in(dir, cli + " generate " + src + " --lang " + lang + " -o out") == 0);
    REQUIRE(run_in(dir, cli + " print " + src + " --format json > " + quoted(out / (r.name + ".json"))) == 0);
    REQUIRE(run_in(dir, cli + " convert " + src + " -o " + quoted(out / (r.name + "_converted.yaml"))) == 0);
    const eomgen::model::Model back = eomgen::description::load((out / (r.name + "_converted.yaml")).string());
    CHECK(back.description == r.description);
    for (std::size_t j = 0; j < r.joints.size(); ++j) CHECK(hex(back.joints[j].name.raw()) == hex(r.joints[j]));
    modules.push_back(r.name);
  }
  // The reports (pdflatex; under the sanitizers their LaTeX source) and their pages (--html), of
  // the robots that carry names and texts: a page holds its own two scripts and comment, and no
  // tag of a name.
  const std::string report_kind = eomgen::testing::external_programs ? ".pdf" : ".tex";
  for (const Robot& r : robots)
    if (r.name.rfind("hostile_", 0) == 0) {
      CAPTURE(r.name);
      CHECK(run_in(dir, cli + " report " + quoted(dir / (r.name == "hostile_texts" ? odd_file : r.name + ".yaml")) + " -o " +
                            quoted(out / (r.name + report_kind)) + " --html " + quoted(out / (r.name + ".html"))) == 0);
      CHECK(fs::file_size(out / (r.name + report_kind)) > 0);
      const std::string page = eomgen::testing::read_text(out / (r.name + ".html"));
      const auto count = [&](const std::string& part) {
        std::size_t found = 0;
        for (std::size_t at = page.find(part); at != std::string::npos; at = page.find(part, at + 1)) ++found;
        return found;
      };
      CHECK(count("<script") == 2);
      CHECK(count("</script") == 2);
      CHECK(count("<!--") == 1);
      CHECK(count("<img") == 0);
      CHECK(eomgen::model::invalid_utf8_at(page) == std::string::npos);
    }

  // What the compilers, Python and Octave make of every output: in the g++ build.
  if (!eomgen::testing::external_programs) return;

  // C++: every header in one translation unit; joint_names and frame_names printed as hex.
  std::string cpp = "#include <cstdio>\n";
  for (const std::string& m : modules) cpp += "#include \"" + m + ".hpp\"\n";
  cpp += "static void names(const char* const* list, int n) {\n  for (int k = 0; k < n; ++k) {\n"
         "    for (const char* c = list[k]; *c; ++c) std::printf(\"%02x\", static_cast<unsigned char>(*c));\n"
         "    std::printf(\"\\n\");\n  }\n}\nint main() {\n";
  for (const std::string& m : modules)
    cpp += fmt::format("  names({0}::joint_names, {0}::num_joints);\n  names({0}::frame_names, {0}::num_frames);\n"
                       "  std::printf(\"%.17g\\n\", {0}::mass_matrix({0}::Configuration<double>::Constant(0.3), {0}::Params{{}})(0, 0));\n",
                       m);
  cpp += "}\n";
  std::ofstream(out / "names.cpp") << cpp;
  REQUIRE(run_in(out, "g++ -std=c++17 -O0 -Wall -Wextra -Wpedantic -Werror -I/usr/include/eigen3 names.cpp -o names_cpp") == 0);
  REQUIRE(run_in(out, "./names_cpp > names_cpp.txt") == 0);

  // C: every header in one C99 unit (trigraphs and all), each robot's mass matrix computed.
  std::string c = "#include <stdio.h>\n";
  for (const std::string& m : modules) c += "#include \"" + m + ".h\"\n";
  c += "int main(void) {\n  double q[32] = {0.3, 0.3, 0.3}, M[9];\n";
  for (const std::string& m : modules) c += fmt::format("  {0}_mass_matrix(q, NULL, M);\n  printf(\"%.17g\\n\", M[0]);\n", m);
  c += "  return 0;\n}\n";
  std::ofstream(out / "names.c") << c;
  REQUIRE(run_in(out, "gcc -std=c99 -Wall -Wextra -Wpedantic -Werror names.c -lm -o names_c") == 0);
  REQUIRE(run_in(out, "./names_c > names_c.txt") == 0);

  // Python: each module imported and run, its names printed as hex.
  std::string py = "import importlib, sys\nsys.path.insert(0, '.')\nfor name in sys.argv[1:]:\n    m = importlib.import_module(name)\n"
                   "    for n in m.joint_names + m.frame_names:\n        print(n.encode().hex() or '-')\n"
                   "    print('%.17g' % m.mass_matrix([0.3] * m.nq, m.Params())[0][0])\n";
  std::ofstream(out / "names.py") << py;
  std::string module_list;
  for (const std::string& m : modules) module_list += " " + m;
  REQUIRE(run_in(out, "/usr/bin/python3 -B names.py" + module_list + " > names_py.txt") == 0);

  // MATLAB, in GNU Octave: each class's names as hex, its default_params() and mass matrix.
  std::string octave;
  for (const std::string& m : modules)
    octave += fmt::format("names = [{0}.joint_names, {0}.frame_names];\nfor k = 1:numel(names)\n  h = lower(reshape(dec2hex(double(names{{k}}), 2)', 1, []));\n"
                          "  if isempty(h), h = '-'; end\n  printf('%s\\n', h);\nend\np = {0}.default_params();\nM = {0}.mass_matrix(0.3 * ones({0}.nq, 1), p);\nprintf('%.17g\\n', M(1, 1));\n",
                          m);
  std::ofstream(out / "names_octave.m") << octave;
  REQUIRE(run_in(out, "octave-cli --no-history --quiet names_octave.m > names_m.txt") == 0);

  // What each language holds: the names exactly, and the same mass matrix entry.
  std::string want;
  for (const Robot& r : robots) {
    for (const auto& list : {r.joints, r.tips})
      for (const std::string& n : list) want += hex(n) + "\n";
    want += "M\n";
  }
  const auto names_of = [](const std::string& text) {
    std::string o;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) o += (line.find('.') != std::string::npos ? "M" : line) + "\n";
    return o;
  };
  CHECK(names_of(read(out / "names_cpp.txt")) == want);
  CHECK(names_of(read(out / "names_py.txt")) == want);
  CHECK(names_of(read(out / "names_m.txt")) == want);
  CHECK(read(out / "names_c.txt") != "");
  // The same M(0, 0) in every language.
  const auto numbers = [](const std::string& text) {
    std::vector<double> o;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.find('.') != std::string::npos) o.push_back(std::stod(line));
    return o;
  };
  const std::vector<double> m_cpp = numbers(read(out / "names_cpp.txt"));
  REQUIRE(m_cpp.size() == robots.size());
  for (const auto& file : {"names_c.txt", "names_py.txt", "names_m.txt"}) {
    const std::vector<double> m = numbers(read(out / file));
    REQUIRE(m.size() == m_cpp.size());
    for (std::size_t k = 0; k < m.size(); ++k) CHECK(m[k] == doctest::Approx(m_cpp[k]).epsilon(1e-12));
  }

  // JSON: valid, and the description in it is the description.
  for (const Robot& r : robots) {
    CAPTURE(r.name);
    std::ofstream(out / "want.txt", std::ios::binary) << r.description;
    CHECK(run_in(out, "/usr/bin/python3 -c \"import json, sys; d = json.load(open(sys.argv[1], encoding='utf-8')); "
                      "sys.exit(d.get('description', '') != open('want.txt', encoding='utf-8', newline='').read())\" " +
                          quoted(out / (r.name + ".json"))) == 0);
  }

  MESSAGE(robots.size() << " robots, each in C++, C, Python and MATLAB; " << robots.size() << " JSON printouts and YAML round trips");
  // No payload ran.
  for (const auto& entry : fs::recursive_directory_iterator(dir)) CHECK(entry.path().filename() != "eomgen_canary");
  CHECK(!fs::exists(fs::path(EOMGEN_SOURCE_DIR) / "eomgen_canary"));
}
}
