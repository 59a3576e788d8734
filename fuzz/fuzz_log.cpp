// libFuzzer target: identify's log reader (the CSV of states and torques that `eomgen identify`
// fits the base parameters to).
#include <cstddef>
#include <cstdint>
#include <string>

#include "error.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    eomgen::fuzz::read_log(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const eomgen::DescriptionError&) {
  }
  return 0;
}
