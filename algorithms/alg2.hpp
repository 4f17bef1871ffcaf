#pragma once
/// \file alg2.hpp
/// Algorithm 2 of the paper (flexible ASYNC scattering on the line,
/// Section 5.1).  A robot alone on its location stays.  A robot in a stack
/// tosses one coin: when every robot shares its location it moves one unit
/// (the scheduler's unit) right or left; otherwise it moves right or left by
/// u/3, u being the distance to the nearest other occupied location.

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of Algorithm 2.  No parameters.
/// Sensors: vision + weak local multiplicity.  Dimension: 1 only.
/// Default model: the line, vision, weak-local, flexible, min-move 0.
/// Outcomes: two, 1/2 each, one coin; exact and finite.
/// Cost of one Compute: O(k) exact comparisons for k occupied locations.
AlgorithmEntry alg2_entry();
/// make_algorithm(alg2_entry(), spec): any parameter is an InputError
/// naming it.
std::unique_ptr<Algorithm> make_alg2(const AlgorithmSpec& spec);

}  // namespace ascat
