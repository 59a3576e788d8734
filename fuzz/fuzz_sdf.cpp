// libFuzzer target: the SDF reader (tinyxml2, libsdformat and eomgen's checks). The reader takes a
// path, so each input is written to a file of this process first.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "error.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("eomgen-fuzz-" + std::to_string(getpid()) + ".sdf")).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) __builtin_trap();
  try {
    eomgen::fuzz::read_sdf(path);
  } catch (const eomgen::DescriptionError&) {
  }
  return 0;
}
