// two-part-line (Theorem 9): on the line, with vision and without
// multiplicity detection, robots that reached distinct locations are brought
// together again, in every run.
#include "schedulers/two_part_line.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include "tests/support/theorem_runs.hpp"

namespace ascat {
namespace {

test::TheoremRuns nearest_runs(std::map<std::string, std::string> params) {
  test::TheoremRuns t;
  t.scheduler = "two-part-line";
  t.algorithm = {"nearest", std::move(params), 0};
  t.model = [](Model& m) { m.multiplicity = Multiplicity::none; };  // the algorithm's own model already
  t.start = "line";
  t.robots = 2;
  t.runs = 20;
  t.max_steps = 500;
  return t;
}

void expect_every_run_meets_again(const test::TheoremRuns& t) {
  for (const RunResult& r : test::play_runs(t)) {
    EXPECT_EQ(test::figure(r, "met_again"), 1) << "seed " << r.seed;
    EXPECT_GE(test::figure(r, "meetings"), 1) << "seed " << r.seed;
    EXPECT_EQ(test::figure(r, "part"), 2);
    EXPECT_EQ(test::figure(r, "fallback"), 0);
    // The simulator's count and the scheduler's agree.
    EXPECT_EQ(static_cast<double>(r.collisions_entered), test::figure(r, "meetings"));
    EXPECT_EQ(r.steps, 500u) << "the run goes on past APART";
  }
}

TEST(TwoPartLine, AFractionRuleMeetsAgainInEveryRun) {
  // The proof's window: A held on its way toward B, B walks until one last
  // compute, with A stopped at the right point, sends it onto A's destination.
  expect_every_run_meets_again(nearest_runs({}));  // fraction 1/3, toward 1/2, away 1/2
  for (const RunResult& r : test::play_runs(nearest_runs({}))) {
    // B's last compute drew the point the schedule solved for (a walk of B
    // can also land on A's destination itself, which is no hit).
    EXPECT_GE(test::figure(r, "hits"), 1) << "seed " << r.seed;
  }
}

TEST(TwoPartLine, AnotherFractionAndBiasedProbabilities) {
  expect_every_run_meets_again(nearest_runs({{"fraction", "2/3"}}));
  expect_every_run_meets_again(nearest_runs({{"fraction", "1/4"}, {"toward", "1/3"}, {"away", "1/3"}}));
}

TEST(TwoPartLine, AUnitStepIsAimedWithAScale) {
  // A rule of absolute distances: a coincidence frame lands B on A.
  const auto t = nearest_runs({{"step", "unit"}});
  expect_every_run_meets_again(t);
  for (const RunResult& r : test::play_runs(t)) {
    EXPECT_GE(test::figure(r, "hits"), 2) << "seed " << r.seed;  // repeatedly
  }
}

TEST(TwoPartLine, RepeatsTheScheduleAfterEachMeeting) {
  for (const RunResult& r : test::play_runs(nearest_runs({}))) {
    EXPECT_GE(test::figure(r, "meetings"), 2) << "seed " << r.seed;
    EXPECT_GE(test::figure(r, "attempts"), 2);
  }
}

TEST(TwoPartLine, AnAlgorithmThatNeverApproachesIsNotDefeatedByTwo) {
  // The proof's part 2 needs mass toward the other robot: without it, two
  // robots drift apart (part 1 is for this rule, with three robots).
  for (const RunResult& r : test::play_runs(nearest_runs({{"toward", "0"}, {"away", "1"}}))) {
    EXPECT_EQ(test::figure(r, "met_again"), 0) << "seed " << r.seed;
  }
}

TEST(TwoPartLine, PartOneKeepsTheStackedRobotsMeeting) {
  test::TheoremRuns t = nearest_runs({{"toward", "0"}, {"away", "1"}});
  t.start = "stacks:1,2";
  t.robots = 3;
  for (const RunResult& r : test::play_runs(t)) {
    EXPECT_EQ(test::figure(r, "part"), 1);
    EXPECT_EQ(test::figure(r, "part1_inapplicable"), 0);
    EXPECT_EQ(test::figure(r, "fallback"), 0) << "seed " << r.seed;
    EXPECT_GE(test::figure(r, "meetings"), 2) << "seed " << r.seed;
    EXPECT_EQ(test::figure(r, "met_again"), 1);
  }
}

TEST(TwoPartLine, PartOneSaysWhenTheStackMovesTowardA) {
  test::TheoremRuns t = nearest_runs({});
  t.start = "stacks:1,2";
  t.robots = 3;
  t.runs = 3;
  for (const RunResult& r : test::play_runs(t)) {
    EXPECT_EQ(test::figure(r, "part1_inapplicable"), 1);
    EXPECT_EQ(test::figure(r, "fallback"), 1);
  }
}

TEST(TwoPartLine, DeterministicForASeed) {
  const auto a = test::play_runs(nearest_runs({})), b = test::play_runs(nearest_runs({}));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].final_configuration, b[i].final_configuration);
    EXPECT_EQ(a[i].figures, b[i].figures);
  }
}

void expect_unmet(const test::TheoremRuns& t) {
  try {
    test::play_runs(t);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--scheduler two-part-line"), std::string::npos) << e.what();
  }
}

TEST(TwoPartLine, ChecksItsHypotheses) {
  test::TheoremRuns t = nearest_runs({});
  t.model = [](Model& m) { m.multiplicity = Multiplicity::weak_local; };
  expect_unmet(t);  // the bit
  t = nearest_runs({});
  t.algorithm = {"table", {{"outcomes", "1/2:0,0;1/2:1,0"}}, 0};
  t.model = [](Model& m) {
    m.dimension = 1;
    m.multiplicity = Multiplicity::none;
  };
  expect_unmet(t);  // blind
  t = nearest_runs({});
  t.model = [](Model& m) {
    m.multiplicity = Multiplicity::none;
    m.dimension = 2;
  };
  expect_unmet(t);  // the plane
  t = nearest_runs({});
  t.robots = 4;
  expect_unmet(t);
  t.robots = 3;
  expect_unmet(t);  // three robots, but not two of them stacked
}

}  // namespace
}  // namespace ascat
