#include "description/xml.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <utility>
#include <vector>

#include "description/checks.hpp"
#include "error.hpp"

namespace eomgen::description {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

/// Every '<' of a text, with its line and column. tinyxml2 numbers the lines of what it reads,
/// not the columns; parsed a second time with a line break before every '<' (spread()), an
/// element's line there is its line in the text plus the number of '<' up to its own, and tells
/// which '<' it starts at.
class Tags {
 public:
  explicit Tags(const std::string& text) : text_(text) {
    spread_.reserve(text.size() + text.size() / 8);
    const std::size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // takes no column
    int line = 1, column = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (c == '<') {
        offset_.push_back(i);
        line_.push_back(line);
        column_.push_back(column);
        spread_line_.push_back(line + static_cast<int>(offset_.size()));
        spread_ += '\n';
      }
      spread_ += text[i];
      if (c == '\n') line += 1, column = 1;
      else if (i >= bom && (c < 0x80 || c >= 0xC0)) column += 1;  // the first byte of a UTF-8 character
    }
  }

  /// The text with a line break before every '<'.
  const std::string& spread() const { return spread_; }

  /// The '<' that is at the start of line `spread_line` of spread(): its index, or -1 when that
  /// line starts with none.
  std::ptrdiff_t at_spread_line(int spread_line) const {
    const auto k = std::lower_bound(spread_line_.begin(), spread_line_.end(), spread_line);
    return k != spread_line_.end() && *k == spread_line ? k - spread_line_.begin() : -1;
  }
  int line(std::ptrdiff_t k) const { return line_[static_cast<std::size_t>(k)]; }
  int column(std::ptrdiff_t k) const { return column_[static_cast<std::size_t>(k)]; }

  /// True when the '<' number k is followed (blanks aside, as tinyxml2 allows) by `name`.
  bool starts(std::ptrdiff_t k, const char* name) const {
    std::size_t i = offset_[static_cast<std::size_t>(k)] + 1;
    while (i < text_.size() && std::strchr(" \t\r\n", text_[i]) != nullptr) ++i;
    return text_.compare(i, std::strlen(name), name) == 0;
  }

 private:
  const std::string& text_;
  std::string spread_;
  std::vector<std::size_t> offset_;
  std::vector<int> line_, column_, spread_line_;  // spread_line_ grows: line_[k] + k + 1
};

/// The elements of a document in document order, each with its depth (1 at the top), without
/// recursion.
class Elements {
 public:
  explicit Elements(const XMLDocument& document) : element_(document.FirstChildElement()) {}
  const XMLElement* get() const { return element_; }
  int depth() const { return depth_; }
  void next() {
    if (const XMLElement* child = element_->FirstChildElement()) {
      element_ = child;
      depth_ += 1;
      return;
    }
    for (const XMLNode* n = element_; n != nullptr && n->ToElement() != nullptr; n = n->Parent(), depth_ -= 1)
      if (const XMLElement* sibling = n->NextSiblingElement()) {
        element_ = sibling;
        return;
      }
    element_ = nullptr;
  }

 private:
  const XMLElement* element_;
  int depth_ = 1;
};

std::string too_deep(const std::string& element, int depth) {
  return "expected elements nested at most " + std::to_string(max_xml_depth) +
         " deep (a URDF has a few levels), found " + element + " nested " + std::to_string(depth) + " deep";
}

/// What tinyxml2 says is wrong, in words: its error's name, and the element it names.
std::string malformed(const XMLDocument& tree) {
  // ErrorStr(): "Error=NAME ErrorID=N (0xN) Line number=N", then ": XMLElement name=NAME" or other details.
  const std::string said = tree.ErrorStr();
  const std::string name_is = ": XMLElement name=";
  const std::size_t name_at = said.find(name_is);
  const std::string element =
      name_at == std::string::npos ? "an element" : "<" + said.substr(name_at + name_is.size()) + ">";
  std::string what;
  switch (tree.ErrorID()) {
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "cannot read the tag of " + element; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      what = "cannot read an attribute of " + element + " (each given once, its value in quotes)";
      break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = "expected the end tag of " + element + ", found another or none";
      break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "expected a tag after this text, found the end of the file"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "expected ']]>' at the end of a CDATA section, found none"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "expected '-->' at the end of a comment, found none"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      what = "expected '<?...?>' closed and before everything else in the file";
      break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "expected '>' at the end of a '<!' tag, found none"; break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "expected XML, found none"; break;
    default: what = "cannot read it"; break;
  }
  return "malformed XML: " + what + " (" + tree.ErrorName() + ")";
}

