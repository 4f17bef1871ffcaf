// Search requests run in-process on small games: the verdicts of every
// built-in question, the fewest-robots strategy's searches and rounds, the
// completeness rules, and a run stopped by Ctrl-C then resumed from its
// checkpoint, which must give the uninterrupted outcome.
#include "engine/search/search.hpp"

#include "engine/io/checkpoint.hpp"
#include "engine/io/start.hpp"
#include "geometry/errors.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>

namespace ascat {
namespace {

/// A request and the algorithm it borrows.
struct Game {
  std::unique_ptr<Algorithm> algorithm;
  SearchRequest request;
};

/// The request `ascat search` makes of these options (its defaults
/// otherwise, no progress output).
Game game(const std::string& algorithm, const std::map<std::string, std::string>& params, const std::string& start,
          int robots, const std::string& question) {
  Game g;
  g.algorithm = make_algorithm(AlgorithmSpec{algorithm, params, robots});
  SearchRequest& r = g.request;
  r.algorithm = g.algorithm.get();
  r.model = g.algorithm->requirements().defaults;
  Rng rng(1);
  r.start = make_start(start, robots, r.model, rng);
  r.start_spec = start;
  r.question = questions().find(question);
  EXPECT_NE(r.question, nullptr) << question;
  r.strategy = r.question->path_question() ? Strategy::fewest_robots : Strategy::all_robots;
  r.progress = false;
  return g;
}

Game alternating(const std::string& start, int robots, const std::string& question) {
  return game("alg1", {{"u", "alternating"}}, start, robots, question);
}

TEST(Search, TwoRobotsOfAlgorithmOneAreRefutedCompletely) {
  Game g = alternating("together", 2, "scatter");
  const SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::none_complete);
  EXPECT_TRUE(o.complete);
  EXPECT_EQ(o.stats.states, 13u);
  EXPECT_EQ(o.stop, StopReason::complete);
  EXPECT_TRUE(o.stopped_in.empty());
  EXPECT_TRUE(o.findings.analysed);
  EXPECT_EQ(o.findings.good_end_components, 0u);
  EXPECT_FALSE(o.findings.witness);
  EXPECT_EQ(o.strategy.searches, 1u);
  EXPECT_EQ(o.strategy.rounds, 1u);
}

// The paper's non-sufficiency example: a probe of the partial graph finds
// the good end component, and the analysis writes its certificate.
TEST(Search, ThreeRobotsOfAlgorithmOneGiveACertificate) {
  Game g = alternating("together", 3, "scatter");
  const SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::counterexample);
  EXPECT_EQ(o.stop, StopReason::goal);
  EXPECT_EQ(o.stats.states, 1788u);
  EXPECT_EQ(o.findings.good_end_components, 1u);
  ASSERT_TRUE(o.findings.witness);
  EXPECT_EQ(o.findings.witness->states, 33u);
  EXPECT_EQ(o.findings.witness->document.at("format"), "ascat-witness/1");
  EXPECT_TRUE(o.findings.path.is_null());
  // The reported peak is the process's after the analysis and the
  // certificate, not the exploration's.
  EXPECT_GE(o.peak_memory_bytes, o.stats.peak_rss_bytes);
  EXPECT_GT(o.stats.peak_rss_bytes, 0u);
}

// No shared location is reachable from the line: all 7 sets of 3 distinct
// robots are searched, the last with every robot, which makes it complete.
TEST(Search, FewestRobotsSearchesEverySetBeforeSayingNo) {
  Game g = alternating("line", 3, "safe-zone");
  const SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::none_complete);
  EXPECT_EQ(o.strategy.searches, 7u);
  EXPECT_EQ(o.strategy.rounds, 1u);
  EXPECT_TRUE(o.active.empty());
  EXPECT_FALSE(o.findings.analysed);
}

// One robot of the first stack and two of the second: the pair of
// different stacks meets in the third round (its searches of 4096 and
// 16384 states found none), and the path is the one of that pair.
TEST(Search, FewestRobotsFindsTheMeetingOfASmallSet) {
  Game g = game("dp09", {}, "stacks:1,2", 3, "new-multiplicity");
  const SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::counterexample);
  EXPECT_EQ(o.active, (std::vector<int>{0, 1}));
  EXPECT_EQ(o.strategy.rounds, 3u);
  EXPECT_EQ(o.strategy.searches, 11u);
  EXPECT_FALSE(o.complete);  // only some robots acted
  ASSERT_TRUE(o.findings.path.is_array());
  ASSERT_GE(o.findings.path.size(), 2u);
  EXPECT_EQ(o.findings.path.back().at("kind"), "move");
}

// The rounds deepen every set together: with 3000 states each of the 7
// sets fills its budget in the one round (4096 > 3000).
TEST(Search, RoundsAreBoundedByMaxStates) {
  Game g = game("dp09", {}, "line", 3, "safe-zone");
  g.request.limits.max_states = 3000;
  const SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::none_incomplete);
  EXPECT_EQ(o.strategy.searches, 7u);
  EXPECT_EQ(o.strategy.rounds, 1u);
  EXPECT_EQ(o.strategy.states_all_searches, 21000u);
  EXPECT_EQ(o.stop, StopReason::max_states);
}

