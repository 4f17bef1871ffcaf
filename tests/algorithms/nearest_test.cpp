// nearest: hand-computed views on the line and in the plane, ties, a robot
// alone, the stay mass, frames and parameter errors.
#include "algorithms/nearest.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"
#include "geometry/similarity.hpp"
#include "model/view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;
using test::q;

Point x(long n, long d = 1) { return {q(n, d), Rational(0)}; }

std::unique_ptr<Algorithm> nearest(std::map<std::string, std::string> params = {}) {
  return make_algorithm({"nearest", std::move(params), 0});
}

// A view as the engine builds it: local coordinates, sorted and
// duplicate-free, the origin included; the bit only when given.
View view(int dimension, std::vector<Point> occupied, std::optional<bool> others_here = std::nullopt) {
  occupied.push_back(Point{});
  std::sort(occupied.begin(), occupied.end());
  occupied.erase(std::unique(occupied.begin(), occupied.end()), occupied.end());
  View v;
  v.dimension = dimension;
  v.others_here = others_here;
  v.occupied = occupied;
  return v;
}

// Destination -> probability, checking the invariants on the way.
std::map<Point, Rational> outcomes(const Distribution& d) {
  std::map<Point, Rational> m;
  for (const Outcome& o : d.outcomes) {
    EXPECT_GT(o.probability, 0);
    EXPECT_TRUE(m.emplace(o.destination, o.probability).second) << "repeated destination";
  }
  EXPECT_EQ(d.total(), 1);
  EXPECT_EQ(d.residual, 0);
  EXPECT_TRUE(d.exact);
  return m;
}

// The outcomes of robot k of c seen in `frame`, in global coordinates.
std::map<Point, Rational> global_outcomes(const Algorithm& a, const Configuration& c, const Model& m, int k,
                                          const Frame& frame) {
  std::map<Point, Rational> g;
  for (const auto& [local, p] : outcomes(a.distribution(view_of(c, m, k, frame)))) {
    g.emplace(to_global(frame, c[k].l, local), p);
  }
  return g;
}

TEST(Nearest, DefaultsOnTheLine) {
  const auto a = nearest();
  // Occupied -3, 0 (me), 5/2: the nearest is 5/2, steps of 5/6.
  const Distribution d = a->distribution(view(1, {x(-3), x(5, 2)}));
  EXPECT_EQ(outcomes(d), (std::map<Point, Rational>{{x(5, 6), q(1, 2)}, {x(-5, 6), q(1, 2)}}));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, x(5, 6));  // toward first
  for (const Outcome& o : d.outcomes) EXPECT_EQ(o.coins, 1);
}

TEST(Nearest, TowardAwayAndStayMass) {
  const auto a = nearest({{"fraction", "1/2"}, {"toward", "1/3"}, {"away", "1/6"}});
  // The nearest is on the left this time: -1, while 4 is farther.
  const Distribution d = a->distribution(view(1, {x(-1), x(4)}));
  EXPECT_EQ(outcomes(d), (std::map<Point, Rational>{{x(-1, 2), q(1, 3)}, {x(1, 2), q(1, 6)}, {Point{}, q(1, 2)}}));
  for (const Outcome& o : d.outcomes) EXPECT_EQ(o.coins, 2);  // ceil(log2 3)
  // Only toward: one outcome, no coin; p = q = 0: the robot always stays.
  const Distribution t = nearest({{"toward", "1"}, {"away", "0"}})->distribution(view(1, {x(3)}));
  EXPECT_EQ(outcomes(t), (std::map<Point, Rational>{{x(1), q(1)}}));
  EXPECT_EQ(t.outcomes[0].coins, 0);
  const Distribution s = nearest({{"toward", "0"}, {"away", "0"}})->distribution(view(1, {x(3)}));
  EXPECT_EQ(outcomes(s), (std::map<Point, Rational>{{Point{}, q(1)}}));
}

TEST(Nearest, TieOnTheLineSplitsTheMass) {
  const auto a = nearest({{"fraction", "1/4"}, {"toward", "1/2"}, {"away", "1/4"}});
  // -2 and 2 are both nearest: toward each with 1/4, away from each with
  // 1/8, i.e. 3/8 to each side, and 1/4 stays.
  const Distribution d = a->distribution(view(1, {x(-2), x(2), x(7)}));
  EXPECT_EQ(outcomes(d), (std::map<Point, Rational>{{x(1, 2), q(3, 8)}, {x(-1, 2), q(3, 8)}, {Point{}, q(1, 4)}}));
  EXPECT_TRUE(a->frame_invariant(view(1, {x(-2), x(2), x(7)})));
}

