#pragma once
/// \file game_graph.hpp
/// The explored game as an immutable graph for the analyses: states, the
/// scheduler's actions in each, and chance's targets of each action, in
/// compressed-row form, with the exact probability of every target, the
/// exact mass that escapes each action and each action's expected coins.
/// Exact values are kept once each in a table (`values`): a game has few
/// distinct probabilities, so a target costs 4 bytes more and an action 8.

#include "geometry/exact.hpp"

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
  /// Per target (parallel to `targets`): the index in `values` of the
  /// probability of its outcome.  Targets stay one per outcome, in the
  /// outcome order of the action (certificates and paths rely on it), so
  /// two outcomes that land on the same canonical state are two entries
  /// whose probabilities add up in any sum over the targets.
  std::vector<std::uint32_t> target_probability;
  /// Per action: the index in `values` of the mass that leaves the explored
  /// game (the residual of a truncated distribution plus the probabilities
  /// of the dropped successors); values[0] = 0 when it does not escape.
  std::vector<std::uint32_t> action_escape;
  /// Per action: the index in `values` of its expected coins (the sum over
  /// its outcomes, dropped or not, of probability x coins given the outcome;
  /// the residual of a truncated distribution is not in it).
  std::vector<std::uint32_t> action_coins;
  /// The distinct exact values the indexes above point to; values[0] = 0.
  std::vector<Rational> values{Rational(0)};
  /// Robot symmetry (docs/explorer.md, "Robot symmetry"): the states are
  /// classes modulo the robots' permutations too.  Then, per target
  /// (parallel to `targets`), the index of a permutation in `permutations`:
  /// the robot at position j of the action's successor sits at position
  /// permutation[j] of the target state.  Both empty without symmetry.
  bool robot_symmetry = false;
  std::vector<std::uint32_t> target_permutation;
  /// `robots` entries per permutation, back to back; permutation 0 is the
  /// identity (when robot_symmetry).
  std::vector<std::uint16_t> permutations;
  std::vector<bool> explored;                  ///< per state: its actions are listed
  std::vector<bool> collision;                 ///< per state: two robots share a location

  std::size_t states() const { return explored.size(); }
  std::uint64_t first_action(StateId s) const { return action_begin[s]; }
  std::uint64_t end_action(StateId s) const { return action_begin[s + 1]; }
  /// The exact values of target `t` and action `a`.
  const Rational& probability(std::uint64_t t) const { return values[target_probability[t]]; }
  const Rational& escape_mass(std::uint64_t a) const { return values[action_escape[a]]; }
  const Rational& coins(std::uint64_t a) const { return values[action_coins[a]]; }
  /// The permutation of target `t` (robot_symmetry only).
  const std::uint16_t* permutation(std::uint64_t t) const {
    return permutations.data() + static_cast<std::size_t>(target_permutation[t]) * robots;
  }
  /// Whether the probabilities, escape masses and coins are filled (the
  /// explorer fills them; graphs built by hand for qualitative tests may
  /// leave them empty).
  bool quantitative() const {
    return target_probability.size() == targets.size() && action_escape.size() == actions.size() &&
           action_coins.size() == actions.size();
  }
};

}  // namespace ascat
