// The adversary's proposals: frames (coincidence frames) and stops.
#include "schedulers/proposals.hpp"

#include "geometry/errors.hpp"
#include "model/model_rules.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;

Robot idle(const Point& p) { return {p, p}; }

ProposalOptions basic() {
  ProposalOptions o;
  o.set = ProposalSet::basic;
  return o;
}

bool contains(const std::vector<Frame>& fs, const Frame& f) { return std::find(fs.begin(), fs.end(), f) != fs.end(); }

TEST(Proposals, BasicFramesAreCoincidenceFrames) {
  // Robot 0 idle at the origin; robot 1 is passing through it towards
  // t = (2,1), so robot 0's bit is set and alg1 alternating offers u = (1,0)
  // and (0,1).
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const Model m;
  const Configuration c = {idle(pt(0, 0)), {pt(0, 0), pt(2, 1)}};
  const std::vector<Frame> fs = propose_frames(c, m, *a, 0, basic(), Expansion{});
  // identity; then for t = (2,1) and u in sorted order (0,1), (1,0):
  // (t - p)/u = (2+i)/i = 1 - 2i direct, (t - p)/conj(u) = (2+i)/(-i) = -1 + 2i mirrored,
  // (2+i)/1 direct and mirrored.
  const std::vector<Frame> expected = {Frame::identity(),
                                       {pt(1, -2), Handedness::direct},
                                       {pt(-1, 2), Handedness::mirrored},
                                       {pt(2, 1), Handedness::direct},
                                       {pt(2, 1), Handedness::mirrored}};
  EXPECT_EQ(fs, expected);
  // Each coincidence frame sends one outcome exactly onto t.
  for (std::size_t i = 1; i < fs.size(); ++i) {
    const Point u = (i <= 2) ? pt(0, 1) : pt(1, 0);
    EXPECT_EQ(to_global(fs[i], pt(0, 0), u), pt(2, 1)) << i;
  }
  for (const Frame& f : fs) EXPECT_FALSE(check_look_compute(c, m, {0, f}).has_value());
}

TEST(Proposals, BasicFramesAtAStackedPair) {
  // The robot at p = (1,1) with a stacked partner and a third robot at (3,2):
  // t - p = 2 + i for t = (3,2).
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const Configuration c = {idle(pt(1, 1)), idle(pt(1, 1)), idle(pt(3, 2))};
  const std::vector<Frame> fs = propose_frames(c, Model{}, *a, 1, basic(), Expansion{});
  EXPECT_TRUE(contains(fs, {pt(1, -2), Handedness::direct}));   // (t-p)/u, u = (0,1)
  EXPECT_TRUE(contains(fs, {pt(-1, 2), Handedness::mirrored})); // (t-p)/conj(u)
  EXPECT_TRUE(contains(fs, {pt(2, 1), Handedness::direct}));
  EXPECT_EQ(fs.size(), 5u);
  // The lone robot 2 stays whatever the frame: only the identity.
  EXPECT_EQ(propose_frames(c, Model{}, *a, 2, basic(), Expansion{}), std::vector<Frame>{Frame::identity()});
}

TEST(Proposals, ExtendedFrames) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const Configuration c = {idle(pt(0, 0)), {pt(0, 0), pt(2, 1)}};
  ProposalOptions o;  // extended
  o.scales = {q(2)};
  const std::vector<Frame> fs = propose_frames(c, Model{}, *a, 0, o, Expansion{});
  // Quarter turns and mirror of the identity, and a scale.
  EXPECT_TRUE(contains(fs, {pt(0, 1), Handedness::direct}));
  EXPECT_TRUE(contains(fs, {pt(-1, 0), Handedness::direct}));
  EXPECT_TRUE(contains(fs, {pt(0, -1), Handedness::direct}));
  EXPECT_TRUE(contains(fs, {pt(1, 0), Handedness::mirrored}));
  EXPECT_TRUE(contains(fs, {pt(2, 0), Handedness::direct}));
  EXPECT_TRUE(contains(fs, {pt(-2, 4), Handedness::mirrored}));
  // The basic ones come first, in the same order.
  const std::vector<Frame> b = propose_frames(c, Model{}, *a, 0, basic(), Expansion{});
  ASSERT_GE(fs.size(), b.size());
  EXPECT_TRUE(std::equal(b.begin(), b.end(), fs.begin()));
  // Duplicate-free: 4 base z values x 4 turns x 2 handednesses x 2 scales.
  std::set<std::pair<Point, bool>> seen;
  for (const Frame& f : fs) EXPECT_TRUE(seen.insert({f.z, f.mirrored()}).second);
  EXPECT_EQ(fs.size(), 32u);
}

TEST(Proposals, FramesOnTheLine) {
  const auto a = make_algorithm({"alg1", {{"u", "periodic:1,0;-1,0"}}, 0});
  Model line;
  line.dimension = 1;
  const Configuration c = {idle(pt(0, 0)), {pt(0, 0), pt(3, 0)}};
  // u sorted: -1, 1; t = 3: z = -3 and z = 3, direct only.
  const std::vector<Frame> fs = propose_frames(c, line, *a, 0, basic(), Expansion{});
  EXPECT_EQ(fs, (std::vector<Frame>{Frame::identity(), {pt(-3, 0), Handedness::direct}, {pt(3, 0), Handedness::direct}}));
  ProposalOptions o;
  o.scales = {q(1, 2)};
  const std::vector<Frame> ext = propose_frames(c, line, *a, 0, o, Expansion{});
  // Half turns: -1 is new, -3 and 3 map onto each other; no mirror; scales.
  EXPECT_EQ(ext.size(), 8u);
  for (const Frame& f : ext) {
    EXPECT_FALSE(f.mirrored());
    EXPECT_FALSE(check_frame(line, f).has_value());
  }
  EXPECT_TRUE(contains(ext, {pt(-1, 0), Handedness::direct}));
  EXPECT_TRUE(contains(ext, {Point(q(3, 2), q(0)), Handedness::direct}));
}

