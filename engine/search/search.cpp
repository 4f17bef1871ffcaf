#include "engine/search/search.hpp"

#include "engine/io/checkpoint.hpp"
#include "engine/io/json_io.hpp"
#include "engine/search/robot_subsets.hpp"
#include "geometry/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <new>

namespace ascat {

Strategy parse_strategy(const std::string& s) {
  if (s == "all-robots") return Strategy::all_robots;
  if (s == "fewest-robots") return Strategy::fewest_robots;
  throw InputError("unknown --strategy '" + s + "' (expected fewest-robots or all-robots)");
}

std::string to_string(Strategy s) { return s == Strategy::fewest_robots ? "fewest-robots" : "all-robots"; }

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::counterexample: return "counterexample";
    case Verdict::none_complete: return "none-complete";
    case Verdict::none_incomplete: return "none-incomplete";
  }
  return "";
}

namespace {

/// Where the strategy's searches are, between two states of one of them:
/// what a checkpoint stores besides the current search.
struct StrategyPosition {
  bool explored = false;  ///< every search has ended; the analysis is left
  std::size_t round_index = 0, position = 0;
  std::vector<std::vector<int>> pending, deeper;  ///< this round's sets; the next round's
  std::size_t rounds = 0, searches = 0;
  std::size_t states_finished = 0;  ///< states of the searches that ended
  double seconds_before = 0;        ///< of the runs before this one
  std::vector<int> active;          ///< of the current (or last) search, as pending lists it
  std::size_t budget = 0;           ///< its max_states
};

constexpr std::uint64_t kPositionSection = 0x52554e5354415445ULL;  // "RUNSTATE"

void save_set(CheckpointWriter& out, const std::vector<int>& v) {
  out.u64(v.size());
  for (int r : v) out.u64(static_cast<std::uint64_t>(r));
}

void save_sets(CheckpointWriter& out, const std::vector<std::vector<int>>& sets) {
  out.u64(sets.size());
  for (const std::vector<int>& v : sets) save_set(out, v);
}

std::vector<int> load_set(CheckpointReader& in, int robots) {
  const std::uint64_t k = in.u64();
  if (k > static_cast<std::uint64_t>(robots)) in.corrupted("a set of robots");
  std::vector<int> v;
  for (std::uint64_t j = 0; j < k; ++j) {
    const std::uint64_t r = in.u64();
    if (r >= static_cast<std::uint64_t>(robots)) in.corrupted("a robot");
    v.push_back(static_cast<int>(r));
  }
  return v;
}

std::vector<std::vector<int>> load_sets(CheckpointReader& in, int robots) {
  const std::uint64_t n = in.u64();
  if (n > (std::uint64_t{1} << 21)) in.corrupted("sets of robots");
  std::vector<std::vector<int>> sets;
  for (std::uint64_t i = 0; i < n; ++i) sets.push_back(load_set(in, robots));
  return sets;
}

void save_position(CheckpointWriter& out, const StrategyPosition& p, double seconds_now) {
  out.u64(kPositionSection);
  out.u64(p.explored);
  out.u64(p.round_index);
  out.u64(p.position);
  save_sets(out, p.pending);
  save_sets(out, p.deeper);
  out.u64(p.rounds);
  out.u64(p.searches);
  out.u64(p.states_finished);
  out.f64(p.seconds_before + seconds_now);
  save_set(out, p.active);
  out.u64(p.budget);
}

StrategyPosition load_position(CheckpointReader& in, int robots) {
  StrategyPosition p;
  if (in.u64() != kPositionSection) in.corrupted("no search state where one was expected");
  p.explored = in.u64() != 0;
  p.round_index = in.u64();
  p.position = in.u64();
  p.pending = load_sets(in, robots);
  p.deeper = load_sets(in, robots);
  p.rounds = in.u64();
  p.searches = in.u64();
  p.states_finished = in.u64();
  p.seconds_before = in.f64();
  p.active = load_set(in, robots);
  p.budget = in.u64();
  if (!(p.seconds_before >= 0) || (!p.explored && p.position >= p.pending.size())) in.corrupted("search state");
  return p;
}

bool stopped_by_limit(StopReason s) {
  return s == StopReason::time_limit || s == StopReason::interrupted || s == StopReason::memory_limit ||
         s == StopReason::algorithm_failed;
}

/// Whether nothing may run after a search stopped by `s`: the analysis
/// after a deadline or Ctrl-C would run past what was asked, and after a
/// failed algorithm the command only reports what was explored.
bool stops_everything(std::optional<StopReason> s) {
  return s == StopReason::time_limit || s == StopReason::interrupted || s == StopReason::algorithm_failed;
}

/// One run of a request: the strategy's searches, then the analysis.
class SearchRun {
public:
  explicit SearchRun(SearchRequest r);
  SearchOutcome run();

private:
  void start_position();
  void start_monitor();
  void restore();
  void make_search(const std::vector<int>& active, std::size_t budget);
  void save_checkpoint(const Explorer& ex);
  void explore();
  bool search_round(std::size_t budget);
  SearchOutcome analyse();

