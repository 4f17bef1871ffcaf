// Algorithm 3 (the plane, rationalised): hand-computed views.
#include "algorithms/alg3.hpp"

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
using test::pt;



// The robot's view of global points `global` (the robot at `p`) in the
// frame global = p + z local (mirror = false) or p + z conj(local).
View view_of(const std::vector<Point>& global, const Point& p, const Point& z, bool mirror, bool bit = true) {
  std::vector<Point> local;
  for (const Point& g : global) {
    const Point l = (g - p) / z;
    local.push_back(mirror ? conj(l) : l);
  }
  local.push_back(Point{});
  std::sort(local.begin(), local.end());
  local.erase(std::unique(local.begin(), local.end()), local.end());
  View v;
  v.dimension = 2;
  v.others_here = bit;
  v.occupied = local;
  return v;
}

View plain(const std::vector<Point>& occupied, bool bit = true) {
  return view_of(occupied, Point{}, Point(1), false, bit);
}

std::set<Point> global_destinations(const Distribution& d, const Point& p, const Point& z, bool mirror) {
  std::set<Point> s;
  for (const Outcome& o : d.outcomes) s.insert(p + z * (mirror ? conj(o.destination) : o.destination));
  return s;
}

const Point kR = pt(q(176, 185), q(57, 185));  // the Pythagorean rotation, t = 3/19

// The square of side 4 with the robot on the corner (0,0) and one robot
// inside at (3,2).  G = (2,2); every corner has lambda = 1, (3,2) has
// lambda = 1/2; m = 2 (G to every side).  u = min(lambda_i = 1 (to G),
// |1 - 1/2|) m = 1.  v = GA = (-2,-2), |v|^2 = 8, sigma =
// sqrt_lower_bound(1/72) = 30/256 = 15/128 (isqrt(floor(4^8/72)) = 30).
const std::vector<Point> kSquare = {pt(4, 0), pt(4, 4), pt(0, 4), pt(3, 2)};

TEST(Alg3, AloneStays) {
  const auto a = make_alg3({"alg3", {}, 0});
  const Distribution d = a->distribution(plain(kSquare, false));
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].destination, Point{});
  EXPECT_EQ(d.outcomes[0].probability, 1);
}

TEST(Alg3, OneLocationCardinalDirections) {
  const auto a = make_alg3({"alg3", {}, 0});
  const Distribution d = a->distribution(plain({}));
  ASSERT_EQ(d.outcomes.size(), 4u);
  // r1 r2 = 00 East, 01 North, 10 West, 11 South.
  EXPECT_EQ(d.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[1].destination, pt(0, 1));
  EXPECT_EQ(d.outcomes[2].destination, pt(-1, 0));
  EXPECT_EQ(d.outcomes[3].destination, pt(0, -1));
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 4));
    EXPECT_EQ(o.coins, 2);
  }
}

TEST(Alg3, SquareWithInteriorRobot) {
  const auto a = make_alg3({"alg3", {}, 0});
  const Distribution d = a->distribution(plain(kSquare));
  ASSERT_EQ(d.outcomes.size(), 4u);
  // theta + a, theta - a, -theta + a, -theta - a, computed by hand:
  // sigma R v = (15/128) (176 + 57i)(-2 - 2i)/185 = (-357 - 699i)/2368, etc.
  EXPECT_EQ(d.outcomes[0].destination, pt(q(-357, 2368), q(-699, 2368)));
  EXPECT_EQ(d.outcomes[1].destination, pt(q(-699, 2368), q(-357, 2368)));
  EXPECT_EQ(d.outcomes[2].destination, pt(q(-699, 2368), q(357, 2368)));
  EXPECT_EQ(d.outcomes[3].destination, pt(q(-357, 2368), q(699, 2368)));
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 4));
    EXPECT_EQ(o.coins, 2);
    // |dest| <= u/3 = 1/3, and not much shorter (sqrt_lower_bound's 16/17).
    EXPECT_LE(norm2(o.destination), q(1, 9));
    EXPECT_GE(norm2(o.destination), q(256, 289) * q(1, 9));
  }
  EXPECT_EQ(d.total(), 1);
  // The first direction is GA turned by +a: counter-clockwise of GA.
  EXPECT_GT(cross(pt(-2, -2), d.outcomes[0].destination), 0);
  EXPECT_LT(cross(pt(-2, -2), d.outcomes[1].destination), 0);
}

TEST(Alg3, RobotOnTheCenter) {
  // The robot stands on G = (0,0) of the square [-1,1]^2: the deviation
  // moves it along e_x +- a by a third of the distance to the nearest
  // homothety (the square itself, m = 1): u = 1, sigma = 1/3 exactly.
  // theta = 0, so theta +- a and -theta -+ a coincide: two outcomes.
  const auto a = make_alg3({"alg3", {}, 0});
  const Distribution d = a->distribution(plain({pt(-1, -1), pt(1, -1), pt(1, 1), pt(-1, 1)}));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, pt(q(176, 555), q(57, 555)));
  EXPECT_EQ(d.outcomes[1].destination, pt(q(176, 555), q(-57, 555)));
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 2));
    EXPECT_EQ(o.coins, 2);
    EXPECT_EQ(norm2(o.destination), q(1, 9));
  }
}

