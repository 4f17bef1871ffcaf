// A search on several threads is the search on one: the same store, graph,
// values and statistics, whatever the number of threads, for blind and
// vision algorithms, on both arithmetic paths, with probes, goals, every
// limit that can cut a batch, and checkpoints taken and resumed with another
// number of threads.
#include "engine/explore/explorer.hpp"

#include "engine/analysis/end_components.hpp"
#include "engine/analysis/good_end_component.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/start.hpp"
#include "schedulers/rng.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include "tests/support/same_exploration.hpp"

namespace ascat {
namespace {
using test::expect_same_exploration;

struct Setting {
  AlgorithmSpec algorithm;
  std::string start = "together";
  int robots = 3;
  ProposalSet proposals = ProposalSet::extended;
  std::size_t max_states = 20000;
  std::size_t max_depth = std::numeric_limits<std::size_t>::max();
  std::size_t max_coord_bits = 128;
  std::size_t max_outcomes = 32;
  ArithmeticPath path = ArithmeticPath::integer_first;
  bool probe = false;
  std::vector<int> active;  ///< the robots that act (empty: all)
  RobotSymmetry symmetry = RobotSymmetry::none;
  bool goal = false;  ///< stop when robots from different start locations meet (the new-multiplicity goal)
};

/// Everything one exploration needs, built from a Setting.
struct Game {
  std::unique_ptr<Algorithm> alg;
  Model model;
  ProposalOptions po;
  Expansion expansion;
  std::unique_ptr<SuccessorGenerator> gen;
  ExplorationLimits lim;
  Configuration start;

  explicit Game(const Setting& s) : alg(make_algorithm(s.algorithm)), model(alg->requirements().defaults) {
    po.set = s.proposals;
    po.active = s.active;
    expansion.max_outcomes = s.max_outcomes;
    gen = std::make_unique<SuccessorGenerator>(model, *alg, po, expansion);
    lim.max_states = s.max_states;
    lim.max_depth = s.max_depth;
    lim.max_coord_bits = s.max_coord_bits;
    Rng rng(1);
    start = make_start(s.start, s.robots, model, rng);
  }
};

ProgressOptions quiet() {
  ProgressOptions p;
  p.show = false;
  return p;
}

Explorer::Probe good_component_probe() {
  return [](const GameGraph& g) { return good_end_component(g, end_components(g)).has_value(); };
}

Explorer::Goal meeting_goal(const Configuration& start) {
  return [start](const Configuration& c, const ExpandedAction& a) {
    const std::size_t k = static_cast<std::size_t>(robot_of(a.action.step));
    for (const GeneratedOutcome& o : a.action.outcomes) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (i != k && start[i].l != start[k].l && c[i].l == o.robot.l) return true;
      }
    }
    return false;
  };
}

std::unique_ptr<Explorer> explore(const Game& game, const Setting& s, std::size_t threads,
                                  std::size_t batch_per_thread = ParallelOptions{}.batch_per_thread) {
  auto ex = std::make_unique<Explorer>(*game.gen, Quotient::similarity, game.lim, quiet(), s.path, s.symmetry,
                                       ParallelOptions{threads, batch_per_thread});
  ex->explore(game.start, s.goal ? meeting_goal(game.start) : nullptr, s.probe ? good_component_probe() : nullptr);
  return ex;
}

class ThreadCount : public ::testing::TestWithParam<Setting> {};

TEST_P(ThreadCount, GivesTheSameExploration) {
  const Setting& s = GetParam();
  const Game game(s);
  const auto one = explore(game, s, 1);
  // A search that never batches proves nothing: every setting is big
  // enough for batches of several threads.
  ASSERT_GT(one->stats().expanded, 200u);
  for (std::size_t threads : {2, 4}) {
    SCOPED_TRACE(threads);
    const auto many = explore(game, s, threads);
    expect_same_exploration(*one, *many);
  }
  // Small batches: many of them, each expanded while the one before is
  // committed, across the store's growths and every cut above.
  for (const auto& [threads, batch] : {std::pair<std::size_t, std::size_t>{2, 16}, {4, 8}, {2, 100}}) {
    SCOPED_TRACE(std::to_string(threads) + " threads, batches of " + std::to_string(batch) + " per thread");
    const auto many = explore(game, s, threads, batch);
    expect_same_exploration(*one, *many);
  }
}

