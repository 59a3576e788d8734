// `eomgen print`: the grouping pass (equal to the engine's expressions, the notes' 2R text), the
// stable printer (the same bytes on every run and for the same robot parsed twice), the golden
// files of the 2R (tests/data/planar_2r.{txt,tex,json}; EOMGEN_UPDATE_GOLDEN=1 rewrites them), the
// JSON read back by GiNaC's parser, and the command line's errors.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "description/load.hpp"
#include "description/yaml_description.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"
#include "support/symbolic_checks.hpp"
#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"
#include "emit/print.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/trig.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using GiNaC::ex;
namespace fs = std::filesystem;
using eomgen::testing::check_data_golden;

using eomgen::testing::read_text;
using eomgen::testing::run;

namespace {


/// a == b: after expanding, over a common denominator, or in the trigonometric normal form
/// (products to sums: the printed cos(phi)^2 of Example 1 against the engine's cos(2 phi)).
bool same_value(const ex& a, const ex& b) {
  ex d = (a - b).expand();
  if (!d.is_zero()) d = d.normal();
  if (!d.is_zero()) d = eomgen::symbolic::linearize_trig(d, {}).expand().normal();
  return d.is_zero();
}



emit::PrintOptions options(const std::string& format, const std::string& only = "", bool ascii = false) {
  return emit::parse_print_options(format, only, ascii, false);
}

// A minimal JSON reader, enough for the print format: objects, arrays, strings, numbers.
struct Json {
  enum Kind { string, number, array, object } kind = string;
  std::string text;
  double value = 0;
  std::vector<Json> items;
  std::map<std::string, Json> members;
  const Json& operator[](const std::string& key) const {
    REQUIRE(members.count(key) == 1);
    return members.at(key);
  }
};

struct JsonReader {
  const std::string& s;
  size_t i = 0;
  void space() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  std::string string_literal() {
    REQUIRE(s[i] == '"');
    std::string out;
    for (++i; s[i] != '"'; ++i) {
      if (s[i] == '\\') ++i;
      out += s[i];
    }
    ++i;
    return out;
  }
  Json value() {
    space();
    Json j;
    if (s[i] == '"') {
      j.text = string_literal();
    } else if (s[i] == '[') {
      j.kind = Json::array;
      ++i;
      space();
      while (s[i] != ']') {
        j.items.push_back(value());
        space();
        if (s[i] == ',') ++i;
        space();
      }
      ++i;
    } else if (s[i] == '{') {
      j.kind = Json::object;
      ++i;
      space();
      while (s[i] != '}') {
        space();
        const std::string key = string_literal();
        space();
        REQUIRE(s[i] == ':');
        ++i;
        j.members[key] = value();
        space();
        if (s[i] == ',') ++i;
        space();
      }
      ++i;
    } else {
      j.kind = Json::number;
      size_t used = 0;
      j.value = std::stod(s.substr(i), &used);
      i += used;
    }
    return j;
  }
};


}  // namespace

TEST_CASE("print: the 2R equations read as the notes print them (Example 2)") {
  const model::Model m = load_robot("planar_2r");
  const std::string text = emit::print_equations(m, symbolic::derive_closed_form(m), options("text", "M,c,g", true));
  CAPTURE(text);
  CHECK(text.find("M11 = m1*L1^2 + m2*(L1^2 + 2*L1*L2*cos(theta2) + L2^2)\n") != std::string::npos);
  CHECK(text.find("M12 = m2*(L1*L2*cos(theta2) + L2^2)\n") != std::string::npos);
  CHECK(text.find("M22 = m2*L2^2\n") != std::string::npos);
  CHECK(text.find("c1 = -m2*L1*L2*sin(theta2)*(2*thetad1*thetad2 + thetad2^2)\n") != std::string::npos);
  CHECK(text.find("c2 = m2*L1*L2*thetad1^2*sin(theta2)\n") != std::string::npos);
  CHECK(text.find("g1 = (m1 + m2)*L1*g*cos(theta1) + m2*L2*g*cos(theta1 + theta2)\n") != std::string::npos);
  CHECK(text.find("g2 = m2*L2*g*cos(theta1 + theta2)\n") != std::string::npos);
  const std::string unicode = emit::print_equations(m, symbolic::derive_closed_form(m), options("text", "M,c"));
  CHECK(unicode.find("M₁₁ = m₁ L₁² + m₂ (L₁² + 2 L₁ L₂ cos(θ₂) + L₂²)\n") != std::string::npos);
  CHECK(unicode.find("c₁ = -m₂ L₁ L₂ sin(θ₂) (2 θ̇₁ θ̇₂ + θ̇₂²)\n") != std::string::npos);
}

