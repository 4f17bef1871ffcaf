#pragma once
/// \file robot_subsets.hpp
/// The sets of active robots a path search tries when it looks for the
/// fewest robots first.

#include "geometry/configuration.hpp"

#include <vector>

namespace ascat {

/// The non-empty subsets of the robots of `start`, by size and then in
/// lexicographic order, keeping one subset per class of subsets that a
/// permutation of robots with identical start states (equal l and equal d)
/// maps onto each other: within each class of identical robots, a subset
/// holds the first ones in label order.  Such a permutation maps the start
/// onto itself, algorithms are anonymous and the path questions see labels
/// only through the start, so one search answers for the whole class.  The
/// last subset is all robots.  Cost: O(2^n n); n <= 20 (precondition).
std::vector<std::vector<int>> fewest_robots_first(const Configuration& start);

}  // namespace ascat
