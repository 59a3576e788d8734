// The command line's output: files written atomically, stdout checked. Every failure is an
// eomgen::IoError naming the path and saying why (strerror).
#pragma once

#include <csignal>
#include <string>
#include <utility>
#include <vector>

namespace eomgen::cli {

/// The signals on which the command line removes its temporaries: every signal a handler can
/// catch whose default action ends the process (SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGUSR1,
/// SIGPIPE, SIGALRM, SIGXCPU, ..., the real-time signals). The signal then ends the process as it
/// would have. SIGKILL cannot be caught: write_atomically sweeps what it leaves behind.
const std::vector<int>& cleanup_signals();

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

/// The actions a signal had before install_cleanup_handler, to restore.
using SavedActions = std::vector<std::pair<int, struct sigaction>>;

/// Sets `handler` on each cleanup signal whose action is the default, with SA_RESETHAND and every
/// cleanup signal blocked while it runs. A signal that is ignored stays ignored (as under nohup),
/// and one that has a handler keeps it (a sanitizer's, for one). The handler ends with
/// end_by_signal. Returns the actions it replaced.
SavedActions install_cleanup_handler(void (*handler)(int));
void restore_actions(const SavedActions& saved);

/// The last step of a cleanup handler (async-signal-safe): the signal, its default action back
/// (SA_RESETHAND), raised and unblocked, ends the process, and its exit status says the signal.
void end_by_signal(int signal);

/// Writes `text` to `path` so that the path holds either its old content or all of `text`, never
/// part of it, even with concurrent runs: a unique temporary in the same directory, every write
/// checked, fsync, rename. Refuses to replace a symbolic link, a directory, a FIFO or any other
/// non-regular file, and a name of the temporaries' form. Any cleanup signal before the rename
/// removes the temporary (the signal then ends the process as it would have); a temporary left
/// by a writer that could not remove it (SIGKILL, a crash of the machine) is removed by the next
/// write into that directory, a live writer's never. The temporary's name fits wherever the
/// target's does (up to NAME_MAX bytes).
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
