// `eomgen check`: the notes' examples answered by hand (tests/data/check/*_right.txt, partly in
// other trigonometric forms than print's) are equal; the usual mistakes (a parallel-axis term
// missing, a sign lost, a gravity term forgotten: *_mistakes.txt) are not, with the term named;
// C's non-uniqueness; bad answers (an unknown name, a syntax error, a symbol the robot lacks), all
// at their line and column in one run; and the command line's exit statuses 0, 1 and 2.
#include <doctest/doctest.h>

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "emit/check.hpp"
#include "error.hpp"
#include "support/robot_files.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using eomgen::testing::read_text;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) { return (fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "check" / name).string(); }

emit::CheckResult check_file(const std::string& robot, const std::string& file, bool ascii = true) {
  return emit::check(load_robot(robot), {emit::read_answer_file(data(file))}, {ascii});
}

emit::CheckResult check_exprs(const std::string& robot, const std::vector<std::string>& exprs, bool ascii = true) {
  std::vector<emit::AnswerInput> inputs;
  for (std::size_t k = 0; k < exprs.size(); ++k) inputs.push_back({"--expr " + std::to_string(k + 1), exprs[k], true});
  return emit::check(load_robot(robot), inputs, {ascii});
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// The lines of the report under answer `name` ("  NAME: ..." and its indented lines, the
/// indentation removed), the first its verdict.
std::vector<std::string> block(const std::string& report, const std::string& name) {
  std::vector<std::string> out;
  bool in = false;
  for (const std::string& line : lines_of(report)) {
    if (line.rfind("  " + name + ": ", 0) == 0) {
      in = true;
      out.push_back(line.substr(2 + name.size() + 2));
      continue;
    }
    if (in && line.rfind("    ", 0) == 0) out.push_back(line.substr(4));
    else if (in) break;
  }
  return out;
}

/// The terms the report names for `name`: its "missing: ", "extra: ", "wrong sign: " and
/// "wrong coefficient: " lines.
std::set<std::string> findings(const std::string& report, const std::string& name) {
  std::set<std::string> out;
  for (const std::string& line : block(report, name))
    for (const char* kind : {"missing: ", "extra: ", "wrong sign: ", "wrong coefficient: "})
      if (line.rfind(kind, 0) == 0) out.insert(line);
  return out;
}

/// The values of "yours" and "eomgen's" on the report's "  yours Y, eomgen's E" line of `name`,
/// under its "at STATE:" line.
std::pair<double, double> values_at_state(const std::string& report, const std::string& name) {
  const std::vector<std::string> lines = block(report, name);
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
    if (lines[k].rfind("at ", 0) != 0 || lines[k].back() != ':') continue;
    const std::string& line = lines[k + 1];
    const std::size_t theirs = line.rfind(", eomgen's ");
    REQUIRE(line.rfind("  yours ", 0) == 0);
    REQUIRE(theirs != std::string::npos);
    return {std::stod(line.substr(8, theirs - 8)), std::stod(line.substr(theirs + 11))};
  }
  FAIL("no state line for " << name << " in\n" << report);
  return {0, 0};
}

using eomgen::testing::contains;

}  // namespace

TEST_CASE("check: the notes' examples answered by hand are equal, in other trigonometric forms too") {
  struct Case {
    const char* robot;
    const char* file;
    int answers;
  };
  for (const Case& c : {Case{"example1_1dof", "example1_right.txt", 7}, Case{"planar_2r", "example2_right.txt", 16},
                        Case{"planar_rp", "example3_right.txt", 16}, Case{"cartesian_ppp", "example4_right.txt", 20},
                        Case{"compound_body", "compound_body_right.txt", 3}}) {
    CAPTURE(c.file);
    const emit::CheckResult r = check_file(c.robot, c.file);
    INFO(r.text);
    CHECK(r.answers == c.answers);
    CHECK(r.differing == 0);
    CHECK(r.all_equal());
    CHECK(!contains(r.text, "differs"));
    CHECK(contains(r.text, "all " + std::to_string(c.answers) + " equal"));
  }
}

