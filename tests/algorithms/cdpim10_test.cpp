// cdpim10 (Clement et al., finite-choice version): hand-computed views.
#include "algorithms/cdpim10.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <set>
#include "tests/support/exact_values.hpp"
#include "tests/support/views.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;
using test::make_view;




TEST(Cdpim10, NeedsN) {
  EXPECT_THROW(make_cdpim10({"cdpim10", {}, 0}), InputError);
  EXPECT_THROW(make_cdpim10({"cdpim10", {}, -2}), InputError);
  EXPECT_THROW(make_algorithm({"cdpim10", {{"k", "2"}}, 3}), InputError);
  const auto a = make_algorithm({"cdpim10", {}, 3});
  EXPECT_EQ(a->spec().name, "cdpim10");
  EXPECT_EQ(a->spec().robots, 3);
  const Requirements r = a->requirements();
  EXPECT_EQ(r.dimensions, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.vision, Vision::locations);
  EXPECT_EQ(r.multiplicity, Multiplicity::none);
  EXPECT_EQ(r.defaults.dimension, 2);
  EXPECT_FALSE(r.defaults.flexible());
}

TEST(Cdpim10, AloneWithTheBitStays) {
  const auto a = make_cdpim10({"cdpim10", {}, 3});
  const Distribution d = a->distribution(make_view({pt(3, 0)}, false));
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].destination, Point{});
}

TEST(Cdpim10, NSquaredPointsInTheCell) {
  const auto a = make_cdpim10({"cdpim10", {}, 3});
  // O = {(3,0), (0,4)}: m^2 = 9, s = sqrt_lower_bound(1) = 1 exactly.
  const View v = make_view({pt(3, 0), pt(0, 4)}, true);
  const Distribution d = a->distribution(v);
  ASSERT_EQ(d.outcomes.size(), 9u);
  // u(0): t = 1 -> (0, 1); u(1): t = 1/2 -> (3/5, 4/5); u(2): t = 1/3 -> (4/5, 3/5).
  EXPECT_EQ(d.outcomes[0].destination, pt(0, 1));
  EXPECT_EQ(d.outcomes[1].destination, pt(q(3, 5), q(4, 5)));
  EXPECT_EQ(d.outcomes[2].destination, pt(q(4, 5), q(3, 5)));
  std::set<Point> distinct;
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 9));
    EXPECT_EQ(o.coins, 4);  // ceil(log2 9)
    EXPECT_EQ(norm2(o.destination), 1);
    EXPECT_LT(norm2(o.destination), q(9, 4));  // strictly inside: |c|^2 < m^2/4
    for (const Point& other : *v.occupied) {
      if (!other.is_zero()) {
        EXPECT_LT(norm2(o.destination), dist2(o.destination, other));
      }
    }
    distinct.insert(o.destination);
  }
  EXPECT_EQ(distinct.size(), 9u);
  EXPECT_EQ(d.total(), 1);
  EXPECT_EQ(d.residual, 0);
}

TEST(Cdpim10, IrrationalRadiusAndEmptyCell) {
  const auto a = make_cdpim10({"cdpim10", {}, 2});
  // m^2 = 2: s = sqrt_lower_bound(2/9) with s^2 <= 2/9.
  const Distribution d = a->distribution(make_view({pt(1, 1)}, std::nullopt));
  ASSERT_EQ(d.outcomes.size(), 4u);
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.coins, 2);
    EXPECT_LE(norm2(o.destination), q(2, 9));
    EXPECT_GT(norm2(o.destination), 0);
  }
  // Nobody else in sight (no bit): the unit of the frame, s = 1.
  const Distribution e = a->distribution(make_view({}, std::nullopt));
  for (const Outcome& o : e.outcomes) EXPECT_EQ(norm2(o.destination), 1);
  // n = 1: one destination, no coin.
  const Distribution one = make_cdpim10({"cdpim10", {}, 1})->distribution(make_view({}, true));
  ASSERT_EQ(one.outcomes.size(), 1u);
  EXPECT_EQ(one.outcomes[0].destination, pt(0, 1));
  EXPECT_EQ(one.outcomes[0].coins, 0);
}

TEST(Cdpim10, OnTheLine) {
  const auto a = make_cdpim10({"cdpim10", {}, 2});
  // O = {-6}: m^2 = 36, s = 2: 2, -2, 1, -1.
  const Distribution d = a->distribution(make_view({pt(-6, 0)}, true, 1));
  ASSERT_EQ(d.outcomes.size(), 4u);
  EXPECT_EQ(d.outcomes[0].destination, pt(2, 0));
  EXPECT_EQ(d.outcomes[1].destination, pt(-2, 0));
  EXPECT_EQ(d.outcomes[2].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[3].destination, pt(-1, 0));
  for (const Outcome& o : d.outcomes) EXPECT_EQ(o.probability, q(1, 4));
}

}  // namespace
}  // namespace ascat
