// Small explorations: the graph is well formed, limits stop the search and
// mark what they left unexplored.
#include "engine/explorer.hpp"

#include "engine/model_rules.hpp"

#include <gtest/gtest.h>

#include <set>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;

Robot idle(long x, long y) { return {pt(x, y), pt(x, y)}; }

ProposalOptions basic() {
  ProposalOptions o;
  o.set = ProposalSet::basic;
  return o;
}

ProgressOptions quiet() {
  ProgressOptions p;
  p.show = false;
  return p;
}

void expect_well_formed(const Explorer& ex) {
  const GameGraph& g = ex.graph();
  const std::size_t n = g.states();
  ASSERT_EQ(ex.store().size(), n);
  ASSERT_EQ(g.action_begin.size(), n + 1);
  ASSERT_EQ(g.collision.size(), n);
  ASSERT_EQ(g.target_begin.size(), g.actions.size() + 1);
  EXPECT_EQ(g.action_begin.back(), g.actions.size());
  EXPECT_EQ(g.target_begin.back(), g.targets.size());
  EXPECT_EQ(g.initial, 0u);
  for (std::size_t s = 0; s + 1 < g.action_begin.size(); ++s) EXPECT_LE(g.action_begin[s], g.action_begin[s + 1]);
  for (StateId t : g.targets) EXPECT_LT(t, n);
  for (const ActionInfo& a : g.actions) EXPECT_LT(a.robot, g.robots);
  std::size_t explored = 0;
  for (StateId s = 0; s < n; ++s) {
    const Configuration c = ex.state(s);
    ASSERT_EQ(c.size(), g.robots);
    EXPECT_TRUE(c.front().l.is_zero());  // canonical
    EXPECT_EQ(canonical_form(c).configuration, c);
    EXPECT_EQ(g.collision[s], has_collision(c)) << s;
    if (!g.explored[s]) {
      EXPECT_EQ(g.first_action(s), g.end_action(s));
      continue;
    }
    ++explored;
    // An expanded state lists an action for each robot: computes when idle,
    // moves otherwise, and only those.
    std::set<int> robots;
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      const ActionInfo& info = g.actions[a];
      robots.insert(info.robot);
      EXPECT_EQ(info.compute, c[info.robot].idle());
    }
    EXPECT_EQ(robots.size(), g.robots) << "state " << s;
    // expand_stored lists the same actions.
    const std::vector<ExpandedAction> acts = ex.expand_stored(s);
    ASSERT_EQ(acts.size(), g.end_action(s) - g.first_action(s));
    for (std::size_t i = 0; i < acts.size(); ++i) {
      const auto a = g.first_action(s) + i;
      EXPECT_EQ(robot_of(acts[i].action.step), g.actions[a].robot);
      ASSERT_EQ(acts[i].targets.size(), acts[i].maps.size());
      std::size_t k = g.target_begin[a];
      for (std::size_t j = 0; j < acts[i].targets.size(); ++j) {
        if (!acts[i].targets[j]) continue;
        EXPECT_EQ(*acts[i].targets[j], g.targets[k++]);
        // The map sends the successor onto the stored state.
        const Configuration succ = successor(c, acts[i].action, acts[i].action.outcomes[j]);
        const Configuration stored = ex.state(*acts[i].targets[j]);
        for (std::size_t r = 0; r < succ.size(); ++r) {
          EXPECT_EQ(acts[i].maps[j].apply(succ[r].l), stored[r].l);
          EXPECT_EQ(acts[i].maps[j].apply(succ[r].d), stored[r].d);
        }
      }
      EXPECT_EQ(k, g.target_begin[a + 1]);
    }
  }
  EXPECT_EQ(explored, ex.stats().expanded);
}

