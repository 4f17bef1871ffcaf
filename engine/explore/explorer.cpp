#include "engine/explore/explorer.hpp"

#include "engine/analysis/end_components.hpp"
#include "engine/io/checkpoint.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <limits>
#include <new>
#include <type_traits>

namespace ascat {

Explorer::Explorer(const SuccessorGenerator& g, Quotient q, ExplorationLimits l, ProgressOptions p, ArithmeticPath path,
                   RobotSymmetry symmetry, ParallelOptions par)
    : generator_(g, q, l.max_coord_bits, path, symmetry), limits_(l), progress_(p), parallel_(par) {
  parallel_.threads = std::max<std::size_t>(parallel_.threads, 1);
}

Explorer::~Explorer() = default;

namespace {

/// Vectors below this size grow by doubling; larger ones at once to the
/// size the search is projected to reach.  Small, since the projection is
/// address space only: the doublings below it copy little, while each one
/// above it copied megabytes -- in a parallel search on the thread that
/// the others wait for before their next batch (docs/performance.md,
/// "Parallel search").
constexpr std::size_t kLargeVector = std::size_t{1} << 20;

template <class V>
std::size_t bytes_of(std::size_t elements) {
  if constexpr (std::is_same_v<typename V::value_type, bool>) {
    return elements / 8 + 1;
  } else {
    return elements * sizeof(typename V::value_type);
  }
}

}  // namespace

template <class V>
void Explorer::admit_growth(V& v, std::size_t extra, bool per_state) {
  // The check inline, the growth out of line: the commit of a parallel
  // batch checks several vectors per state, and they rarely grow.
  if (v.size() + extra > v.capacity()) grow_vector(v, extra, per_state);
}

template <class V>
void Explorer::grow_vector(V& v, std::size_t extra, bool per_state) {
  // A vector that must grow doubles: the new block is what the process
  // will need more (the old one is already resident, and freed after the
  // copy), so that is what the monitor is asked for, before the
  // reallocation rather than after it.
  const std::size_t grown = std::max(2 * v.capacity(), v.size() + extra);
  if (monitor_ != nullptr) monitor_->admit(bytes_of<V>(grown));
  // A large vector is given the capacity the search is projected to need
  // at the end (from --max-states and the elements per state so far, with
  // a quarter more), when that is more than a doubling.  The part not yet
  // written is address space only (the allocator maps a large block page
  // by page as it is touched), so this costs no resident memory, and it
  // spares the later doublings, each of which holds the old and the new
  // block at once while it copies -- at 10^7 states, hundreds of MiB at a
  // time.  The growth within that capacity is seen by the monitor's
  // watchdog, as every other allocation is.  When the address space is
  // refused, the vector doubles.
  if (bytes_of<V>(grown) >= kLargeVector) {
    const std::size_t states = std::max<std::size_t>(1, per_state ? store_.size() : stats_.expanded);
    const std::size_t cap = std::min<std::size_t>(limits_.max_states, kMaxGraphOffset);
    const double per = static_cast<double>(v.size() + extra) / static_cast<double>(states);
    const double projected = std::min(per * 1.25 * static_cast<double>(cap) + 1024, static_cast<double>(kMaxGraphOffset) + 2);
    if (projected > static_cast<double>(grown)) {
      try {
        v.reserve(static_cast<std::size_t>(projected));
        return;
      } catch (const std::bad_alloc&) {
      }
    }
  }
  v.reserve(grown);
}

template <class V>
void Explorer::reserve_growth(V& v, std::size_t needed, bool per_state) {
  if (needed <= v.capacity()) return;
  admit_growth(v, needed - v.size(), per_state);
}

std::size_t Explorer::depth_of(StateId id) const {
  return static_cast<std::size_t>(std::upper_bound(level_begin_.begin(), level_begin_.end(), id) - level_begin_.begin()) - 1;
}

void Explorer::add_depth(StateId id) {
  // The new state is one deeper than the cursor; it starts that depth when
  // it is the first state there.
  if (depth_of(cursor_) + 1 == level_begin_.size()) level_begin_.push_back(id);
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

std::uint32_t Explorer::pair_id(ActionValues v) {
  // As few as the values: most actions escape nothing and a game has few
  // distinct expected coins.
  if (const auto it = pair_ids_.find(v); it != pair_ids_.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(graph_.value_pairs.size());
  pair_ids_.emplace(v, id);
  graph_.value_pairs.push_back(v);
  return id;
}

void Explorer::index_values() {
  value_ids_.clear();
  value_cache_.clear();
  for (std::size_t i = 0; i < graph_.values.size(); ++i) value_ids_.emplace(graph_.values[i], static_cast<std::uint32_t>(i));
  pair_ids_.clear();
  for (std::size_t i = 0; i < graph_.value_pairs.size(); ++i) pair_ids_.emplace(graph_.value_pairs[i], static_cast<std::uint32_t>(i));
}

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

void Explorer::admit_actions(std::size_t actions, std::size_t targets) {
  // The graph's offsets are 32-bit: a state that would pass that many
  // actions or targets is rolled back and the search stops as at
  // --max-states (a stop like any limit's, never a wrapped offset).  The
  // commit of a parallel batch admits a state's actions at once: one of
  // them passes the limit exactly when all of them together do.
  if (graph_.targets.size() + targets > kMaxGraphOffset || graph_.actions.size() + actions >= kMaxGraphOffset) {
    throw LimitReached(StopReason::max_states);
  }
  admit_growth(graph_.targets, targets);
  admit_growth(graph_.target_probability, targets);
  admit_growth(graph_.actions, actions);
  admit_growth(graph_.action_values, actions);
  admit_growth(graph_.target_begin, actions);
  if (graph_.robot_symmetry) admit_growth(graph_.target_permutation, targets);
}

void Explorer::record(const ActionRecord& a) {
  admit_actions(1, a.count);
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
      graph_.target_probability.push_back(
          a.value_table != 0 ? value_cache_.get(a.value_table, a.probability_ids[i], [&] { return value_id(*a.probabilities[i]); })
                             : value_id(*a.probabilities[i]));
      if (graph_.robot_symmetry) graph_.target_permutation.push_back(permutation_id(a.positions + i * robots_));
    } else {
      info.escape = true;
      if (!escape) escape = Rational(0);
      *escape += *a.probabilities[i];
      ++stats_.dropped;
    }
  }
  graph_.actions.push_back(info);
  const std::uint32_t escape_id = escape ? value_id(*escape) : 0;
  const std::uint32_t coins_id =
      a.value_table != 0 ? value_cache_.get(a.value_table, a.coins_id, [&] { return value_id(*a.coins); })
                         : value_id(a.coins != nullptr ? *a.coins : Rational(0));
  graph_.action_values.push_back(pair_id({escape_id, coins_id}));
  graph_.target_begin.push_back(static_cast<GraphOffset>(graph_.targets.size()));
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
    graph_.action_begin.push_back(static_cast<GraphOffset>(graph_.actions.size()));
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
  level_begin_.assign(1, 0);
  cursor_ = 0;
  store_full_ = false;
  next_probe_ = 1024;
  seconds_before_ = 0;
  finished_ = false;
  work_.integer_states = 0;
  work_.exact_fallbacks = 0;
  pool_.reset();
  next_progress_ = next_reserve_ = 0;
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
  const std::size_t padding = (states - std::min<std::size_t>(states, stats_.expanded)) * sizeof(GraphOffset);
  return padding + end_components_bytes(states, actions);
}

std::optional<StateId> Explorer::id_of(const std::string& enc) {
  monitor_->poll();
  // A new encoding is inserted from where its lookup ended, neither
  // hashed nor compared again.
  StateStore::Hint hint;
  if (auto id = store_.find(StateStore::Key(enc), &hint)) return id;
  if (store_.size() >= limits_.max_states) {
    store_full_ = true;
    return std::nullopt;
  }
  return insert_state(enc, encoded_collision(enc, robots_, decoded_), &hint);
}

void Explorer::project_store(std::size_t states, std::size_t bytes) {
  // As admit_growth() does for the graph's vectors: once the store's arena
  // is large, it and the offsets are given the capacity the search is
  // projected to need (from --max-states and the bytes per state so far,
  // with a quarter more), so that they are never copied again -- a copy
  // that the commit of a parallel batch would make while the other
  // threads wait.  The part not written is address space only.  When the
  // address space is refused, they double as before.
  const std::size_t n = store_.size();
  if (n == 0 || store_.encoding_bytes() + bytes < kLargeVector) return;
  if (store_.has_space(states, bytes)) return;
  const double cap = static_cast<double>(std::min<std::size_t>(limits_.max_states, kMaxGraphOffset));
  const double per = static_cast<double>(store_.encoding_bytes() + bytes) / static_cast<double>(n + states);
  const double more_states = std::max(0.0, cap * 1.25 + 1024 - static_cast<double>(n));
  store_.reserve_space(static_cast<std::size_t>(more_states), static_cast<std::size_t>(per * more_states));
}

StateId Explorer::insert_state(std::string_view enc, bool collision, const StateStore::Hint* hint) {
  project_store(1, enc.size());
  if (const std::size_t grow = store_.insert_growth(enc.size())) monitor_->admit(grow);
  admit_growth(level_begin_, 1);
  admit_growth(graph_.collision, 1, true);
  // finish() pads the graph to the store's size; the room for that is
  // taken now, while an allocation failure is still a state's (rolled
  // back as the memory limit), so that padding a search the memory limit
  // stopped never allocates.
  reserve_growth(graph_.explored, store_.size() + 1);
  reserve_growth(graph_.action_begin, store_.size() + 2);
  const auto [id, inserted] = hint != nullptr ? store_.insert(enc, *hint) : store_.insert(enc);
  if (inserted) {
    add_depth(id);
    graph_.collision.push_back(collision);
  }
  return id;
}

Explorer::Mark Explorer::mark() const {
  return {store_.size(), graph_.actions.size(), graph_.targets.size(), graph_.values.size(), graph_.value_pairs.size(),
          stats_.transitions, stats_.dropped,
          stats_.truncated_actions, stats_.max_depth_reached, work_.integer_states, work_.exact_fallbacks,
          graph_.permutations.size(), store_full_};
}

void Explorer::rollback(const Mark& m) {
  // The workers of a batch in flight read the store that this shrinks.
  cancel_batch();
  store_.truncate(m.states);
  while (level_begin_.back() >= m.states) level_begin_.pop_back();
  graph_.collision.resize(m.states);
  graph_.actions.resize(m.actions);
  graph_.target_begin.resize(m.actions + 1);
  graph_.targets.resize(m.targets);
  graph_.target_probability.resize(m.targets);
  graph_.action_values.resize(m.actions);
  for (std::size_t i = m.pairs; i < graph_.value_pairs.size(); ++i) pair_ids_.erase(graph_.value_pairs[i]);
  graph_.value_pairs.resize(m.pairs);
  if (graph_.robot_symmetry) graph_.target_permutation.resize(m.targets);
  // Permutations first met in the rolled-back state leave the table, as
  // the values do.
  if (graph_.permutations.size() > m.permutations) {
    graph_.permutations.resize(m.permutations);
    index_permutations();
  }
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
  // The maps to the graph's values may name values just removed.
  value_cache_.clear();
  if (pool_) pool_->forget_value_ids();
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
    stats_.max_depth_reached = std::max<std::size_t>(stats_.max_depth_reached, depth_of(cursor_));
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
    admit_growth(graph_.action_begin, 1, true);
    admit_growth(graph_.explored, 1, true);
  } catch (const LimitReached& e) {
    rollback(before);
    return e.reason();
  } catch (const AlgorithmFailure& e) {
    // A user's rule that cannot answer stops the search at this state, as a
    // limit would: what was explored before it stays a labelled result.
    rollback(before);
    stats_.failure = e.what();
    return StopReason::algorithm_failed;
  } catch (const std::bad_alloc&) {
    // An allocation that no prediction caught: the memory limit all the
    // same, with the state rolled back (which frees its scratch).
    rollback(before);
    return StopReason::memory_limit;
  }
  graph_.action_begin.push_back(static_cast<GraphOffset>(graph_.actions.size()));
  graph_.explored.push_back(true);
  ++stats_.expanded;
  ++cursor_;
  if (reached) return StopReason::goal;
  return std::nullopt;
}

