#pragma once
/// \file parallel_expansion.hpp
/// The parallel half of the explorer: several workers expand a batch of
/// stored states at once, against a store that nobody changes meanwhile.
/// A successor already stored gets its id; one not yet stored gets a
/// provisional id, one per distinct encoding and worker, which the explorer
/// resolves afterwards, state by state in id order, exactly as a sequential
/// search numbers new states (docs/explorer.md, "Parallel search").  The
/// workers write what they found into flat per-worker buffers; nothing of
/// the game graph or the store is touched here.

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
#include <vector>

namespace ascat {

/// How many threads a search uses.
struct ParallelOptions {
  /// Worker threads of the exploration and the end-component analysis;
  /// 1: everything on the caller's thread.  Results never depend on it.
  std::size_t threads = 1;
};

/// The number of threads of this machine (at least 1).
std::size_t hardware_threads();

/// One action of an expanded state as a worker recorded it: its targets are
/// [target_begin, target_begin + count) of the worker's `targets` and
/// `target_values`.
struct BatchAction {
  std::uint16_t robot = 0;
  bool compute = false;
  bool truncated = false;  ///< the distribution was cut by Expansion::max_outcomes
  bool escape = false;     ///< truncated, or a successor was dropped
  std::uint32_t outcomes = 0;  ///< outcomes of the action, dropped ones included
  std::uint32_t count = 0;     ///< targets kept (the outcomes not dropped)
  std::uint32_t escape_value = 0;  ///< local value id of the escaping mass (when `escape`)
  std::uint32_t coins_value = 0;   ///< local value id of the expected coins
  std::uint64_t target_begin = 0;
};

/// What a worker recorded of one state of the batch.
struct BatchState {
  std::uint32_t worker = 0;
  std::size_t action_begin = 0, action_end = 0;    ///< in the worker's `actions`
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

  using Goal = std::function<bool(const Configuration&, const ExpandedAction&)>;

  /// Precondition: threads >= 2; `g` outlives this object.
  ParallelExpander(const NextStateGenerator& g, std::size_t robots, std::size_t threads);
  ~ParallelExpander();
  ParallelExpander(const ParallelExpander&) = delete;
  ParallelExpander& operator=(const ParallelExpander&) = delete;

  /// Expands the stored states [first, last) of `store` (read only until
  /// this returns) on all threads, the caller's included, each thread with
  /// its own Workspace, under `monitor` (installed as each thread's
  /// StopSignal).  A limit reached in any worker stops all of them and is
  /// returned: the batch is then void.  Another exception of a worker is
  /// re-thrown here.  `goal` (optional) is evaluated as the sequential
  /// search does, on the exact path.  Cost: the expansions, divided among
  /// the threads, plus one wake-up of each.
  std::optional<StopReason> expand(const StateStore& store, StateId first, StateId last, Monitor& monitor,
                                   const Goal* goal);

  /// What the worker that expanded `s` recorded (s in the last batch).
  const BatchState& state(StateId s) const { return states_[s - first_]; }

  /// One worker's buffers, read by the explorer while it commits a batch.
  struct Worker {
    Workspace work;
    IntegerConfiguration work_scratch;  ///< of the collision test of a created encoding
    std::vector<BatchAction> actions;
    std::vector<StateId> targets;              ///< real or provisional ids of the kept targets
    std::vector<std::uint32_t> target_values;  ///< local value ids
    /// With robot symmetry: `robots` positions per kept target (as
    /// ActionRecord::positions); empty without.
    std::vector<std::uint16_t> positions;
    StateStore created;                        ///< encodings not stored at the batch's start
    std::vector<bool> created_collision;       ///< per created encoding
    std::vector<StateId> resolved;             ///< per created encoding: its real id (set by the explorer)
    /// The exact values this worker met, kept across batches, and their
    /// ids in the game graph's table (kNoValue until the explorer asks).
    std::vector<Rational> values;
    std::map<Rational, std::uint32_t> value_ids;
    std::vector<std::uint32_t> global_value;
    ValueIdCache integer_values;  ///< the integer path's value ids -> local ids
    std::uint32_t local_value(const Rational& v);
  };
  static constexpr std::uint32_t kNoValue = 0xffffffffu;
  Worker& worker(std::size_t i) { return *workers_[i]; }
  std::size_t threads() const { return workers_.size(); }

  /// Forgets every worker's mapping of local values to the graph's ids (the
  /// graph's table was rolled back).
  void forget_value_ids();
  /// Frees the workers' scratch and buffers (after a stop); keeps threads.
  void release();

private:
  void run_worker(std::size_t w);
  void expand_one(Worker& wk, std::size_t w, StateId s);
  void thread_main(std::size_t w);

  const NextStateGenerator& generator_;
  std::size_t robots_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<BatchState> states_;
  std::vector<std::thread> threads_;

  // The batch being expanded (valid between the start and the end of expand()).
  const StateStore* store_ = nullptr;
  StateId first_ = 0, last_ = 0;
  Monitor* monitor_ = nullptr;
  const Goal* goal_ = nullptr;
  std::atomic<StateId> next_{0};
  std::atomic<bool> abort_{false};
  std::vector<std::optional<StopReason>> stops_;
  std::vector<std::exception_ptr> errors_;

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::size_t generation_ = 0;  ///< batches started
  std::size_t running_ = 0;     ///< helper threads still in the batch
  bool quit_ = false;
};

}  // namespace ascat