TEST_CASE("print: the grouped form equals the engine's expressions") {
  for (const char* name : {"example1_1dof", "planar_2r", "planar_rp", "cartesian_ppp", "compound_body", "scara"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    const auto eq = symbolic::derive_closed_form(m);
    const emit::GroupedEquations ge = emit::group_equations(m, eq);
    for (int r = 0; r < m.dof(); ++r) {
      for (int k = 0; k < m.dof(); ++k) {
        CHECK(same_value(ge.M(r, k), eq.M(r, k)));
        CHECK(same_value(ge.C(r, k), eq.C(r, k)));
      }
      CHECK(same_value(ge.c(r, 0), eq.c(r, 0)));
      CHECK(same_value(ge.g(r, 0), eq.g(r, 0)));
    }
    CHECK(same_value(ge.K, eq.K));
    CHECK(same_value(ge.P, eq.P));
  }
}

TEST_CASE("print: grouping picks the candidate with the fewest operations") {
  const model::Model m = load_robot("planar_2r");
  const emit::ExpressionPrinter order(m, emit::Style::ginac);
  const auto masses = emit::mass_symbols(m);
  REQUIRE(masses.size() == 2);
  const GiNaC::symbol a("a"), b("b");
  CHECK(emit::operation_count(a * b + a) == 2);
  CHECK(emit::operation_count(-a * b) == 1);
  CHECK(emit::operation_count(GiNaC::cos(a + b)) == 2);
  // m1 cos(a) + m2 cos(a): by mass 5 operations, by trigonometric atom (m1 + m2) cos(a), 3.
  const ex m1 = masses[0], m2 = masses[1];
  const ex grouped = emit::group_for_reading(m1 * GiNaC::cos(a) + m2 * GiNaC::cos(a), masses, order);
  CHECK(emit::operation_count(grouped) == 3);
  CHECK(same_value(grouped, (m1 + m2) * GiNaC::cos(a)));
}

TEST_CASE("print: the same robot always gives the same bytes") {
  for (const char* name : {"planar_2r", "planar_rp", "cartesian_ppp", "scara"}) {
    CAPTURE(name);
    for (const char* format : {"text", "latex", "markdown", "json"}) {
      CAPTURE(format);
      const model::Model first = load_robot(name), second = load_robot(name);  // distinct GiNaC symbols
      const std::string a = emit::print_equations(first, symbolic::derive_closed_form(first), options(format));
      const std::string b = emit::print_equations(first, symbolic::derive_closed_form(first), options(format));
      const std::string c = emit::print_equations(second, symbolic::derive_closed_form(second), options(format));
      CHECK(a == b);
      CHECK(a == c);
    }
  }
}

TEST_CASE("print: golden files of the 2R (text, LaTeX, JSON)") {
  const model::Model m = load_robot("planar_2r");
  const auto eq = symbolic::derive_closed_form(m);
  check_data_golden("planar_2r.txt", emit::print_equations(m, eq, options("text")));
  check_data_golden("planar_2r.tex", emit::print_equations(m, eq, options("latex")));
  check_data_golden("planar_2r.json", emit::print_equations(m, eq, options("json")));
}

TEST_CASE("print: the JSON reads back through GiNaC's parser to the engine's expressions") {
  for (const char* name : {"planar_2r", "planar_rp", "compound_body", "example1_1dof"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    const auto eq = symbolic::derive_closed_form(m);
    const std::string text = emit::print_equations(m, eq, options("json"));
    JsonReader reader{text};
    const Json json = reader.value();
    CHECK(json["name"].text == m.name);
    GiNaC::symtab table;
    for (const auto& p : m.parameters) {
      table[p.name] = p.symbol;
      CHECK(json["parameters"][p.name].value == p.value);  // the shortest decimal reads back exactly
    }
    for (int i = 0; i < m.dof(); ++i) {
      table[eq.q[i].get_name()] = eq.q[i];
      table[eq.qd[i].get_name()] = eq.qd[i];
      table[eq.qdd[i].get_name()] = eq.qdd[i];
      CHECK(json["coordinates"].items[i].text == eq.q[i].get_name());
      CHECK(json["velocities"].items[i].text == eq.qd[i].get_name());
      CHECK(json["accelerations"].items[i].text == eq.qdd[i].get_name());
    }
    GiNaC::parser parse(table, true);  // strict: an unknown name is an error
    const int n = m.dof();
    REQUIRE(json["M"].items.size() == size_t(n));
    for (int r = 0; r < n; ++r) {
      for (int k = 0; k < n; ++k) {
        CHECK(same_value(parse(json["M"].items[r].items[k].text), eq.M(r, k)));
        CHECK(same_value(parse(json["C"].items[r].items[k].text), eq.C(r, k)));
      }
      CHECK(same_value(parse(json["c"].items[r].text), eq.c(r, 0)));
      CHECK(same_value(parse(json["g"].items[r].text), eq.g(r, 0)));
      CHECK(same_value(parse(json["tau"].items[r].text), eq.tau(r, 0) + eq.friction(r, 0)));
      CHECK(same_value(parse(json["friction"].items[r].text), eq.friction(r, 0)));
    }
    CHECK(same_value(parse(json["K"].text), eq.K));
    CHECK(same_value(parse(json["P"].text), eq.P));
  }
}

TEST_CASE("print: options") {
  CHECK_THROWS_AS(options("html"), emit::EmitError);
  CHECK_THROWS_AS(options("text", "M,x"), emit::EmitError);
  CHECK_THROWS_AS(options("text", "M,"), emit::EmitError);
  const auto o = options("json", "tau,M");
  REQUIRE(o.only.size() == 2);
  CHECK(o.only[0] == emit::Quantity::M);  // always printed in the fixed order
  CHECK(o.only[1] == emit::Quantity::tau);
}

#ifdef EOMGEN_CLI
TEST_CASE("print: the command line prints the golden text, and rejects bad flags with one line and status 2") {
  const std::string cli = EOMGEN_CLI;
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml").string();
  auto redirect = [&] { return " > '" + out + "' 2> '" + err + "'"; };
  auto lines = [](const std::string& s) { return std::count(s.begin(), s.end(), '\n'); };

  REQUIRE(run(cli + " print '" + robot + "'" + redirect()) == 0);
  CHECK(read_text(out) == read_text(fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "planar_2r.txt"));
  REQUIRE(run(cli + " print '" + robot + "' --format json" + redirect()) == 0);
  CHECK(read_text(out) == read_text(fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "planar_2r.json"));

  for (const std::string flags : {"--format html", "--only M,q"}) {
    CAPTURE(flags);
    CHECK(run(cli + " print '" + robot + "' " + flags + redirect()) == 2);
    CHECK(lines(read_text(err)) == 1);
    CHECK(read_text(out).empty());
  }
  const std::string ur5 = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "ur5.yaml").string();
  CHECK(run(cli + " print '" + ur5 + "' --structured --closed-form" + redirect()) == 2);
  const std::string message = read_text(err);
  CHECK(lines(message) == 1);
  CHECK(message.find("exclude each other") != std::string::npos);
  CHECK(read_text(out).empty());
}

TEST_CASE("print: the standalone LaTeX of the 2R compiles with pdflatex") {
  // scripts/test.sh installs texlive-latex-base; without pdflatex this test fails, it does not skip.
  REQUIRE(run("command -v pdflatex > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml").string();
  REQUIRE(run(std::string(EOMGEN_CLI) + " print '" + robot + "' --format latex --standalone > '" +
              (dir / "planar_2r.tex").string() + "'") == 0);
  CHECK(run("cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error planar_2r.tex > /dev/null 2>&1") == 0);
  CHECK(fs::exists(dir / "planar_2r.pdf"));
}

namespace {

/// The widest overfull \hbox pdflatex's log reports ("Overfull \hbox (12.3pt too wide)"), 0 if none.
double widest_overfull(const std::string& log_text) {
  std::istringstream log(log_text);
  std::string line;
  double widest = 0;
  while (std::getline(log, line)) {
    const std::string mark = "Overfull \\hbox (";
    if (line.rfind(mark, 0) == 0) widest = std::max(widest, std::atof(line.c_str() + mark.size()));
  }
  return widest;
}

}  // namespace

TEST_CASE("print: LaTeX fits the page, no overfull \\hbox over 1 pt: a 3R, the PUMA 560's closed form, the notes' examples' derivations" *
          eomgen::testing::external_programs_only) {
  // Entries of a few hundred terms are printed one equation per entry, broken over lines, a term
  // too wide for a line broken inside its parentheses; the derivation likewise.
  REQUIRE(run("command -v pdflatex > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"elbow_3r", ""},
      {"puma560", "--closed-form"},
      {"elbow_3r", "--derivation"},
      {"example1_1dof", "--derivation"},
      {"planar_2r", "--derivation"},
      {"planar_rp", "--derivation"},
      {"cartesian_ppp", "--derivation"},
      {"scara", "--derivation"}};
  for (const auto& c : cases) {
    const std::string &name = c.first, &option = c.second;  // not a structured binding: CAPTURE takes it in a lambda
    CAPTURE(name);
    CAPTURE(option);
    const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / (name + ".yaml")).string();
    const std::string stem = name + (option.empty() ? "" : "_" + option.substr(2));
    REQUIRE(run(std::string(EOMGEN_CLI) + " print '" + robot + "' " + option + " --format latex --standalone --quiet > '" +
                (dir / (stem + ".tex")).string() + "'") == 0);
    CHECK(run("cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error " + stem + ".tex > /dev/null 2>&1") == 0);
    CHECK(fs::exists(dir / (stem + ".pdf")));
    CHECK(widest_overfull(read_text(dir / (stem + ".log"))) <= 1);
  }
}
#endif

TEST_CASE("print: a float with an exponent reads 2.527 \\times 10^{-5} in LaTeX and 2.527×10⁻⁵ in Unicode") {
  model::Model m = load_robot("planar_2r");
  const GiNaC::symbol theta2 = m.joints[1].q;
  auto in = [&](emit::Style s, const ex& e) { return emit::ExpressionPrinter(m, s).print(e); };
  using emit::Style;
  const ex small = GiNaC::numeric(2.527e-05), large = GiNaC::numeric(6.02e+23);
  CHECK(in(Style::latex, small) == "2.527 \\times 10^{-5}");
  CHECK(in(Style::unicode, small) == "2.527×10⁻⁵");
  CHECK(in(Style::ascii, small) == "2.527e-05");
  CHECK(in(Style::ginac, small) == "2.527e-05");
  CHECK(in(Style::latex, -small) == "-2.527 \\times 10^{-5}");
  CHECK(in(Style::unicode, -small) == "-2.527×10⁻⁵");
  CHECK(in(Style::latex, large) == "6.02 \\times 10^{23}");
  CHECK(in(Style::unicode, large) == "6.02×10²³");
  CHECK(in(Style::ascii, large) == "6.02e+23");
  // Numbers without an exponent print as before.
  CHECK(in(Style::latex, GiNaC::numeric(0.25)) == "0.25");
  CHECK(in(Style::unicode, GiNaC::numeric(-1.5)) == "-1.5");
  CHECK(in(Style::latex, GiNaC::numeric(1, 2)) == "\\frac{1}{2}");

  // In an expression: a coefficient and a constant term.
  const ex e = small * GiNaC::cos(theta2) - large;
  CHECK(in(Style::latex, e) == "2.527 \\times 10^{-5} \\cos\\theta_{2} - 6.02 \\times 10^{23}");
  CHECK(in(Style::unicode, e) == "2.527×10⁻⁵ cos(θ₂) - 6.02×10²³");
  CHECK(in(Style::ascii, e) == "2.527e-05*cos(theta2) - 6.02e+23");
  // GiNaC's syntax still reads back.
  GiNaC::symtab table;
  table["theta2"] = theta2;
  const ex parsed = GiNaC::parser(table, true)(in(Style::ginac, e));
  const GiNaC::exmap at{{theta2, 0.3}};
  const double want = GiNaC::ex_to<GiNaC::numeric>(e.subs(at).evalf()).to_double();
  // The same numbers evaluated in another order: equal to round-off.
  CHECK(GiNaC::ex_to<GiNaC::numeric>(parsed.subs(at).evalf()).to_double() == doctest::Approx(want).epsilon(1e-14));
  const ex parsed_small = GiNaC::parser(table, true)(in(Style::ginac, small * GiNaC::cos(theta2)));
  CHECK(GiNaC::ex_to<GiNaC::numeric>(parsed_small.subs(at).evalf()).to_double() ==
        doctest::Approx(2.527e-05 * std::cos(0.3)).epsilon(1e-12));

  // A parameter's value in the text printout.
  m.parameters[0].value = 2.527e-05;
  const auto eq = symbolic::derive_closed_form(m);
  CHECK(emit::print_equations(m, eq, options("text")).find("parameters:\n  m₁ = 2.527×10⁻⁵ kg: ") != std::string::npos);
  CHECK(emit::print_equations(m, eq, options("text", "", true)).find("parameters:\n  m1 = 2.527e-05 kg: ") != std::string::npos);

  // A model with such a number in its equations, printed in LaTeX.
  const model::Model tiny = description::parse_yaml(R"(name: tiny
parameters:
  L: {value: 0.5, unit: m}
gravity: [0, 0, 0]
kinematics: frames
joints:
  - name: joint1
    type: revolute
    coordinate: theta
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link1, mass: 2.527e-05, com: [L, 0, 0], inertia: point}
)", "tiny.yaml");
  const std::string latex = emit::print_equations(tiny, symbolic::derive_closed_form(tiny), options("latex", "M"));
  CAPTURE(latex);
  CHECK(latex.find("\\begin{bmatrix}\n  2.527 \\times 10^{-5} L^{2}\n\\end{bmatrix}") != std::string::npos);
  CHECK(latex.find("e-05") == std::string::npos);
}

TEST_CASE("print --structured: the JSON's intermediates, substituted back, give the closed form") {
  for (const std::string name : {"planar_2r", "planar_rp", "example1_1dof", "scara"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    const auto eq = symbolic::derive_closed_form(m);
    emit::PrintOptions o = options("json");
    o.structured = true;
    const std::string text = emit::print_structured(m, o);
    JsonReader reader{text};
    const Json json = reader.value();
    CHECK(json["form"].text == "structured");
    GiNaC::symtab table;
    for (const auto& p : m.parameters) table[p.name] = p.symbol;
    GiNaC::exmap trig;
    for (int i = 0; i < m.dof(); ++i) {
      table[eq.q[i].get_name()] = eq.q[i];
      table[eq.qd[i].get_name()] = eq.qd[i];
      table[eq.qdd[i].get_name()] = eq.qdd[i];
    }
    // The intermediates in order: each defined over earlier ones; s_i and c_i are sin and cos.
    GiNaC::exmap values;
    for (const Json& item : json["intermediates"].items) {
      GiNaC::parser parse(table, true);
      const ex value = parse(item.items[1].text).subs(values);
      const GiNaC::symbol s(item.items[0].text);
      table[item.items[0].text] = s;
      values[s] = value;
    }
    GiNaC::parser parse(table, true);
    const auto closed = [&](const std::string& text_value, const ex& expected) {
      return eomgen::testing::zero_up_to_round_off(
          symbolic::linearize_trig(parse(text_value).subs(values) - expected, eq.angles), 1e-12);
    };
    const int n = m.dof();
    for (int r = 0; r < n; ++r) {
      for (int k = 0; k < n; ++k) {
        CHECK(closed(json["M"].items[r].items[k].text, eq.M(r, k)));
        CHECK(closed(json["C"].items[r].items[k].text, eq.C(r, k)));
      }
      CHECK(closed(json["c"].items[r].text, eq.c(r, 0)));
      CHECK(closed(json["g"].items[r].text, eq.g(r, 0)));
      CHECK(closed(json["tau"].items[r].text, eq.tau(r, 0)));
    }
    CHECK(closed(json["K"].text, eq.K));
    CHECK(closed(json["P"].text, eq.P));
  }
}

TEST_CASE("print: the structured form is the default above four joints; its text is a golden file for the 2R") {
  const model::Model puma = load_robot("puma560");
  const std::string text = emit::print(puma, options("text"));
  CHECK(text.find("The structured form:") != std::string::npos);
  CHECK(text.find("M₁₁ = ") != std::string::npos);
  CHECK(text.find("τ₆ = ") != std::string::npos);
  emit::PrintOptions closed = options("text", "g");
  closed.closed_form = true;
  CHECK(emit::print(puma, closed).find("The structured form:") == std::string::npos);
  const model::Model m = load_robot("planar_2r");
  emit::PrintOptions structured = options("text");
  structured.structured = true;
  CHECK(emit::print(m, options("text")).find("The structured form:") == std::string::npos);
  check_data_golden("planar_2r_structured.txt", emit::print(m, structured));
}

#ifdef EOMGEN_CLI
TEST_CASE("print: the standalone LaTeX of the Panda's structured form compiles with pdflatex, within the page") {
  REQUIRE(run("command -v pdflatex > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "panda.yaml").string();
  REQUIRE(run(std::string(EOMGEN_CLI) + " print '" + robot + "' --format latex --standalone > '" +
              (dir / "panda.tex").string() + "'") == 0);
  CHECK(read_text(dir / "panda.tex").find("structured form") != std::string::npos);
  CHECK(run("cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error panda.tex > /dev/null 2>&1") == 0);
  CHECK(fs::exists(dir / "panda.pdf"));
  CHECK(widest_overfull(read_text(dir / "panda.log")) <= 1);
  CHECK(run(std::string(EOMGEN_CLI) + " print '" + robot + "' --structured --closed-form > /dev/null 2>&1") == 2);
}
#endif

namespace {

/// The significant digits of each decimal number in `text` (0.0171364731454: 12; 2.527e-05: 4).
std::vector<std::size_t> significant_digits(const std::string& text) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < text.size();) {
    if (!std::isdigit(static_cast<unsigned char>(text[i])) || (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_'))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.')) ++j;
    const std::string number = text.substr(i, j - i);
    i = j;
    if (number.find('.') == std::string::npos) continue;
    std::string digits;
    for (const char ch : number)
      if (ch != '.') digits += ch;
    digits.erase(0, digits.find_first_not_of('0'));
    out.push_back(digits.size());
  }
  return out;
}

}  // namespace

TEST_CASE("print --digits N: decimals rounded to N significant digits for reading, in text and LaTeX; the exact digits otherwise") {
  const model::Model m = eomgen::description::load(std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/ur5.urdf");
  emit::PrintOptions exact = options("text");
  const std::string full = emit::print(m, exact);
  CHECK(full.find("0.0171364731454") != std::string::npos);  // a product of the URDF's decimals, exact
  for (const char* format : {"text", "latex"}) {
    CAPTURE(format);
    emit::PrintOptions rounded = options(format);
    rounded.digits = 3;
    const std::string text = emit::print(m, rounded);
    const std::vector<std::size_t> digits = significant_digits(text);
    REQUIRE(digits.size() > 100);
    CHECK(*std::max_element(digits.begin(), digits.end()) <= 3);
    CHECK(text.find("0.0171 ") != std::string::npos);
  }
}

#ifdef EOMGEN_CLI
TEST_CASE("cli: print --digits takes 1 to 17, and not with JSON, in one line with exit 2") {
  const eomgen::testing::Scratch scratch;
  const std::string err = (scratch.dir / "err").string(), cli = std::string("'") + EOMGEN_CLI + "'";
  CHECK(run(cli + " print robots/planar_2r.yaml --digits 0 > /dev/null 2>'" + err + "'") == 2);
  CHECK(read_text(err) == "eomgen: --digits: Value 0 not in range 1 to 17 (eomgen print --help for usage)\n");
  CHECK(run(cli + " print robots/planar_2r.yaml --digits 3 --format json > /dev/null 2>'" + err + "'") == 2);
  CHECK(read_text(err) == "eomgen: --digits: applies to text, latex and markdown; JSON keeps every digit\n");
  CHECK(run(cli + " print robots/planar_2r.yaml --digits 3 > /dev/null") == 0);
}
#endif

TEST_CASE("print: the notes' Example 1 reads as the notes write it, m2 (l1 + l2 cos phi)^2, not with cos(2 phi)") {
  // The constant angle's double angle is written as a square where that is shorter (grouping.hpp,
  // candidate 5); the value is the engine's (checked by group_for_reading and by same_value).
  const model::Model m = load_robot("example1_1dof");
  const std::string text = emit::print(m, options("text", "M,K"));
  CHECK(text.find("M₁₁ = m₁ l₁² + m₂ (l₁ + l₂ cos(φ))²\n") != std::string::npos);
  CHECK(text.find("K = 1/2 m₁ l₁² θ̇² + 1/2 m₂ (l₁ + l₂ cos(φ))² θ̇²\n") != std::string::npos);
  CHECK(text.find("cos(2 φ)") == std::string::npos);
  const symbolic::Equations eq = symbolic::derive_closed_form(m);
  const emit::GroupedEquations ge = emit::group_equations(m, eq);
  CHECK(same_value(ge.M(0, 0), eq.M(0, 0)));
  // A planar 2R has no constant angle: its cos(theta2) terms stay as they are.
  CHECK(emit::print(load_robot("planar_2r"), options("text", "M")).find("M₁₁ = m₁ L₁² + m₂ (L₁² + 2 L₁ L₂ cos(θ₂) + L₂²)") !=
        std::string::npos);
}

TEST_CASE("print: parameter names typeset by their structure in LaTeX, or by the description's latex: field") {
  CHECK(model::symbol_latex("m1") == "m_{1}");
  CHECK(model::symbol_latex("L1") == "L_{1}");
  CHECK(model::symbol_latex("lc1") == "l_{c1}");
  CHECK(model::symbol_latex("I_zz2") == "I_{zz,2}");
  CHECK(model::symbol_latex("I_zz") == "I_{zz}");
  CHECK(model::symbol_latex("phi") == "\\phi");
  CHECK(model::symbol_latex("theta1") == "\\theta_{1}");
  CHECK(model::symbol_latex("g") == "g");
  CHECK(model::symbol_latex("payload") == "\\mathrm{payload}");
  CHECK(model::symbol_latex("m_payload") == "m_{\\mathrm{payload}}");
  const eomgen::testing::Scratch scratch;
  std::ofstream(scratch.dir / "pendulum.yaml") << R"(name: pendulum
parameters:
  m1: {value: 1, unit: kg, description: mass of the link}
  lc1: {value: 0.5, unit: m, description: distance of the centre of mass from the axis}
  I_zz1: {value: 0.1, unit: kg m^2, description: inertia about the centre of mass}
  gacc: {value: 9.81, unit: m/s^2, latex: "g_{0}", description: gravitational acceleration}
gravity: [0, -gacc, 0]
kinematics: frames
joints:
  - name: joint1
    type: revolute
    coordinate: theta1
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    link: {name: link1, mass: m1, com: [lc1, 0, 0], inertia: {ixx: 0, iyy: 0, izz: I_zz1, ixy: 0, ixz: 0, iyz: 0}}
)";
  const model::Model m = description::load((scratch.dir / "pendulum.yaml").string());
  const std::string latex = emit::print(m, options("latex"));
  CAPTURE(latex);
  CHECK(latex.find("m_{1} l_{c1}^{2} + I_{zz,1}") != std::string::npos);
  CHECK(latex.find("m_{1} l_{c1} g_{0} \\cos\\theta_{1}") != std::string::npos);  // g last but the cosine
  CHECK(latex.find("lc_{1}") == std::string::npos);
  CHECK(latex.find("I_zz") == std::string::npos);
  // The text keeps the names; the head lists the parameters in the description's words.
  const std::string text = emit::print(m, options("text", "", true));
  CAPTURE(text);
  CHECK(text.find("\n  lc1 = 0.5 m: distance of the centre of mass from the axis\n") != std::string::npos);
  CHECK(text.find("m1*lc1*gacc*cos(theta1)") != std::string::npos);
  // latex: is LaTeX in the outputs: a small vocabulary of math only.
  for (const char* bad : {"\\\\input{x}", "g}", "\\\\write18{ls}", "a$b", "x%"}) {
    CAPTURE(bad);
    std::string yaml = read_text(scratch.dir / "pendulum.yaml");
    yaml.replace(yaml.find("\"g_{0}\""), 7, std::string("\"") + bad + "\"");
    std::ofstream(scratch.dir / "bad.yaml") << yaml;
    CHECK_THROWS_AS(description::load((scratch.dir / "bad.yaml").string()), DescriptionError);
  }
}
