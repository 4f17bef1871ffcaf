#include "engine/io/monitor.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

namespace ascat {

std::string to_string(StopReason r) {
  switch (r) {
    case StopReason::complete: return "complete";
    case StopReason::max_states: return "max-states";
    case StopReason::max_depth: return "max-depth";
    case StopReason::time_limit: return "time-limit";
    case StopReason::memory_limit: return "memory-limit";
    case StopReason::interrupted: return "interrupted";
    case StopReason::goal: return "answered";
    case StopReason::algorithm_failed: return "algorithm-failed";
  }
  return "?";
}

namespace {

std::size_t page_size() {
  static const std::size_t p = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return p;
}

/// The resident pages of /proc/self/statm (second field) read through `fd`.
std::size_t resident_from(int fd) {
  char buf[128];
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return 0;
  buf[n] = '\0';
  unsigned long long size = 0, rss = 0;
  if (std::sscanf(buf, "%llu %llu", &size, &rss) != 2) return 0;
  return static_cast<std::size_t>(rss) * page_size();
}

/// A number in bytes from a cgroup file ("max" or unreadable: nothing).
std::optional<std::size_t> cgroup_value(const std::string& path) {
  std::ifstream in(path);
  std::string v;
  if (!(in >> v) || v == "max") return std::nullopt;
  try {
    return static_cast<std::size_t>(std::stoull(v));
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace

std::size_t resident_bytes() {
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  const std::size_t r = resident_from(fd);
  ::close(fd);
  return r;
}

std::size_t peak_resident_bytes() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;
}

std::size_t default_memory_limit() {
  std::size_t limit = std::numeric_limits<std::size_t>::max();
  const std::size_t now = resident_bytes();
  {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::size_t kib = 0;
    std::string unit;
    while (in >> key >> kib) {
      std::getline(in, unit);
      if (key == "MemAvailable:") {
        limit = now + kib / 10 * 9 * 1024;
        break;
      }
    }
  }
  // In a container the cgroup may allow less than the machine has.
  std::string group;
  {
    std::ifstream in("/proc/self/cgroup");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("0::", 0) == 0) group = line.substr(3);
    }
  }
  if (!group.empty()) {
    const std::string dir = "/sys/fs/cgroup" + (group == "/" ? std::string() : group);
    const auto max = cgroup_value(dir + "/memory.max");
    const auto current = cgroup_value(dir + "/memory.current");
    if (max && current) {
      const std::size_t free = *max > *current ? *max - *current : 0;
      limit = std::min(limit, now + free / 10 * 9);
    }
  }
  return limit;
}

struct Monitor::Watchdog {
  std::mutex mutex;
  std::condition_variable wake;
  bool quit = false;
  std::thread thread;
};

Monitor::Monitor(const MonitorOptions& o)
    : start_(Clock::now()),
      time_limit_(o.time_limit),
      checkpoint_every_(o.checkpoint_every),
      interrupt_(o.interrupt),
      memory_limit_(o.memory_limit_bytes),
      progress_(o.progress),
      last_progress_(start_),
      statm_(::open("/proc/self/statm", O_RDONLY | O_CLOEXEC)) {
  if (o.time_limit > 0) {
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.time_limit));
  }
  if (memory_limit_ == 0) {
    memory_limit_ = default_memory_limit();
    default_memory_ = true;
  }
  if (checkpoint_every_ > 0) checkpoint_written();
  // A limit reached already (Ctrl-C before the run, a deadline spent by
  // the runs before a resume) stops the first poll, not one 5 ms later.
  if (reached()) raised.store(true, std::memory_order_relaxed);
  watchdog_ = std::make_unique<Watchdog>();
  watchdog_->thread = std::thread([this] { watch(); });
}

Monitor::~Monitor() {
  {
    const std::lock_guard<std::mutex> lock(watchdog_->mutex);
    watchdog_->quit = true;
  }
  watchdog_->wake.notify_one();
  watchdog_->thread.join();
  if (statm_ >= 0) ::close(statm_);
}

void Monitor::watch() {
  // The polls of the search read one flag; this thread decides when to
  // raise it.  Every 5 ms: a clock read, an atomic load and a pread of
  // /proc (about 2 µs), 0.04 % of one core.
  std::unique_lock<std::mutex> lock(watchdog_->mutex);
  while (!watchdog_->quit) {
    if (!raised.load(std::memory_order_relaxed) && reached()) raised.store(true, std::memory_order_relaxed);
    if (checkpoint_every_ > 0 && Clock::now().time_since_epoch().count() >= next_checkpoint_.load(std::memory_order_relaxed)) {
      checkpoint_due_.store(true, std::memory_order_relaxed);
    }
    watchdog_->wake.wait_for(lock, std::chrono::milliseconds(5));
  }
}

std::size_t Monitor::resident() const { return statm_ >= 0 ? resident_from(statm_) : resident_bytes(); }

std::optional<StopReason> Monitor::reached() const {
  if (interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed)) return StopReason::interrupted;
  if (deadline_ && Clock::now() >= *deadline_) return StopReason::time_limit;
  if (!fits(0)) return StopReason::memory_limit;
  return std::nullopt;
}

void Monitor::check() {
  if (const auto r = reached()) throw LimitReached(*r);
  raised.store(false, std::memory_order_relaxed);
}

void Monitor::admit(std::size_t bytes) {
  if (!fits(bytes)) {
    raised.store(true, std::memory_order_relaxed);
    throw LimitReached(StopReason::memory_limit);
  }
}

bool Monitor::fits(std::size_t bytes) const {
  // A margin of 1/64 of the limit absorbs what is allocated between two
  // looks of the watchdog (and the allocator's own overhead).
  const std::size_t limit = memory_limit_ - memory_limit_ / 64;
  const std::size_t r = resident();
  const std::size_t reserve = reserve_.load(std::memory_order_relaxed);
  return r <= limit && bytes <= limit - r && reserve <= limit - r - bytes;
}

void Monitor::checkpoint_written(double next_in) {
  checkpoint_due_.store(false, std::memory_order_relaxed);
  const double in = next_in < 0 ? checkpoint_every_ : next_in;
  const auto next = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(in));
  next_checkpoint_.store(next.time_since_epoch().count(), std::memory_order_relaxed);
}

void Monitor::progress(const Progress& p) {
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - last_progress_).count();
  if (progress_ == nullptr || dt < 1.0) return;
  char line[200];
  std::snprintf(line, sizeof line, "[ascat] %.0fs: states %zu, frontier %zu, transitions %zu (%.0f/s), memory %zu MiB\n",
                p.seconds, p.states, p.frontier, p.transitions,
                static_cast<double>(p.transitions - last_transitions_) / dt, resident() >> 20);
  *progress_ << line << std::flush;
  last_progress_ = now;
  last_transitions_ = p.transitions;
}

void Monitor::progress_start(std::size_t transitions) {
  last_progress_ = Clock::now();
  last_transitions_ = transitions;
}

double Monitor::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

}  // namespace ascat
