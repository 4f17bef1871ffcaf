// Fairness in the game modulo the robots' permutations, on hand-built game
// graphs: the two small examples of docs/explorer.md ("Robot symmetry") on
// which "every position computes somewhere" answers wrongly, one in each
// direction, and a few more.
#include "engine/analysis/symmetric_fairness.hpp"

#include "engine/analysis/good_end_component.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ascat {
namespace {

/// One action: a compute (or not) of the robot at `position`, onto
/// (target, permutation id) pairs.
struct Act {
  std::uint16_t position;
  bool compute;
  std::vector<std::pair<StateId, std::uint32_t>> targets;
};

/// A symmetric game graph of `robots` robots with the given permutation
/// table (the identity first), states given by their actions.
GameGraph symmetric_graph(std::size_t robots, const std::vector<std::vector<std::uint16_t>>& permutations,
                          const std::vector<std::vector<Act>>& states, const std::vector<bool>& collision) {
  GameGraph g;
  g.robots = robots;
  g.robot_symmetry = true;
  for (const auto& p : permutations) g.permutations.insert(g.permutations.end(), p.begin(), p.end());
  for (const auto& acts : states) {
    for (const Act& a : acts) {
      ActionInfo info;
      info.robot = a.position;
      info.compute = a.compute;
      g.actions.push_back(info);
      for (const auto& [t, p] : a.targets) {
        g.targets.push_back(t);
        g.target_permutation.push_back(p);
      }
      g.target_begin.push_back(g.targets.size());
    }
    g.action_begin.push_back(g.actions.size());
    g.explored.push_back(true);
  }
  g.collision = collision;
  return g;
}

/// The naive test this file guards against: every position has a kept
/// compute action somewhere in the component.
bool every_position_computes(const GameGraph& g, const EndComponents& ec, std::size_t i) {
  std::vector<bool> seen(g.robots, false);
  for (StateId s : ec.components[i]) {
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (ec.action_kept[a] && g.actions[a].compute) seen[g.actions[a].robot] = true;
    }
  }
  for (bool b : seen) if (!b) return false;
  return true;
}

const std::vector<std::vector<std::uint16_t>> kTwo{{0, 1}, {1, 0}};  // identity, swap

TEST(SymmetricFairness, EveryPositionComputingIsNotEveryRobotComputing) {
  // Q = {r0, r1}: position 0 computes at r0, position 1 at r1, and both
  // transitions swap the labels.  Robot 0 sits at position 0 of r0 and
  // position 1 of r1: it computes.  Robot 1 sits at position 1 of r0 and
  // position 0 of r1: it never computes.  The lift is unfair.
  const GameGraph g = symmetric_graph(2, kTwo, {{{0, true, {{1, 1}}}}, {{{1, true, {{0, 1}}}}}}, {true, false});
  const EndComponents ec = end_components(g);
  ASSERT_EQ(ec.components.size(), 1u);
  EXPECT_TRUE(every_position_computes(g, ec, 0));  // the naive answer: a false counterexample
  EXPECT_FALSE(symmetric_fairness(g, ec, 0));
  EXPECT_FALSE(is_good_component(g, ec, 0));
}

TEST(SymmetricFairness, ALoopThatSwapsTheRobotsIsFairWithOnePositionComputing) {
  // Q = {r0}: only position 0 ever computes, but the loop swaps the robots,
  // so robot 0 and robot 1 take turns at position 0: both compute.
  const GameGraph g = symmetric_graph(2, kTwo, {{{0, true, {{0, 1}}}}}, {true});
  const EndComponents ec = end_components(g);
  ASSERT_EQ(ec.components.size(), 1u);
  EXPECT_FALSE(every_position_computes(g, ec, 0));  // the naive answer: a lost counterexample
  EXPECT_TRUE(symmetric_fairness(g, ec, 0));
  EXPECT_TRUE(is_good_component(g, ec, 0));
}

TEST(SymmetricFairness, IdentityPermutationsAreThePlainTest) {
  // Without swaps the positions are the robots.
  const GameGraph only0 = symmetric_graph(2, kTwo, {{{0, true, {{0, 0}}}}}, {true});
  EXPECT_FALSE(symmetric_fairness(only0, end_components(only0), 0));
  const GameGraph both = symmetric_graph(2, kTwo, {{{0, true, {{0, 0}}}, {1, true, {{0, 0}}}}}, {true});
  EXPECT_TRUE(symmetric_fairness(both, end_components(both), 0));
  // No collision: never good, fair or not.
  const GameGraph apart = symmetric_graph(2, kTwo, {{{0, true, {{0, 1}}}}}, {false});
  EXPECT_FALSE(is_good_component(apart, end_components(apart), 0));
}

TEST(SymmetricFairness, ThreeRobotsAndACycleOfOrderThree) {
  // One state, position 0 computes, the loop rotates the positions (0 -> 1
  // -> 2 -> 0): every robot reaches position 0.  With a swap of 1 and 2
  // instead, robot 0 stays at position 0 and the others never compute.
  const std::vector<std::vector<std::uint16_t>> perms{{0, 1, 2}, {1, 2, 0}, {0, 2, 1}};
  const GameGraph rotate = symmetric_graph(3, perms, {{{0, true, {{0, 1}}}}}, {true});
  EXPECT_TRUE(symmetric_fairness(rotate, end_components(rotate), 0));
  const GameGraph swap = symmetric_graph(3, perms, {{{0, true, {{0, 2}}}}}, {true});
  EXPECT_FALSE(symmetric_fairness(swap, end_components(swap), 0));
  // Two outcomes, one swapping 1 and 2, one rotating: fair (the rotation
  // brings every robot to position 0).
  const GameGraph mixed = symmetric_graph(3, perms, {{{0, true, {{0, 2}, {0, 1}}}}}, {true});
  EXPECT_TRUE(symmetric_fairness(mixed, end_components(mixed), 0));
}

TEST(SymmetricFairness, WithoutSymmetryEveryRobotNeedsItsOwnCompute) {
  GameGraph g = symmetric_graph(2, kTwo, {{{0, true, {{0, 1}}}}}, {true});
  g.robot_symmetry = false;
  g.target_permutation.clear();
  g.permutations.clear();
  EXPECT_FALSE(symmetric_fairness(g, end_components(g), 0));
}

}  // namespace
}  // namespace ascat
