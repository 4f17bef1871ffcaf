#pragma once
/// \file convex_hull.hpp
/// Convex hull through the CGAL kernel `Simple_cartesian<Exact_rational>`.
/// This is the only translation unit of geometry/ that instantiates CGAL
/// algorithms, to keep the build lean.

#include "geometry/point.hpp"

#include <vector>

namespace ascat {

/// Vertices of the convex hull of `points` in counter-clockwise order,
/// without collinear points on edges (CGAL's `convex_hull_2`).  Repeated
/// points are allowed.  Cost: O(n log n) exact comparisons.
std::vector<Point> convex_hull(const std::vector<Point>& points);

}  // namespace ascat
