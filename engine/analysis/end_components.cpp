#include "engine/analysis/end_components.hpp"

#include "algorithms/distribution.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cstdint>
#include <exception>
#include <limits>
#include <thread>

namespace ascat {

namespace {

constexpr std::uint32_t kDead = std::numeric_limits<std::uint32_t>::max();  ///< comp[s]: in no end component
constexpr std::uint32_t kOnStack = kDead - 1;                                ///< comp[s] while the search holds s
constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();  ///< index[s]

/// Grows `v` by one element, asking the installed StopSignal first when that
/// reallocates: the stacks of a search over millions of states are large
/// allocations, made piecemeal.
template <class T>
void push_admitted(std::vector<T>& v, const T& x) {
  if (v.size() == v.capacity()) admit_allocation(std::max<std::size_t>(2 * v.capacity(), 16) * sizeof(T));
  v.push_back(x);
}

/// What the threads share.  Every state and its actions belong to one
/// region at a time, which one thread refines, so the threads read and
/// write disjoint entries (bytes and words, never bits of one word: that
/// is why `kept` is not a vector<bool>).
struct Shared {
  const GameGraph& g;
  std::vector<std::uint8_t> kept;    ///< per action: still a candidate
  std::vector<std::uint32_t> comp;   ///< per state: kDead, kOnStack, or its SCC's number within its region
  std::vector<std::uint32_t> index;  ///< per state: Tarjan's index
  std::vector<std::uint32_t> low;    ///< per state: Tarjan's low link
};

/// A set of states: list[0 .. size), or the states 0 .. size - 1 when `list`
/// is null (the whole graph), in increasing order either way.
struct Region {
  const StateId* list = nullptr;
  std::size_t size = 0;
  StateId at(std::size_t i) const { return list != nullptr ? list[i] : static_cast<StateId>(i); }
};

/// The refinement of regions on one thread, with that thread's stacks.
/// Invariant: every candidate action of a state of the region has all its
/// targets in the region (true of the whole graph, and of the SCCs of a
/// pass once the actions leaving them are removed), so the search never
/// leaves the region and the SCC numbers need only be unique within it.
class Refiner {
public:
  explicit Refiner(Shared& sh) : sh_(sh) {}

  struct Pass {
    bool changed = false;
    std::uint32_t components = 0;  ///< SCCs of the live states of the region
  };

  /// One round: live states without a candidate action die, the SCCs of
  /// the live states are numbered, and the actions that leave their SCC
  /// (or belong to a dead state) are removed.
  Pass pass(const Region& r) {
    const GameGraph& g = sh_.g;
    auto& comp = sh_.comp;
    auto& kept = sh_.kept;
    for (std::size_t i = 0; i < r.size; ++i) {
      poll_stop();
      const StateId s = r.at(i);
      if (comp[s] == kDead) continue;
      bool any = false;
      for (auto a = g.first_action(s); a < g.end_action(s) && !any; ++a) any = kept[a] != 0;
      if (!any) comp[s] = kDead;
    }
    Pass p;
    p.components = search(r);
    // Keep an action only when every outcome stays in the source's SCC among
    // the live states: otherwise chance may leave, and the scheduler cannot
    // stay forever with that action.  Dead states' actions go too.
    for (std::size_t i = 0; i < r.size; ++i) {
      poll_stop();
      const StateId s = r.at(i);
      const std::uint32_t c = comp[s];
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (kept[a] == 0) continue;
        bool inside = c != kDead;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1] && inside; ++t) inside = comp[g.targets[t]] == c;
        if (!inside) {
          kept[a] = 0;
          p.changed = true;
        }
      }
    }
    return p;
  }

  /// Rounds until nothing changes, then gives every live state of the
  /// region the smallest state of its component as its number (unique in
  /// the whole graph, and the order of the result).
  void refine(const Region& r) {
    Pass p;
    do p = pass(r);
    while (p.changed);
    auto& comp = sh_.comp;
    auto& first = sh_.index;  // free after the search: SCC number c -> its smallest state, kept at index[r.at(c)]
    for (std::uint32_t c = 0; c < p.components; ++c) first[r.at(c)] = kDead;
    for (std::size_t i = 0; i < r.size; ++i) {
      const StateId s = r.at(i);
      if (comp[s] == kDead) continue;
      std::uint32_t& f = first[r.at(comp[s])];
      if (f == kDead) f = s;
      comp[s] = f;
    }
  }

