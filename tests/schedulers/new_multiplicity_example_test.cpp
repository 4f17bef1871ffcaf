// new-multiplicity-example (the introduction's ASYNC example): against dp09,
// robots of two different stacks meet at a point nobody occupied.
#include "schedulers/new_multiplicity_example.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include "tests/support/theorem_runs.hpp"

namespace ascat {
namespace {

test::TheoremRuns example_runs() {
  test::TheoremRuns t;
  t.scheduler = "new-multiplicity-example";
  t.algorithm = {"dp09", {}, 0};
  t.start = "stacks:2,3";
  t.robots = 5;
  t.runs = 100;
  t.max_steps = 60;
  return t;
}

TEST(NewMultiplicityExample, SucceedsInMostRunsAgainstDp09) {
  std::size_t created = 0, failed = 0;
  for (const RunResult& r : test::play_runs(example_runs())) {
    const double c = test::figure(r, "new_multiplicity_points"), f = test::figure(r, "failed");
    EXPECT_EQ(c + f, 1) << "seed " << r.seed << ": a run either creates the point or fails";
    created += c == 1;
    failed += f == 1;
  }
  // Coins: the pair gives exactly one mover with probability 2/3 (retrying
  // when both stay); the triple gives two movers before three with
  // probability 1/2 or so.  Both happen in about a third of the runs.
  EXPECT_GE(created, 15u);
  EXPECT_GE(failed, 15u);
}

TEST(NewMultiplicityExample, OnTheLineToo) {
  test::TheoremRuns t = example_runs();
  t.model = [](Model& m) { m.dimension = 1; };
  std::size_t created = 0;
  for (const RunResult& r : test::play_runs(t)) created += test::figure(r, "new_multiplicity_points") == 1;
  EXPECT_GE(created, 15u);
}

TEST(NewMultiplicityExample, NeedsTwoStacksAndSuggestions) {
  test::TheoremRuns t = example_runs();
  t.runs = 1;
  t.start = "stacks:1,4";
  EXPECT_THROW(test::play_runs(t), InputError);
  t = example_runs();
  t.runs = 1;
  t.algorithm = {"bt17", {}, 0};
  EXPECT_THROW(test::play_runs(t), InputError);
}

}  // namespace
}  // namespace ascat
