#include "cli/output.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <chrono>
#include <random>
#include <string_view>
#include <thread>

#include "error.hpp"

namespace eomgen::cli {

namespace {

// The temporary a write has made and not yet renamed, for the signal handler to remove: the
// directory it is in (an open descriptor) and its name there. Set and cleared only with the
// signals blocked, so the handler never sees them half-written.
char temporary_name[NAME_MAX + 1];
volatile std::sig_atomic_t temporary_dir = -1;  // >= 0 while there is a temporary
extern "C" void remove_temporary(int signal) {
  if (temporary_dir >= 0) ::unlinkat(temporary_dir, temporary_name, 0);
  temporary_dir = -1;
  end_by_signal(signal);
}

/// Removes the temporary, if there is one.
void remove_temporary_now() {
  const SignalsBlocked blocked;
  if (temporary_dir >= 0) ::unlinkat(temporary_dir, temporary_name, 0);
  temporary_dir = -1;
}

void install_cleanup_handlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  install_cleanup_handler(remove_temporary);
}

std::string reason(int error) { return std::strerror(error); }

/// Removes the temporary (if any) and throws "PATH: cannot write: WHY".
[[noreturn]] void fail(const std::string& path, const std::string& why) {
  remove_temporary_now();
  throw IoError(path, "cannot write: " + why);
}

/// A file descriptor, closed at the end of its scope.
struct Descriptor {
  int fd = -1;
  Descriptor() = default;
  explicit Descriptor(int f) : fd(f) {}
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
};

// A temporary's name: ".eomgen-tmp-", the writer's pid, six random characters, "-", then as
// much of the target's name as fits in the directory's limit on a name (NAME_MAX, 255 bytes on
// Linux's file systems), so that any name the target may have, its temporary may have too. The
// target's name and the pid are only for a person reading the directory; what makes the name
// unique is the random part (the file is created with O_EXCL, and another name drawn if it
// exists).
//
// A writer holds an exclusive flock() on its temporary from just after creating it until after
// the rename. A temporary whose writer could not remove it (SIGKILL, a crash of the machine) is
// removed by the next write into its directory, which takes it for a leftover only if it can
// lock it: the kernel drops a lock when the process holding it ends, however it ends. So the
// liveness test is the lock, not the pid in the name: a dead writer's pid taken by another
// process does not keep its leftover, a live writer's temporary is never taken for a dead one's
// (whatever pids it shares with processes of other pid namespaces, containers writing into one
// directory), and a stopped writer still holds its lock.
constexpr std::string_view temporary_prefix = ".eomgen-tmp-";
constexpr std::size_t random_length = 6;
constexpr char random_alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

std::string temporary_name_for(const std::string& target, std::size_t limit) {
  std::random_device random;
  std::string name = std::string(temporary_prefix) + std::to_string(::getpid()) + "-";
  for (std::size_t k = 0; k < random_length; ++k) name += random_alphabet[random() % (sizeof random_alphabet - 1)];
  name += '-';
  if (name.size() >= limit) return name;
  std::size_t keep = std::min(limit - name.size(), target.size());
  // Not in the middle of a UTF-8 character: a continuation byte (10xxxxxx) at the cut goes with
  // the character it belongs to.
  while (keep > 0 && keep < target.size() && (static_cast<unsigned char>(target[keep]) & 0xC0) == 0x80) --keep;
  return name + target.substr(0, keep);
}

/// True if `name` has the form temporary_name_for gives.
bool is_temporary_name(std::string_view name) {
  if (name.substr(0, temporary_prefix.size()) != temporary_prefix) return false;
  std::size_t i = temporary_prefix.size();
  const std::size_t digits = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i == digits || i >= name.size() || name[i] != '-') return false;
  ++i;
  for (std::size_t k = 0; k < random_length; ++k, ++i)
    if (i >= name.size() || std::strchr(random_alphabet, name[i]) == nullptr) return false;
  return i < name.size() && name[i] == '-';
}

/// Takes the lock on a temporary just created: false if a sweep of another run (below) took it
/// for a leftover in the moment before, and so removes it or has removed it.
bool lock_temporary(int fd) {
  // On a file system without locks (ENOLCK, EINVAL, EOPNOTSUPP) a sweep cannot lock either, and
  // so removes nothing: the write goes on unlocked.
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) return errno != EWOULDBLOCK;
  struct stat st {};
  return ::fstat(fd, &st) != 0 || st.st_nlink > 0;
}

