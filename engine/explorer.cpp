#include "engine/explorer.hpp"

#include "geometry/errors.hpp"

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

ArithmeticPath parse_arithmetic_path(const std::string& s) {
  if (s == "integer-first") return ArithmeticPath::integer_first;
  if (s == "exact") return ArithmeticPath::exact_only;
  throw InputError("unknown --arithmetic '" + s + "' (expected integer-first or exact)");
}

std::string to_string(ArithmeticPath p) { return p == ArithmeticPath::integer_first ? "integer-first" : "exact"; }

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
  std::vector<GeneratedAction> generated = gen_.actions(c);
  out.reserve(generated.size());
  // Successors are encoded as patches of the parent's integers when they fit.
  const std::optional<IntegerConfiguration> ic = to_integer_configuration(c);
  for (GeneratedAction& a : generated) {
    ExpandedAction e;
    std::vector<std::pair<long long, Rational>> key;
    e.targets.reserve(a.outcomes.size());
    key.reserve(a.outcomes.size());
    const int k = robot_of(a.step);
    for (const GeneratedOutcome& o : a.outcomes) {
      const std::optional<StateId> id = successor_id(c, ic, k, o.robot, id_of);
      e.targets.push_back(id);
      if (with_maps) e.maps.push_back(canonical_form(successor(c, a, o), quotient_).map);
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

void Explorer::record(int robot, bool compute, bool truncated, const std::optional<StateId>* targets,
                      std::size_t count) {
  ActionInfo info;
  info.robot = static_cast<std::uint16_t>(robot);
  info.compute = compute;
  info.escape = truncated;
  for (std::size_t i = 0; i < count; ++i) {
    if (targets[i]) {
      graph_.targets.push_back(*targets[i]);
    } else {
      info.escape = true;
      ++stats_.dropped;
    }
  }
  graph_.actions.push_back(info);
  graph_.target_begin.push_back(graph_.targets.size());
  stats_.transitions += count;
  if (truncated) ++stats_.truncated_actions;
}

std::optional<StateId> Explorer::successor_id(const IntegerConfiguration& c, int k, const IntegerOutcome& o,
                                              const IdOf& id_of, bool* exact) const {
  const std::size_t kk = 2 * static_cast<std::size_t>(k);
  encoding_.clear();
  IntegerEncoding r = IntegerEncoding::overflow;
  try {
    successor_.points.resize(c.points.size());
    if (o.mult == 1) {
      successor_.den = c.den;
      std::copy(c.points.begin(), c.points.end(), successor_.points.begin());
    } else {
      successor_.den = checked::narrow(checked::mul(c.den, o.mult));
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        if (i == kk || i == kk + 1) continue;
        successor_.points[i] = {checked::narrow(checked::mul(c.points[i].x, o.mult)),
                                checked::narrow(checked::mul(c.points[i].y, o.mult))};
      }
    }
    successor_.points[kk] = o.l;
    successor_.points[kk + 1] = o.d;
    r = encode_canonical(successor_, quotient_, limits_.max_coord_bits, encoding_);
  } catch (const IntegerOverflow&) {
  }
  if (r == IntegerEncoding::within) return id_of(encoding_);
  if (r == IntegerEncoding::too_large) return std::nullopt;
  // A value left the integer ranges: the same successor in GMP rationals.
  if (exact) *exact = true;
  const mpz_class den = mpz_class(static_cast<long>(c.den)) * static_cast<long>(o.mult);
  auto value = [&](std::int64_t v) {
    Rational q(mpz_class(static_cast<long>(v)), den);
    q.canonicalize();
    return q;
  };
  const Robot robot{Point(value(o.l.x), value(o.l.y)), Point(value(o.d.x), value(o.d.y))};
  return exact_successor_id(to_configuration(c), k, robot, id_of);
}

std::optional<StateId> Explorer::exact_successor_id(Configuration c, int k, const Robot& r, const IdOf& id_of) const {
  c[static_cast<std::size_t>(k)] = r;
  encoding_.clear();
  if (encode_canonical(c, quotient_, encoding_) <= limits_.max_coord_bits) return id_of(encoding_);
  return std::nullopt;
}

std::optional<StateId> Explorer::successor_id(const Configuration& c, const std::optional<IntegerConfiguration>& ic,
                                              int k, const Robot& r, const IdOf& id_of) const {
  if (ic) {
    // The robot's new l and d over a multiple of the parent's denominator.
    auto fits = [](const mpz_class& z) { return mpz_sizeinbase(z.get_mpz_t(), 2) < 61; };
    bool ok = true;
    mpz_class den(static_cast<long>(ic->den));
    for (const Rational* v : {&r.l.x, &r.l.y, &r.d.x, &r.d.y}) {
      if (!fits(v->get_den())) { ok = false; break; }
      mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), v->get_den_mpz_t());
    }
    if (ok && fits(den)) {
      IntegerOutcome o;
      o.mult = mpz_class(den / static_cast<long>(ic->den)).get_si();
      std::int64_t parts[4];
      const Rational* vs[4] = {&r.l.x, &r.l.y, &r.d.x, &r.d.y};
      for (int i = 0; i < 4 && ok; ++i) {
        const mpz_class v = vs[i]->get_num() * (den / vs[i]->get_den());
        ok = fits(v);
        if (ok) parts[i] = v.get_si();
      }
      if (ok) {
        o.l = {parts[0], parts[1]};
        o.d = {parts[2], parts[3]};
        return successor_id(*ic, k, o, id_of, nullptr);
      }
    }
  }
  return exact_successor_id(c, k, r, id_of);
}

