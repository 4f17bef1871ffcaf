// Algorithm 1 (Section 4): exact distributions, frames, requirements.
#include "algorithms/alg1.hpp"

#include "algorithms/algorithm.hpp"
#include "algorithms/u_sequence.hpp"
#include "geometry/errors.hpp"
#include "model/view.hpp"

#include <gtest/gtest.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;

Point pq(long a, long b, long c, long d) { return {q(a, b), q(c, d)}; }

std::unique_ptr<Algorithm> alg1(const std::string& u = "", const std::string& weights = "") {
  AlgorithmSpec s{"alg1", {}, 0};
  if (!u.empty()) s.params["u"] = u;
  if (!weights.empty()) s.params["weights"] = weights;
  return make_algorithm(s);
}

View blind_view(bool others_here) {
  View v;
  v.dimension = 2;
  v.others_here = others_here;
  return v;
}

TEST(USequence, Circle) {
  const auto u = make_u_sequence("circle");
  EXPECT_EQ(u->at(0), pt(0, 1));
  EXPECT_EQ(u->at(1), pq(3, 5, 4, 5));
  EXPECT_EQ(u->at(2), pq(4, 5, 3, 5));  // t = 1/3
  EXPECT_EQ(u->at(3), pq(15, 17, 8, 17));  // t = 1/4
  EXPECT_FALSE(u->period().has_value());
  EXPECT_EQ(u->spelling(), "circle");
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(norm2(u->at(i)), 1) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(u->at(i), u->at(j));
  }
}

TEST(USequence, AlternatingAndPeriodic) {
  const auto a = make_u_sequence("alternating");
  EXPECT_EQ(a->period(), std::optional<std::size_t>(2));
  EXPECT_EQ(a->at(0), pt(1, 0));
  EXPECT_EQ(a->at(1), pt(0, 1));
  EXPECT_EQ(a->at(4), pt(1, 0));
  const auto p = make_u_sequence("periodic:1/2,0;0,-1;3,4");
  EXPECT_EQ(p->period(), std::optional<std::size_t>(3));
  EXPECT_EQ(p->at(0), pq(1, 2, 0, 1));
  EXPECT_EQ(p->at(4), pt(0, -1));
  EXPECT_EQ(p->spelling(), "periodic:1/2,0;0,-1;3,4");
}

TEST(USequence, Malformed) {
  for (const char* s : {"square", "periodic:", "periodic:1,x", "periodic:1,0;", "periodic:1;2", "Circle"}) {
    try {
      make_u_sequence(s);
      ADD_FAILURE() << "accepted " << s;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
    }
  }
}

TEST(Alg1, CircleDistribution) {
  const auto a = alg1();
  EXPECT_TRUE(a->infinite());
  EXPECT_EQ(a->spec().params.at("u"), "circle");
  const Distribution d = a->distribution(blind_view(true), Expansion{3});
  ASSERT_EQ(d.outcomes.size(), 3u);
  EXPECT_EQ(d.outcomes[0].destination, pt(0, 1));
  EXPECT_EQ(d.outcomes[1].destination, pq(3, 5, 4, 5));
  EXPECT_EQ(d.outcomes[2].destination, pq(4, 5, 3, 5));
  EXPECT_EQ(d.outcomes[0].probability, q(1, 2));
  EXPECT_EQ(d.outcomes[1].probability, q(1, 4));
  EXPECT_EQ(d.outcomes[2].probability, q(1, 8));
  EXPECT_EQ(d.outcomes[0].coins, 1);
  EXPECT_EQ(d.outcomes[1].coins, 2);
  EXPECT_EQ(d.outcomes[2].coins, 3);
  EXPECT_EQ(d.residual, q(1, 8));
  EXPECT_TRUE(d.exact);

  // Default expansion: 32 outcomes, residual 2^-32.
  const Distribution e = a->distribution(blind_view(true));
  ASSERT_EQ(e.outcomes.size(), 32u);
  EXPECT_EQ(e.residual, power_of_two(-32));
  EXPECT_EQ(e.total() + e.residual, 1);
  EXPECT_EQ(e.outcomes[31].probability, power_of_two(-32));
  EXPECT_EQ(e.outcomes[31].coins, 32);
}

