// The inputs the fuzz targets found (fuzz/regressions/<reader>/, one file each), replayed through
// the same readers: each must be accepted or refused with one DescriptionError line that names
// the file; no other exception, no crash, no hang (the suite's own timeout).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "error.hpp"
#include "readers.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> kept_inputs(const std::string& reader) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(EOMGEN_SOURCE_DIR) / "fuzz" / "regressions" / reader;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `read` on one kept input: success, or a one-line DescriptionError that starts with `shown`.
template <class Read>
void replay(const fs::path& file, const std::string& shown, Read read) {
  CAPTURE(file.string());
  try {
    read();
  } catch (const eomgen::DescriptionError& e) {
    const std::string message = e.what();
    CAPTURE(message);
    CHECK(message.rfind(shown + ":", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("fuzz regressions: every kept input is accepted or refused with one DescriptionError") {
  std::size_t count = 0;
  for (const auto& file : kept_inputs("yaml")) {
    const std::string text = contents(file);
    replay(file, file.filename().string(), [&] { eomgen::fuzz::read_yaml(text, file.filename().string()); });
    ++count;
  }
  for (const auto& file : kept_inputs("urdf")) {
    replay(file, file.string(), [&] { eomgen::fuzz::read_urdf(file.string()); });
    ++count;
  }
  for (const auto& file : kept_inputs("sdf")) {
    replay(file, file.string(), [&] { eomgen::fuzz::read_sdf(file.string()); });
    ++count;
  }
  for (const auto& file : kept_inputs("xacro")) {
    const std::string text = contents(file);
    replay(file, file.string(), [&] { eomgen::fuzz::read_xacro(text, file.string()); });
    ++count;
  }
  for (const auto& file : kept_inputs("mjcf")) {
    replay(file, file.string(), [&] { eomgen::fuzz::read_mjcf(file.string()); });
    ++count;
  }
  for (const auto& file : kept_inputs("expression")) {
    const std::string text = contents(file);
    replay(file, "expression.yaml", [&] { eomgen::fuzz::read_expression(text); });
    ++count;
  }
  for (const auto& file : kept_inputs("log")) {
    const std::string text = contents(file);
    replay(file, "log.csv", [&] { eomgen::fuzz::read_log(text); });
    ++count;
  }
  CHECK(count > 0);  // an empty or lost fuzz/regressions/ would pass silently
}