TEST(Explorer, Alg1AlternatingTwoRobotsBasic) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const Model m = a->requirements().defaults;
  const SuccessorGenerator gen(m, *a, basic(), Expansion{});
  Explorer ex(gen, Quotient::similarity, ExplorationLimits{}, quiet());
  const Configuration start = {idle(3, 4), idle(3, 4)};
  ex.explore(start);
  const ExplorationStats& st = ex.stats();
  EXPECT_EQ(st.stop, StopReason::complete);
  EXPECT_TRUE(st.complete());
  EXPECT_EQ(st.unexplored(), 0u);
  EXPECT_EQ(st.truncated_actions, 0u);
  EXPECT_EQ(st.expanded, st.states);
  EXPECT_GT(st.states, 2u);
  EXPECT_EQ(st.actions, ex.graph().actions.size());
  EXPECT_EQ(st.transitions, ex.graph().targets.size());
  expect_well_formed(ex);
  // State 0 is the start: two robots stacked, idle.
  EXPECT_EQ(ex.state(0), (Configuration{idle(0, 0), idle(0, 0)}));
  EXPECT_TRUE(ex.graph().collision[0]);
  EXPECT_EQ(ex.start_map().apply(pt(3, 4)), pt(0, 0));
  // Both robots can compute in the start; each compute has two outcomes
  // (u = (1,0) with 2/3 and (0,1) with 1/3) that the quotient identifies
  // only when the frames make them similar.
  const std::vector<ExpandedAction> acts = ex.expand_stored(0);
  ASSERT_FALSE(acts.empty());
  for (const ExpandedAction& e : acts) {
    EXPECT_TRUE(std::holds_alternative<LookCompute>(e.action.step));
    ASSERT_EQ(e.action.outcomes.size(), 2u);
    EXPECT_EQ(e.action.outcomes[0].probability, Rational(2, 3));
    EXPECT_EQ(e.action.outcomes[1].probability, Rational(1, 3));
    EXPECT_FALSE(e.escape());
  }
  // APART is reachable (a state with both robots idle and apart).
  bool apart = false;
  for (StateId s = 0; s < st.states; ++s) apart = apart || is_apart(ex.state(s));
  EXPECT_TRUE(apart);
  // Deterministic: a second exploration gives the same graph.
  Explorer again(gen, Quotient::similarity, ExplorationLimits{}, quiet());
  again.explore(start);
  EXPECT_EQ(again.stats().states, st.states);
  EXPECT_EQ(again.graph().targets, ex.graph().targets);
}

TEST(Explorer, MaxStatesLeavesUnexploredStates) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{});
  ExplorationLimits lim;
  lim.max_states = 3;
  Explorer ex(gen, Quotient::similarity, lim, quiet());
  ex.explore({idle(0, 0), idle(0, 0), idle(0, 0)});
  const ExplorationStats& st = ex.stats();
  EXPECT_EQ(st.stop, StopReason::max_states);
  EXPECT_FALSE(st.complete());
  EXPECT_GT(st.unexplored(), 0u);
  EXPECT_GT(st.dropped, 0u);
  EXPECT_LE(st.states, 3u);
  expect_well_formed(ex);
}

TEST(Explorer, MaxDepthLeavesUnexploredStates) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{});
  ExplorationLimits lim;
  lim.max_depth = 1;
  Explorer ex(gen, Quotient::similarity, lim, quiet());
  ex.explore({idle(0, 0), idle(0, 0)});
  const ExplorationStats& st = ex.stats();
  EXPECT_EQ(st.stop, StopReason::max_depth);
  EXPECT_FALSE(st.complete());
  EXPECT_EQ(st.expanded, 1u);  // only the start (depth 0)
  EXPECT_GT(st.states, 1u);
  EXPECT_EQ(st.unexplored(), st.states - 1);
  EXPECT_TRUE(ex.graph().explored[0]);
  for (StateId s = 1; s < st.states; ++s) EXPECT_FALSE(ex.graph().explored[s]);
  expect_well_formed(ex);
}

TEST(Explorer, TruncatedDistributionsEscape) {
  // The circle is infinite: with 2 outcomes listed every draw loses mass.
  const auto a = make_algorithm({"alg1", {}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{2});
  ExplorationLimits lim;
  lim.max_depth = 1;
  Explorer ex(gen, Quotient::similarity, lim, quiet());
  ex.explore({idle(0, 0), idle(0, 0)});
  EXPECT_GT(ex.stats().truncated_actions, 0u);
  EXPECT_FALSE(ex.stats().complete());
  for (auto i = ex.graph().first_action(0); i < ex.graph().end_action(0); ++i) {
    EXPECT_TRUE(ex.graph().actions[i].escape);
  }
}

TEST(Explorer, GoalStopsTheSearch) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{});
  Explorer ex(gen, Quotient::similarity, ExplorationLimits{}, quiet());
  ex.explore({idle(0, 0), idle(0, 0)}, [](const Configuration&, const ExpandedAction& e) {
    return std::holds_alternative<MoveStep>(e.action.step);
  });
  EXPECT_EQ(ex.stats().stop, StopReason::goal);
  EXPECT_GE(ex.stats().expanded, 2u);  // the start has computes only
  expect_well_formed(ex);
  EXPECT_EQ(to_string(StopReason::goal), "answered");
  EXPECT_EQ(to_string(StopReason::max_states), "max-states");
}

}  // namespace
}  // namespace ascat
