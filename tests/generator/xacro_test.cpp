// The xacro reader: the xacro project's own test cases (tests/data/xacro/cases, see SOURCES.md
// there) run through the built-in expander and compared as XML trees, the three vendors'
// descriptions (robots/xacro) expanded, loaded and verified, ROS's xacro program run (a stand-in
// on PATH), and the bounds against hostile files.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <tinyxml2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "description/load.hpp"
#include "description/xacro.hpp"
#include "emit/yaml_writer.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"
#include "symbolic/verify.hpp"

#include <eomgen/rnea.hpp>

namespace fs = std::filesystem;
using namespace eomgen;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// xacro's own comparison (test_xacro.py's text_values_match): the same words, numbers within 1e-9.
bool same_text(const std::string& a, const std::string& b) {
  const std::vector<std::string> x = words(a), y = words(b);
  if (x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] == y[k]) continue;
    char *ex = nullptr, *ey = nullptr;
    const double u = std::strtod(x[k].c_str(), &ex), v = std::strtod(y[k].c_str(), &ey);
    if (*ex != '\0' || *ey != '\0' || ex == x[k].c_str() || ey == y[k].c_str() || std::fabs(u - v) > 1e-9) return false;
  }
  return true;
}

bool blank_text(const tinyxml2::XMLNode* n, bool comments) {
  if (!comments && n->ToComment()) return true;
  const tinyxml2::XMLText* t = n->ToText();
  return t != nullptr && words(t->Value()).empty();
}

/// test_xacro.py's nodes_match: elements by name and attributes (any order), texts and comments
/// by same_text (comments skipped unless `comments`), blank texts skipped.
bool same_tree(const tinyxml2::XMLNode* a, const tinyxml2::XMLNode* b, std::string& why, bool comments = true) {
  if (a->ToElement() && b->ToElement()) {
    const tinyxml2::XMLElement *x = a->ToElement(), *y = b->ToElement();
    if (std::string(x->Name()) != y->Name()) return why = std::string("<") + x->Name() + "> vs <" + y->Name() + ">", false;
    std::vector<std::pair<std::string, std::string>> ax, ay;
    for (auto* t = x->FirstAttribute(); t; t = t->Next()) ax.emplace_back(t->Name(), t->Value());
    for (auto* t = y->FirstAttribute(); t; t = t->Next()) ay.emplace_back(t->Name(), t->Value());
    std::sort(ax.begin(), ax.end());
    std::sort(ay.begin(), ay.end());
    if (ax.size() != ay.size()) return why = std::string("the attributes of <") + x->Name() + ">", false;
    for (std::size_t k = 0; k < ax.size(); ++k)
      if (ax[k].first != ay[k].first || !same_text(ax[k].second, ay[k].second))
        return why = ax[k].first + "=\"" + ax[k].second + "\" vs " + ay[k].first + "=\"" + ay[k].second + "\"", false;
    const tinyxml2::XMLNode *p = x->FirstChild(), *q = y->FirstChild();
    while (true) {
      while (p && blank_text(p, comments)) p = p->NextSibling();
      while (q && blank_text(q, comments)) q = q->NextSibling();
      if (!p || !q) {
        if (p || q) return why = std::string("the children of <") + x->Name() + ">", false;
        return true;
      }
      if (!same_tree(p, q, why, comments)) return false;
      p = p->NextSibling();
      q = q->NextSibling();
    }
  }
  if ((a->ToText() && b->ToText()) || (a->ToComment() && b->ToComment())) {
    if (same_text(a->Value(), b->Value())) return true;
    return why = std::string("'") + a->Value() + "' vs '" + b->Value() + "'", false;
  }
  return why = "a node of another kind", false;
}

description::LoadOptions builtin() {
  description::LoadOptions options;
  options.xacro = "builtin";
  return options;
}

struct CaseResult {
  int ported = 0, passed = 0, refused = 0;
  std::vector<std::string> failed, refusals;
};