/// Removes the leftovers in `directory`: temporaries (by their name's form) that are regular
/// files of this user and that no writer holds locked. Best effort: what it cannot open, lock or
/// remove stays.
void sweep_leftovers(int directory) {
  const int scan = ::openat(directory, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (scan < 0) return;
  DIR* entries = ::fdopendir(scan);
  if (entries == nullptr) {
    ::close(scan);
    return;
  }
  const uid_t user = ::geteuid();
  while (const dirent* e = ::readdir(entries)) {
    if (!is_temporary_name(e->d_name)) continue;
    const Descriptor leftover(::openat(directory, e->d_name, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
    struct stat st {}, now {};
    if (leftover.fd < 0 || ::fstat(leftover.fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != user) continue;
    if (::flock(leftover.fd, LOCK_SH | LOCK_NB) != 0) continue;  // its writer is alive
    // Still the file locked (not renamed away by its writer meanwhile, and nothing else in its place).
    if (::fstatat(directory, e->d_name, &now, AT_SYMLINK_NOFOLLOW) == 0 && now.st_dev == st.st_dev && now.st_ino == st.st_ino)
      ::unlinkat(directory, e->d_name, 0);
  }
  ::closedir(entries);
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
  const std::string name = target.filename().string();
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  if (is_temporary_name(name))
    throw IoError(path, "cannot write: the name has the form of eomgen's temporaries (" + std::string(temporary_prefix) +
                            "PID-XXXXXX-...), which later runs remove");
  const Descriptor directory(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (directory.fd < 0) throw IoError(path, "cannot create a file in " + dir + ": " + reason(errno));
  long limit = ::fpathconf(directory.fd, _PC_NAME_MAX);
  if (limit <= 0 || limit > NAME_MAX) limit = NAME_MAX;

  sweep_leftovers(directory.fd);

  install_cleanup_handlers();
  // Whatever leaves this function before the rename (an exception of any kind) removes the
  // temporary, while the directory's descriptor is still open.
  struct RemoveOnExit {
    ~RemoveOnExit() { remove_temporary_now(); }
  } const remove_on_exit;
  Descriptor file;
  for (int attempt = 0;; ++attempt) {
    const std::string temporary = temporary_name_for(name, static_cast<std::size_t>(limit));
    {
      const SignalsBlocked blocked;
      file.fd = ::openat(directory.fd, temporary.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
      if (file.fd < 0 && errno == EEXIST && attempt < 100) continue;
      if (file.fd < 0) throw IoError(path, "cannot create a file in " + dir + ": " + reason(errno));
      std::memcpy(temporary_name, temporary.c_str(), temporary.size() + 1);
      temporary_dir = directory.fd;
    }
    if (lock_temporary(file.fd)) break;
    {
      const SignalsBlocked blocked;
      temporary_dir = -1;  // the sweep that took it removes it
    }
    ::close(file.fd);
    file.fd = -1;
    if (attempt >= 100) throw IoError(path, "cannot create a file in " + dir + ": other runs kept removing it");
  }
  // The lock belongs to the open file, which this second descriptor keeps open, and so locked,
  // until after the rename.
  const Descriptor lock(::fcntl(file.fd, F_DUPFD_CLOEXEC, 0));
  if (lock.fd < 0) fail(path, reason(errno));
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(file.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, reason(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(file.fd) != 0 && errno != EINVAL) fail(path, reason(errno));  // EINVAL: no sync on this file system
  const int closed = ::close(file.fd);
  file.fd = -1;
  if (closed != 0) fail(path, reason(errno));
  test_delay_before_rename();
  // The target's permissions only now: until then the temporary is its owner's to read, so that a
  // sweep can open it to test its lock if this process is killed.
  if (::fchmod(lock.fd, mode) != 0) fail(path, reason(errno));
  {
    const SignalsBlocked blocked;
    if (::renameat(directory.fd, temporary_name, directory.fd, name.c_str()) != 0) fail(path, reason(errno));
    temporary_dir = -1;
  }
  // The rename itself survives a crash once the directory is synced; a failure here loses nothing
  // that was not already written.
  ::fsync(directory.fd);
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
