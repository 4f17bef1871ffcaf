// Simulation schedulers: every step they propose is legal (engine rules),
// and the same seed gives the same steps.
#include "schedulers/scheduler.hpp"

#include "algorithms/algorithm.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"
#include "model/model_rules.hpp"

#include <gtest/gtest.h>

#include <variant>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;


Model model(int dim, Moves moves, Rational min_move = Rational(0)) {
  Model m;
  m.dimension = dim;
  m.moves = moves;
  m.min_move = min_move;
  return m;
}

std::string describe_step(const Step& s) {
  if (const auto* lc = std::get_if<LookCompute>(&s)) {
    return "compute " + std::to_string(lc->robot);
  }
  const auto& mv = std::get<MoveStep>(s);
  return "move " + std::to_string(mv.robot) + " to " + format_point(mv.to) +
         (mv.interrupt == Interrupt::yes ? " interrupt" : "");
}

// Runs `steps` steps of `name` with alg1 (alternating in the plane, a real
// periodic u on the line), checking each against the model rules.  Returns
// the steps for determinism checks.
std::vector<std::string> play(const std::string& name, FrameFamily frames, const Model& m, std::uint64_t seed,
                              int steps, int* computes = nullptr, int* interrupts = nullptr) {
  const auto a = make_algorithm({"alg1", {{"u", m.dimension == 1 ? "periodic:1,0;-1,0;1/3,0" : "alternating"}}, 0});
  auto sched = make_scheduler(name, SchedulerOptions{frames, nullptr, {}});
  Rng rng(seed);
  Configuration c(4, Robot{pt(0, 0), pt(0, 0)});
  std::vector<std::string> log;
  for (int i = 0; i < steps; ++i) {
    const Step s = sched->next(c, m, rng);
    log.push_back(describe_step(s));
    if (const auto* lc = std::get_if<LookCompute>(&s)) {
      const Illegal e = check_look_compute(c, m, *lc);
      EXPECT_FALSE(e.has_value()) << name << " step " << i << ": " << *e;
      if (e) break;
      const Distribution d = a->distribution(view_of(c, m, lc->robot, lc->frame));
      const Point local = d.outcomes[rng.uniform(d.outcomes.size())].destination;
      apply_look_compute(c, *lc, local);
      if (computes) ++*computes;
    } else {
      const auto& mv = std::get<MoveStep>(s);
      const Illegal e = check_move(c, m, mv);
      EXPECT_FALSE(e.has_value()) << name << " step " << i << ": " << *e;
      if (e) break;
      if (interrupts && mv.interrupt == Interrupt::yes) ++*interrupts;
      apply_move(c, mv);
    }
    EXPECT_FALSE(check_configuration(c, m).has_value());
    // From time to time, stack everyone again so that robots keep moving.
    if (i % 50 == 49) {
      bool all_idle = true;
      for (const Robot& r : c) all_idle = all_idle && r.idle();
      if (all_idle) c.assign(c.size(), Robot{pt(0, 0), pt(0, 0)});
    }
  }
  return log;
}

TEST(Scheduler, EveryStepIsLegal) {
  for (const std::string name : {"fsync", "ssync", "async-random", "round-robin"}) {
    for (FrameFamily f : {FrameFamily::identity, FrameFamily::rotations, FrameFamily::random}) {
      for (int dim : {1, 2}) {
        for (Moves mv : {Moves::rigid, Moves::flexible}) {
          for (const Rational& delta : {Rational(0), Rational(1, 2)}) {
            int computes = 0;
            play(name, f, model(dim, mv, delta), 17, 300, &computes);
            EXPECT_GT(computes, 0) << name;
          }
        }
      }
    }
  }
}

TEST(Scheduler, AsyncRandomInterruptsOnlyWhenFlexible) {
  int flexible = 0, rigid = 0;
  play("async-random", FrameFamily::random, model(2, Moves::flexible), 5, 400, nullptr, &flexible);
  play("async-random", FrameFamily::random, model(2, Moves::rigid), 5, 400, nullptr, &rigid);
  EXPECT_GT(flexible, 0);
  EXPECT_EQ(rigid, 0);
}

TEST(Scheduler, DeterministicForASeed) {
  for (const std::string name : {"fsync", "ssync", "async-random", "round-robin"}) {
    const Model m = model(2, Moves::flexible);
    EXPECT_EQ(play(name, FrameFamily::random, m, 8, 200), play(name, FrameFamily::random, m, 8, 200)) << name;
  }
  EXPECT_NE(play("async-random", FrameFamily::random, model(2, Moves::flexible), 8, 200),
            play("async-random", FrameFamily::random, model(2, Moves::flexible), 9, 200));
}