CaseResult run_cases() {
  CaseResult result;
  const fs::path dir = fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "xacro" / "cases";
  std::vector<fs::path> inputs;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".xacro") inputs.push_back(entry.path());
  std::sort(inputs.begin(), inputs.end());
  // Some cases name files by $(cwd), as xacro's tests run in their folder.
  struct Cwd {
    fs::path was = fs::current_path();
    ~Cwd() { fs::current_path(was); }
  } restore;
  fs::current_path(dir);
  for (const fs::path& input : inputs) {
    fs::path expected = input, error = input, args = input;
    expected.replace_extension(".expected.xml");
    error.replace_extension(".error");
    args.replace_extension(".args");
    if (!fs::exists(expected) && !fs::exists(error)) continue;  // a file the cases include
    result.ported += 1;
    description::LoadOptions options = builtin();
    if (fs::exists(args)) options.xacro_args = words(read(args));
    const std::string name = input.stem().string();
    try {
      const description::XacroExpansion out = description::expand_xacro_builtin(input.string(), read(input), options);
      if (!fs::exists(expected)) {
        result.failed.push_back(name + ": expanded, expected an error");
        continue;
      }
      tinyxml2::XMLDocument x, y;
      x.Parse(out.text.c_str());
      const std::string want = read(expected);
      y.Parse(want.c_str());
      std::string why;
      if (x.Error() || y.Error() || !x.RootElement() || !y.RootElement()) why = "unreadable XML";
      else if (same_tree(x.RootElement(), y.RootElement(), why)) result.passed += 1, why.clear();
      else why = "differs: " + why;
      if (!why.empty()) result.failed.push_back(name + ": " + why);
    } catch (const DescriptionError& e) {
      const std::string message = e.what();
      if (fs::exists(error)) result.passed += 1, result.refusals.push_back(name + " (xacro refuses it too): " + message);
      else if (message.find("is outside the xacro subset") != std::string::npos)
        result.refused += 1, result.refusals.push_back(name + ": " + message);
      else result.failed.push_back(name + ": " + message);
    }
  }
  return result;
}

}  // namespace

TEST_CASE("xacro: the xacro project's test cases expand as xacro expands them, or are refused by name") {
  const CaseResult r = run_cases();
  MESSAGE("xacro test cases: ", r.ported, " ported, ", r.passed, " pass, ", r.refused, " refused by name (outside the subset)");
  for (const std::string& f : r.failed) MESSAGE(f);
  if (std::getenv("EOMGEN_LIST_XACRO_REFUSALS"))
    for (const std::string& f : r.refusals) MESSAGE(f);
  CHECK(r.ported >= 150);
  CHECK(r.failed.empty());
  CHECK(r.passed + r.refused == r.ported);
}

// test_xacro.py's test_pr2: the PR2 as xacro's tests keep it, against the expansion they keep.
TEST_CASE("xacro: the PR2 of xacro's tests expands to the URDF xacro gave (comments aside)") {
  const fs::path dir = fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "xacro" / "pr2";
  description::LoadOptions options = builtin();
  options.package_paths = {"xacro=" + dir.string()};
  const fs::path input = dir / "test" / "robots" / "pr2" / "pr2.urdf.xacro";
  const description::XacroExpansion out = description::expand_xacro_builtin(input.string(), read(input), options);
  tinyxml2::XMLDocument x, y;
  x.Parse(out.text.c_str());
  y.LoadFile((dir / "test" / "robots" / "pr2" / "pr2_1.11.4.xml").c_str());
  REQUIRE(x.RootElement() != nullptr);
  REQUIRE(y.RootElement() != nullptr);
  std::string why;
  CHECK_MESSAGE(same_tree(x.RootElement(), y.RootElement(), why, false), why);
  const model::Model m = description::load(input.string(), options);
  CHECK(m.nv() == 39);  // 45 moving joints, 6 of them mimic joints
}