TEST_CASE("check: Example 2's mistakes name the missing term, the lost sign and the forgotten gravity term") {
  const emit::CheckResult r = check_file("planar_2r", "example2_mistakes.txt");
  INFO(r.text);
  CHECK(r.answers == 3);
  CHECK(r.differing == 3);
  // M11 = m1 L1^2 + m2 (L1^2 + 2 L1 L2 cos th2 + L2^2): the student's lacks m2 L1^2.
  CHECK(block(r.text, "M11").front() == "differs");
  CHECK(findings(r.text, "M11") == std::set<std::string>{"missing: m2*L1^2"});
  CHECK(block(r.text, "M11")[1] == "yours - eomgen's = -m2*L1^2");
  // c1 = -m2 L1 L2 sin th2 (2 thd1 thd2 + thd2^2): both terms with the opposite sign.
  CHECK(findings(r.text, "c1") ==
        std::set<std::string>{"wrong sign: -2*m2*L1*L2*thetad1*thetad2*sin(theta2) (yours 2*m2*L1*L2*thetad1*thetad2*sin(theta2))",
                              "wrong sign: -m2*L1*L2*thetad2^2*sin(theta2) (yours m2*L1*L2*thetad2^2*sin(theta2))"});
  // g1 lacks m2 g L2 cos(th1 + th2), the weight of m2 on joint 1's lever.
  CHECK(findings(r.text, "g1") == std::set<std::string>{"missing: m2*L2*g*cos(theta1 + theta2)"});
  // At the state shown the two differ by that term's value, m2 L2 g cos(th1 + th2) at the
  // defaults (m2 = L2 = 1, g = 9.81) and the state's th1 = 0.3, th2 = 0.7.
  CHECK(contains(r.text, "theta1 = 0.3, theta2 = 0.7, thetad1 = 0.5, thetad2 = -0.8, thetadd1 = 1.2, thetadd2 = -0.7:\n"));
  const auto [yours, eomgens] = values_at_state(r.text, "g1");
  CHECK(eomgens - yours == doctest::Approx(9.81 * std::cos(1.0)).epsilon(1e-8));
  CHECK(yours == doctest::Approx(2 * 9.81 * std::cos(0.3)).epsilon(1e-8));
  CHECK(contains(r.text, "0 equal, 3 differ: M11, c1, g1"));
}

TEST_CASE("check: Examples 1, 3, 4 and the compound body, each mistake with its term") {
  SUBCASE("Example 1: the offset l1 of m2 forgotten, a sign in the cross term, m2's height") {
    const emit::CheckResult r = check_file("example1_1dof", "example1_mistakes.txt");
    INFO(r.text);
    CHECK(r.differing == 3);
    // m2 is l1 + l2 cos(phi) from the axis, not l2 cos(phi): m2 (l1^2 + 2 l1 l2 cos(phi)) missing.
    CHECK(findings(r.text, "M11") == std::set<std::string>{"missing: m2*l1^2", "missing: 2*m2*l1*l2*cos(phi)"});
    CHECK(findings(r.text, "tau1") ==
          std::set<std::string>{"wrong sign: 2*m2*l1*l2*thetadd*cos(phi) (yours -2*m2*l1*l2*thetadd*cos(phi))"});
    CHECK(findings(r.text, "P") == std::set<std::string>{"missing: m2*l2*g*sin(phi)"});
  }
  SUBCASE("Example 3: the slider's m2 d2^2, the Coriolis sign, the slider's weight") {
    const emit::CheckResult r = check_file("planar_rp", "example3_mistakes.txt");
    INFO(r.text);
    CHECK(r.differing == 3);
    CHECK(findings(r.text, "M11") == std::set<std::string>{"missing: m2*d2^2"});
    CHECK(findings(r.text, "c1") == std::set<std::string>{"wrong sign: 2*m2*d2*thetad1*dd2 (yours -2*m2*d2*thetad1*dd2)"});
    CHECK(findings(r.text, "g1") == std::set<std::string>{"missing: m2*d2*g*cos(theta1)"});
  }
  SUBCASE("Example 4: the mass carried, gravity's sign, the weight in tau1") {
    const emit::CheckResult r = check_file("cartesian_ppp", "example4_mistakes.txt");
    INFO(r.text);
    CHECK(r.differing == 3);
    CHECK(findings(r.text, "M22") == std::set<std::string>{"missing: m3"});
    CHECK(findings(r.text, "g1") ==
          std::set<std::string>{"wrong sign: m1*g (yours -m1*g)", "wrong sign: m2*g (yours -m2*g)", "wrong sign: m3*g (yours -m3*g)"});
    CHECK(findings(r.text, "tau1") == std::set<std::string>{"missing: m1*g", "missing: m2*g", "missing: m3*g"});
  }
  SUBCASE("the compound body: Steiner's term m_prism (r + lx/2)^2 forgotten") {
    const emit::CheckResult r = check_file("compound_body", "compound_body_mistakes.txt");
    INFO(r.text);
    CHECK(r.differing == 1);
    // m_prism (r + lx/2)^2 = m_prism r^2 + m_prism r lx + 1/4 m_prism lx^2 is missing.
    // The box's own 1/12 m_prism lx^2 is there: that term's coefficient is 1/12 where it is 1/12 + 1/4.
    CHECK(findings(r.text, "M11") == std::set<std::string>{"missing: m_prism*r^2", "missing: m_prism*r*lx",
                                                           "wrong coefficient: 1/3*m_prism*lx^2 (yours 1/12*m_prism*lx^2)"});
  }
}

