// Small explorations: the graph is well formed, limits stop the search and
// mark what they left unexplored.
#include "engine/explore/explorer.hpp"

#include "engine/analysis/end_components.hpp"
#include "engine/analysis/good_end_component.hpp"
#include "engine/io/checkpoint.hpp"
#include "geometry/errors.hpp"
#include "model/model_rules.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::pt;

Robot idle(long x, long y) { return {pt(x, y), pt(x, y)}; }

ProposalOptions basic() {
  ProposalOptions o;
  o.set = ProposalSet::basic;
  return o;
}

ProgressOptions quiet() {
  ProgressOptions p;
  p.show = false;
  return p;
}

void expect_well_formed(const Explorer& ex) {
  const GameGraph& g = ex.graph();
  const std::size_t n = g.states();
  ASSERT_EQ(ex.store().size(), n);
  ASSERT_EQ(g.action_begin.size(), n + 1);
  ASSERT_EQ(g.collision.size(), n);
  ASSERT_EQ(g.target_begin.size(), g.actions.size() + 1);
  ASSERT_TRUE(g.quantitative());
  ASSERT_EQ(g.values.front(), 0);
  EXPECT_EQ(g.action_begin.back(), g.actions.size());
  EXPECT_EQ(g.target_begin.back(), g.targets.size());
  EXPECT_EQ(g.initial, 0u);
  for (std::size_t s = 0; s + 1 < g.action_begin.size(); ++s) EXPECT_LE(g.action_begin[s], g.action_begin[s + 1]);
  for (StateId t : g.targets) EXPECT_LT(t, n);
  for (const ActionInfo& a : g.actions) EXPECT_LT(a.robot, g.robots);
  std::size_t explored = 0;
  for (StateId s = 0; s < n; ++s) {
    const Configuration c = ex.state(s);
    ASSERT_EQ(c.size(), g.robots);
    EXPECT_TRUE(c.front().l.is_zero());  // canonical
    EXPECT_EQ(canonical_form(c).configuration, c);
    EXPECT_EQ(g.collision[s], has_collision(c)) << s;
    if (!g.explored[s]) {
      EXPECT_EQ(g.first_action(s), g.end_action(s));
      continue;
    }
    ++explored;
    // An expanded state lists an action for each robot: computes when idle,
    // moves otherwise, and only those.
    std::set<int> robots;
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      const ActionInfo& info = g.actions[a];
      robots.insert(info.robot);
      EXPECT_EQ(info.compute, c[info.robot].idle());
    }
    EXPECT_EQ(robots.size(), g.robots) << "state " << s;
    // expand_stored lists the same actions.
    const std::vector<ExpandedAction> acts = ex.expand_stored(s);
    ASSERT_EQ(acts.size(), g.end_action(s) - g.first_action(s));
    for (std::size_t i = 0; i < acts.size(); ++i) {
      const auto a = g.first_action(s) + i;
      EXPECT_EQ(robot_of(acts[i].action.step), g.actions[a].robot);
      ASSERT_EQ(acts[i].targets.size(), acts[i].maps.size());
      std::size_t k = g.target_begin[a];
      // The exact probabilities: each target's is its outcome's, the escape
      // is the residual plus the dropped outcomes, and all sum to 1.
      Rational escape = acts[i].action.residual, total = g.escape_mass(a), coins = 0;
      for (std::size_t j = 0; j < acts[i].targets.size(); ++j) {
        const GeneratedOutcome& o = acts[i].action.outcomes[j];
        coins += o.probability * o.coins;
        if (!acts[i].targets[j]) escape += o.probability;
      }
      EXPECT_EQ(g.escape_mass(a), escape) << "state " << s << " action " << i;
      EXPECT_EQ(g.coins(a), coins) << "state " << s << " action " << i;
      EXPECT_EQ(g.actions[a].escape, sgn(escape) > 0);
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) total += g.probability(t);
      EXPECT_EQ(total, 1) << "state " << s << " action " << i;
      for (std::size_t j = 0; j < acts[i].targets.size(); ++j) {
        if (!acts[i].targets[j]) continue;
        EXPECT_EQ(g.probability(k), acts[i].action.outcomes[j].probability);
        EXPECT_EQ(*acts[i].targets[j], g.targets[k++]);
        // The map sends the successor onto the stored state.
        const Configuration succ = successor(c, acts[i].action, acts[i].action.outcomes[j]);
        const Configuration stored = ex.state(*acts[i].targets[j]);
        for (std::size_t r = 0; r < succ.size(); ++r) {
          EXPECT_EQ(acts[i].maps[j].apply(succ[r].l), stored[r].l);
          EXPECT_EQ(acts[i].maps[j].apply(succ[r].d), stored[r].d);
        }
      }
      EXPECT_EQ(k, g.target_begin[a + 1]);
    }
  }
  EXPECT_EQ(explored, ex.stats().expanded);
}