TEST(Alg1, AlternatingMergesExactly) {
  const auto a = alg1("alternating");
  EXPECT_FALSE(a->infinite());
  const Distribution d = a->distribution(blind_view(true));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[0].probability, q(2, 3));
  EXPECT_EQ(d.outcomes[1].destination, pt(0, 1));
  EXPECT_EQ(d.outcomes[1].probability, q(1, 3));
  // E[coins | u(0)] = 1 + 2/3, E[coins | u(1)] = 2 + 2/3: overall 2, the
  // mean of the geometric number of tosses.
  EXPECT_EQ(d.outcomes[0].coins, q(5, 3));
  EXPECT_EQ(d.outcomes[1].coins, q(8, 3));
  EXPECT_EQ(d.outcomes[0].probability * d.outcomes[0].coins + d.outcomes[1].probability * d.outcomes[1].coins, 2);
  EXPECT_EQ(d.residual, 0);
  // max_outcomes does not matter for a periodic sequence.
  EXPECT_EQ(a->distribution(blind_view(true), Expansion{1}).outcomes.size(), 2u);
}

TEST(Alg1, PeriodicWithRepeatedValues) {
  // r = 3: u(j) gets 2^(2-j)/7, i.e. 4/7, 2/7, 1/7; (1,0) appears twice.
  const auto a = alg1("periodic:1,0;0,1;1,0");
  const Distribution d = a->distribution(blind_view(true));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[0].probability, q(5, 7));
  EXPECT_EQ(d.outcomes[1].destination, pt(0, 1));
  EXPECT_EQ(d.outcomes[1].probability, q(2, 7));
  // Coins given j: j + 1 + 3/7.  Merged (1,0): (4/7 * 10/7 + 1/7 * 24/7) / (5/7) = 64/35.
  EXPECT_EQ(d.outcomes[0].coins, q(64, 35));
  EXPECT_EQ(d.outcomes[1].coins, q(17, 7));
  EXPECT_EQ(d.total(), 1);
}

TEST(Alg1, PeriodicSingleValue) {
  const auto a = alg1("periodic:2,3");
  const Distribution d = a->distribution(blind_view(true));
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].destination, pt(2, 3));
  EXPECT_EQ(d.outcomes[0].probability, 1);
  EXPECT_EQ(d.outcomes[0].coins, 2);  // 1 + 1/(2 - 1)
}

TEST(Alg1, CollinearPeriodicRunsOnTheLine) {
  const auto a = alg1("periodic:1,0;-1/2,0");
  const Requirements r = a->requirements();
  EXPECT_EQ(r.dimensions, (std::vector<int>{1, 2}));
  Model line;
  line.dimension = 1;
  EXPECT_NO_THROW(check_model(*a, line));
  View v = blind_view(true);
  v.dimension = 1;
  const Distribution d = a->distribution(v);
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[0].probability, q(2, 3));
  EXPECT_EQ(d.outcomes[1].destination, pq(-1, 2, 0, 1));
  EXPECT_EQ(d.outcomes[1].probability, q(1, 3));
}

TEST(Alg1, AloneStays) {
  for (const std::string u : {"circle", "alternating", "periodic:1,0;0,1;1,0"}) {
    const Distribution d = alg1(u)->distribution(blind_view(false));
    ASSERT_EQ(d.outcomes.size(), 1u) << u;
    EXPECT_EQ(d.outcomes[0].destination, Point{});
    EXPECT_EQ(d.outcomes[0].probability, 1);
    EXPECT_EQ(d.outcomes[0].coins, 0);
    EXPECT_EQ(d.residual, 0);
  }
}