TEST(Alg3, CollinearHull) {
  const auto a = make_alg3({"alg3", {}, 0});
  // Hull = segment [0, 6], G = 3, m = 3; lambda: me 1, (2,0) 1/3, (6,0) 1.
  // u = min(1, 2/3) 3 = 2; GA = (-3, 0) is real, so directions merge in
  // pairs; sigma = sqrt_lower_bound(4/81) = 2/9 exactly: |dest| = 2/3 = u/3.
  const Distribution d = a->distribution(plain({pt(2, 0), pt(6, 0)}));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, q(-2, 3) * kR);
  EXPECT_EQ(d.outcomes[1].destination, q(-2, 3) * conj(kR));
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 2));
    EXPECT_EQ(norm2(o.destination), q(4, 9));
  }
  // A diagonal segment: G = (3/2, 3/2), |h|^2 = 9/2, lambda of (1,1) = 1/3,
  // u^2 = (2/3)^2 9/2 = 2, sigma = 2/9, |dest|^2 = (4/81)(9/2) = 2/9 = u^2/9.
  const Distribution e = a->distribution(plain({pt(1, 1), pt(3, 3)}));
  ASSERT_EQ(e.outcomes.size(), 4u);
  for (const Outcome& o : e.outcomes) EXPECT_EQ(norm2(o.destination), q(2, 9));
}

// The same global configuration seen in other frames.  Rotations and
// scalings carry the directions theta +- a along, but -theta +- a is the
// mirror image of GA in the frame's e_x axis, so it depends on the frame;
// a mirrored frame maps the set of four directions onto itself.
TEST(Alg3, FrameDependence) {
  const auto a = make_alg3({"alg3", {}, 0});
  const Point p{};
  const std::set<Point> identity = global_destinations(a->distribution(plain(kSquare)), p, Point(1), false);
  ASSERT_EQ(identity.size(), 4u);

  const Point quarter = pt(0, 1);
  const Distribution turned = a->distribution(view_of(kSquare, p, quarter, false));
  const std::set<Point> from_turned = global_destinations(turned, p, quarter, false);
  ASSERT_EQ(turned.outcomes.size(), 4u);
  // theta +- a agree, -theta +- a differ.
  EXPECT_EQ(p + quarter * turned.outcomes[0].destination, pt(q(-357, 2368), q(-699, 2368)));
  EXPECT_EQ(p + quarter * turned.outcomes[1].destination, pt(q(-699, 2368), q(-357, 2368)));
  EXPECT_EQ(identity.count(p + quarter * turned.outcomes[2].destination), 0u);
  EXPECT_EQ(identity.count(p + quarter * turned.outcomes[3].destination), 0u);
  EXPECT_NE(from_turned, identity);

  const Point one(1);
  EXPECT_EQ(global_destinations(a->distribution(view_of(kSquare, p, one, true)), p, one, true), identity);

  // A frame of unit 2: u^2 / |GA|^2 does not depend on the unit, so sigma
  // and the global destinations are the same.
  const Point two(2);
  EXPECT_EQ(global_destinations(a->distribution(view_of(kSquare, p, two, false)), p, two, false), identity);
}

TEST(Alg3, SpecAndRequirements) {
  const auto a = make_algorithm({"alg3", {}, 0});
  EXPECT_EQ(a->spec().name, "alg3");
  const Requirements r = a->requirements();
  EXPECT_EQ(r.dimensions, std::vector<int>{2});
  EXPECT_EQ(r.vision, Vision::locations);
  EXPECT_EQ(r.multiplicity, Multiplicity::weak_local);
  EXPECT_EQ(r.defaults.dimension, 2);
  EXPECT_TRUE(r.defaults.flexible());
  EXPECT_EQ(r.defaults.min_move, 0);
  EXPECT_THROW(make_algorithm({"alg3", {{"angle", "18"}}, 0}), InputError);
}

TEST(Alg3, ScalesWithTheViewOffTheCentre) {
  const auto a = make_alg3({"alg3", {}, 0});
  test::expect_scales_with_view(*a, test::make_view({pt(3, 1), pt(-2, 5)}, true));
  test::expect_scales_with_view(*a, test::make_view({pt(3, 1)}, false));
  // On G the axis is the frame's e_x; alone in sight the unit moves.
  EXPECT_FALSE(a->scales_with_view(test::make_view({pt(1, 0), pt(-1, 0)}, true)));
  EXPECT_FALSE(a->scales_with_view(test::make_view({}, true)));
}

}  // namespace
}  // namespace ascat