TEST(Explorer, Alg1AlternatingTwoRobotsBasic) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const Model m = a->requirements().defaults;
  const SuccessorGenerator gen(m, *a, basic(), Expansion{});
  Explorer ex(gen, Quotient::similarity, ExplorationLimits{}, quiet());
  const Configuration start = {idle(3, 4), idle(3, 4)};
  ex.explore(start);
  const ExplorationStats& st = ex.stats();
  EXPECT_EQ(st.stop, StopReason::complete);
  EXPECT_TRUE(st.complete());
  EXPECT_EQ(st.unexplored(), 0u);
  EXPECT_EQ(st.truncated_actions, 0u);
  EXPECT_EQ(st.expanded, st.states);
  EXPECT_GT(st.states, 2u);
  EXPECT_EQ(st.actions, ex.graph().actions.size());
  EXPECT_EQ(st.transitions, ex.graph().targets.size());
  expect_well_formed(ex);
  // State 0 is the start: two robots stacked, idle.
  EXPECT_EQ(ex.state(0), (Configuration{idle(0, 0), idle(0, 0)}));
  EXPECT_TRUE(ex.graph().collision[0]);
  EXPECT_EQ(ex.start_map().apply(pt(3, 4)), pt(0, 0));
  // Both robots can compute in the start; each compute has two outcomes
  // (u = (1,0) with 2/3 and (0,1) with 1/3) that the quotient identifies
  // only when the frames make them similar.
  const std::vector<ExpandedAction> acts = ex.expand_stored(0);
  ASSERT_FALSE(acts.empty());
  for (const ExpandedAction& e : acts) {
    EXPECT_TRUE(std::holds_alternative<LookCompute>(e.action.step));
    ASSERT_EQ(e.action.outcomes.size(), 2u);
    EXPECT_EQ(e.action.outcomes[0].probability, Rational(2, 3));
    EXPECT_EQ(e.action.outcomes[1].probability, Rational(1, 3));
    EXPECT_FALSE(e.escape());
  }
  // APART is reachable (a state with both robots idle and apart).
  bool apart = false;
  for (StateId s = 0; s < st.states; ++s) apart = apart || is_apart(ex.state(s));
  EXPECT_TRUE(apart);
  // Deterministic: a second exploration gives the same graph.
  Explorer again(gen, Quotient::similarity, ExplorationLimits{}, quiet());
  again.explore(start);
  EXPECT_EQ(again.stats().states, st.states);
  EXPECT_EQ(again.graph().targets, ex.graph().targets);
}

TEST(Explorer, MaxStatesLeavesUnexploredStates) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{});
  ExplorationLimits lim;
  lim.max_states = 3;
  Explorer ex(gen, Quotient::similarity, lim, quiet());
  ex.explore({idle(0, 0), idle(0, 0), idle(0, 0)});
  const ExplorationStats& st = ex.stats();
  EXPECT_EQ(st.stop, StopReason::max_states);
  EXPECT_FALSE(st.complete());
  EXPECT_GT(st.unexplored(), 0u);
  EXPECT_GT(st.dropped, 0u);
  EXPECT_LE(st.states, 3u);
  expect_well_formed(ex);
}

TEST(Explorer, MaxDepthLeavesUnexploredStates) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{});
  ExplorationLimits lim;
  lim.max_depth = 1;
  Explorer ex(gen, Quotient::similarity, lim, quiet());
  ex.explore({idle(0, 0), idle(0, 0)});
  const ExplorationStats& st = ex.stats();
  EXPECT_EQ(st.stop, StopReason::max_depth);
  EXPECT_FALSE(st.complete());
  EXPECT_EQ(st.expanded, 1u);  // only the start (depth 0)
  EXPECT_GT(st.states, 1u);
  EXPECT_EQ(st.unexplored(), st.states - 1);
  EXPECT_TRUE(ex.graph().explored[0]);
  for (StateId s = 1; s < st.states; ++s) EXPECT_FALSE(ex.graph().explored[s]);
  expect_well_formed(ex);
}