StateId Explorer::batch_end(StateId first, const Probe& probe, std::size_t at_least) const {
  // The batch: stored states only (the workers read them while the store
  // grows), ending at the next probe (which must see exactly the states a
  // one-thread search has expanded then) and before the first state at the
  // depth limit (depths never decrease along the ids; a depth not reached
  // by any stored state yet starts after them all).  A frontier smaller
  // than two batches is cut in half, so that a batch of stored states is
  // left to expand while this one is committed: a batch that took the
  // whole frontier would leave the other threads idle during its commit,
  // since the states after it are the ones its commit stores.
  const std::size_t per_batch = std::max(parallel_.batch_per_thread * parallel_.threads, at_least);
  const std::size_t stored = store_.size() - std::min<std::size_t>(store_.size(), first);
  StateId last = static_cast<StateId>(first + std::min(per_batch, (stored + 1) / 2));
  if (probe) last = static_cast<StateId>(std::min<std::size_t>(last, std::max<std::size_t>(next_probe_, first + 1)));
  if (limits_.max_depth < level_begin_.size()) last = std::min(last, level_begin_[limits_.max_depth]);
  last = std::min(last, fill_cap());
  return std::max(last, first);
}

StateId Explorer::fill_cap() const {
  // A one-thread search under --max-states stops at the state whose
  // successors fill the store; the states after it are never expanded, and
  // at the end of a search they are the deepest, often the costliest ones
  // (exact coordinates grow with the depth: the states of one batch past
  // the fill took an Algorithm 3 search of 20 000 states from 14 to 29
  // seconds of processor time).  Where the store fills cannot be told
  // before the commit, and the rate of new states per state moved from
  // 0.4 to 0.9 within one level of that search, so no rate predicts it.
  // What bounds it is that a state adds at most as many new states as it
  // has distinct successors, on average fewer than the search's
  // transitions per expanded state: a batch reaches only as far as those
  // transitions could take the room left.  Near the limit the batches
  // shrink geometrically (each uses a share of what is left), and only the
  // batch that does fill the store expands states past the fill point, no
  // more than the room over the transitions per state.  The cap is
  // measured from the cursor, so a batch started before the one at the
  // cursor is committed counts that one's states.
  const std::size_t size = store_.size();
  if (limits_.max_states <= size) return cursor_;
  const std::size_t room = limits_.max_states - size;
  if (stats_.transitions == 0) return std::numeric_limits<StateId>::max();
  // Both factors are below 2^31 (the parallel search runs below
  // ParallelExpander::kProvisional states), so the product fits.
  assert(room < ParallelExpander::kProvisional && stats_.expanded < ParallelExpander::kProvisional);
  const std::size_t reach = cursor_ + room * stats_.expanded / stats_.transitions;
  return static_cast<StateId>(std::min<std::size_t>(reach, std::numeric_limits<StateId>::max()));
}