  SearchRequest r_;
  int robots_ = 0;
  std::string start_json_;
  Explorer::Goal goal_;
  Explorer::Probe probe_;
  /// max_states of each round: one, or for the fewest-robots strategy
  /// 4096, 16384, ... up to the request's.
  std::vector<std::size_t> budgets_;
  StrategyPosition pos_;
  std::unique_ptr<Monitor> monitor_;
  std::unique_ptr<SuccessorGenerator> generator_;
  std::unique_ptr<Explorer> explorer_;  ///< the last search, which the outcome describes
  bool resumed_search_ = false;         ///< the restored search is still to be continued
  bool resumed_explored_ = false;       ///< the checkpoint was of the whole exploration
  std::optional<StopReason> limit_stop_;  ///< time, memory or Ctrl-C, in the searches
};

SearchRun::SearchRun(SearchRequest r)
    : r_(std::move(r)),
      robots_(static_cast<int>(r_.start.size())),
      start_json_(to_json(r_.start).dump()),
      goal_(r_.question->goal(r_.start)),
      probe_(r_.question->probe(r_.threads)) {
  // A path needs no fairness, so a path in which only some robots act is
  // an execution of them all.  The fewest-robots strategy tries small sets
  // of active robots first (their games are far smaller) and ends with all
  // of them, the only search whose completeness says there is no path.  It
  // deepens all its searches together, in rounds of 4096, 16384, ... states
  // up to max_states, so that a small set with an endless game and no path
  // does not hold the others back by exhausting the limit first.
  const std::size_t max_states = r_.limits.max_states;
  if (r_.strategy == Strategy::fewest_robots) {
    for (std::size_t b = 4096; b < max_states; b *= 4) budgets_.push_back(b);
  }
  budgets_.push_back(max_states);
}

SearchOutcome SearchRun::run() {
  start_position();
  start_monitor();
  if (r_.checkpoint.resume) restore();
  explore();
  return analyse();
}

void SearchRun::start_position() {
  if (!r_.checkpoint.resume) {
    pos_.pending = r_.strategy == Strategy::fewest_robots ? fewest_robots_first(r_.start)
                                                          : std::vector<std::vector<int>>{r_.proposals.active};
    return;
  }
  CheckpointReader& in = *r_.checkpoint.resume;
  // The start the options give now must be the one searched (a --start
  // file may have changed since).
  if (in.str(std::size_t{1} << 26) != start_json_) {
    throw InputError("--resume '" + r_.checkpoint.directory + "': the start configuration is not the one checkpointed (--start " +
                     r_.start_spec + " changed)");
  }
  pos_ = load_position(in, robots_);
  if ((!pos_.explored && pos_.round_index >= budgets_.size()) || pos_.budget > r_.limits.max_states || pos_.budget == 0) {
    in.corrupted("search state");
  }
}

// One monitor for all the searches and the analysis after them: one
// deadline (over all the runs of a resumed search), Ctrl-C, the memory
// limit of the whole process.
void SearchRun::start_monitor() {
  MonitorOptions mo;
  if (r_.limits.time_limit > 0) {
    // The deadline counts from the start of the command (the set-up may
    // enumerate a long distribution) and over the runs before a resume.
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - r_.started).count();
    mo.time_limit = std::max(r_.limits.time_limit - pos_.seconds_before - setup, 1e-9);
  }
  mo.memory_limit_bytes = r_.limits.memory_limit_mb << 20;
  mo.interrupt = r_.interrupt;
  if (!r_.checkpoint.directory.empty()) mo.checkpoint_every = r_.checkpoint.every;
  monitor_ = std::make_unique<Monitor>(mo);
  if (r_.progress && monitor_->default_memory()) {
    std::cerr << "[ascat] memory limit: " << (monitor_->memory_limit() >> 20) << " MiB (90 % of the memory available)\n";
  }
}

