// One sequence of a sweep: the trap-set search and the game searches agree
// with each other on hand-picked sequences, every certificate verifies,
// and the in-process search is the one its command line repeats.
#include "engine/conjecture/sweep_item.hpp"

#include "engine/conjecture/sequence_families.hpp"

#include "geometry/errors.hpp"

#include <gtest/gtest.h>

namespace ascat {
namespace {

/// Small bounds: each sequence takes well under a second.
SweepBounds small() {
  SweepBounds b;
  b.robots = 3;
  b.max_states = 3000;
  return b;
}

struct Expected {
  const char* spec;
  SweepClass sweep_class;
  int failing;  ///< smallest failing n, 0 for none
  TrapSetAnswer trap;
};

// Each trap set here is a square or a rectangle (re-checked by
// check_trap_set()); each "none of any size" is the half-plane condition
// (the values surround the origin).
const Expected kAgreeing[] = {
    {"alternating", SweepClass::both, 3, TrapSetAnswer::found},                 // the unit square
    {"periodic:1,0;1,1", SweepClass::both, 3, TrapSetAnswer::found},            // the unit square
    {"periodic:1,0;0,2", SweepClass::both, 3, TrapSetAnswer::found},            // a 1 x 2 rectangle
    {"periodic:1,1;-1,1", SweepClass::both, 3, TrapSetAnswer::found},           // a square on its corner
    {"periodic:1,0;0,-1", SweepClass::both, 3, TrapSetAnswer::found},           // the unit square, mirrored
    {"periodic:3,4;-4,3", SweepClass::both, 3, TrapSetAnswer::found},           // a 5 x 5 square
    {"periodic:1,0;0,1;1,1", SweepClass::both, 5, TrapSetAnswer::found},        // the unit square, 5 robots on it
    {"periodic:1,1;-1,1;0,2", SweepClass::both, 5, TrapSetAnswer::found},       // a square on its corner
    {"periodic:1,0;0,1;-1,-1", SweepClass::neither, 0, TrapSetAnswer::none_any_size},
    {"periodic:1,0;-1,1;-1,-1", SweepClass::neither, 0, TrapSetAnswer::none_any_size},
    {"periodic:2,1;-1,2;-1,-3", SweepClass::neither, 0, TrapSetAnswer::none_any_size},
    {"periodic:1,0;0,1;-1,0;0,-1", SweepClass::neither, 0, TrapSetAnswer::none_any_size},
};

TEST(SweepItem, BothSearchesAgreeOnHandPickedSequences) {
  SweepBounds b = small();
  b.max_states = 20000;  // the trap starts' games and the 5 x 5 square need up to 8000 states
  for (const Expected& e : kAgreeing) {
    const SweepItemResult r = run_sweep_item(e.spec, b);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(to_string(r.sweep_class), to_string(e.sweep_class)) << e.spec;
    EXPECT_EQ(r.trap.answer, e.trap) << e.spec;
    EXPECT_EQ(r.smallest_failing.value_or(0), e.failing) << e.spec;
    if (r.trap.found()) {
      EXPECT_EQ(r.trap_check, "") << e.spec;
    }
    if (r.smallest_failing) {
      EXPECT_EQ(r.certificate_check, "VALID") << e.spec;
      ASSERT_TRUE(r.certificate.has_value());
      EXPECT_EQ(r.searches.back().verdict, Verdict::counterexample);
    } else {
      ASSERT_EQ(r.searches.size(), 2u) << e.spec;  // n = 2 and 3, no trap start without a trap set
    }
  }
}

TEST(SweepItem, ATrapSetDefeatsOneRobotMoreThanItsPoints) {
  // Three corners of the unit square seen from the fourth: the square is a
  // trap set, and with 3 robots from `together` the searches find nothing;
  // five robots on the square (two on one corner) always share a corner.
  SweepBounds b = small();
  b.max_states = 20000;  // the trap start's game needs about 8000 states
  const SweepItemResult r = run_sweep_item("periodic:1,0;0,1;1,1", b);
  ASSERT_TRUE(r.trap.found());
  EXPECT_EQ(r.trap.points.size(), 4u);
  ASSERT_EQ(r.searches.size(), 3u);
  EXPECT_EQ(r.searches[2].start, SweepStart::trap_set);
  EXPECT_EQ(r.smallest_failing.value_or(0), 5);
  EXPECT_EQ(r.sweep_class, SweepClass::both);
  EXPECT_EQ(r.certificate_check, "VALID");
  const Configuration start = trap_start(r.trap.points);
  ASSERT_EQ(start.size(), 5u);
  EXPECT_EQ(start[0].l, start[1].l);
  EXPECT_EQ(sweep_search_command(r.spec, r.searches[2], b),
            "ascat search --algorithm alg1 --u 'periodic:1,0;0,1;1,1' --robots 5 --start trap-start.json "
            "--proposals basic --max-states 20000 --symmetry none");
}

TEST(SweepItem, ACounterexampleWithoutAnyTrapSet) {
  // Values on a line in opposite directions: no open half-plane through the
  // origin holds them, so no finite set is a trap set; yet three robots are
  // defeated (a certificate, re-checked).
  const SweepItemResult r = run_sweep_item("periodic:1,0;-1,0", small());
  EXPECT_EQ(r.trap.answer, TrapSetAnswer::none_any_size);
  EXPECT_EQ(r.sweep_class, SweepClass::counterexample_only);
  EXPECT_EQ(r.smallest_failing.value_or(0), 3);
  EXPECT_EQ(r.certificate_check, "VALID");
}

TEST(SweepItem, EveryPairOfValuesLosesToThreeRobots) {
  // docs/conjecture.md, "Findings": two robots that look together at p,
  // both sent by the frame that takes u_0 to the third robot's point q,
  // either meet or one of them meets the third.  The searches must find
  // that strategy for any pair, with or without a trap set.
  SweepBounds b = small();
  b.max_states = 20000;
  for (const USequenceSpec& s : random_u_family(40, 3)) {
    if (periodic_u_values(s.spec).size() != 2) continue;
    const SweepItemResult r = run_sweep_item(s.spec, b);
    ASSERT_TRUE(r.smallest_failing.has_value()) << s.spec;
    EXPECT_LE(*r.smallest_failing, 3) << s.spec;
    EXPECT_EQ(r.certificate_check, "VALID") << s.spec;
  }
}

TEST(SweepItem, TheRecordHasNoTimesAndNamesItsCommands) {
  const SweepItemResult r = run_sweep_item("alternating", small());
  const Json a = sweep_item_json(r, small(), false), b = sweep_item_json(run_sweep_item("alternating", small()), small(), false);
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_FALSE(a.contains("certificate"));
  EXPECT_TRUE(sweep_item_json(r, small(), true).contains("certificate"));
  EXPECT_FALSE(a["trap_set"].contains("seconds"));
  EXPECT_EQ(a["searches"][0]["command"],
            "ascat search --algorithm alg1 --u 'alternating' --robots 2 --start together --proposals basic "
            "--max-states 3000 --symmetry none");
  EXPECT_EQ(a["bounds"]["max_states"], 3000);
}

TEST(SweepItem, ClassNamesRoundTrip) {
  for (SweepClass c : {SweepClass::both, SweepClass::neither, SweepClass::trap_set_only, SweepClass::counterexample_only}) {
    EXPECT_EQ(parse_sweep_class(to_string(c)), c);
  }
  EXPECT_THROW(parse_sweep_class("maybe"), InputError);
}

}  // namespace
}  // namespace ascat