TEST(Explorer, TruncatedDistributionsEscape) {
  // The circle is infinite: with 2 outcomes listed every draw loses mass.
  const auto a = make_algorithm({"alg1", {}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{2});
  ExplorationLimits lim;
  lim.max_depth = 1;
  Explorer ex(gen, Quotient::similarity, lim, quiet());
  ex.explore({idle(0, 0), idle(0, 0)});
  EXPECT_GT(ex.stats().truncated_actions, 0u);
  EXPECT_FALSE(ex.stats().complete());
  for (auto i = ex.graph().first_action(0); i < ex.graph().end_action(0); ++i) {
    EXPECT_TRUE(ex.graph().actions[i].escape);
  }
}

TEST(Explorer, GoalStopsTheSearch) {
  const auto a = make_algorithm({"alg1", {{"u", "alternating"}}, 0});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{});
  Explorer ex(gen, Quotient::similarity, ExplorationLimits{}, quiet());
  ex.explore({idle(0, 0), idle(0, 0)}, [](const Configuration&, const ExpandedAction& e) {
    return std::holds_alternative<MoveStep>(e.action.step);
  });
  EXPECT_EQ(ex.stats().stop, StopReason::goal);
  EXPECT_GE(ex.stats().expanded, 2u);  // the start has computes only
  expect_well_formed(ex);
  EXPECT_EQ(to_string(StopReason::goal), "answered");
  EXPECT_EQ(to_string(StopReason::max_states), "max-states");
}

// ---------------------------------------------------------------------------
// Limits inside a state, checkpoints and resume.

/// The same exploration, compared field by field and byte for byte (the
/// seconds, the memory and the store's capacities aside).
void expect_same_exploration(const Explorer& a, const Explorer& b) {
  ASSERT_EQ(a.store().size(), b.store().size());
  for (StateId s = 0; s < a.store().size(); ++s) ASSERT_EQ(a.store().encoding(s), b.store().encoding(s)) << s;
  const GameGraph &ga = a.graph(), &gb = b.graph();
  EXPECT_EQ(ga.robots, gb.robots);
  EXPECT_EQ(ga.action_begin, gb.action_begin);
  ASSERT_EQ(ga.actions.size(), gb.actions.size());
  for (std::size_t i = 0; i < ga.actions.size(); ++i) {
    ASSERT_EQ(ga.actions[i].robot, gb.actions[i].robot) << i;
    ASSERT_EQ(ga.actions[i].compute, gb.actions[i].compute) << i;
    ASSERT_EQ(ga.actions[i].escape, gb.actions[i].escape) << i;
  }
  EXPECT_EQ(ga.target_begin, gb.target_begin);
  EXPECT_EQ(ga.targets, gb.targets);
  EXPECT_EQ(ga.explored, gb.explored);
  // The probabilities, escapes and coins, and the table of their values.
  EXPECT_EQ(ga.target_probability, gb.target_probability);
  EXPECT_EQ(ga.action_values, gb.action_values);
  EXPECT_EQ(ga.value_pairs, gb.value_pairs);
  EXPECT_EQ(ga.values, gb.values);
  EXPECT_EQ(ga.collision, gb.collision);
  const ExplorationStats &sa = a.stats(), &sb = b.stats();
  EXPECT_EQ(sa.states, sb.states);
  EXPECT_EQ(sa.expanded, sb.expanded);
  EXPECT_EQ(sa.actions, sb.actions);
  EXPECT_EQ(sa.transitions, sb.transitions);
  EXPECT_EQ(sa.dropped, sb.dropped);
  EXPECT_EQ(sa.truncated_actions, sb.truncated_actions);
  EXPECT_EQ(sa.max_depth_reached, sb.max_depth_reached);
  EXPECT_EQ(sa.stop, sb.stop);
  EXPECT_EQ(a.integer_states(), b.integer_states());
  EXPECT_EQ(a.exact_fallbacks(), b.exact_fallbacks());
}

/// A directory of this test, removed at the end.
/// Writes `ex`'s checkpoint into `dir` (committed).
void save_checkpoint(const Explorer& ex, const std::string& dir) {
  CheckpointWriter out(dir, 0);
  ex.save(out);
  out.commit();
}

/// Restores `ex` from the checkpoint in `dir`, read to its end.
void restore_checkpoint(Explorer& ex, const std::string& dir, const Configuration& start) {
  CheckpointReader in(dir);
  ex.restore(in, start);
  in.finish();
}

