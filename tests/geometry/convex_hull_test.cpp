// Convex hull through CGAL's convex_hull_2 over the exact rationals.
#include "geometry/convex_hull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;


// The hull as a cycle starting at its lexicographically smallest vertex.
std::vector<Point> normalised(std::vector<Point> h) {
  if (h.empty()) return h;
  std::rotate(h.begin(), std::min_element(h.begin(), h.end()), h.end());
  return h;
}

TEST(ConvexHull, SquareWithInteriorAndEdgePoints) {
  const std::vector<Point> in = {pt(1, 1), pt(2, 2), pt(0, 0), pt(1, 0), pt(2, 0), pt(0, 2), pt(0, 1), pt(1, 1)};
  const std::vector<Point> expected = {pt(0, 0), pt(2, 0), pt(2, 2), pt(0, 2)};  // counter-clockwise
  EXPECT_EQ(normalised(convex_hull(in)), expected);
}

TEST(ConvexHull, RationalTriangle) {
  const std::vector<Point> in = {Point(q(1, 2), q(1, 3)), Point(q(-1, 2), q(0)), Point(q(0), q(-1, 7)),
                                 Point(q(0), q(1, 100))};
  const std::vector<Point> expected = {Point(q(-1, 2), q(0)), Point(q(0), q(-1, 7)), Point(q(1, 2), q(1, 3))};
  EXPECT_EQ(normalised(convex_hull(in)), expected);
}

TEST(ConvexHull, Degenerate) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({pt(3, 4)}), std::vector<Point>{pt(3, 4)});
  EXPECT_EQ(convex_hull({pt(3, 4), pt(3, 4), pt(3, 4)}), std::vector<Point>{pt(3, 4)});
  // Collinear points: the two extreme ones.
  EXPECT_EQ(normalised(convex_hull({pt(1, 1), pt(3, 3), pt(0, 0), pt(2, 2)})),
            (std::vector<Point>{pt(0, 0), pt(3, 3)}));
}

}  // namespace
}  // namespace ascat
