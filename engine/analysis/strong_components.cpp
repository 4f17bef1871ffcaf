#include "engine/analysis/strong_components.hpp"

#include "algorithms/distribution.hpp"

#include <algorithm>
#include <limits>

namespace ascat {

namespace {

constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();

/// Grows `v` by one element, asking the installed StopSignal first when that
/// reallocates: the stacks of a search over millions of states are large
/// allocations, made piecemeal.
template <class T>
void push_admitted(std::vector<T>& v, const T& x) {
  if (v.size() == v.capacity()) admit_allocation(std::max<std::size_t>(2 * v.capacity(), 16) * sizeof(T));
  v.push_back(x);
}

}  // namespace

StrongComponents::StrongComponents(std::size_t vertices) : index_(vertices), low_(vertices), on_stack_(vertices) {}

void StrongComponents::push(const CompactAdjacency& g, std::uint32_t v) {
  index_[v] = low_[v] = counter_++;
  push_admitted(stack_, v);
  on_stack_[v] = true;
  const GraphOffset a = g.action_begin[v];
  push_admitted(frames_, Frame{v, a, a < g.action_begin[v + 1] ? g.target_begin[a] : 0});
}

std::uint32_t StrongComponents::run(const CompactAdjacency& g, const SccScope& scope,
                                    std::vector<std::uint32_t>& component) {
  const std::size_t n = g.vertices();
  const std::vector<bool>* live = scope.vertices;
  const std::vector<bool>* kept = scope.actions;
  std::fill(index_.begin(), index_.begin() + static_cast<std::ptrdiff_t>(n), kUnvisited);
  counter_ = 0;
  std::uint32_t components = 0;
  // The recursion of Tarjan's search lives in frames_: each frame is a
  // vertex with the position of its next edge, so that a path through
  // millions of states needs no call stack.
  for (std::uint32_t root = 0; root < n; ++root) {
    poll_stop();
    if ((live != nullptr && !(*live)[root]) || index_[root] != kUnvisited) continue;
    push(g, root);
    while (!frames_.empty()) {
      Frame& f = frames_.back();
      const std::uint32_t v = f.v;
      const GraphOffset end = g.action_begin[v + 1];
      bool descended = false;
      while (f.a < end) {
        if ((kept != nullptr && !(*kept)[f.a]) || f.t >= g.target_begin[f.a + 1]) {
          ++f.a;
          if (f.a < end) f.t = g.target_begin[f.a];
          continue;
        }
        const std::uint32_t w = g.targets[f.t++];
        poll_stop();
        if (live != nullptr && !(*live)[w]) continue;
        if (index_[w] == kUnvisited) {
          push(g, w);  // invalidates f
          descended = true;
          break;
        }
        if (on_stack_[w]) low_[v] = std::min(low_[v], index_[w]);
      }
      if (descended) continue;
      if (low_[v] == index_[v]) {
        std::uint32_t w;
        do {
          w = stack_.back();
          stack_.pop_back();
          on_stack_[w] = false;
          component[w] = components;
        } while (w != v);
        ++components;
      }
      frames_.pop_back();
      if (!frames_.empty()) {
        const std::uint32_t u = frames_.back().v;
        low_[u] = std::min(low_[u], low_[v]);
      }
    }
  }
  return components;
}

std::uint32_t strong_components(const CompactAdjacency& g, std::vector<std::uint32_t>& component) {
  StrongComponents scc(g.vertices());
  return scc.run(g, {}, component);
}

}  // namespace ascat
