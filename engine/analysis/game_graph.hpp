#pragma once
/// \file game_graph.hpp
/// The explored game as an immutable graph for the analyses: states, the
/// scheduler's actions in each, and chance's targets of each action, in
/// compressed-row form.  Probabilities are not kept: the qualitative
/// analyses only need which outcomes are possible.

#include <cstdint>
#include <vector>

namespace ascat {

/// A state of the game: the explorer's store hands the ids out in the order
/// it meets the states, and the graph is indexed by them.
using StateId = std::uint32_t;

struct ActionInfo {
  std::uint16_t robot = 0;
  bool compute = false;  ///< a Look-Compute (counts for fairness)
  bool escape = false;   ///< some mass leaves the explored game (truncated distribution or dropped successor)
};

struct GameGraph {
  std::size_t robots = 0;
  StateId initial = 0;
  std::vector<std::uint64_t> action_begin{0};  ///< per state; size states + 1
  std::vector<ActionInfo> actions;
  std::vector<std::uint64_t> target_begin{0};  ///< per action; size actions + 1
  std::vector<StateId> targets;
  std::vector<bool> explored;                  ///< per state: its actions are listed
  std::vector<bool> collision;                 ///< per state: two robots share a location

  std::size_t states() const { return explored.size(); }
  std::uint64_t first_action(StateId s) const { return action_begin[s]; }
  std::uint64_t end_action(StateId s) const { return action_begin[s + 1]; }
};

}  // namespace ascat