// The strategy and the search are rebuilt exactly as they were.
void SearchRun::restore() {
  CheckpointReader& in = *r_.checkpoint.resume;
  try {
    make_search(pos_.active, pos_.budget);
    explorer_->restore(in, r_.start);
  } catch (const LimitReached&) {
    throw InputError("--resume '" + r_.checkpoint.directory + "': the checkpoint does not fit in the memory limit");
  }
  in.finish();
  r_.checkpoint.resume.reset();
  resumed_search_ = !pos_.explored;
  resumed_explored_ = pos_.explored;
}

void SearchRun::make_search(const std::vector<int>& active, std::size_t budget) {
  ProposalOptions pa = r_.proposals;
  pa.active = active.size() == static_cast<std::size_t>(robots_) ? std::vector<int>{} : active;
  ExplorationLimits la = r_.limits;
  la.max_states = budget;
  ProgressOptions prog;
  prog.show = r_.progress;
  prog.interrupt = r_.interrupt;
  prog.monitor = monitor_.get();
  explorer_.reset();
  generator_ = std::make_unique<SuccessorGenerator>(r_.model, *r_.algorithm, pa, r_.expansion);
  explorer_ = std::make_unique<Explorer>(*generator_, r_.quotient, la, prog, r_.arithmetic, r_.symmetry,
                                         ParallelOptions{r_.threads});
  if (!r_.checkpoint.directory.empty()) {
    explorer_->set_checkpoint_hook([this](const Explorer& ex) { save_checkpoint(ex); });
  }
  pos_.active = active;
  pos_.budget = budget;
}

// Writes the whole run -- options, start, strategy, the current search --
// into the checkpoint directory, atomically.  A failure (a full disk) is
// reported and the search goes on: the previous checkpoint is intact.
void SearchRun::save_checkpoint(const Explorer& ex) {
  const auto w0 = std::chrono::steady_clock::now();
  try {
    CheckpointWriter out(r_.checkpoint.directory, fnv1a(r_.checkpoint.options));
    out.str(r_.checkpoint.options);
    out.str(start_json_);
    save_position(out, pos_, monitor_->elapsed());
    ex.save(out);
    out.commit();
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    if (r_.progress) {
      std::fprintf(stderr, "[ascat] checkpoint: %s (%.1f MiB in %.2f s)\n", checkpoint_file(r_.checkpoint.directory).c_str(),
                   static_cast<double>(out.bytes()) / (1 << 20), took);
    }
    // Checkpoints never take more than a tenth of the time.
    monitor_->checkpoint_written(std::max(r_.checkpoint.every, 10 * took));
  } catch (const std::exception& e) {
    std::cerr << "[ascat] warning: checkpoint not written: " << e.what() << "\n";
    monitor_->checkpoint_written();
  }
}

void SearchRun::explore() {
  while (!pos_.explored && pos_.round_index < budgets_.size() && !pos_.pending.empty()) {
    if (pos_.position == 0 && !resumed_search_) ++pos_.rounds;
    if (search_round(budgets_[pos_.round_index])) break;
    pos_.pending.swap(pos_.deeper);
    pos_.deeper.clear();
    pos_.position = 0;
    ++pos_.round_index;
  }
  if (!limit_stop_) pos_.explored = true;
  // The last checkpoint: of a search stopped by a limit, continued by a
  // resume with larger limits; or of the whole exploration, so that only
  // the analysis is redone.
  if (!r_.checkpoint.directory.empty() && !resumed_explored_) save_checkpoint(*explorer_);
}

