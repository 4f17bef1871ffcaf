#pragma once
// Running a computation under a Monitor whose limit is already reached, to
// see that the computation polls it (engine/io/monitor.hpp).
#include "engine/io/monitor.hpp"

#include <optional>
#include <thread>

namespace ascat::test {

/// A time limit that has passed by the time the watchdog first looks.
inline MonitorOptions deadline_passed() {
  MonitorOptions o;
  o.time_limit = 1e-9;
  return o;
}

/// A memory limit below what the process already holds: the first
/// admission of an allocation throws.
inline MonitorOptions no_memory() {
  MonitorOptions o;
  o.memory_limit_bytes = 1;
  return o;
}

/// The reason `run` stops with under a Monitor with `options`, or nothing
/// when it runs to its end.  With a time limit, `run` starts only once the
/// watchdog has raised the flag.
template <class F>
std::optional<StopReason> stopped_by(const MonitorOptions& options, F run) {
  Monitor m(options);
  if (options.time_limit > 0) {
    while (!m.raised.load()) std::this_thread::yield();
  }
  const StopScope scope(&m);
  try {
    run();
  } catch (const LimitReached& e) {
    return e.reason();
  }
  return std::nullopt;
}

}  // namespace ascat::test
