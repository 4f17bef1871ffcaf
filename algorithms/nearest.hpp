#pragma once
/// \file nearest.hpp
/// A family of view-based candidate algorithms for the impossibility cells
/// (docs/algorithms.md, "nearest"): a robot looks at the nearest other
/// occupied location q and, with probabilities p, a and 1 - p - a, moves
/// toward it, away from it, or stays.  The step is f |q| (`--step
/// fraction`, scale-free) or one unit of the robot's frame (`--step unit`).
///
/// In the robot's frame (the robot at the origin), with O the other
/// occupied locations and N the nearest ones (least |q|^2):
///  * the bit, when the model has it, says "alone": stay (no coin);
///  * O empty (the whole swarm is on the robot's location): (1,0) and
///    (-1,0) with (p + a)/2 each, the origin with 1 - p - a;
///  * on the line (view dimension 1), N has one or two points (one each
///    side); each q of N gets its share 1/|N| of the moving mass: toward
///    f q with p/|N|, away -f q with a/|N| (so a tie sends (p + a)/2 to
///    each side);
///  * in the plane, q is the lexicographically smallest point of N: toward
///    f q with p, away -f q with a;
///  * the rest, 1 - p - a: the origin.
/// With `--step unit` the destinations are s q and -s q, s =
/// sqrt_lower_bound(1/|q|^2) (exactly 1/|q| on the line and when |q| is
/// rational; otherwise a point of length in [16/17, 1]); f is not used.
/// Outcomes with probability 0 are left out; equal destinations merged.

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of nearest.  Parameters: `fraction` (rational > 0,
/// default 1/3), `toward` (rational in [0, 1], default 1/2), `away`
/// (rational in [0, 1], default 1/2, toward + away <= 1), `step`
/// (fraction|unit, default fraction).  Sensors: vision; weak local
/// multiplicity optional (with the bit a robot alone stays; without, it
/// always draws).  Dimensions: 1 and 2.  Default model: the line, vision, no
/// multiplicity, rigid, min-move 0 (the setting of the paper's line
/// impossibility without multiplicity detection).  Outcomes: at most 3,
/// ceil(log2 k) coins each for k outcomes; exact and finite.  The factory
/// throws InputError naming the option for a value out of range or
/// malformed.  Cost of one Compute: O(k) exact operations for k occupied
/// locations.
AlgorithmEntry nearest_entry();
/// make_algorithm(nearest_entry(), spec).
std::unique_ptr<Algorithm> make_nearest(const AlgorithmSpec& spec);

}  // namespace ascat
