#include "description/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "error.hpp"

namespace eomgen::description {

namespace {

InputProblem not_regular(mode_t mode) {
  if (S_ISDIR(mode)) return {true, "is a directory"};
  const char* kind = S_ISFIFO(mode)  ? "a FIFO"
                     : S_ISCHR(mode) ? "a character device"
                     : S_ISBLK(mode) ? "a block device"
                     : S_ISSOCK(mode) ? "a socket"
                                      : "of an unknown type";
  return {true, std::string("is not a regular file: it is ") + kind};
}

InputProblem failed(int error) { return {false, std::strerror(error)}; }

/// Closes `fd` at the end of its scope.
struct Closing {
  int fd;
  ~Closing() { ::close(fd); }
};

}  // namespace

std::optional<InputProblem> read_input_file(const std::string& path, bool streams, std::string& text) {
  // O_NONBLOCK: opening a FIFO does not wait for a writer (cleared before reading one).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return not_regular(st.st_mode);  // a socket: ENXIO
    return failed(error);
  }
  const Closing closing{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return failed(errno);
  const bool stream = S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode);
  if (!S_ISREG(st.st_mode) && !(streams && stream)) return not_regular(st.st_mode);
  if (stream) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  text.clear();
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return failed(errno);
    if (n == 0) return std::nullopt;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string read_description_file(const std::string& path) {
  std::string text;
  if (const auto problem = read_input_file(path, false, text))
    throw DescriptionError({path}, "", problem->not_a_file ? problem->why + " (expected a robot description file)"
                                                           : "cannot open the file: " + problem->why);
  return text;
}

}  // namespace eomgen::description
