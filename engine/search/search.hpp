#pragma once
/// \file search.hpp
/// A search request, run: the explorations that a question and a strategy
/// of active robots ask for, then the question's analysis, all under one
/// monitor (deadline, memory limit, Ctrl-C), checkpointed and resumed.
/// This is what `ascat search` runs between its options and its report.

#include "engine/explore/explorer.hpp"
#include "engine/search/question.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ascat {

/// Which robots the scheduler activates in the searches of a path question.
enum class Strategy {
  all_robots,     ///< one search, with every robot (or the requested ones)
  fewest_robots,  ///< one search per set of robots, fewest first, in rounds (robot_subsets.hpp)
};
Strategy parse_strategy(const std::string& s);  ///< "fewest-robots" | "all-robots"; throws InputError
std::string to_string(Strategy s);

/// Checkpoints of a search (engine/io/checkpoint.hpp).
struct CheckpointOptions {
  std::string directory;  ///< where the checkpoint goes; empty: no checkpoints
  double every = 60;      ///< seconds between two (at least 10 times the time one takes)
  /// The search's options as text: stored first in every checkpoint, its
  /// FNV-1a hash in the header (what --resume needs to rebuild the request).
  std::string options;
  /// A checkpoint of this request read up to its options: the search
  /// continues the one it holds (its start, strategy position and last
  /// search are read from it, then the run lets it go, which closes the
  /// file unless the caller kept it).  Null: a new search.
  std::shared_ptr<CheckpointReader> resume;
};

/// What the command line asked.  The algorithm is borrowed.
struct SearchRequest {
  const Question* question = nullptr;
  const Algorithm* algorithm = nullptr;
  Model model;
  Expansion expansion;
  Configuration start;
  std::string start_spec;      ///< as given (--start), for messages
  ProposalOptions proposals;   ///< `active`: the robots of the all-robots search (empty: every robot)
  Quotient quotient = Quotient::similarity;
  ArithmeticPath arithmetic = ArithmeticPath::integer_first;
  /// States modulo the robots' permutations too: only for a question whose
  /// robot_symmetric() holds, every robot active (docs/explorer.md, "Robot
  /// symmetry"); the caller decides (`ascat search --symmetry`).
  RobotSymmetry symmetry = RobotSymmetry::none;
  /// all_robots for a question that needs fairness (the search of every robot).
  Strategy strategy = Strategy::all_robots;
  /// Per search; `max_states` also bounds the fewest-robots rounds; the time
  /// and memory limits are the whole run's.
  ExplorationLimits limits;
  /// Threads of the explorations and the end-component analysis; the
  /// outcome (apart from seconds and memory) does not depend on it.
  std::size_t threads = 1;
  bool progress = true;                          ///< progress lines on stderr
  const std::atomic<bool>* interrupt = nullptr;  ///< set by a SIGINT handler
  /// The deadline (limits.time_limit) counts from here, and over the runs
  /// before a resume.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  CheckpointOptions checkpoint;
  /// Optional: called once, at the end of the run, with the last search's
  /// explorer and what the question's analysis found -- also when a limit
  /// (states, depth, time, memory, Ctrl-C) stopped the search or the
  /// analysis, so that a truncated game can be exported (`findings.analysed`
  /// says whether the end-component analysis ran to its end).  It runs after
  /// the analysis and outside the monitor: no limit interrupts it, and it
  /// must not keep the explorer (which the run then frees).  An exception it
  /// throws leaves run_search_request().  `ascat search` writes its
  /// `--dot`, `--export-prism` and `--export-drn` files from here.
  std::function<void(const Explorer&, const Findings&)> inspect;
};

/// The question's verdict on the run.
enum class Verdict {
  counterexample,   ///< the question's answer is yes
  none_complete,    ///< no: the search with every robot active is complete and wholly analysed
  none_incomplete,  ///< nothing found within the limits
};
std::string to_string(Verdict v);  ///< "counterexample" | "none-complete" | "none-incomplete"

/// What the strategy ran, over all the runs of a resumed search.
struct StrategyCounters {
  std::size_t searches = 0, rounds = 0;
  std::size_t states_all_searches = 0;  ///< of the searches that ended, and of one a limit stopped
  double seconds_all_searches = 0;      ///< the searches and the analysis
};

struct SearchOutcome {
  Verdict verdict = Verdict::none_incomplete;
  /// The last search covers the whole game with every robot active, and
  /// the analysis ran to its end (also with a counterexample).
  bool complete = false;
  ExplorationStats stats;    ///< the last search's
  std::size_t integer_states = 0, exact_fallbacks = 0;  ///< the last search's (Explorer)
  std::vector<int> active;   ///< the last search's active robots; empty: every robot
  StopReason stop = StopReason::complete;  ///< the limit that stopped the run, else the last search's stop
  /// Where a limit stopped the run: "search", or the question's phase
  /// ("analysis", "certificate", "path"); empty when none did.
  std::string stopped_in;
  Findings findings;
  StrategyCounters strategy;
  double seconds_before = 0;  ///< of the runs before this one (a resumed search)
  std::size_t peak_memory_bytes = 0;
  std::size_t memory_limit_bytes = 0;
  bool default_memory = false;  ///< the memory limit is default_memory_limit()
};

/// Runs `r`.  Path questions search the strategy's sets of active robots in
/// rounds of 4096, 16384, ... states up to `max_states` (fewest robots) or
/// once (all robots) until one reaches the goal; a question that needs
/// fairness searches every robot once.  A time, memory or interrupt limit
/// stops the searches between two states; then the question's analysis
/// runs on the last search (not after a deadline or Ctrl-C).  With
/// checkpoints, the run is saved while it explores, when a limit stops it
/// and once the exploration is over; resumed, it gives the result of an
/// uninterrupted run.  Throws InputError (naming --resume) for a checkpoint
/// inconsistent with `r` or larger than the memory limit, std::logic_error
/// for an internal failure.  Cost: the searches', bounded by the limits.
SearchOutcome run_search_request(SearchRequest r);

}  // namespace ascat
