// The simulator: determinism, scattering of Algorithm 1, the counts of a run
// (steps, computes, rounds, coins) on scripted schedules.
#include "engine/simulate/simulator.hpp"

#include "engine/io/start.hpp"
#include "geometry/text_io.hpp"
#include "model/model_rules.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;

Robot idle(long x, long y) { return {pt(x, y), pt(x, y)}; }

/// A scheduler that plays a fixed list of steps.
class Scripted : public Scheduler {
public:
  explicit Scripted(std::vector<Step> s) : steps_(std::move(s)) {}
  std::string name() const override { return "scripted"; }
  Step next(const Configuration&, const Model&, Rng&) override { return steps_.at(i_++); }

private:
  std::vector<Step> steps_;
  std::size_t i_ = 0;
};

LookCompute lc(int k, long zx = 1, long zy = 0) { return {k, {pt(zx, zy), Handedness::direct}}; }
MoveStep mv(int k, long x, long y) { return {k, pt(x, y), Interrupt::no}; }

std::vector<std::string> trace_of(const std::string& sched, std::uint64_t seed, RunResult* out = nullptr) {
  const auto a = make_algorithm({"alg1", {}, 0});
  const Model m = a->requirements().defaults;
  Rng rng(seed);
  const Configuration start = make_start("together", 5, m, rng);
  auto s = make_scheduler(sched, {});
  std::vector<std::string> lines;
  const RunResult r = simulate(start, m, *a, *s, rng, {}, [&](const Json& j) { lines.push_back(j.dump()); });
  if (out) *out = r;
  return lines;
}

TEST(Simulator, DeterministicForASeed) {
  for (const std::string s : {"async-random", "ssync", "fsync", "round-robin"}) {
    RunResult r1, r2;
    const auto t1 = trace_of(s, 3, &r1), t2 = trace_of(s, 3, &r2);
    EXPECT_FALSE(t1.empty());
    EXPECT_EQ(t1, t2) << s;
    EXPECT_EQ(r1.steps, r2.steps);
    EXPECT_EQ(r1.coins, r2.coins);
    EXPECT_EQ(r1.final_configuration, r2.final_configuration);
  }
  EXPECT_NE(trace_of("async-random", 3), trace_of("async-random", 4));
}

TEST(Simulator, Alg1ScattersFiveRobots) {
  const auto a = make_algorithm({"alg1", {}, 0});
  const Model m = a->requirements().defaults;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Rng rng(seed);
    const Configuration start(5, idle(0, 0));
    auto s = make_scheduler("async-random", {});
    std::size_t records = 0, computes = 0;
    Rational coins(0);
    const RunResult r = simulate(start, m, *a, *s, rng, {}, [&](const Json& j) {
      ++records;
      if (j.at("kind") == "compute") {
        ++computes;
        coins += parse_rational(j.at("outcome").at("coins").get<std::string>());
      }
    });
    EXPECT_TRUE(r.scattered) << seed;
    EXPECT_TRUE(is_apart(r.final_configuration));
    EXPECT_EQ(r.seed, seed);
    EXPECT_EQ(r.steps, records);
    EXPECT_EQ(r.computes, computes);
    EXPECT_EQ(r.coins, coins);
    EXPECT_TRUE(r.exact);
    // From a 5-stack at least 4 robots must compute and move.
    EXPECT_GE(r.computes, 4u);
    EXPECT_GE(r.steps, 8u);
  }
}

TEST(Simulator, TraceRecordsDescribeTheSteps) {
  // Two robots stacked, alternating u, round-robin, identity frames: robot 0
  // computes u in {(1,0), (0,1)}, moves there, and the configuration is APART.
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const Model m;
  Rng rng(5);
  auto s = make_scheduler("round-robin", SchedulerOptions{FrameFamily::identity, nullptr, {}});
  std::vector<Json> rec;
  const RunResult r =
      simulate({idle(0, 0), idle(0, 0)}, m, *a, *s, rng, {}, [&](const Json& j) { rec.push_back(j); });
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_EQ(r.steps, 2u);
  EXPECT_EQ(r.computes, 1u);
  EXPECT_EQ(r.rounds, 0u);  // robot 1 never completed a cycle
  EXPECT_TRUE(r.scattered);
  EXPECT_EQ(rec[0]["kind"], "compute");
  EXPECT_EQ(rec[0]["step"], 0);
  EXPECT_EQ(rec[0]["robot"], 0);
  EXPECT_EQ(rec[0]["frame"].dump(), R"({"z":"1,0","mirror":false})");
  const std::string dest = rec[0]["outcome"]["destination"];
  ASSERT_TRUE(dest == "1,0" || dest == "0,1") << dest;
  EXPECT_EQ(rec[0]["outcome"]["probability"], dest == "1,0" ? "2/3" : "1/3");
  EXPECT_EQ(rec[0]["outcome"]["coins"], dest == "1,0" ? "5/3" : "8/3");
  EXPECT_EQ(rec[0]["d"], dest);
  EXPECT_EQ(r.coins, dest == "1,0" ? q(5, 3) : q(8, 3));
  EXPECT_EQ(rec[1]["kind"], "move");
  EXPECT_EQ(rec[1]["step"], 1);
  EXPECT_EQ(rec[1]["to"], dest);
  EXPECT_EQ(rec[1]["interrupt"], false);
}

