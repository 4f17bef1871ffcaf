// Expected costs until APART over the fair schedulers, on hand-built games
// whose values are worked out in the comments, and the round product.
#include "engine/analysis/expected_cost.hpp"
#include "engine/analysis/round_product.hpp"

#include "tests/support/quantitative_graph.hpp"

#include <gtest/gtest.h>

namespace ascat {
namespace {

using testing::HandAction;
using testing::QuantitativeBuilder;

HandAction act(std::vector<std::pair<StateId, std::string>> outcomes, int robot, std::string coins) {
  HandAction a{std::move(outcomes)};
  a.robot = robot;
  a.coins = std::move(coins);
  return a;
}

TEST(ExpectedCost, GeometricNumberOfTosses) {
  // One coin per try, success (APART) with probability 1/2: 2 tries.
  QuantitativeBuilder b;
  b.state({act({{0, "1/2"}, {1, "1/2"}}, 0, "1")}).state({act({{1, "1"}}, 0, "0")});
  const ExpectedCost c = expected_cost(b.g, {false, true}, b.g.coin_ids(), b.g.values);
  ASSERT_EQ(c.status, CostStatus::finite);
  EXPECT_NEAR(c.value, 2.0, 1e-12);
}

TEST(ExpectedCost, TheSchedulerMaximises) {
  // 0: a costs 1 and reaches APART; b costs 0 and leads to 1, where 3 coins
  // lead to APART with probability 1/3, back to 1 otherwise: 3 x 3 = 9.
  QuantitativeBuilder b(1);
  b.state({act({{2, "1"}}, 0, "1"), act({{1, "1"}}, 0, "0")})
      .state({act({{2, "1/3"}, {1, "2/3"}}, 0, "3")})
      .state({act({{2, "1"}}, 0, "0")});
  const ExpectedCost c = expected_cost(b.g, {false, false, true}, b.g.coin_ids(), b.g.values);
  ASSERT_EQ(c.status, CostStatus::finite);
  EXPECT_NEAR(c.value, 9.0, 1e-9);
}

TEST(ExpectedCost, AnUnfairZeroCostEndComponentIsCollapsed) {
  // Two robots.  In 0 robot 0 computes for free and stays (an end
  // component where robot 1 never computes: unfair, cost 0); robot 1 pays 1
  // and reaches APART with 1/2.  A fair scheduler must let robot 1 go on:
  // the value is 2, not infinite.
  QuantitativeBuilder b(2);
  b.state({act({{0, "1"}}, 0, "0"), act({{0, "1/2"}, {1, "1/2"}}, 1, "1")}).state({act({{1, "1"}}, 0, "0")});
  const ExpectedCost c = expected_cost(b.g, {false, true}, b.g.coin_ids(), b.g.values);
  ASSERT_EQ(c.status, CostStatus::finite) << c.reason;
  EXPECT_NEAR(c.value, 2.0, 1e-12);
}

TEST(ExpectedCost, AFairEndComponentIsInfinite) {
  // Both robots compute for free and stay in 0: a fair scheduler never
  // reaches APART.
  QuantitativeBuilder b(2);
  b.state({act({{0, "1"}}, 0, "0"), act({{0, "1"}}, 1, "0"), act({{1, "1"}}, 1, "0")}).state({act({{1, "1"}}, 0, "0")});
  const ExpectedCost c = expected_cost(b.g, {false, true}, b.g.coin_ids(), b.g.values);
  EXPECT_EQ(c.status, CostStatus::infinite);
  EXPECT_EQ(c.reason, "a fair end component avoids APART");
}

TEST(ExpectedCost, AnEndComponentWithACostIsInfinite) {
  // Robot 0 pays 1 and stays; robot 1 ends it.  Unfair, but staying n
  // times before leaving costs n.
  QuantitativeBuilder b(2);
  b.state({act({{0, "1"}}, 0, "1"), act({{1, "1"}}, 1, "0")}).state({act({{1, "1"}}, 0, "0")});
  const ExpectedCost c = expected_cost(b.g, {false, true}, b.g.coin_ids(), b.g.values);
  EXPECT_EQ(c.status, CostStatus::infinite);
  EXPECT_EQ(c.reason, "an end component that avoids APART has an action of positive cost");
}

TEST(ExpectedCost, ARegionWithoutExitIsInfinite) {
  // A non-APART state with no action at all: APART is never reached.
  QuantitativeBuilder b(1);
  b.state({act({{1, "1"}}, 0, "1")}).state({});
  EXPECT_EQ(expected_cost(b.g, {false, false}, b.g.coin_ids(), b.g.values).status, CostStatus::infinite);
}

TEST(ExpectedCost, IncompleteGamesGiveNoValue) {
  QuantitativeBuilder b(1);
  b.state({act({{1, "1/2"}, {2, "1/2"}}, 0, "1")}).unexplored().state({act({{2, "1"}}, 0, "0")});
  const ExpectedCost c = expected_cost(b.g, {false, false, true}, b.g.coin_ids(), b.g.values);
  EXPECT_EQ(c.status, CostStatus::not_available);
  EXPECT_EQ(c.reason, "the explored game is incomplete");
  // An escaping action too.
  QuantitativeBuilder e(1);
  HandAction a = act({{1, "1/2"}}, 0, "1");
  a.escape = "1/2";
  e.state({a}).state({act({{1, "1"}}, 0, "0")});
  EXPECT_EQ(expected_cost(e.g, {false, true}, e.g.coin_ids(), e.g.values).status, CostStatus::not_available);
  // But an infinite value proven by explored edges stands.
  QuantitativeBuilder f(1);
  f.state({act({{0, "1"}}, 0, "0"), act({{1, "1"}}, 0, "1")}).unexplored();
  EXPECT_EQ(expected_cost(f.g, {false, false}, f.g.coin_ids(), f.g.values).status, CostStatus::infinite);
}

TEST(ExpectedCost, StartingInApartCostsNothing) {
  QuantitativeBuilder b(1);
  b.state({act({{0, "1"}}, 0, "1")});
  const ExpectedCost c = expected_cost(b.g, {true}, b.g.coin_ids(), b.g.values);
  ASSERT_EQ(c.status, CostStatus::finite);
  EXPECT_EQ(c.value, 0.0);
}

TEST(RoundProduct, ARoundEndsWhenEveryRobotCompletedACycle) {
  // Two robots, idle everywhere.  In 0, robot 0 computes and stays (its
  // cycle starts and ends at once), robot 1 computes into APART (state 1).
  // From (0, nothing): robot 1 first completes only its own cycle (0
  // rounds); robot 0 first, then robot 1, ends one round.  Robot 0
  // computing again and again is an unfair zero-cost loop: the maximum is 1.
  QuantitativeBuilder b(2);
  b.state({act({{0, "1"}}, 0, "0"), act({{1, "1"}}, 1, "0")}).state({act({{1, "1"}}, 0, "0")});
  const std::vector<bool> apart{false, true};
  const RoundProduct p = round_product(b.g, apart, {3u, 3u});
  // (0, nothing), (0, robot 0 completed), APART.
  EXPECT_EQ(p.graph.states(), 3u);
  const ExpectedCost c = expected_cost(p.graph, p.apart, p.rounds, p.round_values);
  ASSERT_EQ(c.status, CostStatus::finite) << c.reason;
  EXPECT_NEAR(c.value, 1.0, 1e-12);
}

TEST(RoundProduct, ACycleEndsAtTheMoveThatReachesTheDestination) {
  // One robot: in 0 it computes a move (state 1, robot moving), in 1 the
  // move reaches the destination (state 2, APART): one round, at the move.
  QuantitativeBuilder b(1);
  HandAction move = act({{2, "1"}}, 0, "0");
  move.compute = false;
  b.state({act({{1, "1"}}, 0, "0")}).state({move}).state({act({{2, "1"}}, 0, "0")});
  const RoundProduct p = round_product(b.g, {false, false, true}, {1u, 0u, 1u});
  ASSERT_EQ(p.rounds.size(), 2u);
  EXPECT_EQ(p.round_values[p.rounds[0]], 0);
  EXPECT_EQ(p.round_values[p.rounds[1]], 1);
  const ExpectedCost c = expected_cost(p.graph, p.apart, p.rounds, p.round_values);
  ASSERT_EQ(c.status, CostStatus::finite);
  EXPECT_NEAR(c.value, 1.0, 1e-12);
}

}  // namespace
}  // namespace ascat
