#pragma once
/// \file voronoi_choices.hpp
/// What the SSYNC scattering algorithms of the introduction (dp09, cdpim10,
/// bt17) share: their model, and exact destinations strictly inside the
/// robot's Voronoi cell.

#include "algorithms/algorithm.hpp"

#include <optional>

namespace ascat {

/// Vision, multiplicity optional, the plane and the line; their own model
/// is the plane with vision, no multiplicity, rigid moves, min-move 0.
Requirements voronoi_requirements();

/// m^2 = the least squared distance from the robot (the origin of its view)
/// to another occupied location, or nothing when it sees no other one.
std::optional<Rational> nearest_squared_distance(const View& view);

/// A radius s with s <= m/3 (sqrt_lower_bound(m^2/9)), or 1 when no other
/// location is in sight.  Every point within s of the robot is strictly
/// inside its Voronoi cell: for another location q, |x - q| >= |q| - |x| >=
/// 2m/3 > |x|.
Rational voronoi_radius(const View& view);

/// The k-th direction: a rational point of the unit circle in the plane
/// (u(k) of the circle sequence), a point of [-1, 1] \ {0} on the line
/// (1, -1, 1/2, -1/2, ...).  Pairwise distinct, never the origin.
Point voronoi_direction(std::size_t k, int dimension);

}  // namespace ascat
