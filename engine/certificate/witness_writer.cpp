#include "engine/certificate/witness_writer.hpp"

#include "engine/analysis/strong_components.hpp"
#include "engine/certificate/concrete_path.hpp"

#include <algorithm>
#include <cassert>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace ascat {

namespace {

constexpr std::size_t kFar = std::numeric_limits<std::size_t>::max();

/// Chosen actions per state (indices into the explorer's listing of that state).
using Choice = std::map<StateId, std::vector<std::size_t>>;

/// True when the chosen actions, over their own states, are closed and
/// strongly connected.
bool strongly_connected(const GameGraph& g, const Choice& ch) {
  std::map<StateId, std::uint32_t> index;
  for (const auto& [s, _] : ch) index.emplace(s, static_cast<std::uint32_t>(index.size()));
  ActionGraph listed;
  for (const auto& [s, acts] : ch) {
    for (std::size_t j : acts) {
      const auto a = g.first_action(s) + j;
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
        poll_stop();
        const auto it = index.find(g.targets[t]);
        if (it == index.end()) return false;
        listed.add_target(it->second);
      }
      listed.end_action();
    }
    listed.end_vertex();
  }
  std::vector<std::uint32_t> component(index.size());
  return strong_components(listed.view(), component) == 1;
}

/// Reverse breadth-first distances to `target` over the kept actions of the
/// component ("some outcome gets closer").
std::map<StateId, std::size_t> distances_to(const GameGraph& g, const EndComponents& ec,
                                            const ComponentList::View& states, StateId target) {
  std::map<StateId, std::vector<StateId>> preds;
  for (StateId s : states) {
    poll_stop();
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (!ec.action_kept[a]) continue;
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) preds[g.targets[t]].push_back(s);
    }
  }
  std::map<StateId, std::size_t> dist{{target, 0}};
  std::deque<StateId> q{target};
  while (!q.empty()) {
    poll_stop();
    const StateId u = q.front();
    q.pop_front();
    for (StateId p : preds[u]) {
      if (dist.emplace(p, dist[u] + 1).second) q.push_back(p);
    }
  }
  return dist;
}

/// A small closed, strongly connected sub-component.  Targets: a collision
/// state c and, for every robot, the state of one of its computes (the one
/// nearest to c).  Every listed state gets, for every target, a "progress"
/// action (one with an outcome strictly closer to that target), and the
/// target states their computes; the listed set is the closure from c.
/// Inside an end component chance can never leave, and from every listed
/// state each target is reached with positive probability through listed
/// actions, so the listing is strongly connected; c reaches everything
/// listed by construction.  At most robots + 2 actions per state.
Choice minimise(const GameGraph& g, const EndComponents& ec, const ComponentList::View& states) {
  // Each distance map and the predecessor lists take about 160 bytes per
  // state of the component; one map per target (robots + 1) is alive.
  admit_allocation((g.robots + 2) * states.size() * 160);
  StateId c = states.front();
  for (StateId s : states) if (g.collision[s]) { c = s; break; }
  const auto dist_c = distances_to(g, ec, states, c);
  auto at = [](const std::map<StateId, std::size_t>& d, StateId s) {
    const auto it = d.find(s);
    return it == d.end() ? kFar : it->second;
  };
  std::vector<StateId> targets{c};
  std::map<StateId, std::vector<std::size_t>> required;
  for (std::size_t k = 0; k < g.robots; ++k) {
    std::optional<std::pair<std::size_t, std::uint64_t>> best;
    StateId where = c;
    for (StateId s : states) {
      poll_stop();
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a] || !g.actions[a].compute || g.actions[a].robot != k) continue;
        const std::pair<std::size_t, std::uint64_t> key{at(dist_c, s), a};
        if (!best || key < *best) { best = key; where = s; }
      }
    }
    assert(best);
    required[where].push_back(best->second - g.first_action(where));
    if (std::find(targets.begin(), targets.end(), where) == targets.end()) targets.push_back(where);
  }
  std::vector<std::map<StateId, std::size_t>> dist;
  for (StateId t : targets) dist.push_back(t == c ? dist_c : distances_to(g, ec, states, t));

  Choice ch;
  std::deque<StateId> work{c};
  std::set<StateId> listed{c};
  while (!work.empty()) {
    poll_stop();
    const StateId s = work.front();
    work.pop_front();
    std::vector<std::size_t> acts = required.count(s) ? required[s] : std::vector<std::size_t>{};
    for (std::size_t j = 0; j < targets.size(); ++j) {
      if (targets[j] == s) continue;
      // Among the actions with an outcome one step closer, the one whose
      // worst outcome is closest keeps the listing small.
      std::optional<std::pair<std::size_t, std::uint64_t>> best;
      const std::size_t here = at(dist[j], s);
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) continue;
        std::size_t lo = kFar, hi = 0;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          lo = std::min(lo, at(dist[j], g.targets[t]));
          hi = std::max(hi, at(dist[j], g.targets[t]));
        }
        if (lo + 1 != here) continue;
        const std::pair<std::size_t, std::uint64_t> key{hi, a};
        if (!best || key < *best) best = key;
      }
      assert(best);
      const std::size_t idx = best->second - g.first_action(s);
      if (std::find(acts.begin(), acts.end(), idx) == acts.end()) acts.push_back(idx);
    }
    for (std::size_t idx : acts) {
      const auto a = g.first_action(s) + idx;
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
        if (listed.insert(g.targets[t]).second) work.push_back(g.targets[t]);
      }
    }
    std::sort(acts.begin(), acts.end());
    ch[s] = std::move(acts);
  }
  return ch;
}

