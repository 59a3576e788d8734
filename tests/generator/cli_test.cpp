// The command line as a user meets it: --version, usage errors, the output checks (stdout, -o,
// what sits at the output path), atomic writes under concurrent runs and signals, a read-only
// output directory, the closed form's limits in print and verify, and the banner's command.
#include <doctest/doctest.h>
#include <dirent.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/robot_files.hpp"

extern char** environ;

#ifdef EOMGEN_CLI
namespace fs = std::filesystem;
using eomgen::testing::read_text;
using eomgen::testing::run;

namespace {

const std::string cli = EOMGEN_CLI;

/// A fresh directory under /tmp for one test, removed at the end (unique per run, so the g++
/// and clang++ builds' tests never share one).
struct TempDir {
  fs::path path;
  TempDir() {
    char name[] = "/tmp/eomgen_cli_test_XXXXXX";
    REQUIRE(::mkdtemp(name) != nullptr);
    path = name;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// The names in `dir` (without . and ..), sorted.
std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct Result {
  int status;
  std::string out, err;
};

/// Runs `args` through the shell with eomgen in front, capturing stdout and stderr.
Result run_cli(const TempDir& tmp, const std::string& args) {
  const std::string out = tmp / "..stdout", err = tmp / "..stderr";
  const int status = run("'" + cli + "' " + args + " >'" + out + "' 2>'" + err + "'");
  Result r{status, read_text(out), read_text(err)};
  fs::remove(out);
  fs::remove(err);
  return r;
}

/// One line on stderr that starts with "eomgen: " or the file's location.
bool one_line(const std::string& err) { return !err.empty() && err.find('\n') == err.size() - 1; }

/// The signals that end a process by default and that a handler can catch (less the faults,
/// which a process raises on itself): each removes eomgen's temporary.
std::vector<int> ending_signals() {
  return {SIGHUP, SIGINT,  SIGQUIT, SIGTERM, SIGUSR1,   SIGUSR2, SIGPIPE,     SIGALRM,
          SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGABRT, SIGRTMIN + 1, SIGRTMAX};
}

/// Starts eomgen with `args` and `env` (NAME=VALUE) added to the environment, with the signals
/// of ending_signals() at their defaults whatever the test runner set and no core files; its pid.
pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  std::vector<std::string> all{cli};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings(env);
  for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (const int s : ending_signals()) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  // SIGQUIT, SIGXCPU, SIGXFSZ and SIGABRT dump core by default: no core file in the source tree.
  struct rlimit core {};
  ::getrlimit(RLIMIT_CORE, &core);
  const struct rlimit none_core{0, core.rlim_max};
  ::setrlimit(RLIMIT_CORE, &none_core);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, cli.c_str(), nullptr, &attr, argv.data(), envp.data());
  ::setrlimit(RLIMIT_CORE, &core);
  posix_spawnattr_destroy(&attr);
  REQUIRE(error == 0);
  return pid;
}

/// True if `name` is one of eomgen's temporaries (.eomgen-tmp-PID-XXXXXX-TARGET).
bool is_temporary(const std::string& name) { return name.rfind(".eomgen-tmp-", 0) == 0; }

/// The name of the first temporary seen in `dir` within 20 s, empty if none appeared.
std::string wait_for_temporary(const std::string& dir) {
  for (int k = 0; k < 2000; ++k) {
    for (const std::string& e : entries(dir))
      if (is_temporary(e)) return e;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

}  // namespace

TEST_CASE("cli: --version prints the version the headers' banner gives") {
  const TempDir tmp;
  const Result r = run_cli(tmp, "--version");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  std::smatch m;
  REQUIRE_MESSAGE(std::regex_match(r.out, m, std::regex("eomgen ([0-9]+\\.[0-9]+\\.[0-9]+)\n")), r.out);
  REQUIRE(run_cli(tmp, "generate robots/planar_2r.yaml -o '" + tmp.path.string() + "'").status == 0);
  CHECK(read_text(tmp / "planar_2r.hpp").find("// Generated by eomgen " + m[1].str() + " from ") != std::string::npos);
}

TEST_CASE("cli: a usage error is one line on stderr, status 2, nothing on stdout") {
  const TempDir tmp;
  for (const std::string args : {"", "info", "info robots/planar_2r.yaml --no-such-option", "verify robots/planar_2r.yaml --samples 0",
                                 "print robots/planar_2r.yaml --format html", "frobnicate",
                                 "verify robots/planar_2r.yaml --closed-form --structured-only"}) {
    const Result r = run_cli(tmp, args);
    CAPTURE(args);
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(one_line(r.err));
    CHECK(r.err.rfind("eomgen: ", 0) == 0);
  }
  // The line names the subcommand's help.
  CHECK(run_cli(tmp, "info").err.find("eomgen info --help") != std::string::npos);
  CHECK(run_cli(tmp, "--help").status == 0);
}

TEST_CASE("cli: -o at a file, or under one, is refused before any work, in one line") {
  const TempDir tmp;
  const std::string file = tmp / "afile";
  std::ofstream(file) << "keep";
  Result r = run_cli(tmp, "generate robots/planar_2r.yaml -o '" + file + "'");
  CHECK(r.status == 2);
  CHECK(one_line(r.err));
  CHECK(r.err == "eomgen: " + file + ": is not a directory (-o names the directory NAME.hpp is written into)\n");
  r = run_cli(tmp, "generate robots/planar_2r.yaml -o '" + file + "/sub'");
  CHECK(r.status == 2);
  CHECK(r.err == "eomgen: " + file + "/sub: cannot create the directory: " + file + " is not a directory\n");
  CHECK(read_text(file) == "keep");
  CHECK(entries(tmp.path.string()) == std::vector<std::string>{"afile"});
}

TEST_CASE("cli: output lost on stdout is an error with its reason") {
  if (!fs::exists("/dev/full")) return;
  const TempDir tmp;
  for (const std::string command : {"info", "print", "verify --samples 2"}) {
    const std::string err = tmp / "err";
    const int status = run("'" + cli + "' " + command + " robots/planar_2r.yaml >/dev/full 2>'" + err + "'");
    CAPTURE(command);
    CHECK(status == 2);
    CHECK(read_text(err) == "eomgen: stdout: cannot write: " + std::string(std::strerror(ENOSPC)) + "\n");
  }
}

TEST_CASE("cli: a write that fails says why") {
  const TempDir tmp;
  const std::string target = tmp / "missing/robot.yaml";
  const Result r = run_cli(tmp, "convert robots/planar_2r.yaml -o '" + target + "'");
  CHECK(r.status == 2);
  CHECK(r.err == "eomgen: " + target + ": cannot create a file in " + tmp / "missing" + ": " + std::strerror(ENOENT) + "\n");
}

TEST_CASE("cli: a link, FIFO or directory at the output path is refused and left as it is") {
  const TempDir tmp;
  const std::string header = tmp / "planar_2r.hpp", elsewhere = tmp / "elsewhere.txt";
  std::ofstream(elsewhere) << "keep";
  const auto generate = [&] { return run_cli(tmp, "generate robots/planar_2r.yaml -o '" + tmp.path.string() + "'"); };

  SUBCASE("a symbolic link") {
    fs::create_symlink(elsewhere, header);
    const Result r = generate();
    CHECK(r.status == 2);
    CHECK(r.err == "eomgen: " + header + ": is a symbolic link; eomgen does not replace one (remove it, or write to its target)\n");
    CHECK(fs::is_symlink(header));
  }
  SUBCASE("a FIFO") {
    REQUIRE(::mkfifo(header.c_str(), 0600) == 0);
    const Result r = generate();
    CHECK(r.status == 2);
    CHECK(r.err.find("is not a regular file (a FIFO, socket or device)") != std::string::npos);
    CHECK(fs::is_fifo(header));
  }
  SUBCASE("a directory") {
    fs::create_directory(header);
    const Result r = generate();
    CHECK(r.status == 2);
    CHECK(r.err == "eomgen: " + header + ": is a directory\n");
    CHECK(fs::is_directory(header));
  }
  CHECK(read_text(elsewhere) == "keep");
  CHECK(entries(tmp.path.string()) == std::vector<std::string>{"elsewhere.txt", "planar_2r.hpp"});  // no temporary
}

TEST_CASE("cli: eight concurrent generate runs into one directory leave one whole header") {
  const TempDir tmp;
  const std::string reference = tmp / "reference", out = tmp / "out";
  REQUIRE(run_cli(tmp, "generate robots/scara.yaml -o '" + reference + "'").status == 0);
  const std::string expected = read_text(reference + "/scara.hpp");
  REQUIRE(!expected.empty());
  std::string script;
  for (int k = 0; k < 8; ++k)
    script += "('" + cli + "' generate robots/scara.yaml -o '" + out + "' 2>>'" + tmp / "err" + "'; echo $? >'" +
              tmp / ("status" + std::to_string(k)) + "') & ";
  script += "wait; touch '" + tmp / "done" + "'";
  REQUIRE(run("(" + script + ") &") == 0);
  // While they run, the header is either absent or whole.
  int reads = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (!fs::exists(tmp / "done") && std::chrono::steady_clock::now() < deadline) {
    const std::string now = read_text(out + "/scara.hpp");
    if (!now.empty()) {
      ++reads;
      CHECK(now == expected);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  REQUIRE(fs::exists(tmp / "done"));
  MESSAGE(reads << " reads of the header while the runs wrote it");
  for (int k = 0; k < 8; ++k) CHECK(read_text(tmp / ("status" + std::to_string(k))) == "0\n");
  CHECK(read_text(tmp / "err").empty());
  CHECK(read_text(out + "/scara.hpp") == expected);
  CHECK(entries(out) == std::vector<std::string>{"scara.hpp"});
}

TEST_CASE("cli: any signal that ends the process between the write and the rename leaves no temporary and the old header") {
  const TempDir base;
  REQUIRE(run_cli(base, "generate robots/planar_2r.yaml --name old -o '" + base / "out" + "'").status == 0);
  const std::string old = read_text(base / "out/old.hpp");
  for (const int signal : ending_signals()) {
    CAPTURE(signal);
    const TempDir tmp;
    const std::string dir = tmp / "out";
    fs::create_directory(dir);
    fs::copy_file(base / "out/old.hpp", dir + "/planar_2r.hpp");
    // The test hook holds the written temporary for 20 s before the rename.
    const pid_t pid = spawn({"generate", "robots/planar_2r.yaml", "-o", dir}, {"EOMGEN_TEST_RENAME_DELAY_MS=20000"});
    CHECK_MESSAGE(!wait_for_temporary(dir).empty(), "the temporary never appeared");
    REQUIRE(::kill(pid, signal) == 0);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == signal);
    CHECK(entries(dir) == std::vector<std::string>{"planar_2r.hpp"});
    CHECK(read_text(dir + "/planar_2r.hpp") == old);
  }
}

TEST_CASE("cli: a temporary left by SIGKILL is removed by the next write into its directory") {
  const TempDir tmp;
  const std::string dir = tmp / "out";
  fs::create_directory(dir);
  const pid_t pid = spawn({"generate", "robots/planar_2r.yaml", "-o", dir}, {"EOMGEN_TEST_RENAME_DELAY_MS=20000"});
  const std::string leftover = wait_for_temporary(dir);
  REQUIRE(!leftover.empty());
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(WTERMSIG(status) == SIGKILL);
  CHECK(entries(dir) == std::vector<std::string>{leftover});
  CHECK(leftover.rfind(".eomgen-tmp-" + std::to_string(pid) + "-", 0) == 0);
  // What has the form but is not a temporary a writer left (a directory), and what has not the
  // form, stay.
  const std::string not_a_file = ".eomgen-tmp-1-abcdef-x";
  fs::create_directory(dir + "/" + not_a_file);
  std::ofstream(dir + "/.eomgen-tmp-x") << "mine";
  // Another run into that directory, of another file (convert), removes the leftover.
  const Result r = run_cli(tmp, "convert robots/planar_2r.yaml -o '" + dir + "/r.yaml'");
  CHECK(r.status == 0);
  CHECK(entries(dir) == std::vector<std::string>{".eomgen-tmp-1-abcdef-x", ".eomgen-tmp-x", "r.yaml"});
}

TEST_CASE("cli: a live writer's temporary is not removed by another run writing into its directory") {
  const TempDir tmp;
  const std::string dir = tmp / "out";
  fs::create_directory(dir);
  const pid_t pid = spawn({"generate", "robots/planar_2r.yaml", "-o", dir}, {"EOMGEN_TEST_RENAME_DELAY_MS=20000"});
  const std::string live = wait_for_temporary(dir);
  REQUIRE(!live.empty());
  const std::string written = read_text(dir + "/" + live);
  const Result r = run_cli(tmp, "generate robots/planar_2r.yaml --name other -o '" + dir + "'");
  CHECK(r.status == 0);
  CHECK(entries(dir) == std::vector<std::string>{live, "other.hpp"});
  CHECK(read_text(dir + "/" + live) == written);
  // A stopped writer still holds its temporary.
  REQUIRE(::kill(pid, SIGSTOP) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, WUNTRACED) == pid);
  CHECK(run_cli(tmp, "generate robots/planar_2r.yaml --name third -o '" + dir + "'").status == 0);
  CHECK(entries(dir) == std::vector<std::string>{live, "other.hpp", "third.hpp"});
  REQUIRE(::kill(pid, SIGTERM) == 0);
  REQUIRE(::kill(pid, SIGCONT) == 0);
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(entries(dir) == std::vector<std::string>{"other.hpp", "third.hpp"});
}

TEST_CASE("cli: an output name of the temporaries' form is refused") {
  const TempDir tmp;
  const std::string path = tmp / ".eomgen-tmp-12-abcdef-r.yaml";
  const Result r = run_cli(tmp, "convert robots/planar_2r.yaml -o '" + path + "'");
  CHECK(r.status == 2);
  CHECK(r.err == "eomgen: " + path +
                     ": cannot write: the name has the form of eomgen's temporaries (.eomgen-tmp-PID-XXXXXX-...), which later "
                     "runs remove\n");
  CHECK(entries(tmp.path.string()).empty());
}

TEST_CASE("cli: an output name as long as the file system allows (255 bytes) is written, its temporary shortened") {
  const TempDir tmp;
  REQUIRE(run_cli(tmp, "convert robots/planar_2r.yaml -o '" + tmp / "short.yaml" + "'").status == 0);
  const std::string expected = read_text(tmp / "short.yaml");
  REQUIRE(::pathconf(tmp.path.c_str(), _PC_NAME_MAX) == 255);
  // ASCII, and three-byte characters (the euro sign) that the temporary's cut must not split.
  std::string euros;
  for (int k = 0; k < 83; ++k) euros += "\u20ac";
  for (const std::string& name : {std::string(250, 'a') + ".yaml", "x" + euros + ".yaml"}) {
    REQUIRE(name.size() == 255);
    const std::string dir = tmp / ("out" + std::to_string(name.size() + static_cast<std::size_t>(name[0])));
    fs::create_directory(dir);
    const Result r = run_cli(tmp, "convert robots/planar_2r.yaml -o '" + dir + "/" + name + "'");
    CAPTURE(r.err);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(entries(dir) == std::vector<std::string>{name});
    CHECK(read_text(dir + "/" + name) == expected);
    // The temporary, seen in the test hook's window: within the limit, the target's name cut at a
    // character's boundary.
    const pid_t pid = spawn({"convert", "robots/planar_2r.yaml", "-o", dir + "/" + name}, {"EOMGEN_TEST_RENAME_DELAY_MS=20000"});
    const std::string temporary = wait_for_temporary(dir);
    REQUIRE(::kill(pid, SIGTERM) == 0);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(!temporary.empty());
    CHECK(temporary.size() <= 255);
    CHECK(temporary.size() >= 253);  // at most a character's other two bytes left out
    const std::string prefix = ".eomgen-tmp-" + std::to_string(pid) + "-";
    REQUIRE(temporary.rfind(prefix, 0) == 0);
    const std::string kept = temporary.substr(prefix.size() + 7);
    CHECK(name.rfind(kept, 0) == 0);
    CHECK((static_cast<unsigned char>(name[kept.size()]) & 0xC0) != 0x80);
    CHECK(entries(dir) == std::vector<std::string>{name});
  }
  // One byte more is the file system's refusal, said as such, and nothing is written.
  const std::string too_long = tmp / std::string(256, 'a');
  const Result r = run_cli(tmp, "convert robots/planar_2r.yaml -o '" + too_long + "'");
  CHECK(r.status == 2);
  CHECK(r.err == "eomgen: " + too_long + ": cannot write: " + std::strerror(ENAMETOOLONG) + "\n");
}

TEST_CASE("cli: a description or a log that is a directory, a FIFO or a socket is refused as such by every command") {
  const TempDir tmp;
  const std::string yaml_dir = tmp / "x.yaml", urdf_dir = tmp / "y.urdf", fifo = tmp / "f.yaml", socket_path = tmp / "s.urdf";
  fs::create_directory(yaml_dir);
  fs::create_directory(urdf_dir);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const int sock = ::socket(AF_UNIX, SOCK_STREAM, 0);
  REQUIRE(sock >= 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  REQUIRE(socket_path.size() < sizeof address.sun_path);
  std::memcpy(address.sun_path, socket_path.c_str(), socket_path.size() + 1);
  REQUIRE(::bind(sock, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
  const std::string out = tmp / "out";
  const std::vector<std::pair<std::string, std::string>> inputs{
      {yaml_dir, "is a directory"}, {urdf_dir, "is a directory"},
      {fifo, "is not a regular file: it is a FIFO"},  // a pipe's bytes come only once; generate reads twice
      {socket_path, "is not a regular file: it is a socket"}};
  for (const auto& [input, why] : inputs) {
    // Each command that reads a description, with what else it needs (identify's log is read
    // after the description).
    const std::vector<std::pair<std::string, std::string>> commands{
        {"info", ""},       {"convert", "-o '" + out + "'"},  {"print", ""},
        {"report", "--latex -o '" + out + ".tex'"},           {"verify", ""},
        {"generate", "-o '" + out + "'"},                     {"identify", "log.csv"},
        {"excite", "-o '" + out + "'"}};
    for (const auto& entry : commands) {
      const std::string& command = entry.first;  // a named reference: doctest's CAPTURE takes no structured binding
      CAPTURE(command);
      const Result r = run_cli(tmp, command + " '" + input + "' " + entry.second);
      CHECK(r.status == 2);
      CHECK(r.err == input + ": " + why + " (expected a robot description file)\n");
      CHECK(r.out.empty());
      CHECK(!fs::exists(out));
    }
  }
  ::close(sock);
  // A log: a directory or a socket is refused; a pipe is read (once, as a stream). The log: a
  // trajectory of excite's with torques added.
  REQUIRE(run_cli(tmp, "excite robots/planar_2r.yaml --harmonics 2 --period 1 --rate 20 -o '" + tmp / "excite.csv" + "'").status == 0);
  std::istringstream lines(read_text(tmp / "excite.csv"));
  std::string line, log;
  for (int k = 0; std::getline(lines, line); ++k) log += line + (k == 0 ? ",tau1,tau2\n" : "," + std::to_string(k % 3) + ",0.25\n");
  std::ofstream(tmp / "log.csv") << log;
  const Result file = run_cli(tmp, "identify robots/planar_2r.yaml '" + tmp / "log.csv" + "'");
  CAPTURE(file.err);
  REQUIRE(file.status == 0);
  const std::string log_fifo = tmp / "pipe.csv";
  REQUIRE(::mkfifo(log_fifo.c_str(), 0600) == 0);
  const std::string piped = tmp / "piped";
  CHECK(eomgen::testing::run("cat '" + tmp / "log.csv" + "' > '" + log_fifo + "' & '" + cli + "' identify robots/planar_2r.yaml '" +
                             log_fifo + "' > '" + piped + "'") == 0);
  CHECK(read_text(piped) == file.out);
  for (const auto& [input, why] : {std::pair{yaml_dir, "is a directory"}, std::pair{socket_path, "is not a regular file: it is a socket"}}) {
    const Result r = run_cli(tmp, "identify robots/planar_2r.yaml '" + input + "'");
    CHECK(r.status == 2);
    CHECK(r.err == "eomgen: " + input + ": cannot read: " + why + "\n");
  }
}

TEST_CASE("cli: a read-only output directory is a clear error and nothing is written") {
  // As a user, a directory without write permission. As root (CI's containers) permissions do
  // not stop a write and a read-only bind mount needs privileges a container lacks, so a
  // directory of sysfs, where nobody can create a file, stands in for it.
  const TempDir tmp;
  std::string dir = tmp / "readonly";
  if (::geteuid() != 0) {
    fs::create_directory(dir);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  } else {
    dir = "/sys/kernel";
    if (!fs::is_directory(dir) || ::access(dir.c_str(), F_OK) != 0) {
      MESSAGE("no sysfs: the read-only directory is not tested");
      return;
    }
  }
  const Result r = run_cli(tmp, "generate robots/planar_2r.yaml -o " + dir);
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(one_line(r.err));
  const std::string prefix = "eomgen: " + dir + "/planar_2r.hpp: cannot create a file in " + dir + ": ";
  CHECK(r.err.rfind(prefix, 0) == 0);
  CHECK((r.err == prefix + std::strerror(EACCES) + "\n" || r.err == prefix + std::strerror(EROFS) + "\n"));
  CHECK(!fs::exists(dir + "/planar_2r.hpp"));
}

TEST_CASE("cli: the banner's command carries --tip and a quoted path, and gives the same header again") {
  const TempDir tmp;
  const std::string urdf = std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/double_pendulum.urdf";
  const std::string source = tmp / "my pendulum's.urdf";
  fs::copy_file(urdf, source);
  REQUIRE(run_cli(tmp, "generate \"" + source + "\" --tip link1 --name pendulum -o '" + tmp / "a" + "'").status == 0);
  const std::string header = read_text(tmp / "a/pendulum.hpp");
  CHECK(header.find("constexpr int nv = 1;") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(header, m, std::regex("regenerate with\n//   (eomgen generate [^\n]*)\n")));
  std::string command = m[1].str();
  CHECK(command == "eomgen generate '" + tmp / "my pendulum'\\''s.urdf" + "' --tip link1 --name pendulum -o DIR");
  // Run as written, with DIR replaced and eomgen the one under test.
  command.replace(command.find("-o DIR"), 6, "-o '" + tmp / "b" + "'");
  command.replace(0, 6, "'" + cli + "'");
  REQUIRE(run("cd / && " + command) == 0);
  CHECK(read_text(tmp / "b/pendulum.hpp") == header);
}

TEST_CASE("cli: an SDF world's --model is the banner's too; without it, a world of two models is status 2 naming them") {
  const TempDir tmp;
  const std::string model = R"(<link name="base"/><link name="bob"><pose>0 0 -1 0 0 0</pose>
      <inertial><mass>1</mass><inertia><ixx>0.01</ixx><iyy>0.01</iyy><izz>0.01</izz></inertia></inertial></link>
      <joint name="hinge" type="revolute"><parent>base</parent><child>bob</child><axis><xyz>1 0 0</xyz></axis></joint>)";
  const std::string world = tmp / "lab.sdf";
  std::ofstream(world) << "<sdf version='1.9'><world name='lab'><model name='left'>" << model << "</model><model name='right'>"
                       << model << "</model></world></sdf>\n";
  const Result several = run_cli(tmp, "info '" + world + "'");
  CHECK(several.status == 2);
  CHECK(several.err.find("--model: expected a world with one model, or --model naming one, found 2 models: left, right") !=
        std::string::npos);
  REQUIRE(run_cli(tmp, "generate '" + world + "' --model right --name pendulum -o '" + tmp / "a" + "'").status == 0);
  const std::string header = read_text(tmp / "a/pendulum.hpp");
  std::smatch m;
  REQUIRE(std::regex_search(header, m, std::regex("regenerate with\n//   (eomgen generate [^\n]*)\n")));
  std::string command = m[1].str();
  CHECK(command == "eomgen generate " + world + " --model right --name pendulum -o DIR");  // quoted only where it needs
  command.replace(command.find("-o DIR"), 6, "-o '" + tmp / "b" + "'");
  command.replace(0, 6, "'" + cli + "'");
  REQUIRE(run("cd / && " + command) == 0);
  CHECK(read_text(tmp / "b/pendulum.hpp") == header);
}

TEST_CASE("cli: generate --name says what is wrong: a keyword, or not an identifier") {
  const TempDir tmp;
  const Result keyword = run_cli(tmp, "generate robots/planar_2r.yaml --name class -o '" + tmp / "out" + "'");
  CHECK(keyword.status == 2);
  CHECK(keyword.err == "eomgen: --name: expected a name that no output takes already, found 'class', a C++ keyword\n");
  const Result digit = run_cli(tmp, "generate robots/planar_2r.yaml --name 2r -o '" + tmp / "out" + "'");
  CHECK(digit.status == 2);
  CHECK(digit.err ==
        "eomgen: --name: expected an identifier of every output language (ASCII letters, digits and '_', a letter first, no "
        "'__', at most 63 characters), found '2r'\n");
  const Result global = run_cli(tmp, "generate robots/planar_2r.yaml --name sin -o '" + tmp / "out" + "'");
  CHECK(global.status == 2);
  CHECK(global.err.find("found 'sin', a name the emitted code already uses beside the robot's") != std::string::npos);
  CHECK(!fs::exists(tmp / "out"));
}

TEST_CASE("cli: eomgen_generate() in CMake takes every option of eomgen generate, and no other") {
  // The command line's options as its help lists them: a flag, or an option with a value (its
  // type after the name); -o is eomgen_generate's OUTPUT_DIR, --help is no option of a build.
  const TempDir tmp;
  const Result help = run_cli(tmp, "generate --help");
  REQUIRE(help.status == 0);
  std::set<std::string> flags, values;
  std::istringstream lines(help.out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    static const std::regex option(R"(^  (?:-[a-z],)?--([a-z-]+)( [A-Z]+)?)");
    if (!std::regex_search(line, m, option) || m[1] == "help" || m[1] == "output") continue;
    std::string keyword = m[1];
    for (char& ch : keyword) ch = ch == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    (m[2].matched ? values : flags).insert(keyword);
  }
  REQUIRE(flags.size() >= 5);
  REQUIRE(values.size() >= 5);
  // eomgen_generate()'s lists, as CMake reads cmake/eomgenGenerate.cmake.
  const std::string script = tmp / "lists.cmake";
  std::ofstream(script) << "include(\"" EOMGEN_SOURCE_DIR "/cmake/eomgenGenerate.cmake\")\n"
                        << "message(\"${EOMGEN_GENERATE_FLAGS}|${EOMGEN_GENERATE_VALUES}\")\n";
  REQUIRE(run("'" EOMGEN_CMAKE "' -P '" + script + "' > '" + tmp / "lists.txt" + "' 2>&1") == 0);
  const std::string listed = read_text(tmp / "lists.txt");
  const std::size_t bar = listed.find('|');
  REQUIRE(bar != std::string::npos);
  const auto split = [](const std::string& list) {
    std::set<std::string> out;
    std::istringstream in(list);
    for (std::string item; std::getline(in, item, ';');)
      if (!item.empty() && item != "\n") out.insert(item.back() == '\n' ? item.substr(0, item.size() - 1) : item);
    return out;
  };
  CHECK(split(listed.substr(0, bar)) == flags);
  CHECK(split(listed.substr(bar + 1)) == values);
}

TEST_CASE("cli: an internal error is status 70 and asks for a report, and nothing is written") {
  const TempDir tmp;
  const int status = run("EOMGEN_TEST_INTERNAL_ERROR=1 '" + cli + "' generate robots/planar_2r.yaml -o '" + tmp / "out" + "' 2>'" +
                         tmp / "err" + "'");
  CHECK(status == 70);
  CHECK(read_text(tmp / "err") == "eomgen: internal error, please report: EOMGEN_TEST_INTERNAL_ERROR is set\n");
  CHECK(!fs::exists(tmp / "out"));
}

#if !defined(__SANITIZE_ADDRESS__) && !(defined(__has_feature) && __has_feature(address_sanitizer))
// Out of memory for real: an address-space limit the program starts under (--version runs) but
// that generate exceeds. Not in the sanitized build, whose shadow memory needs terabytes of
// address space.
TEST_CASE("cli: out of memory is status 71 with one line, and nothing is written") {
  const TempDir tmp;
  // --version starts in about 24.5 MB of address space (the executable and its libraries mapped),
  // generate of chain12 needs far more: 28 MB between them.
  const std::string limit = "ulimit -v 28000; ";
  REQUIRE(run(limit + "'" + cli + "' --version >/dev/null") == 0);
  const int status = run("(" + limit + "exec '" + cli + "' generate robots/chain12.yaml -o '" + tmp / "out" + "') 2>'" + tmp / "err" + "'");
  CHECK(status == 71);
  CHECK(read_text(tmp / "err") == "eomgen: out of memory\n");
  CHECK(!fs::exists(fs::path(tmp / "out") / "chain12.hpp"));
}
#endif

TEST_CASE("cli: verify derives the closed form up to four joints unless asked, print and verify refuse it above six joints") {
  const TempDir tmp;
  Result r = run_cli(tmp, "verify robots/scara.yaml --samples 3");
  CHECK(r.status == 0);
  CHECK(r.out.find("closed form") != std::string::npos);
  CHECK(r.err.empty());  // stderr is not a terminal: no progress
  r = run_cli(tmp, "verify robots/scara.yaml --samples 3 --structured-only");
  CHECK(r.status == 0);
  CHECK(r.out.find("closed form") == std::string::npos);
  CHECK(r.out.find("structured") != std::string::npos);
  r = run_cli(tmp, "verify robots/puma560.yaml --samples 3");
  CHECK(r.status == 0);
  CHECK(r.out.find("closed form") == std::string::npos);
  CHECK(r.err.empty());
  for (const std::string command : {"print", "verify"}) {
    r = run_cli(tmp, command + " robots/chain12.yaml --closed-form");
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err == "eomgen: " + command +
                       " --closed-form: chain12 has 12 joints; its closed form is expected to take minutes to hours, "
                       "and gigabytes of memory (--force derives it anyway)\n");
  }
}
#endif
