// The command line's output: files written atomically, stdout checked. Every failure is an
// eomgen::IoError naming the path and saying why (strerror).
#pragma once

#include <csignal>
#include <string>

namespace eomgen::cli {

/// The signals on which the command line removes its temporaries (the signal then ends the
/// process as it would have).
inline constexpr int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP};

/// Blocks the cleanup signals for its lifetime: a temporary's path is set or cleared under it, so
/// a handler never sees it half-written.
class SignalsBlocked {
 public:
  SignalsBlocked();
  ~SignalsBlocked();
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t old_;
};

/// Writes `text` to `path` so that the path holds either its old content or all of `text`, never
/// part of it, even with concurrent runs: a unique temporary in the same directory (mkstemp),
/// every write checked, fsync, rename. Refuses to replace a symbolic link, a directory, a FIFO
/// or any other non-regular file. SIGINT, SIGTERM or SIGHUP before the rename remove the
/// temporary (the signal then ends the process as it would have).
void write_atomically(const std::string& path, const std::string& text);

/// The directory `-o DIR` names, checked before any work: an existing non-directory, or a path
/// under a file, is refused with its reason.
void check_output_directory(const std::string& dir);

/// Creates `dir` and its parents if missing.
void create_output_directory(const std::string& dir);

/// Writes `text` to stdout, every write checked; throws IoError("stdout", why) on a full disk,
/// /dev/full or a closed pipe.
void write_stdout(const std::string& text);

/// Flushes what went to std::cout (CLI11's --help); throws IoError("stdout", ...) if any was lost.
void flush_stdout();

}  // namespace eomgen::cli
