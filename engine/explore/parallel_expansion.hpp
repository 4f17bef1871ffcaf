#pragma once
/// \file parallel_expansion.hpp
/// The parallel half of the explorer: several workers expand a batch of
/// stored states at once, against a store that meanwhile only grows, into
/// room made for it beforehand.
/// The committing thread's worker looks each successor up in the store,
/// and one already stored gets its id; every other successor -- all those
/// of the helper threads, which never read the store's table -- gets a
/// provisional id, one per distinct encoding and worker, which the explorer
/// resolves afterwards, state by state in id order, exactly as a sequential
/// search numbers new states (docs/explorer.md, "Parallel search").  The
/// workers write what they found into flat per-worker buffers; nothing of
/// the game graph or the store is touched here.  A batch runs in the
/// background while the explorer commits the one before it.

#include "engine/analysis/game_graph.hpp"
#include "engine/explore/next_state_generator.hpp"
#include "engine/explore/state_store.hpp"
#include "engine/io/monitor.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <vector>

namespace ascat {

/// How many threads a search uses.
struct ParallelOptions {
  /// Worker threads of the exploration and the end-component analysis;
  /// 1: everything on the caller's thread.  Results never depend on it.
  std::size_t threads = 1;
  /// States per thread in a batch, at most (docs/performance.md, "Parallel
  /// search", for the measured choice).  Results never depend on it; the
  /// tests make it small to cut a search into many batches.
  std::size_t batch_per_thread = 4096;
};

/// The number of threads of this machine (at least 1).
std::size_t hardware_threads();

/// A permutation of `n` robots (n <= 16) as one number, 4 bits per robot:
/// the key under which the explorer and the workers find its id.
inline std::uint64_t pack_permutation(const std::uint16_t* p, std::size_t n) {
  std::uint64_t code = 0;
  for (std::size_t i = 0; i < n; ++i) code |= static_cast<std::uint64_t>(p[i]) << (4 * i);
  return code;
}

/// What a worker recorded of one state of the batch.
struct BatchState {
  std::uint32_t worker = 0;
  std::size_t action_begin = 0, action_end = 0;    ///< in the worker's `actions`
  std::size_t target_begin = 0, target_end = 0;    ///< in the worker's `targets`
  std::size_t outcomes = 0;                        ///< of its actions, dropped ones included
  std::size_t truncated = 0;                       ///< actions whose distribution was cut by Expansion::max_outcomes
  std::size_t created_begin = 0, created_end = 0;  ///< the worker's provisional ids first met here
  std::size_t dropped = 0;                         ///< successors dropped (too large)
  bool integer = false;                            ///< the integer path expanded it
  std::size_t fallbacks = 0;                       ///< successors it computed exactly
  bool goal = false;                               ///< an action of it reached the goal
};

class ParallelExpander {
public:
  /// Tags a provisional id (its low bits: the index in the worker's
  /// `created` store); the explorer keeps real ids below it.
  static constexpr StateId kProvisional = 0x80000000u;
  static constexpr std::uint32_t kNoValue = 0xffffffffu;

  using Goal = std::function<bool(const Configuration&, const ExpandedAction&)>;

  /// Precondition: threads >= 2; `g` outlives this object.
  ParallelExpander(const NextStateGenerator& g, std::size_t robots, std::size_t threads);
  /// Cancels a batch in flight, then joins the threads.
  ~ParallelExpander();
  ParallelExpander(const ParallelExpander&) = delete;
  ParallelExpander& operator=(const ParallelExpander&) = delete;

  /// Starts expanding the stored states [first, last) of `store` on the
  /// helper threads and returns at once; finish() joins it.  While the
  /// batch is in flight the helpers read those states with
  /// `store.encoding_shared()` (and nothing else of the store), so the
  /// caller may only add states to `store` that its reserve_space() made
  /// room for (its table may grow), and must cancel() before anything else
  /// changes it.  finish() looks successors up in `store` on the caller's
  /// thread.  `monitor` is
  /// installed as each worker's StopSignal; `goal` (optional) is evaluated
  /// as the sequential search does, on the exact path.  Precondition: no
  /// batch in flight.  Throws std::bad_alloc, nothing started or changed,
  /// when the memory for the batch's records is refused.  Cost: one
  /// wake-up of each helper.
  void start(const StateStore& store, StateId first, StateId last, Monitor& monitor, const Goal* goal);
  /// Whether a batch is in flight, and its first state.
  bool in_flight() const { return in_flight_; }
  StateId flight_first() const { return batches_[flight_].first; }
  /// Expands what is left of the batch in flight on the caller's thread
  /// too, waits for the helpers, and makes it the current batch, whose
  /// records state() and buffers() then give.  A limit reached in any
  /// worker stops all of them and is returned: the batch is then void.
  /// Another exception of a worker is re-thrown here.  Precondition: a
  /// batch in flight.  Cost: the rest of its expansions, divided among the
  /// threads.
  std::optional<StopReason> finish();
  /// Stops the batch in flight, if any, and waits for its workers; the
  /// current batch stays as it was.  Cost: at most one state per worker.
  void cancel();

