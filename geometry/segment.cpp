#include "geometry/segment.hpp"

#include <cassert>

namespace ascat {

bool on_segment(const Point& t, const Point& p, const Point& q) {
  if (sgn(cross(q - p, t - p)) != 0) return false;
  // Collinear: inside the bounding range along the segment.
  return sgn(dot(t - p, t - q)) <= 0;
}

bool in_half_open_segment(const Point& t, const Point& p, const Point& q) {
  return t != p && p != q && on_segment(t, p, q);
}

namespace {
int orientation(const Point& a, const Point& b, const Point& c) { return sgn(cross(b - a, c - a)); }
}  // namespace

bool segments_intersect(const Point& p1, const Point& q1, const Point& p2, const Point& q2) {
  const int o1 = orientation(p1, q1, p2), o2 = orientation(p1, q1, q2);
  const int o3 = orientation(p2, q2, p1), o4 = orientation(p2, q2, q1);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) {
    if (o1 != 0 || o2 != 0) return true;
  }
  return on_segment(p2, p1, q1) || on_segment(q2, p1, q1) || on_segment(p1, p2, q2) ||
         on_segment(q1, p2, q2);
}

std::optional<Point> segment_crossing(const Point& p1, const Point& q1, const Point& p2,
                                      const Point& q2) {
  const Point r = q1 - p1, s = q2 - p2;
  const Rational den = cross(r, s);
  if (sgn(den) == 0) return std::nullopt;
  // p1 + t r = p2 + u s  =>  t = (p2 - p1) x s / (r x s), u = (p2 - p1) x r / (r x s).
  const Rational t = cross(p2 - p1, s) / den;
  const Rational u = cross(p2 - p1, r) / den;
  if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
  return p1 + t * r;
}

Rational segment_parameter(const Point& t, const Point& p, const Point& q) {
  assert(p != q);
  return dot(t - p, q - p) / norm2(q - p);
}

}  // namespace ascat
