// Algorithm 2 (the line): hand-computed views.
#include "algorithms/alg2.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include "tests/support/views.hpp"

#include <algorithm>
#include <set>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;


Point x(long n, long d = 1) { return {q(n, d), Rational(0)}; }

// A view of the line as the engine builds it: local coordinates, sorted and
// duplicate-free, the origin included.
View line_view(std::vector<Point> occupied, bool others_here) {
  occupied.push_back(Point{});
  std::sort(occupied.begin(), occupied.end());
  occupied.erase(std::unique(occupied.begin(), occupied.end()), occupied.end());
  View v;
  v.dimension = 1;
  v.others_here = others_here;
  v.occupied = occupied;
  return v;
}

std::set<Point> destinations(const Distribution& d) {
  std::set<Point> s;
  for (const Outcome& o : d.outcomes) s.insert(o.destination);
  return s;
}

TEST(Alg2, AloneStays) {
  const auto a = make_alg2({"alg2", {}, 0});
  const Distribution d = a->distribution(line_view({x(-3), x(5, 2)}, false));
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].destination, Point{});
  EXPECT_EQ(d.outcomes[0].probability, 1);
  EXPECT_EQ(d.outcomes[0].coins, 0);
}

TEST(Alg2, OneLocationMovesOneUnit) {
  const auto a = make_alg2({"alg2", {}, 0});
  const Distribution d = a->distribution(line_view({}, true));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, x(1));   // r = 0: right
  EXPECT_EQ(d.outcomes[1].destination, x(-1));  // r = 1: left
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 2));
    EXPECT_EQ(o.coins, 1);
  }
  EXPECT_EQ(d.total(), 1);
  EXPECT_EQ(d.residual, 0);
  EXPECT_TRUE(d.exact);
}

TEST(Alg2, ThirdOfTheNearestDistance) {
  const auto a = make_alg2({"alg2", {}, 0});
  // Occupied: -3, 0 (me, in a stack), 5/2: u = 5/2, steps +-5/6.
  const Distribution d = a->distribution(line_view({x(-3), x(5, 2)}, true));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, x(5, 6));
  EXPECT_EQ(d.outcomes[1].destination, x(-5, 6));
  EXPECT_EQ(d.total(), 1);
  for (const Outcome& o : d.outcomes) EXPECT_EQ(o.coins, 1);
  // The nearest one on the left side counts as well.
  const Distribution e = a->distribution(line_view({x(-1, 7), x(4)}, true));
  EXPECT_EQ(destinations(e), (std::set<Point>{x(1, 21), x(-1, 21)}));
}

// The same global configuration {-3, 0, 5/2} with the robot at p = 0, seen
// in a mirrored frame (global = p - local) and in a frame of unit 2
// (global = p + 2 local): Algorithm 2 is equivariant, so the global
// destinations agree.
TEST(Alg2, FrameEquivariance) {
  const auto a = make_alg2({"alg2", {}, 0});
  const std::set<Point> expected = {x(5, 6), x(-5, 6)};
  const Distribution mirrored = a->distribution(line_view({x(3), x(-5, 2)}, true));
  std::set<Point> global;
  for (const Outcome& o : mirrored.outcomes) global.insert(-o.destination);
  EXPECT_EQ(global, expected);
  const Distribution scaled = a->distribution(line_view({x(-3, 2), x(5, 4)}, true));
  global.clear();
  for (const Outcome& o : scaled.outcomes) global.insert(q(2) * o.destination);
  EXPECT_EQ(global, expected);
}

TEST(Alg2, SpecAndRequirements) {
  const auto a = make_algorithm({"alg2", {}, 0});
  EXPECT_EQ(a->spec().name, "alg2");
  EXPECT_TRUE(a->spec().params.empty());
  const Requirements r = a->requirements();
  EXPECT_EQ(r.dimensions, std::vector<int>{1});
  EXPECT_EQ(r.vision, Vision::locations);
  EXPECT_EQ(r.multiplicity, Multiplicity::weak_local);
  EXPECT_EQ(r.defaults.dimension, 1);
  EXPECT_TRUE(r.defaults.flexible());
  EXPECT_TRUE(r.defaults.sees());
  EXPECT_TRUE(r.defaults.weak_local());
  EXPECT_FALSE(a->infinite());
  EXPECT_NO_THROW(check_model(*a, r.defaults));
  Model plane = r.defaults;
  plane.dimension = 2;
  EXPECT_THROW(check_model(*a, plane), InputError);
}

TEST(Alg2, UnknownParameter) {
  try {
    make_algorithm({"alg2", {{"step", "1"}}, 0});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("step"), std::string::npos);
  }
}

TEST(Alg2, ScalesWithTheViewWhenAnotherLocationIsInSight) {
  const auto a = make_alg2({"alg2", {}, 0});
  test::expect_scales_with_view(*a, line_view({x(-3), x(5, 2)}, true));
  test::expect_scales_with_view(*a, line_view({x(-3), x(5, 2)}, false));
  // Alone in sight, the unit step is the frame's, not the view's.
  EXPECT_FALSE(a->scales_with_view(line_view({}, true)));
}

}  // namespace
}  // namespace ascat
