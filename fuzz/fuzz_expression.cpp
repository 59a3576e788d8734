// libFuzzer target: the expression parser, through a number field of a description.
#include <cstddef>
#include <cstdint>
#include <string>

#include "error.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    eomgen::fuzz::read_expression(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const eomgen::DescriptionError&) {
  }
  return 0;
}
