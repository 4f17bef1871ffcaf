#include "engine/search/robot_subsets.hpp"

#include <gtest/gtest.h>

#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;

using Sets = std::vector<std::vector<int>>;

TEST(FewestRobotsFirst, StacksKeepTheFirstRobotsOfEachStack) {
  // stacks:2,3 -- robots 0, 1 at one point, 2, 3, 4 at another.
  const Robot a{pt(0, 0), pt(0, 0)}, b{pt(1, 0), pt(1, 0)};
  const Configuration stacks{a, a, b, b, b};
  EXPECT_EQ(fewest_robots_first(stacks), (Sets{{0}, {2},
                                               {0, 1}, {0, 2}, {2, 3},
                                               {0, 1, 2}, {0, 2, 3}, {2, 3, 4},
                                               {0, 1, 2, 3}, {0, 2, 3, 4},
                                               {0, 1, 2, 3, 4}}));
}

TEST(FewestRobotsFirst, DistinctRobotsGiveEverySubset) {
  const Configuration line{{pt(0, 0), pt(0, 0)}, {pt(1, 0), pt(1, 0)}, {pt(2, 0), pt(2, 0)}};
  EXPECT_EQ(fewest_robots_first(line), (Sets{{0}, {1}, {2}, {0, 1}, {0, 2}, {1, 2}, {0, 1, 2}}));
}

TEST(FewestRobotsFirst, SameLocationButDifferentDestinationsAreDistinct) {
  const Configuration c{{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(1, 0)}};
  EXPECT_EQ(fewest_robots_first(c), (Sets{{0}, {1}, {0, 1}}));
}

}  // namespace
}  // namespace ascat
