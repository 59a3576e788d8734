// The XML of a URDF file, read once, by tinyxml2, whose parser bounds the nesting of elements
// itself; the importer reads this tree, and urdfdom reads it written back as text (text()).
//
// Why a file nested too deep cannot reach a recursive parser: TinyXML 1, which urdfdom parses
// with, reads nested elements by recursion, and it never sees the file. Two XML parsers do not
// agree on a file's structure, so a bound checked on the file by one does not bound the other:
// TinyXML ends `<?pi ... ?>` at the first '>', steps over `&#x</a>x1;` as one character
// reference and over as many bytes as a UTF-8 lead byte announces (`\xf0</a` is one character),
// so that 100,000 siblings or a processing instruction are 100,000 levels to it. Here tinyxml2
// parses the file (it stops at TINYXML2_MAX_ELEMENT_DEPTH levels, the document counted, before
// recursing further), the tree is checked against max_xml_depth without recursion, and urdfdom
// is handed text(): the tree's elements, attributes and text and nothing else, with every '&',
// '<', '>', '"' and '\'' escaped, no declaration and no byte order mark (so TinyXML reads it byte
// by byte, not as UTF-8), and element and attribute names that start with a letter or '_' (as
// TinyXML reads names; tinyxml2 also takes ':'). In that text every '<' starts a tag written
// from the tree, and nothing TinyXML reads runs over one: an attribute value ends at its quote,
// text at the next '<', an entity is one of the five written, a name at the ' ', '=', '/' or
// '>' after it. So TinyXML's tree is this tree, nested at most max_xml_depth deep.
#pragma once

#include <tinyxml2.h>

#include <string>
#include <unordered_map>

#include "model/model.hpp"

namespace eomgen::description {

/// The deepest nesting of elements read (a URDF has a few levels: robot, link, visual, geometry,
/// mesh). Below tinyxml2's own bound, so that a file nested deeper is refused here, at the element.
constexpr int max_xml_depth = 64;
static_assert(max_xml_depth < TINYXML2_MAX_ELEMENT_DEPTH - 1, "tinyxml2 reads elements max_xml_depth deep");

class XmlDocument {
 public:
  /// Parses `text`, the contents of the file `path` (which messages name). Throws a
  /// DescriptionError when it is not well-formed XML, when elements nest deeper than
  /// max_xml_depth, or when an element or attribute name starts with ':'.
  XmlDocument(const std::string& path, const std::string& text);
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  /// The first element of the document; null when there is none.
  const tinyxml2::XMLElement* root() const { return tree_.RootElement(); }
  /// The tree itself, for a reader that edits the document before handing it on (the MJCF
  /// reader drops what its MuJoCo does not read). at() places the elements read from the file.
  tinyxml2::XMLDocument& tree() { return tree_; }

  /// Where the start tag of `element` (an element of this document) is: the line and the column
  /// of its '<' (characters from the start of the line, a tab one); the line alone where the
  /// column cannot be told.
  model::Location at(const tinyxml2::XMLElement* element) const;

  /// The document as XML text for urdfdom: its elements (those at the top and all below them),
  /// their attributes and text, without comments, declarations, processing instructions,
  /// DOCTYPE or CDATA markup; see the top of this file. With `keep_lines`, line breaks before the
  /// start tags put each element read from the file on its line there, so that what a parser
  /// says of a line of the text is true of the file (MuJoCo's messages name lines).
  std::string text(bool keep_lines = false) const;

 private:
  std::string path_;
  tinyxml2::XMLDocument tree_;
  std::unordered_map<const tinyxml2::XMLElement*, int> column_;  // of every element, when known
};

}  // namespace eomgen::description
