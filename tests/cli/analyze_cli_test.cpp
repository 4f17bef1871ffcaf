// `ascat analyze` run as a user runs it: the JSON fields, the text report,
// a real two-robot game worked out by hand, the interval of a truncated
// distribution, bad input (exit 2, one stderr line) and determinism.
//
// The game of the blind `table` algorithm "1/2:0,0;1/2:1,0" with weak
// local multiplicity, two robots stacked: in S0 (stacked, idle) a compute
// of either robot stays with 1/2 and makes it pending with 1/2 (S1).  In
// S1 the other robot, which still sees a multiplicity, computes: it stays
// (S1 again) or, in the frame that sends its (1,0) onto the first robot's
// destination, becomes pending to the same point; the two moves stack them
// there again (S0).  So the scheduler avoids APART for ever: P[not
// scattered after H] = 1 for every H, and the fair end component through
// S0 makes the expected coins and rounds infinite.  With --max-depth 1 only
// S0 is expanded: V_1 = 1 (S1 is not APART), and V_h's lower end is
// 1/2 V_{h-1} + 1/2 x 0 = 2^-(h-1) for h >= 1, its upper end 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"

#include <csignal>
#include <chrono>
#include <string>
#include <thread>

namespace {

using Json = nlohmann::json;
using namespace ascat::testing;

const std::string kTable = "analyze --algorithm table --outcomes 1/2:0,0;1/2:1,0 --robots 2 --quiet";

Json analyze_json(const std::string& args) {
  const RunResult r = run_ascat(args + " --json");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  return Json::parse(r.out);
}

TEST(AnalyzeCli, TheStackedTableGameNeverScatters) {
  const Json j = analyze_json(kTable + " --horizon 6");
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["horizon"], 6);
  EXPECT_EQ(j["probability"]["lower"], "1");
  EXPECT_EQ(j["probability"]["upper"], "1");
  EXPECT_TRUE(j["probability"]["exact"].get<bool>());
  ASSERT_EQ(j["probability"]["by_horizon"].size(), 7u);
  EXPECT_EQ(j["probability"]["by_horizon"][0], (Json{{"h", 0}, {"lower", "1"}, {"upper", "1"}}));
  for (const char* m : {"coins", "rounds"}) {
    EXPECT_TRUE(j[m]["infinite"].get<bool>()) << m;
    EXPECT_TRUE(j[m]["available"].get<bool>()) << m;
    EXPECT_TRUE(j[m]["value"].is_null()) << m;
    EXPECT_EQ(j[m]["reason"], "a fair end component avoids APART") << m;
  }
}

TEST(AnalyzeCli, ADepthLimitGivesTheHandComputedInterval) {
  const Json j = analyze_json(kTable + " --horizon 4 --max-depth 1");
  EXPECT_FALSE(j["complete"].get<bool>());
  const Json& by = j["probability"]["by_horizon"];
  ASSERT_EQ(by.size(), 5u);
  const char* lower[] = {"1", "1", "1/2", "1/4", "1/8"};
  const char* upper[] = {"1", "1", "1", "1", "1"};
  for (std::size_t h = 0; h < 5; ++h) {
    EXPECT_EQ(by[h]["lower"], lower[h]) << h;
    EXPECT_EQ(by[h]["upper"], upper[h]) << h;
  }
  EXPECT_FALSE(j["probability"]["exact"].get<bool>());
  EXPECT_FALSE(j["coins"]["available"].get<bool>());
  EXPECT_EQ(j["coins"]["reason"], "the explored game is incomplete");
}

