#pragma once
/// \file bt17.hpp
/// The SSYNC scattering algorithm of Bramas and Tixeuil [bt17], as the
/// paper's introduction describes it, in a finite-choice version: without
/// knowing n, an activated robot picks uniformly one of f destinations of
/// its Voronoi cell, f depending on what it sees.
///
/// Here f = k + 1 with k >= 1 the number of occupied locations it sees
/// (itself included), so f >= 2.  The f destinations, in the robot's frame,
/// with O the other occupied locations and m^2 = min over q in O of |q|^2:
/// the origin (stay) and s u(j), j = 0, ..., f - 2, where u(j) = ((1 -
/// t^2)/(1 + t^2), 2t/(1 + t^2)), t = 1/(j + 1) (distinct rational points of
/// the unit circle; on the line, view dimension 1, the real points 1, -1,
/// 1/2, -1/2, ...) and s = sqrt_lower_bound(m^2 / 9) <= m/3 (s = 1 when O
/// is empty).  Every destination is within m/3 < m/2 of the robot, hence
/// strictly inside its Voronoi cell.  The original's choice of f and of the
/// points is more refined; this fixed set keeps its shape (a number of
/// choices growing with the observed configuration, the robot's own
/// location among them).

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of bt17.  No parameters.
/// Sensors: vision; weak local multiplicity optional (a robot whose bit says
/// it is alone stays; without the bit it always draws).  Dimensions: 2 and
/// 1.  Default model: the plane, vision, no multiplicity, rigid, min-move 0.
/// Outcomes: f, probability 1/f each, ceil(log2 f) coins (the bits indexing
/// the choice).  Cost: O(k) exact operations for k occupied locations.
AlgorithmEntry bt17_entry();
/// make_algorithm(bt17_entry(), spec): any parameter is an InputError
/// naming it.
std::unique_ptr<Algorithm> make_bt17(const AlgorithmSpec& spec);

}  // namespace ascat
