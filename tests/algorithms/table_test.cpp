// The `table` algorithm: a user-given finite distribution.
#include "algorithms/table.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"
#include "geometry/similarity.hpp"
#include "model/view.hpp"

#include <gtest/gtest.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;


std::unique_ptr<Algorithm> table(const std::string& outcomes) {
  return make_algorithm({"table", {{"outcomes", outcomes}}, 0});
}

View view(std::optional<bool> bit) {
  View v;
  v.others_here = bit;
  return v;
}

TEST(Table, Distribution) {
  const auto a = table("1/2:0,0;1/4:1,0;1/4:0,-1");
  EXPECT_FALSE(a->infinite());
  const Distribution d = a->distribution(view(true));
  ASSERT_EQ(d.outcomes.size(), 3u);
  EXPECT_EQ(d.outcomes[0].destination, pt(0, 0));
  EXPECT_EQ(d.outcomes[0].probability, q(1, 2));
  EXPECT_EQ(d.outcomes[1].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[1].probability, q(1, 4));
  EXPECT_EQ(d.outcomes[2].destination, pt(0, -1));
  EXPECT_EQ(d.outcomes[2].probability, q(1, 4));
  for (const Outcome& o : d.outcomes) EXPECT_EQ(o.coins, 2);  // ceil(log2 3)
  EXPECT_EQ(d.residual, 0);
  EXPECT_TRUE(d.exact);
  EXPECT_EQ(a->spec().name, "table");
  EXPECT_EQ(a->spec().params.at("outcomes"), "1/2:0,0;1/4:1,0;1/4:0,-1");
}

TEST(Table, WithAndWithoutTheWeakBit) {
  const auto a = table("1/2:1,0;1/2:-1,0");
  // Bit says alone: stay.
  const Distribution alone = a->distribution(view(false));
  ASSERT_EQ(alone.outcomes.size(), 1u);
  EXPECT_EQ(alone.outcomes[0].destination, Point{});
  EXPECT_EQ(alone.outcomes[0].probability, 1);
  // Bit says others here: draw.
  EXPECT_EQ(a->distribution(view(true)).outcomes.size(), 2u);
  // No bit in the model (Theorem 10's robots): always draw.
  const Distribution blind = a->distribution(view(std::nullopt));
  ASSERT_EQ(blind.outcomes.size(), 2u);
  EXPECT_EQ(blind.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(blind.outcomes[1].destination, pt(-1, 0));
  EXPECT_EQ(blind.outcomes[0].coins, 1);
  // A model without the bit is accepted.
  Model none;
  none.multiplicity = Multiplicity::none;
  EXPECT_NO_THROW(check_model(*a, none));
}

// The blind families through the views the engine builds: on the line and
// in the plane, with weak local multiplicity and without, a robot alone
// (robot 0) stays only when the model gives it the bit, and a robot of a
// stack (robots 1 and 2) always draws.  Vision, more than table needs, is
// ignored.
TEST(Table, BlindFamiliesInEveryModel) {
  const auto a = table("1/2:1,0;1/2:-1,0");
  const Configuration c = {{pt(0, 0), pt(0, 0)}, {pt(3, 0), pt(3, 0)}, {pt(3, 0), pt(3, 0)}};
  for (int dimension : {1, 2}) {
    for (Multiplicity multiplicity : {Multiplicity::weak_local, Multiplicity::none}) {
      for (Vision vision : {Vision::blind, Vision::locations}) {
        const Model m{dimension, vision, multiplicity, Moves::rigid, Rational(0)};
        SCOPED_TRACE(describe(m));
        ASSERT_NO_THROW(check_model(*a, m));
        const Distribution alone = a->distribution(view_of(c, m, 0, Frame::identity()));
        EXPECT_EQ(alone.outcomes.size(), multiplicity == Multiplicity::weak_local ? 1u : 2u);
        if (multiplicity == Multiplicity::weak_local) EXPECT_EQ(alone.outcomes[0].destination, Point{});
        for (int k : {1, 2}) EXPECT_EQ(a->distribution(view_of(c, m, k, Frame::identity())).outcomes.size(), 2u);
      }
    }
  }
}

TEST(Table, MergesEqualDestinations) {
  const auto a = table("1/4:1,0;1/2:0,0;1/4:1,0");
  const Distribution d = a->distribution(view(std::nullopt));
  ASSERT_EQ(d.outcomes.size(), 2u);
  EXPECT_EQ(d.outcomes[0].destination, pt(1, 0));
  EXPECT_EQ(d.outcomes[0].probability, q(1, 2));
  EXPECT_EQ(d.outcomes[1].destination, pt(0, 0));
  EXPECT_EQ(d.outcomes[1].coins, 1);  // two outcomes after merging
}

TEST(Table, SingleOutcomeUsesNoCoin) {
  const Distribution d = table("1:2,3")->distribution(view(true));
  ASSERT_EQ(d.outcomes.size(), 1u);
  EXPECT_EQ(d.outcomes[0].coins, 0);
  EXPECT_EQ(d.outcomes[0].destination, pt(2, 3));
}

TEST(Table, Dimensions) {
  EXPECT_EQ(table("1/2:1,0;1/2:-3,0")->requirements().dimensions, (std::vector<int>{1, 2}));
  EXPECT_EQ(table("1/2:1,0;1/2:0,1")->requirements().dimensions, std::vector<int>{2});
  Model line;
  line.dimension = 1;
  EXPECT_THROW(check_model(*table("1/2:1,0;1/2:0,1"), line), InputError);
  EXPECT_NO_THROW(check_model(*table("1:1,0"), line));
}

void expect_rejected(const std::string& outcomes, const std::string& mentioned) {
  try {
    table(outcomes);
    ADD_FAILURE() << "accepted " << outcomes;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(mentioned), std::string::npos) << e.what();
  }
}

TEST(Table, Malformed) {
  expect_rejected("", "--outcomes");
  expect_rejected("1/2:0,0;1/2", "'1/2'");              // no colon
  expect_rejected("1/2:0,0;", "''");                     // empty item
  expect_rejected("x:0,0", "'x'");                       // bad probability
  expect_rejected("1/2:0;1/2:1,0", "'0'");               // bad point
  expect_rejected("1/2:0,0;1/2:1,y", "'1,y'");
  expect_rejected("0:0,0;1:1,0", "non-positive");
  expect_rejected("-1/2:0,0;3/2:1,0", "non-positive");
  EXPECT_THROW(make_algorithm({"table", {}, 0}), InputError);
  EXPECT_THROW(make_algorithm({"table", {{"outcomes", "1:0,0"}, {"u", "circle"}}, 0}), InputError);
}

TEST(Table, EveryMessageNamesTheOption) {
  // The CLI prints the message alone, so it must say which option to fix.
  for (const std::string bad : {"", "1/2:0,0;1/2", "x:0,0", "1/2:0;1/2:1,0", "1/2:0,0;1/2:1,y", "0:0,0;1:1,0",
                                "1/2:0,0"}) {
    try {
      table(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--outcomes: ", 0), 0u) << e.what();
    }
  }
}

TEST(Table, SumMustBeOne) {
  expect_rejected("1/2:0,0;1/3:1,0", "5/6");
  expect_rejected("1/2:0,0;1/2:1,0;1/2:2,0", "3/2");
  expect_rejected("1/2:0,0", "1/2, not 1");
}

}  // namespace
}  // namespace ascat
