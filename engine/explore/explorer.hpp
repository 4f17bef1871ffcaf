#pragma once
/// \file explorer.hpp
/// The builder of the game graph: breadth-first exploration of the canonical
/// states reachable from a start configuration, under limits that never
/// crash the search but mark what they left unexplored.

#include "engine/analysis/game_graph.hpp"
#include "engine/explore/next_state_generator.hpp"
#include "engine/explore/parallel_expansion.hpp"
#include "engine/explore/state_store.hpp"
#include "engine/io/monitor.hpp"

#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>
#include <optional>
#include <string>

namespace ascat {

class CheckpointWriter;
class CheckpointReader;

struct ExplorationLimits {
  std::size_t max_states = 2'000'000;
  std::size_t max_depth = std::numeric_limits<std::size_t>::max();
  std::size_t max_coord_bits = 128;  ///< successors with larger canonical coordinates are dropped
  /// Seconds; 0 = none.  Used only when ProgressOptions::monitor is not given.
  double time_limit = 0;
  /// Resident MiB of the process; 0 = default_memory_limit().  Used only
  /// when ProgressOptions::monitor is not given.
  std::size_t memory_limit_mb = 0;
};

struct ProgressOptions {
  bool show = true;                              ///< a line on stderr about once a second
  const std::atomic<bool>* interrupt = nullptr;  ///< set by a SIGINT handler (without `monitor`)
  /// The deadline, interrupt flag and memory limit to honour, shared by
  /// several searches and the analyses after them; without it the explorer
  /// makes its own from ExplorationLimits and `interrupt`.
  Monitor* monitor = nullptr;
};

/// What the explorer measured.
struct ExplorationStats {
  std::size_t states = 0;
  std::size_t expanded = 0;
  std::size_t actions = 0;
  std::size_t transitions = 0;       ///< (action, outcome) pairs
  std::size_t dropped = 0;           ///< successors dropped by a limit
  std::size_t truncated_actions = 0; ///< computes whose distribution was cut by --max-outcomes
  std::size_t max_depth_reached = 0;
  double seconds = 0;                ///< this search's, over all the runs that resumed it
  std::size_t peak_rss_bytes = 0;    ///< of the process when the search ended (before any analysis)
  std::size_t store_bytes = 0;
  StopReason stop = StopReason::complete;
  std::string failure;               ///< the algorithm's message, when stop == algorithm_failed
  std::size_t unexplored() const { return (states - expanded) + dropped; }
  bool complete() const { return unexplored() == 0 && truncated_actions == 0; }
};

class Explorer {
public:
  /// With `par.threads` > 1 the states are expanded in batches by that
  /// many threads; the store, the graph, the statistics (apart from seconds
  /// and memory) and everything derived from them are those of one thread.
  /// `symmetry`: states modulo the robots' permutations too (at most
  /// kMaxSymmetricRobots robots); the graph then records every target's
  /// permutation (GameGraph::robot_symmetry).
  Explorer(const SuccessorGenerator& g, Quotient q, ExplorationLimits l, ProgressOptions p = {},
           ArithmeticPath path = ArithmeticPath::integer_first, RobotSymmetry symmetry = RobotSymmetry::none,
           ParallelOptions par = {});
  Explorer(const SuccessorGenerator& g, Quotient q, ExplorationLimits l, ProgressOptions p, ArithmeticPath path,
           ParallelOptions par)
      : Explorer(g, q, l, p, path, RobotSymmetry::none, par) {}
  ~Explorer();

  /// The largest number of robots robot symmetry supports (a permutation
  /// is packed in 64 bits for its table).
  static constexpr std::size_t kMaxSymmetricRobots = 16;

  using Goal = std::function<bool(const Configuration&, const ExpandedAction&)>;
  using Probe = std::function<bool(const GameGraph&)>;

  /// Explores from `start`.  `goal(state, action)` (optional) stops the
  /// search as soon as it holds for an expanded action (such a search uses
  /// the exact path: the goal reads successor configurations).  The start's
  /// canonical state has id 0.  With several threads the goal is called
  /// from all of them, on states of a batch whose successors may carry
  /// provisional ids: it must be thread-safe and read configurations, never
  /// target ids (the questions' goals do).  Each state's actions go to the
  /// goal in the same order as on one thread, and the search stops after the
  /// first state (in id order) whose action reached it.
  /// `probe(graph)` (optional) is called after 1024, 2048, 4096, ...
  /// expanded states (a geometric schedule keeps its total cost linear) with
  /// the graph so far, unexpanded states padded with empty action ranges;
  /// returning true stops the search (StopReason::goal).  An end component
  /// of that partial graph is one of the whole game: its actions' outcomes
  /// are all explored.
  /// Limits (time, memory, Ctrl-C) are polled everywhere below, also inside
  /// a state's expansion and the probe; a limit reached inside a state rolls
  /// back what that state added, so the graph only ever holds wholly
  /// expanded states.  std::bad_alloc is treated as the memory limit.
  void explore(const Configuration& start, const Goal& goal = nullptr, const Probe& probe = nullptr);