TEST(Nearest, AloneInSightMovesOneUnit) {
  const auto a = nearest({{"toward", "1/3"}, {"away", "1/3"}});
  for (int dim : {1, 2}) {
    const View v = view(dim, {}, true);
    EXPECT_EQ(outcomes(a->distribution(v)),
              (std::map<Point, Rational>{{x(1), q(1, 3)}, {x(-1), q(1, 3)}, {Point{}, q(1, 3)}}));
    EXPECT_FALSE(a->frame_invariant(v));  // the unit is the frame's
  }
  // The same with --step unit, and without the bit.
  EXPECT_EQ(outcomes(nearest({{"step", "unit"}})->distribution(view(1, {}))),
            (std::map<Point, Rational>{{x(1), q(1, 2)}, {x(-1), q(1, 2)}}));
}

TEST(Nearest, TheBitMakesALoneRobotStay) {
  const auto a = nearest();
  const View alone = view(1, {x(1), x(3)}, false);
  const Distribution d = a->distribution(alone);
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].destination, Point{});
  EXPECT_EQ(d.outcomes[0].probability, 1);
  EXPECT_EQ(d.outcomes[0].coins, 0);
  EXPECT_TRUE(a->frame_invariant(alone));
  // With the bit set, or without the bit, it draws.
  EXPECT_EQ(a->distribution(view(1, {x(1), x(3)}, true)).outcomes.size(), 2u);
  EXPECT_EQ(a->distribution(view(1, {x(1), x(3)})).outcomes.size(), 2u);
}

TEST(Nearest, ThePlane) {
  const auto a = nearest({{"fraction", "1/3"}, {"toward", "1/4"}, {"away", "1/2"}});
  // |(1,2)|^2 = 5 < |(3,0)|^2 = 9.
  const View v = view(2, {pt(1, 2), pt(3, 0), pt(-4, -4)});
  EXPECT_EQ(outcomes(a->distribution(v)), (std::map<Point, Rational>{{pt(q(1, 3), q(2, 3)), q(1, 4)},
                                                                      {pt(q(-1, 3), q(-2, 3)), q(1, 2)},
                                                                      {Point{}, q(1, 4)}}));
  EXPECT_TRUE(a->frame_invariant(v));
  // A tie, (0,-1), (0,1) and (-1,0) at distance 1: the lexicographically
  // smallest, (-1,0), decides, and the frame matters.
  const View tie = view(2, {pt(0, 1), pt(0, -1), pt(-1, 0), pt(5, 5)});
  EXPECT_EQ(outcomes(a->distribution(tie)), (std::map<Point, Rational>{{pt(q(-1, 3), q(0)), q(1, 4)},
                                                                        {pt(q(1, 3), q(0)), q(1, 2)},
                                                                        {Point{}, q(1, 4)}}));
  EXPECT_FALSE(a->frame_invariant(tie));
}

TEST(Nearest, UnitStep) {
  const auto a = nearest({{"step", "unit"}, {"fraction", "1/5"}});
  // The line: one unit toward 5/2 and away, whatever the distance.
  EXPECT_EQ(outcomes(a->distribution(view(1, {x(-3), x(5, 2)}))),
            (std::map<Point, Rational>{{x(1), q(1, 2)}, {x(-1), q(1, 2)}}));
  // The plane, |(3,4)| = 5 rational: exactly (3/5, 4/5).
  EXPECT_EQ(outcomes(a->distribution(view(2, {pt(3, 4)}))),
            (std::map<Point, Rational>{{pt(q(3, 5), q(4, 5)), q(1, 2)}, {pt(q(-3, 5), q(-4, 5)), q(1, 2)}}));
  // |(1,1)| irrational: a rounded-down multiple of (1,1), of length in [16/17, 1].
  const Distribution d = a->distribution(view(2, {pt(1, 1)}));
  ASSERT_EQ(d.outcomes.size(), 2u);
  const Point& to = d.outcomes[0].destination;
  EXPECT_EQ(to.x, to.y);
  EXPECT_GT(to.x, 0);
  EXPECT_LE(norm2(to), 1);
  EXPECT_GE(norm2(to), q(16 * 16, 17 * 17));
  EXPECT_EQ(d.outcomes[1].destination, -to);
  EXPECT_FALSE(a->frame_invariant(view(2, {pt(1, 1)})));
}

