#pragma once
/// \file game_graph.hpp
/// The explored game as an immutable graph for the analyses: states, the
/// scheduler's actions in each, and chance's targets of each action, in
/// compressed-row form, with the exact probability of every target, the
/// exact mass that escapes each action and each action's expected coins.
/// Exact values are kept once each in a table (`values`): a game has few
/// distinct probabilities, so a target costs 4 bytes more and an action 4
/// (for its escape and coins together, through a table of distinct pairs).

#include "geometry/exact.hpp"

#include <cstdint>
#include <vector>

namespace ascat {

/// A state of the game: the explorer's store hands the ids out in the order
/// it meets the states, and the graph is indexed by them.
using StateId = std::uint32_t;

/// An index into a graph's actions or targets.  32 bits: a game of 10^8
/// states has some 4 * 10^8 targets, and the offsets are most of the
/// graph's memory after the store.  The explorer stops (as at
/// --max-states) before a count would pass kMaxGraphOffset.
using GraphOffset = std::uint32_t;
constexpr std::uint64_t kMaxGraphOffset = 0xffffffffULL;

struct ActionInfo {
  std::uint16_t robot = 0;
  bool compute = false;  ///< a Look-Compute (counts for fairness)
  bool escape = false;   ///< some mass leaves the explored game (truncated distribution or dropped successor)
};

/// The exact values of an action, as indexes in GameGraph::values.
struct ActionValues {
  /// The mass that leaves the explored game (the residual of a truncated
  /// distribution plus the probabilities of the dropped successors);
  /// values[0] = 0 when it does not escape.
  std::uint32_t escape = 0;
  /// Its expected coins (the sum over its outcomes, dropped or not, of
  /// probability x coins given the outcome; the residual of a truncated
  /// distribution is not in it).
  std::uint32_t coins = 0;
  bool operator==(const ActionValues& o) const { return escape == o.escape && coins == o.coins; }
  bool operator<(const ActionValues& o) const { return escape != o.escape ? escape < o.escape : coins < o.coins; }
};

struct GameGraph {
  std::size_t robots = 0;
  StateId initial = 0;
  std::vector<GraphOffset> action_begin{0};  ///< per state; size states + 1
  std::vector<ActionInfo> actions;
  std::vector<GraphOffset> target_begin{0};  ///< per action; size actions + 1
  std::vector<StateId> targets;
  /// Per target (parallel to `targets`): the index in `values` of the
  /// probability of its outcome.  Targets stay one per outcome, in the
  /// outcome order of the action (certificates and paths rely on it), so
  /// two outcomes that land on the same canonical state are two entries
  /// whose probabilities add up in any sum over the targets.
  std::vector<std::uint32_t> target_probability;
  /// Per action: the index in `value_pairs` of its escape and coins (a game
  /// has few distinct pairs, so an action costs 4 bytes for both).
  std::vector<std::uint32_t> action_values;
  /// The distinct pairs of indexes in `values` that actions point to.
  std::vector<ActionValues> value_pairs;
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
  const Rational& escape_mass(std::uint64_t a) const { return values[escape_id(a)]; }
  const Rational& coins(std::uint64_t a) const { return values[coins_id(a)]; }
  /// The indexes in `values` of the escape and the coins of action `a`.
  std::uint32_t escape_id(std::uint64_t a) const { return value_pairs[action_values[a]].escape; }
  std::uint32_t coins_id(std::uint64_t a) const { return value_pairs[action_values[a]].coins; }
  /// coins_id() of every action (4 bytes per action, allocated).
  std::vector<std::uint32_t> coin_ids() const {
    std::vector<std::uint32_t> ids(action_values.size());
    for (std::size_t a = 0; a < ids.size(); ++a) ids[a] = coins_id(a);
    return ids;
  }
  /// Appends the values of the next action (for graphs built by hand: a
  /// linear search for the pair; the explorer keeps its own index).
  void add_action_values(std::uint32_t escape, std::uint32_t coins) {
    const ActionValues v{escape, coins};
    std::size_t i = 0;
    while (i < value_pairs.size() && !(value_pairs[i] == v)) ++i;
    if (i == value_pairs.size()) value_pairs.push_back(v);
    action_values.push_back(static_cast<std::uint32_t>(i));
  }
  /// The permutation of target `t` (robot_symmetry only).
  const std::uint16_t* permutation(std::uint64_t t) const {
    return permutations.data() + static_cast<std::size_t>(target_permutation[t]) * robots;
  }
  /// Whether the probabilities, escape masses and coins are filled (the
  /// explorer fills them; graphs built by hand for qualitative tests may
  /// leave them empty).
  bool quantitative() const {
    return target_probability.size() == targets.size() && action_values.size() == actions.size();
  }
};

}  // namespace ascat