/// Transitions of the listing: source, target, |a|^2 of the map onto the target.
using ScaledEdges = std::vector<std::tuple<StateId, StateId, Rational>>;

/// The listed states and the strategy of `ch` into `c` (listed ids `id`),
/// every action with its whole distribution and the maps onto the listed
/// successors; every transition into `edges`.  Returns the number of actions.
std::size_t list_choice(const Explorer& ex, const Choice& ch, const std::map<StateId, std::size_t>& id,
                        Certificate& c, ScaledEdges& edges) {
  std::size_t actions = 0;
  for (const auto& [s, acts] : ch) {
    poll_stop();
    c.states.push_back({id.at(s), ex.state(s)});
    StrategyEntry& entry = c.strategy.emplace_back();
    entry.state = id.at(s);
    const std::vector<ExpandedAction> listed = ex.expand_stored(s);
    for (std::size_t j : acts) {
      const ExpandedAction& ea = listed[j];
      if (const auto* lc = std::get_if<LookCompute>(&ea.action.step)) {
        ComputeAction ca{*lc, {}};
        for (std::size_t t = 0; t < ea.action.outcomes.size(); ++t) {
          const GeneratedOutcome& o = ea.action.outcomes[t];
          ca.outcomes.push_back({{o.probability, o.destination, count_to_json(o.coins)}, {id.at(*ea.targets[t]), ea.maps[t]}});
          edges.emplace_back(s, *ea.targets[t], ea.maps[t].scale2());
        }
        entry.actions.push_back(std::move(ca));
      } else {
        entry.actions.push_back(MoveAction{std::get<MoveStep>(ea.action.step), {id.at(*ea.targets[0]), ea.maps[0]}});
        edges.emplace_back(s, *ea.targets[0], ea.maps[0].scale2());
      }
      ++actions;
    }
  }
  return actions;
}

/// The lift of an end component of a game with robot symmetry: its nodes
/// are (quotient state, position of every robot), reachable from a root
/// over the component's kept actions, as a game graph of labelled robots
/// (docs/explorer.md, "Robot symmetry").  Its actions are the kept actions
/// of the node's state in order, the robot that acts relabelled; its
/// targets follow the permutations.  It is closed and strongly connected,
/// and every robot computes in it when symmetric_fairness() holds.
struct Lift {
  GameGraph graph;
  EndComponents ec;  ///< one component: every node, every action kept
  std::vector<StateId> state;                          ///< per node
  std::vector<std::vector<std::uint16_t>> position;    ///< per node: robot k at position[k]
  std::vector<std::vector<std::size_t>> action;        ///< per node: lifted action -> index in the state's listing
  std::map<std::pair<StateId, std::vector<std::uint16_t>>, StateId> node;
};