// The configuration {-3, 0, 5/2} of the line, robot 1 at 0 (with a robot on
// a second stack so that the view does not depend on the bit), seen in the
// identity frame, a mirrored frame and frames of unit 2 and 1/3.
TEST(Nearest, FramesOnTheLine) {
  const Configuration c = {{x(-3), x(-3)}, {x(0), x(0)}, {x(5, 2), x(5, 2)}};
  const Model m{1, Vision::locations, Multiplicity::none, Moves::rigid, Rational(0)};
  const std::vector<Frame> frames = {Frame::identity(), Frame{x(-1), Handedness::direct}, Frame{x(2), Handedness::direct},
                                     Frame{x(-1, 3), Handedness::direct}};
  const auto fraction = nearest();
  const auto unit = nearest({{"step", "unit"}});
  const std::map<Point, Rational> expected = {{x(5, 6), q(1, 2)}, {x(-5, 6), q(1, 2)}};
  std::set<std::map<Point, Rational>> unit_results;
  for (const Frame& f : frames) {
    EXPECT_EQ(global_outcomes(*fraction, c, m, 1, f), expected);
    EXPECT_TRUE(fraction->frame_invariant(view_of(c, m, 1, f)));
    unit_results.insert(global_outcomes(*unit, c, m, 1, f));
    EXPECT_FALSE(unit->frame_invariant(view_of(c, m, 1, f)));
  }
  // Units 1 (twice, mirrored or not: the unit rule is symmetric), 2 and 1/3.
  EXPECT_EQ(unit_results.size(), 3u);
}

// In the plane: a rotated and scaled frame, and its mirror image.
TEST(Nearest, FramesInThePlane) {
  const Configuration c = {{pt(1, 1), pt(1, 1)}, {pt(2, 3), pt(2, 3)}, {pt(-5, 1), pt(-5, 1)}};
  const Model m{2, Vision::locations, Multiplicity::none, Moves::rigid, Rational(0)};
  const std::vector<Frame> frames = {Frame::identity(), Frame{pt(2, 1), Handedness::direct},
                                     Frame{pt(2, 1), Handedness::mirrored}, Frame{pt(0, -3), Handedness::mirrored}};
  const auto fraction = nearest({{"fraction", "1/2"}, {"toward", "1/3"}, {"away", "1/3"}});
  // Robot 0 at (1,1): the nearest is (2,3) (offset (1,2)).
  const std::map<Point, Rational> expected = {
      {pt(q(3, 2), q(2)), q(1, 3)}, {pt(q(1, 2), q(0)), q(1, 3)}, {pt(1, 1), q(1, 3)}};
  const auto unit = nearest({{"step", "unit"}});
  std::set<std::map<Point, Rational>> unit_results;
  for (const Frame& f : frames) {
    EXPECT_EQ(global_outcomes(*fraction, c, m, 0, f), expected);
    EXPECT_TRUE(fraction->frame_invariant(view_of(c, m, 0, f)));
    unit_results.insert(global_outcomes(*unit, c, m, 0, f));
  }
  EXPECT_GT(unit_results.size(), 1u);
}

TEST(Nearest, SpecRoundTripsAndRequirements) {
  const AlgorithmSpec s = nearest({{"fraction", "2/6"}, {"away", "1/4"}})->spec();
  EXPECT_EQ(s.name, "nearest");
  EXPECT_EQ(s.params, (std::map<std::string, std::string>{
                          {"fraction", "1/3"}, {"toward", "1/2"}, {"away", "1/4"}, {"step", "fraction"}}));
  EXPECT_EQ(make_algorithm(s)->spec().params, s.params);
  const Requirements r = nearest()->requirements();
  EXPECT_EQ(r.dimensions, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.vision, Vision::locations);
  EXPECT_EQ(r.multiplicity, Multiplicity::none);
  EXPECT_EQ(r.defaults.dimension, 1);
  EXPECT_FALSE(r.defaults.weak_local());
  EXPECT_FALSE(nearest()->infinite());
  Model blind = r.defaults;
  blind.vision = Vision::blind;
  EXPECT_THROW(check_model(*nearest(), blind), InputError);
  Model with_bit = r.defaults;
  with_bit.multiplicity = Multiplicity::weak_local;
  EXPECT_NO_THROW(check_model(*nearest(), with_bit));
}

std::string input_error(std::map<std::string, std::string> params) {
  try {
    nearest(std::move(params));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(Nearest, ParameterErrors) {
  EXPECT_EQ(input_error({{"fraction", "0"}}), "--fraction must be positive, not '0'");
  EXPECT_EQ(input_error({{"fraction", "-1/2"}}), "--fraction must be positive, not '-1/2'");
  EXPECT_EQ(input_error({{"toward", "3/2"}}), "--toward must be a probability in [0, 1], not '3/2'");
  EXPECT_EQ(input_error({{"away", "-1"}}), "--away must be a probability in [0, 1], not '-1'");
  EXPECT_EQ(input_error({{"toward", "2/3"}, {"away", "1/2"}}), "--toward 2/3 and --away 1/2 sum to 7/6, more than 1");
  EXPECT_EQ(input_error({{"fraction", "x"}}).rfind("--fraction: ", 0), 0u);
  EXPECT_EQ(input_error({{"away", ""}}).rfind("--away: ", 0), 0u);
  EXPECT_NE(input_error({{"step", "half"}}).find("--step"), std::string::npos);
  EXPECT_NE(input_error({{"steps", "unit"}}).find("steps"), std::string::npos);
}

}  // namespace
}  // namespace ascat
