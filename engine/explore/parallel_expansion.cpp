#include "engine/explore/parallel_expansion.hpp"

#include "engine/io/monitor.hpp"

#include <algorithm>
#include <cassert>
#include <new>

namespace ascat {

namespace {

// States are handed out in chunks, guided: an eighth of what is left per
// thread, at least kChunk.  The last chunks are small, so that the threads
// finish a batch together, and the first are large, so that the shared
// counter, a line that moves between the cores at each take, is rarely
// touched (a batch of 8192 states takes about 60 chunks, against 512 of 16).
constexpr StateId kChunk = 16;

/// The next chunk [first, second) of a batch ending at `last`; empty when
/// the batch is all taken.
std::pair<StateId, StateId> take_chunk(std::atomic<StateId>& next, StateId last, std::size_t threads) {
  StateId begin = next.load(std::memory_order_relaxed);
  for (;;) {
    if (begin >= last) return {last, last};
    const auto size = std::max<StateId>(kChunk, static_cast<StateId>((last - begin) / (8 * threads)));
    const StateId end = std::min<StateId>(begin + size, last);
    if (next.compare_exchange_weak(begin, end, std::memory_order_relaxed)) return {begin, end};
  }
}

}  // namespace

std::size_t hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::uint32_t ParallelExpander::Buffers::local_value(const Rational& v) {
  // Few distinct values exist; looked up before inserting so that a value
  // met again is not copied.
  if (const auto it = value_ids.find(v); it != value_ids.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(values.size());
  value_ids.emplace(v, id);
  values.push_back(v);
  global_value.push_back(kNoValue);
  return id;
}

std::uint32_t ParallelExpander::Buffers::local_pair(bool escape, std::uint32_t escape_value, std::uint32_t coins_value) {
  // Nearly every action escapes nothing: those pairs are found by index.
  if (!escape) {
    if (coins_value >= plain_pairs.size()) plain_pairs.resize(coins_value + 1, kNoValue);
    std::uint32_t& id = plain_pairs[coins_value];
    if (id == kNoValue) {
      id = static_cast<std::uint32_t>(global_pair.size());
      global_pair.push_back(kNoValue);
      pairs.push_back({false, 0, coins_value});
    }
    return id;
  }
  const std::uint64_t key = (std::uint64_t{escape_value + 1} << 32) | coins_value;
  const auto [it, inserted] = pair_ids.emplace(key, static_cast<std::uint32_t>(global_pair.size()));
  if (inserted) {
    global_pair.push_back(kNoValue);
    pairs.push_back({true, escape_value, coins_value});
  }
  return it->second;
}

std::uint32_t ParallelExpander::Buffers::local_permutation(const std::uint16_t* p, std::size_t robots) {
  // A game has few distinct permutations (at most robots!), and a state's
  // successors mostly share one: the map is small and stays in the cache.
  const auto [it, inserted] = permutation_ids.emplace(pack_permutation(p, robots), static_cast<std::uint32_t>(global_permutation.size()));
  if (inserted) {
    global_permutation.push_back(kNoValue);
    permutations.insert(permutations.end(), p, p + robots);
  }
  return it->second;
}

void ParallelExpander::Buffers::clear_batch() {
  actions.clear();
  action_ends.clear();
  action_pairs.clear();
  targets.clear();
  target_values.clear();
  target_permutations.clear();
  created.clear();
  created_hint.clear();
  resolved.clear();
}

ParallelExpander::ParallelExpander(const NextStateGenerator& g, std::size_t robots, std::size_t threads)
    : generator_(g), robots_(robots) {
  for (std::size_t i = 0; i < threads; ++i) workers_.push_back(std::make_unique<Worker>());
  for (Batch& b : batches_) {
    for (std::size_t i = 0; i < threads; ++i) b.buffers.push_back(std::make_unique<Buffers>());
    b.stops.resize(threads);
    b.errors.resize(threads);
  }
  // The caller's thread is worker 0; the others wait for batches.
  for (std::size_t i = 1; i < threads; ++i) threads_.emplace_back([this, i] { thread_main(i); });
}

ParallelExpander::~ParallelExpander() {
  cancel();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ParallelExpander::thread_main(std::size_t w) {
  std::size_t seen = 0;
  for (;;) {
    std::size_t batch = 0;
    bool releasing = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
      batch = flight_;
      releasing = releasing_;
    }
    if (releasing) {
      release_worker(w);
    } else {
      run_worker(w, batches_[batch]);
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --running_;
    }
    done_.notify_one();
  }
}

void ParallelExpander::run_worker(std::size_t w, Batch& b) {
  Worker& wk = *workers_[w];
  Buffers& out = *b.buffers[w];
  // The monitor's poll, check and admit read atomics only, so every worker
  // polls it directly: a limit is seen by each within its next poll.
  const StopScope scope(b.monitor);
  try {
    // On this thread: the table of its store of encodings alone is hundreds
    // of kilobytes, which, cleared by the caller's thread at the start of
    // the batch, were lines of that thread's cache that this one then had
    // to take over, at every probe of its store.
    out.clear_batch();
    while (!b.abort.load(std::memory_order_relaxed)) {
      // Chunks are taken in increasing order, so each worker meets its
      // states in id order: an encoding a worker creates first in state s
      // does not occur in any state before s of the batch (see resolve in
      // the explorer).
      const auto [begin, end] = take_chunk(b.next, b.last, threads());
      if (begin == end) break;
      for (StateId s = begin; s < end && !b.abort.load(std::memory_order_relaxed); ++s) expand_one(wk, out, b, w, s);
    }
  } catch (const LimitReached& e) {
    b.stops[w] = e.reason();
    b.abort.store(true);
  } catch (const std::bad_alloc&) {
    b.stops[w] = StopReason::memory_limit;
    b.abort.store(true);
  } catch (...) {
    b.errors[w] = std::current_exception();
    b.abort.store(true);
  }
}

void ParallelExpander::expand_one(Worker& wk, Buffers& out, Batch& b, std::size_t w, StateId s) {
  // The worker that expands a state initialises its record: a record
  // cleared by the caller's thread at the start of the batch would be a
  // line of that thread's cache that this one must take over.
  BatchState& st = b.states[s - b.first];
  st = BatchState{};
  st.worker = static_cast<std::uint32_t>(w);
  st.action_begin = out.actions.size();
  st.target_begin = out.targets.size();
  st.created_begin = out.created.size();
  const std::size_t integer_before = wk.work.integer_states, fallbacks_before = wk.work.exact_fallbacks;
  const StateStore& store = *b.store;
  // Only the committing thread's worker looks successors up in the store:
  // it runs after the commit, on the thread that wrote the table, so it
  // reads lines of its own cache, and nothing changes the store meanwhile.
  // A helper's probe would read slots and states that the committing core
  // has just written, each a transfer of a line between the cores -- on
  // this kind of machine the costliest access of the search, far costlier
  // than the probe the commit then makes instead (docs/performance.md,
  // "Parallel search").  So a helper gives every successor a provisional
  // id and leaves the lookup to the commit.  One pointer captured, so that
  // the std::function holds the lambda without allocating (it is built
  // once per state).
  struct Lookup {
    const StateStore& store;
    Buffers& out;
    bool probe_store;
  } lookup{store, out, w == 0};
  const IdOf id_of = [l = &lookup](const std::string& e) -> std::optional<StateId> {
    poll_stop();
    // An encoding gets the same id at every lookup of the batch (the store
    // does not change while the one worker that reads it runs), which
    // equal actions rely on: they are recognised by their targets' ids.
    // One hash for both stores.
    const StateStore::Key key(e);
    StateStore::Hint hint = StateStore::Hint::of(key);
    if (l->probe_store) {
      if (const auto id = l->store.find(key, &hint)) return id;
    }
    const auto [local, inserted] = l->out.created.insert(key);
    if (inserted) l->out.created_hint.push_back(hint);
    return kProvisional | local;
  };
  const Configuration* parent = nullptr;
  Configuration exact_parent;
  const bool with_goal = b.goal != nullptr && *b.goal;
  const auto record = [&](const ActionRecord& a) {
    ActionInfo info;
    info.robot = static_cast<std::uint16_t>(a.robot);
    info.compute = a.compute;
    info.escape = a.truncated;
    st.outcomes += a.count;
    st.truncated += a.truncated ? 1 : 0;
    // The escaping mass exactly as the sequential search computes it: the
    // residual plus every dropped successor's probability.
    std::optional<Rational> escape;
    if (a.truncated) escape = *a.residual;
    for (std::size_t i = 0; i < a.count; ++i) {
      if (a.targets[i]) {
        out.targets.push_back(*a.targets[i]);
        if (a.positions != nullptr) out.target_permutations.push_back(out.local_permutation(a.positions + i * robots_, robots_));
        // Mapped by the integer path's ids when it has them: comparing
        // rationals in a map costs more than the rest of the successor.
        out.target_values.push_back(a.value_table != 0 ? out.integer_values.get(a.value_table, a.probability_ids[i], [&] {
          return out.local_value(*a.probabilities[i]);
        })
                                                       : out.local_value(*a.probabilities[i]));
      } else {
        info.escape = true;
        if (!escape) escape = Rational(0);
        *escape += *a.probabilities[i];
        ++st.dropped;
      }
    }
    const std::uint32_t escape_value = escape ? out.local_value(*escape) : 0;
    std::uint32_t coins_value = 0;
    if (a.value_table != 0) {
      coins_value = out.integer_values.get(a.value_table, a.coins_id, [&] { return out.local_value(*a.coins); });
    } else {
      coins_value = out.local_value(a.coins != nullptr ? *a.coins : Rational(0));
    }
    out.actions.push_back(info);
    out.action_ends.push_back(out.targets.size());
    out.action_pairs.push_back(out.local_pair(info.escape, escape_value, coins_value));
    if (!with_goal || st.goal || a.exact == nullptr) return;
    if (parent == nullptr) {
      exact_parent = decode_configuration(store.encoding_shared(s), robots_);
      parent = &exact_parent;
    }
    st.goal = (*b.goal)(*parent, *a.exact);
  };
  // Through a pointer, for the same reason as id_of.
  generator_.expand(store.encoding_shared(s), robots_, id_of, with_goal, wk.work,
                    [r = &record](const ActionRecord& a) { (*r)(a); });
  st.action_end = out.actions.size();
  st.target_end = out.targets.size();
  st.created_end = out.created.size();
  st.integer = wk.work.integer_states != integer_before;
  st.fallbacks = wk.work.exact_fallbacks - fallbacks_before;
}

void ParallelExpander::start(const StateStore& store, StateId first, StateId last, Monitor& monitor,
                             const Goal* goal) {
  assert(!in_flight_);
  // The batch not being committed: the current one's records stay valid.
  const std::size_t slot = 1 - current_;
  Batch& b = batches_[slot];
  // The one allocation, first: when it is refused nothing has changed.
  if (b.states.size() < last - first) b.states.resize(last - first);
  b.store = &store;
  b.first = first;
  b.last = last;
  b.monitor = &monitor;
  b.goal = goal;
  // Each record is written by the worker that expands its state, and each
  // worker clears its own buffers (run_worker()).
  std::fill(b.stops.begin(), b.stops.end(), std::nullopt);
  std::fill(b.errors.begin(), b.errors.end(), nullptr);
  b.next.store(first);
  b.abort.store(false);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    flight_ = slot;
    ++generation_;
    running_ = threads_.size();
  }
  in_flight_ = true;
  wake_.notify_all();
}

void ParallelExpander::wait_helpers() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return running_ == 0; });
}

