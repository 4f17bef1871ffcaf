// The integer path of the search must build exactly what the exact path
// builds: the same states with the same ids and encodings, the same actions
// in the same order, the same statistics.  Each setting below is explored
// both ways and compared; each also checks that the integer path really ran
// (or, for the last ones, that it gave way where it must).
#include "engine/explore/explorer.hpp"
#include "engine/explore/integer_successors.hpp"
#include "engine/io/start.hpp"

#include <gtest/gtest.h>

#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;
using test::q;

struct Setting {
  AlgorithmSpec algorithm;
  Model model;
  ProposalOptions proposals;
  Quotient quotient = Quotient::similarity;
  std::size_t max_states = 3000;
  std::size_t max_coord_bits = 128;
  Expansion expansion{};
};

Model model(int dimension, Moves moves = Moves::rigid, Multiplicity mult = Multiplicity::weak_local) {
  Model m;
  m.dimension = dimension;
  m.moves = moves;
  m.multiplicity = mult;
  return m;
}

ProposalOptions proposals(ProposalSet set) {
  ProposalOptions o;
  o.set = set;
  return o;
}

struct Run {
  std::unique_ptr<Algorithm> algorithm;
  std::unique_ptr<SuccessorGenerator> generator;
  std::unique_ptr<Explorer> explorer;
};

Run explore(const Setting& s, const Configuration& start, ArithmeticPath path) {
  Run r;
  r.algorithm = make_algorithm(s.algorithm);
  r.generator = std::make_unique<SuccessorGenerator>(s.model, *r.algorithm, s.proposals, s.expansion);
  ExplorationLimits lim;
  lim.max_states = s.max_states;
  lim.max_coord_bits = s.max_coord_bits;
  ProgressOptions quiet;
  quiet.show = false;
  r.explorer = std::make_unique<Explorer>(*r.generator, s.quotient, lim, quiet, path);
  r.explorer->explore(start);
  return r;
}

/// Explores both ways, compares everything, returns the integer path's
/// number of states expanded by it.
std::size_t expect_same(const Setting& s, const Configuration& start) {
  const Run fast = explore(s, start, ArithmeticPath::integer_first);
  const Run exact = explore(s, start, ArithmeticPath::exact_only);
  const Explorer& a = *fast.explorer;
  const Explorer& b = *exact.explorer;
  EXPECT_EQ(b.integer_states(), 0u);
  EXPECT_EQ(a.stats().states, b.stats().states);
  EXPECT_EQ(a.stats().expanded, b.stats().expanded);
  EXPECT_EQ(a.stats().transitions, b.stats().transitions);
  EXPECT_EQ(a.stats().dropped, b.stats().dropped);
  EXPECT_EQ(a.stats().truncated_actions, b.stats().truncated_actions);
  EXPECT_EQ(a.stats().stop, b.stats().stop);
  const std::size_t n = std::min(a.store().size(), b.store().size());
  std::size_t first_difference = n;
  for (StateId i = 0; i < n && first_difference == n; ++i) {
    if (a.store().encoding(i) != b.store().encoding(i)) first_difference = i;
  }
  EXPECT_EQ(first_difference, n) << "the stores differ from this state on";
  const GameGraph &ga = a.graph(), &gb = b.graph();
  EXPECT_EQ(ga.action_begin, gb.action_begin);
  EXPECT_EQ(ga.target_begin, gb.target_begin);
  EXPECT_EQ(ga.targets, gb.targets);
  EXPECT_EQ(ga.collision, gb.collision);
  // The probabilities, escapes and coins, and the table of their values.
  EXPECT_EQ(ga.target_probability, gb.target_probability);
  EXPECT_EQ(ga.action_values, gb.action_values);
  EXPECT_EQ(ga.value_pairs, gb.value_pairs);
  EXPECT_EQ(ga.values, gb.values);
  EXPECT_EQ(ga.explored, gb.explored);
  EXPECT_EQ(ga.actions.size(), gb.actions.size());
  for (std::size_t i = 0; i < std::min(ga.actions.size(), gb.actions.size()); ++i) {
    EXPECT_EQ(ga.actions[i].robot, gb.actions[i].robot) << "action " << i;
    EXPECT_EQ(ga.actions[i].compute, gb.actions[i].compute) << "action " << i;
    EXPECT_EQ(ga.actions[i].escape, gb.actions[i].escape) << "action " << i;
  }
  return a.integer_states();
}

Configuration together(int n) { return Configuration(static_cast<std::size_t>(n), Robot{pt(0, 0), pt(0, 0)}); }

TEST(IntegerSuccessors, Alg1BasicAsTheBenchmark) {
  Setting s{{"alg1", {{"u", "alternating"}}, 4}, model(2), proposals(ProposalSet::basic)};
  EXPECT_GT(expect_same(s, together(4)), 100u);
}