namespace {

fs::path vendor_dir(const std::string& package) { return fs::path(EOMGEN_SOURCE_DIR) / "robots" / "xacro" / package; }

/// A vendor's description as its launch file expands it (the arguments it passes), by the built-in expander.
model::Model load_vendor(const std::string& package, const std::string& file, const std::vector<std::string>& args,
                         const std::optional<std::string>& tip = std::nullopt) {
  description::LoadOptions options = builtin();
  options.package_paths = {package + "=" + vendor_dir(package).string()};
  options.xacro_args = args;
  options.tip = tip;
  return description::load((vendor_dir(package) / file).string(), options);
}

}  // namespace

TEST_CASE("xacro: FR3, UR5e and Gen3 expand from their vendors' xacro, load and verify against the runtime") {
  struct Robot {
    std::string package, file;
    std::vector<std::string> args;
    int dof;
  };
  const std::vector<Robot> robots = {
      {"franka_description", "robots/fr3/fr3.urdf.xacro", {"hand:=false"}, 7},
      {"ur_description", "urdf/ur.urdf.xacro", {"name:=ur", "ur_type:=ur5e"}, 6},
      {"kortex_description", "robots/gen3.xacro", {"dof:=7"}, 7},
  };
  for (const Robot& r : robots) {
    CAPTURE(r.file);
    const model::Model m = load_vendor(r.package, r.file, r.args);
    CHECK(m.format == "xacro, expanded by eomgen's built-in expander; URDF read by urdfdom");
    CHECK(m.nv() == r.dof);
    symbolic::VerifyOptions options;
    options.closed_form = symbolic::VerifyOptions::ClosedForm::never;
    const symbolic::VerifyResult result = symbolic::verify(m, 2, options);
    CHECK_MESSAGE(result.passed(), result.text(m.name));
  }
}

TEST_CASE("xacro: $(find PKG) without options finds the package the file lies in, as its repository is cloned") {
  description::LoadOptions options = builtin();
  options.xacro_args = {"name:=ur", "ur_type:=ur5e"};
  const model::Model found = description::load((vendor_dir("ur_description") / "urdf/ur.urdf.xacro").string(), options);
  const model::Model given = load_vendor("ur_description", "urdf/ur.urdf.xacro", {"name:=ur", "ur_type:=ur5e"});
  REQUIRE(found.nv() == 6);
  CHECK(emit::write_yaml(found) == emit::write_yaml(given));
  // Outside any folder of that name it is still an error that says what to give.
  eomgen::testing::Scratch scratch;
  const std::string path = scratch.write("lost.urdf.xacro",
                                         "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"r\">\n"
                                         "  <xacro:include filename=\"$(find eomgen_no_such_package)/x.xacro\"/>\n</robot>\n");
  std::string message;
  try {
    description::load(path, builtin());
  } catch (const DescriptionError& e) {
    message = e.what();
  }
  CHECK(message.find(path + ":2:3: ") == 0);
  CHECK(message.find("no package 'eomgen_no_such_package' found (give --package-path eomgen_no_such_package=DIR") != std::string::npos);
}

// The published URDF carries a gripper (merged into the last link's body) and older limits of
// joints 2, 4 and 6; up to the sixth joint's link the two robots are the same.
TEST_CASE("xacro: Gen3 from ros2_kortex's xacro is the Gen3 of the URDF it publishes (same joints, masses, dynamics)") {
  const std::string tip = "gen3_spherical_wrist_2_link";
  const model::Model x = load_vendor("kortex_description", "robots/gen3.xacro", {"dof:=7", "prefix:=gen3_"}, tip);
  description::LoadOptions options;
  options.tip = tip;
  const model::Model u = description::load(testing::urdf_path("gen3_robotiq_2f_85"), options);
  REQUIRE(x.nv() == 6);
  REQUIRE(x.nv() == u.nv());
  for (int k = 0; k < x.nv(); ++k) {
    CHECK(x.joints[k].name.raw() == u.joints[k].name.raw());
    const auto mass = [](const model::Joint& j) {
      GiNaC::ex total = 0;
      for (const model::Body& b : j.bodies()) total += b.mass;
      return GiNaC::ex_to<GiNaC::numeric>(total.evalf()).to_double();
    };
    CHECK(mass(x.joints[k]) == mass(u.joints[k]));
  }
  const Model<double> a = model::to_runtime(x), b = model::to_runtime(u);
  Data<double> da(a), db(b);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-2, 2);
  // tau = M qdd + h at 1,000 random states: M and h both, with qdd random.
  double worst = 0;
  for (int sample = 0; sample < 1000; ++sample) {
    Eigen::VectorXd q(a.dof()), qd(a.dof()), qdd(a.dof());
    for (int k = 0; k < a.dof(); ++k) q[k] = uniform(random), qd[k] = uniform(random), qdd[k] = uniform(random);
    const Eigen::VectorXd tau_a = rnea(a, da, q, qd, qdd), tau_b = rnea(b, db, q, qd, qdd);
    worst = std::max(worst, (tau_a - tau_b).norm() / (1 + tau_b.norm()));
  }
  CHECK(worst <= 1e-12);
}

