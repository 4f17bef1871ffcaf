// Configurations: collisions, APART, multiplicities.
#include "geometry/configuration.hpp"

#include <gtest/gtest.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;

Robot idle(long x, long y) { return {pt(x, y), pt(x, y)}; }

TEST(Configuration, IdleRobot) {
  EXPECT_TRUE(idle(1, 2).idle());
  EXPECT_FALSE((Robot{pt(0, 0), pt(1, 0)}).idle());
}

TEST(Configuration, CollisionAndApart) {
  const Configuration apart = {idle(0, 0), idle(1, 0), idle(0, 1)};
  EXPECT_FALSE(has_collision(apart));
  EXPECT_TRUE(is_apart(apart));
  EXPECT_EQ(max_multiplicity(apart), 1);

  const Configuration stacked = {idle(0, 0), idle(1, 0), idle(0, 0)};
  EXPECT_TRUE(has_collision(stacked));
  EXPECT_FALSE(is_apart(stacked));
  EXPECT_EQ(max_multiplicity(stacked), 2);

  // Distinct locations but one robot moving: scattered for now, not APART.
  const Configuration moving = {idle(0, 0), {pt(1, 0), pt(2, 0)}};
  EXPECT_FALSE(has_collision(moving));
  EXPECT_FALSE(is_apart(moving));

  // A moving robot paused on another robot's location is a collision.
  const Configuration passing = {idle(1, 0), {pt(1, 0), pt(2, 0)}};
  EXPECT_TRUE(has_collision(passing));

  // Destinations do not collide.
  const Configuration same_d = {{pt(0, 0), pt(5, 5)}, {pt(1, 0), pt(5, 5)}};
  EXPECT_FALSE(has_collision(same_d));
}

TEST(Configuration, Multiplicity) {
  const Configuration c = {idle(0, 0), idle(2, 0), idle(2, 0), idle(0, 0), idle(2, 0), idle(7, 7)};
  EXPECT_EQ(max_multiplicity(c), 3);
  EXPECT_EQ(robots_at(c, pt(2, 0)), 3);
  EXPECT_EQ(robots_at(c, pt(0, 0)), 2);
  EXPECT_EQ(robots_at(c, pt(7, 7)), 1);
  EXPECT_EQ(robots_at(c, pt(1, 1)), 0);
  EXPECT_EQ(occupied_locations(c), (std::vector<Point>{pt(0, 0), pt(2, 0), pt(7, 7)}));
  EXPECT_EQ(max_multiplicity({}), 0);
  EXPECT_EQ(max_multiplicity({idle(3, 3)}), 1);
}

TEST(Configuration, OnTheLine) {
  EXPECT_TRUE(on_the_line({idle(0, 0), {pt(1, 0), pt(-3, 0)}}));
  EXPECT_FALSE(on_the_line({idle(0, 0), {pt(1, 0), pt(1, 1)}}));  // a destination off the axis
  EXPECT_FALSE(on_the_line({idle(0, 1)}));
}

}  // namespace
}  // namespace ascat
