#pragma once
/// \file dissemination.hpp
/// `dissemination`: the schedule of the Section 6 lower bound (flexible
/// scattering on the line with vision and weak local multiplicity costs
/// Omega(n^2) coins when a robot tosses a coin at every new destination).
///
/// From n robots idle at one point (the origin):
///  1. every robot computes; a side is taken where at least n/2 robots go
///     (the right on a tie), and p on that side at half the nearest of
///     their destinations, so that all of them would cross p;
///  2. k = floor(s/2) of those s robots are *disseminated*: each is moved and
///     interrupted at p (j+1)/(k+1), j = 0..k-1; the other s - k are held
///     at the origin (moving, not moved);
///  3. each held robot q in turn travels toward p in stops: it is paused
///     exactly on the nearest disseminated robot q* ahead of it that it has
///     not met yet; q* (now on a multiplicity point) computes, and moves to
///     its destination if that lies strictly between the origin and p,
///     otherwise it is interrupted halfway, or a half of that, ... strictly
///     inside; when no robot is left ahead, q is interrupted at p.
/// So each disseminated robot computes once per held robot: k (s - k) >=
/// n^2/16 computes on a multiplicity point.  Then the scheduler plays
/// `async-random` until APART or --max-steps.  Identity frames throughout.
///
/// Preconditions (check()): the line, vision, weak local multiplicity,
/// flexible moves with min-move 0, n >= 4 robots idle at one location.
/// Figures: `coins` (the coins of the outcomes drawn during steps 1-3),
/// `computes_on_multiplicity` (computes of steps 1-3 by a robot that shares
/// its location), `disseminated` (k), `held` (s - k), `aborted` (1 when
/// fewer than 2 robots went to either side, so that no schedule was made).
/// Cost: O(n) per step of steps 1-3, plus one distribution per compute.

#include "schedulers/scheduler.hpp"

#include <memory>

namespace ascat {

/// Precondition: o.algorithm is not null.
std::unique_ptr<Scheduler> make_dissemination(const SchedulerOptions& o);

}  // namespace ascat
