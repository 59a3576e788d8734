#include "description/format.hpp"

#include <algorithm>
#include <cctype>

#include "description/xml.hpp"
#include "error.hpp"

namespace eomgen::description {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool blank(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

/// The first character that is not a byte order mark or white space is '<'.
bool looks_like_xml(const std::string& text) {
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  return i < text.size() && text[i] == '<';
}

/// An element or an attribute of the xacro namespace. A declared namespace alone says nothing:
/// xacro keeps it in the URDF it writes. Nor does `${...}` in a value: a URDF's names may hold it.
bool xacro_in(const tinyxml2::XMLElement* e) {
  if (std::string(e->Name()).rfind("xacro:", 0) == 0) return true;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
    if (std::string(a->Name()).rfind("xacro:", 0) == 0) return true;
  return false;
}

bool uses_xacro(const tinyxml2::XMLElement* root) {
  if (xacro_in(root)) return true;
  // Without recursion: depth first, climbing back to the next sibling.
  const tinyxml2::XMLElement* e = root->FirstChildElement();
  while (e != nullptr) {
    if (xacro_in(e)) return true;
    if (const tinyxml2::XMLElement* child = e->FirstChildElement()) {
      e = child;
      continue;
    }
    while (e != root) {
      if (const tinyxml2::XMLElement* next = e->NextSiblingElement()) {
        e = next;
        break;
      }
      e = e->Parent()->ToElement();
    }
    if (e == root) break;
  }
  return false;
}

}  // namespace

Format detect_format(const std::string& path, const std::string& text) {
  if (blank(text)) {
    if (ends_with(path, ".urdf") || ends_with(path, ".xml")) return Format::urdf;
    if (ends_with(path, ".xacro")) return Format::xacro;
    if (ends_with(path, ".sdf") || ends_with(path, ".world")) return Format::sdf;
    return Format::yaml;
  }
  if (!looks_like_xml(text)) return Format::yaml;
  const XmlDocument xml(path, text);
  const tinyxml2::XMLElement* root = xml.root();
  if (root == nullptr)
    throw DescriptionError({path}, "", "empty XML document: expected a <robot> (URDF or xacro), <mujoco> (MJCF) or <sdf> element");
  const std::string name = root->Name();
  if (name == "robot") return uses_xacro(root) ? Format::xacro : Format::urdf;
  if (name == "mujoco") return Format::mjcf;
  if (name == "sdf") return Format::sdf;
  throw DescriptionError(xml.at(root), "",
                         "unknown description format: expected a <robot> (URDF or xacro), <mujoco> (MJCF) or <sdf> element at the "
                         "top, found <" + name + ">");
}

const char* format_name(Format format) {
  switch (format) {
    case Format::yaml: return "YAML";
    case Format::urdf: return "URDF";
    case Format::xacro: return "xacro";
    case Format::mjcf: return "MJCF";
    case Format::sdf: return "SDF";
  }
  return "?";
}

}  // namespace eomgen::description
