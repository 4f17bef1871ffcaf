// The fixed canonical form (canonical_form.hpp): x0 = l0, x1 = the first
// point of l0, d0, l1, d1, ... different from x0; direct or mirrored map
// x0 -> 0, x1 -> 1, the lexicographically smaller image (direct on ties).
#include "geometry/canonical_form.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;

Robot idle(const Point& p) { return {p, p}; }

void expect_map_sends(const Configuration& in, const Canonical& out) {
  ASSERT_EQ(in.size(), out.configuration.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out.map.apply(in[i].l), out.configuration[i].l) << "robot " << i;
    EXPECT_EQ(out.map.apply(in[i].d), out.configuration[i].d) << "robot " << i;
  }
}

TEST(CanonicalForm, MirroredChoice) {
  // x0 = (1,1), x1 = (3,1).  Direct: w -> (w - x0)/2 sends (2,2) to
  // (1/2, 1/2); the mirrored map sends it to (1/2, -1/2), which is smaller.
  const Configuration c = {idle(pt(1, 1)), idle(pt(3, 1)), idle(pt(2, 2))};
  const Canonical k = canonical_form(c);
  const Configuration expected = {idle(pt(0, 0)), idle(pt(1, 0)), idle(Point(q(1, 2), q(-1, 2)))};
  EXPECT_EQ(k.configuration, expected);
  // a = conj(1/(x1 - x0)) = 1/2, b = -a conj(x0) = (-1/2, 1/2).
  EXPECT_EQ(k.map, (Similarity{Point(q(1, 2), q(0)), Point(q(-1, 2), q(1, 2)), Handedness::mirrored}));
  expect_map_sends(c, k);
}

TEST(CanonicalForm, DirectChoice) {
  // Same, with the third robot at (2,0): direct image (1/2,-1/2) is smaller.
  const Configuration c = {idle(pt(1, 1)), idle(pt(3, 1)), idle(pt(2, 0))};
  const Canonical k = canonical_form(c);
  const Configuration expected = {idle(pt(0, 0)), idle(pt(1, 0)), idle(Point(q(1, 2), q(-1, 2)))};
  EXPECT_EQ(k.configuration, expected);
  EXPECT_EQ(k.map, (Similarity{Point(q(1, 2), q(0)), Point(q(-1, 2), q(-1, 2)), Handedness::direct}));
  expect_map_sends(c, k);
}

TEST(CanonicalForm, TieKeepsDirect) {
  // Collinear: both images are equal, the direct map is kept.
  const Configuration c = {idle(pt(0, 0)), idle(pt(0, 2)), idle(pt(0, 4))};
  const Canonical k = canonical_form(c);
  EXPECT_EQ(k.configuration, (Configuration{idle(pt(0, 0)), idle(pt(1, 0)), idle(pt(2, 0))}));
  EXPECT_FALSE(k.map.mirrored());
  // 1/(2i) = -i/2.
  EXPECT_EQ(k.map, (Similarity{Point(q(0), q(-1, 2)), pt(0, 0), Handedness::direct}));
}

TEST(CanonicalForm, AllTogether) {
  // No x1: translate x0 to the origin.
  const Configuration c(3, idle(pt(5, -7)));
  const Canonical k = canonical_form(c);
  EXPECT_EQ(k.configuration, Configuration(3, idle(pt(0, 0))));
  EXPECT_EQ(k.map, (Similarity{pt(1, 0), pt(-5, 7), Handedness::direct}));
}

TEST(CanonicalForm, FirstDifferentPointMayBeADestination) {
  // l0 = l1 = (1,0); x1 = d0 = (1,2).  Direct: w -> (w - 1)/(2i).
  const Configuration c = {{pt(1, 0), pt(1, 2)}, idle(pt(1, 0)), idle(pt(3, 0))};
  const Canonical k = canonical_form(c);
  // (3,0) - (1,0) = 2, 2/(2i) = -i: direct image (0,-1), mirrored (0,1).
  const Configuration expected = {{pt(0, 0), pt(1, 0)}, idle(pt(0, 0)), idle(pt(0, -1))};
  EXPECT_EQ(k.configuration, expected);
  EXPECT_FALSE(k.map.mirrored());
  expect_map_sends(c, k);
}

