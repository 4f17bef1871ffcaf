// The legality rules of the two atomic steps, accepting and rejecting, with
// their reasons, and the effect of each step.
#include "model/model_rules.hpp"

#include <gtest/gtest.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;

Robot idle(const Point& p) { return {p, p}; }

Model flexible(Rational delta = Rational(0)) {
  Model m;
  m.moves = Moves::flexible;
  m.min_move = delta;
  return m;
}

void expect_reason(const Illegal& e, const std::string& part) {
  ASSERT_TRUE(e.has_value()) << "accepted, expected: " << part;
  EXPECT_NE(e->find(part), std::string::npos) << *e;
}

// Robot 0 idle at (0,0); robot 1 moving from (1,0) to (5,0).
const Configuration C = {idle(pt(0, 0)), {pt(1, 0), pt(5, 0)}};

TEST(LookCompute, Legal) {
  const Model plane;
  EXPECT_FALSE(check_look_compute(C, plane, {0, Frame::identity()}));
  EXPECT_FALSE(check_look_compute(C, plane, {0, {pt(0, -3), Handedness::mirrored}}));
  Model line;
  line.dimension = 1;
  EXPECT_FALSE(check_look_compute(C, line, {0, {pt(-2, 0), Handedness::direct}}));
}

TEST(LookCompute, Illegal) {
  const Model plane;
  expect_reason(check_look_compute(C, plane, {1, Frame::identity()}), "computes while moving");
  expect_reason(check_look_compute(C, plane, {0, {Point{}, Handedness::direct}}), "z = 0");
  Model line;
  line.dimension = 1;
  expect_reason(check_look_compute(C, line, {0, {pt(1, 1), Handedness::direct}}), "not real");
  expect_reason(check_look_compute(C, plane, {2, Frame::identity()}), "does not exist");
  expect_reason(check_look_compute(C, plane, {-1, Frame::identity()}), "does not exist");
}

TEST(CheckFrame, Reasons) {
  EXPECT_FALSE(check_frame(Model{}, {pt(0, 1), Handedness::direct}));
  expect_reason(check_frame(Model{}, {Point{}, Handedness::mirrored}), "z = 0");
  Model line;
  line.dimension = 1;
  expect_reason(check_frame(line, {pt(0, 1), Handedness::direct}), "not real");
  EXPECT_FALSE(check_frame(line, {pt(3, 0), Handedness::mirrored}));
}

TEST(Move, LegalStops) {
  const Model rigid;
  EXPECT_FALSE(check_move(C, rigid, {1, pt(5, 0), Interrupt::no}));     // reaches d
  EXPECT_FALSE(check_move(C, rigid, {1, pt(2, 0), Interrupt::no}));     // stops mid-way, keeps d
  EXPECT_FALSE(check_move(C, rigid, {1, Point(q(1) + q(1, 1000000), q(0)), Interrupt::no}));
  EXPECT_FALSE(check_move(C, flexible(), {1, pt(3, 0), Interrupt::yes}));
  EXPECT_FALSE(check_move(C, flexible(), {1, pt(5, 0), Interrupt::yes}));  // interrupt at d is harmless
}

TEST(Move, Illegal) {
  const Model rigid;
  expect_reason(check_move(C, rigid, {0, pt(1, 0), Interrupt::no}), "moves while idle");
  expect_reason(check_move(C, rigid, {1, pt(1, 0), Interrupt::no}), "outside ]");  // l itself
  expect_reason(check_move(C, rigid, {1, pt(6, 0), Interrupt::no}), "outside ]");  // beyond d
  expect_reason(check_move(C, rigid, {1, pt(0, 0), Interrupt::no}), "outside ]");  // behind l
  expect_reason(check_move(C, rigid, {1, pt(3, 1), Interrupt::no}), "outside ]");  // off the path
  expect_reason(check_move(C, rigid, {1, pt(3, 0), Interrupt::yes}), "rigid");
  expect_reason(check_move(C, rigid, {5, pt(3, 0), Interrupt::no}), "does not exist");
}

