#include "engine/end_components.hpp"

#include "engine/monitor.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace ascat {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Grows `v` by one element, asking the installed monitor first when that
/// reallocates.
template <class T>
void push_admitted(std::vector<T>& v, const T& x) {
  if (v.size() == v.capacity()) admit_allocation(std::max<std::size_t>(2 * v.capacity(), 16) * sizeof(T));
  v.push_back(x);
}

/// Strongly connected components of the live states over their kept
/// actions' live targets, by an iterative Tarjan search straight on the
/// game graph: no copy of its edges (the graph of a large search is most of
/// the memory), and a poll per edge so that a limit stops it at once.
/// `comp[s]` is set for live states; equal values <=> same component.
class Scc {
public:
  explicit Scc(std::size_t n) : index_(n), low_(n), on_stack_(n) {}

  void run(const GameGraph& g, const std::vector<bool>& alive, const std::vector<bool>& kept,
           std::vector<std::uint32_t>& comp) {
    const std::size_t n = g.states();
    std::fill(index_.begin(), index_.end(), kNone);
    std::uint32_t counter = 0, components = 0;
    auto push = [&](StateId v) {
      index_[v] = low_[v] = counter++;
      push_admitted(stack_, v);
      on_stack_[v] = true;
      const std::uint64_t a = g.first_action(v);
      push_admitted(frames_, Frame{v, a, a < g.end_action(v) ? g.target_begin[a] : 0});
    };
    for (StateId root = 0; root < n; ++root) {
      poll_stop();
      if (!alive[root] || index_[root] != kNone) continue;
      push(root);
      while (!frames_.empty()) {
        Frame& f = frames_.back();
        const StateId v = f.v;
        const std::uint64_t end = g.end_action(v);
        bool descended = false;
        while (f.a < end) {
          if (!kept[f.a] || f.t >= g.target_begin[f.a + 1]) {
            ++f.a;
            if (f.a < end) f.t = g.target_begin[f.a];
            continue;
          }
          const StateId w = g.targets[f.t++];
          poll_stop();
          if (!alive[w]) continue;
          if (index_[w] == kNone) {
            push(w);  // invalidates f
            descended = true;
            break;
          }
          if (on_stack_[w]) low_[v] = std::min(low_[v], index_[w]);
        }
        if (descended) continue;
        if (low_[v] == index_[v]) {
          StateId w;
          do {
            w = stack_.back();
            stack_.pop_back();
            on_stack_[w] = false;
            comp[w] = components;
          } while (w != v);
          ++components;
        }
        frames_.pop_back();
        if (!frames_.empty()) {
          const StateId u = frames_.back().v;
          low_[u] = std::min(low_[u], low_[v]);
        }
      }
    }
  }

private:
  struct Frame {
    StateId v;
    std::uint64_t a;  ///< the next action of v to look at
    std::uint64_t t;  ///< the next target of action a
  };
  std::vector<std::uint32_t> index_, low_;
  std::vector<bool> on_stack_;
  std::vector<StateId> stack_;
  std::vector<Frame> frames_;
};

}  // namespace

std::size_t end_components_bytes(std::size_t states, std::size_t actions) {
  // index, low, comp, position and the component lists (4 bytes per state
  // each), an allowance for the Tarjan stacks (4: they are admitted as they
  // grow, and seldom hold more than a fraction of the states), three bit
  // arrays.  The prefix search of a certificate (12 bytes per state) runs
  // after the working arrays are freed, so it fits in the same room.
  return states * 24 + states / 4 + actions / 8 + 4096;
}

EndComponents end_components(const GameGraph& g) {
  const std::size_t n = g.states();
  // The fixed part up front; the stacks are admitted as they grow.
  admit_allocation(n * 16 + n / 4 + g.actions.size() / 8);
  EndComponents ec;
  ec.action_kept.assign(g.actions.size(), false);
  for (std::size_t a = 0; a < g.actions.size(); ++a) ec.action_kept[a] = !g.actions[a].escape;
  std::vector<bool> alive(n, false);
  for (StateId s = 0; s < n; ++s) alive[s] = g.explored[s];

  std::vector<std::uint32_t> comp(n, kNone);
  Scc scc(n);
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
    scc.run(g, alive, ec.action_kept, comp);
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
  // Components are numbered by their smallest state.
  std::vector<std::uint32_t> position(n, kNone);  // SCC number -> component index
  for (StateId s = 0; s < n; ++s) {
    if (!alive[s]) continue;
    std::uint32_t& i = position[comp[s]];
    if (i == kNone) {
      i = static_cast<std::uint32_t>(ec.components.size());
      ec.components.emplace_back();
    }
    push_admitted(ec.components[i], s);
  }
  return ec;
}

}  // namespace ascat