// The searches of one round, from the current position: true when the
// strategy ends (a limit stopped a search, or one reached the goal).
bool SearchRun::search_round(std::size_t budget) {
  for (; pos_.position < pos_.pending.size(); ++pos_.position) {
    const std::vector<int> active = pos_.pending[pos_.position];
    if (resumed_search_) {
      resumed_search_ = false;
      explorer_->resume(goal_, probe_);
    } else {
      if (r_.progress && r_.strategy == Strategy::fewest_robots) {
        std::cerr << "[ascat] round " << pos_.rounds << " (up to " << budget << " states): robots";
        for (int robot : active) std::cerr << " " << robot;
        std::cerr << "\n";
      }
      make_search(active, budget);
      ++pos_.searches;
      explorer_->explore(r_.start, goal_, probe_);
    }
    const StopReason stop = explorer_->stats().stop;
    if (stopped_by_limit(stop)) {
      // Between two states of this search: what a resume continues.
      limit_stop_ = stop;
      return true;
    }
    pos_.states_finished += explorer_->stats().states;
    if (stop == StopReason::goal) return true;
    if (stop == StopReason::max_states && budget < r_.limits.max_states) pos_.deeper.push_back(active);
  }
  return false;
}

// The analysis runs under the same monitor: a limit reached there gives a
// labelled partial outcome.  After a deadline or Ctrl-C in the search it
// does not run at all; after the memory limit it runs in the room the
// explorer kept for it.
SearchOutcome SearchRun::analyse() {
  const Explorer& ex = *explorer_;
  SearchOutcome out;
  out.stats = ex.stats();
  out.integer_states = ex.integer_states();
  out.exact_fallbacks = ex.exact_fallbacks();
  out.active = generator_->proposals().active;
  out.strategy.searches = pos_.searches;
  out.strategy.rounds = pos_.rounds;
  out.strategy.states_all_searches = pos_.states_finished + (limit_stop_ ? out.stats.states : 0);
  std::optional<StopReason> stop = limit_stop_;
  if (limit_stop_) out.stopped_in = "search";
  if (!stops_everything(limit_stop_)) {
    const StopScope scope(monitor_.get());
    try {
      r_.question->analyse(AnalysisInput{ex, r_.start, r_.model, *r_.algorithm, goal_, r_.threads}, out.findings);
    } catch (const LimitReached& e) {
      stop = e.reason();
      out.stopped_in = out.findings.phase;
    } catch (const std::bad_alloc&) {
      stop = StopReason::memory_limit;
      out.stopped_in = out.findings.phase;
    }
  }
  // The inspection (the exports of `ascat search`) sees the graph and the
  // findings as the report will; it runs outside the monitor's scope, so
  // that a deadline already passed does not cut a file in half, and its
  // seconds count in the run's.
  if (r_.inspect) r_.inspect(ex, out.findings);
  out.strategy.seconds_all_searches = pos_.seconds_before + monitor_->elapsed();
  out.seconds_before = pos_.seconds_before;
  // Only a complete search with every robot active, wholly analysed, shows
  // that nothing is there.
  out.complete = out.stats.complete() && out.active.empty() && !stop;
  out.verdict = out.findings.counterexample ? Verdict::counterexample
                : out.complete               ? Verdict::none_complete
                                             : Verdict::none_incomplete;
  out.stop = stop ? *stop : out.stats.stop;
  out.peak_memory_bytes = peak_resident_bytes();
  out.memory_limit_bytes = monitor_->memory_limit();
  out.default_memory = monitor_->default_memory();
  return out;
}

}  // namespace

SearchOutcome run_search_request(SearchRequest r) { return SearchRun(std::move(r)).run(); }

}  // namespace ascat
