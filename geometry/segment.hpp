#pragma once
/// \file segment.hpp
/// Exact segment predicates used by the model rules and the adversary.

#include "geometry/point.hpp"

#include <optional>

namespace ascat {

/// True when `t` lies on the closed segment [p, q].  Cost: O(1).
bool on_segment(const Point& t, const Point& p, const Point& q);

/// True when `t` lies on the half-open segment ]p, q] (p excluded, q
/// included).  Precondition-free: for p == q the set is empty.
bool in_half_open_segment(const Point& t, const Point& p, const Point& q);

/// True when the closed segments [p1, q1] and [p2, q2] share a point.
bool segments_intersect(const Point& p1, const Point& q1, const Point& p2, const Point& q2);

/// The single crossing point of two non-parallel segments that intersect,
/// or nothing (parallel, collinear or disjoint segments).
std::optional<Point> segment_crossing(const Point& p1, const Point& q1, const Point& p2,
                                      const Point& q2);

/// Parameter s in [0, 1] with t = p + s (q - p), for t on [p, q], p != q.
Rational segment_parameter(const Point& t, const Point& p, const Point& q);

}  // namespace ascat
