// libFuzzer target: the YAML description reader (yaml-cpp, the fields, the expressions in them).
#include <cstddef>
#include <cstdint>
#include <string>

#include "error.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    eomgen::fuzz::read_yaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const eomgen::DescriptionError&) {
  }
  return 0;
}
