// libFuzzer target: the built-in xacro expander (properties, expressions, macros), then the URDF
// reader on its expansion. Includes are relative to the fuzz input's folder, which holds no other
// file eomgen could read as a description.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "error.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = (std::filesystem::temp_directory_path() / "eomgen-fuzz.urdf.xacro").string();
  try {
    eomgen::fuzz::read_xacro(std::string(reinterpret_cast<const char*>(data), size), path);
  } catch (const eomgen::DescriptionError&) {
  }
  return 0;
}
