// Exact segment predicates.
#include "geometry/segment.hpp"

#include <gtest/gtest.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;


TEST(OnSegment, ClosedSegment) {
  const Point p = pt(0, 0), s = pt(4, 2);
  EXPECT_TRUE(on_segment(p, p, s));
  EXPECT_TRUE(on_segment(s, p, s));
  EXPECT_TRUE(on_segment(pt(2, 1), p, s));
  EXPECT_TRUE(on_segment(Point(q(1, 3), q(1, 6)), p, s));
  EXPECT_FALSE(on_segment(pt(6, 3), p, s));    // collinear, beyond s
  EXPECT_FALSE(on_segment(pt(-2, -1), p, s));  // collinear, before p
  EXPECT_FALSE(on_segment(pt(2, 2), p, s));    // off the line
  EXPECT_FALSE(on_segment(Point(q(2), q(1) + q(1, 1000000)), p, s));
  // A degenerate segment is a point.
  EXPECT_TRUE(on_segment(pt(1, 1), pt(1, 1), pt(1, 1)));
  EXPECT_FALSE(on_segment(pt(1, 2), pt(1, 1), pt(1, 1)));
}

TEST(InHalfOpenSegment, ExcludesStartIncludesEnd) {
  const Point p = pt(1, 1), s = pt(3, 1);
  EXPECT_FALSE(in_half_open_segment(p, p, s));
  EXPECT_TRUE(in_half_open_segment(s, p, s));
  EXPECT_TRUE(in_half_open_segment(pt(2, 1), p, s));
  EXPECT_FALSE(in_half_open_segment(pt(4, 1), p, s));
  EXPECT_FALSE(in_half_open_segment(pt(2, 2), p, s));
  // ]p, p] is empty.
  EXPECT_FALSE(in_half_open_segment(p, p, p));
}

TEST(SegmentsIntersect, Cases) {
  // Proper crossing (an X).
  EXPECT_TRUE(segments_intersect(pt(0, 0), pt(2, 2), pt(0, 2), pt(2, 0)));
  // Touching at an endpoint.
  EXPECT_TRUE(segments_intersect(pt(0, 0), pt(1, 1), pt(1, 1), pt(3, 0)));
  // T: an endpoint in the interior of the other.
  EXPECT_TRUE(segments_intersect(pt(0, 0), pt(4, 0), pt(2, 0), pt(2, 5)));
  // Collinear overlapping, collinear disjoint.
  EXPECT_TRUE(segments_intersect(pt(0, 0), pt(3, 0), pt(2, 0), pt(5, 0)));
  EXPECT_FALSE(segments_intersect(pt(0, 0), pt(1, 0), pt(2, 0), pt(5, 0)));
  // Parallel disjoint.
  EXPECT_FALSE(segments_intersect(pt(0, 0), pt(2, 0), pt(0, 1), pt(2, 1)));
  // Non-parallel, the lines cross outside the segments.
  EXPECT_FALSE(segments_intersect(pt(0, 0), pt(2, 0), pt(3, 1), pt(3, -1)));
  EXPECT_FALSE(segments_intersect(pt(0, 0), pt(1, 1), pt(3, 0), pt(2, 1)));
  // Symmetric.
  EXPECT_TRUE(segments_intersect(pt(0, 2), pt(2, 0), pt(0, 0), pt(2, 2)));
  // A degenerate segment (a point) on the other one.
  EXPECT_TRUE(segments_intersect(pt(1, 0), pt(1, 0), pt(0, 0), pt(2, 0)));
  EXPECT_FALSE(segments_intersect(pt(1, 1), pt(1, 1), pt(0, 0), pt(2, 0)));
}

TEST(SegmentCrossing, Cases) {
  auto x = segment_crossing(pt(0, 0), pt(2, 2), pt(0, 2), pt(2, 0));
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(*x, pt(1, 1));
  // Rational crossing: (0,0)-(3,1) and (1,0)-(1,5) meet at (1, 1/3).
  x = segment_crossing(pt(0, 0), pt(3, 1), pt(1, 0), pt(1, 5));
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(*x, Point(q(1), q(1, 3)));
  // Meeting at an endpoint still crosses.
  x = segment_crossing(pt(0, 0), pt(1, 1), pt(1, 1), pt(3, 0));
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(*x, pt(1, 1));
  EXPECT_FALSE(segment_crossing(pt(0, 0), pt(2, 0), pt(0, 1), pt(2, 1)));  // parallel
  EXPECT_FALSE(segment_crossing(pt(0, 0), pt(3, 0), pt(1, 0), pt(5, 0)));  // collinear
  EXPECT_FALSE(segment_crossing(pt(0, 0), pt(2, 0), pt(3, 1), pt(3, -1))); // lines cross outside
}

TEST(SegmentParameter, Values) {
  EXPECT_EQ(segment_parameter(pt(0, 0), pt(0, 0), pt(4, 2)), 0);
  EXPECT_EQ(segment_parameter(pt(4, 2), pt(0, 0), pt(4, 2)), 1);
  EXPECT_EQ(segment_parameter(pt(1, 0), pt(-1, 0), pt(3, 0)), q(1, 2));
  EXPECT_EQ(segment_parameter(Point(q(1), q(1, 2)), pt(0, 0), pt(4, 2)), q(1, 4));
}

}  // namespace
}  // namespace ascat
