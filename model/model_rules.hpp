#pragma once
/// \file model_rules.hpp
/// The rules of the ASYNC model (views: model/view.hpp): legality of the two atomic steps and
/// their effect on a configuration (docs/model.md).  The
/// simulator, the explorer and the certificate checker all go through here.

#include "geometry/configuration.hpp"
#include "model/model.hpp"
#include "model/step.hpp"

#include <optional>
#include <string>

namespace ascat {

/// Why a step is illegal, or nothing when it is legal.
using Illegal = std::optional<std::string>;

/// Checks a frame for the model: z != 0, and real z on the line.
Illegal check_frame(const Model& m, const Frame& f);

/// Look-Compute(k, frame) is legal when k exists, is idle and the frame is
/// legal.  (`local_destination`, when given, must also be real on the line.)
Illegal check_look_compute(const Configuration& c, const Model& m, const LookCompute& s);

/// Move(k, to, interrupt) is legal when k is moving (l != d), `to` lies on
/// ]l, d], interrupts only in flexible models, and with min_move delta > 0
/// the move covers at least delta unless it reaches d.
Illegal check_move(const Configuration& c, const Model& m, const MoveStep& s);

/// Effect of Look-Compute: robot k's destination becomes the global image
/// of `local_destination`.  Precondition: check_look_compute() passed.
void apply_look_compute(Configuration& c, const LookCompute& s, const Point& local_destination);

/// Effect of Move.  Precondition: check_move() passed.
void apply_move(Configuration& c, const MoveStep& s);

/// The acting robot `r` after the step (nothing else changes), for callers
/// that keep successors as their parent plus one robot.
Robot after_look_compute(const Robot& r, const LookCompute& s, const Point& local_destination);
Robot after_move(const Robot& r, const MoveStep& s);

/// Thrown by the checked wrappers below; the message is the reason.
class IllegalStep : public std::runtime_error {
public:
  explicit IllegalStep(const std::string& w) : std::runtime_error(w) {}
};

/// Checks a configuration against the model: positions real on the line.
Illegal check_configuration(const Configuration& c, const Model& m);

/// Checks a local destination of an algorithm for the model (real on the line).
Illegal check_destination(const Model& m, const Point& local_destination);

}  // namespace ascat