TEST(CanonicalForm, RobotZeroFirstDifferentIsAnotherRobot) {
  // Robots 0 and 1 idle together, robot 2 moving from there to (3,4).
  const Configuration c = {idle(pt(0, 0)), idle(pt(0, 0)), {pt(0, 0), pt(3, 4)}};
  const Canonical k = canonical_form(c);
  EXPECT_EQ(k.configuration, (Configuration{idle(pt(0, 0)), idle(pt(0, 0)), {pt(0, 0), pt(1, 0)}}));
  EXPECT_EQ(k.map.a, Point(q(3, 25), q(-4, 25)));  // 1/(3+4i)
}

TEST(CanonicalForm, OtherQuotients) {
  const Configuration c = {idle(pt(1, 1)), idle(pt(3, 1)), idle(pt(2, 2))};
  const Canonical d = canonical_form(c, Quotient::direct_similarity);
  EXPECT_EQ(d.configuration, (Configuration{idle(pt(0, 0)), idle(pt(1, 0)), idle(Point(q(1, 2), q(1, 2)))}));
  EXPECT_FALSE(d.map.mirrored());
  expect_map_sends(c, d);
  const Canonical t = canonical_form(c, Quotient::translation);
  EXPECT_EQ(t.configuration, (Configuration{idle(pt(0, 0)), idle(pt(2, 0)), idle(pt(1, 1))}));
  EXPECT_EQ(t.map, (Similarity{pt(1, 0), pt(-1, -1), Handedness::direct}));
}

TEST(CanonicalForm, ParseQuotient) {
  EXPECT_EQ(parse_quotient("similarity"), Quotient::similarity);
  EXPECT_EQ(parse_quotient("direct-similarity"), Quotient::direct_similarity);
  EXPECT_EQ(parse_quotient("translation"), Quotient::translation);
  EXPECT_THROW(parse_quotient("rotation"), InputError);
  for (Quotient x : {Quotient::similarity, Quotient::direct_similarity, Quotient::translation}) {
    EXPECT_EQ(parse_quotient(to_string(x)), x);
  }
}

TEST(CanonicalForm, InvariantUnderRandomSimilarities) {
  std::mt19937_64 gen(12345);
  std::uniform_int_distribution<long> small(-4, 4), den(1, 3), coin(0, 1), size(1, 5);
  auto r = [&] { return q(small(gen), den(gen)); };
  for (int trial = 0; trial < 300; ++trial) {
    Configuration c;
    const long n = size(gen);
    for (long i = 0; i < n; ++i) {
      const Point l(r(), r());
      c.push_back({l, coin(gen) ? l : Point(r(), r())});
      if (coin(gen) && i > 0) c.back().l = c[static_cast<std::size_t>(i - 1)].l;  // some stacks
    }
    Similarity s;
    do s.a = Point(r(), r()); while (s.a.is_zero());
    s.b = Point(r(), r());
    s.handedness = coin(gen) ? Handedness::mirrored : Handedness::direct;
    const Configuration sc = image(c, s);

    const Canonical kc = canonical_form(c), ks = canonical_form(sc);
    EXPECT_EQ(kc.configuration, ks.configuration) << "trial " << trial;
    expect_map_sends(c, kc);
    expect_map_sends(sc, ks);
    EXPECT_TRUE(kc.configuration.front().l.is_zero());
    // Idempotent.
    EXPECT_EQ(canonical_form(kc.configuration).configuration, kc.configuration);

    // Direct similarity quotient: invariant under direct maps only.
    Similarity direct = s;
    direct.handedness = Handedness::direct;
    EXPECT_EQ(canonical_form(c, Quotient::direct_similarity).configuration,
              canonical_form(image(c, direct), Quotient::direct_similarity).configuration);
    // Translation quotient: invariant under translations.
    const Similarity shift{pt(1, 0), s.b, Handedness::direct};
    EXPECT_EQ(canonical_form(c, Quotient::translation).configuration,
              canonical_form(image(c, shift), Quotient::translation).configuration);
  }
}