TEST(Search, AllRobotsIsOneSearchAndActiveRobotsAreNeverComplete) {
  Game g = alternating("line", 3, "safe-zone");
  g.request.strategy = Strategy::all_robots;
  SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::none_complete);
  EXPECT_EQ(o.strategy.searches, 1u);
  // Robots left out never act: the search is complete, the answer is not.
  g.request.proposals.active = {0, 1};
  o = run_search_request(g.request);
  EXPECT_EQ(o.verdict, Verdict::none_incomplete);
  EXPECT_TRUE(o.stats.complete());
  EXPECT_FALSE(o.complete);
  EXPECT_EQ(o.active, (std::vector<int>{0, 1}));
}

// The inspection hook sees the last search's explorer after the analysis,
// whether the search ended, reached the goal or was stopped by a limit.
TEST(Search, InspectSeesTheLastSearchEvenWhenALimitStopsIt) {
  Game g = alternating("together", 3, "scatter");
  g.request.limits.max_states = 50;
  std::size_t calls = 0, states = 0;
  bool analysed = false;
  g.request.inspect = [&](const Explorer& ex, const Findings& f) {
    ++calls;
    states = ex.graph().states();
    analysed = f.analysed;
    EXPECT_FALSE(ex.stats().complete());
  };
  SearchOutcome o = run_search_request(g.request);
  EXPECT_EQ(calls, 1u);
  EXPECT_EQ(states, o.stats.states);
  EXPECT_EQ(states, 50u);
  EXPECT_TRUE(analysed);
  EXPECT_EQ(o.stop, StopReason::max_states);
  // A deadline that has passed before the search: no analysis, one call.
  g.request.limits.max_states = 2'000'000;
  g.request.limits.time_limit = 1e-9;
  calls = 0;
  g.request.inspect = [&](const Explorer& ex, const Findings& f) {
    ++calls;
    analysed = f.analysed;
    states = ex.graph().states();
  };
  o = run_search_request(g.request);
  EXPECT_EQ(calls, 1u);
  EXPECT_EQ(o.stop, StopReason::time_limit);
  EXPECT_FALSE(analysed);
  EXPECT_EQ(states, o.stats.states);
  // Path questions call it once too, with the last of their searches.
  Game p = alternating("line", 3, "safe-zone");
  calls = 0;
  p.request.inspect = [&](const Explorer& ex, const Findings&) {
    ++calls;
    states = ex.graph().states();
  };
  o = run_search_request(p.request);
  EXPECT_EQ(calls, 1u);
  EXPECT_EQ(states, o.stats.states);
}

TEST(Search, StrategyNames) {
  EXPECT_EQ(parse_strategy("fewest-robots"), Strategy::fewest_robots);
  EXPECT_EQ(parse_strategy("all-robots"), Strategy::all_robots);
  EXPECT_EQ(to_string(Strategy::fewest_robots), "fewest-robots");
  EXPECT_THROW(parse_strategy("some"), InputError);
  EXPECT_EQ(to_string(Verdict::none_incomplete), "none-incomplete");
}

/// A checkpoint directory of this test, removed at the end.
struct CheckpointDir {
  std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / ("ascat_search_test_" + std::to_string(::getpid()));
  CheckpointDir() { std::filesystem::create_directories(path); }
  ~CheckpointDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// Ctrl-C before the first state: the run stops in its first search and
// checkpoints it; resumed, it gives what the uninterrupted run gives.
TEST(Search, AnInterruptedRunResumesToTheUninterruptedOutcome) {
  Game g = game("dp09", {}, "line", 3, "safe-zone");
  g.request.limits.max_states = 3000;
  const SearchOutcome whole = run_search_request(g.request);

  const CheckpointDir dir;
  std::atomic<bool> interrupt{true};
  g.request.interrupt = &interrupt;
  g.request.checkpoint.directory = dir.path.string();
  g.request.checkpoint.options = "max-states=3000\nquestion=safe-zone\n";
  const SearchOutcome stopped = run_search_request(g.request);
  ASSERT_EQ(stopped.stop, StopReason::interrupted);
  EXPECT_EQ(stopped.stopped_in, "search");
  EXPECT_EQ(stopped.verdict, Verdict::none_incomplete);

  interrupt = false;
  auto reader = std::make_shared<CheckpointReader>(g.request.checkpoint.directory);
  EXPECT_EQ(reader->str(), g.request.checkpoint.options);
  g.request.checkpoint.resume = std::move(reader);
  const SearchOutcome resumed = run_search_request(std::move(g.request));
  EXPECT_EQ(resumed.verdict, whole.verdict);
  EXPECT_EQ(resumed.stop, whole.stop);
  EXPECT_EQ(resumed.stats.states, whole.stats.states);
  EXPECT_EQ(resumed.stats.transitions, whole.stats.transitions);
  EXPECT_EQ(resumed.strategy.searches, whole.strategy.searches);
  EXPECT_EQ(resumed.strategy.rounds, whole.strategy.rounds);
  EXPECT_EQ(resumed.strategy.states_all_searches, whole.strategy.states_all_searches);
}

TEST(Search, AResumeOfAnotherStartIsRefused) {
  const CheckpointDir dir;
  Game g = alternating("line", 3, "safe-zone");
  g.request.checkpoint.directory = dir.path.string();
  run_search_request(g.request);
  Game other = alternating("line", 3, "safe-zone");
  Rng rng(1);
  other.request.start = make_start("stacks:1,2", 3, other.request.model, rng);
  other.request.checkpoint.directory = dir.path.string();
  other.request.checkpoint.resume = std::make_shared<CheckpointReader>(dir.path.string());
  other.request.checkpoint.resume->str();
  EXPECT_THROW(run_search_request(other.request), InputError);
}

}  // namespace
}  // namespace ascat