Setting periodic3() {
  Setting s;
  s.algorithm = {"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, 3};
  return s;
}

std::vector<Setting> settings() {
  std::vector<Setting> v;
  // Blind, integer path: the store fills up inside a batch.
  v.push_back(periodic3());
  // The same with the probe, whose schedule cuts the batches.
  Setting probed = periodic3();
  probed.probe = true;
  probed.max_states = 9000;
  v.push_back(probed);
  // A probe that finds a good end component (the search stops there).
  Setting alternating;
  alternating.algorithm = {"alg1", {{"u", "alternating"}}, 3};
  alternating.probe = true;
  v.push_back(alternating);
  // The depth limit inside a batch.
  Setting deep = periodic3();
  deep.max_depth = 7;
  deep.max_states = 1000000;
  v.push_back(deep);
  // Successors dropped by --max-coord-bits, and truncated distributions.
  Setting small = periodic3();
  small.max_coord_bits = 12;
  v.push_back(small);
  Setting circle;
  circle.algorithm = {"alg1", {{"u", "circle"}}, 3};
  circle.max_outcomes = 4;
  circle.max_states = 6000;
  v.push_back(circle);
  // The exact path for every state.
  Setting exact = periodic3();
  exact.path = ArithmeticPath::exact_only;
  exact.max_states = 4000;
  v.push_back(exact);
  // Robot symmetry: every target's permutation, blind and vision.
  Setting symmetric = periodic3();
  symmetric.symmetry = RobotSymmetry::robots;
  symmetric.probe = true;
  symmetric.max_states = 8000;
  v.push_back(symmetric);
  Setting symmetric_alternating = alternating;
  symmetric_alternating.symmetry = RobotSymmetry::robots;
  v.push_back(symmetric_alternating);
  // Vision algorithms, and dp09's scheduler suggestions.
  Setting alg2;
  alg2.algorithm = {"alg2", {}, 3};
  alg2.max_states = 3000;
  v.push_back(alg2);
  Setting dp09;
  dp09.algorithm = {"dp09", {{"candidates", "basic"}}, 5};
  dp09.robots = 5;
  dp09.start = "stacks:2,3";
  dp09.max_states = 3000;
  v.push_back(dp09);
  Setting symmetric_alg2 = alg2;
  symmetric_alg2.symmetry = RobotSymmetry::robots;
  v.push_back(symmetric_alg2);
  // A goal search (the goal reads configurations, on the exact path).
  Setting goal = dp09;
  goal.goal = true;
  goal.active = {0, 2};
  goal.max_states = 200000;
  v.push_back(goal);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Settings, ThreadCount, ::testing::ValuesIn(settings()));

/// A directory of this test, removed at the end.
struct ScratchDir {
  std::string path;
  explicit ScratchDir(const std::string& name)
      : path(::testing::TempDir() + "/ascat_parallel_" + name + "_" + std::to_string(::getpid())) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

TEST(ThreadCountCheckpoint, AnInterruptedSearchOfTwoThreadsResumesOnOneAsIfWhole) {
  Setting s = periodic3();
  s.probe = true;
  s.max_states = 100000;
  const Game game(s);
  const auto whole = explore(game, s, 1);
  ASSERT_GT(whole->stats().expanded, 4096u);

  // Ctrl-C at the second probe (after 2048 states): wherever the watchdog
  // sees it -- inside a worker's state, in the commit, between batches --
  // what is kept is a search of wholly expanded states.
  std::atomic<bool> interrupt{false};
  ProgressOptions prog = quiet();
  prog.interrupt = &interrupt;
  int probes = 0;
  Explorer stopped(*game.gen, Quotient::similarity, game.lim, prog, s.path, ParallelOptions{2});
  stopped.explore(game.start, nullptr, [&](const GameGraph& g) {
    if (++probes == 2) interrupt = true;
    return good_end_component(g, end_components(g)).has_value();
  });
  ASSERT_EQ(stopped.stats().stop, StopReason::interrupted);
  ASSERT_LT(stopped.stats().expanded, whole->stats().expanded);

  ScratchDir dir("resume");
  {
    CheckpointWriter out(dir.path, 0);
    stopped.save(out);
    out.commit();
  }
  for (std::size_t threads : {1, 2}) {
    SCOPED_TRACE(threads);
    Explorer resumed(*game.gen, Quotient::similarity, game.lim, quiet(), s.path, ParallelOptions{threads});
    CheckpointReader in(dir.path);
    resumed.restore(in, game.start);
    in.finish();
    resumed.resume(nullptr, good_component_probe());
    expect_same_exploration(*whole, resumed);
  }
}

}  // namespace
}  // namespace ascat