private:
  struct Frame {
    StateId v;
    GraphOffset a;  ///< the next action of v to look at
    GraphOffset t;  ///< the next target of action a
  };

  void push(StateId v) {
    const GameGraph& g = sh_.g;
    sh_.index[v] = sh_.low[v] = counter_++;
    sh_.comp[v] = kOnStack;
    push_admitted(stack_, v);
    const GraphOffset a = g.action_begin[v];
    push_admitted(frames_, Frame{v, a, a < g.action_begin[v + 1] ? g.target_begin[a] : 0});
  }

  /// Tarjan's search over the live states of the region and their candidate
  /// actions, iterative (a path through millions of states needs no call
  /// stack): numbers their SCCs 0, 1, ... and returns how many there are.
  std::uint32_t search(const Region& r) {
    const GameGraph& g = sh_.g;
    auto& comp = sh_.comp;
    auto& index = sh_.index;
    auto& low = sh_.low;
    const auto& kept = sh_.kept;
    for (std::size_t i = 0; i < r.size; ++i) {
      const StateId s = r.at(i);
      if (comp[s] != kDead) index[s] = kUnvisited;
    }
    counter_ = 0;
    std::uint32_t components = 0;
    for (std::size_t i = 0; i < r.size; ++i) {
      poll_stop();
      const StateId root = r.at(i);
      if (comp[root] == kDead || index[root] != kUnvisited) continue;
      push(root);
      while (!frames_.empty()) {
        Frame& f = frames_.back();
        const StateId v = f.v;
        const GraphOffset end = g.action_begin[v + 1];
        bool descended = false;
        while (f.a < end) {
          if (kept[f.a] == 0 || f.t >= g.target_begin[f.a + 1]) {
            ++f.a;
            if (f.a < end) f.t = g.target_begin[f.a];
            continue;
          }
          const StateId w = g.targets[f.t++];
          poll_stop();
          if (comp[w] == kDead) continue;
          if (index[w] == kUnvisited) {
            push(w);  // invalidates f
            descended = true;
            break;
          }
          if (comp[w] == kOnStack) low[v] = std::min(low[v], index[w]);
        }
        if (descended) continue;
        if (low[v] == index[v]) {
          StateId w;
          do {
            w = stack_.back();
            stack_.pop_back();
            comp[w] = components;
          } while (w != v);
          ++components;
        }
        frames_.pop_back();
        if (!frames_.empty()) {
          const StateId u = frames_.back().v;
          low[u] = std::min(low[u], low[v]);
        }
      }
    }
    return components;
  }

  Shared& sh_;
  std::vector<StateId> stack_;
  std::vector<Frame> frames_;
  std::uint32_t counter_ = 0;
};

template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

}  // namespace

std::vector<std::vector<StateId>> ComponentList::vectors() const {
  std::vector<std::vector<StateId>> out(size());
  for (std::size_t i = 0; i < size(); ++i) out[i].assign((*this)[i].begin(), (*this)[i].end());
  return out;
}

std::size_t end_components_bytes(std::size_t states, std::size_t actions) {
  // comp, index and low (4 bytes per state each), the states of the SCCs
  // to refine and their bounds (6 at most: an SCC refined has two states
  // or more), an allowance for the stacks of the search (4: they are
  // admitted as they grow, and seldom hold more than a fraction of the
  // states), a byte per action.  The result (4 bytes per state and per
  // component, a bit per action) is built after the work arrays are
  // freed, and so is the prefix search of a certificate (12 bytes per state).
  return states * 22 + actions + 4096;
}

EndComponents end_components(const GameGraph& g, const EndComponentOptions& o) {
  return end_components(g, std::vector<bool>(), o);
}