  /// What one thread recorded while it expanded a batch.  A thread has two
  /// sets, used by alternate batches, so that the explorer commits one
  /// batch from one set while the next batch is written into the other.
  struct alignas(64) Buffers {
    /// The actions, in the graph's own form, so that the commit copies
    /// them as they are.  Action i's targets end at action_ends[i] in
    /// `targets`; its pair (escape, coins) is local pair action_pairs[i].
    std::vector<ActionInfo> actions;
    std::vector<std::uint64_t> action_ends;
    std::vector<std::uint32_t> action_pairs;
    std::vector<StateId> targets;              ///< real or provisional ids of the kept targets
    std::vector<std::uint32_t> target_values;  ///< local value ids
    /// With robot symmetry: the local permutation id of each kept target
    /// (of its ActionRecord::positions); empty without.
    std::vector<std::uint32_t> target_permutations;
    StateStore created;                        ///< encodings given provisional ids
    std::vector<StateStore::Hint> created_hint;  ///< per created encoding: where its lookup ended (a helper's: the hash only)
    std::vector<StateId> resolved;             ///< per created encoding: its real id (set by the explorer)
    /// The exact values met in the batches of this set, kept across
    /// batches, and their ids in the game graph's table (kNoValue until the
    /// explorer asks).
    std::vector<Rational> values;
    std::map<Rational, std::uint32_t> value_ids;
    std::vector<std::uint32_t> global_value;
    ValueIdCache integer_values;  ///< the integer path's value ids -> local ids
    /// The same for the pairs (escape, coins) of local values: an action's
    /// pair is looked up here, by a worker, so that the commit reads the
    /// graph's pair id from `global_pair` instead of searching a map.
    std::unordered_map<std::uint64_t, std::uint32_t> pair_ids;
    std::vector<std::uint32_t> plain_pairs;  ///< by coins value, for the pairs that escape nothing
    struct LocalPair {
      bool escape = false;
      std::uint32_t escape_value = 0;  ///< local value id of the escaping mass (when `escape`)
      std::uint32_t coins_value = 0;   ///< local value id of the expected coins
    };
    std::vector<LocalPair> pairs;  ///< by local pair id
    std::vector<std::uint32_t> global_pair;
    /// The same for the permutations of robot symmetry: `robots` entries
    /// per local id, the map from their packed form, the graph's ids.
    std::vector<std::uint16_t> permutations;
    std::unordered_map<std::uint64_t, std::uint32_t> permutation_ids;
    std::vector<std::uint32_t> global_permutation;
    std::uint32_t local_value(const Rational& v);
    std::uint32_t local_pair(bool escape, std::uint32_t escape_value, std::uint32_t coins_value);
    std::uint32_t local_permutation(const std::uint16_t* p, std::size_t robots);
    void clear_batch();
  };

  /// The end of the current batch.
  StateId last() const { return batches_[current_].last; }
  /// What the worker that expanded `s` recorded (s in the current batch).
  const BatchState& state(StateId s) const { return batches_[current_].states[s - batches_[current_].first]; }
  /// Worker `i`'s records of the current batch.
  Buffers& buffers(std::size_t i) { return *batches_[current_].buffers[i]; }
  /// The number of encodings and of their bytes that the current batch's
  /// workers gave provisional ids: at most what committing it adds.
  std::pair<std::size_t, std::size_t> created() const;
  std::size_t threads() const { return workers_.size(); }

  /// Forgets every worker's mapping of local values, pairs and permutations
  /// to the graph's ids (the graph's tables were rolled back).  Precondition: no batch in flight.
  void forget_value_ids();
  /// Frees the workers' scratch and buffers (after a stop), each thread its
  /// own; keeps threads.  Precondition: no batch in flight.
  void release();

private:
  /// One thread's scratch, shared by its batches.
  struct alignas(64) Worker {
    Workspace work;
  };
  /// A batch: its states, what each thread recorded of it, its stops.
  struct Batch {
    const StateStore* store = nullptr;
    StateId first = 0, last = 0;
    Monitor* monitor = nullptr;
    const Goal* goal = nullptr;
    std::vector<BatchState> states;
    std::vector<std::unique_ptr<Buffers>> buffers;
    /// Each on a cache line of its own: `next` is taken by every worker at
    /// every chunk, `abort` read at every state.
    alignas(64) std::atomic<StateId> next{0};
    alignas(64) std::atomic<bool> abort{false};
    std::vector<std::optional<StopReason>> stops;
    std::vector<std::exception_ptr> errors;
  };
  void run_worker(std::size_t w, Batch& b);
  void release_worker(std::size_t w);
  void expand_one(Worker& wk, Buffers& out, Batch& b, std::size_t w, StateId s);
  void thread_main(std::size_t w);
  void wait_helpers();

  const NextStateGenerator& generator_;
  std::size_t robots_;
  std::vector<std::unique_ptr<Worker>> workers_;
  Batch batches_[2];
  std::size_t current_ = 0;  ///< the batch finish() ended last
  std::size_t flight_ = 0;   ///< the batch start() began last
  bool in_flight_ = false;
  std::vector<std::thread> threads_;

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::size_t generation_ = 0;  ///< batches started
  std::size_t running_ = 0;     ///< helper threads still in the batch
  bool releasing_ = false;      ///< the helpers are woken to free their scratch, not for a batch
  bool quit_ = false;
};

}  // namespace ascat