TEST_CASE("xacro: ROS's xacro program, when on PATH, expands the file (run without a shell, its errors and hangs caught)") {
  const testing::Scratch scratch;
  const std::string robot = scratch.write("r.urdf.xacro", "<robot name=\"r\" xmlns:xacro=\"http://ros.org/wiki/xacro\"><xacro:property name=\"a\" value=\"1\"/></robot>");
  // A stand-in for xacro: the robot it writes is named after its arguments, seen as one word each.
  fs::create_directory(scratch.dir / "bin");
  const std::string fake = scratch.write("bin/xacro",
                                         "#!/bin/sh\n"
                                         "[ \"$#\" = 2 ] || { echo \"expected 2 arguments, found $#\" >&2; exit 4; }\n"
                                         "case \"$2\" in fail*) echo \"xacro: boom\" >&2; exit 3;; hang*) sleep 30;; esac\n"
                                         "axis='0 0 1'; [ \"$2\" = zero_axis ] && axis='0 0 0'\n"
                                         "echo \"<robot name='$2'><link name='a'/><link name='b'><inertial><mass value='1'/>"
                                         "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
                                         "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='$axis'/>"
                                         "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>\"\n");
  REQUIRE(::chmod(fake.c_str(), 0755) == 0);
  const std::string path_was = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", ((scratch.dir / "bin").string() + ":" + path_was).c_str(), 1);
  struct Restore {
    std::string path;
    ~Restore() { ::setenv("PATH", path.c_str(), 1); }
  } restore{path_was};
  CHECK(description::find_xacro_program() == fake);

  description::LoadOptions options;
  options.xacro_args = {"name_with;semicolon$(x)"};
  const model::Model m = description::load(robot, options);
  CHECK(m.name == "name_with_semicolon_x");  // the argument arrived whole, its name made an identifier
  CHECK(m.format == "xacro, expanded by ROS's xacro (" + fake + "); URDF read by urdfdom");

  options.xacro_args = {"fail"};
  try {
    description::load(robot, options);
    FAIL("expected an error");
  } catch (const DescriptionError& e) {
    CHECK(std::string(e.what()).find("failed (exit status 3): xacro: boom") != std::string::npos);
  }
  // Its output keeps no source positions: an error in it is placed in "the expansion of" the file.
  options.xacro_args = {"zero_axis"};
  const std::string expansion_at = "the expansion of " + robot + ":1";
  CHECK_THROWS_WITH_AS(description::load(robot, options), doctest::Contains(expansion_at.c_str()), DescriptionError);
  options.xacro_args = {"hang"};
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH_AS(description::run_xacro_program(fake, robot, options, 0.3), doctest::Contains("did not finish within 0.3 s"),
                       DescriptionError);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
  options.xacro = "builtin";  // the built-in expander even so
  options.xacro_args.clear();
  CHECK_THROWS_WITH_AS(description::load(robot, options), doctest::Contains("No link elements"), DescriptionError);
}