TEST(CanonicalForm, DistinguishesNonSimilarConfigurations) {
  // An isosceles and a scalene triangle are not similar.
  const Configuration a = {idle(pt(0, 0)), idle(pt(2, 0)), idle(pt(1, 1))};
  const Configuration b = {idle(pt(0, 0)), idle(pt(2, 0)), idle(pt(1, 2))};
  EXPECT_NE(canonical_form(a).configuration, canonical_form(b).configuration);
  // Labels matter: swapping two robots of a scalene triangle changes the form.
  const Configuration s = {idle(pt(0, 0)), idle(pt(3, 0)), idle(pt(1, 2))};
  const Configuration t = {idle(pt(0, 0)), idle(pt(1, 2)), idle(pt(3, 0))};
  EXPECT_NE(canonical_form(s).configuration, canonical_form(t).configuration);
}

}  // namespace
}  // namespace ascat

namespace ascat {
namespace {
using test::q;
using test::pt;

Configuration permuted(const Configuration& c, const std::vector<std::size_t>& order) {
  Configuration out;
  for (std::size_t k : order) out.push_back(c[k]);
  return out;
}

TEST(SymmetricCanonicalForm, InvariantUnderSimilaritiesAndPermutations) {
  std::mt19937_64 gen(777);
  std::uniform_int_distribution<long> small(-3, 3), den(1, 2), coin(0, 1), size(1, 5);
  auto r = [&] { return q(small(gen), den(gen)); };
  for (int trial = 0; trial < 300; ++trial) {
    Configuration c;
    const long n = size(gen);
    for (long i = 0; i < n; ++i) {
      const Point l(r(), r());
      c.push_back({l, coin(gen) ? l : Point(r(), r())});
      if (coin(gen) && i > 0) c.back() = c[static_cast<std::size_t>(i - 1)];  // equal robots
    }
    Similarity s;
    do s.a = Point(r(), r()); while (s.a.is_zero());
    s.b = Point(r(), r());
    s.handedness = coin(gen) ? Handedness::mirrored : Handedness::direct;
    std::vector<std::size_t> order(c.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), gen);
    const Configuration other = permuted(image(c, s), order);
    for (Quotient quo : {Quotient::similarity, Quotient::direct_similarity, Quotient::translation}) {
      if (quo != Quotient::similarity && s.mirrored()) continue;
      if (quo == Quotient::translation && !(s.a == Point(Rational(1), Rational(0)))) continue;
      const SymmetricCanonical a = symmetric_canonical_form(c, quo), b = symmetric_canonical_form(other, quo);
      EXPECT_EQ(a.configuration, b.configuration) << "trial " << trial << " " << to_string(quo);
      // The map and the permutation give the representative back.
      EXPECT_EQ(relabel(a.configuration, a.position), image(c, a.map)) << "trial " << trial;
      EXPECT_EQ(relabel(b.configuration, b.position), image(other, b.map)) << "trial " << trial;
      EXPECT_TRUE(a.configuration.front().l.is_zero());
      // Idempotent, and never larger than the labelled canonical form.
      EXPECT_EQ(symmetric_canonical_form(a.configuration, quo).configuration, a.configuration);
    }
  }
}

TEST(SymmetricCanonicalForm, IdentifiesRelabelledStatesThatTheLabelledFormSeparates) {
  // Two robots, one idle at 0, one moving from 1 to 2, in both labellings.
  const Configuration a{{pt(0, 0), pt(0, 0)}, {pt(1, 0), pt(2, 0)}};
  const Configuration b{{pt(1, 0), pt(2, 0)}, {pt(0, 0), pt(0, 0)}};
  EXPECT_NE(canonical_form(a).configuration, canonical_form(b).configuration);
  const SymmetricCanonical sa = symmetric_canonical_form(a), sb = symmetric_canonical_form(b);
  EXPECT_EQ(sa.configuration, sb.configuration);
  // The moving robot is the anchor (its destination maps to -1 when its
  // location goes to 0 and the other robot to 1, the smallest start).
  EXPECT_EQ(sa.configuration, (Configuration{{pt(0, 0), pt(-1, 0)}, {pt(1, 0), pt(1, 0)}}));
  EXPECT_EQ(sa.position, (std::vector<std::uint16_t>{1, 0}));
  EXPECT_EQ(sb.position, (std::vector<std::uint16_t>{0, 1}));
}

}  // namespace
}  // namespace ascat
