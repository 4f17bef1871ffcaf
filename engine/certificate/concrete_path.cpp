#include "engine/certificate/concrete_path.hpp"

#include "model/model_rules.hpp"

#include <algorithm>
#include <cassert>
#include <deque>
#include <map>
#include <tuple>

namespace ascat {

namespace {

/// Frame of the concrete configuration C that corresponds to frame `fx` of
/// the listed state X = M(C).  A direct M (w -> a w + b) gives z_C = z_X / a;
/// a mirrored one (w -> a conj(w) + b) gives z_C = conj(z_X / a) with the
/// handedness flipped, since M(p + z conj^h(x)) = M(p) + a conj(z) conj^(h+1)(x).
Frame concrete_frame(const Similarity& m, const Frame& fx) {
  const Point q = fx.z / m.a;
  if (!m.mirrored()) return {q, fx.handedness};
  return {conj(q), fx.mirrored() ? Handedness::direct : Handedness::mirrored};
}

/// (state, action index within the state, target position within the action)
using Edge = std::tuple<StateId, std::size_t, std::size_t>;

/// Breadth-first search from state 0 over every explored action and
/// outcome, until a state satisfies `target`.  Each state reached records
/// the global index of the target entry it was reached by (8 bytes per
/// state, admitted through the installed StopSignal before the search; a
/// map would take ten times as much for a large graph).
struct Bfs {
  std::vector<std::uint64_t> parent;  ///< per state: index into g.targets; unset for 0 and unreached states
  std::optional<StateId> hit;

  Bfs(const GameGraph& g, const std::function<bool(StateId)>& target) {
    const std::size_t n = g.states();
    admit_allocation(n * (sizeof(std::uint64_t) + sizeof(StateId)) + n / 8);
    parent.assign(n, 0);
    std::vector<bool> seen(n, false);
    std::deque<StateId> q{0};
    seen[0] = true;
    if (target(0)) { hit = 0; return; }
    while (!q.empty()) {
      const StateId u = q.front();
      q.pop_front();
      for (auto a = g.first_action(u); a < g.end_action(u); ++a) {
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          poll_stop();
          const StateId v = g.targets[t];
          if (seen[v]) continue;
          seen[v] = true;
          parent[v] = t;
          if (target(v)) { hit = v; return; }
          q.push_back(v);
        }
      }
    }
  }

  /// The edge by which `v` (reached, not 0) was reached.
  Edge edge(const GameGraph& g, StateId v) const {
    const std::uint64_t t = parent[v];
    // The last range starting at or before an index is the one holding it
    // (empty ranges start where the next one does).
    const auto a = static_cast<std::uint64_t>(std::upper_bound(g.target_begin.begin(), g.target_begin.end(), t) -
                                              g.target_begin.begin() - 1);
    const auto u = static_cast<StateId>(std::upper_bound(g.action_begin.begin(), g.action_begin.end(), a) -
                                        g.action_begin.begin() - 1);
    return {u, a - g.first_action(u), t - g.target_begin[a]};
  }
};

}  // namespace

std::optional<StateId> nearest_state(const GameGraph& g, const std::function<bool(StateId)>& target) {
  return Bfs(g, target).hit;
}

ConcretePath concrete_path(const Explorer& ex, const Model& model, const Configuration& start, StateId target,
                           std::optional<std::size_t> final_action) {
  const GameGraph& g = ex.graph();
  const Bfs bfs(g, [&](StateId s) { return s == target; });
  assert(bfs.hit);
  std::vector<Edge> path;
  for (StateId v = target; v != 0; v = std::get<0>(path.back())) path.push_back(bfs.edge(g, v));
  std::reverse(path.begin(), path.end());
  if (final_action) path.emplace_back(target, *final_action, 0);

  ConcretePath cp;
  cp.configuration = start;
  cp.map = ex.start_map();
  cp.position = ex.start_position();
  const std::size_t n = start.size();
  std::vector<std::uint16_t> robot_at(n);  // position -> concrete robot
  for (const auto& [u, j, t] : path) {
    poll_stop();
    const ExpandedAction ea = ex.expand_stored(u)[j];
    // Target positions count stored successors only; find the outcome.
    std::size_t outcome = 0;
    for (std::size_t i = 0, stored = 0; i < ea.targets.size(); ++i) {
      if (ea.targets[i] && stored++ == t) { outcome = i; break; }
    }
    Configuration& c = cp.configuration;
    // The listed state's robot at position j is the concrete robot_at[j].
    for (std::size_t k = 0; k < n; ++k) robot_at[cp.position[k]] = static_cast<std::uint16_t>(k);
    if (const auto* lc = std::get_if<LookCompute>(&ea.action.step)) {
      const LookCompute step{robot_at[static_cast<std::size_t>(lc->robot)], concrete_frame(cp.map, lc->frame)};
      const GeneratedOutcome& o = ea.action.outcomes[outcome];
      assert(!check_look_compute(c, model, step));
      apply_look_compute(c, step, o.destination);
      cp.steps.push_back(Json{{"kind", "compute"},
                              {"robot", step.robot},
                              {"frame", to_json(step.frame)},
                              {"outcome", Json{{"probability", to_json(o.probability)},
                                               {"destination", to_json(o.destination)},
                                               {"coins", count_to_json(o.coins)}}}});
    } else {
      const auto& mv = std::get<MoveStep>(ea.action.step);
      const MoveStep step{robot_at[static_cast<std::size_t>(mv.robot)], cp.map.inverse().apply(mv.to), mv.interrupt};
      assert(!check_move(c, model, step));
      apply_move(c, step);
      cp.steps.push_back(Json{{"kind", "move"},
                              {"robot", step.robot},
                              {"to", to_json(step.to)},
                              {"interrupt", step.interrupt == Interrupt::yes}});
    }
    cp.map = ea.maps[outcome].after(cp.map);
    if (!ea.positions.empty()) {
      // Robot k at position p of the successor is at positions[p] of the
      // target state.
      const std::uint16_t* to = ea.positions.data() + outcome * n;
      for (std::size_t k = 0; k < n; ++k) cp.position[k] = to[cp.position[k]];
    }
  }
  return cp;
}

}  // namespace ascat
