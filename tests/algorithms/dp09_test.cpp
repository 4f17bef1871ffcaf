// dp09 (Dieudonne-Petit, finite-choice version): hand-computed views.
#include "algorithms/dp09.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include "tests/support/exact_values.hpp"
#include "tests/support/views.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;
using test::make_view;




// The candidate of each alternative, checking the alternative's shape:
// {1/2: stay, 1/2: candidate}, one coin each.
std::vector<Point> candidates(const std::vector<Distribution>& alts) {
  std::vector<Point> c;
  for (const Distribution& d : alts) {
    EXPECT_EQ(d.outcomes.size(), 2u);
    EXPECT_EQ(d.total(), 1);
    EXPECT_EQ(d.outcomes[0].destination, Point{});
    for (const Outcome& o : d.outcomes) {
      EXPECT_EQ(o.probability, q(1, 2));
      EXPECT_EQ(o.coins, 1);
    }
    c.push_back(d.outcomes.back().destination);
  }
  return c;
}

// Strictly inside the Voronoi cell of the origin: nearer to the origin than
// to every other occupied location.
void expect_in_cell(const Point& c, const View& v) {
  for (const Point& o : *v.occupied) {
    if (!o.is_zero()) {
      EXPECT_LT(norm2(c), dist2(c, o)) << c << " vs " << o;
    }
  }
}

TEST(Dp09, AloneWithTheBitStays) {
  const auto a = make_dp09({"dp09", {}, 0});
  const auto alts = a->alternatives(make_view({pt(2, 0)}, false), {});
  ASSERT_EQ(alts.size(), 1u);
  ASSERT_EQ(alts[0].outcomes.size(), 1u);
  EXPECT_EQ(alts[0].outcomes[0].destination, Point{});
  EXPECT_EQ(alts[0].outcomes[0].probability, 1);
}

TEST(Dp09, WithoutTheBitAlwaysTosses) {
  const auto a = make_dp09({"dp09", {}, 0});
  // Nobody else in sight, no bit: the four unit points, sorted.
  const auto c = candidates(a->alternatives(make_view({}, std::nullopt), {}));
  EXPECT_EQ(c, (std::vector<Point>{pt(-1, 0), pt(0, -1), pt(0, 1), pt(1, 0)}));
  // With the bit saying "not alone" and nobody else in sight: the same.
  EXPECT_EQ(candidates(a->alternatives(make_view({}, true), {})), c);
}

TEST(Dp09, QuarterTurnsOfEachNeighbour) {
  const auto a = make_dp09({"dp09", {}, 0});
  // O = {(2,0), (0,3)}, m^2 = 4.  q = (2,0): factors (1/3, 2/5) * 4/4, points
  // (+-2/3, 0), (0, +-2/3), (+-4/5, 0), (0, +-4/5).  q = (0,3): factors
  // 4/27 and 8/45, points (0, +-4/9), (+-4/9, 0), (0, +-8/15), (+-8/15, 0).
  const View v = make_view({pt(2, 0), pt(0, 3)}, std::nullopt);
  const auto c = candidates(a->alternatives(v, {}));
  const std::vector<Point> expected = {
      pt(q(-4, 5), 0), pt(q(-2, 3), 0), pt(q(-8, 15), 0), pt(q(-4, 9), 0), pt(0, q(-4, 5)), pt(0, q(-2, 3)),
      pt(0, q(-8, 15)), pt(0, q(-4, 9)), pt(0, q(4, 9)),   pt(0, q(8, 15)), pt(0, q(2, 3)),   pt(0, q(4, 5)),
      pt(q(4, 9), 0),   pt(q(8, 15), 0), pt(q(2, 3), 0),   pt(q(4, 5), 0)};
  EXPECT_EQ(c, expected);
  for (const Point& p : c) {
    EXPECT_LT(norm2(p), q(4, 4));  // |c|^2 < m^2/4 = 1
    expect_in_cell(p, v);
  }
}

TEST(Dp09, Deduplicated) {
  const auto a = make_dp09({"dp09", {}, 0});
  // (0,1) is a quarter turn of (1,0) with the same norm: the two sets of
  // eight points coincide.
  const auto c = candidates(a->alternatives(make_view({pt(1, 0), pt(0, 1)}, true), {}));
  EXPECT_EQ(c, (std::vector<Point>{pt(q(-2, 5), 0), pt(q(-1, 3), 0), pt(0, q(-2, 5)), pt(0, q(-1, 3)),
                                   pt(0, q(1, 3)), pt(0, q(2, 5)), pt(q(1, 3), 0), pt(q(2, 5), 0)}));
}

TEST(Dp09, OnTheLineOnlyRealCandidates) {
  const auto a = make_dp09({"dp09", {}, 0});
  // O = {2, -5}, m^2 = 4: +-2/3, +-4/5, +-(4/75) 5 = +-4/15, +-(8/125) 5 = +-8/25.
  const View v = make_view({pt(2, 0), pt(-5, 0)}, std::nullopt, 1);
  const auto c = candidates(a->alternatives(v, {}));
  EXPECT_EQ(c, (std::vector<Point>{pt(q(-4, 5), 0), pt(q(-2, 3), 0), pt(q(-8, 25), 0), pt(q(-4, 15), 0),
                                   pt(q(4, 15), 0), pt(q(8, 25), 0), pt(q(2, 3), 0), pt(q(4, 5), 0)}));
  EXPECT_EQ(candidates(a->alternatives(make_view({}, std::nullopt, 1), {})),
            (std::vector<Point>{pt(-1, 0), pt(1, 0)}));
}

