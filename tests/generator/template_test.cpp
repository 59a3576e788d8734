// Templates (emit/template.hpp): `$name$` substitution, `$$`, values inserted as they are (never
// rendered), multi-line values indented as their placeholder, empty values removing their line,
// every error as "template NAME:LINE:COLUMN: ...", and the templates compiled into eomgen equal to
// the files of templates/ byte for byte.
#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <string>

#include "emit/template.hpp"
#include "support/robot_files.hpp"

using eomgen::EmitError;
using eomgen::emit::embedded_template;
using eomgen::emit::embedded_templates;
using eomgen::emit::render;
using eomgen::testing::read_text;
namespace fs = std::filesystem;

namespace {

/// The message render() throws ("" if it does not throw).
std::string error_of(const std::string& text, const std::map<std::string, std::string>& variables) {
  try {
    render("t.txt", text, variables);
  } catch (const EmitError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("template: placeholders take their variables, $$ is a dollar") {
  CHECK(render("t", "", {}) == "");
  CHECK(render("t", "no placeholders\n", {}) == "no placeholders\n");
  CHECK(render("t", "$a$ and $b_2$, $a$ again", {{"a", "x"}, {"b_2", "y"}}) == "x and y, x again");
  CHECK(render("t", "costs $$5 $$$price$$$", {{"price", "7"}}) == "costs $5 $7$");
  CHECK(render("t", "$$", {}) == "$");
  // A value is not scanned for placeholders.
  CHECK(render("t", "[$v$]", {{"v", "$w$ $"}}) == "[$w$ $]");
  // Not alone on its line: inserted verbatim, a multi-line value too.
  CHECK(render("t", "  f($v$);\n", {{"v", "a,\nb"}}) == "  f(a,\nb);\n");
  CHECK(render("t", "  x$v$\n", {{"v", ""}}) == "  x\n");
}

TEST_CASE("template: a value is inserted, never rendered: the placeholders and dollars in it stay as they are") {
  // A value naming another variable, or itself, wherever its placeholder is: each back-end puts a
  // description's text into its template, and that text may hold the templates' own syntax.
  const std::map<std::string, std::string> variables{{"a", "$b$ and $a$, $$5"}, {"b", "B"}};
  CHECK(render("t", "[$a$] $b$\n", variables) == "[$b$ and $a$, $$5] B\n");
  CHECK(render("t", "  $a$\n$b$\n", variables) == "  $b$ and $a$, $$5\nB\n");
  CHECK(render("t", "  $a$\n", {{"a", "$a$\n  $a$\n$"}}) == "  $a$\n    $a$\n  $\n");
  // A value that would be an error in a template (a lone '$', no identifier, no variable) is none.
  CHECK(render("t", "<$a$>", {{"a", "$ $1a$ $missing$ $"}}) == "<$ $1a$ $missing$ $>");
  CHECK(render("t", "$a$", {{"a", "$"}}) == "$");
}

TEST_CASE("template: a placeholder alone on its line indents a multi-line value, an empty one removes the line") {
  const std::string text = "{\n    $body$\n}\n";
  CHECK(render("t", text, {{"body", "one;"}}) == "{\n    one;\n}\n");
  CHECK(render("t", text, {{"body", "one;\ntwo;\n\nthree;"}}) == "{\n    one;\n    two;\n\n    three;\n}\n");
  // A value's final newline is a line of its own, left empty; no trailing spaces anywhere.
  CHECK(render("t", text, {{"body", "one;\n"}}) == "{\n    one;\n\n}\n");
  CHECK(render("t", text, {{"body", "\none;"}}) == "{\n\n    one;\n}\n");
  CHECK(render("t", text, {{"body", ""}}) == "{\n}\n");
  CHECK(render("t", "\t$a$\n", {{"a", "x\ny"}}) == "\tx\n\ty\n");
  // At the start of the text, at its end without a newline, and with "\r\n" line ends.
  CHECK(render("t", "$a$\nend", {{"a", ""}}) == "end");
  CHECK(render("t", "start\n  $a$", {{"a", "x\ny"}}) == "start\n  x\n  y");
  CHECK(render("t", "start\n$a$", {{"a", ""}}) == "start\n");
  CHECK(render("t", "{\r\n  $a$\r\n}\r\n", {{"a", "x\ny"}}) == "{\r\n  x\n  y\r\n}\r\n");
  // Two placeholders on a line, or text after one: verbatim.
  CHECK(render("t", "  $a$$b$\n", {{"a", "1\n2"}, {"b", ""}}) == "  1\n2\n");
  CHECK(render("t", "  $a$;\n", {{"a", ""}}) == "  ;\n");
}

TEST_CASE("template: every error names the template, its line and column") {
  // A placeholder with no variable, with the variables that were given.
  CHECK(error_of("line one\n  \\section*{$titel$}\n", {{"title", "x"}}) ==
        "template t.txt:2:13: $titel$ has no variable (given: title)");
  CHECK(error_of("$a$", {}) == "template t.txt:1:1: $a$ has no variable (none given)");
  CHECK(error_of("\n\n    $body$\n", {}) == "template t.txt:3:5: $body$ has no variable (none given)");
  // An unterminated '$': the closing one must be on the same line.
  CHECK(error_of("ok\nprice: $5\n$a$\n", {{"a", "x"}}) ==
        "template t.txt:2:8: '$' without a closing '$' on its line (write $$ for a literal '$')");
  CHECK(error_of("$a\n$", {{"a", "x"}}).rfind("template t.txt:1:1: '$' without a closing '$'", 0) == 0);
  // Not an identifier between the dollars; columns count characters, not bytes.
  CHECK(error_of("θ = $5 and $\n", {}) ==
        "template t.txt:1:5: \"$5 and $\" is not a placeholder: expected an identifier between the '$'s "
        "(write $$ for a literal '$')");
  CHECK(error_of("x\n  $1a$\n", {}).rfind("template t.txt:2:3: \"$1a$\" is not a placeholder", 0) == 0);
  CHECK(error_of("$a-b$", {}).rfind("template t.txt:1:1: \"$a-b$\" is not a placeholder", 0) == 0);
  // A variable given but never used.
  CHECK(error_of("$a$\n", {{"a", "x"}, {"b", "y"}}) == "template t.txt: variable \"b\" is given but never used");
  CHECK(error_of("text\n", {{"b", ""}, {"c", ""}}) == "template t.txt: variables \"b\", \"c\" are given but never used");
  // Every message is one line.
  for (const std::string& m : {error_of("$x$", {}), error_of("$", {}), error_of("$ $", {}), error_of("", {{"v", "1\n2"}})}) {
    CAPTURE(m);
    CHECK(!m.empty());
    CHECK(m.find('\n') == std::string::npos);
  }
}

TEST_CASE("template: the embedded templates are the files of templates/, byte for byte") {
  const fs::path dir = fs::path(EOMGEN_SOURCE_DIR) / "templates";
  const std::string latex = read_text(dir / "latex_document.tex");
  REQUIRE(!latex.empty());
  CHECK(std::string(embedded_template("latex_document.tex")) == latex);
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).generic_string();
    if (entry.is_regular_file() && name[0] != '.' && name.back() != '~') files.insert(name);
  }
  std::set<std::string> embedded;
  for (const auto& entry : embedded_templates()) {
    const std::string name(entry.first);  // a plain variable: clang 14 cannot capture a structured binding
    CAPTURE(name);
    embedded.insert(name);
    CHECK(std::string(entry.second) == read_text(dir / name));
  }
  CHECK(embedded == files);
}

TEST_CASE("template: an unknown embedded template is an error that lists the known ones") {
  std::string message;
  try {
    embedded_template("latex_documnet.tex");
  } catch (const EmitError& e) {
    message = e.what();
  }
  CHECK(message.rfind("template latex_documnet.tex: no such embedded template (known: ", 0) == 0);
  CHECK(message.find("latex_document.tex") != std::string::npos);
  CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("template: the LaTeX document wraps a body") {
  const std::string doc = render("latex_document.tex", embedded_template("latex_document.tex"),
                                 {{"title", "planar\\_2r"}, {"description", ""}, {"body", "\n% K\n\\[\nK = 0\n\\]"}});
  CHECK(doc ==
        "\\documentclass{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n\\setlength{\\emergencystretch}{3em}\n\\begin{document}\n"
        "\\section*{planar\\_2r}\n\n% K\n\\[\nK = 0\n\\]\n\n\\end{document}\n");
}
