#pragma once
/// \file scheduler.hpp
/// Simulation schedulers: the adversary's side when it plays one run
/// (rather than all of them, as the explorer does).  A scheduler may keep
/// memory (schedulers are functions of the whole history in the paper).

#include "geometry/configuration.hpp"
#include "model/model.hpp"
#include "model/step.hpp"
#include "schedulers/rng.hpp"

#include <memory>
#include <string>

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
};

struct SchedulerOptions {
  FrameFamily frames = FrameFamily::random;
};

/// `fsync`, `ssync`, `async-random`, `round-robin`; throws InputError for
/// another name.
std::unique_ptr<Scheduler> make_scheduler(const std::string& name, const SchedulerOptions& o);

/// The names make_scheduler() accepts.
const char* scheduler_names();

}  // namespace ascat
