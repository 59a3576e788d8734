// emit/escape.hpp: what each context's function guarantees, for any bytes; and that the emitters
// have no other way to write a description's text (model::Text::raw() is not called in emit/,
// cli/, identify/identify.cpp or emit/yaml_writer.cpp but by escape.cpp).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "description/names.hpp"
#include "emit/escape.hpp"
#include "error.hpp"
#include "model/text.hpp"
#include "support/robot_files.hpp"

namespace fs = std::filesystem;
namespace escape = eomgen::emit::escape;
using eomgen::model::Text;
using eomgen::testing::contains;

namespace {

/// Texts that reach every edge: each byte alone, the hidden code points, the contexts' own
/// syntax, and both together.
std::vector<std::string> samples() {
  std::vector<std::string> out;
  for (int b = 0; b < 256; ++b) out.push_back(std::string(1, static_cast<char>(b)) + "x" + std::string(1, static_cast<char>(b)));
  for (const char* s : {"\u202e", "\u2066", "\u200b", "\ufeff", "\u2028", "\u2029", "\xc2\x85", "\xf3\xa0\x80\x81", "\xed\xa0\x80",
                        "\xc0\x80", "\xf4\x90\x80\x80", "\xe2\x82", "*/", "/*", "*/*/", "/**/", "?\?/", "??\?/", "\\", "a\\", "a\\\\",
                        "\"", "'", "\"\"\"", "'''", "%{", "%}", "\n%{\n", "$x$", "\\input{x}", "{", "}", "#", "&", "<b>", "`x`",
                        "\\\n", "line\\", "?\?=", "x??", "naïve", "日本", "🤖"})
    out.push_back(s);
  return out;
}

bool valid_utf8(const std::string& s) { return eomgen::model::invalid_utf8_at(s) == std::string::npos; }

bool has_hidden(const std::string& s) {
  for (std::size_t at = 0; at < s.size();) {
    const eomgen::model::CodePoint c = eomgen::model::decode_utf8(s, at);
    if (c.valid && eomgen::model::is_hidden(c.value)) return true;
    at += c.length;
  }
  return false;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("escape: every context's text is valid UTF-8, on one line, with nothing hidden") {
  for (const std::string& s : samples()) {
    CAPTURE(eomgen::one_line(s));
    const Text t(s);
    for (const std::string& out : {escape::c_comment(t), escape::c_string(t), escape::python_string(t), escape::python_docstring(t),
                                   escape::python_comment(t), escape::matlab_string(t), escape::matlab_comment(t),
                                   escape::latex_text(t), escape::markdown_text(t), escape::json_string(t), escape::terminal(t),
                                   escape::html_text(t), escape::html_attribute(t)}) {
      CAPTURE(out);
      CHECK(valid_utf8(out));
      CHECK(!has_hidden(out));
      CHECK(out.find('\n') == std::string::npos);
      CHECK(out.find('\r') == std::string::npos);
    }
  }
}

TEST_CASE("escape: a comment cannot end, splice or turn into a trigraph; a string cannot end early") {
  for (const std::string& s : samples()) {
    CAPTURE(eomgen::one_line(s));
    const Text t(s);
    const std::string comment = escape::c_comment(t);
    CHECK(comment.find("*/") == std::string::npos);
    CHECK(comment.find("/*") == std::string::npos);
    CHECK(comment.find("??") == std::string::npos);
    CHECK((comment.empty() || comment.back() != '\\'));
    // A string literal: its only unescaped quote is the closing one, and it has no "??".
    for (const std::string& literal : {escape::c_string(t), escape::python_string(t), escape::json_string(t)}) {
      CAPTURE(literal);
      REQUIRE(literal.size() >= 2);
      bool escaped = false;
      for (std::size_t k = 1; k + 1 < literal.size(); ++k) {
        if (!escaped) CHECK(literal[k] != '"');
        escaped = !escaped && literal[k] == '\\';
      }
      CHECK(!escaped);
    }
    CHECK(escape::c_string(t).find("??") == std::string::npos);
    // MATLAB's quotes come in pairs inside a piece; pieces are joined by char(N).
    const std::string m = escape::matlab_string(t);
    CHECK(std::regex_match(m, std::regex(R"(('([^']|'')*'|\[('([^']|'')*'|char\([0-9]+\))( ('([^']|'')*'|char\([0-9]+\)))*\]))")));
    // Markdown: every ASCII punctuation character backslashed.
    const std::string md = escape::markdown_text(t);
    for (std::size_t k = 0; k < md.size(); ++k)
      if (md[k] == '\\') ++k;
      else CHECK(!(static_cast<unsigned char>(md[k]) < 0x80 && std::ispunct(static_cast<unsigned char>(md[k]))));
  }
}

TEST_CASE("escape: HTML text starts no tag, comment or reference and ends no attribute; JSON in a script cannot end it") {
  const std::regex reference("&(amp|lt|gt|quot|#39);");
  for (std::string s : samples()) {
    for (const char* hostile : {"</script><script>alert(1)</script>", "\"'&<>", "<!-- -->", "]]>", "&amp;", "<img src=x onerror=alert(1)>"})
      s += hostile;
    CAPTURE(eomgen::one_line(s));
    const Text t(s);
    for (const std::string& html : {escape::html_text(t), escape::html_attribute(t)}) {
      CAPTURE(html);
      for (const char c : {'<', '>', '"', '\''}) CHECK(html.find(c) == std::string::npos);
      // Every & starts one of the five references it writes.
      const std::string bare = std::regex_replace(html, reference, "");
      CHECK(bare.find('&') == std::string::npos);
    }
    // JSON holding the text (as the program writes JSON: json_string) keeps no <, > or & for a
    // <script> to see, and reads back as the same JSON string.
    const std::string json = escape::script_json("[" + escape::json_string(t) + "]");
    CAPTURE(json);
    for (const char c : {'<', '>', '&'}) CHECK(json.find(c) == std::string::npos);
    CHECK(!contains(json, "\xe2\x80\xa8"));
    CHECK(!contains(json, "\xe2\x80\xa9"));
  }
  CHECK(escape::html_text(Text("</script><script>alert(1)</script>")) == "&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt;");
  CHECK(escape::html_text(Text("\"'&<>")) == "&quot;&#39;&amp;&lt;&gt;");
  CHECK(escape::html_attribute(Text("a\"b' c")) == "a&quot;b&#39; c");
  CHECK(escape::html_text(Text("two\nlines\xe2\x80\xae\x01\xff")) == "two lines&lt;U+202E&gt;\\x01\\xff");
  CHECK(escape::script_json("{\"a\":\"</script><!--&\xe2\x80\xa8\"}") == "{\"a\":\"\\u003c/script\\u003e\\u003c!--\\u0026\\u2028\"}");
}

TEST_CASE("escape: string literals keep the value, comments show an escape where a character was") {
  CHECK(escape::c_string(Text(std::string("a\0b\"\\?\xe2\x80\xae", 9))) == "\"a\\000b\\\"\\\\\\?\\342\\200\\256\"");
  CHECK(escape::python_string(Text("a\"b\\\n\xe2\x80\xae\xff")) == "\"a\\\"b\\\\\\n\\u202e\\ufffd\"");
  CHECK(escape::matlab_string(Text("it's\nok")) == "['it''s' char(10) 'ok']");
  CHECK(escape::matlab_string(Text("it's")) == "'it''s'");
  CHECK(escape::c_comment(Text("a */ b /* c ?\?/ d\\")) == "a * / b / * c ? ?/ d\\x5c");
  CHECK(escape::c_comment(Text("x\xe2\x80\xae\n")) == "x<U+202E>\\n");
  CHECK(escape::json_string(Text("\xf0\x9f\xa4\x96\xf3\xa0\x80\x81\x01")) == "\"\xf0\x9f\xa4\x96\\udb40\\udc01\\u0001\"");
  CHECK(escape::latex_text(Text("50% of $x_1$ & \\write18{rm}")) ==
        "50\\% of \\$x\\_\\allowbreak{}1\\$ \\& \\textbackslash{}write18\\{rm\\}");
  CHECK(escape::latex_text(Text(std::string(50, 'a')), 4) == "aaaa\\ldots{}");
  CHECK(escape::markdown_text(Text("**b** <i>")) == "\\*\\*b\\*\\* \\<i\\>");
}

TEST_CASE("escape: no emitter writes a description's text but through emit/escape.hpp") {
  // Text has no conversion to std::string and no formatter; raw() is the one way around, and
  // the emitters never take it.
  const fs::path generator = fs::path(EOMGEN_SOURCE_DIR) / "generator";
  std::vector<fs::path> emitters{generator / "identify" / "identify.cpp"};
  for (const char* folder : {"emit", "cli"})
    for (const auto& entry : fs::directory_iterator(generator / folder))
      if (entry.path().filename() != "escape.cpp") emitters.push_back(entry.path());
  REQUIRE(emitters.size() > 20);
  for (const fs::path& file : emitters) {
    CAPTURE(file.string());
    CHECK(!contains(read(file), ".raw()"));
  }
}

TEST_CASE("names: identifier_from makes an identifier that every output takes, of anything") {
  using eomgen::description::IdentifierUse;
  for (const std::string& s : samples())
    for (const IdentifierUse use : {IdentifierUse::robot, IdentifierUse::member}) {
      const std::string id = eomgen::description::identifier_from(s, "robot", use);
      CAPTURE(id);
      CHECK(!eomgen::description::identifier_problem(id, use));
    }
  for (const char* word : {"class", "lambda", "end", "Eigen", "std", "sin", "errno", "M_PI", "main", "__x", "_Y", "2dof", "kinova-gen3"}) {
    const std::string id = eomgen::description::identifier_from(word, "robot", IdentifierUse::robot);
    CAPTURE(id);
    CHECK(!eomgen::description::identifier_problem(id, IdentifierUse::robot));
  }
  CHECK(eomgen::description::identifier_from("kinova-gen3", "robot", IdentifierUse::robot) == "kinova_gen3");
  CHECK(eomgen::description::identifier_from("std", "robot", IdentifierUse::robot) == "std_robot");
  CHECK(eomgen::description::identifier_from("2dof", "robot", IdentifierUse::robot) == "robot_2dof");
  CHECK(eomgen::description::identifier_from(std::string(100, 'a'), "robot", IdentifierUse::robot).size() == 63);
}
