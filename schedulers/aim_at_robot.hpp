#pragma once
/// \file aim_at_robot.hpp
/// `aim-at-robot`: the adversary of Theorem 10 (blind robots without
/// multiplicity detection cannot scatter, in the line or the plane).
///
/// Robot 1, the hunter, computes in a *coincidence frame*: z = (t - p)/u for
/// the moving outcome u of its distribution of largest probability, p its
/// location and t the location of robot 0, the target; with that probability
/// its destination is t exactly.  It then moves all the way (on a hit it
/// lands on the target; on a miss it aims again from where it lands).  Every
/// second activation of the hunter, every other robot computes in the
/// identity frame and moves all the way, one after the other (fairness: the
/// proof lets the target act every k activations of the hunter).  When the
/// hunter already stands on the target it computes in the identity frame.
/// The run does not stop at APART: the theorem is about leaving it again.
///
/// Preconditions (check()): blind robots without multiplicity detection,
/// n >= 2, and a distribution with a moving outcome (every robot draws from
/// the same distribution at every activation).
/// Figures: `aims`, `hits` (aimed computes whose destination is the
/// target's location), `collisions_entered` (steps from no shared location
/// to a shared one), `first_meeting_step` (the step that first makes two
/// robots share a location after an APART configuration, the start
/// included; 0 when that never happens), `met_again` (1 when it happened).
/// Cost: one distribution per compute, O(n log n) per step.

#include "schedulers/scheduler.hpp"

#include <memory>

namespace ascat {

/// Precondition: o.algorithm is not null.
std::unique_ptr<Scheduler> make_aim_at_robot(const SchedulerOptions& o);

}  // namespace ascat
