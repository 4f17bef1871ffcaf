#pragma once
/// \file simulator.hpp
/// Plays one run: a scheduler against the algorithm's coins, until APART or
/// a step limit.

#include "algorithms/algorithm.hpp"
#include "engine/io/json_io.hpp"
#include "engine/io/monitor.hpp"
#include "geometry/configuration.hpp"
#include "schedulers/scheduler.hpp"

#include <cstdint>
#include <functional>
#include <optional>

namespace ascat {

struct SimulationOptions {
  std::size_t max_steps = 100000;  ///< atomic steps at most
  Expansion expansion;             ///< first enumeration of infinite distributions
  /// Deadline, Ctrl-C and memory limit (optional; shared by the runs of a
  /// command): polled at every step and inside the algorithm's
  /// distributions, so that a limit stops a run within milliseconds, even
  /// in the middle of an enumeration of 2^20 outcomes.
  Monitor* monitor = nullptr;
};

struct RunResult {
  std::uint64_t seed = 0;
  /// The final configuration is APART: the run reached APART (a safe zone
  /// for the paper's algorithms) or, under a scheduler that does not stop
  /// there (Scheduler::stops_at_apart()), ended in APART.
  bool scattered = false;
  std::size_t steps = 0;      ///< atomic steps taken
  std::size_t computes = 0;   ///< Look-Compute steps
  std::size_t rounds = 0;     ///< complete rounds (paper, Section 6)
  Rational coins{0};          ///< sum of the outcomes' expected coin counts
  bool exact = true;          ///< false when an inexact (simulation-only) distribution was drawn
  std::size_t collision_steps = 0;     ///< steps after which two robots share a location
  std::size_t collisions_entered = 0;  ///< steps from no shared location to a shared one
  Scheduler::Figures figures;          ///< the scheduler's figures at the end of the run
  Configuration final_configuration;
  /// Set when the monitor stopped the run (time-limit, memory-limit,
  /// interrupted): the figures are those of the steps completed before it.
  std::optional<StopReason> stopped;
};

/// One trace record per atomic step (JSON lines): step number, robot, kind,
/// frame and the chosen outcome (compute), or the stop (move).
using TraceSink = std::function<void(const Json&)>;

/// Runs from `start` until APART (when the scheduler stops there) or
/// `options.max_steps`.  Every step the scheduler proposes is checked against
/// the model rules; an illegal one throws IllegalStep (a scheduler bug).
/// The scheduler's suggested points become alternatives of the compute
/// (Algorithm::suggested_alternatives()), and it sees every applied step
/// (Scheduler::observe()).
/// A limit of `options.monitor` ends the run early (RunResult::stopped).
/// Precondition: check_model(algorithm, model) passed.  Cost: O(steps * n log n)
/// plus the algorithm's own cost per compute.
RunResult simulate(const Configuration& start, const Model& model, const Algorithm& algorithm,
                   Scheduler& scheduler, Rng& rng, const SimulationOptions& options,
                   const TraceSink& trace = nullptr);

}  // namespace ascat