TEST(Simulator, AlreadyApartTakesNoStep) {
  const auto a = make_algorithm({"alg1", {}, 0});
  Rng rng(1);
  auto s = make_scheduler("async-random", {});
  const RunResult r = simulate({idle(0, 0), idle(1, 0)}, Model{}, *a, *s, rng, {});
  EXPECT_TRUE(r.scattered);
  EXPECT_EQ(r.steps, 0u);
  EXPECT_EQ(r.rounds, 0u);
}

TEST(Simulator, MaxStepsAndRoundsOfComputeOnlyCycles) {
  // A table that always stays never scatters a stack; under round-robin each
  // compute is a whole cycle, so n computes make a round.
  const auto stay = make_algorithm({"table", {{"outcomes", "1:0,0"}}, 0});
  for (int n : {2, 3}) {
    Rng rng(1);
    auto s = make_scheduler("round-robin", SchedulerOptions{FrameFamily::identity, nullptr, {}});
    SimulationOptions o;
    o.max_steps = 10;
    const RunResult r = simulate(Configuration(static_cast<std::size_t>(n), idle(0, 0)), Model{}, *stay, *s, rng, o);
    EXPECT_FALSE(r.scattered);
    EXPECT_EQ(r.steps, 10u);
    EXPECT_EQ(r.computes, 10u);
    EXPECT_EQ(r.rounds, 10u / static_cast<std::size_t>(n));
    EXPECT_EQ(r.coins, 0);
  }
}

// A blind robot without the bit that always goes to local (1,0): the frame
// z sends it to p + z.  The script steers the robots.
const Model kNoBit = [] {
  Model m;
  m.multiplicity = Multiplicity::none;
  return m;
}();

TEST(Simulator, RoundsOfAScriptedSchedule) {
  // 1. robot 0 computes (1,0); 2. robot 1 computes (1,0); 3. robot 0 stops
  // half-way (rigid, destination kept); 4. robot 0 arrives: its cycle ends;
  // 5. robot 1 arrives: every robot completed a cycle, round 1.  Both are
  // at (1,0), so the run is not APART and stops at max_steps.
  const auto one = make_algorithm({"table", {{"outcomes", "1:1,0"}}, 0});
  Rng rng(1);
  Scripted s({lc(0), lc(1), MoveStep{0, Point(q(1, 2), q(0)), Interrupt::no}, mv(0, 1, 0), mv(1, 1, 0)});
  SimulationOptions o;
  o.max_steps = 5;
  const RunResult r = simulate({idle(0, 0), idle(0, 0)}, kNoBit, *one, s, rng, o);
  EXPECT_EQ(r.steps, 5u);
  EXPECT_EQ(r.computes, 2u);
  EXPECT_EQ(r.rounds, 1u);
  EXPECT_FALSE(r.scattered);
  EXPECT_EQ(r.coins, 0);
  EXPECT_EQ(r.final_configuration, (Configuration{idle(1, 0), idle(1, 0)}));
}

TEST(Simulator, ACycleStartedBeforeARoundDoesNotCountForTheNext) {
  const auto one = make_algorithm({"table", {{"outcomes", "1:1,0"}}, 0});
  const std::vector<Step> script = {
      lc(0), lc(1), lc(2),  // all head for (1,0)
      mv(0, 1, 0), mv(1, 1, 0),
      lc(0),                 // 0 starts a cycle towards (2,0) ...
      mv(2, 1, 0),           // ... and 2's arrival completes round 1
      mv(0, 2, 0),           // 0's cycle began in round 1: it does not count for round 2
      lc(1), mv(1, 2, 0),    // 1 completes a cycle of round 2
      lc(2), mv(2, 2, 0),    // 2 too: step 12, all at (2,0), round 2 still open
      lc(0), mv(0, 3, 0),    // 0 completes one: round 2
  };
  for (std::size_t max_steps : {7u, 12u, 14u}) {
    Rng rng(1);
    Scripted s(script);
    SimulationOptions o;
    o.max_steps = max_steps;
    const RunResult r = simulate(Configuration(3, idle(0, 0)), kNoBit, *one, s, rng, o);
    EXPECT_EQ(r.steps, max_steps);
    EXPECT_FALSE(r.scattered);
    EXPECT_EQ(r.rounds, max_steps == 14u ? 2u : 1u) << "after " << max_steps << " steps";
  }
}

