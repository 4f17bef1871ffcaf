// The product of the game with the last robot that computed: its states,
// choices and labels on a graph built by hand, and, on explored games, the
// equivalence it exists for -- the game has a good end component iff the
// product has an end component through a collision state and a state
// labelled c<k> for every robot k (the generalised Büchi condition of the
// exported LTL property), computed by the engine's own end components on
// the product.
#include "engine/export/fair_product.hpp"

#include "engine/analysis/end_components.hpp"
#include "engine/analysis/good_end_component.hpp"
#include "tests/support/explored_game.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace ascat {
namespace {

/// A quantitative graph from a list of states, each a list of actions
/// (robot, compute, outcomes (target, probability), escape mass).
struct HandAction {
  std::uint16_t robot;
  bool compute;
  std::vector<std::pair<StateId, Rational>> outcomes;
  Rational escape = 0;
};

GameGraph hand_graph(std::size_t robots, const std::vector<std::vector<HandAction>>& states,
                     const std::vector<bool>& explored, const std::vector<bool>& collision) {
  GameGraph g;
  g.robots = robots;
  auto value = [&](const Rational& v) {
    for (std::size_t i = 0; i < g.values.size(); ++i)
      if (g.values[i] == v) return static_cast<std::uint32_t>(i);
    g.values.push_back(v);
    return static_cast<std::uint32_t>(g.values.size() - 1);
  };
  for (const auto& actions : states) {
    for (const HandAction& a : actions) {
      g.actions.push_back(ActionInfo{a.robot, a.compute, sgn(a.escape) != 0});
      for (const auto& [t, p] : a.outcomes) {
        g.targets.push_back(t);
        g.target_probability.push_back(value(p));
      }
      g.target_begin.push_back(g.targets.size());
      g.add_action_values(value(a.escape), 0);
    }
    g.action_begin.push_back(g.actions.size());
  }
  g.explored = explored;
  g.collision = collision;
  return g;
}

TEST(FairProduct, PairsChoicesAndLabelsOfAHandBuiltGame) {
  // State 0: a compute of robot 0 to 1 or 2, and a move of robot 1 back to
  // 0; state 1 (a collision): a compute of robot 1 whose two outcomes land
  // on 1; state 2: not expanded.
  const GameGraph g = hand_graph(2,
                                 {{HandAction{0, true, {{1, Rational(1, 2)}, {2, Rational(1, 2)}}},
                                   HandAction{1, false, {{0, Rational(1)}}}},
                                  {HandAction{1, true, {{1, Rational(1, 3)}, {1, Rational(2, 3)}}}},
                                  {}},
                                 {true, true, false}, {false, true, false});
  const FairProduct p = fair_product(g);
  ASSERT_EQ(p.size(), 4u);
  const std::vector<std::pair<StateId, int>> expected{{0, -1}, {1, 0}, {1, 1}, {2, -1}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(p.states[i].game, expected[i].first) << i;
    EXPECT_EQ(p.states[i].last, expected[i].second) << i;
  }
  EXPECT_EQ(p.initial, 0u);
  EXPECT_FALSE(p.states[0].collision);
  EXPECT_TRUE(p.states[1].collision);
  EXPECT_TRUE(p.states[2].collision);
  EXPECT_TRUE(p.states[3].truncated);
  EXPECT_FALSE(p.states[3].collision);  // unexplored: nothing claimed
  EXPECT_EQ(p.choices(), 5u);           // 2 + 1 + 1 + the self-loop of (2, -1)
  EXPECT_EQ(p.transitions(), 6u);       // the two outcomes onto state 1 are one
  // (1, 0) computes robot 1 into (1, 1) with probability 1/3 + 2/3.
  const auto c = p.choice_begin[1];
  ASSERT_EQ(p.transition_begin[c + 1] - p.transition_begin[c], 1u);
  EXPECT_EQ(p.targets[p.transition_begin[c]], 2u);
  EXPECT_EQ(p.p(p.transition_begin[c]), 1);
  // The unexplored state loops.
  const auto loop = p.choice_begin[3];
  EXPECT_EQ(p.choice_action[loop], FairProduct::kNoAction);
  EXPECT_EQ(p.targets[p.transition_begin[loop]], 3u);
  EXPECT_EQ(p.unexplored_states, 1u);
  EXPECT_FALSE(p.complete());
  EXPECT_FALSE(p.has_sink);
}

TEST(FairProduct, EscapingMassGoesToOneAbsorbingSink) {
  const GameGraph g = hand_graph(1, {{HandAction{0, true, {{0, Rational(1, 4)}}, Rational(3, 4)}}}, {true}, {false});
  const FairProduct p = fair_product(g);
  ASSERT_EQ(p.size(), 3u);  // (0, -1), (0, 0), the sink
  EXPECT_TRUE(p.has_sink);
  EXPECT_EQ(p.escaping_actions, 1u);
  EXPECT_EQ(p.states[2].game, 1u);  // the number of game states
  EXPECT_TRUE(p.states[2].truncated);
  const auto c = p.choice_begin[0];
  ASSERT_EQ(p.transition_begin[c + 1] - p.transition_begin[c], 2u);
  EXPECT_EQ(p.targets[p.transition_begin[c]], 1u);
  EXPECT_EQ(p.p(p.transition_begin[c]), Rational(1, 4));
  EXPECT_EQ(p.targets[p.transition_begin[c] + 1], 2u);
  EXPECT_EQ(p.p(p.transition_begin[c] + 1), Rational(3, 4));
  EXPECT_FALSE(p.complete());
}

TEST(FairProduct, ProbabilitiesThatDoNotSumToOneAreABug) {
  const GameGraph g = hand_graph(1, {{HandAction{0, true, {{0, Rational(1, 4)}}}}}, {true}, {false});
  EXPECT_THROW(fair_product(g), std::logic_error);
}

TEST(FairProduct, TheFormulaNamesEveryRobot) {
  EXPECT_EQ(fairness_formula(2), "(G F \"collision\") & (G F \"c0\") & (G F \"c1\")");
}

/// The product as a game graph, for the engine's end components.
GameGraph as_graph(const FairProduct& p) {
  GameGraph g;
  g.robots = p.robots;
  for (std::size_t s = 0; s < p.size(); ++s) {
    for (auto c = p.choice_begin[s]; c < p.choice_begin[s + 1]; ++c) {
      g.actions.push_back(ActionInfo{});
      for (auto t = p.transition_begin[c]; t < p.transition_begin[c + 1]; ++t) g.targets.push_back(p.targets[t]);
      g.target_begin.push_back(g.targets.size());
    }
    g.action_begin.push_back(g.actions.size());
    g.explored.push_back(true);
    g.collision.push_back(p.states[s].collision);
  }
  return g;
}

/// Whether some end component of the product holds a collision state and a
/// state labelled c<k> for every robot k: the condition under which the LTL
/// property G F collision & G F c0 & ... has positive maximal probability.
bool product_satisfies(const FairProduct& p) {
  const GameGraph pg = as_graph(p);
  const EndComponents ec = end_components(pg);
  for (std::size_t i = 0; i < ec.components.size(); ++i) {
    const ComponentList::View component = ec.components[i];
    bool collision = false;
    std::vector<bool> computed(p.robots, false);
    for (StateId s : component) {
      collision = collision || p.states[s].collision;
      if (p.states[s].last >= 0) computed[static_cast<std::size_t>(p.states[s].last)] = true;
    }
    bool all = collision;
    for (bool b : computed) all = all && b;
    if (all) return true;
  }
  return false;
}

struct Outcome {
  bool game_good = false;
  bool product_good = false;
  bool complete = false;
  std::size_t states = 0;
};

Outcome check(const std::string& algorithm, const std::map<std::string, std::string>& params, const std::string& start,
              int robots, std::size_t max_states = 2'000'000, bool multiplicity = true) {
  Outcome o;
  testing::with_game({algorithm, params, start, robots, max_states, multiplicity}, [&](const Explorer& ex, const Findings&) {
    const GameGraph& g = ex.graph();
    o.game_good = good_end_component(g, end_components(g)).has_value();
    const FairProduct p = fair_product(g);
    o.product_good = product_satisfies(p);
    o.complete = p.complete();
    o.states = p.size();
    // Every product state's game state exists, and the product is at least
    // as large as the game (each game state once at least).
    EXPECT_GE(p.size(), g.states());
  });
  return o;
}

TEST(FairProduct, AGoodEndComponentIsAProductEndComponentOfTheProperty) {
  // Complete refutations.
  Outcome o = check("alg1", {{"u", "alternating"}}, "together", 2);
  EXPECT_FALSE(o.game_good);
  EXPECT_FALSE(o.product_good);
  EXPECT_TRUE(o.complete);
  o = check("alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, "together", 2);
  EXPECT_FALSE(o.game_good);
  EXPECT_FALSE(o.product_good);
  EXPECT_TRUE(o.complete);
  // Counterexamples (found by a probe: the graph is partial, and the
  // product's truncated states take no part).
  o = check("alg1", {{"u", "alternating"}}, "together", 3);
  EXPECT_TRUE(o.game_good);
  EXPECT_TRUE(o.product_good);
  EXPECT_FALSE(o.complete);
  o = check("table", {{"outcomes", "1/2:0,0;1/2:1,0"}}, "line", 2, 2'000'000, false);
  EXPECT_TRUE(o.game_good);
  EXPECT_TRUE(o.product_good);
  o = check("alg1", {{"u", "periodic:1,0;2,0"}}, "together", 2);
  EXPECT_TRUE(o.game_good);
  EXPECT_TRUE(o.product_good);
  // A truncated game without one.
  o = check("alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, "together", 3, 300);
  EXPECT_FALSE(o.game_good);
  EXPECT_FALSE(o.product_good);
  EXPECT_FALSE(o.complete);
}

}  // namespace
}  // namespace ascat
