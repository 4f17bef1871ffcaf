#pragma once
/// \file configuration.hpp
/// A configuration: `n` labelled robots, each a pair (location, destination).
/// This is the whole game state (docs/model.md): frames are not state.

#include "geometry/point.hpp"

#include <vector>

namespace ascat {

/// One robot: location `l` and destination `d`; idle when they are equal.
struct Robot {
  Point l;
  Point d;
  bool idle() const { return l == d; }
  friend bool operator==(const Robot& a, const Robot& b) { return a.l == b.l && a.d == b.d; }
  friend bool operator!=(const Robot& a, const Robot& b) { return !(a == b); }
};

/// Robots in label order 0 .. n-1.  Labels matter (fairness is per robot).
using Configuration = std::vector<Robot>;

/// Sorted, duplicate-free list of the occupied locations.
std::vector<Point> occupied_locations(const Configuration& c);

/// Number of robots at `p`.
int robots_at(const Configuration& c, const Point& p);

/// Collision: two robots share a location.  Cost: O(n log n).
bool has_collision(const Configuration& c);

/// APART (paper, Section 2): all locations distinct and every robot idle.
bool is_apart(const Configuration& c);

/// The largest number of robots sharing one location.
int max_multiplicity(const Configuration& c);

/// True when every point lies on the real axis.
bool on_the_line(const Configuration& c);

}  // namespace ascat
