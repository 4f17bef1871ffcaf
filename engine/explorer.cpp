#include "engine/explorer.hpp"

#include "engine/checkpoint.hpp"
#include "engine/end_components.hpp"
#include "geometry/errors.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <new>
#include <set>
#include <tuple>
#include <type_traits>

namespace ascat {

ArithmeticPath parse_arithmetic_path(const std::string& s) {
  if (s == "integer-first") return ArithmeticPath::integer_first;
  if (s == "exact") return ArithmeticPath::exact_only;
  throw InputError("unknown --arithmetic '" + s + "' (expected integer-first or exact)");
}

std::string to_string(ArithmeticPath p) { return p == ArithmeticPath::integer_first ? "integer-first" : "exact"; }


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
  // Successors are encoded as patches of the parent's integers when they
  // fit, except on the exact path: it is the reference the integer encoder
  // is checked against, so it must not use it.
  const std::optional<IntegerConfiguration> ic =
      path_ == ArithmeticPath::integer_first ? to_integer_configuration(c) : std::nullopt;
  for (GeneratedAction& a : generated) {
    poll_stop();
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

template <class V>
void Explorer::admit_growth(const V& v, std::size_t extra) {
  // A vector that must grow doubles: the new block is what the process
  // will need more (the old one is already resident, and freed after the
  // copy), so that is what the monitor is asked for, before the
  // reallocation rather than after it.
  if (monitor_ == nullptr || v.size() + extra <= v.capacity()) return;
  const std::size_t grown = std::max(2 * v.capacity(), v.size() + extra);
  if constexpr (std::is_same_v<typename V::value_type, bool>) {
    monitor_->admit(grown / 8 + 1);
  } else {
    monitor_->admit(grown * sizeof(typename V::value_type));
  }
}

void Explorer::record(int robot, bool compute, bool truncated, const std::optional<StateId>* targets,
                      std::size_t count) {
  admit_growth(graph_.targets, count);
  admit_growth(graph_.actions, 1);
  admit_growth(graph_.target_begin, 1);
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

void Explorer::start_from(const Configuration& start) {
  robots_ = start.size();
  graph_ = GameGraph{};
  graph_.robots = robots_;
  store_ = StateStore{};
  stats_ = ExplorationStats{};
  depth_.clear();
  next_ = 0;
  store_full_ = false;
  next_probe_ = 1024;
  seconds_before_ = 0;
  finished_ = false;
  integer_states_ = 0;
  exact_fallbacks_ = 0;
  const Canonical s0 = canonical_form(start, quotient_);
  start_map_ = s0.map;
  std::string enc;
  encode_configuration(s0.configuration, enc);
  store_.insert(enc);
  depth_.push_back(0);
  graph_.collision.push_back(has_collision(s0.configuration));
}

void Explorer::explore(const Configuration& start, const Goal& goal, const Probe& probe) {
  start_from(start);
  run(goal, probe);
}

void Explorer::resume(const Goal& goal, const Probe& probe) {
  if (finished_) return;
  // A search stopped by a limit was padded for its report; continue from
  // the unpadded graph.
  graph_.explored.resize(stats_.expanded);
  graph_.action_begin.resize(stats_.expanded + 1);
  run(goal, probe);
}

std::size_t Explorer::analysis_reserve() const {
  // What must still fit once the search ends: the padding of the
  // unexpanded states, the end-component analysis and the breadth-first
  // search of a certificate's or a path's prefix.
  const std::size_t states = store_.size(), actions = graph_.actions.size();
  const std::size_t padding = (states - std::min<std::size_t>(states, stats_.expanded)) * sizeof(std::uint64_t);
  return padding + end_components_bytes(states, actions);
}

void Explorer::run(const Goal& goal, const Probe& probe) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::optional<Monitor> own;
  Monitor* monitor = progress_.monitor;
  if (monitor == nullptr) {
    MonitorOptions mo;
    mo.time_limit = limits_.time_limit;
    mo.memory_limit_bytes = limits_.memory_limit_mb << 20;
    mo.interrupt = progress_.interrupt;
    own.emplace(mo);
    monitor = &*own;
  }
  monitor_ = monitor;
  std::optional<IntegerSuccessors> fast;
  if (path_ == ArithmeticPath::integer_first && !goal &&
      IntegerSuccessors::covers(gen_.model(), gen_.algorithm(), gen_.proposals())) {
    fast.emplace(gen_.model(), gen_.algorithm(), gen_.proposals(), gen_.expansion());
  }
  // Everything below polls the monitor -- the generators, the algorithms'
  // distributions, the probe's analysis -- inside the try blocks of the
  // loop, which turn a limit into the search's stop.
  const StopScope scope(monitor);
  std::string state_bytes;
  IntegerConfiguration parent, stored;

  std::uint32_t current_depth = 0;
  auto id_of = [&](const std::string& enc) -> std::optional<StateId> {
    monitor->poll();
    if (auto id = store_.find(enc)) return id;
    if (store_.size() >= limits_.max_states) {
      store_full_ = true;
      return std::nullopt;
    }
    if (const std::size_t grow = store_.insert_growth(enc.size())) monitor->admit(grow);
    admit_growth(depth_, 1);
    admit_growth(graph_.collision, 1);
    const StateId id = store_.insert(enc).first;
    depth_.push_back(current_depth + 1);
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

  // What a state adds, to be rolled back when a limit stops its expansion.
  struct Mark {
    std::size_t states, actions, targets, transitions, dropped, truncated, max_depth, integer_states, fallbacks;
    bool store_full;
  };
  auto rollback = [&](const Mark& m) {
    store_.truncate(m.states);
    depth_.resize(m.states);
    graph_.collision.resize(m.states);
    graph_.actions.resize(m.actions);
    graph_.target_begin.resize(m.actions + 1);
    graph_.targets.resize(m.targets);
    stats_.transitions = m.transitions;
    stats_.dropped = m.dropped;
    stats_.truncated_actions = m.truncated;
    stats_.max_depth_reached = m.max_depth;
    integer_states_ = m.integer_states;
    exact_fallbacks_ = m.fallbacks;
    store_full_ = m.store_full;
    // The scratch buffers of a huge state (a thousand robots' proposals)
    // may hold gigabytes that the analysis after the stop needs.
    int_actions_ = IntegerActions{};
    targets_ = {};
    keys_ = {};
    key_slots_ = {};
    patches_ = {};
    patch_slots_ = {};
  };

  auto last_report = t0;
  std::size_t last_transitions = stats_.transitions;
  StopReason stop = StopReason::complete;
  while (true) {
    // The probe of the partial graph comes first, for the states expanded
    // so far: a probe stopped by a limit is then run again by a resumed
    // search, which keeps the schedule -- and the result -- of an
    // uninterrupted one.
    if (probe && stats_.expanded == next_probe_) {
      const std::size_t expanded = graph_.explored.size();
      const std::size_t reserve = monitor->reserve();
      pad_graph();
      bool done = false;
      std::optional<StopReason> limit;
      try {
        // The probe's analysis is what the reserve kept room for.
        monitor->set_reserve(0);
        done = probe(graph_);
      } catch (const LimitReached& e) {
        limit = e.reason();
      } catch (const std::bad_alloc&) {
        limit = StopReason::memory_limit;
      }
      monitor->set_reserve(reserve);
      graph_.explored.resize(expanded);
      graph_.action_begin.resize(expanded + 1);
      if (limit) { stop = *limit; break; }
      next_probe_ *= 2;
      if (done) { stop = StopReason::goal; break; }
    }
    if (next_ >= store_.size()) break;
    if (checkpoint_hook_ && monitor->checkpoint_due()) {
      // Between two states: what the hook saves is a search that a resume
      // continues exactly.
      stats_.seconds = seconds_before_ + std::chrono::duration<double>(Clock::now() - t0).count();
      checkpoint_hook_(*this);
      if (monitor->checkpoint_due()) monitor->checkpoint_written();
    }
    if ((next_ & 63) == 0) {
      const auto now = Clock::now();
      if (progress_.show && std::chrono::duration<double>(now - last_report).count() >= 1.0) {
        const double dt = std::chrono::duration<double>(now - last_report).count();
        std::fprintf(stderr, "[ascat] %.0fs: states %zu, frontier %zu, transitions %zu (%.0f/s), memory %zu MiB\n",
                     seconds_before_ + std::chrono::duration<double>(now - t0).count(), store_.size(),
                     store_.size() - next_, stats_.transitions,
                     static_cast<double>(stats_.transitions - last_transitions) / dt, resident_bytes() >> 20);
        last_report = now;
        last_transitions = stats_.transitions;
      }
      // Room for the analysis of the graph as it grows (the monitor's
      // memory check and every admission keep it free).
      if ((next_ & 1023) == 0) monitor->set_reserve(analysis_reserve());
    }
    if (store_full_) {
      // The store is full: expanding the frontier would only generate
      // successors that are dropped, at full cost.  Stop here and leave the
      // frontier unexplored.
      stop = StopReason::max_states;
      break;
    }
    if (depth_[next_] >= limits_.max_depth) {
      // Breadth-first: every later state is at least as deep.
      stop = StopReason::max_depth;
      break;
    }
    const Mark mark{store_.size(), graph_.actions.size(), graph_.targets.size(), stats_.transitions,
                    stats_.dropped, stats_.truncated_actions, stats_.max_depth_reached, integer_states_,
                    exact_fallbacks_, store_full_};
    bool reached = false;
    try {
      // Limits are polled inside the expansion too (a state of a thousand
      // robots, or a distribution of 10^8 outcomes, takes minutes); one
      // reached there rolls back what this state added, so that the graph
      // only ever holds wholly expanded states.
      monitor->poll();
      current_depth = depth_[next_];
      stats_.max_depth_reached = std::max<std::size_t>(stats_.max_depth_reached, current_depth);
      bool integer_done = false;
      if (fast) {
        // The store may grow while this state is expanded: work on a copy.
        // expand_integer() gives up, if at all, before it records anything.
        state_bytes.assign(store_.encoding(next_));
        if (decode_integer_configuration(state_bytes, robots_, parent) && expand_integer(parent, *fast, id_of)) {
          integer_done = true;
          ++integer_states_;
        }
      }
      if (!integer_done) {
        const Configuration c = state(next_);
        for (const ExpandedAction& a : expand(c, id_of, false)) {
          record(robot_of(a.action.step), std::holds_alternative<LookCompute>(a.action.step),
                 sgn(a.action.residual) > 0, a.targets.data(), a.targets.size());
          if (goal && !reached && goal(c, a)) reached = true;
        }
      }
      admit_growth(graph_.action_begin, 1);
      admit_growth(graph_.explored, 1);
    } catch (const LimitReached& e) {
      rollback(mark);
      stop = e.reason();
      break;
    } catch (const std::bad_alloc&) {
      // An allocation that no prediction caught: the memory limit all the
      // same, with the state rolled back (which frees its scratch).
      rollback(mark);
      stop = StopReason::memory_limit;
      break;
    }
    graph_.action_begin.push_back(graph_.actions.size());
    graph_.explored.push_back(true);
    ++stats_.expanded;
    ++next_;
    if (reached) { stop = StopReason::goal; break; }
  }
  monitor_ = nullptr;
  stats_.seconds = seconds_before_ + std::chrono::duration<double>(Clock::now() - t0).count();
  seconds_before_ = stats_.seconds;
  // The analysis after the search gets the memory the reserve kept for it.
  monitor->set_reserve(0);
  finish(stop);
}

void Explorer::finish(StopReason stop) {
  // States never expanded keep an empty action range.
  pad_graph();
  if (stop == StopReason::complete && store_full_) stop = StopReason::max_states;
  stats_.stop = stop;
  finished_ = stop != StopReason::time_limit && stop != StopReason::memory_limit && stop != StopReason::interrupted;
  stats_.states = store_.size();
  stats_.actions = graph_.actions.size();
  stats_.store_bytes = store_.memory_bytes();
  stats_.peak_rss_bytes = peak_resident_bytes();
}

namespace {

constexpr std::uint64_t kExplorerSection = 0x4558504c4f524552ULL;  // "EXPLORER"

[[noreturn]] void inconsistent(const std::string& what) {
  throw InputError("--resume: the checkpoint is inconsistent (" + what + ")");
}

}  // namespace

void Explorer::save(CheckpointWriter& out) const {
  // The unpadded graph: states [0, expanded) are expanded, in id order.
  const std::size_t expanded = stats_.expanded;
  out.u64(kExplorerSection);
  out.u64(robots_);
  out.u64(finished_ ? 1 : 0);
  out.u64(static_cast<std::uint64_t>(stats_.stop));
  out.u64(next_);
  out.u64(store_full_ ? 1 : 0);
  out.u64(next_probe_);
  out.f64(stats_.seconds);
  out.u64(expanded);
  out.u64(stats_.transitions);
  out.u64(stats_.dropped);
  out.u64(stats_.truncated_actions);
  out.u64(stats_.max_depth_reached);
  out.u64(integer_states_);
  out.u64(exact_fallbacks_);
  store_.save(out);
  out.raw_vector(depth_);
  out.bits(graph_.collision);
  out.u64(expanded + 1);
  out.raw(graph_.action_begin.data(), (expanded + 1) * sizeof(std::uint64_t));
  std::vector<std::uint32_t> packed;
  packed.reserve(std::min<std::size_t>(graph_.actions.size(), 1 << 16));
  out.u64(graph_.actions.size());
  // Actions packed in 32 bits each (robot, compute, escape), in chunks.
  for (std::size_t i = 0; i < graph_.actions.size();) {
    packed.clear();
    for (; i < graph_.actions.size() && packed.size() < (1u << 16); ++i) {
      const ActionInfo& a = graph_.actions[i];
      packed.push_back(a.robot | (static_cast<std::uint32_t>(a.compute) << 16) | (static_cast<std::uint32_t>(a.escape) << 17));
    }
    out.raw(packed.data(), packed.size() * sizeof(std::uint32_t));
  }
  out.raw_vector(graph_.target_begin);
  out.raw_vector(graph_.targets);
}

void Explorer::restore(CheckpointReader& in, const Configuration& start) {
  start_from(start);
  if (in.u64() != kExplorerSection) inconsistent("no exploration where one was expected");
  if (in.u64() != robots_) inconsistent("another number of robots");
  finished_ = in.u64() != 0;
  const std::uint64_t stop = in.u64();
  if (stop > static_cast<std::uint64_t>(StopReason::goal)) inconsistent("stop reason");
  next_ = static_cast<StateId>(in.u64());
  store_full_ = in.u64() != 0;
  next_probe_ = in.u64();
  const double seconds = in.f64();
  const std::size_t expanded = in.u64();
  stats_.transitions = in.u64();
  stats_.dropped = in.u64();
  stats_.truncated_actions = in.u64();
  stats_.max_depth_reached = in.u64();
  integer_states_ = in.u64();
  exact_fallbacks_ = in.u64();
  const std::string first(store_.encoding(0));
  store_.load(in);
  const std::size_t n = store_.size();
  if (n == 0 || store_.encoding(0) != first) inconsistent("another start configuration");
  depth_ = in.raw_vector<std::uint32_t>(n);
  graph_.collision = in.bits(n);
  graph_.action_begin = in.raw_vector<std::uint64_t>(n + 1);
  const std::size_t actions = in.u64();
  graph_.actions.clear();
  graph_.actions.reserve(actions);
  for (std::size_t i = 0; i < actions;) {
    const std::size_t chunk = std::min<std::size_t>(actions - i, 1u << 16);
    const std::vector<std::uint32_t> packed = in.raw_block<std::uint32_t>(chunk);
    for (std::uint32_t v : packed) {
      if ((v >> 18) != 0 || (v & 0xffff) >= robots_) inconsistent("action");
      graph_.actions.push_back(ActionInfo{static_cast<std::uint16_t>(v & 0xffff), ((v >> 16) & 1) != 0, ((v >> 17) & 1) != 0});
    }
    i += chunk;
  }
  graph_.target_begin = in.raw_vector<std::uint64_t>(actions + 1);
  graph_.targets = in.raw_vector<std::uint32_t>(std::numeric_limits<std::size_t>::max() / 8);
  // The invariants every later step relies on, so that nothing past this
  // point can read out of bounds.
  if (depth_.size() != n || graph_.collision.size() != n) inconsistent("per-state arrays");
  if (expanded > n || next_ != expanded || graph_.action_begin.size() != expanded + 1) inconsistent("cursor");
  if (graph_.action_begin.front() != 0 || graph_.action_begin.back() != actions) inconsistent("action ranges");
  for (std::size_t i = 0; i < expanded; ++i) {
    if (graph_.action_begin[i] > graph_.action_begin[i + 1]) inconsistent("action ranges");
  }
  if (graph_.target_begin.size() != actions + 1 || graph_.target_begin.front() != 0 ||
      graph_.target_begin.back() != graph_.targets.size()) {
    inconsistent("target ranges");
  }
  for (std::size_t i = 0; i < actions; ++i) {
    if (graph_.target_begin[i] > graph_.target_begin[i + 1]) inconsistent("target ranges");
  }
  for (StateId t : graph_.targets) if (t >= n) inconsistent("target");
  for (std::size_t i = 1; i < n; ++i) {
    if (depth_[i] < depth_[i - 1]) inconsistent("depths");
  }
  if (n > limits_.max_states) inconsistent("more states than --max-states");
  graph_.explored.assign(expanded, true);
  stats_.expanded = expanded;
  stats_.seconds = seconds;
  seconds_before_ = seconds;
  if (finished_) {
    finish(static_cast<StopReason>(stop));
  } else {
    stats_.stop = static_cast<StopReason>(stop);
    stats_.states = n;
    stats_.actions = actions;
  }
}

}  // namespace ascat
