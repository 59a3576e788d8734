// Reading an input file whole (a description, a log), saying what is wrong with a path that is
// not a file to read: a directory, a socket, a device.
#pragma once

#include <optional>
#include <string>

namespace eomgen::description {

/// Why a path cannot be read.
struct InputProblem {
  bool not_a_file = false;  // `why` is "is a directory" or "is not a regular file: it is a socket" (...)
  std::string why;          // else strerror's reason the file could not be opened or read
};

/// The bytes of the file at `path` in `text`, or why it cannot be read. A directory, a socket
/// and a block device are not files to read. A FIFO or a character device (a pipe, /dev/stdin)
/// is read as a stream when `streams`, refused otherwise: a description is read twice
/// (`generate` hashes its bytes into the banner), and a pipe gives its bytes only once.
std::optional<InputProblem> read_input_file(const std::string& path, bool streams, std::string& text);

/// read_input_file() of a description (no streams); a DescriptionError at the path otherwise:
/// "PATH: is a directory (expected a robot description file)", "PATH: cannot open the file: WHY".
std::string read_description_file(const std::string& path);

}  // namespace eomgen::description
