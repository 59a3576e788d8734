#include "cli/pdflatex.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>
#include <vector>

#include "cli/output.hpp"
#include "error.hpp"

namespace eomgen::cli {

namespace {

/// The full path of `name` on PATH, empty if it is not there.
std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// The pid of the program run_program started and has not yet waited for, for the signal
// handler below to stop.
volatile std::sig_atomic_t running_child = 0;

/// The program's name in messages: "pdflatex" for /usr/bin/pdflatex.
std::string program_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

/// Runs `argv` in `dir` (stdin, stdout and stderr on /dev/null), in a process group of its own;
/// its exit status, 128 + the signal that ended it. Past `deadline` the whole group is killed
/// (what the program started too) and an EmitError names the program and `limit`.
int run_program(const std::vector<std::string>& argv, const std::string& dir, std::chrono::steady_clock::time_point deadline,
                const std::string& limit) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  {
    const SignalsBlocked blocked;  // restored in the child too, before it runs the program
    pid = ::fork();
    if (pid > 0) {
      ::setpgid(pid, pid);  // as the child does: whichever runs first, the group exists before a kill
      running_child = pid;
    }
  }
  if (pid < 0) throw EmitError("report: " + program_name(argv[0]), std::string("cannot start: ") + std::strerror(errno));
  if (pid == 0) {
    ::setpgid(0, 0);
    if (!dir.empty() && ::chdir(dir.c_str()) != 0) ::_exit(127);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    ::setenv("SOURCE_DATE_EPOCH", "0", 0);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  // Polled, a few milliseconds at a time: a run takes seconds, and no signal handler is needed.
  int status = 0;
  pid_t waited = 0;
  auto pause = std::chrono::milliseconds(1);
  while (true) {
    waited = ::waitpid(pid, &status, WNOHANG);
    if (waited == pid || (waited < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      running_child = 0;
      throw EmitError("report: " + program_name(argv[0]), "did not finish within " + limit + "; stopped it");
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(2 * pause, std::chrono::milliseconds(50));
  }
  running_child = 0;
  if (waited < 0)
    throw EmitError("report: " + program_name(argv[0]), std::string("cannot wait for it: ") + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The temporary directory of a compilation, for the signal handler to remove: the files pdflatex
// writes there, then the directory. Set and cleared only with the signals blocked.
char latex_dir[PATH_MAX];
volatile std::sig_atomic_t has_latex_dir = 0;
constexpr const char* written_files[] = {"report.tex", "report.log", "report.aux", "report.pdf", "report.out", "texput.log"};

void remove_files(const char* dir) {
  for (const char* name : written_files) {
    char path[PATH_MAX];
    const std::size_t length = std::strlen(dir);
    if (length + 1 + std::strlen(name) + 1 > sizeof path) continue;
    std::memcpy(path, dir, length);
    path[length] = '/';
    std::memcpy(path + length + 1, name, std::strlen(name) + 1);
    ::unlink(path);
  }
  ::rmdir(dir);
}

extern "C" void remove_latex_dir(int signal) {
  if (running_child > 0) ::kill(-static_cast<pid_t>(running_child), SIGTERM);  // pdflatex (its group) stops writing there
  if (has_latex_dir) remove_files(latex_dir);
  has_latex_dir = 0;
  end_by_signal(signal);
}

/// A fresh directory under the system's temporary directory, removed with everything in it at
/// the end of its scope or by a cleanup signal; the previous handlers restored then.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string name = (std::filesystem::temp_directory_path() / "eomgen_report_XXXXXX").string();
    const SignalsBlocked blocked;
    if (::mkdtemp(name.data()) == nullptr) throw IoError(name, std::string("cannot create: ") + std::strerror(errno));
    path_ = name;
    if (name.size() < sizeof latex_dir) {
      std::memcpy(latex_dir, name.c_str(), name.size() + 1);
      has_latex_dir = 1;
    }
    old_ = install_cleanup_handler(remove_latex_dir);
  }
  ~TemporaryDirectory() {
    const SignalsBlocked blocked;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    has_latex_dir = 0;
    restore_actions(old_);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  SavedActions old_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The log's first error ("! ...") with the source line it names ("l.123"), or empty.
std::string first_error(const std::string& log) {
  std::istringstream lines(log);
  std::string line, error;
  while (std::getline(lines, line)) {
    if (error.empty()) {
      if (line.rfind("! ", 0) == 0) error = line.substr(2);
      continue;
    }
    if (line.rfind("l.", 0) == 0) {
      const std::size_t end = line.find(' ');
      return error + " (report.tex line " + line.substr(2, end == std::string::npos ? std::string::npos : end - 2) + ")";
    }
  }
  return error;
}

/// The time point `seconds` from now (a timeout too large for the clock: never).
std::chrono::steady_clock::time_point deadline_after(double seconds) {
  using clock = std::chrono::steady_clock;
  const auto now = clock::now();
  const double room = std::chrono::duration<double>(clock::time_point::max() - now).count();
  if (!(seconds < room)) return clock::time_point::max();
  return now + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
}

std::string timeout_text(double seconds) { return fmt::format("{} s (--pdflatex-timeout)", seconds); }

}  // namespace

void check_latex_tools(double timeout) {
  if (find_program("pdflatex").empty())
    throw EmitError("report", "pdflatex is not on PATH (on Debian: apt-get install texlive-latex-base texlive-pictures)");
  const std::string kpsewhich = find_program("kpsewhich");
  if (kpsewhich.empty()) throw EmitError("report", "kpsewhich is not on PATH (on Debian: apt-get install texlive-binaries)");
  if (run_program({kpsewhich, "pgfplots.sty"}, "", deadline_after(timeout), timeout_text(timeout)) != 0)
    throw EmitError("report", "the LaTeX package pgfplots is not installed (on Debian: apt-get install texlive-pictures)");
}

std::string compile_latex(const std::string& tex, double timeout) {
  const auto deadline = deadline_after(timeout);
  const std::string pdflatex = find_program("pdflatex");
  if (pdflatex.empty()) throw EmitError("report", "pdflatex is not on PATH (on Debian: apt-get install texlive-latex-base)");
  const TemporaryDirectory dir;
  const std::string source = dir.path() + "/report.tex";
  {
    std::ofstream out(source, std::ios::binary);
    out << tex;
    out.close();
    if (!out) throw IoError(source, "cannot write");
  }
  for (int run = 0; run < 3; ++run) {
    const int status = run_program({pdflatex, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "report.tex"}, dir.path(),
                                   deadline, timeout_text(timeout));
    const std::string log = read_file(dir.path() + "/report.log");
    if (status != 0 || !std::filesystem::exists(dir.path() + "/report.pdf")) {
      const std::string error = first_error(log);
      throw EmitError("report: pdflatex", !error.empty() ? error
                                          : log.empty()  ? "exited with status " + std::to_string(status) + " and wrote no log"
                                                         : "exited with status " + std::to_string(status) + " and wrote no PDF");
    }
    if (log.find("Rerun to get") == std::string::npos && log.find("Label(s) may have changed") == std::string::npos) break;
  }
  return read_file(dir.path() + "/report.pdf");
}

void check_png_tools() {
  if (find_program("pdftoppm").empty()) throw EmitError("--plot", "pdftoppm is not on PATH, which a PNG needs (on Debian: apt-get install poppler-utils)");
}

std::string pdf_to_png(const std::string& pdf, int dpi, double timeout) {
  const std::string pdftoppm = find_program("pdftoppm");
  if (pdftoppm.empty()) check_png_tools();
  const TemporaryDirectory dir;
  {
    std::ofstream out(dir.path() + "/plot.pdf", std::ios::binary);
    out << pdf;
    out.close();
    if (!out) throw IoError(dir.path() + "/plot.pdf", "cannot write");
  }
  const int status = run_program({pdftoppm, "-png", "-r", std::to_string(dpi), "-singlefile", "plot.pdf", "plot"}, dir.path(),
                                 deadline_after(timeout), fmt::format("{} s", timeout));
  if (status != 0 || !std::filesystem::exists(dir.path() + "/plot.png"))
    throw EmitError("--plot: pdftoppm", "exited with status " + std::to_string(status) + " and wrote no PNG");
  return read_file(dir.path() + "/plot.png");
}

std::string today() {
  std::time_t now = std::time(nullptr);
  bool utc = false;
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (end != epoch && *end == '\0' && seconds >= 0) now = static_cast<std::time_t>(seconds), utc = true;
  }
  std::tm tm{};
  if (utc ? gmtime_r(&now, &tm) == nullptr : localtime_r(&now, &tm) == nullptr) return "";
  static const char* months[] = {"January", "February", "March",     "April",   "May",      "June",
                                 "July",    "August",   "September", "October", "November", "December"};
  return fmt::format("{} {} {}", tm.tm_mday, months[tm.tm_mon], tm.tm_year + 1900);
}

}  // namespace eomgen::cli
