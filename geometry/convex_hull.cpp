#include "geometry/convex_hull.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <iterator>

namespace ascat {

using Kernel = CGAL::Simple_cartesian<Rational>;

std::vector<Point> convex_hull(const std::vector<Point>& points) {
  std::vector<Kernel::Point_2> in;
  in.reserve(points.size());
  for (const Point& p : points) in.emplace_back(p.x, p.y);
  std::vector<Kernel::Point_2> out;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  std::vector<Point> hull;
  hull.reserve(out.size());
  for (const auto& q : out) hull.emplace_back(q.x(), q.y());
  return hull;
}

}  // namespace ascat
