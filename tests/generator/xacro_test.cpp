// The xacro reader: the xacro project's own test cases (tests/data/xacro/cases, see SOURCES.md
// there) run through the built-in expander and compared as XML trees, the three vendors'
// descriptions (robots/xacro) expanded, loaded and verified, ROS's xacro program run (a stand-in
// on PATH), and the bounds against hostile files.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "description/load.hpp"
#include "description/xacro.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/robot_files.hpp"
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

bool blank_text(const tinyxml2::XMLNode* n) {
  const tinyxml2::XMLText* t = n->ToText();
  return t != nullptr && words(t->Value()).empty();
}

/// test_xacro.py's nodes_match: elements by name and attributes (any order), texts and comments
/// by same_text, blank texts skipped.
bool same_tree(const tinyxml2::XMLNode* a, const tinyxml2::XMLNode* b, std::string& why) {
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
      while (p && blank_text(p)) p = p->NextSibling();
      while (q && blank_text(q)) q = q->NextSibling();
      if (!p || !q) {
        if (p || q) return why = std::string("the children of <") + x->Name() + ">", false;
        return true;
      }
      if (!same_tree(p, q, why)) return false;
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
      if (fs::exists(error)) result.passed += 1;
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
