// bt17 (Bramas-Tixeuil, finite-choice version): hand-computed views.
#include "algorithms/bt17.hpp"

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




TEST(Bt17, AloneWithTheBitStays) {
  const auto a = make_bt17({"bt17", {}, 0});
  const Distribution d = a->distribution(make_view({pt(3, 0), pt(1, 1)}, false));
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].destination, Point{});
  EXPECT_EQ(d.outcomes[0].coins, 0);
}

TEST(Bt17, FDestinations) {
  const auto a = make_bt17({"bt17", {}, 0});
  // Three occupied locations: f = 4.  m^2 = 9, s = 1: the origin, (0,1),
  // (3/5, 4/5), (4/5, 3/5).
  const View v = make_view({pt(3, 0), pt(0, 4)}, true);
  const Distribution d = a->distribution(v);
  ASSERT_EQ(d.outcomes.size(), 4u);
  EXPECT_EQ(d.outcomes[0].destination, Point{});
  EXPECT_EQ(d.outcomes[1].destination, pt(0, 1));
  EXPECT_EQ(d.outcomes[2].destination, pt(q(3, 5), q(4, 5)));
  EXPECT_EQ(d.outcomes[3].destination, pt(q(4, 5), q(3, 5)));
  for (const Outcome& o : d.outcomes) {
    EXPECT_EQ(o.probability, q(1, 4));
    EXPECT_EQ(o.coins, 2);
    EXPECT_LT(norm2(o.destination), q(9, 4));  // |c|^2 < m^2/4
    for (const Point& other : *v.occupied) {
      if (!other.is_zero()) {
        EXPECT_LT(norm2(o.destination), dist2(o.destination, other));
      }
    }
  }
  EXPECT_EQ(d.total(), 1);
}

TEST(Bt17, FGrowsWithTheView) {
  const auto a = make_bt17({"bt17", {}, 0});
  // Nothing else in sight and no bit: f = 2, the origin and (0,1) at the
  // frame's unit, one coin.
  const Distribution two = a->distribution(make_view({}, std::nullopt));
  ASSERT_EQ(two.outcomes.size(), 2u);
  EXPECT_EQ(two.outcomes[1].destination, pt(0, 1));
  for (const Outcome& o : two.outcomes) {
    EXPECT_EQ(o.probability, q(1, 2));
    EXPECT_EQ(o.coins, 1);
  }
  // Five occupied locations: f = 6, ceil(log2 6) = 3 coins, all distinct.
  const View v = make_view({pt(1, 2), pt(-2, 1), pt(5, 5), pt(-1, -7)}, true);
  const Distribution six = a->distribution(v);
  ASSERT_EQ(six.outcomes.size(), 6u);
  std::set<Point> distinct;
  for (const Outcome& o : six.outcomes) {
    EXPECT_EQ(o.probability, q(1, 6));
    EXPECT_EQ(o.coins, 3);
    EXPECT_LE(9 * norm2(o.destination), 5);  // |c| <= m/3, m^2 = 5
    distinct.insert(o.destination);
  }
  EXPECT_EQ(distinct.size(), 6u);
}

TEST(Bt17, OnTheLine) {
  const auto a = make_bt17({"bt17", {}, 0});
  // Occupied {-3, 0, 9}: f = 4, m = 3, s = 1: 0, 1, -1, 1/2.
  const Distribution d = a->distribution(make_view({pt(-3, 0), pt(9, 0)}, std::nullopt, 1));
  ASSERT_EQ(d.outcomes.size(), 4u);
  EXPECT_EQ(d.outcomes[1].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[2].destination, pt(-1, 0));
  EXPECT_EQ(d.outcomes[3].destination, pt(q(1, 2), 0));
  for (const Outcome& o : d.outcomes) EXPECT_TRUE(o.destination.is_real());
}

TEST(Bt17, SpecAndRequirements) {
  const auto a = make_algorithm({"bt17", {}, 0});
  EXPECT_EQ(a->spec().name, "bt17");
  const Requirements r = a->requirements();
  EXPECT_EQ(r.dimensions, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.vision, Vision::locations);
  EXPECT_EQ(r.multiplicity, Multiplicity::none);
  EXPECT_FALSE(r.defaults.flexible());
  EXPECT_THROW(make_algorithm({"bt17", {{"f", "3"}}, 0}), InputError);
}

}  // namespace
}  // namespace ascat