/// The DescriptionError for a text tinyxml2 refused: at the line it says, and at the column of the
/// tag there when it is the tag tinyxml2 was reading (the spread text, refused the same way, says
/// which '<' that is).
[[noreturn]] void refuse(const std::string& path, const XMLDocument& tree, const Tags& tags) {
  model::Location where{path};
  if (tree.ErrorLineNum() > 0) {
    where = {path, tree.ErrorLineNum(), 0};
    if (tree.ErrorID() != tinyxml2::XML_ERROR_PARSING_TEXT) {  // placed at the text, not at a tag
      XMLDocument spread;
      spread.Parse(tags.spread().data(), tags.spread().size());
      const std::ptrdiff_t k = spread.ErrorID() == tree.ErrorID() ? tags.at_spread_line(spread.ErrorLineNum()) : -1;
      if (k >= 0 && tags.line(k) == where.line) where.column = tags.column(k);
    }
  }
  // tinyxml2 stops when it would read the content of an element this deep.
  if (tree.ErrorID() == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
    throw DescriptionError(where, "", too_deep("an element", TINYXML2_MAX_ELEMENT_DEPTH - 1));
  throw DescriptionError(where, "", malformed(tree));
}

/// Appends `text` with the five characters XML escapes as the five entities TinyXML reads.
void escape(std::string& out, const char* text) {
  for (; *text != '\0'; ++text) {
    switch (*text) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += *text;
    }
  }
}

}  // namespace

XmlDocument::XmlDocument(const std::string& path, const std::string& text) : path_(path) {
  const Tags tags(text);
  tree_.Parse(text.data(), text.size());
  if (tree_.Error()) refuse(path_, tree_, tags);

  // Columns: the same elements, in the same order, in the spread text (anything else, and every
  // element is placed by its line alone).
  {
    XMLDocument spread;
    spread.Parse(tags.spread().data(), tags.spread().size());
    std::unordered_map<const XMLElement*, int> columns;
    Elements here(tree_), there(spread);
    for (; !spread.Error() && here.get() != nullptr && there.get() != nullptr; here.next(), there.next()) {
      const std::ptrdiff_t k = tags.at_spread_line(there.get()->GetLineNum());
      if (std::strcmp(here.get()->Name(), there.get()->Name()) != 0 || here.depth() != there.depth() || k < 0 ||
          tags.line(k) != here.get()->GetLineNum() || !tags.starts(k, here.get()->Name()))
        break;
      columns[here.get()] = tags.column(k);
    }
    if (here.get() == nullptr && there.get() == nullptr) column_ = std::move(columns);
  }

  // The nesting, and names as TinyXML reads them (see the top of xml.hpp).
  for (Elements e(tree_); e.get() != nullptr; e.next()) {
    const std::string name = e.get()->Name();
    if (e.depth() > max_xml_depth) throw DescriptionError(at(e.get()), "", too_deep("<" + name + ">", e.depth()));
    const std::string starts = " name that starts with a letter or '_', found ";
    if (name[0] == ':') throw DescriptionError(at(e.get()), "", "expected an element" + starts + quote(name));
    for (const tinyxml2::XMLAttribute* a = e.get()->FirstAttribute(); a != nullptr; a = a->Next())
      if (a->Name()[0] == ':')
        throw DescriptionError(at(e.get()), "", "expected an attribute" + starts + quote(a->Name()));
  }
}

model::Location XmlDocument::at(const XMLElement* element) const {
  const auto column = column_.find(element);
  return {path_, element->GetLineNum(), column == column_.end() ? 0 : column->second};
}

std::string XmlDocument::text(bool keep_lines) const {
  std::string out;
  int line = 1;                // of the end of `out`
  std::size_t counted = 0;     // the characters of `out` whose line breaks `line` counts
  std::vector<const XMLElement*> open;  // the elements whose end tag is still to be written
  const XMLNode* node = tree_.FirstChild();
  while (node != nullptr || !open.empty()) {
    if (node == nullptr) {  // past the last child of open.back()
      out += "</";
      out += open.back()->Name();
      out += '>';
      node = open.back()->NextSibling();
      open.pop_back();
      continue;
    }
    if (const XMLElement* e = node->ToElement()) {
      if (keep_lines) {  // text written may hold line breaks of its own (a value over two lines)
        line += static_cast<int>(std::count(out.begin() + static_cast<std::ptrdiff_t>(counted), out.end(), '\n'));
        for (; line < e->GetLineNum(); ++line) out += '\n';
        counted = out.size();
      }
      out += '<';
      out += e->Name();
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        out += ' ';
        out += a->Name();
        out += "=\"";
        escape(out, a->Value());
        out += '"';
      }
      if (e->FirstChild() != nullptr) {
        out += '>';
        open.push_back(e);
        node = e->FirstChild();
        continue;
      }
      out += "/>";
    } else if (node->ToText() != nullptr && !open.empty()) {  // text in an element (CDATA's as text)
      escape(out, node->Value());
    }
    node = node->NextSibling();
  }
  return out;
}

}  // namespace eomgen::description
