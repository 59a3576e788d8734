// Which description format a file is in, told from its content, not from its name: a vendor's
// `.xml` may be MJCF or URDF, and a `.urdf` may hold xacro.
//   <robot> with an element or attribute `xacro:...`                                   xacro
//   <robot>                                                                URDF
//   <mujoco>                                                               MJCF
//   <sdf>                                                                  SDF
//   anything that is not XML                                               eomgen's YAML
// An empty file is told by its extension, so that the message names what was expected.
#pragma once

#include <string>

namespace eomgen::description {

enum class Format { yaml, urdf, xacro, mjcf, sdf };

/// The format of `text`, the contents of the file `path`. Throws a DescriptionError for an XML
/// file whose root element is none of the above, and for malformed XML.
Format detect_format(const std::string& path, const std::string& text);

/// "YAML", "URDF", "xacro", "MJCF", "SDF".
const char* format_name(Format format);

}  // namespace eomgen::description