TEST(Alg1, BlindRobotUnderRotatedAndMirroredFrames) {
  // Two robots together at p = (1,2): robot 0 sees only the bit.
  const Point p = pt(1, 2);
  const Configuration c = {{p, p}, {p, p}};
  const Model m;  // plane, blind, weak local
  const auto a = alg1("alternating");
  const Frame rotated{pt(2, 1), Handedness::direct};
  const Frame mirrored{pt(2, 1), Handedness::mirrored};
  for (const Frame& f : {rotated, mirrored}) {
    const View v = view_of(c, m, 0, f);
    ASSERT_TRUE(v.others_here.has_value());
    EXPECT_TRUE(*v.others_here);
    EXPECT_FALSE(v.occupied.has_value());  // blind
  }
  const Distribution dr = a->distribution(view_of(c, m, 0, rotated));
  const Distribution dm = a->distribution(view_of(c, m, 0, mirrored));
  // The view is the same, so the local outcomes are the same.
  ASSERT_EQ(dr.outcomes.size(), 2u);
  ASSERT_EQ(dm.outcomes.size(), 2u);
  // u = (0,1): p + z u = (1,2) + (2+i) i = (0,4); p + z conj(u) = (1,2) + (2+i)(-i) = (2,0).
  EXPECT_EQ(dr.outcomes[1].destination, pt(0, 1));
  EXPECT_EQ(to_global(rotated, p, dr.outcomes[1].destination), pt(0, 4));
  EXPECT_EQ(to_global(mirrored, p, dm.outcomes[1].destination), pt(2, 0));
  // u = (1,0) is real: both frames send it to p + z = (3,3).
  EXPECT_EQ(to_global(rotated, p, dr.outcomes[0].destination), pt(3, 3));
  EXPECT_EQ(to_global(mirrored, p, dm.outcomes[0].destination), pt(3, 3));
}

TEST(Alg1, WeakBitCountsARobotPassingThrough) {
  // Robot 1 is moving and paused at robot 0's location: robot 0 sees the bit.
  const Configuration c = {{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(5, 0)}};
  EXPECT_TRUE(*view_of(c, Model{}, 0, Frame::identity()).others_here);
  const Configuration d = {{pt(0, 0), pt(0, 0)}, {pt(1, 0), pt(0, 0)}};
  EXPECT_FALSE(*view_of(d, Model{}, 0, Frame::identity()).others_here);
}

TEST(Alg1, RequirementsAndDimension) {
  const auto circle = alg1();
  const Requirements r = circle->requirements();
  EXPECT_EQ(r.dimensions, std::vector<int>{2});
  EXPECT_EQ(r.vision, Vision::blind);
  EXPECT_EQ(r.multiplicity, Multiplicity::weak_local);
  EXPECT_EQ(r.defaults.dimension, 2);
  EXPECT_EQ(r.defaults.moves, Moves::rigid);
  EXPECT_EQ(r.defaults.min_move, 0);
  Model line;
  line.dimension = 1;
  EXPECT_THROW(check_model(*circle, line), InputError);
  EXPECT_THROW(check_model(*alg1("alternating"), line), InputError);  // (0,1) is not real
  Model no_bit;
  no_bit.multiplicity = Multiplicity::none;
  EXPECT_THROW(check_model(*circle, no_bit), InputError);
  Model sees;
  sees.vision = Vision::locations;  // more sensors than needed are fine
  EXPECT_NO_THROW(check_model(*circle, sees));
  EXPECT_NO_THROW(check_model(*circle, Model{}));
}

TEST(Alg1, InverseSquareIsMarkedInexact) {
  const auto a = alg1("", "inverse-square");
  EXPECT_TRUE(a->infinite());
  EXPECT_EQ(a->spec().params.at("weights"), "inverse-square");
  const Distribution d = a->distribution(blind_view(true), Expansion{10});
  EXPECT_FALSE(d.exact);
  ASSERT_EQ(d.outcomes.size(), 10u);
  EXPECT_EQ(d.outcomes[0].destination, pt(0, 1));  // u(0) for i = 1
  EXPECT_NEAR(d.outcomes[0].probability.get_d(), 6.0 / (M_PI * M_PI), 1e-12);
  EXPECT_NEAR(d.outcomes[1].probability.get_d(), 6.0 / (4 * M_PI * M_PI), 1e-12);
  EXPECT_GT(d.residual, 0);
  EXPECT_EQ(d.total() + d.residual, 1);
  // The alone case stays exact.
  EXPECT_TRUE(a->distribution(blind_view(false)).exact);
}

TEST(Alg1, BadParameters) {
  EXPECT_THROW(alg1("", "uniform"), InputError);
  EXPECT_THROW(alg1("spiral"), InputError);
  EXPECT_THROW(make_algorithm({"alg1", {{"colour", "red"}}, 0}), InputError);
  EXPECT_THROW(make_algorithm({"alg9", {}, 0}), InputError);
}


