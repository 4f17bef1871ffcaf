#include "engine/analysis/round_product.hpp"

#include "algorithms/distribution.hpp"
#include "engine/io/monitor.hpp"

#include <cassert>
#include <map>
#include <unordered_map>

namespace ascat {

namespace {

// Two bits per robot: what it did in the current round.
constexpr std::uint32_t kNothing = 0, kOngoing = 1, kCompleted = 2;

std::uint32_t status(std::uint32_t memory, std::size_t k) { return (memory >> (2 * k)) & 3u; }
std::uint32_t with(std::uint32_t memory, std::size_t k, std::uint32_t v) {
  return (memory & ~(3u << (2 * k))) | (v << (2 * k));
}

}  // namespace

RoundProduct round_product(const GameGraph& g, const std::vector<bool>& apart, const std::vector<std::uint32_t>& idle) {
  assert(g.quantitative());
  assert(g.robots <= kRoundProductMaxRobots);
  assert(apart.size() == g.states() && idle.size() == g.states());
  const std::size_t robots = g.robots;
  std::uint32_t all_completed = 0;
  for (std::size_t k = 0; k < robots; ++k) all_completed = with(all_completed, k, kCompleted);

  RoundProduct p;
  GameGraph& h = p.graph;
  h.robots = g.robots;
  h.initial = 0;
  h.values = g.values;
  h.value_pairs = g.value_pairs;
  h.explored.clear();
  std::vector<std::uint32_t> memory;  // per product state
  std::unordered_map<std::uint64_t, StateId> ids;
  auto id_of = [&](StateId s, std::uint32_t m) {
    if (apart[s]) m = 0;  // nothing is counted after APART: one state
    const std::uint64_t key = (static_cast<std::uint64_t>(m) << 32) | s;
    const auto [it, added] = ids.emplace(key, static_cast<StateId>(p.base.size()));
    if (added) {
      // The product's arrays grow together, in the order the states are met.
      if (p.base.size() == p.base.capacity()) admit_allocation(2 * p.base.capacity() * 64 + 1024);
      p.base.push_back(s);
      memory.push_back(m);
      p.apart.push_back(apart[s]);
    }
    return it->second;
  };
  id_of(g.initial, 0);
  Rational ends;
  std::map<Rational, std::uint32_t> round_ids{{Rational(0), 0}};
  // Breadth-first: product state i is expanded at step i, so its actions
  // are listed in id order, as the compressed rows need.
  for (std::size_t i = 0; i < p.base.size(); ++i) {
    poll_stop();
    const StateId s = p.base[i];
    const std::uint32_t m = memory[i];
    const bool expand = g.explored[s] && !p.apart[i];
    h.explored.push_back(g.explored[s]);
    if (expand) {
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        const ActionInfo& info = g.actions[a];
        const std::size_t k = info.robot;
        ends = 0;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          const StateId u = g.targets[t];
          const bool idle_after = ((idle[u] >> k) & 1u) != 0;
          std::uint32_t next = m;
          bool finished = false;
          if (info.compute) {
            // A compute starts a cycle; one that stays ends it at once.  A
            // robot that completed a cycle in this round stays completed.
            if (status(m, k) != kCompleted) next = with(next, k, kOngoing);
            finished = idle_after;
          } else {
            // A Move ends the cycle when the robot is idle after it and its
            // cycle started within the round.
            finished = idle_after && status(m, k) == kOngoing;
          }
          if (finished) next = with(next, k, kCompleted);
          if (next == all_completed) {
            next = 0;
            ends += g.probability(t);
          }
          h.targets.push_back(id_of(u, next));
          h.target_probability.push_back(g.target_probability[t]);
        }
        h.actions.push_back(info);
        h.action_values.push_back(g.action_values[a]);
        // The graph's offsets are 32-bit; a product past them (tens of
        // GiB) stops as the memory limit does, never with a wrapped offset.
        if (h.targets.size() > kMaxGraphOffset || h.actions.size() >= kMaxGraphOffset) {
          throw LimitReached(StopReason::memory_limit);
        }
        h.target_begin.push_back(static_cast<GraphOffset>(h.targets.size()));
        auto it = round_ids.find(ends);
        if (it == round_ids.end()) {
          it = round_ids.emplace(ends, static_cast<std::uint32_t>(p.round_values.size())).first;
          p.round_values.push_back(ends);
        }
        p.rounds.push_back(it->second);
      }
    }
    h.action_begin.push_back(static_cast<GraphOffset>(h.actions.size()));
  }
  h.collision.assign(p.base.size(), false);
  for (std::size_t i = 0; i < p.base.size(); ++i) h.collision[i] = g.collision.size() > p.base[i] && g.collision[p.base[i]];
  return p;
}

}  // namespace ascat
