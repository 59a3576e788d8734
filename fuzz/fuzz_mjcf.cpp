// libFuzzer target: the MJCF reader (tinyxml2, eomgen's edits of the tree, MuJoCo's compiler and
// the tree builder). The reader takes a path, so each input is written to a file of this
// process first, in a folder of its own (an <include> or a mesh is looked for beside it).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "error.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = [] {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("eomgen-fuzz-mjcf-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return (dir / "model.xml").string();
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) __builtin_trap();
  try {
    eomgen::fuzz::read_mjcf(path);
  } catch (const eomgen::DescriptionError&) {
  }
  return 0;
}