/// The periodic distribution as the paper states it, merged one index at a
/// time with add_merged(): the reference for the linear construction.
Distribution periodic_reference(const std::vector<Point>& values) {
  const std::size_t r = values.size();
  const Rational denom = power_of_two(static_cast<long>(r)) - 1;
  Distribution d;
  for (std::size_t j = 0; j < r; ++j) {
    const Rational p = power_of_two(static_cast<long>(r - j - 1)) / denom;
    const Rational coins = Rational(static_cast<long>(j + 1)) + Rational(static_cast<long>(r)) / denom;
    add_merged(d, {p, values[j], coins});
  }
  return d;
}

TEST(Alg1, PeriodicDistributionEqualsMergingOneIndexAtATime) {
  // Periods 1 to 70 (past the 64 bits of a limb), values repeating in
  // several patterns, some distinct.
  for (std::size_t r = 1; r <= 70; r += (r < 10 ? 1 : 7)) {
    for (int pattern = 0; pattern < 3; ++pattern) {
      std::vector<Point> values;
      std::string spelling = "periodic:";
      for (std::size_t j = 0; j < r; ++j) {
        const long v = pattern == 0 ? static_cast<long>(j % 3) : pattern == 1 ? static_cast<long>((j * j) % 7) : static_cast<long>(j);
        values.push_back(pt(v, 1 - v));
        spelling += (j ? ";" : "") + std::to_string(v) + "," + std::to_string(1 - v);
      }
      const Distribution d = alg1(spelling)->distribution(blind_view(true));
      const Distribution ref = periodic_reference(values);
      ASSERT_EQ(d.outcomes.size(), ref.outcomes.size()) << spelling;
      for (std::size_t i = 0; i < d.outcomes.size(); ++i) {
        EXPECT_EQ(d.outcomes[i].destination, ref.outcomes[i].destination) << spelling << " outcome " << i;
        EXPECT_EQ(d.outcomes[i].probability, ref.outcomes[i].probability) << spelling << " outcome " << i;
        EXPECT_EQ(d.outcomes[i].coins, ref.outcomes[i].coins) << spelling << " outcome " << i;
        // Canonical (reduced) values, as every Rational must be.
        EXPECT_EQ(gcd(d.outcomes[i].probability.get_num(), d.outcomes[i].probability.get_den()), 1);
      }
      EXPECT_EQ(d.total(), 1) << spelling;
      EXPECT_EQ(d.residual, 0);
    }
  }
}

TEST(Alg1, LongPeriodicSequence) {
  // 20 000 values alternating (1,0), (0,1): the distribution of
  // `alternating`, 2/3 and 1/3.  (Merging one index at a time made this take
  // minutes; `/usr/bin/time ascat verify` on such a certificate is in
  // docs/reliability.md.)
  std::string spelling = "periodic:";
  for (int j = 0; j < 20000; ++j) spelling += (j ? ";" : "") + std::string(j % 2 ? "0,1" : "1,0");
  const auto a = alg1(spelling);
  const Distribution d = a->distribution(blind_view(true));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[0].probability, q(2, 3));
  EXPECT_EQ(d.outcomes[1].probability, q(1, 3));
  EXPECT_EQ(a->distribution(blind_view(true)).outcomes[1].destination, pt(0, 1));
}

TEST(Alg1, CircleExpansionLongAndExact) {
  const Distribution d = alg1()->distribution(blind_view(true), Expansion{4096});
  ASSERT_EQ(d.outcomes.size(), 4096u);
  EXPECT_EQ(d.residual, power_of_two(-4096));
  EXPECT_EQ(d.outcomes[4095].probability, power_of_two(-4096));
  EXPECT_EQ(d.outcomes[4095].coins, 4096);
  EXPECT_EQ(d.total() + d.residual, 1);
}

TEST(USequence, LongSpellingIsEchoedCut) {
  std::string spelling = "periodic:";
  for (int j = 0; j < 5000; ++j) spelling += "1,0;";
  spelling += "x";
  try {
    make_u_sequence(spelling);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
    EXPECT_NE(std::string(e.what()).find("(20010 chars)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ascat
