#pragma once
/// \file game_analysis.hpp
/// The quantitative analyses of one explored game, run: the exploration
/// with every robot active and no goal, then the probability of not being
/// scattered within a horizon and the expected coins and rounds until
/// APART, all under one monitor (deadline, memory limit, Ctrl-C).  This is
/// what `ascat analyze` runs between its options and its report
/// (docs/analysis.md).

#include "engine/analysis/expected_cost.hpp"
#include "engine/analysis/horizon_probability.hpp"
#include "engine/explore/explorer.hpp"

#include <atomic>
#include <chrono>
#include <optional>
#include <string>

namespace ascat {

/// Which analyses run.
enum class Measure { probability, coins, rounds, all };
Measure parse_measure(const std::string& s);  ///< "probability" | "coins" | "rounds" | "all"; throws InputError
std::string to_string(Measure m);

/// What the command line asked.  The algorithm is borrowed.
struct AnalysisRequest {
  const Algorithm* algorithm = nullptr;
  Model model;
  Expansion expansion;
  Configuration start;
  ProposalOptions proposals;  ///< `active` must be empty: fairness needs every robot
  Quotient quotient = Quotient::similarity;
  ArithmeticPath arithmetic = ArithmeticPath::integer_first;
  ExplorationLimits limits;
  bool progress = true;                          ///< progress lines on stderr
  const std::atomic<bool>* interrupt = nullptr;  ///< set by a SIGINT handler
  /// The deadline (limits.time_limit) counts from here.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::size_t horizon = 20;
  Measure measure = Measure::all;
  /// Threads of the end-component analyses (EndComponentOptions::threads);
  /// the result is the same for any number.
  std::size_t threads = 1;
};

struct AnalysisOutcome {
  ExplorationStats stats;
  /// Every state reachable is explored and no action escapes.
  bool complete = false;
  /// The limit that stopped the run (time, memory, Ctrl-C), else the
  /// exploration's stop; `stopped_in` says where: "search", "probability",
  /// "coins", "rounds", or empty.
  StopReason stop = StopReason::complete;
  std::string stopped_in;
  /// Every action of every explored APART state leads to APART states: the
  /// assumption of the analyses holds in the explored game.
  bool apart_safe = true;
  std::optional<HorizonProbability> probability;  ///< when asked and not stopped
  std::optional<ExpectedCost> coins, rounds;      ///< when asked and not stopped
  std::size_t round_states = 0;                   ///< states of the round product, when built
  std::size_t peak_memory_bytes = 0;
  bool default_memory = false;
};

/// Runs `r`: explores the whole game from r.start, then the analyses asked
/// for, in the order probability, coins, rounds.  A time, memory or
/// interrupt limit stops the exploration (the analyses then run on the
/// explored part, except after a deadline or Ctrl-C) or an analysis (the
/// later ones do not run).  Rounds need at most kRoundProductMaxRobots
/// robots (otherwise not_available).  Cost: the exploration's, then
/// those of horizon_probability(), expected_cost() and round_product().
AnalysisOutcome run_analysis(const AnalysisRequest& r);

}  // namespace ascat