Lift lift_component(const GameGraph& g, const EndComponents& ec, std::size_t component) {
  const std::size_t n = g.robots;
  Lift L;
  L.graph.robots = n;
  const StateId root = ec.components[component].front();
  std::vector<std::uint16_t> identity(n);
  for (std::size_t k = 0; k < n; ++k) identity[k] = static_cast<std::uint16_t>(k);
  auto node_of = [&](StateId s, const std::vector<std::uint16_t>& pos) {
    const auto [it, fresh] = L.node.emplace(std::make_pair(s, pos), static_cast<StateId>(L.state.size()));
    if (fresh) {
      // About 200 bytes per node (its key, position and action lists).
      admit_allocation(200 + 8 * n);
      L.state.push_back(s);
      L.position.push_back(pos);
    }
    return it->second;
  };
  node_of(root, identity);
  std::vector<std::uint16_t> robot_at(n), next(n);
  // Breadth-first in node order: node u's actions are appended when u is
  // processed, so the graph's arrays are in node order.
  for (StateId u = 0; u < L.state.size(); ++u) {
    poll_stop();
    const StateId s = L.state[u];
    const std::vector<std::uint16_t> pos = L.position[u];
    for (std::size_t k = 0; k < n; ++k) robot_at[pos[k]] = static_cast<std::uint16_t>(k);
    std::vector<std::size_t> acts;
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (!ec.action_kept[a]) continue;
      ActionInfo info = g.actions[a];
      info.robot = robot_at[info.robot];
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
        const std::uint16_t* p = g.permutation(t);
        for (std::size_t k = 0; k < n; ++k) next[k] = p[pos[k]];
        L.graph.targets.push_back(node_of(g.targets[t], next));
      }
      L.graph.actions.push_back(info);
      L.graph.target_begin.push_back(static_cast<GraphOffset>(L.graph.targets.size()));
      acts.push_back(a - g.first_action(s));
    }
    L.action.push_back(std::move(acts));
    L.graph.action_begin.push_back(static_cast<GraphOffset>(L.graph.actions.size()));
    L.graph.explored.push_back(true);
    L.graph.collision.push_back(g.collision[s]);
  }
  L.ec.components.new_component();
  for (StateId u = 0; u < L.state.size(); ++u) L.ec.components.add(u);
  L.ec.action_kept.assign(L.graph.actions.size(), true);
  return L;
}