std::optional<StopReason> Explorer::expand_batch(const Goal& goal, const Probe& probe) {
  const ParallelExpander::Goal* with_goal = goal ? &goal : nullptr;
  // The batch at the cursor is usually in flight already: it was started
  // while the one before it was committed.
  if (!pool_ || !pool_->in_flight() || pool_->flight_first() != cursor_) {
    cancel_batch();
    const StateId last = batch_end(cursor_, probe);
    // A small frontier (the first levels, a thin search) is not worth
    // waking the threads for.
    if (last - cursor_ < 8 * parallel_.threads || cursor_ < sequential_until_) return expand_next(goal);
    if (!pool_) pool_ = std::make_unique<ParallelExpander>(generator_, robots_, parallel_.threads);
    try {
      pool_->start(store_, cursor_, last, *monitor_, with_goal);
    } catch (const std::bad_alloc&) {
      // No room for the batch's records: this state is expanded on this
      // thread, as a one-thread search does it, and meets the memory limit
      // there if memory is that short.
      return expand_next(goal);
    }
  }
  try {
    if (const std::optional<StopReason> stop = pool_->finish()) return stop;
  } catch (const std::bad_alloc&) {
    // A worker's buffers are its own; nothing of the graph was touched.
    return StopReason::memory_limit;
  } catch (const AlgorithmFailure&) {
    // The algorithm failed on some state of the batch.  One thread then
    // expands the batch, so that the search stops at the first such state
    // in id order, with the graph of a one-thread search, and without
    // asking a slow rule again for every state before it.
    sequential_until_ = pool_->last();
    return expand_next(goal);
  }
  const StateId last = pool_->last();
  start_next_batch(last, probe, with_goal);
  prefetch_end_ = last;
  while (cursor_ < last) {
    bool fallback = false;
    if (auto stop = commit_state(goal, fallback)) return stop;
    if (fallback) break;
  }
  return std::nullopt;
}

