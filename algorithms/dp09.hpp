#pragma once
/// \file dp09.hpp
/// The SSYNC scattering algorithm of Dieudonne and Petit [dp09], as the
/// paper's introduction describes it, in a finite-choice version: an
/// activated robot tosses one coin; on 0 it stays, on 1 it moves to "an
/// arbitrary point of its Voronoi cell".  The arbitrary point is the
/// scheduler's: alternatives() returns one distribution {1/2: origin,
/// 1/2: c} per candidate c, and the adversary picks one.
///
/// Candidates, in the robot's frame, with O the other occupied locations:
///  * O empty: the four unit points (1,0), (0,1), (-1,0), (0,-1);
///  * otherwise, with m^2 = min over q in O of |q|^2: for every q in O,
///    lambda in {1/3, 2/5} and w in {1, i, -1, -i}, c = (lambda m^2 / |q|^2) w q,
///    a point at distance lambda m^2 / |q| <= lambda m from the robot, in the
///    direction of q turned by a multiple of a quarter turn;
///  * with `candidates=pairs`, also for every pair {q, q'} of O with
///    q + q' != 0: c = s (q + q'), s = sqrt_lower_bound(m^2 / (9 |q + q'|^2)),
///    so that |c| <= m/3.
///  * and, through suggested_alternatives(), any point the scheduler
///    suggests that lies strictly inside the Voronoi cell (the explorer
///    suggests the points of interest: other robots' destinations, ...).
/// Every own candidate is within 2m/5 < m/2 of the robot, hence strictly
/// inside its Voronoi cell.  Candidates are deduplicated and sorted (Point's
/// lexicographic order), so the alternatives come in a deterministic order.
/// On the line (view dimension 1) only the real candidates are kept
/// (w in {1, -1}; unit points (1,0) and (-1,0)).
///
/// The basic candidate set is invariant under similarities of the frame
/// (it turns, scales and mirrors with the view), so the scheduler's frame
/// does not change it; the pair candidates are invariant under rotations
/// and mirrors but, through sqrt_lower_bound, not exactly under scalings.

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of dp09.  Parameter `candidates`: `basic` (default)
/// or `pairs` (adds the pair candidates above).
/// Sensors: vision; weak local multiplicity optional: a robot whose bit says
/// it is alone stays, a robot without the bit always tosses (as in the
/// original).  Dimensions: 2 and 1.
/// Default model: the plane, vision, no multiplicity, rigid, min-move 0.
/// Alternatives: 8 |O| (basic) plus |O|(|O|-1)/2 (pairs) at most, each a
/// two-outcome distribution with one coin.  Cost: O(k^2 log k) for k
/// occupied locations (sorting the candidates).
AlgorithmEntry dp09_entry();
/// make_algorithm(dp09_entry(), spec): another parameter or another value
/// of `candidates` is an InputError naming it.
std::unique_ptr<Algorithm> make_dp09(const AlgorithmSpec& spec);

}  // namespace ascat
