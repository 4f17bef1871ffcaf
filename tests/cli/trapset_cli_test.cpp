// `ascat trapset` run as a user runs it: the JSON fields, the text reports
// of the three answers, bad input (exit 2, one stderr line naming the
// input), determinism and Ctrl-C (a partial result, exit 130).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"

#include <chrono>
#include <csignal>
#include <string>
#include <thread>

namespace {

using Json = nlohmann::json;
using namespace ascat::testing;

Json trapset_json(const std::string& args) {
  const RunResult r = run_ascat("trapset " + args + " --json");
  EXPECT_EQ(r.status, 0) << show("trapset " + args, r);
  EXPECT_EQ(lines(r.out), 1u);
  return Json::parse(r.out);
}

TEST(TrapsetCli, AlternatingFindsTheSquare) {
  const Json j = trapset_json("--u alternating");
  EXPECT_EQ(j["found"], true);
  EXPECT_EQ(j["answer"], "found");
  EXPECT_EQ(j["proof"], "search");
  EXPECT_EQ(j["max_size"], 6);
  EXPECT_EQ(j["values"], (Json{"1,0", "0,1"}));
  EXPECT_EQ(j["points"], (Json{"0,0", "1,0", "0,1", "1,1"}));
  ASSERT_EQ(j["frames"].size(), 4u);
  EXPECT_EQ(j["frames"][0], (Json{{"point", "0,0"}, {"z", "1,0"}, {"mirror", false}}));
  for (const Json& f : j["frames"]) {
    EXPECT_TRUE(f["point"].is_string());
    EXPECT_TRUE(f["z"].is_string());
    EXPECT_TRUE(f["mirror"].is_boolean());
  }
  EXPECT_EQ(j["sizes_searched"], (Json{3, 4}));
  EXPECT_TRUE(j["nodes"].is_number_unsigned());
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_TRUE(j["seconds"].is_number());
}

TEST(TrapsetCli, TheHalfPlaneProofAndTheBoundedSearch) {
  const Json h = trapset_json("--u periodic:1,0;0,1;-1,-1");
  EXPECT_EQ(h["found"], false);
  EXPECT_EQ(h["proof"], "half-plane");
  EXPECT_EQ(h["sizes_searched"], Json::array());
  EXPECT_EQ(h["points"], Json::array());
  const Json s = trapset_json("--u periodic:1,0;-1,1 --max-size 5");
  EXPECT_EQ(s["found"], false);
  EXPECT_EQ(s["proof"], "search");
  EXPECT_EQ(s["answer"], "none-up-to-size");
  EXPECT_EQ(s["max_size"], 5);
  EXPECT_EQ(s["sizes_searched"], (Json{3, 4, 5}));
}

TEST(TrapsetCli, TextReports) {
  RunResult r = run_ascat("trapset --u periodic:1,0;0,2");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("found: a trap set of 4 points (searched sizes 3..4"), std::string::npos) << r.out;
  // Every point with its frame and the image of every value.
  EXPECT_NE(r.out.find("point 1,0: mirrored z = -1,0: 1,0 -> 0,0; 0,2 -> 1,2"), std::string::npos) << r.out;
  r = run_ascat("trapset --u periodic:1,0;-1,1 --max-size 4");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("none with at most 4 points (searched sizes 3..4; this is a proof about every set of at "
                       "most 4 points)"),
            std::string::npos)
      << r.out;
  r = run_ascat("trapset --u periodic:1,0;-1,0");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("none of any size: no open half-plane through the origin contains every u value (proof)"),
            std::string::npos)
      << r.out;
  r = run_ascat("trapset --u periodic:1,0;0,0;1,0;0,1");
  EXPECT_NE(r.out.find("2 distinct nonzero values 1,0 0,1 (zero values dropped, repeated values merged)"),
            std::string::npos)
      << r.out;
}

TEST(TrapsetCli, BadInputIsOneLineAndExitTwo) {
  const struct {
    const char* args;
    const char* names;
  } cases[] = {
      {"trapset --u circle", "circle"},
      {"trapset --u periodic:1,0;x", "x"},
      {"trapset --u spiral", "spiral"},
      {"trapset", "--u"},
      {"trapset --u alternating --max-size 0", "--max-size"},
      {"trapset --u alternating --max-size 13", "--max-size"},
      {"trapset --u alternating --max-size -1", "--max-size"},
      {"trapset --u alternating --max-size x", "--max-size"},
      {"trapset --u alternating --robots 2", "robots"},
      {"trapset --u alternating extra", "extra"},
  };
  for (const auto& c : cases) {
    const RunResult r = run_ascat(c.args);
    EXPECT_EQ(r.status, 2) << show(c.args, r);
    EXPECT_EQ(lines(r.err), 1u) << show(c.args, r);
    EXPECT_NE(r.err.find(c.names), std::string::npos) << show(c.args, r);
    EXPECT_EQ(r.out, "") << show(c.args, r);
  }
  EXPECT_NE(run_ascat("trapset --u circle").err.find("not periodic"), std::string::npos);
}

TEST(TrapsetCli, IsDeterministic) {
  Json a = trapset_json("--u periodic:1,0;3,1");
  Json b = trapset_json("--u periodic:1,0;3,1");
  a.erase("seconds");
  b.erase("seconds");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["points"].size(), 6u);
}

TEST(TrapsetCli, CtrlCGivesALabelledPartialResult) {
  // 162 degrees between the values: no set below 20 points (the angle
  // bound), and size 9 alone takes tens of seconds.
  for (const bool json : {false, true}) {
    const std::string out = temp_path("trapset_int.out"), err = temp_path("trapset_int.err");
    std::string args = "trapset --u periodic:1,0;-3,1 --max-size 12";
    if (json) args += " --json";
    const pid_t pid = spawn(words(args), out, err);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    const int status = wait_for(pid, 10);
    const std::string report = slurp(out);
    EXPECT_EQ(status, 130) << report << slurp(err);
    if (json) {
      const Json j = Json::parse(report);
      EXPECT_EQ(j["interrupted"], true);
      EXPECT_EQ(j["found"], false);
      EXPECT_EQ(j["answer"], "none-up-to-size");
      EXPECT_LT(j["sizes_searched"].size(), 10u);
    } else {
      EXPECT_NE(report.find("interrupted: partial result"), std::string::npos) << report;
    }
  }
}

}  // namespace
