#include "cli/job_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace ascat::cli {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The children running now, so that an interrupt reaches them even when
/// only this process received it (kill -INT), not the whole process group.
class Children {
public:
  void add(pid_t p) {
    std::lock_guard<std::mutex> l(m_);
    pids_.insert(p);
  }
  void remove(pid_t p) {
    std::lock_guard<std::mutex> l(m_);
    pids_.erase(p);
  }
  void interrupt_all() {
    std::lock_guard<std::mutex> l(m_);
    for (pid_t p : pids_) ::kill(p, SIGINT);
  }

private:
  std::mutex m_;
  std::set<pid_t> pids_;
};

/// Runs one child to its end: stdout and stderr go to two temporary files
/// (files, not pipes: a child that prints much can never block on a full
/// pipe nobody reads), read back afterwards.
void run_child(const RunnerOptions& o, Children& children, ProcessRun& r) {
  std::string out_path = o.directory + "/.ascat-job-out.XXXXXX", err_path = o.directory + "/.ascat-job-err.XXXXXX";
  const int out_fd = ::mkstemp(out_path.data());
  const int err_fd = ::mkstemp(err_path.data());
  if (out_fd < 0 || err_fd < 0) {
    if (out_fd >= 0) ::close(out_fd), ::unlink(out_path.c_str());
    if (err_fd >= 0) ::close(err_fd), ::unlink(err_path.c_str());
    throw std::runtime_error("cannot create a temporary file in '" + o.directory + "': " + std::strerror(errno));
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out_fd, 1);
  posix_spawn_file_actions_adddup2(&fa, err_fd, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addchdir_np(&fa, o.directory.c_str());
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(o.program.c_str()));
  for (const std::string& a : r.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int e = ::posix_spawn(&pid, o.program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(out_fd);
  ::close(err_fd);
  if (e != 0) {
    ::unlink(out_path.c_str());
    ::unlink(err_path.c_str());
    throw std::runtime_error("cannot start '" + o.program + "': " + std::strerror(e));
  }
  children.add(pid);
  int ws = 0;
  while (::waitpid(pid, &ws, 0) < 0 && errno == EINTR) {
  }
  children.remove(pid);
  r.ran = true;
  r.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  ::unlink(out_path.c_str());
  ::unlink(err_path.c_str());
}

}  // namespace

std::string own_executable() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error(std::string("cannot read /proc/self/exe: ") + std::strerror(errno));
  return std::string(buf, static_cast<std::size_t>(n));
}

void run_all(const std::vector<Task>& tasks, const RunnerOptions& o) {
  Children children;
  std::mutex m;
  std::condition_variable cv;
  std::size_t next = 0, finished = 0, running = 0;
  std::string failure;  // the first child that could not be started
  auto stopped = [&] { return o.interrupt && o.interrupt->load(); };
  auto worker = [&] {
    for (;;) {
      std::size_t k;
      {
        std::lock_guard<std::mutex> l(m);
        if (next >= tasks.size() || stopped() || !failure.empty()) return;
        k = next++;
        ++running;
      }
      try {
        tasks[k]([&](ProcessRun& r) {
          if (!stopped()) run_child(o, children, r);
        });
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> l(m);
        if (failure.empty()) failure = e.what();
      }
      {
        std::lock_guard<std::mutex> l(m);
        --running;
        ++finished;
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < std::max<std::size_t>(1, o.jobs); ++i) pool.emplace_back(worker);
  bool forwarded = false;
  {
    std::unique_lock<std::mutex> l(m);
    while (!(running == 0 && (next >= tasks.size() || stopped() || !failure.empty()))) {
      cv.wait_for(l, std::chrono::seconds(1));
      if (stopped() && !forwarded) {
        forwarded = true;
        children.interrupt_all();
      }
      if (o.progress) o.progress(finished, tasks.size(), running);
    }
  }
  for (std::thread& t : pool) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace ascat::cli
