#include "engine/explore/explorer.hpp"

#include "engine/analysis/end_components.hpp"
#include "engine/io/checkpoint.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <chrono>
#include <new>
#include <type_traits>

namespace ascat {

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

template <class V>
void Explorer::reserve_growth(V& v, std::size_t needed) {
  if (needed <= v.capacity()) return;
  admit_growth(v, needed - v.size());
  v.reserve(std::max(2 * v.capacity(), needed));
}

std::uint32_t Explorer::value_id(const Rational& v) {
  // Few distinct values exist (the probabilities of a few views, their
  // sums, the coins of a few distributions), so the table and its map stay
  // small; an id fits in 32 bits by far.
  // Looked up before inserting: emplace() would copy the rational first.
  if (const auto it = value_ids_.find(v); it != value_ids_.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(graph_.values.size());
  value_ids_.emplace(v, id);
  graph_.values.push_back(v);
  return id;
}

void Explorer::index_values() {
  value_ids_.clear();
  for (std::size_t i = 0; i < graph_.values.size(); ++i) value_ids_.emplace(graph_.values[i], static_cast<std::uint32_t>(i));
}

namespace {

std::uint64_t pack_permutation(const std::uint16_t* p, std::size_t n) {
  std::uint64_t code = 0;
  for (std::size_t i = 0; i < n; ++i) code |= static_cast<std::uint64_t>(p[i]) << (4 * i);
  return code;
}

}  // namespace

std::uint32_t Explorer::permutation_id(const std::uint16_t* p) {
  const auto it = permutation_ids_.find(pack_permutation(p, robots_));
  if (it != permutation_ids_.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(graph_.permutations.size() / robots_);
  permutation_ids_.emplace(pack_permutation(p, robots_), id);
  graph_.permutations.insert(graph_.permutations.end(), p, p + robots_);
  return id;
}

void Explorer::index_permutations() {
  permutation_ids_.clear();
  for (std::size_t i = 0; robots_ > 0 && i < graph_.permutations.size() / robots_; ++i) {
    permutation_ids_.emplace(pack_permutation(graph_.permutations.data() + i * robots_, robots_),
                             static_cast<std::uint32_t>(i));
  }
}

void Explorer::record(const ActionRecord& a) {
  admit_growth(graph_.targets, a.count);
  admit_growth(graph_.target_probability, a.count);
  admit_growth(graph_.actions, 1);
  admit_growth(graph_.action_escape, 1);
  admit_growth(graph_.action_coins, 1);
  admit_growth(graph_.target_begin, 1);
  if (graph_.robot_symmetry) admit_growth(graph_.target_permutation, a.count);
  ActionInfo info;
  info.robot = static_cast<std::uint16_t>(a.robot);
  info.compute = a.compute;
  info.escape = a.truncated;
  // The escaping mass is exact: the residual of the distribution plus the
  // probability of every dropped successor, so that the analyses can bound
  // what the explored game does not know.
  // Nearly every action escapes nothing: its escape is values[0] without
  // any rational arithmetic.
  std::optional<Rational> escape;
  if (a.truncated) escape = *a.residual;
  for (std::size_t i = 0; i < a.count; ++i) {
    if (a.targets[i]) {
      graph_.targets.push_back(*a.targets[i]);
      graph_.target_probability.push_back(value_id(*a.probabilities[i]));
      if (graph_.robot_symmetry) graph_.target_permutation.push_back(permutation_id(a.positions + i * robots_));
    } else {
      info.escape = true;
      if (!escape) escape = Rational(0);
      *escape += *a.probabilities[i];
      ++stats_.dropped;
    }
  }
  graph_.actions.push_back(info);
  graph_.action_escape.push_back(escape ? value_id(*escape) : 0);
  graph_.action_coins.push_back(value_id(a.coins != nullptr ? *a.coins : Rational(0)));
  graph_.target_begin.push_back(graph_.targets.size());
  stats_.transitions += a.count;
  if (a.truncated) ++stats_.truncated_actions;
}

std::vector<ExpandedAction> Explorer::expand_stored(StateId id) const {
  Workspace w;
  return generator_.expand_exact(state(id), [this](const std::string& e) { return store_.find(e); }, true, w);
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
  index_values();
  const bool symmetric = generator_.symmetry() == RobotSymmetry::robots;
  if (symmetric && robots_ > kMaxSymmetricRobots) {
    throw InputError("--symmetry robots supports at most " + std::to_string(kMaxSymmetricRobots) + " robots");
  }
  graph_.robot_symmetry = symmetric;
  if (symmetric) {
    for (std::size_t k = 0; k < robots_; ++k) graph_.permutations.push_back(static_cast<std::uint16_t>(k));
  }
  index_permutations();
  store_ = StateStore{};
  stats_ = ExplorationStats{};
  depth_.clear();
  cursor_ = 0;
  store_full_ = false;
  next_probe_ = 1024;
  seconds_before_ = 0;
  finished_ = false;
  work_.integer_states = 0;
  work_.exact_fallbacks = 0;
  std::string enc;
  if (symmetric) {
    const SymmetricCanonical s0 = symmetric_canonical_form(start, generator_.quotient());
    start_map_ = s0.map;
    start_position_ = s0.position;
    encode_configuration(s0.configuration, enc);
  } else {
    const Canonical s0 = canonical_form(start, generator_.quotient());
    start_map_ = s0.map;
    start_position_.resize(robots_);
    for (std::size_t k = 0; k < robots_; ++k) start_position_[k] = static_cast<std::uint16_t>(k);
    encode_configuration(s0.configuration, enc);
  }
  store_.insert(enc);
  depth_.push_back(0);
  graph_.collision.push_back(has_collision(start));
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

std::optional<StateId> Explorer::id_of(const std::string& enc) {
  monitor_->poll();
  if (auto id = store_.find(enc)) return id;
  if (store_.size() >= limits_.max_states) {
    store_full_ = true;
    return std::nullopt;
  }
  if (const std::size_t grow = store_.insert_growth(enc.size())) monitor_->admit(grow);
  admit_growth(depth_, 1);
  admit_growth(graph_.collision, 1);
  // finish() pads the graph to the store's size; the room for that is
  // taken now, while an allocation failure is still a state's (rolled
  // back as the memory limit), so that padding a search the memory limit
  // stopped never allocates.
  reserve_growth(graph_.explored, store_.size() + 1);
  reserve_growth(graph_.action_begin, store_.size() + 2);
  const StateId id = store_.insert(enc).first;
  depth_.push_back(depth_[cursor_] + 1);
  // Collisions are read from the integers when the encoding has them (it
  // nearly always has), without building GMP rationals.
  if (decode_integer_configuration(enc, robots_, decoded_)) {
    bool shared = false;
    for (std::size_t i = 0; i < robots_ && !shared; ++i) {
      for (std::size_t j = i + 1; j < robots_ && !shared; ++j) shared = decoded_.points[2 * i] == decoded_.points[2 * j];
    }
    graph_.collision.push_back(shared);
  } else {
    graph_.collision.push_back(has_collision(decode_configuration(enc, robots_)));
  }
  return id;
}

Explorer::Mark Explorer::mark() const {
  return {store_.size(), graph_.actions.size(), graph_.targets.size(), graph_.values.size(), stats_.transitions, stats_.dropped,
          stats_.truncated_actions, stats_.max_depth_reached, work_.integer_states, work_.exact_fallbacks,
          graph_.permutations.size(), store_full_};
}

void Explorer::rollback(const Mark& m) {
  store_.truncate(m.states);
  depth_.resize(m.states);
  graph_.collision.resize(m.states);
  graph_.actions.resize(m.actions);
  graph_.target_begin.resize(m.actions + 1);
  graph_.targets.resize(m.targets);
  graph_.target_probability.resize(m.targets);
  if (graph_.robot_symmetry) graph_.target_permutation.resize(m.targets);
  // Permutations first met in the rolled-back state leave the table, as
  // the values do.
  if (graph_.permutations.size() > m.permutations) {
    graph_.permutations.resize(m.permutations);
    index_permutations();
  }
  graph_.action_escape.resize(m.actions);
  graph_.action_coins.resize(m.actions);
  // Values first met in the rolled-back state leave the table too: a
  // resumed search meets them again in the same order, as an uninterrupted
  // one does.
  for (std::size_t i = m.values; i < graph_.values.size(); ++i) value_ids_.erase(graph_.values[i]);
  graph_.values.resize(m.values);
  stats_.transitions = m.transitions;
  stats_.dropped = m.dropped;
  stats_.truncated_actions = m.truncated;
  stats_.max_depth_reached = m.max_depth;
  work_.integer_states = m.integer_states;
  work_.exact_fallbacks = m.fallbacks;
  store_full_ = m.store_full;
  work_.release();
}

std::optional<StopReason> Explorer::expand_next(const Goal& goal) {
  const Mark before = mark();
  bool reached = false;
  try {
    // Limits are polled inside the expansion too (a state of a thousand
    // robots, or a distribution of 10^8 outcomes, takes minutes); one
    // reached there rolls back what this state added, so that the graph
    // only ever holds wholly expanded states.
    monitor_->poll();
    stats_.max_depth_reached = std::max<std::size_t>(stats_.max_depth_reached, depth_[cursor_]);
    const Configuration* parent = nullptr;
    Configuration exact_parent;
    generator_.expand(store_.encoding(cursor_), robots_, [this](const std::string& e) { return id_of(e); },
                      static_cast<bool>(goal), work_, [&](const ActionRecord& a) {
                        record(a);
                        if (!goal || reached || a.exact == nullptr) return;
                        if (parent == nullptr) {
                          exact_parent = state(cursor_);
                          parent = &exact_parent;
                        }
                        reached = goal(*parent, *a.exact);
                      });
    admit_growth(graph_.action_begin, 1);
    admit_growth(graph_.explored, 1);
  } catch (const LimitReached& e) {
    rollback(before);
    return e.reason();
  } catch (const std::bad_alloc&) {
    // An allocation that no prediction caught: the memory limit all the
    // same, with the state rolled back (which frees its scratch).
    rollback(before);
    return StopReason::memory_limit;
  }
  graph_.action_begin.push_back(graph_.actions.size());
  graph_.explored.push_back(true);
  ++stats_.expanded;
  ++cursor_;
  if (reached) return StopReason::goal;
  return std::nullopt;
}

std::optional<StopReason> Explorer::run_probe(const Probe& probe) {
  // The probe of the partial graph comes first, for the states expanded so
  // far: a probe stopped by a limit is then run again by a resumed search,
  // which keeps the schedule -- and the result -- of an uninterrupted one.
  const std::size_t expanded = graph_.explored.size();
  const std::size_t reserve = monitor_->reserve();
  bool done = false;
  std::optional<StopReason> limit;
  try {
    // The probe's analysis is what the reserve kept room for.  The padding
    // allocates too (it grows two vectors to the store's size), so a
    // failure there is the memory limit as well, and is undone below like
    // the probe's.
    monitor_->set_reserve(0);
    pad_graph();
    done = probe(graph_);
  } catch (const LimitReached& e) {
    limit = e.reason();
  } catch (const std::bad_alloc&) {
    limit = StopReason::memory_limit;
  }
  monitor_->set_reserve(reserve);
  graph_.explored.resize(expanded);
  graph_.action_begin.resize(expanded + 1);
  if (limit) return limit;
  next_probe_ *= 2;
  if (done) return StopReason::goal;
  return std::nullopt;
}

void Explorer::between_states(double seconds_now) {
  if (checkpoint_hook_ && monitor_->checkpoint_due()) {
    // Between two states: what the hook saves is a search that a resume
    // continues exactly.
    stats_.seconds = seconds_before_ + seconds_now;
    checkpoint_hook_(*this);
    if (monitor_->checkpoint_due()) monitor_->checkpoint_written();
  }
  if ((cursor_ & 63) != 0) return;
  if (progress_.show) {
    monitor_->progress({seconds_before_ + seconds_now, store_.size(), store_.size() - cursor_, stats_.transitions});
  }
  // Room for the analysis of the graph as it grows (the monitor's memory
  // check and every admission keep it free).
  if ((cursor_ & 1023) == 0) monitor_->set_reserve(analysis_reserve());
}

void Explorer::run(const Goal& goal, const Probe& probe) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::optional<Monitor> own;
  monitor_ = progress_.monitor;
  if (monitor_ == nullptr) {
    MonitorOptions mo;
    mo.time_limit = limits_.time_limit;
    mo.memory_limit_bytes = limits_.memory_limit_mb << 20;
    mo.interrupt = progress_.interrupt;
    monitor_ = &own.emplace(mo);
  }
  // Everything below polls the monitor -- the generators, the algorithms'
  // distributions, the probe's analysis -- and a limit becomes the
  // search's stop.
  const StopScope scope(monitor_);
  monitor_->progress_start(stats_.transitions);
  std::optional<StopReason> stop;
  while (!stop) {
    if (probe && stats_.expanded == next_probe_ && (stop = run_probe(probe))) break;
    if (cursor_ >= store_.size()) break;
    between_states(seconds());
    if (store_full_) {
      // The store is full: expanding the frontier would only generate
      // successors that are dropped, at full cost.  Stop here and leave the
      // frontier unexplored.
      stop = StopReason::max_states;
    } else if (depth_[cursor_] >= limits_.max_depth) {
      // Breadth-first: every later state is at least as deep.
      stop = StopReason::max_depth;
    } else {
      stop = expand_next(goal);
    }
  }
  // The analysis after the search gets the memory the reserve kept for
  // it, and what the scratch held.
  monitor_->set_reserve(0);
  work_.release();
  monitor_ = nullptr;
  stats_.seconds = seconds_before_ + seconds();
  seconds_before_ = stats_.seconds;
  finish(stop.value_or(StopReason::complete));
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
  out.u64(cursor_);
  out.u64(store_full_ ? 1 : 0);
  out.u64(next_probe_);
  out.f64(stats_.seconds);
  out.u64(expanded);
  out.u64(stats_.transitions);
  out.u64(stats_.dropped);
  out.u64(stats_.truncated_actions);
  out.u64(stats_.max_depth_reached);
  out.u64(work_.integer_states);
  out.u64(work_.exact_fallbacks);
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
  out.raw_vector(graph_.target_probability);
  out.raw_vector(graph_.action_escape);
  out.raw_vector(graph_.action_coins);
  out.raw_vector(graph_.target_permutation);
  out.raw_vector(graph_.permutations);
  // The exact values as text (format_rational), one string each.
  out.u64(graph_.values.size());
  for (const Rational& v : graph_.values) out.str(format_rational(v));
}

void Explorer::restore(CheckpointReader& in, const Configuration& start) {
  start_from(start);
  if (in.u64() != kExplorerSection) inconsistent("no exploration where one was expected");
  if (in.u64() != robots_) inconsistent("another number of robots");
  finished_ = in.u64() != 0;
  const std::uint64_t stop = in.u64();
  if (stop > static_cast<std::uint64_t>(StopReason::goal)) inconsistent("stop reason");
  cursor_ = static_cast<StateId>(in.u64());
  store_full_ = in.u64() != 0;
  next_probe_ = in.u64();
  const double seconds = in.f64();
  const std::size_t expanded = in.u64();
  stats_.transitions = in.u64();
  stats_.dropped = in.u64();
  stats_.truncated_actions = in.u64();
  stats_.max_depth_reached = in.u64();
  work_.integer_states = in.u64();
  work_.exact_fallbacks = in.u64();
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
  graph_.target_probability = in.raw_vector<std::uint32_t>(graph_.targets.size());
  graph_.action_escape = in.raw_vector<std::uint32_t>(actions);
  graph_.action_coins = in.raw_vector<std::uint32_t>(actions);
  graph_.target_permutation = in.raw_vector<std::uint32_t>(graph_.targets.size());
  graph_.permutations = in.raw_vector<std::uint16_t>(std::numeric_limits<std::size_t>::max() / 4);
  if (graph_.robot_symmetry != (graph_.target_permutation.size() == graph_.targets.size() && !graph_.permutations.empty()) ||
      (!graph_.robot_symmetry && !graph_.target_permutation.empty()) || graph_.permutations.size() % robots_ != 0) {
    inconsistent("permutations");
  }
  for (std::uint32_t p : graph_.target_permutation) {
    if (p >= graph_.permutations.size() / robots_) inconsistent("permutations");
  }
  for (std::uint16_t v : graph_.permutations) if (v >= robots_) inconsistent("permutations");
  index_permutations();
  const std::size_t values = in.u64();
  if (values == 0 || values > graph_.targets.size() + 2 * actions + 1) inconsistent("values");
  graph_.values.clear();
  for (std::size_t i = 0; i < values; ++i) {
    try {
      graph_.values.push_back(parse_rational(in.str()));
    } catch (const InputError&) {
      inconsistent("values");
    }
  }
  if (graph_.values[0] != 0) inconsistent("values");
  index_values();
  if (value_ids_.size() != values) inconsistent("values");
  // The invariants every later step relies on, so that nothing past this
  // point can read out of bounds.
  if (depth_.size() != n || graph_.collision.size() != n) inconsistent("per-state arrays");
  if (expanded > n || cursor_ != expanded || graph_.action_begin.size() != expanded + 1) inconsistent("cursor");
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
  if (graph_.target_probability.size() != graph_.targets.size() || graph_.action_escape.size() != actions ||
      graph_.action_coins.size() != actions) {
    inconsistent("probabilities");
  }
  for (const auto* ids : {&graph_.target_probability, &graph_.action_escape, &graph_.action_coins}) {
    for (std::uint32_t v : *ids) if (v >= values) inconsistent("probabilities");
  }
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
