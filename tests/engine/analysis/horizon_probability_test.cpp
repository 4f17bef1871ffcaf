// The probability of not being scattered within a horizon, on hand-built
// games whose values are worked out in the comments.
#include "engine/analysis/horizon_probability.hpp"

#include "tests/support/quantitative_graph.hpp"

#include <gtest/gtest.h>

namespace ascat {
namespace {

using testing::HandAction;
using testing::QuantitativeBuilder;

Rational q(const std::string& s) { return parse_rational(s); }

TEST(HorizonProbability, CoinFlipHalvesAtEveryStep) {
  // State 0 flips a fair coin: heads stays, tails reaches APART (state 1).
  // V_h(0) = 1/2 V_{h-1}(0) = 2^-h.
  QuantitativeBuilder b;
  b.state({HandAction{{{0, "1/2"}, {1, "1/2"}}}}).state({HandAction{{{1, "1"}}}});
  const HorizonProbability r = horizon_probability(b.g, {false, true}, 10);
  ASSERT_EQ(r.by_horizon.size(), 11u);
  for (std::size_t h = 0; h <= 10; ++h) {
    EXPECT_EQ(r.by_horizon[h].lower, Rational(1, 1u << h)) << h;
    EXPECT_TRUE(r.by_horizon[h].exact()) << h;
  }
  EXPECT_EQ(r.value.lower, q("1/1024"));
}

TEST(HorizonProbability, TheSchedulerTakesTheBestAction) {
  // Two actions: stay with 1/3 or with 1/2; the maximum is 2^-h, and a
  // third action into APART at once changes nothing.
  QuantitativeBuilder b;
  b.state({HandAction{{{0, "1/3"}, {1, "2/3"}}}, HandAction{{{0, "1/2"}, {1, "1/2"}}}, HandAction{{{1, "1"}}}})
      .state({HandAction{{{1, "1"}}}});
  const HorizonProbability r = horizon_probability(b.g, {false, true}, 3);
  EXPECT_EQ(r.value.lower, q("1/8"));
  EXPECT_EQ(r.value.upper, q("1/8"));
}

TEST(HorizonProbability, ApartIsAbsorbingAndZeroAtEveryHorizon) {
  // State 1 is APART but its action leads back to 0: absorbing all the same.
  QuantitativeBuilder b;
  b.state({HandAction{{{1, "1"}}}}).state({HandAction{{{0, "1"}}}});
  const HorizonProbability r = horizon_probability(b.g, {false, true}, 4);
  EXPECT_EQ(r.by_horizon[0].lower, 1);
  for (std::size_t h = 1; h <= 4; ++h) EXPECT_EQ(r.by_horizon[h].upper, 0) << h;
  b.g.initial = 1;
  EXPECT_EQ(horizon_probability(b.g, {false, true}, 4).by_horizon[0].upper, 0);
}

TEST(HorizonProbability, EscapingMassCountsZeroBelowAndOneAbove) {
  // 1/2 stays, 1/4 reaches APART, 1/4 escapes: lower_h = 2^-h, upper_h =
  // 1/4 + upper_{h-1}/2: 1, 3/4, 5/8, 9/16.
  QuantitativeBuilder b;
  HandAction a{{{0, "1/2"}, {1, "1/4"}}};
  a.escape = "1/4";
  b.state({a}).state({HandAction{{{1, "1"}}}});
  const HorizonProbability r = horizon_probability(b.g, {false, true}, 3);
  EXPECT_EQ(r.by_horizon[1].lower, q("1/2"));
  EXPECT_EQ(r.by_horizon[1].upper, q("3/4"));
  EXPECT_EQ(r.by_horizon[2].upper, q("5/8"));
  EXPECT_EQ(r.value.lower, q("1/8"));
  EXPECT_EQ(r.value.upper, q("9/16"));
  EXPECT_FALSE(r.value.exact());
}

TEST(HorizonProbability, UnexploredStatesAreUnknownFromHorizonOne) {
  // 0 -> 1/2 unexplored state 1, 1/2 APART state 2; state 3 is unexplored
  // and APART.  V_0(1) = 1 (not APART), so V_1(0) = 1/2 exactly; V_1(1) is
  // in [0, 1], so V_2(0) is in [0, 1/2].
  QuantitativeBuilder b;
  b.state({HandAction{{{1, "1/2"}, {2, "1/2"}}}, HandAction{{{3, "1"}}}}).unexplored().state({HandAction{{{2, "1"}}}}).unexplored();
  const std::vector<bool> apart{false, false, true, true};
  const HorizonProbability r = horizon_probability(b.g, apart, 2);
  EXPECT_EQ(r.by_horizon[1].lower, q("1/2"));
  EXPECT_EQ(r.by_horizon[1].upper, q("1/2"));
  EXPECT_EQ(r.value.lower, 0);
  EXPECT_EQ(r.value.upper, q("1/2"));
}

TEST(HorizonProbability, OutcomesOnTheSameStateAddUp) {
  // Two outcomes of 1/4 onto state 0 and one of 1/2 onto APART: as one
  // outcome of 1/2 onto 0.
  QuantitativeBuilder b;
  b.state({HandAction{{{0, "1/4"}, {1, "1/2"}, {0, "1/4"}}}}).state({HandAction{{{1, "1"}}}});
  EXPECT_EQ(horizon_probability(b.g, {false, true}, 2).value.lower, q("1/4"));
}

TEST(HorizonProbability, AChainReachesApartAtItsLength) {
  // 0 -> 1 -> 2 -> 3 -> 4 (APART): not scattered after h steps iff h < 4.
  // Each horizon visits only the states it can reach, so this checks that
  // the ball of the horizon is cut right at every length.
  QuantitativeBuilder b;
  for (StateId s = 0; s < 4; ++s) b.state({HandAction{{{s + 1, "1"}}}});
  b.state({HandAction{{{4, "1"}}}});
  const std::vector<bool> apart{false, false, false, false, true};
  for (std::size_t horizon = 0; horizon <= 6; ++horizon) {
    const HorizonProbability r = horizon_probability(b.g, apart, horizon);
    ASSERT_EQ(r.by_horizon.size(), horizon + 1);
    for (std::size_t h = 0; h <= horizon; ++h) EXPECT_EQ(r.by_horizon[h].lower, h < 4 ? 1 : 0) << horizon << " " << h;
  }
}

}  // namespace
}  // namespace ascat
