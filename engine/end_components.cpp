#include "engine/end_components.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace ascat {

EndComponents end_components(const GameGraph& g) {
  const std::size_t n = g.states();
  EndComponents ec;
  ec.action_kept.assign(g.actions.size(), false);
  for (std::size_t a = 0; a < g.actions.size(); ++a) ec.action_kept[a] = !g.actions[a].escape;
  std::vector<bool> alive(n, false);
  for (StateId s = 0; s < n; ++s) alive[s] = g.explored[s];

  std::vector<int> comp(n, -1);
  for (bool changed = true; changed;) {
    changed = false;
    // A state without a kept action cannot stay anywhere; actions into it
    // leave every end component.
    for (StateId s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      bool any = false;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) any = any || ec.action_kept[a];
      if (!any) alive[s] = false;
    }
    using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
    Graph bg(n);
    for (StateId s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) continue;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          if (alive[g.targets[t]]) boost::add_edge(s, g.targets[t], bg);
        }
      }
    }
    boost::strong_components(bg, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, bg)));
    // Keep an action only when every outcome stays in the source's SCC among
    // the live states: otherwise chance may leave, and the scheduler cannot
    // stay forever with that action.
    for (StateId s = 0; s < n; ++s) {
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
  std::vector<int> index(n, -1);
  for (StateId s = 0; s < n; ++s) {
    if (!alive[s]) continue;
    int& i = index[static_cast<std::size_t>(comp[s])];
    if (i < 0) {
      i = static_cast<int>(ec.components.size());
      ec.components.emplace_back();
    }
    ec.components[static_cast<std::size_t>(i)].push_back(s);
  }
  return ec;
}

}  // namespace ascat