TEST(Dp09, PairCandidates) {
  const auto a = make_dp09({"dp09", {{"candidates", "pairs"}}, 0});
  EXPECT_EQ(a->spec().params.at("candidates"), "pairs");
  // O = {(2,0), (0,3), (-2,0)}, m^2 = 4.  Pairs: (2,3), (-2,3) with
  // s = sqrt_lower_bound(4/117); (2,0)+(-2,0) = 0 is skipped.
  const View v = make_view({pt(2, 0), pt(0, 3), pt(-2, 0)}, std::nullopt);
  const auto with = candidates(a->alternatives(v, {}));
  const auto without = candidates(make_dp09({"dp09", {}, 0})->alternatives(v, {}));
  EXPECT_EQ(with.size(), without.size() + 2);
  EXPECT_TRUE(std::is_sorted(with.begin(), with.end()));
  for (const Point& p : with) {
    EXPECT_LE(norm2(p), q(16, 25));  // |c| <= 2m/5
    expect_in_cell(p, v);
  }
  int on_bisector = 0;
  for (const Point& p : with) on_bisector += (cross(p, pt(2, 3)) == 0 && dot(p, pt(2, 3)) > 0);
  EXPECT_EQ(on_bisector, 1);
}

// The basic candidates turn, scale and mirror with the frame, so the
// global points the scheduler can choose from do not depend on the frame.
TEST(Dp09, FrameEquivariant) {
  const auto a = make_dp09({"dp09", {}, 0});
  const std::vector<Point> global = {pt(2, 1), pt(-1, 3), pt(5, -4)};
  const Point p = pt(0, 0);
  auto global_set = [&](const Point& z, bool mirror) {
    std::vector<Point> local;
    for (const Point& g : global) {
      const Point l = (g - p) / z;
      local.push_back(mirror ? conj(l) : l);
    }
    std::vector<Point> out;
    for (const Point& c : candidates(a->alternatives(make_view(local, true), {}))) {
      out.push_back(p + z * (mirror ? conj(c) : c));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto base = global_set(Point(1), false);
  EXPECT_EQ(base.size(), 24u);
  EXPECT_EQ(global_set(pt(3, 4), false), base);
  EXPECT_EQ(global_set(pt(q(1, 2), q(-1, 3)), true), base);
}

TEST(Dp09, SpecRequirementsAndErrors) {
  const auto a = make_algorithm({"dp09", {}, 0});
  EXPECT_EQ(a->spec().name, "dp09");
  EXPECT_TRUE(a->spec().params.empty());
  const Requirements r = a->requirements();
  EXPECT_EQ(r.dimensions, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.vision, Vision::locations);
  EXPECT_EQ(r.multiplicity, Multiplicity::none);
  EXPECT_EQ(r.defaults.dimension, 2);
  EXPECT_FALSE(r.defaults.flexible());
  EXPECT_FALSE(r.defaults.weak_local());
  EXPECT_THROW(make_algorithm({"dp09", {{"candidates", "all"}}, 0}), InputError);
  EXPECT_THROW(make_algorithm({"dp09", {{"n", "3"}}, 0}), InputError);
}

// The scheduler may suggest any point strictly inside the Voronoi cell;
// points on or outside its boundary, and the robot's own location, are not
// accepted.
TEST(Dp09, SuggestedPointsStrictlyInsideTheCell) {
  const auto a = make_dp09({"dp09", {}, 0});
  const View v = make_view({pt(2, 0)}, std::nullopt);
  const auto alts = a->suggested_alternatives(v, {pt(q(9, 10), 0), pt(1, 0), pt(0, 0), pt(-7, 5), pt(q(9, 10), 0)});
  ASSERT_EQ(alts.size(), 2u);
  EXPECT_EQ(candidates(alts), (std::vector<Point>{pt(-7, 5), pt(q(9, 10), 0)}));
  EXPECT_TRUE(a->frame_invariant(v));
  EXPECT_FALSE(a->frame_invariant(make_view({}, std::nullopt)));
}


TEST(Dp09, ScalesWithTheViewWhenAnotherLocationIsInSight) {
  for (const char* candidates : {"basic", "pairs"}) {
    const auto a = make_dp09({"dp09", {{"candidates", candidates}}, 0});
    test::expect_scales_with_view(*a, make_view({pt(3, 1), pt(-2, 5), pt(q(1, 2), -4)}, std::nullopt));
    test::expect_scales_with_view(*a, make_view({pt(3, 0), pt(-2, 0)}, true, 1));
    EXPECT_FALSE(a->scales_with_view(make_view({}, std::nullopt)));
  }
}

// The integer path reproduces suggested_alternatives() from the declared
// rule: check the rule against the function.
TEST(Dp09, SuggestionsFollowTheVoronoiCoinRule) {
  const auto a = make_dp09({"dp09", {}, 0});
  ASSERT_EQ(a->suggestion_rule(), Algorithm::SuggestionRule::voronoi_coin);
  const std::vector<Point> points = {pt(1, 0), pt(2, 0), pt(0, 0), pt(q(1, 3), q(1, 2)), pt(-1, -1), pt(1, 0),
                                     pt(q(3, 2), 2), pt(0, q(-5, 2))};
  for (const View& v : {make_view({pt(3, 1), pt(-2, 5)}, std::nullopt), make_view({pt(3, 0)}, true),
                        make_view({pt(3, 0)}, false), make_view({}, std::nullopt)}) {
    std::vector<Point> expected;
    if (v.others_here.value_or(true)) {
      for (const Point& c : points) {
        bool inside = !c.is_zero();
        for (const Point& o : *v.occupied) inside = inside && (o.is_zero() || norm2(c) < dist2(c, o));
        if (inside) expected.push_back(c);
      }
      std::sort(expected.begin(), expected.end());
      expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    }
    EXPECT_EQ(candidates(a->suggested_alternatives(v, points)), expected);
  }
}

}  // namespace
}  // namespace ascat
