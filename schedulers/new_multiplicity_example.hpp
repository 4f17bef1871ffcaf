#pragma once
/// \file new_multiplicity_example.hpp
/// `new-multiplicity-example`: the introduction's ASYNC schedule against an
/// SSYNC algorithm whose robots move "anywhere in their Voronoi cell"
/// (dp09): two robots coming from two different stacks meet at a point no
/// robot occupied, a *new* multiplicity point, which cannot happen in SSYNC.
///
/// From a stack of 2 and a stack of 3 (`--start stacks:2,3`):
///  1. both robots of the stack of 2 compute; the scheduler picks, among the
///     algorithm's alternatives, the move nearest to the other stack.  When
///     exactly one moves (r1, destination d) it is put on hold; when none
///     moves they compute again; when both move the example has failed;
///  2. the robots of the stack of 3 compute (the move nearest to d) until
///     exactly two have decided to move (those that stay compute again; three
///     movers: failed); the first mover is r2;
///  3. r2 moves to its destination, then computes again with its updated
///     view; the scheduler suggests d (Algorithm::suggested_alternatives():
///     dp09 accepts any point strictly inside the cell) and picks it; while
///     r2 draws "stay" it computes again;
///  4. r1 and r2 both move to d: a new multiplicity point.
/// Then, and after a failure, the scheduler plays `async-random`.
/// Every compute of the schedule uses the identity frame.
///
/// Preconditions (check()): vision, an algorithm that takes suggested
/// points (its region choices), and a start of two stacks of 2 and 3 idle
/// robots.
/// Figures: `new_multiplicity_points` (1 when step 4 happened), `attempts`
/// (the computes of the schedule), `failed` (1 when a coin ruled the
/// example out, or d was not in r2's cell).
/// Cost: one set of alternatives per compute.

#include "schedulers/scheduler.hpp"

#include <memory>

namespace ascat {

/// Precondition: o.algorithm is not null.
std::unique_ptr<Scheduler> make_new_multiplicity_example(const SchedulerOptions& o);

}  // namespace ascat