  /// Continues the exploration that restore() loaded, with the same `goal`
  /// and `probe` as the run that saved it: the result is the one an
  /// uninterrupted explore() gives (store, graph and statistics, apart from
  /// seconds and memory).  Does nothing when the saved exploration had ended.
  void resume(const Goal& goal = nullptr, const Probe& probe = nullptr);

  /// Called between two states (never inside one) when the monitor says a
  /// checkpoint is due; typically writes save() into a checkpoint.
  void set_checkpoint_hook(std::function<void(const Explorer&)> hook) { checkpoint_hook_ = std::move(hook); }

  /// Writes the exploration's whole state (store, graph, depths, cursor,
  /// statistics): between two states, from the hook, or after explore().
  /// Cost: O(size), sequential.
  void save(CheckpointWriter& out) const;
  /// Loads what save() wrote, for the same generator, quotient, limits and
  /// `start`; throws InputError (naming --resume) when it is inconsistent.
  void restore(CheckpointReader& in, const Configuration& start);
  /// True when the exploration ran to its end (explore() returned without
  /// a time, memory or interrupt stop).
  bool finished() const { return finished_; }

  /// The actions of the stored state `id`, exactly as the search listed them
  /// (same order, same deduplication), with store lookups only.
  std::vector<ExpandedAction> expand_stored(StateId id) const;

  const GameGraph& graph() const { return graph_; }
  const StateStore& store() const { return store_; }
  const ExplorationStats& stats() const { return stats_; }
  Configuration state(StateId id) const { return decode_configuration(store_.encoding(id), robots_); }
  /// The map sending the start configuration onto state 0.
  const Similarity& start_map() const { return start_map_; }
  /// With robot symmetry, start robot k is at position start_position()[k]
  /// of state 0 (the identity without symmetry).
  const std::vector<std::uint16_t>& start_position() const { return start_position_; }
  RobotSymmetry symmetry() const { return generator_.symmetry(); }

  /// States whose successors the integer path computed, and successors
  /// that needed the exact fallback (for reports and tests).
  std::size_t integer_states() const { return work_.integer_states; }
  std::size_t exact_fallbacks() const { return work_.exact_fallbacks; }

private:
  /// What a state adds, to be rolled back when a limit stops its expansion.
  struct Mark {
    std::size_t states, actions, targets, values, pairs, transitions, dropped, truncated, max_depth, integer_states, fallbacks,
        permutations;
    bool store_full;
  };
  void start_from(const Configuration& start);
  void run(const Goal& goal, const Probe& probe);
  /// The id of a successor's encoding, inserted at the next depth when new;
  /// nothing when the store is full (Storm's state-to-id callback).
  std::optional<StateId> id_of(const std::string& encoding);
  /// The id of a successor's encoding, stored at the next depth when new
  /// (admitting the memory first), probing from `hint` when given.
  /// Precondition: the store is not full.
  StateId insert_state(std::string_view encoding, bool collision, const StateStore::Hint* hint = nullptr);
  /// Expands the state at the cursor and records its actions: the stop it
  /// ends with (a limit, rolled back; the goal), nothing otherwise.
  std::optional<StopReason> expand_next(const Goal& goal);
  /// Expands the states from the cursor on, up to the next probe, the depth
  /// limit or the batch size, on all threads, then commits them in id order
  /// while the next batch is expanded (or expands the first only, when the
  /// frontier is small): the stop it ends with, nothing otherwise.
  std::optional<StopReason> expand_batch(const Goal& goal, const Probe& probe);
  /// The end of a batch that starts at stored state `first`, of at least
  /// `at_least` states when the frontier is large enough.
  StateId batch_end(StateId first, const Probe& probe, std::size_t at_least = 0) const;
  /// How far a batch may reach under --max-states: the cursor plus the
  /// room left over the transitions per expanded state (the cursor when
  /// the store is full).  O(1).
  StateId fill_cap() const;
  /// Starts the batch after the current one (from `first`) on the helper
  /// threads, when it is large enough and the store has room for what the
  /// current batch's commit adds.
  void start_next_batch(StateId first, const Probe& probe, const ParallelExpander::Goal* goal);
  /// Stops and discards a batch in flight, if any (before the store
  /// changes otherwise than by a commit).
  void cancel_batch();
  /// Commits the batch's state at the cursor: resolves its new successors,
  /// records its actions.  `fallback` is set when the store fills up in
  /// this state: it is then rolled back and expanded again by expand_next(),
  /// which drops exactly the successors a one-thread search drops, and the
  /// batch ends.
  std::optional<StopReason> commit_state(const Goal& goal, bool& fallback);
  /// Appends the actions of batch state `st`, which worker buffers `w`
  /// hold, to the graph and the statistics, after admit_actions().  The
  /// targets that `st` stores must be resolved already.
  void commit_actions(ParallelExpander::Buffers& w, const BatchState& st);
  /// The graph's value id of worker `w`'s local value `local`.
  std::uint32_t global_value(ParallelExpander::Buffers& w, std::uint32_t local);
  /// The graph's permutation id of worker `w`'s local permutation `local`.
  std::uint32_t global_permutation(ParallelExpander::Buffers& w, std::uint32_t local);
  /// Runs the probe on the graph so far: the stop it ends with, if any.
  std::optional<StopReason> run_probe(const Probe& probe);
  /// Checkpoint, progress line and analysis reserve, between two states.
  void between_states(double seconds_now);
  Mark mark() const;
  void rollback(const Mark& m);
  void finish(StopReason stop);
  void pad_graph();
  /// Gives `v` room for `extra` more elements when it has none: throws
  /// LimitReached(memory_limit) when the reallocation would pass the
  /// memory limit, else reallocates (see the .cpp for how much).
  /// `per_state` says whether `v` grows with the stored states (else with
  /// the expanded ones).
  template <class V>
  void admit_growth(V& v, std::size_t extra, bool per_state = false);
  /// The growth of admit_growth(), out of line.
  template <class V>
  void grow_vector(V& v, std::size_t extra, bool per_state);
  /// Gives `v` a capacity of at least `needed`, admitted first.
  template <class V>
  void reserve_growth(V& v, std::size_t needed, bool per_state = true);
  /// The depth of stored state `id`, and the depth of a new state, one
  /// deeper than the cursor's.
  std::size_t depth_of(StateId id) const;
  void add_depth(StateId id);
  /// Gives the store's arena and offsets their projected final capacity
  /// when they are large and must grow for `states` states of `bytes`
  /// bytes (see the .cpp).
  void project_store(std::size_t states, std::size_t bytes);
  /// Memory the analysis of the graph will need (kept free by the monitor).
  std::size_t analysis_reserve() const;
  /// Admits the memory of `actions` more actions with `targets` targets in
  /// all; throws LimitReached (max_states) when the 32-bit offsets would
  /// overflow.
  void admit_actions(std::size_t actions, std::size_t targets);
  /// Appends one action with its targets to the graph and the statistics.
  void record(const ActionRecord& a);
  /// The index of `v` in graph_.values, appended when new.
  std::uint32_t value_id(const Rational& v);
  /// The index of (escape, coins) in graph_.value_pairs, appended when new.
  std::uint32_t pair_id(ActionValues v);
  /// Rebuilds value_ids_ and pair_ids_ from the graph (after a restore).
  void index_values();
  /// The index of the permutation `p` (robots_ entries) in
  /// graph_.permutations, appended when new.
  std::uint32_t permutation_id(const std::uint16_t* p);
  /// Rebuilds permutation_ids_ from graph_.permutations.
  void index_permutations();