TEST_CASE("check: extra terms and wrong coefficients; Unicode as print writes it") {
  const emit::CheckResult r = check_exprs("planar_2r", {"M22 = m2*L2^2 + m1*L1^2", "M12 = 2*m2*L1*L2*cos(theta2) + m2*L2^2"});
  INFO(r.text);
  CHECK(findings(r.text, "M22") == std::set<std::string>{"extra: m1*L1^2"});
  CHECK(findings(r.text, "M12") ==
        std::set<std::string>{"wrong coefficient: m2*L1*L2*cos(theta2) (yours 2*m2*L1*L2*cos(theta2))"});
  CHECK(contains(r.text, "planar_2r: 2 answers (--expr) against eomgen's closed form"));
  // print's own spelling of the symbols is read, and the report is in print's Unicode.
  const emit::CheckResult u = check_exprs("planar_2r", {"g2 = m₂*L₂*g*cos(θ₁ + θ₂)", "c2 = m₂*L₁*L₂*θ̇₁^2"}, false);
  INFO(u.text);
  CHECK(block(u.text, "g2") == std::vector<std::string>{"equal"});
  CHECK(contains(u.text, "missing: m₂ L₁ L₂ θ̇₁² sin(θ₂)"));
  CHECK(contains(u.text, "extra: m₂ L₁ L₂ θ̇₁²"));
  // Decimals are the numbers they say: 0.5 is 1/2 exactly.
  CHECK(check_exprs("planar_2r", {"K = 0.5*m1*L1^2*thetad1^2 + 0.5*m2*(L1^2*thetad1^2 + 2*L1*L2*cos(theta2)*thetad1*(thetad1 + "
                                  "thetad2) + L2^2*(thetad1 + thetad2)^2)"})
            .all_equal());
}

TEST_CASE("check: C is not unique; a C that gives C qd = c is said to be so") {
  // C11 = -2 m2 L1 L2 thd2 sin th2, C12 = -m2 L1 L2 thd2 sin th2: C qd's first row is
  // -m2 L1 L2 sin th2 (2 thd1 thd2 + thd2^2) = c1, though neither entry is the Christoffel one
  // (C11 = -m2 L1 L2 thd2 sin th2, C12 = -m2 L1 L2 sin th2 (thd1 + thd2)).
  const emit::CheckResult r = check_exprs(
      "planar_2r", {"C11 = -2*m2*L1*L2*thetad2*sin(theta2)", "C12 = -m2*L1*L2*thetad2*sin(theta2)"});
  INFO(r.text);
  CHECK(r.differing == 2);
  for (const char* name : {"C11", "C12"})
    CHECK(block(r.text, name).at(1) ==
          "not the Christoffel C, but C thetad = c holds (row 1): C is not unique; eomgen's is the Christoffel form");
  // A row that does not give c is said not to.
  const emit::CheckResult wrong = check_exprs("planar_2r", {"C21 = 0", "C22 = 0"});
  INFO(wrong.text);
  CHECK(block(wrong.text, "C21").at(1) == "and C thetad = c does not hold for row 2");
  // Half a row cannot tell.
  const emit::CheckResult half = check_exprs("planar_2r", {"C11 = 0"});
  CHECK(contains(half.text, "C thetad = c not checked: give every entry of row 1 of C"));
}

