// aim-at-robot (Theorem 10): from a scattered configuration, blind robots
// without multiplicity detection meet again, in every run, repeatedly.
#include "schedulers/aim_at_robot.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include "tests/support/theorem_runs.hpp"

namespace ascat {
namespace {

test::TheoremRuns table_runs() {
  test::TheoremRuns t;
  t.scheduler = "aim-at-robot";
  t.algorithm = {"table", {{"outcomes", "1/2:0,0;1/2:1,0"}}, 0};
  t.model = [](Model& m) { m.multiplicity = Multiplicity::none; };
  t.start = "line";
  t.robots = 3;
  t.runs = 20;
  t.max_steps = 400;
  return t;
}

TEST(AimAtRobot, EveryRunMeetsAgainFromApart) {
  for (const RunResult& r : test::play_runs(table_runs())) {
    EXPECT_EQ(test::figure(r, "met_again"), 1) << "seed " << r.seed;
    EXPECT_GT(test::figure(r, "first_meeting_step"), 0);
    EXPECT_GE(test::figure(r, "hits"), 2) << "seed " << r.seed;  // repeatedly
    EXPECT_LE(test::figure(r, "hits"), test::figure(r, "aims"));
    // The simulator's count and the scheduler's agree.
    EXPECT_EQ(static_cast<double>(r.collisions_entered), test::figure(r, "collisions_entered"));
    EXPECT_GE(r.collision_steps, r.collisions_entered);
    EXPECT_EQ(r.steps, 400u) << "the run goes on past APART";
  }
}

TEST(AimAtRobot, InThePlaneToo) {
  test::TheoremRuns t = table_runs();
  t.algorithm = {"table", {{"outcomes", "1/3:0,0;1/3:1,2;1/3:-1/2,1"}}, 0};
  t.runs = 10;
  for (const RunResult& r : test::play_runs(t)) EXPECT_EQ(test::figure(r, "met_again"), 1) << "seed " << r.seed;
}

TEST(AimAtRobot, DeterministicForASeed) {
  const auto a = test::play_runs(table_runs()), b = test::play_runs(table_runs());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].final_configuration, b[i].final_configuration);
    EXPECT_EQ(a[i].figures, b[i].figures);
  }
}

TEST(AimAtRobot, RefusesTheWeakLocalBitAndVision) {
  test::TheoremRuns t = table_runs();
  t.model = [](Model& m) { m.multiplicity = Multiplicity::weak_local; };
  EXPECT_THROW(test::play_runs(t), InputError);
  t.algorithm = {"dp09", {}, 0};
  t.model = [](Model& m) {};
  EXPECT_THROW(test::play_runs(t), InputError);
}

TEST(AimAtRobot, RefusesAnAlgorithmThatNeverMoves) {
  test::TheoremRuns t = table_runs();
  t.algorithm = {"table", {{"outcomes", "1:0,0"}}, 0};
  try {
    test::play_runs(t);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--scheduler aim-at-robot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ascat