TEST(Scheduler, FsyncRoundShape) {
  // FSYNC from 3 idle robots: the three compute in label order, then every
  // moving robot moves to its destination.
  auto s = make_scheduler("fsync", SchedulerOptions{FrameFamily::identity, nullptr, {}});
  Rng rng(1);
  const Model m;
  Configuration c(3, Robot{pt(0, 0), pt(0, 0)});
  for (int k = 0; k < 3; ++k) {
    const Step st = s->next(c, m, rng);
    ASSERT_TRUE(std::holds_alternative<LookCompute>(st));
    EXPECT_EQ(robot_of(st), k);
    EXPECT_EQ(std::get<LookCompute>(st).frame, Frame::identity());
    apply_look_compute(c, std::get<LookCompute>(st), pt(k + 1, 0));
  }
  for (int k = 0; k < 3; ++k) {
    const Step st = s->next(c, m, rng);
    ASSERT_TRUE(std::holds_alternative<MoveStep>(st));
    EXPECT_EQ(robot_of(st), k);
    EXPECT_EQ(std::get<MoveStep>(st).to, pt(k + 1, 0));
    apply_move(c, std::get<MoveStep>(st));
  }
  EXPECT_TRUE(std::holds_alternative<LookCompute>(s->next(c, m, rng)));
}

TEST(Scheduler, RoundRobinTurns) {
  auto s = make_scheduler("round-robin", SchedulerOptions{FrameFamily::identity, nullptr, {}});
  Rng rng(1);
  const Model m;
  Configuration c(3, Robot{pt(0, 0), pt(0, 0)});
  // Robots compute 0, 1, 2, 0, ... and a moving robot moves first.
  Step st = s->next(c, m, rng);
  EXPECT_EQ(robot_of(st), 0);
  apply_look_compute(c, std::get<LookCompute>(st), pt(1, 0));
  st = s->next(c, m, rng);
  ASSERT_TRUE(std::holds_alternative<MoveStep>(st));
  EXPECT_EQ(std::get<MoveStep>(st).to, pt(1, 0));
  apply_move(c, std::get<MoveStep>(st));
  EXPECT_EQ(robot_of(s->next(c, m, rng)), 1);
  EXPECT_EQ(robot_of(s->next(c, m, rng)), 2);
  EXPECT_EQ(robot_of(s->next(c, m, rng)), 0);
}

TEST(Scheduler, FrameFamilies) {
  Rng rng(11);
  const Model plane, line = model(1, Moves::rigid);
  bool mirrored = false;
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(draw_frame(FrameFamily::identity, plane, rng), Frame::identity());
    const Frame r = draw_frame(FrameFamily::rotations, plane, rng);
    EXPECT_EQ(norm2(r.z), 1);
    EXPECT_TRUE(r.z.x == 0 || r.z.y == 0);
    mirrored = mirrored || r.mirrored();
    const Frame l = draw_frame(FrameFamily::rotations, line, rng);
    EXPECT_TRUE(l.z == pt(1, 0) || l.z == pt(-1, 0));
    EXPECT_FALSE(l.mirrored());
    const Frame f = draw_frame(FrameFamily::random, plane, rng);
    EXPECT_FALSE(f.z.is_zero());
    EXPECT_LE(abs_value(f.z.x), 3);
    EXPECT_LE(abs_value(f.z.y), 3);
    const Frame g = draw_frame(FrameFamily::random, line, rng);
    EXPECT_TRUE(g.z.is_real());
    EXPECT_FALSE(g.z.is_zero());
    EXPECT_FALSE(check_frame(line, g).has_value());
  }
  EXPECT_TRUE(mirrored);
  EXPECT_EQ(parse_frame_family("rotations"), FrameFamily::rotations);
  EXPECT_EQ(to_string(FrameFamily::random), "random");
  EXPECT_THROW(parse_frame_family("spin"), InputError);
}

TEST(Scheduler, Names) {
  for (const std::string name : {"fsync", "ssync", "async-random", "round-robin"}) {
    EXPECT_EQ(make_scheduler(name, {})->name(), name);
  }
  EXPECT_THROW(make_scheduler("centralized", {}), InputError);
  EXPECT_EQ(std::string(scheduler_names()),
            "fsync, ssync, async-random, round-robin, aim-at-robot, overshoot-routine, new-multiplicity-example, "
            "dissemination, two-part-line");
  const auto a = make_algorithm({"alg2", {}, 0});
  for (const std::string name : {"aim-at-robot", "overshoot-routine", "new-multiplicity-example", "dissemination",
                                 "two-part-line"}) {
    EXPECT_THROW(make_scheduler(name, {}), InputError) << name << " without the algorithm it reads";
    SchedulerOptions o;
    o.algorithm = a.get();
    EXPECT_EQ(make_scheduler(name, o)->name(), name);
  }
}

}  // namespace
}  // namespace ascat