/// A scripted scheduler that does not stop at APART and records what it
/// observes.
class PastApart : public Scripted {
public:
  using Scripted::Scripted;
  bool stops_at_apart() const override { return false; }
  void observe(const Step&, const Outcome* drawn, const Configuration& after) override {
    seen.push_back(after);
    draws += drawn != nullptr;
  }
  std::vector<Configuration> seen;
  int draws = 0;
};

TEST(Simulator, ASchedulerMayRunPastApartAndCollisionsAreCounted) {
  // Robots at 0 and 2 (APART): robot 0 computes (1,0) scaled by 2 and lands
  // on robot 1 (a collision entered), computes again and leaves, comes back.
  const auto a = make_algorithm({"table", {{"outcomes", "1:1,0"}}, 0});
  PastApart s({lc(0, 2), mv(0, 2, 0), lc(0, 1), mv(0, 3, 0), lc(0, -1), mv(0, 2, 0)});
  Rng rng(1);
  SimulationOptions o;
  o.max_steps = 6;
  const RunResult r = simulate({idle(0, 0), idle(2, 0)}, kNoBit, *a, s, rng, o);
  EXPECT_EQ(r.steps, 6u) << "APART at the start and after step 4 does not stop the run";
  EXPECT_EQ(r.collision_steps, 3u);     // after steps 2, 3 and 6
  EXPECT_EQ(r.collisions_entered, 2u);  // steps 2 and 6
  EXPECT_FALSE(r.scattered);            // the final configuration is not APART
  ASSERT_EQ(s.seen.size(), 6u);
  EXPECT_EQ(s.draws, 3);
  EXPECT_EQ(s.seen[1][0].l, pt(2, 0));
  EXPECT_TRUE(r.figures.empty());
}

TEST(Simulator, IllegalSchedulerStepThrows) {
  const auto one = make_algorithm({"table", {{"outcomes", "1:1,0"}}, 0});
  Rng rng(1);
  Scripted s({mv(0, 1, 0)});  // robot 0 is idle
  EXPECT_THROW(simulate({idle(0, 0), idle(0, 0)}, kNoBit, *one, s, rng, {}), IllegalStep);
  Rng rng2(1);
  Scripted t({lc(0), lc(0)});  // computes while moving
  EXPECT_THROW(simulate({idle(0, 0), idle(0, 0)}, kNoBit, *one, t, rng2, {}), IllegalStep);
}

TEST(Simulator, InexactDistributionIsReported) {
  const auto a = make_algorithm({"alg1", {{"weights", "inverse-square"}}, 0});
  Rng rng(2);
  auto s = make_scheduler("async-random", {});
  const RunResult r = simulate(Configuration(3, idle(0, 0)), Model{}, *a, *s, rng, {});
  EXPECT_TRUE(r.scattered);
  EXPECT_FALSE(r.exact);
}

TEST(Simulator, AMonitorStopsAHugeEnumeration) {
  // --max-outcomes 10^8 of the circle: listing the first distribution alone
  // would take days.  The monitor's deadline stops the run inside it, with
  // the figures of the steps completed before (none).
  const auto a = make_algorithm({"alg1", {}, 0});
  SimulationOptions o;
  o.expansion.max_outcomes = 100000000;
  MonitorOptions mo;
  mo.time_limit = 0.3;
  Monitor monitor(mo);
  o.monitor = &monitor;
  Rng rng(1);
  Scripted s({lc(0)});
  const RunResult r = simulate({idle(0, 0), idle(0, 0)}, a->requirements().defaults, *a, s, rng, o);
  ASSERT_TRUE(r.stopped.has_value());
  EXPECT_EQ(*r.stopped, StopReason::time_limit);
  EXPECT_EQ(r.steps, 0u);
  EXPECT_FALSE(r.scattered);
  EXPECT_EQ(r.final_configuration, (Configuration{idle(0, 0), idle(0, 0)}));
}

TEST(Simulator, AMonitorStopsBetweenSteps) {
  const auto a = make_algorithm({"alg1", {}, 0});
  SimulationOptions o;
  std::atomic<bool> flag{true};  // Ctrl-C before the first step
  MonitorOptions mo;
  mo.interrupt = &flag;
  Monitor monitor(mo);
  o.monitor = &monitor;
  Rng rng(1);
  auto s = make_scheduler("async-random", {});
  const RunResult r = simulate(Configuration(3, idle(0, 0)), a->requirements().defaults, *a, *s, rng, o);
  ASSERT_TRUE(r.stopped.has_value());
  EXPECT_EQ(*r.stopped, StopReason::interrupted);
  EXPECT_EQ(r.steps, 0u);
  // Without a monitor the same run goes to its end.
  Rng again(1);
  const RunResult whole = simulate(Configuration(3, idle(0, 0)), a->requirements().defaults, *a, *s, again, {});
  EXPECT_FALSE(whole.stopped.has_value());
  EXPECT_TRUE(whole.scattered);
}

}  // namespace
}  // namespace ascat