TEST(Move, MinMove) {
  // delta = 2: from l = 1 a stop at 2 covers 1 < 2 and does not reach d.
  const Model m = flexible(q(2));
  expect_reason(check_move(C, m, {1, pt(2, 0), Interrupt::no}), "min-move 2");
  expect_reason(check_move(C, m, {1, pt(2, 0), Interrupt::yes}), "min-move");
  EXPECT_FALSE(check_move(C, m, {1, pt(3, 0), Interrupt::no}));   // exactly delta
  EXPECT_FALSE(check_move(C, m, {1, pt(4, 0), Interrupt::yes}));
  // A move shorter than delta that reaches d is legal.
  const Configuration near = {{pt(0, 0), Point(q(1, 2), q(0))}};
  EXPECT_FALSE(check_move(near, m, {0, Point(q(1, 2), q(0)), Interrupt::no}));
  expect_reason(check_move(near, m, {0, Point(q(1, 4), q(0)), Interrupt::no}), "min-move");
  // Diagonal: |(3,4) - (0,0)| = 5; delta = 5 accepts (3,4) on the way to (6,8).
  const Configuration diag = {{pt(0, 0), pt(6, 8)}};
  EXPECT_FALSE(check_move(diag, flexible(q(5)), {0, pt(3, 4), Interrupt::no}));
  expect_reason(check_move(diag, flexible(q(51, 10)), {0, pt(3, 4), Interrupt::no}), "min-move 51/10");
}

TEST(Apply, LookComputeUsesTheFrame) {
  Configuration c = {idle(pt(1, 2)), idle(pt(1, 2))};
  // p + z u = (1,2) + (2+i) i = (0,4); mirrored: p + z conj(u) = (2,0).
  apply_look_compute(c, {0, {pt(2, 1), Handedness::direct}}, pt(0, 1));
  EXPECT_EQ(c[0].d, pt(0, 4));
  EXPECT_EQ(c[0].l, pt(1, 2));
  apply_look_compute(c, {1, {pt(2, 1), Handedness::mirrored}}, pt(0, 1));
  EXPECT_EQ(c[1].d, pt(2, 0));
  // Staying: destination = location.
  Configuration d = {idle(pt(3, 3))};
  apply_look_compute(d, {0, {pt(5, -1), Handedness::mirrored}}, Point{});
  EXPECT_TRUE(d[0].idle());
}

TEST(Apply, MoveKeepsOrInterrupts) {
  Configuration c = C;
  apply_move(c, {1, pt(2, 0), Interrupt::no});
  EXPECT_EQ(c[1].l, pt(2, 0));
  EXPECT_EQ(c[1].d, pt(5, 0));
  apply_move(c, {1, pt(3, 0), Interrupt::yes});
  EXPECT_EQ(c[1].l, pt(3, 0));
  EXPECT_EQ(c[1].d, pt(3, 0));
  EXPECT_TRUE(c[1].idle());
  EXPECT_EQ(c[0], idle(pt(0, 0)));
}

TEST(CheckConfiguration, Reasons) {
  EXPECT_FALSE(check_configuration(C, Model{}));
  expect_reason(check_configuration({}, Model{}), "at least one robot");
  Model line;
  line.dimension = 1;
  EXPECT_FALSE(check_configuration(C, line));
  expect_reason(check_configuration({idle(pt(0, 1))}, line), "off the real axis");
  expect_reason(check_configuration({{pt(0, 0), pt(1, 1)}}, line), "off the real axis");
}

TEST(CheckDestination, Line) {
  Model line;
  line.dimension = 1;
  EXPECT_FALSE(check_destination(line, pt(-3, 0)));
  expect_reason(check_destination(line, pt(0, 1)), "not on the line");
  EXPECT_FALSE(check_destination(Model{}, pt(0, 1)));
}

}  // namespace
}  // namespace ascat
