#pragma once
/// \file two_part_line.hpp
/// `two-part-line`: the adversary of Theorem 9 (on the line, robots with
/// vision but without multiplicity detection cannot scatter, even rigid).
/// The proof has two parts, and the scheduler plays the one the robot count
/// selects (docs/simulation.md):
///
/// Part 1, three robots A | B C with B and C on one location (`--start
/// stacks:1,2`), for a rule whose stacked robots never move toward A: B
/// computes until it decides to move, then C; the robot with the nearer
/// destination (the leader) moves there, the other one (the follower) is
/// stopped exactly on it, keeping its destination (a rigid stop); the
/// leader computes again until it decides to move, and so on (on equal
/// destinations both arrive).  B and C share a location after every round.
/// When a stacked robot gives positive probability to moving toward A (in
/// the identity frame, the schedule's, at the start), the part does not apply (figure `part1_inapplicable`) and the scheduler plays
/// `async-random`; the same when a drawn move breaks the premise later.
///
/// Part 2, two robots A (robot 0) and B (robot 1), from a configuration
/// without shared location:
///  * a rule whose global destinations depend on the frame's scale (checked
///    on B's distribution under z = 1 and z = 2) is aimed: B computes in a
///    frame z = (a - b)/u for a local outcome u, searched from the
///    identity frame's outcomes (and those of the frames found, a few
///    rounds), in which an outcome lands exactly on A; it then moves all the
///    way;
///  * a frame-invariant rule: A computes; if it decides to move toward B, to
///    t_A, it is put on hold; B computes and moves all the way, again and
///    again, until its location y admits a point x of ]A's location, t_A]
///    from which B's compute gives t_A exactly (x is solved from two
///    evaluations of B's distribution, where destinations are affine in x,
///    and verified exactly); A is stopped at x keeping its destination, B
///    computes, and on that outcome both move to t_A.  Otherwise A completes
///    its move and the schedule starts again (after 64 fruitless moves of B
///    too).
/// After a meeting the robots on the shared location compute in turn (the
/// algorithm separates them) and the schedule starts again.  Where the
/// algorithm leaves a choice among alternatives (dp09), the scheduler picks
/// the one its schedule needs: the most mass toward the other robot for A's
/// compute and B's walk, the one that reaches the aimed point for the aimed
/// computes, no mass toward A for part 1's stacked robots (the first
/// otherwise).  Fairness: A
/// computes every second aimed compute of B, and B computes after every
/// attempt in which A did not decide to move toward it.  Every frame but the
/// aiming one is the identity.  The run does not stop at APART.
///
/// Preconditions (check()): the line, vision, no multiplicity detection,
/// min-move 0, and 2 robots, or 3 robots of which exactly two share a
/// location (all idle).
/// Figures: `meetings` (steps that bring two robots to one location from a
/// configuration where all robots stand at distinct locations, moving ones
/// included), `met_again` (1 when there was one), `attempts` (part 2: the
/// schedule's starts; part 1: the computes of B and C), `hits` (computes
/// whose drawn destination is the point the schedule aimed at), `part`
/// (1 or 2), `part1_inapplicable`, `fallback` (1 once async-random plays).
/// Cost: a few distributions per step (the frame search: at most a few
/// dozen), O(n log n) each.

#include "schedulers/scheduler.hpp"

#include <memory>

namespace ascat {

/// Precondition: o.algorithm is not null.
std::unique_ptr<Scheduler> make_two_part_line(const SchedulerOptions& o);

}  // namespace ascat
