#pragma once
/// \file end_components.hpp
/// Maximal end components of the explored game, by iterated SCC
/// decomposition (Boost.Graph `strong_components`), removing the actions
/// that leave their SCC, as Storm does.  Graph algorithms only: no numerics.

#include "engine/game_graph.hpp"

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
/// most `states` iterations, few in practice.
EndComponents end_components(const GameGraph& g);

}  // namespace ascat
