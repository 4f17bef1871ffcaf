#pragma once
/// \file end_components.hpp
/// Maximal end components of the explored game, by iterated SCC
/// decomposition straight on the graph's own arrays, removing the actions
/// that leave their SCC, as Storm does.  After the first decomposition the
/// SCCs are refined independently, on several threads if asked.  Graph
/// algorithms only: no numerics.

#include "engine/analysis/game_graph.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace ascat {

/// The states of several components in one array (a game has millions of
/// small end components: a vector each would cost more than its states).
class ComponentList {
public:
  /// The states of one component, borrowed from the list.
  struct View {
    const StateId* first = nullptr;
    const StateId* last = nullptr;
    const StateId* begin() const { return first; }
    const StateId* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
    bool empty() const { return first == last; }
    StateId operator[](std::size_t i) const { return first[i]; }
    StateId front() const { return *first; }
    StateId back() const { return last[-1]; }
  };

  std::size_t size() const { return begin_.size() - 1; }
  bool empty() const { return size() == 0; }
  View operator[](std::size_t i) const { return {states_.data() + begin_[i], states_.data() + begin_[i + 1]}; }
  /// All the states, component after component.
  const std::vector<StateId>& states() const { return states_; }

  /// Appends state `s` to the last component; new_component() starts one.
  void new_component() { begin_.push_back(begin_.back()); }
  void add(StateId s) {
    states_.push_back(s);
    ++begin_.back();
  }
  /// Room for `states` states in `components` components.
  void reserve(std::size_t states, std::size_t components) {
    states_.reserve(states);
    begin_.reserve(components + 1);
  }
  /// Replaces the list: component i holds states[begin[i] .. begin[i + 1]).
  /// Precondition: begin starts with 0, does not decrease and ends with
  /// states.size().
  void assign(std::vector<StateId>&& states, std::vector<GraphOffset>&& begin) {
    states_ = std::move(states);
    begin_ = std::move(begin);
  }
  /// As vectors (for tests and small graphs).
  std::vector<std::vector<StateId>> vectors() const;

  bool operator==(const ComponentList& o) const { return states_ == o.states_ && begin_ == o.begin_; }
  bool operator!=(const ComponentList& o) const { return !(*this == o); }

private:
  std::vector<StateId> states_;
  std::vector<GraphOffset> begin_{0};
};

struct EndComponents {
  /// States of each maximal end component, increasing; the components are
  /// ordered by their smallest state.
  ComponentList components;
  /// Per action: it stays inside its state's end component.
  std::vector<bool> action_kept;
};

struct EndComponentOptions {
  /// Threads that refine the SCCs of the first decomposition (each SCC is
  /// refined on one thread; the caller's thread counts as one).  The result
  /// is the same for every number: the maximal end components are unique.
  std::size_t threads = 1;
};

/// Maximal end components.  An action that escapes (truncated distribution,
/// dropped successor) or has a target in an unexplored state is never part
/// of an end component.  Cost: O(iterations * (states + transitions)), at
/// most `states` iterations, few in practice; memory at most
/// end_components_bytes() (plus the search stacks of each thread, admitted
/// as they grow), admitted through the caller's StopSignal
/// (algorithms/distribution.hpp), which the loops of every thread also
/// poll: a limit reached on any thread throws out of it, after the other
/// threads have stopped.
EndComponents end_components(const GameGraph& g, const EndComponentOptions& o = {});

/// The same, among the states where `inside` is true only (an action with a
/// target outside is never part of an end component): e.g. the end
/// components that avoid APART.  Precondition: inside.size() == g.states().
EndComponents end_components(const GameGraph& g, const std::vector<bool>& inside, const EndComponentOptions& o = {});

/// An upper bound of the memory end_components() allocates for a graph of
/// this size apart from the search stacks (the explorer keeps it free while
/// it explores).
std::size_t end_components_bytes(std::size_t states, std::size_t actions);

}  // namespace ascat
