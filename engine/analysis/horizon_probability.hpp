#pragma once
/// \file horizon_probability.hpp
/// The scheduler's best probability that the robots are not scattered
/// after H atomic steps, in exact rationals, by backward induction on the
/// explored game (docs/analysis.md, "Probability within a horizon").

#include "engine/analysis/game_graph.hpp"

#include <cstddef>
#include <vector>

namespace ascat {

/// An exact interval [lower, upper] of a probability.
struct ProbabilityBounds {
  Rational lower{0};
  Rational upper{0};
  bool exact() const { return lower == upper; }
};

struct HorizonProbability {
  /// At the initial state, after `horizon` steps.
  ProbabilityBounds value;
  /// At the initial state after h steps, for h = 0 .. horizon.
  std::vector<ProbabilityBounds> by_horizon;
};

/// V_h(s), the maximum over the scheduler's actions of the average over the
/// coins of V_{h-1} at the targets, with V_0(s) = 0 when `apart[s]` and 1
/// otherwise.  APART states are absorbing with value 0 at every horizon:
/// the paper's algorithms make APART a safe zone (a lone robot stays), so a
/// run that reaches it is scattered for ever; for an algorithm where it is
/// not, the value is the probability of not having reached APART.  The
/// explored game may be incomplete: the mass an action lets escape counts 0
/// in `lower` and 1 in `upper`, and so does, from horizon 1 on, an
/// unexplored state that is not APART (an unexplored APART state is 0 in
/// both).  An explored state without actions keeps its value.  The true
/// value of the whole game lies in the interval; both ends are equal when
/// nothing escapes within the horizon.
/// Preconditions: g.quantitative(); apart.size() == g.states().
/// Cost: O(horizon x (states + transitions)) exact rational operations
/// over the states within `horizon` steps of g.initial only (a breadth-first
/// pass finds them); memory four rationals per such state and 4 bytes per
/// state, admitted through the installed
/// StopSignal (algorithms/distribution.hpp), which the loops poll: a limit
/// reached throws out of it.
HorizonProbability horizon_probability(const GameGraph& g, const std::vector<bool>& apart, std::size_t horizon);

}  // namespace ascat
