#pragma once
/// \file subprocess.hpp
/// Running the `ascat` binary from a test as a user runs it: fork/exec with
/// an argument vector (no shell, so the `;` of periodic u sequences needs no
/// quoting), stdin from /dev/null, stdout and stderr to files, a timeout
/// after which the child is killed.  Header-only; tests link nothing more.
/// The binary is ASCAT_BINARY (defined by tests/CMakeLists.txt).

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace ascat::testing {

/// A directory of this test process (under gtest's TempDir), created empty
/// and removed when the process ends.
inline const std::filesystem::path& temp_dir() {
  struct Dir {
    std::filesystem::path path;
    Dir() : path(std::filesystem::path(::testing::TempDir()) / ("ascat_test_" + std::to_string(::getpid()))) {
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir d;
  return d.path;
}

/// The path `name` inside temp_dir().
inline std::string temp_path(const std::string& name) { return (temp_dir() / name).string(); }

/// The whole content of a file ("" when it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Splits a command line on white space (for arguments without spaces).
inline std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string w; in >> w;) v.push_back(w);
  return v;
}

/// Starts ASCAT_BINARY with `args`, stdout and stderr to the files named;
/// with `address_space` > 0 under that RLIMIT_AS.  Returns the child's pid.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err,
                   std::size_t address_space = 0) {
  std::vector<std::string> argv_s{ASCAT_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (address_space > 0) {
      const struct rlimit r{address_space, address_space};
      if (::setrlimit(RLIMIT_AS, &r) != 0) ::_exit(126);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Writes `bytes` to the file `path`, replacing it.
inline void spill(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// How much longer than a normal build a sanitized one runs the binary:
/// the deadlines of wait_for(), which measure nothing, stretch with it.
inline double timeout_scale() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return 4;
#else
  return 1;
#endif
}

/// Waits for `pid` at most `timeout` seconds (times timeout_scale()).  No
/// test here waits for a child to hang: one still running at the timeout is
/// killed and the test fails (the deadline turns a hang into a failure, not
/// into a stuck suite; it measures nothing).  Returns the exit status, or
/// -1 when the child was killed (by a signal or the timeout).
inline int wait_for(pid_t pid, double timeout) {
  using Clock = std::chrono::steady_clock;
  timeout *= timeout_scale();
  const auto t0 = Clock::now();
  while (true) {
    int raw = 0;
    const pid_t r = ::waitpid(pid, &raw, WNOHANG);
    if (r == pid) return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    if (r < 0) return -1;
    if (std::chrono::duration<double>(Clock::now() - t0).count() > timeout) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &raw, 0);
      ADD_FAILURE() << "still running after " << timeout << " s: killed";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

/// What a finished run printed, and how it ended.
struct RunResult {
  int status = -1;  ///< exit status, or -1 when killed by a signal or the timeout
  std::string out, err;
  double seconds = 0;  ///< wall time, for messages only
};

/// How a run is bounded.
struct RunOptions {
  double timeout = 120;           ///< seconds (wait_for)
  std::size_t address_space = 0;  ///< RLIMIT_AS of the child in bytes; 0: none
};

/// Runs ASCAT_BINARY with `args` to its end.
inline RunResult run_ascat(const std::vector<std::string>& args, const RunOptions& options = {}) {
  static int n = 0;
  const std::string out = temp_path("run" + std::to_string(n) + ".out");
  const std::string err = temp_path("run" + std::to_string(n) + ".err");
  ++n;
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  r.status = wait_for(spawn(args, out, err, options.address_space), options.timeout);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

/// run_ascat() of a command line split on white space (words()).
inline RunResult run_ascat(const std::string& args, const RunOptions& options = {}) {
  return run_ascat(words(args), options);
}

/// The command and what it printed, for a failure message.
inline std::string show(const std::string& cmd, const RunResult& r) {
  return "command: ascat " + cmd + "\nexit: " + std::to_string(r.status) + "\nstdout:\n" + r.out + "stderr:\n" + r.err;
}

/// The number of lines of `s` (its newlines).
inline std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace ascat::testing
