#pragma once
/// \file monitor.hpp
/// The one stop mechanism of searches and simulations: a Monitor owns the
/// deadline, the interrupt flag (Ctrl-C) and the memory limit, and is the
/// StopSignal (algorithms/distribution.hpp) that long computations poll.
/// A limit reached throws LimitReached out of whatever was running -- a
/// state's expansion, an infinite distribution's enumeration, the
/// end-component analysis, the certificate writer -- to the caller that
/// installed the monitor, which turns it into a partial, labelled result.

#include "algorithms/distribution.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace ascat {

/// Why a search stopped.  `goal`: the question was answered.
/// `algorithm_failed`: the algorithm could not answer for a view
/// (AlgorithmFailure; the explorer keeps the message).
enum class StopReason { complete, max_states, max_depth, time_limit, memory_limit, interrupted, goal, algorithm_failed };
std::string to_string(StopReason r);

/// Thrown by Monitor::check() and Monitor::admit(): `reason()` is
/// time_limit, memory_limit or interrupted.
class LimitReached : public std::exception {
public:
  explicit LimitReached(StopReason r) : reason_(r), what_("limit reached: " + to_string(r)) {}
  StopReason reason() const { return reason_; }
  const char* what() const noexcept override { return what_.c_str(); }

private:
  StopReason reason_;
  std::string what_;
};

/// The figures of the progress line of a search.
struct Progress {
  double seconds = 0;  ///< of the search, over the runs before a resume too
  std::size_t states = 0, frontier = 0, transitions = 0;
};

struct MonitorOptions {
  double time_limit = 0;                         ///< seconds from construction; 0: none
  std::size_t memory_limit_bytes = 0;            ///< resident bytes of the process; 0: default_memory_limit()
  const std::atomic<bool>* interrupt = nullptr;  ///< set by a SIGINT handler
  double checkpoint_every = 0;                   ///< seconds between checkpoint_due() signals; 0: never
  std::ostream* progress = &std::cerr;           ///< where progress() writes; nullptr: nowhere
};

/// The memory limit used when none is given: the resident size now plus
/// 90 % of MemAvailable (/proc/meminfo), or less when the cgroup's
/// memory.max leaves less.  SIZE_MAX when neither can be read.  Reads two
/// files; call it once per run.
std::size_t default_memory_limit();

/// Resident and peak resident memory of this process, in bytes.
std::size_t resident_bytes();
std::size_t peak_resident_bytes();

/// The limits of a run, watched by a thread of its own: every 5 ms it reads
/// the clock, the interrupt flag and the resident size, and raises the flag
/// that poll() reads.  A poll therefore costs one load and a branch
/// wherever it is, however rarely it runs, and a limit is noticed within
/// 5 ms plus the time to the next poll.
class Monitor final : public StopSignal {
public:
  explicit Monitor(const MonitorOptions& o = {});
  ~Monitor() override;
  Monitor(const Monitor&) = delete;
  Monitor& operator=(const Monitor&) = delete;

  /// Throws LimitReached when a limit is reached.  Cost: a load and a branch.
  void poll() {
    if (raised.load(std::memory_order_relaxed)) check();
  }
  /// The slow path of poll() (StopSignal): finds which limit is reached and
  /// throws, or lowers the flag when none is (memory was freed).
  void check() override;
  /// Throws LimitReached(memory_limit) when the resident size plus `bytes`
  /// plus the reserve passes the limit (minus its margin).  Cost: a read of
  /// /proc (a few µs): call it before large allocations only.
  void admit(std::size_t bytes) override;
  /// Whether admit(bytes) would pass (no throw).
  bool fits(std::size_t bytes) const;

  /// Memory that admit() and the watchdog keep free for what must still run
  /// (the explorer keeps room for the analysis of its graph).
  void set_reserve(std::size_t bytes) { reserve_.store(bytes, std::memory_order_relaxed); }
  std::size_t reserve() const { return reserve_.load(std::memory_order_relaxed); }

  /// The limit reached now, if any, without throwing.  The deadline and the
  /// interrupt stay reached; memory may be freed.
  std::optional<StopReason> reached() const;

  /// True once the checkpoint interval has passed since the last
  /// checkpoint_written() (or the start), within 5 ms.
  bool checkpoint_due() const { return checkpoint_due_.load(std::memory_order_relaxed); }
  /// The next checkpoint is due `next_in` seconds from now (< 0: the
  /// interval of the options).
  void checkpoint_written(double next_in = -1);

  /// The progress line, at most once a second since the last line or
  /// progress_start(): time, states, frontier, transitions and their rate
  /// since then, resident memory.
  void progress(const Progress& p);
  /// A search starts (or resumes) with `transitions` already counted: the
  /// next line comes a second from now, its rate counted from these.
  void progress_start(std::size_t transitions);

  std::size_t memory_limit() const { return memory_limit_; }
  bool default_memory() const { return default_memory_; }
  double time_limit() const { return time_limit_; }
  /// Seconds since construction.
  double elapsed() const;

private:
  using Clock = std::chrono::steady_clock;
  std::size_t resident() const;
  void watch();

  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
  double time_limit_ = 0;
  double checkpoint_every_ = 0;
  const std::atomic<bool>* interrupt_ = nullptr;
  std::size_t memory_limit_ = 0;
  bool default_memory_ = false;
  std::atomic<std::size_t> reserve_{0};
  std::atomic<bool> checkpoint_due_{false};
  std::atomic<Clock::rep> next_checkpoint_{0};  ///< time_since_epoch().count()
  std::ostream* progress_ = nullptr;
  Clock::time_point last_progress_;
  std::size_t last_transitions_ = 0;
  int statm_ = -1;  ///< /proc/self/statm, kept open (pread is cheaper than open/read/close)
  struct Watchdog;
  std::unique_ptr<Watchdog> watchdog_;
};

}  // namespace ascat
