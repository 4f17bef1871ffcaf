#pragma once
/// \file cdpim10.hpp
/// The SSYNC scattering algorithm of Clement, Defago, Potop-Butucaru, Izumi
/// and Messika [cdpim10], as the paper's introduction describes it, in a
/// finite-choice version: knowing n, an activated robot picks one of n^2
/// destinations of its Voronoi cell uniformly at random.
///
/// The n^2 destinations, in the robot's frame, with O the other occupied
/// locations and m^2 = min over q in O of |q|^2:
///   s u(k), k = 0, ..., n^2 - 1,
/// where u(k) = ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)), t = 1/(k + 1), are
/// distinct rational points of the unit circle (Algorithm 1's `circle`
/// sequence) and s = sqrt_lower_bound(m^2 / 9) <= m/3 (s = 1 when O is
/// empty).  On the line (view dimension 1) the unit circle has no such
/// points, so u(k) is replaced by the distinct real points 1, -1, 1/2,
/// -1/2, 1/3, ...  All destinations are at distance <= m/3 < m/2 from the
/// robot, hence strictly inside its Voronoi cell, and none is the origin.
/// The original's destinations are any n^2 points of the cell; the choice
/// above is one fixed, documented set.

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of cdpim10.  Needs n = spec.robots >= 1 (0 means
/// "not given": InputError), at most 1024 (n^2 outcomes are listed).  No
/// parameters.  Sensors: vision; weak local multiplicity
/// optional (a robot whose bit says it is alone stays; without the bit it
/// always draws).  Dimensions: 2 and 1.  Default model: the plane, vision,
/// no multiplicity, rigid, min-move 0.  Outcomes: n^2, probability 1/n^2
/// each, ceil(log2 n^2) coins (the bits indexing the choice).
/// Cost: O(n^2 + k) exact operations for k occupied locations.
AlgorithmEntry cdpim10_entry();
/// make_algorithm(cdpim10_entry(), spec): any parameter is an InputError
/// naming it.
std::unique_ptr<Algorithm> make_cdpim10(const AlgorithmSpec& spec);

}  // namespace ascat