bool Explorer::expand_integer(const IntegerConfiguration& c, IntegerSuccessors& fast, const IdOf& id_of) {
  // All proposals are computed before the first successor is looked up, so
  // giving up here leaves the store and the graph untouched.
  if (!fast.actions(c, int_actions_)) return false;
  // Equal actions (same robot and kind, same outcomes onto the same states
  // with the same probabilities, same residual) are kept once, the first,
  // exactly as expand() does; probabilities are compared by their ids.
  // Keys live in one flat pool with an open-addressing table over it.
  keys_.clear();
  std::size_t slots = 64;
  while (slots < 2 * int_actions_.actions.size()) slots *= 2;
  key_slots_.assign(slots, ~0u);
  // Many frames send an outcome to the same point (every frame that makes
  // some outcome land on a given point of interest), so equal patches are
  // frequent: their successor is encoded and looked up once per state.
  std::size_t patch_slots = 64;
  while (patch_slots < 2 * int_actions_.outcomes.size()) patch_slots *= 2;
  patch_slots_.assign(patch_slots, ~0u);
  patches_.clear();
  auto id_of_patch = [&](int robot, const IntegerOutcome& o) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const std::int64_t v : {static_cast<std::int64_t>(robot), o.mult, o.l.x, o.l.y, o.d.x, o.d.y}) {
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ULL;
    }
    std::size_t slot = (h ^ (h >> 29)) & (patch_slots - 1);
    for (;; slot = (slot + 1) & (patch_slots - 1)) {
      const std::uint32_t i = patch_slots_[slot];
      if (i == ~0u) break;
      const Patch& p = patches_[i];
      if (p.robot == robot && p.outcome.mult == o.mult && p.outcome.l == o.l && p.outcome.d == o.d) return p.id;
    }
    bool exact = false;
    const std::optional<StateId> id = successor_id(c, robot, o, id_of, &exact);
    exact_fallbacks_ += exact;
    patch_slots_[slot] = static_cast<std::uint32_t>(patches_.size());
    patches_.push_back({robot, o, id});
    return id;
  };
  for (const IntegerAction& a : int_actions_.actions) {
    targets_.clear();
    const std::size_t at = keys_.size();
    keys_.push_back(a.end - a.begin);
    keys_.push_back((static_cast<std::uint64_t>(a.robot) << 33) | (static_cast<std::uint64_t>(a.compute) << 32) | a.residual);
    for (std::uint32_t i = a.begin; i < a.end; ++i) {
      const IntegerOutcome& o = int_actions_.outcomes[i];
      const std::optional<StateId> id = id_of_patch(a.robot, o);
      targets_.push_back(id);
      keys_.push_back((static_cast<std::uint64_t>(id ? *id + 1ULL : 0ULL) << 32) | o.probability);
    }
    std::sort(keys_.begin() + static_cast<std::ptrdiff_t>(at) + 2, keys_.end());
    std::uint64_t h = 1469598103934665603ULL;
    for (std::size_t i = at; i < keys_.size(); ++i) h = (h ^ keys_[i]) * 1099511628211ULL;
    bool repeated = false;
    std::size_t slot = (h ^ (h >> 29)) & (slots - 1);
    for (;; slot = (slot + 1) & (slots - 1)) {
      const std::uint32_t other = key_slots_[slot];
      if (other == ~0u) break;
      const std::size_t len = keys_[other] + 2;
      if (keys_[other] == keys_[at] && std::equal(keys_.begin() + other, keys_.begin() + other + len, keys_.begin() + at)) {
        repeated = true;
        break;
      }
    }
    if (repeated) {
      keys_.resize(at);
      continue;
    }
    key_slots_[slot] = static_cast<std::uint32_t>(at);
    record(a.robot, a.compute, fast.positive(a.residual), targets_.data(), targets_.size());
  }
  return true;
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

  std::optional<IntegerSuccessors> fast;
  if (path_ == ArithmeticPath::integer_first && !goal &&
      IntegerSuccessors::covers(gen_.model(), gen_.algorithm(), gen_.proposals())) {
    fast.emplace(gen_.model(), gen_.algorithm(), gen_.proposals(), gen_.expansion());
  }
  integer_states_ = 0;
  exact_fallbacks_ = 0;
  std::string state_bytes;
  IntegerConfiguration parent, stored;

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
    if (decode_integer_configuration(enc, robots_, stored)) {
      bool shared = false;
      for (std::size_t i = 0; i < robots_ && !shared; ++i) {
        for (std::size_t j = i + 1; j < robots_ && !shared; ++j) shared = stored.points[2 * i] == stored.points[2 * j];
      }
      graph_.collision.push_back(shared);
    } else {
      graph_.collision.push_back(has_collision(decode_configuration(enc, robots_)));
    }
    return id;
  };

  auto last_report = t0;
  std::size_t last_transitions = 0;
  StopReason stop = StopReason::complete;
  std::size_t next_checkpoint = 1024;
  StateId next = 0;
  for (; next < store_.size(); ++next) {
    // Limits are checked between states, so that the graph only ever holds
    // wholly expanded states.  The clock and the interrupt flag cost tens of
    // nanoseconds against microseconds per state, so they are read before
    // every state; resident memory (a read of /proc) every 64 states.
    const auto now = Clock::now();
    const double secs = std::chrono::duration<double>(now - t0).count();
    if (progress_.interrupt && progress_.interrupt->load()) { stop = StopReason::interrupted; break; }
    if (limits_.time_limit > 0 && secs > limits_.time_limit) { stop = StopReason::time_limit; break; }
    if ((next & 63) == 0) {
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
    bool reached = false;
    bool integer_done = false;
    if (fast) {
      // The store may grow while this state is expanded: work on a copy.
      // expand_integer() gives up, if at all, before it records anything.
      state_bytes.assign(store_.encoding(next));
      if (decode_integer_configuration(state_bytes, robots_, parent) && expand_integer(parent, *fast, id_of)) {
        integer_done = true;
        ++integer_states_;
      }
    }
    if (!integer_done) {
      const Configuration c = state(next);
      for (const ExpandedAction& a : expand(c, id_of, false)) {
        record(robot_of(a.action.step), std::holds_alternative<LookCompute>(a.action.step), sgn(a.action.residual) > 0,
               a.targets.data(), a.targets.size());
        if (goal && !reached && goal(c, a)) reached = true;
      }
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
