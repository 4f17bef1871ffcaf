#pragma once
/// \file end_components.hpp
/// Maximal end components of the explored game, by iterated SCC
/// decomposition (engine/analysis/strong_components.hpp, straight on the graph's own
/// arrays), removing the actions that leave their SCC, as Storm does.  Graph
/// algorithms only: no numerics.

#include "engine/analysis/game_graph.hpp"

#include <vector>

namespace ascat {

struct EndComponents {
  /// States of each maximal end component, increasing.
  std::vector<std::vector<StateId>> components;
  /// Per action: it stays inside its state's end component.
  std::vector<bool> action_kept;
};

/// Maximal end components.  An action that escapes (truncated distribution,
/// dropped successor) or has a target in an unexplored state is never part
/// of an end component.  Cost: O(iterations * (states + transitions)), at
/// most `states` iterations, few in practice; memory at most
/// end_components_bytes(), admitted through the installed StopSignal
/// (algorithms/distribution.hpp), which the loops also poll: a limit
/// reached throws out of it.
EndComponents end_components(const GameGraph& g);

/// The same, among the states where `inside` is true only (an action with a
/// target outside is never part of an end component): e.g. the end
/// components that avoid APART.  Precondition: inside.size() == g.states().
EndComponents end_components(const GameGraph& g, const std::vector<bool>& inside);

/// An upper bound of the memory end_components() allocates for a graph of
/// this size (the explorer keeps it free while it explores).
std::size_t end_components_bytes(std::size_t states, std::size_t actions);

}  // namespace ascat