struct ScratchDir {
  std::string path;
  explicit ScratchDir(const std::string& name)
      : path(::testing::TempDir() + "/ascat_explorer_" + name + "_" + std::to_string(::getpid())) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

/// Algorithm 1 around the origin, 3 robots: an endless game, cut by
/// --max-states, with a probe that looks for a good end component (none).
struct Periodic3 {
  std::unique_ptr<Algorithm> alg = make_algorithm({"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, 3});
  Model model = alg->requirements().defaults;
  ProposalOptions po;
  SuccessorGenerator gen{model, *alg, po, Expansion{}};
  ExplorationLimits lim;
  Configuration start{idle(0, 0), idle(0, 0), idle(0, 0)};
  Explorer::Probe probe = [this](const GameGraph& g) {
    ++probes;
    return good_end_component(g, end_components(g)).has_value();
  };
  int probes = 0;
  Periodic3() { lim.max_states = 15000; }
};

TEST(ExplorerCheckpoint, ResumeFromACheckpointBetweenStatesIsExact) {
  Periodic3 p;
  Explorer whole(p.gen, Quotient::similarity, p.lim, quiet());
  whole.explore(p.start, nullptr, p.probe);
  ASSERT_EQ(whole.stats().stop, StopReason::max_states);
  ASSERT_GT(whole.stats().expanded, 2048u);  // the probes at 1024 and 2048 ran

  // The same search, saving when the monitor says a checkpoint is due (here
  // every 5 ms), keeping the first save after K = 1500 states.
  ScratchDir dir("between");
  MonitorOptions mo;
  mo.checkpoint_every = 1e-9;
  Monitor monitor(mo);
  ProgressOptions prog = quiet();
  prog.monitor = &monitor;
  Explorer saving(p.gen, Quotient::similarity, p.lim, prog);
  std::size_t saved_at = 0;
  saving.set_checkpoint_hook([&](const Explorer& ex) {
    if (saved_at != 0 || ex.stats().expanded < 1500) return;
    saved_at = ex.stats().expanded;
    save_checkpoint(ex, dir.path);
  });
  saving.explore(p.start, nullptr, p.probe);
  ASSERT_GE(saved_at, 1500u);
  ASSERT_LT(saved_at, whole.stats().expanded);
  expect_same_exploration(whole, saving);  // saving changes nothing

  Explorer resumed(p.gen, Quotient::similarity, p.lim, quiet());
  restore_checkpoint(resumed, dir.path, p.start);
  EXPECT_FALSE(resumed.finished());
  EXPECT_EQ(resumed.stats().expanded, saved_at);
  resumed.resume(nullptr, p.probe);
  expect_same_exploration(whole, resumed);
}

TEST(ExplorerCheckpoint, ALimitInsideAStateRollsItBackAndResumeIsExact) {
  Periodic3 p;
  Explorer whole(p.gen, Quotient::similarity, p.lim, quiet());
  whole.explore(p.start, nullptr, p.probe);

  // Ctrl-C after 1500 states: the watchdog raises the flag within 5 ms, and
  // the first poll after it -- most often one inside a state's expansion,
  // where nearly all polls are -- stops the search.
  std::atomic<bool> flag{false};
  MonitorOptions mo;
  mo.interrupt = &flag;
  mo.checkpoint_every = 1e-9;  // the hook runs every 5 ms
  Monitor monitor(mo);
  ProgressOptions prog = quiet();
  prog.monitor = &monitor;
  Explorer cut(p.gen, Quotient::similarity, p.lim, prog);
  cut.set_checkpoint_hook([&](const Explorer& ex) {
    if (ex.stats().expanded >= 1500) flag.store(true);
  });
  cut.explore(p.start, nullptr, p.probe);
  ASSERT_EQ(cut.stats().stop, StopReason::interrupted);
  EXPECT_FALSE(cut.finished());
  const std::size_t expanded = cut.stats().expanded;
  ASSERT_GE(expanded, 1500u);
  ASSERT_LT(expanded, whole.stats().expanded);
  // Only wholly expanded states: the graph is a prefix of the whole one's,
  // and the store holds exactly the states those expansions reached.
  const GameGraph &gc = cut.graph(), &gw = whole.graph();
  for (StateId s = 0; s < expanded; ++s) ASSERT_EQ(gc.action_begin[s + 1], gw.action_begin[s + 1]) << s;
  ASSERT_EQ(gc.actions.size(), gw.action_begin[expanded]);
  for (std::size_t i = 0; i <= gc.actions.size(); ++i) ASSERT_EQ(gc.target_begin[i], gw.target_begin[i]);
  for (std::size_t i = 0; i < gc.targets.size(); ++i) ASSERT_EQ(gc.targets[i], gw.targets[i]);
  StateId reached = expanded;
  for (StateId t : gc.targets) reached = std::max<StateId>(reached, t + 1);
  EXPECT_EQ(cut.store().size(), reached);
  for (StateId s = 0; s < cut.store().size(); ++s) ASSERT_EQ(cut.store().encoding(s), whole.store().encoding(s));

  // Saved after the stop and resumed without the limit: the whole search.
  ScratchDir dir("rollback");
  save_checkpoint(cut, dir.path);
  Explorer resumed(p.gen, Quotient::similarity, p.lim, quiet());
  restore_checkpoint(resumed, dir.path, p.start);
  resumed.resume(nullptr, p.probe);
  expect_same_exploration(whole, resumed);
}

TEST(ExplorerCheckpoint, AFinishedExplorationRestoresAsItEnded) {
  Periodic3 p;
  p.lim.max_states = 3000;
  Explorer whole(p.gen, Quotient::similarity, p.lim, quiet());
  whole.explore(p.start, nullptr, p.probe);
  ScratchDir dir("finished");
  save_checkpoint(whole, dir.path);
  Explorer again(p.gen, Quotient::similarity, p.lim, quiet());
  restore_checkpoint(again, dir.path, p.start);
  EXPECT_TRUE(again.finished());
  const int probes = p.probes;
  again.resume(nullptr, p.probe);  // nothing left to do
  EXPECT_EQ(p.probes, probes);
  expect_same_exploration(whole, again);
  expect_well_formed(again);
}

TEST(ExplorerCheckpoint, ACheckpointOfAnotherStartIsRefused) {
  Periodic3 p;
  p.lim.max_states = 100;
  Explorer ex(p.gen, Quotient::similarity, p.lim, quiet());
  ex.explore(p.start);
  ScratchDir dir("other");
  save_checkpoint(ex, dir.path);
  Explorer other(p.gen, Quotient::similarity, p.lim, quiet());
  CheckpointReader in(dir.path);
  EXPECT_THROW(other.restore(in, {idle(0, 0), idle(1, 0), idle(0, 0)}), InputError);
}

TEST(ExplorerLimits, AHugeDistributionStopsAtTheDeadline) {
  // alg1 with the circle u: 10^8 outcomes per compute, quadratic to list.
  // The deadline stops the start's expansion itself, within its first
  // distribution, and the graph keeps no part of it.
  const auto a = make_algorithm({"alg1", {}, 2});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{100000000});
  for (const ArithmeticPath path : {ArithmeticPath::integer_first, ArithmeticPath::exact_only}) {
    ExplorationLimits lim;
    lim.time_limit = 0.3;
    Explorer ex(gen, Quotient::similarity, lim, quiet(), path);
    ex.explore({idle(0, 0), idle(0, 0)});
    EXPECT_EQ(ex.stats().stop, StopReason::time_limit);
    EXPECT_EQ(ex.stats().expanded, 0u);
    EXPECT_EQ(ex.stats().states, 1u);
    EXPECT_EQ(ex.stats().transitions, 0u);
    expect_well_formed(ex);
  }
}

TEST(ExplorerLimits, InterruptStopsInsideAState) {
  const auto a = make_algorithm({"alg1", {}, 2});
  const SuccessorGenerator gen(a->requirements().defaults, *a, basic(), Expansion{100000000});
  std::atomic<bool> flag{false};
  ProgressOptions prog = quiet();
  prog.interrupt = &flag;
  Explorer ex(gen, Quotient::similarity, ExplorationLimits{}, prog);
  std::thread ctrl_c([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    flag.store(true);
  });
  ex.explore({idle(0, 0), idle(0, 0)});
  ctrl_c.join();
  EXPECT_EQ(ex.stats().stop, StopReason::interrupted);
  EXPECT_EQ(ex.stats().expanded, 0u);
  expect_well_formed(ex);
}

TEST(ExplorerLimits, TheAnalysisIsKeptRoomFor) {
  // While exploring, the monitor keeps free what the analysis of the graph
  // will need; once the search ends the reserve is released.
  Periodic3 p;
  p.lim.max_states = 20000;
  MonitorOptions mo;
  mo.checkpoint_every = 1e-9;  // the hook looks at the reserve now and then
  Monitor monitor(mo);
  ProgressOptions prog = quiet();
  prog.monitor = &monitor;
  std::size_t reserve_seen = 0;
  Explorer ex(p.gen, Quotient::similarity, p.lim, prog);
  ex.set_checkpoint_hook([&](const Explorer&) { reserve_seen = std::max(reserve_seen, monitor.reserve()); });
  ex.explore(p.start);
  EXPECT_GT(reserve_seen, end_components_bytes(1024, 0));
  EXPECT_EQ(monitor.reserve(), 0u);
  EXPECT_GE(end_components_bytes(ex.stats().states, ex.stats().actions), ex.stats().states * 16);
}

}  // namespace
}  // namespace ascat
