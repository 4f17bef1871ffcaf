#pragma once
/// \file round_product.hpp
/// The game with the memory that counts the paper's rounds (docs/model.md
/// section 8): rounds are not a function of the canonical state, so each
/// state is paired with, per robot, whether it started no cycle in the
/// current round, started one that is still going on, or completed one
/// started within the round.  A step that completes the last robot's cycle
/// ends the round (cost 1) and resets the memory.

#include "engine/analysis/game_graph.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ascat {

/// The most robots round_product() takes (two bits of memory per robot).
constexpr std::size_t kRoundProductMaxRobots = 16;

struct RoundProduct {
  /// States (game state, memory) reachable from (g.initial, nothing
  /// started); an APART state is one product state, with its memory reset
  /// (nothing is counted after APART), and keeps no actions.  Robots,
  /// actions, probabilities, escapes and coins are those of the game;
  /// an unexplored game state gives unexplored product states.
  GameGraph graph;
  std::vector<bool> apart;         ///< per product state
  std::vector<StateId> base;       ///< per product state: its game state
  /// Per product action: the index in round_values of the probability that
  /// its step ends a round (a table, as the graph keeps its coins).
  std::vector<std::uint32_t> rounds;
  std::vector<Rational> round_values{Rational(0)};
};

/// The product of `g` with the round memory.  `idle[s]` has bit k set when
/// robot k is idle in state s (robots keep their labels in canonical
/// states).  A cycle starts at a Look-Compute and ends when the robot is
/// idle again: at once when it computed to stay, else at the Move that
/// reaches or interrupts it.
/// Preconditions: g.quantitative(); g.robots <= kRoundProductMaxRobots;
/// apart.size() == idle.size() == g.states().
/// Cost: O(reachable product states x their actions' targets), at most
/// 3^robots product states per game state; memory admitted through the
/// installed StopSignal, which the loop polls.
RoundProduct round_product(const GameGraph& g, const std::vector<bool>& apart, const std::vector<std::uint32_t>& idle);

}  // namespace ascat