  NextStateGenerator generator_;
  ExplorationLimits limits_;
  ProgressOptions progress_;
  ParallelOptions parallel_;
  std::unique_ptr<ParallelExpander> pool_;  ///< built on the first batch
  StateId next_progress_ = 0, next_reserve_ = 0;  ///< cursor of the next progress line, reserve update
  StateId prefetch_end_ = 0;                      ///< the end of the batch being committed
  StateId sequential_until_ = 0;                  ///< states below this are expanded on one thread (a failed batch)
  static constexpr StateId kPrefetchAhead = 6;
  std::size_t commit_depth_ = 0;                  ///< the cursor's depth at the last commit (a cache of depth_of())
  std::size_t robots_ = 0;
  Workspace work_;  ///< the one worker's scratch
  IntegerConfiguration decoded_;  ///< scratch of id_of()
  StateStore store_;
  GameGraph graph_;
  std::map<Rational, std::uint32_t> value_ids_;  ///< graph_.values -> index
  ValueIdCache value_cache_;                     ///< work_'s integer value ids -> index
  std::map<ActionValues, std::uint32_t> pair_ids_;  ///< graph_.value_pairs -> index
  ExplorationStats stats_;
  Similarity start_map_;
  std::vector<std::uint16_t> start_position_;
  std::unordered_map<std::uint64_t, std::uint32_t> permutation_ids_;  ///< packed permutation -> index
  // The breadth-first search between two states (what save() writes).
  /// The first state of each depth: ids are handed out breadth-first, so
  /// depths never decrease along the ids and this is all that needs to be
  /// kept of them (4 bytes per depth instead of 4 per state).
  std::vector<StateId> level_begin_;
  StateId cursor_ = 0;                ///< the next state to expand
  bool store_full_ = false;           ///< a successor was dropped by --max-states
  std::size_t next_probe_ = 1024;     ///< expanded states at the next probe
  double seconds_before_ = 0;         ///< of the runs before a resume
  bool finished_ = false;
  Monitor* monitor_ = nullptr;        ///< while exploring
  std::function<void(const Explorer&)> checkpoint_hook_;
};

}  // namespace ascat