/// list_choice() for a lifted choice: every node is written as its state
/// relabelled by the node's position composed with `y` (robot k of the
/// written state is robot position[y[k]] of the stored state), every action
/// with its robot relabelled the same way.
std::size_t list_lifted_choice(const Explorer& ex, const Lift& L, const Choice& ch,
                               const std::map<StateId, std::size_t>& id, const std::vector<std::uint16_t>& y,
                               Certificate& c, ScaledEdges& edges) {
  const std::size_t n = L.graph.robots;
  std::size_t actions = 0;
  std::map<StateId, std::vector<ExpandedAction>> listings;
  std::vector<std::uint16_t> pos(n), robot_at(n);
  for (const auto& [u, acts] : ch) {
    poll_stop();
    const StateId s = L.state[u];
    for (std::size_t k = 0; k < n; ++k) pos[k] = L.position[u][y[k]];
    for (std::size_t k = 0; k < n; ++k) robot_at[pos[k]] = static_cast<std::uint16_t>(k);
    c.states.push_back({id.at(u), relabel(ex.state(s), pos)});
    StrategyEntry& entry = c.strategy.emplace_back();
    entry.state = id.at(u);
    auto it = listings.find(s);
    if (it == listings.end()) it = listings.emplace(s, ex.expand_stored(s)).first;
    const std::vector<ExpandedAction>& listed = it->second;
    for (std::size_t j : acts) {
      const ExpandedAction& ea = listed[L.action[u][j]];
      // The lifted action's targets, in the order of its stored outcomes.
      const auto first = L.graph.target_begin[L.graph.first_action(u) + j];
      std::size_t stored = 0;
      auto next_of = [&]() { return static_cast<StateId>(L.graph.targets[first + stored++]); };
      if (const auto* lc = std::get_if<LookCompute>(&ea.action.step)) {
        ComputeAction ca{LookCompute{robot_at[static_cast<std::size_t>(lc->robot)], lc->frame}, {}};
        for (std::size_t t = 0; t < ea.action.outcomes.size(); ++t) {
          const GeneratedOutcome& o = ea.action.outcomes[t];
          const StateId v = next_of();
          ca.outcomes.push_back({{o.probability, o.destination, count_to_json(o.coins)}, {id.at(v), ea.maps[t]}});
          edges.emplace_back(u, v, ea.maps[t].scale2());
        }
        entry.actions.push_back(std::move(ca));
      } else {
        const auto& mv = std::get<MoveStep>(ea.action.step);
        const StateId v = next_of();
        entry.actions.push_back(
            MoveAction{MoveStep{robot_at[static_cast<std::size_t>(mv.robot)], mv.to, mv.interrupt}, {id.at(v), ea.maps[0]}});
        edges.emplace_back(u, v, ea.maps[0].scale2());
      }
      ++actions;
    }
  }
  return actions;
}

/// Sets w.loop_scale2 and w.scale_consistent: squared scale potentials
/// relative to state `root` are propagated along `edges`; an inconsistent
/// edge is a loop that shrinks or grows, whose factor is reported.
void measure_loop_scale(const ScaledEdges& edges, StateId root, Witness& w) {
  std::map<StateId, Rational> sigma{{root, Rational(1)}};
  for (bool grew = true; grew;) {
    grew = false;
    poll_stop();
    for (const auto& [s, t, k] : edges) {
      if (sigma.count(s) && !sigma.count(t)) { sigma[t] = sigma[s] * k; grew = true; }
    }
  }
  for (const auto& [s, t, k] : edges) {
    if (sigma.at(s) * k != sigma.at(t)) {
      w.scale_consistent = false;
      w.loop_scale2 = sigma.at(s) * k / sigma.at(t);
      break;
    }
  }
}

/// The chosen actions of good component `component`: a minimised listing
/// when it is closed and strongly connected (w.minimised), else every kept
/// action of the component.
Choice choose(const GameGraph& g, const EndComponents& ec, std::size_t component, Witness& w) {
  const ComponentList::View states = ec.components[component];
  Choice ch = minimise(g, ec, states);
  w.minimised = strongly_connected(g, ch);
  if (w.minimised) return ch;
  // Fall back to the whole maximal end component: closed and strongly
  // connected by construction.
  ch.clear();
  for (StateId s : states) {
    poll_stop();
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (ec.action_kept[a]) ch[s].push_back(a - g.first_action(s));
    }
  }
  return ch;
}

