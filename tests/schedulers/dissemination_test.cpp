// dissemination (the Section 6 lower bound): alg2 tosses a number of coins
// that grows quadratically with n under this schedule.
#include "schedulers/dissemination.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include "tests/support/theorem_runs.hpp"

namespace ascat {
namespace {

test::TheoremRuns alg2_runs(int n) {
  test::TheoremRuns t;
  t.scheduler = "dissemination";
  t.algorithm = {"alg2", {}, 0};
  t.robots = n;
  t.runs = 3;
  t.max_steps = 20000;
  return t;
}

double mean_figure(const std::vector<RunResult>& rs, const std::string& name) {
  double s = 0;
  for (const RunResult& r : rs) s += test::figure(r, name);
  return s / static_cast<double>(rs.size());
}

TEST(Dissemination, EveryDisseminatedRobotComputesOncePerHeldRobot) {
  for (const RunResult& r : test::play_runs(alg2_runs(8))) {
    const double k = test::figure(r, "disseminated"), h = test::figure(r, "held");
    EXPECT_GE(k + h, 4);
    EXPECT_EQ(test::figure(r, "computes_on_multiplicity"), 8 + k * h) << "seed " << r.seed;
    EXPECT_EQ(test::figure(r, "coins"), 8 + k * h);  // one coin per compute
    EXPECT_EQ(test::figure(r, "aborted"), 0);
  }
}

TEST(Dissemination, CoinsGrowSuperlinearly) {
  const double c4 = mean_figure(test::play_runs(alg2_runs(4)), "coins");
  const double c16 = mean_figure(test::play_runs(alg2_runs(16)), "coins");
  // Linear growth would give 4 c4; the schedule gives n + (n/4)^2 or more.
  EXPECT_GT(c16, 4 * c4) << c4 << " " << c16;
  EXPECT_GE(c16, 16 + 16);
}

TEST(Dissemination, NeedsTheFlexibleLineWithVisionAndTheBit) {
  test::TheoremRuns t = alg2_runs(4);
  t.runs = 1;
  t.model = [](Model& m) { m.moves = Moves::rigid; };
  EXPECT_THROW(test::play_runs(t), InputError);
  t = alg2_runs(4);
  t.runs = 1;
  t.start = "line";
  EXPECT_THROW(test::play_runs(t), InputError);
}

}  // namespace
}  // namespace ascat