void Explorer::start_next_batch(StateId first, const Probe& probe, const ParallelExpander::Goal* goal) {
  // The next batch is expanded while this one is committed, so that the
  // commit, which runs on one thread, is off the critical path.  Its
  // helpers read the states they expand from the store while the commit
  // adds to it; that is safe once the arena and the offsets have room for
  // everything the commit can add, so that they do not move.  A batch that
  // cannot be started (too small, after a failed one, or without room) is
  // simply started later, after the commit: the outcome is the same.
  const StateId last = batch_end(first, probe);
  if (last - first < 8 * parallel_.threads || first < sequential_until_) return;
  const auto [states, bytes] = pool_->created();
  const std::size_t room = std::min(states, limits_.max_states - std::min(limits_.max_states, store_.size()));
  project_store(room, bytes);
  if (!monitor_->fits(store_.reserve_growth(room, bytes))) return;
  if (!store_.reserve_space(room, bytes)) return;
  // The helpers never read the hash table, so a table that must grow is
  // grown here, on this thread, while they expand.  The growth and then
  // the commit run on this thread, so the batch is made long enough to
  // keep the others busy meanwhile: a growth rehashes every stored state
  // (tens of nanoseconds each), an expansion takes microseconds, so a
  // thirty-second of the store per thread is enough -- up to four batches'
  // worth, since the workers' buffers keep the capacity of the longest
  // batch (at 2 * 10^7 states a thirty-second held 0.9 GiB of buffers,
  // against a peak of 1.8 GiB for one thread; four batches cover the
  // growths of up to about 10^6 states).
  const bool grows = store_.table_grows(room);
  const std::size_t longer = std::min(store_.size() / 32, 4 * parallel_.batch_per_thread) * parallel_.threads;
  try {
    pool_->start(store_, first, grows ? batch_end(first, probe, longer) : last, *monitor_, goal);
  } catch (const std::bad_alloc&) {
    return;  // started after the commit, or expanded on this thread
  }
  if (!grows) return;
  try {
    store_.reserve_table(room);
  } catch (const std::bad_alloc&) {
    // The store is as it was; the commit grows the table itself then, as
    // memory allows.
  }
}

