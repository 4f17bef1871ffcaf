#pragma once
/// \file scheduler.hpp
/// Simulation schedulers: the adversary's side when it plays one run
/// (rather than all of them, as the explorer does).  A scheduler may keep
/// memory (schedulers are functions of the whole history in the paper).

#include "algorithms/algorithm.hpp"
#include "geometry/configuration.hpp"
#include "model/model.hpp"
#include "model/step.hpp"
#include "schedulers/rng.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ascat {

/// The frames a random scheduler draws from.
enum class FrameFamily {
  identity,   ///< z = 1, direct
  rotations,  ///< z in {1, i, -1, -i}, either handedness (on the line: +-1)
  random,     ///< z = a + bi with a, b in [-3, 3] not both 0, either handedness (line: b = 0)
};
FrameFamily parse_frame_family(const std::string& s);  ///< throws InputError
std::string to_string(FrameFamily f);

/// Draws a frame of `family` for `model`.
Frame draw_frame(FrameFamily family, const Model& model, Rng& rng);

class Scheduler {
public:
  virtual ~Scheduler() = default;
  virtual std::string name() const = 0;
  /// The next atomic step in `c`.  Every step returned is legal for `m`
  /// (checked again by the simulator).  Precondition: n >= 1.
  virtual Step next(const Configuration& c, const Model& m, Rng& rng) = 0;
  /// Resolves an algorithm's scheduler choice among `n` alternatives.
  virtual std::size_t choose_alternative(std::size_t n, Rng& rng) { return n > 1 ? rng.uniform(n) : 0; }
  /// The same, seeing the alternatives (the algorithm's, then those of
  /// suggested_points(), in the robot's local frame) of the compute `next()`
  /// returned last.  Default: choose_alternative(alts.size(), rng), so the
  /// schedulers that ignore the destinations draw exactly as before.
  /// Precondition: `alts` is not empty.
  virtual std::size_t choose_alternative(const std::vector<Distribution>& alts, Rng& rng) {
    return choose_alternative(alts.size(), rng);
  }
  /// Local points (in the frame of the compute `next()` returned last) that
  /// the scheduler suggests for the algorithm's region choices
  /// (Algorithm::suggested_alternatives(), dp09's Voronoi cell): their
  /// distributions are appended to the alternatives.  Default: none.
  virtual std::vector<Point> suggested_points(const Configuration& c, const Model& m, const LookCompute& lc) {
    return {};
  }

  /// Checks the scheduler's hypotheses on the start and the model, before any
  /// output: throws InputError naming `--scheduler NAME` and the unmet
  /// hypothesis (a theorem's setting).  Default: nothing to check.
  virtual void check(const Configuration& start, const Model& m) const {}
  /// Whether the run ends when it reaches APART.  False for the schedulers
  /// whose theorem is about leaving APART again (the run then goes on to
  /// --max-steps).  Default: true.
  virtual bool stops_at_apart() const { return true; }
  /// Called by the simulator after each applied step: `after` is the new
  /// configuration, `drawn` the outcome of a compute (nullptr for a move).
  /// Default: nothing.
  virtual void observe(const Step& step, const Outcome* drawn, const Configuration& after) {}

  /// The run's figures, name -> value, in a fixed order and with the same
  /// names from the first step on (a fresh scheduler lists them with their
  /// initial values).  Empty for the schedulers without figures.
  using Figures = std::vector<std::pair<std::string, double>>;
  virtual Figures figures() const { return {}; }
};

struct SchedulerOptions {
  FrameFamily frames = FrameFamily::random;
  /// The algorithm the robots run, for the theorem schedulers, which read
  /// its exact distributions as a black box (never null for them; the
  /// others ignore it).  Not owned: it outlives the scheduler.
  const Algorithm* algorithm = nullptr;
  /// How far they enumerate an infinite distribution.
  Expansion expansion;
};

/// `fsync`, `ssync`, `async-random`, `round-robin`, and the theorem
/// schedulers (`aim-at-robot`, `overshoot-routine`, `new-multiplicity-example`,
/// `dissemination`, `two-part-line`: docs/simulation.md); throws InputError for another
/// name, or for a theorem scheduler without `o.algorithm`.
std::unique_ptr<Scheduler> make_scheduler(const std::string& name, const SchedulerOptions& o);

/// The names make_scheduler() accepts.
const char* scheduler_names();

/// The `async-random` scheduler, which the theorem schedulers play once
/// their schedule is over or has aborted.
std::unique_ptr<Scheduler> make_async_random(const SchedulerOptions& o);

}  // namespace ascat