std::optional<StopReason> ParallelExpander::finish() {
  assert(in_flight_);
  Batch& b = batches_[flight_];
  run_worker(0, b);
  wait_helpers();
  in_flight_ = false;
  current_ = flight_;
  // The explorer resolves each created encoding as it commits; sized here,
  // once per batch, on the thread that writes it.
  for (auto& out : b.buffers) out->resolved.assign(out->created.size(), kProvisional);
  b.store = nullptr;
  b.monitor = nullptr;
  for (const std::exception_ptr& e : b.errors) {
    if (e) std::rethrow_exception(e);
  }
  for (const auto& s : b.stops) {
    if (s) return s;
  }
  return std::nullopt;
}

void ParallelExpander::cancel() {
  if (!in_flight_) return;
  Batch& b = batches_[flight_];
  b.abort.store(true);
  wait_helpers();
  in_flight_ = false;
  b.store = nullptr;
  b.monitor = nullptr;
}

std::pair<std::size_t, std::size_t> ParallelExpander::created() const {
  std::pair<std::size_t, std::size_t> n{0, 0};
  for (const auto& out : batches_[current_].buffers) {
    n.first += out->created.size();
    n.second += out->created.encoding_bytes();
  }
  return n;
}

void ParallelExpander::forget_value_ids() {
  assert(!in_flight_);
  for (Batch& b : batches_) {
    for (auto& out : b.buffers) {
      std::fill(out->global_value.begin(), out->global_value.end(), kNoValue);
      std::fill(out->global_pair.begin(), out->global_pair.end(), kNoValue);
      std::fill(out->global_permutation.begin(), out->global_permutation.end(), kNoValue);
    }
  }
}

void ParallelExpander::release() {
  assert(!in_flight_);
  // Each thread frees what it allocated, all at once: a vision algorithm's
  // view caches are many small blocks, and freeing every worker's on the
  // caller's thread was a serial tail of tens of milliseconds at the end
  // of a search.
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    releasing_ = true;
    ++generation_;
    running_ = threads_.size();
  }
  wake_.notify_all();
  release_worker(0);
  wait_helpers();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    releasing_ = false;
  }
  for (Batch& b : batches_) b.states = {};
}

void ParallelExpander::release_worker(std::size_t w) {
  workers_[w]->work.release();
  for (Batch& b : batches_) {
    Buffers& out = *b.buffers[w];
    out.actions = {};
    out.action_ends = {};
    out.action_pairs = {};
    out.targets = {};
    out.target_values = {};
    out.target_permutations = {};
    out.created = StateStore();
    out.created_hint = {};
    out.resolved = {};
  }
}

}  // namespace ascat
