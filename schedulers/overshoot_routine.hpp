#pragma once
/// \file overshoot_routine.hpp
/// `overshoot-routine`: the adversary of Theorem 8 (blind robots cannot
/// scatter on the line with rigid moves, even with weak local multiplicity).
///
/// Three robots; two of them, p and q, share a location, p is idle, q is idle
/// or moving but not toward the third robot h.  routine(i) makes p compute
/// in a frame whose scale makes its move, given that it moves, longer than
/// D with probability at least 1 - 2^-(i+1), where D is the distance to h
/// (and to q's destination when q moves):
///   * p goes toward h: it is stopped exactly on h (it keeps its
///     destination beyond h), and the stack {h, p} goes on with routine(i+1);
///     when h is itself moving (away from p: it was q before), h first
///     completes its move and p is stopped at h's destination (D covers it),
///     so that the new stack has an idle robot, as routine(i+1) assumes;
///   * p goes away from h and q is idle: routine(i+1) (q is now the idle one);
///   * p goes away from h and q moves: the one with the nearer destination
///     reaches it, the other is stopped exactly there: routine(i+1);
///   * p stays: p computes again, same i.
/// When an assumption fails (p went toward h but stops short of it) the
/// routine aborts and the scheduler plays `async-random` from there.  No step
/// interrupts, so the schedule is rigid.  The run goes on to --max-steps or
/// APART; with probability at least prod_{i>=0}(1 - 2^-(i+1)) > 0.28 it
/// never scatters.
///
/// Preconditions (check()): the line, blind robots, exactly 3 robots, a
/// start where exactly two robots share a location, one of them idle and
/// the other not moving toward the third (`--start stacks:1,2`).
/// Figures: `routine_level` (the i reached), `aborted` (0 or 1),
/// `unscattered` (1 when the last configuration is not APART).
/// Cost: one distribution per compute; the coordinates grow geometrically
/// with the level (their size in bits is linear in it).

#include "schedulers/scheduler.hpp"

#include <memory>

namespace ascat {

/// Precondition: o.algorithm is not null.
std::unique_ptr<Scheduler> make_overshoot_routine(const SchedulerOptions& o);

}  // namespace ascat