void Explorer::cancel_batch() {
  if (pool_) pool_->cancel();
}

std::optional<StopReason> Explorer::commit_state(const Goal& goal, bool& fallback) {
  const BatchState& st = pool_->state(cursor_);
  ParallelExpander::Buffers& wk = pool_->buffers(st.worker);
  const Mark before = mark();
  try {
    monitor_->poll();
    // The encodings this worker met first in this state, in the order it
    // met them: those still new get the next ids, in that order -- the
    // order in which a one-thread search inserts them, since a state's
    // successors are looked up in the same order by both and every state
    // before this one is committed already.
    // The store's table is far larger than the cache: the slots of a state
    // a few ahead are fetched now, so that its lookups find them there.
    if (cursor_ + kPrefetchAhead < prefetch_end_) {
      const BatchState& ahead = pool_->state(cursor_ + kPrefetchAhead);
      const ParallelExpander::Buffers& wa = pool_->buffers(ahead.worker);
      for (std::size_t i = ahead.created_begin; i < ahead.created_end; ++i) {
        store_.prefetch(wa.created.encoding(static_cast<StateId>(i)), wa.created_hint[i]);
      }
    }
    // Every state this one stores is one deeper than it.  The cursor's
    // depth is that of the state before it nearly always.
    if (commit_depth_ + 1 >= level_begin_.size() || cursor_ < level_begin_[commit_depth_] ||
        cursor_ >= level_begin_[commit_depth_ + 1]) {
      commit_depth_ = depth_of(cursor_);
    }
    const std::size_t depth = commit_depth_;
    const std::size_t created = st.created_end - st.created_begin;
    if (created > 0 && store_.size() + created <= limits_.max_states) {
      // The store has room for all of them: the memory of every insertion
      // is admitted at once, as a one-thread search admits it one by one (a
      // state that does not fit is rolled back either way).
      // The encodings are consecutive in the worker's arena.
      const std::string_view front = wk.created.encoding(static_cast<StateId>(st.created_begin));
      const std::string_view back = wk.created.encoding(static_cast<StateId>(st.created_end - 1));
      const std::size_t bytes = static_cast<std::size_t>(back.data() + back.size() - front.data());
      project_store(created, bytes);
      if (const std::size_t grow = store_.reserve_growth(created, bytes)) monitor_->admit(grow);
      admit_growth(level_begin_, 1);
      admit_growth(graph_.collision, created, true);
      reserve_growth(graph_.explored, store_.size() + created);
      reserve_growth(graph_.action_begin, store_.size() + created + 1);
      for (std::size_t i = st.created_begin; i < st.created_end; ++i) {
        // One probe of the store finds the encoding (stored before the
        // batch, when a helper expanded this state, or by a state before
        // this one in the batch) or stores it.
        const auto [id, inserted] = store_.insert(wk.created.encoding(static_cast<StateId>(i)), wk.created_hint[i]);
        wk.resolved[i] = id;
        if (!inserted) continue;
        if (depth + 1 == level_begin_.size()) level_begin_.push_back(id);
        graph_.collision.push_back(encoded_collision(wk.created.encoding(static_cast<StateId>(i)), robots_, decoded_));
      }
    } else {
      for (std::size_t i = st.created_begin; i < st.created_end; ++i) {
        const std::string_view enc = wk.created.encoding(static_cast<StateId>(i));
        if (store_.size() >= limits_.max_states) {
          if (const auto id = store_.find(enc)) {
            wk.resolved[i] = *id;
            continue;
          }
          // The store fills up inside this state: the one-thread search
          // drops its successors from there on (which changes the state's
          // actions), so the state is expanded again exactly as it does it.
          rollback(before);
          fallback = true;
          return expand_next(goal);
        }
        wk.resolved[i] = insert_state(enc, encoded_collision(enc, robots_, decoded_), &wk.created_hint[i]);
      }
    }
    stats_.max_depth_reached = std::max(stats_.max_depth_reached, depth);
    if (st.action_end > st.action_begin) commit_actions(wk, st);
    stats_.dropped += st.dropped;
    work_.integer_states += st.integer ? 1 : 0;
    work_.exact_fallbacks += st.fallbacks;
    admit_growth(graph_.action_begin, 1);
    admit_growth(graph_.explored, 1);
  } catch (const LimitReached& e) {
    rollback(before);
    return e.reason();
  } catch (const std::bad_alloc&) {
    rollback(before);
    return StopReason::memory_limit;
  }
  graph_.action_begin.push_back(graph_.actions.size());
  graph_.explored.push_back(true);
  ++stats_.expanded;
  ++cursor_;
  if (st.goal) return StopReason::goal;
  return std::nullopt;
}

