// What the emitters refuse to write and how they escape: a number that is not finite as a double
// never reaches a header or a JSON (an EmitError names the function and entry), and JSON strings
// are escaped completely (a real parser, jq, reads them back).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "error.hpp"
#include "description/load.hpp"
#include "emit/cpp/backend.hpp"
#include "emit/code_printer.hpp"
#include "emit/print.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using eomgen::testing::contains;
using eomgen::testing::read_text;
using eomgen::testing::run;
namespace fs = std::filesystem;

namespace {

/// The message of the EmitError that f throws ("" if it throws none, which fails the caller).
template <class F>
std::string emit_error(F f) {
  try {
    f();
  } catch (const EmitError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a number that overflows a double is refused by the header and the JSON, naming function and entry") {
  // Through the Model API (the loaders refuse such numbers): link 2's centre of mass at 1e200 m,
  // exact, so that M holds 1e400, which is inf as a double.
  model::Model m = load_robot("planar_2r");
  const GiNaC::ex huge = GiNaC::pow(GiNaC::numeric(10), 200);
  m.joints[1].link.com = model::vec3(huge, 0, 0);
  const std::string header_error = emit_error([&] { emit::generate_header(m, {"", "planar_2r.yaml", "", {}, false, {}}); });
  CAPTURE(header_error);
  CHECK(contains(header_error, "generate: mass_matrix: "));
  CHECK(contains(header_error, "holds a number that is not finite as a double (inf)"));

  emit::PrintOptions json = emit::parse_print_options("json", "", false, false);
  const std::string json_error = emit_error([&] { emit::print(m, json); });
  CAPTURE(json_error);
  CHECK(contains(json_error, "print: M[0][0]: holds a number that is not finite as a double (inf)"));
  json.structured = true;
  const std::string structured_error = emit_error([&] { emit::print(m, json); });
  CAPTURE(structured_error);
  CHECK(contains(structured_error, "print: "));
  CHECK(contains(structured_error, "not finite"));

  // The same model with finite numbers emits the JSON.
  CHECK(contains(emit::print(load_robot("planar_2r"), json), "\"form\": \"structured\""));
}

TEST_CASE("cpp_double and require_finite refuse inf and nan, and pass every finite double") {
  CHECK(emit_error([] { emit::cpp_double(std::numeric_limits<double>::infinity()); }) ==
        "generate: a number that is not finite (inf) cannot be emitted as C++");
  CHECK(contains(emit_error([] { emit::cpp_double(std::nan("")); }), "not finite"));
  CHECK(emit::cpp_double(std::numeric_limits<double>::max()) == "1.7976931348623157e+308");
  CHECK(emit::cpp_double(-std::numeric_limits<double>::denorm_min()) == "-5e-324");
  const GiNaC::symbol x("x");
  CHECK(emit_error([&] { emit::require_finite(x * GiNaC::pow(GiNaC::numeric(10), 309), "here"); }) ==
        "here: holds a number that is not finite as a double (inf); the description's numbers are too large");
  CHECK(emit_error([&] { emit::require_finite(x * GiNaC::pow(GiNaC::numeric(10), 308), "here"); }).empty());
}

TEST_CASE("shortest_decimal is printf's %g at the fewest digits that read back (the integer part's at least, below 1e6), for doubles of every magnitude") {
  // The definition, digit count by digit count, against the one the emitters use: from the digits
  // before the point where |x| is in [1, 1e6), so that 10 is "10", not %.1g's "1e+01".
  const auto by_definition = [](double x) {
    if (x == 0) return std::string("0");
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.16e", x);
    const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
    for (int digits = exponent >= 0 && exponent < 6 ? exponent + 1 : 1; digits <= 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, x);
      if (std::strtod(buf, nullptr) == x) break;
    }
    return std::string(buf);
  };
  std::mt19937_64 random(7);
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    // Random bit patterns (every exponent, subnormals) and short decimals (0.3, 1.5708, 9.81).
    const std::uint64_t bits = random();
    double x = 0;
    std::memcpy(&x, &bits, sizeof x);
    if (k % 2) x = static_cast<double>(static_cast<std::int64_t>(bits % 2000001) - 1000000) / std::pow(10.0, static_cast<double>(bits % 9));
    if (!std::isfinite(x)) continue;
    CAPTURE(x);
    REQUIRE(model::shortest_decimal(x) == by_definition(x));
    ++checked;
  }
  CHECK(checked > 190000);
  for (const double x : {1.0, 100.0, 1e21, 1e-7, 0.1, 1.0 / 3.0, 5e-324, 1.7976931348623157e308, -2.5, 123456789012345680.0})
    CHECK(model::shortest_decimal(x) == by_definition(x));
  CHECK(model::shortest_decimal(10) == "10");
  CHECK(model::shortest_decimal(-150) == "-150");
  CHECK(model::shortest_decimal(999999.5) == "999999.5");
  CHECK(model::shortest_decimal(1e6) == "1e+06");
  CHECK(model::shortest_decimal(2.5e-5) == "2.5e-05");
}

TEST_CASE("JSON: a description with a tab, quotes, a backslash, a control character and UTF-8 reads back through jq") {
  REQUIRE(run("command -v jq > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  std::string yaml = read_text(std::filesystem::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml");
  const std::string line = "description: The notes' Example 2, a planar 2R chain with point masses at the link ends.\n";
  REQUIRE(contains(yaml, line));
  yaml.replace(yaml.find(line), line.size(),
               "description: \"tab\\there, \\\"quoted\\\", back\\\\slash, bell\\x07, \\u03b8\\u2081 \\u00e9l\\u00e8ve\"\n");
  std::ofstream(dir / "robot.yaml") << yaml;
  const std::string expected = "tab\there, \"quoted\", back\\slash, bell\x07, \u03b8\u2081 \u00e9l\u00e8ve";
  for (const std::string form : {"--closed-form", "--structured"}) {
    CAPTURE(form);
    const std::string json = (dir / "out.json").string(), parsed = (dir / "description.txt").string();
    REQUIRE(run("'" + std::string(EOMGEN_CLI) + "' print '" + (dir / "robot.yaml").string() + "' --format json " + form +
                " > '" + json + "'") == 0);
    // jq parses the whole document (exit 0) and gives the string back, unescaped.
    CHECK(run("jq -e -j .description '" + json + "' > '" + parsed + "'") == 0);
    CHECK(read_text(parsed) == expected);
    CHECK(run("jq -e '.M | length == 2' '" + json + "' > /dev/null") == 0);
  }
}