EndComponents end_components(const GameGraph& g, const std::vector<bool>& inside, const EndComponentOptions& o) {
  const std::size_t n = g.states();
  const std::size_t m = g.actions.size();
  assert(inside.empty() || inside.size() == n);
  assert(n < kOnStack);
  admit_allocation(n * 12 + m);
  Shared sh{g, std::vector<std::uint8_t>(m), std::vector<std::uint32_t>(n), std::vector<std::uint32_t>(n),
            std::vector<std::uint32_t>(n)};
  for (std::size_t a = 0; a < m; ++a) sh.kept[a] = g.actions[a].escape ? 0 : 1;
  for (StateId s = 0; s < n; ++s) sh.comp[s] = g.explored[s] && (inside.empty() || inside[s]) ? 0 : kDead;

  // The first round over the whole graph.  Its SCCs, once the actions that
  // leave them are gone, are refined independently: a maximal end component
  // lies inside one of them.
  Refiner first_round(sh);
  const Refiner::Pass first = first_round.pass(Region{nullptr, n});

  // Group the states of the SCCs of two states or more by SCC (a counting
  // sort, in increasing state order within each); an SCC of one state is
  // already final: its remaining actions, if any, are self-loops.  index and
  // low are free until the refinement and hold the sizes and the write
  // positions meanwhile.
  auto& size = sh.low;
  auto& at = sh.index;
  std::fill(size.begin(), size.begin() + first.components, 0);
  for (StateId s = 0; s < n; ++s) {
    if (sh.comp[s] != kDead) ++size[sh.comp[s]];
  }
  std::size_t grouped = 0, regions = 0;
  for (std::uint32_t c = 0; c < first.components; ++c) {
    if (size[c] < 2) continue;
    at[c] = static_cast<std::uint32_t>(grouped);
    grouped += size[c];
    ++regions;
  }
  admit_allocation(grouped * sizeof(StateId) + (regions + 1) * sizeof(std::size_t));
  std::vector<StateId> order(grouped);
  std::vector<std::size_t> region_begin;
  region_begin.reserve(regions + 1);
  for (std::uint32_t c = 0; c < first.components; ++c) {
    if (size[c] >= 2) region_begin.push_back(at[c]);
  }
  region_begin.push_back(grouped);
  for (StateId s = 0; s < n; ++s) {
    poll_stop();
    const std::uint32_t c = sh.comp[s];
    if (c == kDead) continue;
    if (size[c] >= 2) {
      order[at[c]++] = s;
      continue;
    }
    bool any = false;
    for (auto a = g.first_action(s); a < g.end_action(s) && !any; ++a) any = sh.kept[a] != 0;
    sh.comp[s] = any ? s : kDead;
  }

  // The regions on `threads` threads, each taking the next one not taken.
  // Each thread polls the caller's StopSignal; the first error (by thread)
  // is rethrown here once all have stopped.
  const std::size_t threads = std::max<std::size_t>(1, std::min(o.threads, regions));
  StopSignal* const signal = current_stop_signal();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(threads);
  const auto work = [&](std::size_t w) {
    const StopScope scope(signal);
    try {
      Refiner r(sh);
      while (!failed.load(std::memory_order_relaxed)) {
        poll_stop();
        const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= regions) break;
        r.refine(Region{order.data() + region_begin[i], region_begin[i + 1] - region_begin[i]});
      }
    } catch (...) {
      errors[w] = std::current_exception();
      failed.store(true, std::memory_order_relaxed);
    }
  };
  {
    std::vector<std::thread> pool;
    try {
      for (std::size_t w = 1; w < threads; ++w) pool.emplace_back(work, w);
    } catch (...) {
      failed.store(true);  // no thread: stop the others and report it
      for (std::thread& t : pool) t.join();
      throw;
    }
    work(0);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  release(order);
  release(region_begin);
  release(sh.index);

  // Every live state is numbered by its component's smallest state: the
  // components in that order, each increasing, by a counting sort (low
  // holds each component's write position).
  std::size_t live = 0, count = 0;
  for (StateId s = 0; s < n; ++s) {
    if (sh.comp[s] == kDead) continue;
    ++live;
    if (sh.comp[s] == s) ++count;
  }
  admit_allocation((live + count + 1) * sizeof(StateId) + m / 8);
  std::vector<GraphOffset> begin;
  begin.reserve(count + 1);
  std::vector<std::uint32_t>& cursor = sh.low;
  for (StateId s = 0; s < n; ++s) {
    const std::uint32_t c = sh.comp[s];
    if (c == s) {
      begin.push_back(0);
      cursor[s] = static_cast<std::uint32_t>(begin.size() - 1);
    }
    if (c != kDead) ++begin[cursor[c]];
  }
  GraphOffset total = 0;
  for (GraphOffset& b : begin) {
    const GraphOffset k = b;
    b = total;
    total += k;
  }
  begin.push_back(total);
  for (StateId s = 0; s < n; ++s) {
    if (sh.comp[s] == s) cursor[s] = begin[cursor[s]];
  }
  std::vector<StateId> states(live);
  for (StateId s = 0; s < n; ++s) {
    const std::uint32_t c = sh.comp[s];
    if (c != kDead) states[cursor[c]++] = s;
  }
  release(sh.low);
  release(sh.comp);
  EndComponents ec;
  ec.components.assign(std::move(states), std::move(begin));
  ec.action_kept.assign(m, false);
  for (std::size_t a = 0; a < m; ++a) ec.action_kept[a] = sh.kept[a] != 0;
  return ec;
}

}  // namespace ascat
