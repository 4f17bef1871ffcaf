#pragma once
/// \file alg3.hpp
/// Algorithm 3 of the paper (flexible ASYNC scattering in the plane,
/// Section 5.2), rationalised.  A robot alone on its location stays.  When
/// every robot shares its location it moves one unit East, North, West or
/// South (two coins).  Otherwise, with P the convex hull of the occupied
/// locations and G its centre, it moves by at most u/3 along one of
/// theta + a, theta - a, -theta + a, -theta - a (two coins, 1/4 each;
/// equal destinations merged), where theta is the angle of GA in the robot's
/// frame and u the distance from the robot's homothety of P about G to the
/// nearest other robot's homothety or to G.
///
/// Rationalised (docs/algorithms.md, "Decisions and deviations"), each point documented in
/// alg3.cpp and docs/algorithms.md:
///  * G is the mean of the hull's vertices (the paper's "barycenter" of P,
///    read as the vertex centroid, which is rational and also defined when
///    the hull is a segment);
///  * the angle a is the Pythagorean angle 2 atan(3/19) ~ 17.94 deg instead
///    of pi/10 = 18 deg, i.e. the rotation R = (176 + 57i)/185;
///  * the step length is sigma |GA| with sigma = sqrt_lower_bound(u^2 /
///    (9 |GA|^2)), so that 16/17 u/3 <= step <= u/3 exactly;
///  * a robot standing on G (where the paper's u is 0 and theta undefined)
///    moves along e_x (theta = 0) by at most a third of the distance to the
///    nearest other homothety.

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of Algorithm 3.  No parameters.
/// Sensors: vision + weak local multiplicity.  Dimension: 2 only.
/// Default model: the plane, vision, weak-local, flexible, min-move 0.
/// Outcomes: at most four, exact and finite, two coins.
/// Cost of one Compute: O(k log k) for the hull of k occupied locations plus
/// O(k h) exact operations for the gauges (h hull vertices).
AlgorithmEntry alg3_entry();
/// make_algorithm(alg3_entry(), spec): any parameter is an InputError
/// naming it.
std::unique_ptr<Algorithm> make_alg3(const AlgorithmSpec& spec);

}  // namespace ascat
