// The monitor: each limit raises the flag that polls read, and check()
// names it; the memory limit refuses allocations before they happen; the
// stop signal reaches code that only knows poll_stop() (an algorithm's
// distribution).
#include "engine/io/monitor.hpp"

#include "algorithms/algorithm.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace ascat {
namespace {

/// Polls until `m` throws (at most `seconds`); the reason, or nothing.
std::optional<StopReason> poll_until_stopped(Monitor& m, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    try {
      m.poll();
    } catch (const LimitReached& e) {
      return e.reason();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::nullopt;
}

TEST(Monitor, NothingStopsWithoutALimit) {
  Monitor m;
  EXPECT_FALSE(poll_until_stopped(m, 0.05).has_value());
  EXPECT_FALSE(m.reached().has_value());
  EXPECT_TRUE(m.default_memory());
  EXPECT_GT(m.memory_limit(), resident_bytes());
}

TEST(Monitor, TheDeadlineIsReached) {
  MonitorOptions o;
  o.time_limit = 0.02;
  Monitor m(o);
  EXPECT_EQ(poll_until_stopped(m, 30), StopReason::time_limit);
  // It stays reached.
  EXPECT_EQ(m.reached(), StopReason::time_limit);
  EXPECT_THROW(m.check(), LimitReached);
}

TEST(Monitor, TheInterruptFlagIsSeen) {
  std::atomic<bool> flag{false};
  MonitorOptions o;
  o.interrupt = &flag;
  Monitor m(o);
  EXPECT_FALSE(poll_until_stopped(m, 0.03).has_value());
  flag.store(true);
  EXPECT_EQ(poll_until_stopped(m, 30), StopReason::interrupted);
}

TEST(Monitor, MemoryIsAdmittedBeforeItIsAllocated) {
  MonitorOptions o;
  o.memory_limit_bytes = resident_bytes() + (256u << 20);
  Monitor m(o);
  EXPECT_FALSE(m.default_memory());
  EXPECT_TRUE(m.fits(1 << 20));
  EXPECT_NO_THROW(m.admit(1 << 20));
  EXPECT_FALSE(m.fits(std::size_t{1} << 40));
  try {
    m.admit(std::size_t{1} << 40);
    ADD_FAILURE() << "admitted a TiB";
  } catch (const LimitReached& e) {
    EXPECT_EQ(e.reason(), StopReason::memory_limit);
  }
  // Nothing was allocated: the next check finds the limit not reached and
  // lowers the flag again.
  EXPECT_NO_THROW(m.check());
  EXPECT_FALSE(m.raised.load());
  // A reserve counts against the limit.
  m.set_reserve(512u << 20);
  EXPECT_FALSE(m.fits(0));
  EXPECT_EQ(poll_until_stopped(m, 30), StopReason::memory_limit);
  m.set_reserve(0);
  EXPECT_FALSE(m.reached().has_value());
}

TEST(Monitor, ResidentMemoryPastTheLimitStops) {
  MonitorOptions o;
  o.memory_limit_bytes = resident_bytes() / 2;
  Monitor m(o);
  EXPECT_EQ(poll_until_stopped(m, 30), StopReason::memory_limit);
}

TEST(Monitor, CheckpointsAreDue) {
  MonitorOptions o;
  o.checkpoint_every = 0.01;
  Monitor m(o);
  const auto t0 = std::chrono::steady_clock::now();
  while (!m.checkpoint_due() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(m.checkpoint_due());
  m.checkpoint_written(1000);
  EXPECT_FALSE(m.checkpoint_due());
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(m.checkpoint_due());
  Monitor never;  // no interval: never due
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(never.checkpoint_due());
}

TEST(Monitor, AnAlgorithmsDistributionPollsTheInstalledSignal) {
  // alg1's circle with 10^4 outcomes takes a while to list; with a deadline
  // already passed it stops at the first outcome.
  const auto a = make_algorithm({"alg1", {}, 2});
  View v;
  v.dimension = 2;
  v.others_here = true;
  MonitorOptions o;
  o.time_limit = 1e-9;
  Monitor m(o);
  EXPECT_EQ(poll_until_stopped(m, 30), StopReason::time_limit);  // raised
  {
    const StopScope scope(&m);
    EXPECT_EQ(current_stop_signal(), &m);
    EXPECT_THROW(a->alternatives(v, Expansion{10000}), LimitReached);
    {
      const StopScope none(nullptr);
      EXPECT_EQ(a->alternatives(v, Expansion{4}).front().outcomes.size(), 4u);
    }
    EXPECT_EQ(current_stop_signal(), &m);
  }
  EXPECT_EQ(current_stop_signal(), nullptr);
  EXPECT_NO_THROW(poll_stop());
}

TEST(Monitor, DefaultMemoryLimitIsBelowTheMachine) {
  const std::size_t d = default_memory_limit();
  EXPECT_GT(d, resident_bytes());
  EXPECT_LT(d, std::size_t{1} << 50);
}

}  // namespace
}  // namespace ascat
