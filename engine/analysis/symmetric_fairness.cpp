#include "engine/analysis/symmetric_fairness.hpp"

#include "algorithms/distribution.hpp"

#include <algorithm>
#include <cassert>
#include <vector>

namespace ascat {

bool symmetric_fairness(const GameGraph& g, const EndComponents& ec, std::size_t i) {
  const ComponentList::View states = ec.components[i];
  const std::size_t n = g.robots;
  if (states.size() == 0) return false;
  if (!g.robot_symmetry) {
    std::vector<bool> computes(n, false);
    for (StateId s : states) {
      poll_stop();
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (ec.action_kept[a] && g.actions[a].compute) computes[g.actions[a].robot] = true;
      }
    }
    return std::all_of(computes.begin(), computes.end(), [](bool b) { return b; });
  }
  // Components list their states in increasing order, so a state's index
  // in the component is a binary search away.
  auto index_of = [&](StateId s) {
    const auto it = std::lower_bound(states.begin(), states.end(), s);
    assert(it != states.end() && *it == s);
    return static_cast<std::size_t>(it - states.begin());
  };
  admit_allocation(states.size() * n * (1 + sizeof(std::uint32_t)) + states.size() * n / 8);
  // computes[q * n + j]: position j has a kept compute action at states[q].
  std::vector<bool> computes(states.size() * n, false);
  for (std::size_t q = 0; q < states.size(); ++q) {
    poll_stop();
    for (auto a = g.first_action(states[q]); a < g.end_action(states[q]); ++a) {
      if (ec.action_kept[a] && g.actions[a].compute) computes[q * n + g.actions[a].robot] = true;
    }
  }
  // One search per robot k from (r0, k).  The part reachable from (r0, k)
  // is strongly connected (a cycle whose permutation is h, repeated ord(h)
  // times, comes back), so a robot k' whose start node (r0, k') this search
  // reaches has the same answer: it needs no search of its own.
  std::vector<int> answer(n, -1);  // -1 unknown, 0 never computes, 1 computes
  std::vector<std::uint32_t> mark(states.size() * n, 0);  // the search (k + 1) that reached the node
  std::vector<std::size_t> stack;
  for (std::size_t k = 0; k < n; ++k) {
    if (answer[k] >= 0) continue;
    const auto tag = static_cast<std::uint32_t>(k + 1);
    bool computed = false;
    std::vector<std::size_t> same{k};
    stack.assign(1, k);  // node (0, k): q * n + j
    mark[k] = tag;
    while (!stack.empty()) {
      poll_stop();
      const std::size_t node = stack.back();
      stack.pop_back();
      const std::size_t q = node / n, j = node % n;
      if (q == 0 && j != k) same.push_back(j);
      computed = computed || computes[node];
      const StateId s = states[q];
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) continue;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          const std::size_t next = index_of(g.targets[t]) * n + g.permutation(t)[j];
          if (mark[next] == tag) continue;
          mark[next] = tag;
          stack.push_back(next);
        }
      }
    }
    for (std::size_t r : same) answer[r] = computed ? 1 : 0;
    if (!computed) return false;
  }
  return true;
}

}  // namespace ascat
