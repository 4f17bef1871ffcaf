#include "engine/analysis/end_components.hpp"

#include "algorithms/distribution.hpp"
#include "engine/analysis/strong_components.hpp"

#include <cassert>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace ascat {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The SCC search reads the game graph's own arrays: no copy of its edges
// (the graph of a large search is most of the memory).
static_assert(std::is_same_v<StateId, std::uint32_t>, "CompactAdjacency holds 32-bit vertex numbers");

}  // namespace

std::size_t end_components_bytes(std::size_t states, std::size_t actions) {
  // index, low, comp, position and the component lists (4 bytes per state
  // each), an allowance for the Tarjan stacks (4: they are admitted as they
  // grow, and seldom hold more than a fraction of the states), three bit
  // arrays.  The prefix search of a certificate (12 bytes per state) runs
  // after the working arrays are freed, so it fits in the same room.
  return states * 24 + states / 4 + actions / 8 + 4096;
}

EndComponents end_components(const GameGraph& g) { return end_components(g, std::vector<bool>()); }

EndComponents end_components(const GameGraph& g, const std::vector<bool>& inside) {
  const std::size_t n = g.states();
  assert(inside.empty() || inside.size() == n);
  // The fixed part up front; the stacks are admitted as they grow.
  admit_allocation(n * 16 + n / 4 + g.actions.size() / 8);
  EndComponents ec;
  ec.action_kept.assign(g.actions.size(), false);
  for (std::size_t a = 0; a < g.actions.size(); ++a) ec.action_kept[a] = !g.actions[a].escape;
  std::vector<bool> alive(n, false);
  for (StateId s = 0; s < n; ++s) alive[s] = g.explored[s] && (inside.empty() || inside[s]);

  std::vector<std::uint32_t> comp(n, kNone);
  StrongComponents scc(n);
  const CompactAdjacency adjacency{g.action_begin, g.target_begin, g.targets};
  for (bool changed = true; changed;) {
    changed = false;
    // A state without a kept action cannot stay anywhere; actions into it
    // leave every end component.
    for (StateId s = 0; s < n; ++s) {
      poll_stop();
      if (!alive[s]) continue;
      bool any = false;
      for (auto a = g.first_action(s); a < g.end_action(s) && !any; ++a) any = ec.action_kept[a];
      if (!any) alive[s] = false;
    }
    scc.run(adjacency, SccScope{&alive, &ec.action_kept}, comp);
    // Keep an action only when every outcome stays in the source's SCC among
    // the live states: otherwise chance may leave, and the scheduler cannot
    // stay forever with that action.
    for (StateId s = 0; s < n; ++s) {
      poll_stop();
      if (!alive[s]) continue;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) continue;
        bool inside = true;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1] && inside; ++t) {
          const StateId u = g.targets[t];
          inside = alive[u] && comp[u] == comp[s];
        }
        if (!inside) {
          ec.action_kept[a] = false;
          changed = true;
        }
      }
    }
    // Dead states' actions go too (they cannot be part of a component).
    for (StateId s = 0; s < n; ++s) {
      if (alive[s]) continue;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (ec.action_kept[a]) { ec.action_kept[a] = false; changed = true; }
      }
    }
  }
  // After the fixpoint every live state has a kept action and every kept
  // action stays in its SCC: the live SCCs are the maximal end components.
  // Components are numbered by their smallest state; the lists are admitted
  // at once, when their total size is known.
  std::vector<std::uint32_t> position(n, kNone);  // SCC number -> component index
  std::size_t live = 0, count = 0;
  for (StateId s = 0; s < n; ++s) {
    if (!alive[s]) continue;
    ++live;
    if (position[comp[s]] == kNone) position[comp[s]] = static_cast<std::uint32_t>(count++);
  }
  admit_allocation(live * sizeof(StateId) + count * sizeof(std::vector<StateId>));
  ec.components.resize(count);
  for (StateId s = 0; s < n; ++s) {
    if (alive[s]) ec.components[position[comp[s]]].push_back(s);
  }
  return ec;
}

}  // namespace ascat