Witness make_lifted_witness(const Explorer& ex, const EndComponents& ec, std::size_t component,
                            const Configuration& start, const Model& model, const Algorithm& algorithm,
                            const Json& stats) {
  // The component lives in the quotient by the robots' permutations; the
  // certificate is about labelled robots.  So the component is lifted (from
  // its first state, every robot at its own position), the lift minimised
  // as a game of labelled robots, and written relabelled so that it meets
  // the prefix: the concrete path reaches a listed state with some
  // positions, and relabelling the whole listing by one permutation y keeps
  // it closed, strongly connected and fair (the algorithms are anonymous).
  const GameGraph& g = ex.graph();
  const std::size_t n = g.robots;
  const Lift L = lift_component(g, ec, component);
  Witness w;
  const Choice ch = choose(L.graph, L.ec, 0, w);
  std::set<StateId> projected;
  for (const auto& [u, _] : ch) projected.insert(L.state[u]);
  const StateId hit = *nearest_state(g, [&](StateId s) { return projected.count(s) > 0; });
  const ConcretePath cp = concrete_path(ex, model, start, hit);
  // The first listed node of `hit`; y = its position^-1 o the path's.
  StateId entry_node = 0;
  for (const auto& [u, _] : ch) {
    if (L.state[u] == hit) { entry_node = u; break; }
  }
  std::vector<std::uint16_t> inverse(n), y(n);
  for (std::size_t k = 0; k < n; ++k) inverse[L.position[entry_node][k]] = static_cast<std::uint16_t>(k);
  for (std::size_t k = 0; k < n; ++k) y[k] = inverse[cp.position[k]];

  std::map<StateId, std::size_t> id;
  for (const auto& [u, _] : ch) id.emplace(u, id.size());
  Certificate c;
  c.model = model;
  c.robots = static_cast<int>(start.size());
  c.algorithm = algorithm.spec();
  c.initial = start;
  ScaledEdges edges;
  w.actions = list_lifted_choice(ex, L, ch, id, y, c, edges);
  w.states = ch.size();
  measure_loop_scale(edges, ch.begin()->first, w);
  for (std::size_t i = 0; i < cp.steps.size(); ++i) {
    c.prefix.push_back(prefix_step_from_json(cp.steps[i], c.robots, "prefix[" + std::to_string(i) + "]"));
  }
  w.prefix_steps = c.prefix.size();
  c.entry = {id.at(entry_node), cp.map};
  c.stats = stats;
  c.stats["listed_states"] = w.states;
  c.stats["listed_actions"] = w.actions;
  c.stats["minimised"] = w.minimised;
  c.stats["loop_scale_squared"] = to_json(w.loop_scale2);
  c.stats["robot_symmetry"] = true;
  w.document = certificate_to_json(c);
  return w;
}

}  // namespace

Witness make_witness(const Explorer& ex, const EndComponents& ec, std::size_t component, const Configuration& start,
                     const Model& model, const Algorithm& algorithm, const Json& stats) {
  const GameGraph& g = ex.graph();
  if (g.robot_symmetry) return make_lifted_witness(ex, ec, component, start, model, algorithm, stats);
  Witness w;
  const Choice ch = choose(g, ec, component, w);

  // Listed ids: 0.. in increasing explorer id.
  std::map<StateId, std::size_t> id;
  for (const auto& [s, _] : ch) id.emplace(s, id.size());

  Certificate c;
  c.model = model;
  c.robots = static_cast<int>(start.size());
  c.algorithm = algorithm.spec();
  c.initial = start;
  ScaledEdges edges;
  w.actions = list_choice(ex, ch, id, c, edges);
  w.states = ch.size();
  measure_loop_scale(edges, ch.begin()->first, w);

  // Shortest prefix: breadth-first over every explored action from state 0,
  // replayed on the concrete start (concrete_path() spells its steps as the
  // format does; they are read back into the certificate).
  const StateId hit = *nearest_state(g, [&](StateId s) { return ch.count(s) > 0; });
  const ConcretePath cp = concrete_path(ex, model, start, hit);
  for (std::size_t i = 0; i < cp.steps.size(); ++i) {
    c.prefix.push_back(prefix_step_from_json(cp.steps[i], c.robots, "prefix[" + std::to_string(i) + "]"));
  }
  w.prefix_steps = c.prefix.size();
  c.entry = {id.at(hit), cp.map};

  c.stats = stats;
  c.stats["listed_states"] = w.states;
  c.stats["listed_actions"] = w.actions;
  c.stats["minimised"] = w.minimised;
  c.stats["loop_scale_squared"] = to_json(w.loop_scale2);
  w.document = certificate_to_json(c);
  return w;
}

}  // namespace ascat