TEST(IntegerSuccessors, Alg1ExtendedWithScalesFractionsAndCrossings) {
  Setting s{{"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, 3}, model(2), proposals(ProposalSet::extended)};
  s.proposals.scales = {q(2), q(1, 3)};
  s.proposals.fractions = {q(1, 2), q(2, 3)};
  // Two robots moving along crossing paths (at 23/7, 5/7 + ...): a crossing
  // point of interest, away from every symmetry of the start.
  const Configuration start{{pt(0, 0), pt(4, 1)}, {pt(3, -1), pt(1, 3)}, {pt(2, 5), pt(2, 5)}};
  EXPECT_GT(expect_same(s, start), 10u);
}

TEST(IntegerSuccessors, Alg1CircleTruncatedDistributions) {
  Setting s{{"alg1", {{"u", "circle"}}, 3}, model(2), proposals(ProposalSet::extended)};
  s.expansion.max_outcomes = 3;
  s.max_states = 1500;
  EXPECT_GT(expect_same(s, together(3)), 10u);
}

TEST(IntegerSuccessors, TableOnTheLineFlexibleWithoutMultiplicity) {
  Setting s{{"table", {{"outcomes", "1/2:0,0;1/4:1,0;1/4:-3,0"}}, 3}, model(1, Moves::flexible, Multiplicity::none),
            proposals(ProposalSet::extended)};
  s.proposals.fractions = {q(1, 3)};
  s.proposals.scales = {q(3)};
  const Configuration start{{pt(0, 0), pt(0, 0)}, {pt(1, 0), pt(1, 0)}, {pt(2, 0), pt(2, 0)}};
  EXPECT_GT(expect_same(s, start), 10u);
}

TEST(IntegerSuccessors, MinMoveTranslationQuotientAndActiveRobots) {
  Setting s{{"alg1", {{"u", "alternating"}}, 3}, model(2, Moves::flexible), proposals(ProposalSet::extended)};
  s.model.min_move = q(1, 3);
  s.quotient = Quotient::translation;
  s.proposals.fractions = {q(1, 4), q(1, 2)};
  s.proposals.active = {0, 2};
  EXPECT_GT(expect_same(s, together(3)), 10u);
}

TEST(IntegerSuccessors, MirrorQuotientAndSmallCoordinateLimit) {
  Setting s{{"alg1", {{"u", "alternating"}}, 3}, model(2), proposals(ProposalSet::basic)};
  s.quotient = Quotient::direct_similarity;
  s.max_coord_bits = 6;  // successors beyond it are dropped, on both paths alike
  const std::size_t integer = expect_same(s, together(3));
  EXPECT_GT(integer, 10u);
}

TEST(IntegerSuccessors, HugeCoordinatesTakeTheExactPath) {
  // Coordinates beyond 2^61 cannot be held by the integer path; with the
  // translation quotient they stay in every state.
  Setting s{{"alg1", {{"u", "alternating"}}, 3}, model(2), proposals(ProposalSet::basic)};
  s.quotient = Quotient::translation;
  s.max_states = 300;
  const Rational big(mpz_class(1) << 70);
  const Configuration start{{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(0, 0)}, {Point(big, q(0)), Point(big, q(0))}};
  EXPECT_EQ(expect_same(s, start), 0u);
  EXPECT_GT(explore(s, start, ArithmeticPath::integer_first).explorer->stats().expanded, 10u);
}

TEST(IntegerSuccessors, SuccessorsThatOverflowFallBackOneByOne) {
  // The parent fits in 61 bits, but a scale of 1/3 takes its successors
  // over 2^61: those alone are computed exactly.
  Setting s{{"alg1", {{"u", "alternating"}}, 3}, model(2), proposals(ProposalSet::extended)};
  s.quotient = Quotient::translation;
  s.proposals.scales = {q(1, 3)};
  s.max_states = 400;
  const Rational near((mpz_class(1) << 60) - 1);
  const Configuration start{{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(0, 0)}, {Point(near, q(0)), Point(near, q(0))}};
  EXPECT_GT(expect_same(s, start), 0u);
  EXPECT_GT(explore(s, start, ArithmeticPath::integer_first).explorer->exact_fallbacks(), 0u);
}

// Fractions of the way make canonical coordinates grow quickly: after about
// a thousand states of this search they pass 64 bits, where a gcd that was
// narrowed to 64 bits once divided by zero or stored a configuration that
// does not exist.  Both paths must agree to the last byte.
TEST(IntegerSuccessors, FractionsGrowCoordinatesPast64Bits) {
  Setting s{{"alg1", {{"u", "alternating"}}, 2}, model(2), proposals(ProposalSet::extended)};
  s.proposals.fractions = {q(1, 2)};
  s.max_states = 2500;
  EXPECT_GT(expect_same(s, together(2)), 1000u);
}

// The vision algorithms: the integer path computes their views and frames
// in integers, asks the algorithm once per distinct view (up to scale) and
// must list exactly what the exact generator lists.
Model seeing(int dimension, Moves moves, Multiplicity mult) {
  Model m = model(dimension, moves, mult);
  m.vision = Vision::locations;
  return m;
}

Configuration stacks(std::initializer_list<int> sizes) {
  Configuration c;
  int x = 0;
  for (const int s : sizes) {
    for (int i = 0; i < s; ++i) c.push_back({pt(x, 0), pt(x, 0)});
    ++x;
  }
  return c;
}

Configuration line(int n) {
  Configuration c;
  for (int i = 0; i < n; ++i) c.push_back({pt(i, 0), pt(i, 0)});
  return c;
}

/// Robots together, in stacks, and on a line (with the weak bit, robots
/// alone on a line stay: the line then has a stack).
std::vector<std::pair<std::string, Configuration>> starts(const Setting& s) {
  if (s.model.weak_local()) {
    return {{"together", together(3)}, {"stacks:2,1", stacks({2, 1})}, {"stacks:2,1,1", stacks({2, 1, 1})}};
  }
  return {{"together", together(3)}, {"stacks:2,1", stacks({2, 1})}, {"line", line(3)}};
}

TEST(IntegerSuccessors, VisionAlg2OnTheLine) {
  Setting s{{"alg2", {}, 3}, seeing(1, Moves::flexible, Multiplicity::weak_local), proposals(ProposalSet::extended)};
  s.max_states = 2000;
  for (const auto& [name, start] : starts(s)) {
    SCOPED_TRACE(name);
    EXPECT_GT(expect_same(s, start), 10u);
  }
  // Fractions of the way and a scale: more stops, frames and sizes.
  s.proposals.fractions = {q(1, 2), q(1, 3)};
  s.proposals.scales = {q(2)};
  s.max_states = 1200;
  EXPECT_GT(expect_same(s, together(3)), 10u);
  Setting basic = s;
  basic.proposals = proposals(ProposalSet::basic);
  EXPECT_GT(expect_same(basic, stacks({2, 2})), 10u);
}

TEST(IntegerSuccessors, VisionAlg3InThePlane) {
  Setting s{{"alg3", {}, 3}, seeing(2, Moves::flexible, Multiplicity::weak_local), proposals(ProposalSet::extended)};
  s.max_states = 600;
  for (const auto& [name, start] : starts(s)) {
    SCOPED_TRACE(name);
    EXPECT_GT(expect_same(s, start), 10u);
  }
  s.proposals.fractions = {q(1, 2)};
  s.max_states = 400;
  EXPECT_GT(expect_same(s, together(3)), 10u);
}

TEST(IntegerSuccessors, VisionDp09WithSuggestionsInThePlaneAndOnTheLine) {
  for (const char* candidates : {"basic", "pairs"}) {
    Setting s{{"dp09", {{"candidates", candidates}}, 5}, seeing(2, Moves::rigid, Multiplicity::none),
              proposals(ProposalSet::extended)};
    s.max_states = 1500;
    SCOPED_TRACE(candidates);
    EXPECT_GT(expect_same(s, stacks({2, 3})), 10u);
    EXPECT_GT(expect_same(s, line(3)), 10u);
    s.model.multiplicity = Multiplicity::weak_local;
    s.algorithm.robots = 3;
    EXPECT_GT(expect_same(s, together(3)), 10u);
  }
  Setting l{{"dp09", {}, 3}, seeing(1, Moves::flexible, Multiplicity::none), proposals(ProposalSet::extended)};
  l.proposals.fractions = {q(1, 2)};
  l.max_states = 1500;
  EXPECT_GT(expect_same(l, stacks({2, 1})), 10u);
  EXPECT_GT(expect_same(l, together(3)), 10u);
  Setting b{{"dp09", {}, 4}, seeing(2, Moves::rigid, Multiplicity::none), proposals(ProposalSet::basic)};
  b.max_states = 1500;
  EXPECT_GT(expect_same(b, stacks({2, 2})), 10u);
}

TEST(IntegerSuccessors, VisionCdpim10AndBt17) {
  for (const char* name : {"cdpim10", "bt17"}) {
    SCOPED_TRACE(name);
    // Every frame gives these robots their own view and n^2 (cdpim10) or
    // k + 1 (bt17) outcomes: few expansions fill the store.
    Setting s{{name, {}, 3}, seeing(2, Moves::rigid, Multiplicity::none), proposals(ProposalSet::extended)};
    s.max_states = 3000;
    for (const auto& [start_name, start] : starts(s)) {
      SCOPED_TRACE(start_name);
      EXPECT_GT(expect_same(s, start), 2u);
    }
    Setting l{{name, {}, 3}, seeing(1, Moves::flexible, Multiplicity::weak_local), proposals(ProposalSet::extended)};
    l.max_states = 800;
    EXPECT_GT(expect_same(l, together(3)), 10u);
    EXPECT_GT(expect_same(l, stacks({2, 1})), 10u);
  }
}

TEST(IntegerSuccessors, VisionFallsBackToTheExactPath) {
  // Views of coordinates beyond 2^61 cannot be held: those states take the
  // exact path; near 2^60 some views and successors fit and some do not.
  for (const char* name : {"alg2", "dp09"}) {
    SCOPED_TRACE(name);
    Setting s{{name, {}, 3}, seeing(1, Moves::flexible, Multiplicity::weak_local), proposals(ProposalSet::extended)};
    s.quotient = Quotient::translation;
    s.max_states = 300;
    const Rational big(mpz_class(1) << 70);
    const Configuration huge{{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(0, 0)}, {Point(big, q(0)), Point(big, q(0))}};
    EXPECT_EQ(expect_same(s, huge), 0u);
    const Rational near((mpz_class(1) << 59) + 1);
    const Configuration edge{{pt(0, 0), pt(0, 0)}, {pt(0, 0), pt(0, 0)}, {Point(near, q(0)), Point(near, q(0))}};
    const ascat::Run run = explore(s, edge, ArithmeticPath::integer_first);
    EXPECT_GT(run.explorer->integer_states(), 0u);
    EXPECT_LT(run.explorer->integer_states(), run.explorer->stats().expanded);
    expect_same(s, edge);
  }
  // A small coordinate limit drops successors alike on both paths.
  Setting s{{"alg3", {}, 3}, seeing(2, Moves::flexible, Multiplicity::weak_local), proposals(ProposalSet::extended)};
  s.max_coord_bits = 8;
  s.max_states = 400;
  EXPECT_GT(expect_same(s, together(3)), 10u);
}

// Start configurations whose coordinates lie near every boundary of the
// integer representation (2^31, 2^32, 2^60, and 2^64 and 2^127 beyond 2^61, where the integer
// path must give way), with fractions, scales and crossings, in every
// quotient.
TEST(IntegerSuccessors, StartsNearEveryMagnitudeInEveryQuotient) {
  std::size_t integer = 0;
  for (const int bits : {31, 32, 60, 64, 127}) {
    const Rational m(mpz_class(1) << bits);
    const Rational m1 = m - 1, half(mpz_class(1), mpz_class(2));
    // Robot 1 moves across robot 2's path; robot 0 and 3 are idle.
    const Configuration start{{pt(0, 0), pt(0, 0)},
                              {Point(m, q(0)), Point(m1, m + 1)},
                              {Point(q(3), m1), Point(m + half, q(1))},
                              {Point(q(-5), q(7)), Point(q(-5), q(7))}};
    for (Quotient quo : {Quotient::similarity, Quotient::direct_similarity, Quotient::translation}) {
      Setting s{{"alg1", {{"u", "periodic:1,0;0,1;-1,-1"}}, 4}, model(2, Moves::flexible),
                proposals(ProposalSet::extended)};
      s.quotient = quo;
      s.proposals.fractions = {q(1, 2), q(1, 3)};
      s.proposals.scales = {q(2), q(1, 3)};
      s.max_states = 150;
      SCOPED_TRACE("coordinates near 2^" + std::to_string(bits) + ", quotient " + to_string(quo));
      integer += expect_same(s, start);
    }
  }
  // Coordinates near 2^31 and 2^32 fit the integer path for a while; the
  // larger ones send almost every state to the exact path.  Both must run.
  EXPECT_GT(integer, 20u);
}

TEST(IntegerSuccessors, CoversWhatItCanReproduce) {
  const auto alg1 = make_algorithm({"alg1", {{"u", "alternating"}}, 3});
  const auto dp09 = make_algorithm({"dp09", {}, 3});
  Model vision = model(2);
  vision.vision = Vision::locations;
  EXPECT_TRUE(IntegerSuccessors::covers(model(2), *alg1, proposals(ProposalSet::extended)));
  // dp09's suggestions follow the Voronoi rule, which the integer path knows.
  EXPECT_TRUE(IntegerSuccessors::covers(vision, *dp09, proposals(ProposalSet::extended)));
  ProposalOptions huge = proposals(ProposalSet::extended);
  huge.scales = {Rational(mpz_class(1) << 80)};
  EXPECT_FALSE(IntegerSuccessors::covers(model(2), *alg1, huge));
}

}  // namespace
}  // namespace ascat
