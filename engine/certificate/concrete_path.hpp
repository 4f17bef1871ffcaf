#pragma once
/// \file concrete_path.hpp
/// Shortest positive-probability paths in the explored game, replayed on the
/// concrete start configuration (the canonical states are only images of
/// concrete configurations under similarities).

#include "engine/explore/explorer.hpp"
#include "engine/io/json_io.hpp"

#include <functional>
#include <optional>

namespace ascat {

/// The state nearest to state 0 (breadth-first over every explored action
/// and outcome) that satisfies `target`, or nothing.
std::optional<StateId> nearest_state(const GameGraph& g, const std::function<bool(StateId)>& target);

struct ConcretePath {
  Json steps = Json::array();   ///< the certificate's prefix steps (docs/certificates.md), in concrete coordinates
  Configuration configuration;  ///< the concrete configuration reached
  Similarity map;               ///< sends `configuration` onto the listed state reached
  /// Robot k of `configuration` is robot position[k] of the state reached
  /// (the identity without robot symmetry): `map` sends configuration[k]
  /// onto robot position[k] of it.
  std::vector<std::uint16_t> position;
};

/// Replays a shortest path from state 0 to `target`, then, when given, the
/// action `final_action` of `target` with its first stored outcome.
/// Frames and stops are mapped back through the similarities that the
/// canonical forms applied, and with robot symmetry each step's robot
/// through the targets' permutations (GameGraph::target_permutation).
/// Precondition: `target` is reachable.
ConcretePath concrete_path(const Explorer& ex, const Model& model, const Configuration& start, StateId target,
                           std::optional<std::size_t> final_action = std::nullopt);

}  // namespace ascat
