#pragma once
/// \file distribution.hpp
/// Exact outcome distributions of an algorithm's Compute.

#include "geometry/point.hpp"

#include <atomic>
#include <cstddef>
#include <vector>

namespace ascat {

/// \name Stopping long computations
/// A search or a simulation installs a StopSignal for its thread
/// (StopScope).  Long loops below it -- the enumeration of an infinite
/// distribution (add_merged), the successor generator, the analyses -- call
/// poll_stop(), which costs a thread-local load, the load of one flag and a
/// branch.  Whoever watches the limits (a watchdog thread) raises the flag;
/// the poll then calls check(), which throws to unwind the computation to
/// whoever installed the signal.  Before a large allocation they call
/// admit_allocation(), which lets the signal refuse it (by throwing) when it
/// would pass a memory limit.  Without a signal both do nothing.
/// (engine/io/monitor.hpp has the signal that searches use.)
class StopSignal {
public:
  virtual ~StopSignal() = default;
  /// Called by a poll that found `raised`: throws when the computation must
  /// stop, otherwise lowers `raised` (the reason has gone, e.g. memory was
  /// freed).
  virtual void check() = 0;
  /// Throws when allocating `bytes` more would pass a memory limit.
  virtual void admit(std::size_t bytes) = 0;
  std::atomic<bool> raised{false};
};

namespace detail {
extern thread_local StopSignal* current_stop_signal;
}

/// The signal installed for this thread, or nullptr.
inline StopSignal* current_stop_signal() { return detail::current_stop_signal; }

/// Polls the installed signal (see StopSignal).  Cost: a few instructions.
inline void poll_stop() {
  StopSignal* s = detail::current_stop_signal;
  if (s != nullptr && s->raised.load(std::memory_order_relaxed)) s->check();
}

/// Asks the installed signal whether `bytes` more may be allocated (throws
/// when not).  Cost: a branch without a signal; a read of the resident size
/// with one, so call it before large allocations only.
inline void admit_allocation(std::size_t bytes) {
  if (StopSignal* s = detail::current_stop_signal) s->admit(bytes);
}

/// Installs `s` (nullptr: none) for this thread while it lives, then
/// restores the signal installed before.
class StopScope {
public:
  explicit StopScope(StopSignal* s) : previous_(detail::current_stop_signal) { detail::current_stop_signal = s; }
  ~StopScope() { detail::current_stop_signal = previous_; }
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

private:
  StopSignal* previous_;
};

/// One outcome: with `probability`, the destination `destination` (in the
/// robot's local frame).  `coins` is the expected number of coins tossed
/// given this outcome (informational).
struct Outcome {
  Rational probability;
  Point destination;
  Rational coins{0};
};

/// The outcomes enumerated so far plus the probability mass not enumerated
/// (`residual`, non-zero only for truncated infinite distributions).
/// Invariants: probabilities positive, destinations distinct, sum of
/// probabilities + residual == 1.  `exact` is false only for the
/// simulation-only variants whose probabilities are rational
/// approximations of irrational ones.
struct Distribution {
  std::vector<Outcome> outcomes;
  Rational residual{0};
  bool exact = true;

  /// Sum of the listed probabilities.
  Rational total() const;
};

/// Adds `o` to `d`, merging with an outcome of the same destination
/// (probabilities add; coins become the probability-weighted mean).
/// Polls the installed StopSignal (an infinite distribution is enumerated
/// by calls of this function) and admits the doublings of `d.outcomes`
/// through it.  Cost: O(outcomes of d).
void add_merged(Distribution& d, const Outcome& o);

/// ceil(log2 k): the fair coins that index a uniform choice among k
/// outcomes (the informational coin count of such a choice).
long coins_for_uniform(std::size_t k);

/// The one-outcome distribution "stay": destination = origin, no coin.
Distribution stay();

}  // namespace ascat
