#pragma once
/// \file strong_components.hpp
/// Strongly connected components by an iterative Tarjan search over a
/// compact adjacency: vertices, each with a run of actions, each with a run
/// of targets -- the shape of the explored game (engine/analysis/game_graph.hpp) and
/// of a certificate's strategy.  The end-component analysis, the
/// certificate writer and the certificate checker all use it.  Graph
/// algorithms only: no numerics, no explorer.

#include "engine/analysis/game_graph.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ascat {

/// A directed graph in two-level compressed-row form, borrowed from its
/// owner: vertex v has the actions action_begin[v] .. action_begin[v + 1] - 1,
/// action a the targets targets[target_begin[a]] .. targets[target_begin[a + 1] - 1],
/// and there is an edge v -> w for every target w of every action of v.
struct CompactAdjacency {
  const std::vector<GraphOffset>& action_begin;  ///< size vertices + 1, starts with 0
  const std::vector<GraphOffset>& target_begin;  ///< size actions + 1, starts with 0
  const std::vector<std::uint32_t>& targets;       ///< vertex numbers below vertices()

  std::size_t vertices() const { return action_begin.size() - 1; }
};

/// An owned CompactAdjacency, built vertex by vertex: the targets of an
/// action, then end_action(); the actions of a vertex, then end_vertex().
struct ActionGraph {
  std::vector<GraphOffset> action_begin{0};
  std::vector<GraphOffset> target_begin{0};
  std::vector<std::uint32_t> targets;

  void add_target(std::uint32_t w) { targets.push_back(w); }
  void end_action() { target_begin.push_back(static_cast<GraphOffset>(targets.size())); }
  void end_vertex() { action_begin.push_back(static_cast<GraphOffset>(target_begin.size() - 1)); }
  CompactAdjacency view() const { return {action_begin, target_begin, targets}; }
};

/// The part of a graph a search sees; a null pointer means all of it.
struct SccScope {
  /// Live vertices (size vertices()): the others have no component, and
  /// edges into them are ignored.
  const std::vector<bool>* vertices = nullptr;
  /// Kept actions (size target_begin.size() - 1): the others are ignored.
  const std::vector<bool>* actions = nullptr;
};

/// The search, with work space that repeated runs over graphs of the same
/// size reuse (the end-component analysis runs it once per iteration).
class StrongComponents {
public:
  /// Work space for up to `vertices` vertices: 8 bytes and a bit each, which
  /// the caller admits (algorithms/distribution.hpp, admit_allocation()) if
  /// it must; the stacks of the search are admitted as they grow.
  explicit StrongComponents(std::size_t vertices);

  /// Numbers the strongly connected components of the live vertices of `g`
  /// over their kept actions and returns how many there are: for every live
  /// v, `component[v]` is set (equal values <=> same component); the other
  /// entries are left as they are.  Components are numbered in the order the
  /// search completes them, roots tried by increasing vertex, so a
  /// component comes before every component that reaches it.
  /// Preconditions: g.vertices() is at most the size given to the
  /// constructor, `component` has g.vertices() entries.  Cost: O(vertices +
  /// actions + targets), no recursion; polls the installed StopSignal once
  /// per edge (a limit reached throws out of it).
  std::uint32_t run(const CompactAdjacency& g, const SccScope& scope, std::vector<std::uint32_t>& component);

private:
  struct Frame {
    std::uint32_t v;
    GraphOffset a;  ///< the next action of v to look at
    GraphOffset t;  ///< the next target of action a
  };
  void push(const CompactAdjacency& g, std::uint32_t v);

  std::vector<std::uint32_t> index_, low_;
  std::vector<bool> on_stack_;
  std::vector<std::uint32_t> stack_;
  std::vector<Frame> frames_;
  std::uint32_t counter_ = 0;
};

/// The components of the whole graph `g` (every vertex live, every action
/// kept): `component[v]` for every vertex, numbered as by
/// StrongComponents::run(); returns their number.  Same cost.
std::uint32_t strong_components(const CompactAdjacency& g, std::vector<std::uint32_t>& component);

}  // namespace ascat