std::uint32_t Explorer::global_value(ParallelExpander::Buffers& w, std::uint32_t local) {
  // Asked in the order record() asks value_id(), so the graph's table lists
  // the values in the order of a one-thread search.
  std::uint32_t& g = w.global_value[local];
  if (g == ParallelExpander::kNoValue) g = value_id(w.values[local]);
  return g;
}

std::uint32_t Explorer::global_permutation(ParallelExpander::Buffers& w, std::uint32_t local) {
  // As global_value(): asked in the order record() asks permutation_id().
  std::uint32_t& g = w.global_permutation[local];
  if (g == ParallelExpander::kNoValue) g = permutation_id(w.permutations.data() + std::size_t{local} * robots_);
  return g;
}

void Explorer::commit_actions(ParallelExpander::Buffers& w, const BatchState& st) {
  admit_actions(st.action_end - st.action_begin, st.target_end - st.target_begin);
  graph_.actions.insert(graph_.actions.end(), w.actions.begin() + static_cast<std::ptrdiff_t>(st.action_begin),
                        w.actions.begin() + static_cast<std::ptrdiff_t>(st.action_end));
  // The values, pairs and permutations are mapped in the order record()
  // meets them -- each action's targets, then its escape and coins -- so
  // that the graph's tables list them in the order of a one-thread search.
  // (Growing each array once per state and writing through pointers
  // executes no fewer instructions: a state has a few targets.)
  std::size_t t = st.target_begin;
  for (std::size_t a = st.action_begin; a < st.action_end; ++a) {
    for (const std::size_t end = w.action_ends[a]; t < end; ++t) {
      StateId id = w.targets[t];
      if ((id & ParallelExpander::kProvisional) != 0) id = w.resolved[id & ~ParallelExpander::kProvisional];
      graph_.targets.push_back(id);
      graph_.target_probability.push_back(global_value(w, w.target_values[t]));
      if (graph_.robot_symmetry) graph_.target_permutation.push_back(global_permutation(w, w.target_permutations[t]));
    }
    // A pair met before has its two values in the graph's table already, so
    // skipping them keeps the table's order that of one thread.
    std::uint32_t& pair = w.global_pair[w.action_pairs[a]];
    if (pair == ParallelExpander::kNoValue) {
      const ParallelExpander::Buffers::LocalPair& lp = w.pairs[w.action_pairs[a]];
      const std::uint32_t escape_id = lp.escape ? global_value(w, lp.escape_value) : 0;
      pair = pair_id({escape_id, global_value(w, lp.coins_value)});
    }
    graph_.action_values.push_back(pair);
    graph_.target_begin.push_back(static_cast<GraphOffset>(graph_.targets.size()));
  }
  stats_.transitions += st.outcomes;
  stats_.truncated_actions += st.truncated;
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
  // Every 64 states, or after each batch of a parallel search (which moves
  // the cursor by more).
  if (cursor_ < next_progress_) return;
  next_progress_ = cursor_ + 64;
  if (progress_.show) {
    monitor_->progress({seconds_before_ + seconds_now, store_.size(), store_.size() - cursor_, stats_.transitions});
  }
  // Room for the analysis of the graph as it grows (the monitor's memory
  // check and every admission keep it free).
  if (cursor_ >= next_reserve_) {
    next_reserve_ = cursor_ + 1024;
    monitor_->set_reserve(analysis_reserve());
  }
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
  // A batch in flight reads the store and the monitor: it ends with the
  // run, however the run ends (an exception included).
  struct CancelBatch {
    Explorer& e;
    ~CancelBatch() { e.cancel_batch(); }
  } const cancel_at_exit{*this};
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
    } else if (depth_of(cursor_) >= limits_.max_depth) {
      // Breadth-first: every later state is at least as deep.
      stop = StopReason::max_depth;
    } else if (parallel_.threads > 1 && limits_.max_states < ParallelExpander::kProvisional) {
      stop = expand_batch(goal, probe);
    } else {
      stop = expand_next(goal);
    }
  }
  // A batch started for later is not needed any more.
  cancel_batch();
  // The analysis after the search gets the memory the reserve kept for
  // it, and what the scratch held.
  monitor_->set_reserve(0);
  work_.release();
  if (pool_) pool_->release();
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
  out.raw_vector(level_begin_);
  out.bits(graph_.collision);
  out.u64(expanded + 1);
  out.raw(graph_.action_begin.data(), (expanded + 1) * sizeof(GraphOffset));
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
  out.raw_vector(graph_.action_values);
  static_assert(sizeof(ActionValues) == 2 * sizeof(std::uint32_t), "pairs are written as two 32-bit words");
  std::vector<std::uint32_t> pairs;
  pairs.reserve(2 * graph_.value_pairs.size());
  for (const ActionValues& v : graph_.value_pairs) {
    pairs.push_back(v.escape);
    pairs.push_back(v.coins);
  }
  out.raw_vector(pairs);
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
  if (stop > static_cast<std::uint64_t>(StopReason::algorithm_failed)) inconsistent("stop reason");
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
  level_begin_ = in.raw_vector<StateId>(n);
  graph_.collision = in.bits(n);
  graph_.action_begin = in.raw_vector<GraphOffset>(n + 1);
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
  graph_.target_begin = in.raw_vector<GraphOffset>(actions + 1);
  graph_.targets = in.raw_vector<std::uint32_t>(std::numeric_limits<std::size_t>::max() / 8);
  graph_.target_probability = in.raw_vector<std::uint32_t>(graph_.targets.size());
  graph_.action_values = in.raw_vector<std::uint32_t>(actions);
  const std::vector<std::uint32_t> pairs = in.raw_vector<std::uint32_t>(2 * (actions + 1));
  if (pairs.size() % 2 != 0) inconsistent("action values");
  graph_.value_pairs.clear();
  for (std::size_t i = 0; i < pairs.size(); i += 2) graph_.value_pairs.push_back({pairs[i], pairs[i + 1]});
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
  if (value_ids_.size() != values || pair_ids_.size() != graph_.value_pairs.size()) inconsistent("values");
  // The invariants every later step relies on, so that nothing past this
  // point can read out of bounds.
  if (graph_.collision.size() != n) inconsistent("per-state arrays");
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
  if (graph_.target_probability.size() != graph_.targets.size() || graph_.action_values.size() != actions) {
    inconsistent("probabilities");
  }
  for (std::uint32_t v : graph_.target_probability) if (v >= values) inconsistent("probabilities");
  for (const ActionValues& v : graph_.value_pairs) if (v.escape >= values || v.coins >= values) inconsistent("action values");
  for (std::uint32_t v : graph_.action_values) if (v >= graph_.value_pairs.size()) inconsistent("action values");
  if (level_begin_.empty() || level_begin_[0] != 0) inconsistent("depths");
  for (std::size_t i = 1; i < level_begin_.size(); ++i) {
    if (level_begin_[i] <= level_begin_[i - 1] || level_begin_[i] >= n) inconsistent("depths");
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