TEST(Proposals, PointsOfInterest) {
  const Configuration c = {{pt(0, 0), pt(2, 2)}, {pt(0, 2), pt(2, 0)}, idle(pt(0, 0))};
  EXPECT_EQ(points_of_interest(c, ProposalSet::basic), (std::vector<Point>{pt(0, 0), pt(0, 2), pt(2, 0), pt(2, 2)}));
  // Extended: the two paths cross at (1,1).
  EXPECT_EQ(points_of_interest(c, ProposalSet::extended),
            (std::vector<Point>{pt(0, 0), pt(0, 2), pt(1, 1), pt(2, 0), pt(2, 2)}));
}

TEST(Proposals, StopsAtPointsOfInterest) {
  // Robot 1 moves from 0 to 4; robots at 1 and 3 lie on its way, robot 3's
  // destination 5 does not.
  const Configuration c = {idle(pt(1, 0)), {pt(0, 0), pt(4, 0)}, idle(pt(3, 0)), {pt(7, 0), pt(5, 0)}};
  const Model rigid;
  const std::vector<MoveStep> ms = propose_moves(c, rigid, 1, basic());
  ASSERT_EQ(ms.size(), 3u);
  EXPECT_EQ(ms[0].to, pt(4, 0));  // the destination first
  EXPECT_EQ(ms[1].to, pt(1, 0));  // then by distance
  EXPECT_EQ(ms[2].to, pt(3, 0));
  for (const MoveStep& s : ms) {
    EXPECT_EQ(s.robot, 1);
    EXPECT_EQ(s.interrupt, Interrupt::no);
    EXPECT_FALSE(check_move(c, rigid, s).has_value());
  }
}

TEST(Proposals, FlexibleAddsInterrupts) {
  const Configuration c = {idle(pt(1, 0)), {pt(0, 0), pt(4, 0)}, idle(pt(3, 0))};
  Model flex;
  flex.moves = Moves::flexible;
  const std::vector<MoveStep> ms = propose_moves(c, flex, 1, basic());
  ASSERT_EQ(ms.size(), 5u);
  EXPECT_EQ(ms[0].to, pt(4, 0));
  EXPECT_EQ(ms[0].interrupt, Interrupt::no);  // reaching d never interrupts
  EXPECT_EQ(ms[1].to, pt(1, 0));
  EXPECT_EQ(ms[1].interrupt, Interrupt::no);
  EXPECT_EQ(ms[2].to, pt(1, 0));
  EXPECT_EQ(ms[2].interrupt, Interrupt::yes);
  EXPECT_EQ(ms[3].to, pt(3, 0));
  EXPECT_EQ(ms[4].to, pt(3, 0));
  EXPECT_EQ(ms[4].interrupt, Interrupt::yes);
  for (const MoveStep& s : ms) EXPECT_FALSE(check_move(c, flex, s).has_value());
}

TEST(Proposals, MinMoveFilters) {
  const Configuration c = {idle(pt(1, 0)), {pt(0, 0), pt(4, 0)}, idle(pt(3, 0))};
  Model m;
  m.min_move = q(2);
  std::vector<MoveStep> ms = propose_moves(c, m, 1, basic());
  ASSERT_EQ(ms.size(), 2u);  // the stop at 1 is shorter than 2
  EXPECT_EQ(ms[0].to, pt(4, 0));
  EXPECT_EQ(ms[1].to, pt(3, 0));
  m.min_move = q(3);  // exactly 3: kept
  EXPECT_EQ(propose_moves(c, m, 1, basic()).size(), 2u);
  m.min_move = q(7, 2);
  ms = propose_moves(c, m, 1, basic());
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].to, pt(4, 0));
  m.min_move = q(10);  // longer than the whole move: the destination stays legal
  ms = propose_moves(c, m, 1, basic());
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].to, pt(4, 0));
}

TEST(Proposals, ExtendedStops) {
  // Fractions (default 1/2) and crossings of two moving robots' paths.
  const Configuration c = {{pt(0, 0), pt(2, 2)}, {pt(0, 2), pt(2, 0)}};
  ProposalOptions o;
  o.fractions = {q(1, 2), q(1, 4)};
  const std::vector<MoveStep> ms = propose_moves(c, Model{}, 0, o);
  // d, then 1/4 of the way, then the crossing (1,1) = the half-way point once.
  ASSERT_EQ(ms.size(), 3u);
  EXPECT_EQ(ms[0].to, pt(2, 2));
  EXPECT_EQ(ms[1].to, Point(q(1, 2), q(1, 2)));
  EXPECT_EQ(ms[2].to, pt(1, 1));
  EXPECT_TRUE(propose_moves(c, Model{}, 0, basic()).size() == 1u);
}

TEST(Proposals, ParseSet) {
  EXPECT_EQ(parse_proposal_set("basic"), ProposalSet::basic);
  EXPECT_EQ(parse_proposal_set("extended"), ProposalSet::extended);
  EXPECT_EQ(to_string(ProposalSet::basic), "basic");
  EXPECT_THROW(parse_proposal_set("all"), InputError);
}

}  // namespace
}  // namespace ascat
