// overshoot-routine (Theorem 8): blind robots on the line stay unscattered
// with probability bounded away from 0, however long the run.
#include "schedulers/overshoot_routine.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include "tests/support/theorem_runs.hpp"

namespace ascat {
namespace {

test::TheoremRuns routine_runs(AlgorithmSpec a) {
  test::TheoremRuns t;
  t.scheduler = "overshoot-routine";
  t.algorithm = std::move(a);
  t.model = [](Model& m) { m.dimension = 1; };
  t.start = "stacks:1,2";
  t.runs = 200;
  t.max_steps = 2000;
  return t;
}

std::size_t unscattered(const std::vector<RunResult>& rs) {
  std::size_t n = 0;
  for (const RunResult& r : rs) {
    n += !r.scattered;
    EXPECT_EQ(test::figure(r, "unscattered"), r.scattered ? 0 : 1);
  }
  return n;
}

TEST(OvershootRoutine, Alg1PeriodicStaysUnscattered) {
  const auto rs = test::play_runs(routine_runs({"alg1", {{"u", "periodic:1,0"}}, 0}));
  EXPECT_GE(unscattered(rs), 80u);  // 40 % of 200
  for (const RunResult& r : rs) {
    if (test::figure(r, "aborted") == 0) {
      EXPECT_GT(test::figure(r, "routine_level"), 100) << "seed " << r.seed;
    }
  }
}

TEST(OvershootRoutine, SymmetricTableStaysUnscattered) {
  test::TheoremRuns t = routine_runs({"table", {{"outcomes", "1/2:-1,0;1/2:1,0"}}, 0});
  t.runs = 100;
  t.max_steps = 1000;
  EXPECT_GE(unscattered(test::play_runs(t)), 40u);
}

TEST(OvershootRoutine, ShortMovesTowardTheThirdRobotAbortSometimes) {
  // A long and a short move each way: at levels 0 and 1 the short moves
  // fall below the scale's threshold m = 1, so whatever the sign, a short
  // move toward h (probability 1/15) breaks the routine; from level 2 on
  // m = 1/64 and nothing can.
  test::TheoremRuns t = routine_runs({"alg1", {{"u", "periodic:-1,0;1,0;-1/64,0;1/64,0"}}, 0});
  t.runs = 100;
  t.max_steps = 500;
  const auto rs = test::play_runs(t);
  std::size_t aborted = 0;
  for (const RunResult& r : rs) aborted += test::figure(r, "aborted") == 1;
  EXPECT_GT(aborted, 0u);
  EXPECT_GE(unscattered(rs), 30u);  // the proof's bound: at least prod (1 - 2^-(i+1)) > 0.28
}

TEST(OvershootRoutine, NeedsThreeRobotsOnTheLineAndAStack) {
  test::TheoremRuns t = routine_runs({"alg1", {{"u", "periodic:1,0"}}, 0});
  t.runs = 1;
  t.start = "line";
  EXPECT_THROW(test::play_runs(t), InputError);
  t.start = "stacks:2,2";
  t.robots = 4;
  EXPECT_THROW(test::play_runs(t), InputError);
  t = routine_runs({"alg1", {{"u", "alternating"}}, 0});
  t.model = [](Model&) {};
  t.runs = 1;
  EXPECT_THROW(test::play_runs(t), InputError);  // the plane
}

}  // namespace
}  // namespace ascat
