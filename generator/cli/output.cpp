#include "cli/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <chrono>
#include <thread>

#include "error.hpp"

namespace eomgen::cli {

namespace {

// The temporary file a write has made and not yet renamed, for the signal handler to remove.
// Set and cleared only with the signals blocked, so the handler never sees it half-written.
char temporary[PATH_MAX];
volatile std::sig_atomic_t has_temporary = 0;
extern "C" void remove_temporary(int signal) {
  if (has_temporary) ::unlink(temporary);
  has_temporary = 0;
  end_by_signal(signal);
}

void install_cleanup_handlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  install_cleanup_handler(remove_temporary);
}

std::string reason(int error) { return std::strerror(error); }

/// Removes the temporary (if any) and throws "PATH: cannot write: WHY".
[[noreturn]] void fail(const std::string& path, int fd, const std::string& why) {
  if (fd >= 0) ::close(fd);
  {
    const SignalsBlocked blocked;
    if (has_temporary) ::unlink(temporary);
    has_temporary = 0;
  }
  throw IoError(path, "cannot write: " + why);
}

/// A test hook: EOMGEN_TEST_RENAME_DELAY_MS holds the finished temporary that long before the
/// rename, so a test can signal the process in that window.
void test_delay_before_rename() {
  const char* ms = std::getenv("EOMGEN_TEST_RENAME_DELAY_MS");
  if (ms != nullptr) std::this_thread::sleep_for(std::chrono::milliseconds(std::atol(ms)));
}

}  // namespace

const std::vector<int>& cleanup_signals() {
  static const std::vector<int> signals = [] {
    // The signals whose default action is to end the process (signal(7)), less SIGKILL, which
    // no handler can catch; those that would stop or continue it, or that are ignored by
    // default (SIGCHLD, SIGURG, SIGWINCH), are not here. The faults (SIGSEGV, SIGBUS, ...) are:
    // a crash between the write and the rename removes the temporary too.
    std::vector<int> out{SIGHUP, SIGINT, SIGQUIT, SIGILL, SIGTRAP, SIGABRT, SIGBUS, SIGFPE, SIGUSR1, SIGSEGV,
                         SIGUSR2, SIGPIPE, SIGALRM, SIGTERM, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGSYS};
#ifdef SIGSTKFLT
    out.push_back(SIGSTKFLT);
#endif
#ifdef SIGPOLL
    out.push_back(SIGPOLL);
#endif
#ifdef SIGPWR
    out.push_back(SIGPWR);
#endif
#ifdef SIGRTMIN
    for (int s = SIGRTMIN; s <= SIGRTMAX; ++s) out.push_back(s);
#endif
    return out;
  }();
  return signals;
}

SavedActions install_cleanup_handler(void (*handler)(int)) {
  sigset_t mask;
  sigemptyset(&mask);
  for (const int s : cleanup_signals()) sigaddset(&mask, s);
  SavedActions saved;
  for (const int s : cleanup_signals()) {
    struct sigaction old {};
    if (::sigaction(s, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL) continue;  // nohup stays nohup
    struct sigaction action {};
    action.sa_handler = handler;
    action.sa_flags = SA_RESETHAND;
    action.sa_mask = mask;  // a second signal waits: the first one's cleanup is not interrupted
    if (::sigaction(s, &action, nullptr) == 0) saved.emplace_back(s, old);
  }
  return saved;
}

void restore_actions(const SavedActions& saved) {
  for (const auto& [s, action] : saved) ::sigaction(s, &action, nullptr);
}

void end_by_signal(int signal) {
  // Blocked while its handler runs, the signal raised now is pending; unblocked, it is delivered
  // at once with its default action. (Only async-signal-safe calls.)
  ::raise(signal);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
}

SignalsBlocked::SignalsBlocked() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : cleanup_signals()) sigaddset(&set, s);
  ::sigprocmask(SIG_BLOCK, &set, &old_);
}

SignalsBlocked::~SignalsBlocked() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }

void write_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  // rename() would replace a link, FIFO or device by a regular file: refuse instead. (Something
  // put there after this check is replaced; nothing is ever written through it.)
  mode_t mode = 0;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode))
      throw IoError(path, "is a symbolic link; eomgen does not replace one (remove it, or write to its target)");
    if (S_ISDIR(st.st_mode)) throw IoError(path, "is a directory");
    if (!S_ISREG(st.st_mode))
      throw IoError(path, "is not a regular file (a FIFO, socket or device); eomgen does not replace one");
    mode = st.st_mode & 07777;  // keep the file's permissions
  } else if (errno != ENOENT) {
    throw IoError(path, "cannot write: " + reason(errno));
  } else {
    mode = ::umask(0);
    ::umask(mode);
    mode = 0666 & ~mode;
  }

  const fs::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  const std::string pattern = (fs::path(dir) / ("." + target.filename().string() + ".XXXXXX")).string();
  if (pattern.size() >= sizeof temporary) throw IoError(path, "cannot write: the path is too long");

  install_cleanup_handlers();
  int fd = -1;
  {
    const SignalsBlocked blocked;
    std::memcpy(temporary, pattern.c_str(), pattern.size() + 1);
    fd = ::mkstemp(temporary);
    if (fd < 0) throw IoError(path, "cannot create a file in " + dir + ": " + reason(errno));
    has_temporary = 1;
  }
  if (::fchmod(fd, mode) != 0) fail(path, fd, reason(errno));
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, fd, reason(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) fail(path, fd, reason(errno));  // EINVAL: no sync on this file system
  const int closed = ::close(fd);
  if (closed != 0) fail(path, -1, reason(errno));
  test_delay_before_rename();
  {
    const SignalsBlocked blocked;
    if (::rename(temporary, path.c_str()) != 0) {
      const int error = errno;
      ::unlink(temporary);
      has_temporary = 0;
      throw IoError(path, "cannot write: " + reason(error));
    }
    has_temporary = 0;
  }
  // The rename itself survives a crash once the directory is synced; a failure here loses nothing
  // that was not already written.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

void check_output_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  // The nearest part of the path that exists must be a directory.
  for (fs::path p(dir); !p.empty(); p = p.parent_path()) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) return;
      if (p == fs::path(dir)) throw IoError(dir, "is not a directory (-o names the directory NAME.hpp is written into)");
      throw IoError(dir, "cannot create the directory: " + p.string() + " is not a directory");
    }
    if (errno != ENOENT && errno != ENOTDIR) throw IoError(dir, "cannot use the directory: " + reason(errno));
    if (p == p.parent_path()) return;
  }
}

void create_output_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create the directory: " + ec.message());
}

void write_stdout(const std::string& text) {
  flush_stdout();  // anything already in the stream first
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(STDOUT_FILENO, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError("stdout", "cannot write: " + reason(errno));
    done += static_cast<std::size_t>(n);
  }
}

void flush_stdout() {
  std::cout.flush();
  const bool lost = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
  if (lost) throw IoError("stdout", "cannot write (the output was lost)");
}

}  // namespace eomgen::cli