TEST_CASE("check: bad answers are every one reported at its line and column, before any comparison") {
  const model::Model robot = load_robot("planar_2r");
  const std::string path = data("bad_answers.txt");
  try {
    emit::check(robot, {emit::read_answer_file(path)});
    FAIL("bad answers were accepted");
  } catch (const DescriptionError& e) {
    const std::string first = e.what();
    INFO(first);
    CHECK(first ==
          path + ":2:1: M31: expected one of M11, M12, M21, M22, C11, C12, C21, C22, c1, c2, g1, g2, tau1, tau2, K, P "
                 "(planar_2r has 2 joints), found 'M31' (and 4 more errors, below)");
    REQUIRE(e.details().size() == 4);
    // Line 4 ends after its '+': column 34, one past the last character.
    CHECK(e.details()[0] == path + ":4:34: error: g1: expected a number, a symbol or '(', found the end of the expression");
    // Line 5: thd1 at column 15; theta1 is not near (no d), thetad1 and thetadd1 are.
    CHECK(contains(e.details()[1], path + ":5:15: error: c2: expected a symbol of planar_2r (m1, m2, L1, L2, g, theta1, theta2, "
                                          "thetad1, thetad2, thetadd1, thetadd2, pi), found 'thd1' (did you mean 'thetad1' or "
                                          "'thetadd1'?)"));
    CHECK(e.details()[2] == path + ":6:1: error: expected NAME = expression, found 'this line has no equals sign'");
    CHECK(e.details()[3] == path + ":7:1: error: M22: given twice (first at " + path + ":3:1)");
  }
  // A symbol with print's abbreviation is pointed at the names print uses.
  try {
    emit::check(robot, {{"--expr 1", "g2 = m2*g*L2*cos(th1 + th2)", true}});
    FAIL("th1 was accepted");
  } catch (const DescriptionError& e) {
    CHECK(std::string(e.what()).rfind("--expr 1:1:18: g2: expected a symbol of planar_2r", 0) == 0);
    CHECK(contains(e.what(), "found 'th1' (did you mean 'theta1', 'thetad1' or 'thetadd1'?)"));
    REQUIRE(e.details().size() == 1);
    CHECK(contains(e.details()[0], "--expr 1:1:24: error: g2: expected a symbol of planar_2r"));
  }
  // An answer is written out, not by another's name.
  try {
    emit::check(robot, {{"--expr 1", "P = M11", true}});
    FAIL("M11 as a symbol was accepted");
  } catch (const DescriptionError& e) {
    CHECK(contains(e.what(), "found 'M11' (an answer cannot use another's name: write its expression)"));
  }
  // Juxtaposition and superscripts, as print's Unicode shows products and powers, are not the syntax.
  for (const auto& entry :
       {std::pair{"M22 = m2 L2^2", "--expr 1:1:10: M22: expected an operator (+, -, *, /, ^) or the end, found 'L2'"},
        std::pair{"M22 = m2*L2²", "--expr 1:1:12: M22: expected a number, a symbol, an operator (+, -, *, /, ^) or "
                                  "parentheses, found '²' (a power is written ^2)"},
        std::pair{"M22 = (m2*L2^2", "--expr 1:1:15: M22: expected ')', found the end of the expression"},
        std::pair{"M22 =", "--expr 1:1:6: M22: expected an expression after '=', found nothing"},
        std::pair{"M33 = m2", "--expr 1:1:1: M33: expected one of M11, M12, M21, M22, C11, C12, C21, C22, c1, c2, g1, g2, "
                              "tau1, tau2, K, P (planar_2r has 2 joints), found 'M33'"},
        std::pair{"m11 = m2", "--expr 1:1:1: m11: expected one of M11, M12, M21, M22, C11, C12, C21, C22, c1, c2, g1, g2, "
                              "tau1, tau2, K, P (planar_2r has 2 joints), found 'm11' (did you mean 'M11'?)"}}) {
    // Not a structured binding: CAPTURE's lambda may not name one in C++17 (clang refuses).
    const std::string text = entry.first, message = entry.second;
    CAPTURE(text);
    try {
      emit::check(robot, {{"--expr 1", text, true}});
      FAIL("accepted");
    } catch (const DescriptionError& e) {
      CHECK(std::string(e.what()) == message);
    }
  }
}

TEST_CASE("check: names of more than nine joints are row_column") {
  const model::Model twelve = load_robot("chain12");
  const std::vector<std::string> names = emit::answer_names(twelve);
  CHECK(std::find(names.begin(), names.end(), "M1_10") != names.end());
  CHECK(std::find(names.begin(), names.end(), "M110") == names.end());
  try {
    emit::check(twelve, {{"--expr 1", "M110 = 0", true}});
    FAIL("M110 was accepted");
  } catch (const DescriptionError& e) {
    CHECK(contains(e.what(), "(above 9 joints, write row and column apart: M1_10)"));
  }
}