TEST_CASE("xacro: errors in the URDF point at the xacro source; a hostile file is refused, never hangs") {
  const testing::Scratch scratch;
  const std::string xmlns = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><xacro:property name=\"x\" value=\"0\"/>\n";
  const auto error_of = [&](const std::string& name, const std::string& body) {
    const std::string path = scratch.write(name, xmlns + body + "</robot>\n");
    try {
      description::load(path, builtin());
    } catch (const DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A zero axis in a joint a macro writes: the message names the macro's file and the joint's line there.
  scratch.write("arm.xacro",
                "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
                "<xacro:macro name=\"arm\" params=\"axis\">\n"
                "  <link name=\"a\"/><link name=\"b\"/>\n"
                "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"${axis}\"/>\n"
                "  <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
                "</xacro:macro></robot>\n");
  const std::string axis = error_of("axis.urdf.xacro", "<xacro:include filename=\"arm.xacro\"/><xacro:arm axis=\"0 0 0\"/>\n");
  CHECK(axis.find((scratch.dir / "arm.xacro").string() + ":4:3: joint[j].axis") == 0);

  CHECK(error_of("self.urdf.xacro", "<xacro:include filename=\"self.urdf.xacro\"/>").find("includes nested at most 32 deep") != std::string::npos);
  CHECK(error_of("loop.urdf.xacro", "<xacro:macro name=\"m\"><xacro:m/></xacro:macro><xacro:m/>").find("macro calls nested at most 100 deep") !=
        std::string::npos);
  // Each call calls itself twice: 2^60 calls, unless the bound on steps stops it.
  CHECK(error_of("fork.urdf.xacro",
                 "<xacro:macro name=\"m\" params=\"n\"><xacro:if value=\"${n &lt; 60}\"><xacro:m n=\"${n+1}\"/><xacro:m n=\"${n+1}\"/>"
                 "</xacro:if></xacro:macro><xacro:m n=\"0\"/>")
            .find("steps, found more") != std::string::npos);
  CHECK(error_of("cycle.urdf.xacro", "<xacro:property name=\"a\" value=\"${b}\"/><xacro:property name=\"b\" value=\"${a+1}\"/><link name=\"${a}\"/>")
            .find("'a' is defined in terms of itself: a -> b -> a") != std::string::npos);
  CHECK(error_of("big.urdf.xacro", "<link name=\"${'x' * 1000000000}\"/>").find("at most 16 MiB") != std::string::npos);
  CHECK(error_of("pow.urdf.xacro", "<link name=\"${9 ** 99}\"/>").find("beyond 64 bits") != std::string::npos);
  CHECK(error_of("import.urdf.xacro", "<link name=\"${__import__('os').system('true')}\"/>").find("'__import__'") != std::string::npos);
  CHECK(error_of("dunder.urdf.xacro", "<link name=\"${''.__class__}\"/>").find("'__class__'") != std::string::npos);
  CHECK(error_of("lambda.urdf.xacro", "<link name=\"${(lambda: 1)()}\"/>").find("lambda is outside the xacro subset") != std::string::npos);
  const std::string unknown = error_of("unknown.urdf.xacro", "<xacro:foo/>");
  CHECK(unknown.find("unknown.urdf.xacro:2:1: <xacro:foo>: no macro named 'foo'") != std::string::npos);
  std::string laughs = "l0: &l0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int k = 1; k < 9; ++k) {
    laughs += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int j = 0; j < 10; ++j) laughs += (j ? ", *l" : "*l") + std::to_string(k - 1);
    laughs += "]\n";
  }
  scratch.write("laughs.yaml", laughs);  // 10^9 numbers through aliases of aliases
  CHECK(error_of("laughs.urdf.xacro", "<link name=\"${len(xacro.load_yaml('laughs.yaml'))}\"/>").find("steps, found more") !=
        std::string::npos);
  CHECK(error_of("if.urdf.xacro", "<xacro:if value=\"maybe\"/>").find("expected a boolean (true, false, 1, 0), found 'maybe'") != std::string::npos);
}