TEST(AnalyzeCli, TheTextReportSaysExactOrBounds) {
  const RunResult r = run_ascat(kTable + " --horizon 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("P[not scattered after 3 steps] = 1 (exact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max expected coins until APART: infinite (a fair end component avoids APART)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("; complete\n"), std::string::npos) << r.out;
  const RunResult cut = run_ascat(kTable + " --horizon 3 --max-depth 1 --measure probability");
  ASSERT_EQ(cut.status, 0) << cut.err;
  EXPECT_NE(cut.out.find("P[not scattered after 3 steps] in [1/4, 1] (exact bounds"), std::string::npos) << cut.out;
  EXPECT_EQ(cut.out.find("coins"), std::string::npos) << cut.out;
  EXPECT_NE(cut.out.find("bounded evidence"), std::string::npos) << cut.out;
}

TEST(AnalyzeCli, ATruncatedDistributionGivesAnInterval) {
  const Json j = analyze_json("analyze --algorithm alg1 --u circle --max-outcomes 2 --robots 2 --quiet --horizon 4 "
                              "--max-states 2000");
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_FALSE(j["probability"]["exact"].get<bool>());
  EXPECT_NE(j["probability"]["lower"], j["probability"]["upper"]);
  EXPECT_EQ(j["probability"]["by_horizon"][0]["lower"], "1");
  EXPECT_EQ(j["probability"]["by_horizon"][0]["upper"], "1");
}

// Algorithm 1, alternating u, two stacked robots, worked out by hand.  A
// cycle: robot A computes (2 coins on average) and becomes pending; robot
// B, in the frame that sends its (1,0) onto A's destination, computes:
// with 2/3 (outcome (1,0), 5/3 coins) it goes there too and the two moves
// stack them again, ending one round; with 1/3 ((0,1), 8/3 coins) the two
// moves end in APART, ending the last round.  So 3 cycles on average,
// 3 x 2 + 2 x 5/3 + 8/3 = 12 coins and 3 rounds, which the engine confirms
// as the maximum over fair schedulers.  Within a horizon, though, fairness
// does not bind: a robot alone on its location may compute in place for
// ever while the other is still moving, so P[not scattered after H] = 1.
TEST(AnalyzeCli, Alg1AlternatingTwoRobotsCostsTwelveCoinsAndThreeRounds) {
  const Json j = analyze_json("analyze --algorithm alg1 --u alternating --robots 2 --quiet --horizon 10");
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["states"], 13);
  EXPECT_TRUE(j["probability"]["exact"].get<bool>());
  EXPECT_EQ(j["probability"]["lower"], "1");
  for (const char* m : {"coins", "rounds"}) {
    EXPECT_TRUE(j[m]["available"].get<bool>()) << m << ": " << j[m].dump();
    EXPECT_FALSE(j[m]["infinite"].get<bool>()) << m << ": " << j[m].dump();
  }
  EXPECT_NEAR(j["coins"]["value"].get<double>(), 12.0, 1e-9);
  EXPECT_NEAR(j["rounds"]["value"].get<double>(), 3.0, 1e-9);
}

TEST(AnalyzeCli, OutputIsDeterministic) {
  const std::string args = "analyze --algorithm alg1 --u alternating --robots 2 --quiet --horizon 8 --json";
  const RunResult a = run_ascat(args), b = run_ascat(args);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(AnalyzeCli, BadInputIsOneLineAndExitTwo) {
  const std::pair<std::string, std::string> cases[] = {
      {"--measure speed", "--measure"},
      {"--horizon 100001", "--horizon must be between 0 and 100000"},
      {"--horizon=-1", "--horizon"},
      {"--question scatter", "question"},
      {"--max-states 0", "--max-states"},
  };
  for (const auto& [extra, needle] : cases) {
    const RunResult r = run_ascat("analyze --algorithm alg1 --u alternating --robots 2 --quiet " + extra);
    EXPECT_EQ(r.status, 2) << extra << "\n" << r.out << r.err;
    EXPECT_EQ(lines(r.err), 1u) << extra << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << extra << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << extra << "\n" << r.out;
  }
}

TEST(AnalyzeCli, InterruptGivesPartialReport) {
  const std::string out = temp_path("analyze_int.out"), err = temp_path("analyze_int.err");
  const pid_t pid = spawn(words("analyze --algorithm alg1 --u periodic:1,0;-1/2,1;-1/2,-1 --robots 4 --max-states 10000000 --quiet"),
                          out, err);
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int status = wait_for(pid, 10);
  const std::string report = slurp(out);
  EXPECT_EQ(status, 130) << report << slurp(err);
  EXPECT_NE(report.find("not computed (stopped by interrupted in the search)"), std::string::npos) << report;
  EXPECT_NE(report.find("bounded evidence"), std::string::npos) << report;
}

}  // namespace