#ifdef EOMGEN_CLI
namespace {

struct Run {
  int status;
  std::string out, err;
};

/// eomgen with `args`, from the source directory, its stdout and stderr captured.
Run eomgen_cli(const std::string& args) {
  char name[] = "/tmp/eomgen_check_test_XXXXXX";
  REQUIRE(::mkdtemp(name) != nullptr);
  const fs::path dir = name;
  const std::string out = (dir / "out").string(), err = (dir / "err").string();
  const int status = eomgen::testing::run("cd '" EOMGEN_SOURCE_DIR "' && '" EOMGEN_CLI "' " + args + " >'" + out + "' 2>'" + err + "'");
  Run r{status, read_text(out), read_text(err)};
  fs::remove_all(dir);
  return r;
}

}  // namespace

TEST_CASE("check: the command line's statuses: 0 all equal, 1 one differs, 2 bad input with nothing on stdout") {
  Run r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/example2_right.txt");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(contains(r.out, "planar_2r: 16 answers (tests/data/check/example2_right.txt) against eomgen's closed form"));
  CHECK(contains(r.out, "  M11: equal"));
  CHECK(contains(r.out, "all 16 equal"));

  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/example2_mistakes.txt");
  CHECK(r.status == 1);
  CHECK(contains(r.out, "    missing: m₂ L₁²"));
  CHECK(contains(r.out, "    missing: m₂ L₂ g cos(θ₁ + θ₂)"));
  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/example2_mistakes.txt --ascii");
  CHECK(contains(r.out, "    missing: m2*L1^2"));

  // --expr alone, and beside the file.
  r = eomgen_cli("check robots/planar_2r.yaml --expr 'M22 = m2*L2^2' --expr 'g2 = m2*g*L2*cos(theta1 + theta2)'");
  CHECK(r.status == 0);
  CHECK(contains(r.out, "all 2 equal"));
  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/example2_mistakes.txt --expr 'M22 = m2*L2^2'");
  CHECK(r.status == 1);
  CHECK(contains(r.out, "4 answers (tests/data/check/example2_mistakes.txt, --expr)"));
  CHECK(contains(r.out, "1 equal, 3 differ: M11, c1, g1\n"));
  // A name the file gives already, given again by --expr.
  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/example2_right.txt --expr 'g1 = 0'");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "--expr 1:1:1: g1: given twice (first at tests/data/check/example2_right.txt:12:1)\n");

  // Bad input: status 2, every problem on stderr, nothing on stdout.
  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/bad_answers.txt");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("tests/data/check/bad_answers.txt:2:1: M31: expected one of M11, M12, M21, M22,", 0) == 0);
  CHECK(contains(r.err, "(and 4 more errors, below)\n"));
  CHECK(contains(r.err, "\ntests/data/check/bad_answers.txt:5:15: error: c2: expected a symbol of planar_2r"));
  CHECK(contains(r.err, "did you mean 'thetad1' or 'thetadd1'?"));
  // A bad --expr beside a good file: nothing on stdout either.
  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/example2_right.txt --expr 'M31 = 0'");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(contains(r.err, "--expr 1:1:1: M31: expected one of"));
  // Neither a file nor --expr; a file that is not there.
  r = eomgen_cli("check robots/planar_2r.yaml");
  CHECK(r.status == 2);
  CHECK(contains(r.err, "expected an ANSWERS file or --expr 'NAME = expression', found neither"));
  r = eomgen_cli("check robots/planar_2r.yaml tests/data/check/no_such_file.txt");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(contains(r.err, "tests/data/check/no_such_file.txt: cannot open the file"));
}

TEST_CASE("check: what the answers hold is escaped on the terminal") {
  // A name is one of the names, a symbol one of the robot's, or the answers are refused; the
  // file's name is printed through escape::terminal.
  char name[] = "/tmp/eomgen_check_escape_XXXXXX";
  REQUIRE(::mkdtemp(name) != nullptr);
  const fs::path dir = name;
  const fs::path file = dir / "a\x1b[31mred.txt";
  { std::ofstream(file) << "M22 = m2*L2^2\n"; }
  const Run r = eomgen_cli("check robots/planar_2r.yaml '" + file.string() + "'");
  fs::remove_all(dir);
  CHECK(r.status == 0);
  CHECK(!contains(r.out, "\x1b"));
  CHECK(contains(r.out, "\\x1b[31mred.txt"));
}
#endif
