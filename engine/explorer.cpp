#include "engine/explorer.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <tuple>
#include <unistd.h>

namespace ascat {

std::string to_string(StopReason r) {
  switch (r) {
    case StopReason::complete: return "complete";
    case StopReason::max_states: return "max-states";
    case StopReason::max_depth: return "max-depth";
    case StopReason::time_limit: return "time-limit";
    case StopReason::memory_limit: return "memory-limit";
    case StopReason::interrupted: return "interrupted";
    case StopReason::goal: return "answered";
  }
  return "?";
}

std::size_t resident_bytes() {
  std::ifstream in("/proc/self/statm");
  std::size_t pages = 0, rss = 0;
  in >> pages >> rss;
  return rss * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

std::size_t peak_resident_bytes() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;
}

bool ExpandedAction::escape() const {
  if (sgn(action.residual) > 0) return true;
  for (const auto& t : targets) if (!t) return true;
  return false;
}

std::vector<ExpandedAction> Explorer::expand(const Configuration& c,
                                             const std::function<std::optional<StateId>(const std::string&)>& id_of,
                                             bool with_maps) const {
  std::vector<ExpandedAction> out;
  // Different frames often yield the same action (same robot, same chance
  // outcomes onto the same states): keep the first, so that the graph has
  // no parallel copies and the order stays deterministic.
  using Key = std::tuple<int, bool, std::vector<std::pair<long long, Rational>>, Rational>;
  std::set<Key> seen;
  std::string enc;
  std::vector<GeneratedAction> generated = gen_.actions(c);
  out.reserve(generated.size());
  for (GeneratedAction& a : generated) {
    ExpandedAction e;
    std::vector<std::pair<long long, Rational>> key;
    e.targets.reserve(a.outcomes.size());
    key.reserve(a.outcomes.size());
    for (const GeneratedOutcome& o : a.outcomes) {
      std::optional<StateId> id;
      enc.clear();
      if (encode_canonical(o.successor, quotient_, enc) <= limits_.max_coord_bits) id = id_of(enc);
      e.targets.push_back(id);
      if (with_maps) e.maps.push_back(canonical_form(o.successor, quotient_).map);
      key.emplace_back(id ? static_cast<long long>(*id) : -1LL, o.probability);
    }
    std::sort(key.begin(), key.end());
    const bool compute = std::holds_alternative<LookCompute>(a.step);
    if (!seen.insert(Key{robot_of(a.step), compute, std::move(key), a.residual}).second) continue;
    e.action = std::move(a);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<ExpandedAction> Explorer::expand_stored(StateId id) const {
  return expand(state(id), [this](const std::string& e) { return store_.find(e); }, true);
}

void Explorer::pad_graph() {
  while (graph_.explored.size() < store_.size()) {
    graph_.explored.push_back(false);
    graph_.action_begin.push_back(graph_.actions.size());
  }
}

void Explorer::explore(const Configuration& start,
                       const std::function<bool(const Configuration&, const ExpandedAction&)>& goal,
                       const std::function<bool(const GameGraph&)>& checkpoint) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  robots_ = start.size();
  graph_ = GameGraph{};
  graph_.robots = robots_;
  store_ = StateStore{};
  stats_ = ExplorationStats{};
  std::vector<std::uint32_t> depth;

  const Canonical s0 = canonical_form(start, quotient_);
  start_map_ = s0.map;
  {
    std::string enc;
    encode_configuration(s0.configuration, enc);
    store_.insert(enc);
    depth.push_back(0);
    graph_.collision.push_back(has_collision(s0.configuration));
  }

  bool store_full = false;
  std::uint32_t current_depth = 0;
  auto id_of = [&](const std::string& enc) -> std::optional<StateId> {
    if (auto id = store_.find(enc)) return id;
    if (store_.size() >= limits_.max_states) {
      store_full = true;
      return std::nullopt;
    }
    const StateId id = store_.insert(enc).first;
    depth.push_back(current_depth + 1);
    graph_.collision.push_back(has_collision(decode_configuration(enc, robots_)));
    return id;
  };

  auto last_report = t0;
  std::size_t last_transitions = 0;
  StopReason stop = StopReason::complete;
  std::size_t next_checkpoint = 1024;
  StateId next = 0;
  for (; next < store_.size(); ++next) {
    // Limits are checked between states, so that the graph only ever holds
    // wholly expanded states.
    if ((next & 63) == 0) {
      const auto now = Clock::now();
      const double secs = std::chrono::duration<double>(now - t0).count();
      if (progress_.interrupt && progress_.interrupt->load()) { stop = StopReason::interrupted; break; }
      if (limits_.time_limit > 0 && secs > limits_.time_limit) { stop = StopReason::time_limit; break; }
      if (limits_.memory_limit_mb > 0 && resident_bytes() > limits_.memory_limit_mb * 1024 * 1024) {
        stop = StopReason::memory_limit;
        break;
      }
      if (progress_.show && std::chrono::duration<double>(now - last_report).count() >= 1.0) {
        const double dt = std::chrono::duration<double>(now - last_report).count();
        std::fprintf(stderr, "[ascat] %.0fs: states %zu, frontier %zu, transitions %zu (%.0f/s), memory %zu MiB\n",
                     secs, store_.size(), store_.size() - next, stats_.transitions,
                     static_cast<double>(stats_.transitions - last_transitions) / dt, resident_bytes() >> 20);
        last_report = now;
        last_transitions = stats_.transitions;
      }
    }
    if (store_full) {
      // The store is full: expanding the frontier would only generate
      // successors that are dropped, at full cost.  Stop here and leave the
      // frontier unexplored.
      stop = StopReason::max_states;
      break;
    }
    if (depth[next] >= limits_.max_depth) {
      // Breadth-first: every later state is at least as deep.
      stop = StopReason::max_depth;
      break;
    }
    current_depth = depth[next];
    stats_.max_depth_reached = std::max<std::size_t>(stats_.max_depth_reached, current_depth);
    const Configuration c = state(next);
    std::vector<ExpandedAction> acts = expand(c, id_of, false);
    bool reached = false;
    for (const ExpandedAction& a : acts) {
      ActionInfo info;
      info.robot = static_cast<std::uint16_t>(robot_of(a.action.step));
      info.compute = std::holds_alternative<LookCompute>(a.action.step);
      info.escape = a.escape();
      graph_.actions.push_back(info);
      for (const auto& t : a.targets) {
        if (t) graph_.targets.push_back(*t); else ++stats_.dropped;
      }
      graph_.target_begin.push_back(graph_.targets.size());
      stats_.transitions += a.targets.size();
      if (sgn(a.action.residual) > 0) ++stats_.truncated_actions;
      if (goal && !reached && goal(c, a)) reached = true;
    }
    graph_.action_begin.push_back(graph_.actions.size());
    graph_.explored.push_back(true);
    ++stats_.expanded;
    if (reached) { stop = StopReason::goal; ++next; break; }
    if (checkpoint && stats_.expanded == next_checkpoint) {
      next_checkpoint *= 2;
      const std::size_t expanded = graph_.explored.size();
      pad_graph();
      const bool done = checkpoint(graph_);
      graph_.explored.resize(expanded);
      graph_.action_begin.resize(expanded + 1);
      if (done) { stop = StopReason::goal; ++next; break; }
    }
  }
  // States never expanded keep an empty action range.
  pad_graph();
  if (stop == StopReason::complete && store_full) stop = StopReason::max_states;
  stats_.stop = stop;
  stats_.states = store_.size();
  stats_.actions = graph_.actions.size();
  stats_.store_bytes = store_.memory_bytes();
  stats_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  stats_.peak_rss_bytes = peak_resident_bytes();
}

}  // namespace ascat
