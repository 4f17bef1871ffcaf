// Golden tests of limits, checkpoints and resume, run as a user runs them:
// a limit reached anywhere (inside a state's expansion, in the analysis)
// gives a labelled partial report and exit 0, never a crash; a search
// checkpointed, stopped (a limit, SIGKILL) and resumed gives the report and
// the certificate bytes of an uninterrupted run; damaged checkpoints and
// checkpoints of another version are refused with exit 2.
//
// No assertion is about time: a run that should stop does so within a
// generous timeout (the child is killed and the test fails past it).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

using namespace ascat::testing;


Json json_of(const std::string& cmd, const RunResult& r) {
  EXPECT_EQ(r.status, 0) << show(cmd, r);
  try {
    return Json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << show(cmd, r);
    return Json::object();
  }
}

Json search_json(const std::string& args, double timeout = 120) {
  const std::string cmd = args + " --json --quiet";
  return json_of(cmd, run_ascat(cmd, RunOptions{timeout}));
}

/// The report without what measures this run rather than the search.
Json comparable(Json j) {
  for (const char* k : {"seconds", "seconds_all_runs", "peak_memory_bytes", "checkpoint"}) j.erase(k);
  if (j.contains("strategy")) j["strategy"].erase("seconds_all_searches");
  return j;
}

void expect_refused(const std::string& cmd, const std::string& fragment) {
  const RunResult r = run_ascat(cmd);
  EXPECT_EQ(r.status, 2) << show(cmd, r);
  EXPECT_TRUE(r.out.empty()) << show(cmd, r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << show(cmd, r);
  EXPECT_NE(r.err.find(fragment), std::string::npos) << show(cmd, r);
}

const std::string kPeriodic3 = "search --algorithm alg1 --u periodic:1,0;-1/2,1;-1/2,-1 --robots 3";
const std::string kCase1 = "search --algorithm alg1 --u alternating --robots 3";

// ---------------------------------------------------------------------------
// Limits anywhere: a labelled partial report, exit 0.

TEST(LimitsCli, AHugeDistributionStopsAtTheDeadline) {
  // 10^4 outcomes of the circle per compute, listed in GMP rationals: the
  // start's expansion alone takes minutes.  The deadline stops it inside.
  const Json j = search_json("search --max-outcomes 10000 --arithmetic exact --time-limit 1", 60);
  EXPECT_EQ(j.at("stop"), "time-limit");
  EXPECT_EQ(j.at("stopped_in"), "search");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_EQ(j.at("expanded"), 0);
  EXPECT_EQ(j.at("states"), 1);
  EXPECT_EQ(j.at("analysed"), false);
}

TEST(LimitsCli, AHugeTableIsRefusedByTheMemoryLimit) {
  // The integer path would tabulate every frame kind against every outcome
  // (tens of GiB): predicted and refused before it is allocated.
  const Json j = search_json("search --max-outcomes 10000 --memory-limit 256", 60);
  EXPECT_EQ(j.at("stop"), "memory-limit");
  EXPECT_EQ(j.at("expanded"), 0);
  EXPECT_LE(j.at("peak_memory_bytes").get<std::uint64_t>(), 256u << 20);
}

TEST(LimitsCli, ASmallMemoryLimitHolds) {
  const Json j = search_json(kPeriodic3 + " --max-states 20000000 --memory-limit 64", 120);
  EXPECT_EQ(j.at("stop"), "memory-limit");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_GT(j.at("expanded").get<std::size_t>(), 1000u);
  // The limit holds for the whole process, the analysis after the search
  // included (it ran: the search kept room for it).
  EXPECT_EQ(j.at("analysed"), true);
  EXPECT_LE(j.at("peak_memory_bytes").get<std::uint64_t>(), 64u << 20);
  EXPECT_EQ(j.at("memory_limit"), 64);
}

TEST(LimitsCli, AnAllocationFailureIsTheMemoryLimit) {
  // Under a small address space allocations fail before any limit the
  // monitor knows of is reached: std::bad_alloc, caught where it happens
  // (the state is rolled back, the analysis stopped), gives the labelled
  // partial report, never "internal error".
  const std::string out = temp_path("as.out"), err = temp_path("as.err");
  const pid_t pid = spawn(words(kPeriodic3 + " --max-states 100000000 --json --quiet"), out, err, 130u << 20);
  ASSERT_GT(pid, 0);
  const int status = wait_for(pid, 120);
  EXPECT_EQ(status, 0) << slurp(out) << slurp(err);
  const Json j = Json::parse(slurp(out), nullptr, false);
  ASSERT_TRUE(j.is_object()) << slurp(out) << slurp(err);
  EXPECT_EQ(j.at("stop"), "memory-limit");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_GT(j.at("expanded").get<std::size_t>(), 1000u);
  EXPECT_TRUE(slurp(err).empty()) << slurp(err);
}

TEST(LimitsCli, TheDefaultMemoryLimitIsReported) {
  // Named in the report (which stays the same from run to run), its value
  // on the progress output.
  RunResult r = run_ascat(kCase1 + " --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(", memory-limit default (90 % of the memory available)\n"), std::string::npos) << r.out;
  r = run_ascat(kCase1);
  EXPECT_NE(r.err.find("[ascat] memory limit: "), std::string::npos) << r.err;
  const Json j = search_json(kCase1);
  EXPECT_EQ(j.at("memory_limit"), "default");
}

TEST(LimitsCli, CtrlCInsideAStateOfAThousandRobots) {
  // One state of 1000 robots takes minutes to expand (each successor's
  // canonical form is computed in GMP rationals).  SIGINT stops it inside.
  const std::string out = temp_path("k.out"), err = temp_path("k.err");
  const pid_t pid = spawn(words("search --robots 1000 --u alternating --quiet"), out, err);
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int status = wait_for(pid, 60);
  const std::string report = slurp(out);
  EXPECT_NE(status, -1) << report << slurp(err);
  EXPECT_EQ(report.rfind("NO COUNTEREXAMPLE (incomplete", 0), 0u) << report << slurp(err);
  EXPECT_NE(report.find("stopped: interrupted"), std::string::npos) << report;
  EXPECT_NE(report.find("states: 1 (expanded 0)"), std::string::npos) << report;
}

// ---------------------------------------------------------------------------
// Checkpoints and resume.

TEST(ResumeCli, AfterATimeLimitTheResumedSearchIsTheUninterruptedOne) {
  const std::string base = kPeriodic3 + " --max-states 300000";
  const Json whole = search_json(base);
  ASSERT_EQ(whole.at("stop"), "max-states");
  const std::string dir = temp_path("after-time-limit");
  const Json cut = search_json(base + " --checkpoint " + dir + " --time-limit 0.2");
  if (cut.at("stop") == "time-limit") {
    EXPECT_LT(cut.at("expanded").get<std::size_t>(), whole.at("expanded").get<std::size_t>());
    EXPECT_EQ(cut.at("analysed"), false);
  }
  ASSERT_TRUE(fs::exists(dir + "/search.ckpt"));
  // The deadline counts all the runs: lifted (0) to continue.
  const Json resumed = search_json("search --resume " + dir + " --time-limit 0");
  EXPECT_EQ(comparable(resumed), comparable(whole));
  EXPECT_EQ(resumed.at("checkpoint").at("resumed"), true);
  // The time of the first run is counted in the resumed report.
  EXPECT_GT(resumed.at("seconds_all_runs").get<double>(), resumed.at("seconds").get<double>());
  EXPECT_EQ(whole.at("seconds_all_runs"), whole.at("seconds"));
}

TEST(ResumeCli, AfterSigkillTheResumedSearchIsTheUninterruptedOne) {
  const std::string base = kPeriodic3 + " --max-states 300000";
  const Json whole = search_json(base);
  const std::string dir = temp_path("sigkill");
  const std::string out = temp_path("sigkill.out"), err = temp_path("sigkill.err");
  const pid_t pid = spawn(words(base + " --checkpoint " + dir + " --checkpoint-every 0.05 --json --quiet"), out, err);
  ASSERT_GT(pid, 0);
  // Killed as soon as the first checkpoint is there (or when it ends).
  int raw = 0;
  bool ended = false;
  const auto t0 = Clock::now();
  while (!fs::exists(dir + "/search.ckpt")) {
    if (::waitpid(pid, &raw, WNOHANG) == pid) { ended = true; break; }
    ASSERT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 60.0) << slurp(err);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!ended) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &raw, 0);
  }
  // Never a temporary file left visible as a checkpoint: only complete
  // files are named search.ckpt.
  const Json resumed = search_json("search --resume " + dir);
  EXPECT_EQ(comparable(resumed), comparable(whole));
}

TEST(ResumeCli, TheCertificateOfAResumedSearchIsByteIdentical) {
  const std::string w0 = temp_path("w0.json"), w1 = temp_path("w1.json"), w2 = temp_path("w2.json");
  const Json whole = search_json(kCase1 + " --witness " + w0);
  ASSERT_EQ(whole.at("verdict"), "counterexample");
  // Checkpointed (often, and stopped by a deadline if it comes in time),
  // then resumed: the same certificate, byte for byte.
  const std::string dir = temp_path("certificate");
  const Json first = search_json(kCase1 + " --checkpoint " + dir + " --checkpoint-every 0.001 --time-limit 0.005 --witness " + w1);
  const Json resumed = search_json("search --resume " + dir + " --time-limit 0 --witness " + w2);
  EXPECT_EQ(comparable(resumed), comparable(whole));
  ASSERT_TRUE(fs::exists(w2));
  EXPECT_EQ(slurp(w2), slurp(w0));
  if (first.at("verdict") == "counterexample") {
    EXPECT_EQ(slurp(w1), slurp(w0));
  }
  // Resumed once more, from the checkpoint of the finished exploration:
  // only the analysis runs again.
  const std::string w3 = temp_path("w3.json");
  const Json again = search_json("search --resume " + dir + " --witness " + w3);
  EXPECT_EQ(comparable(again), comparable(whole));
  EXPECT_EQ(slurp(w3), slurp(w0));
}

TEST(ResumeCli, TheFewestRobotsStrategyResumesInItsRounds) {
  // dp09 from stacks of 1 and 2 asking for a new multiplicity point: 9
  // searches in 2 rounds (4096, then 5000 states), none finding one.
  const std::string base = "search --algorithm dp09 --start stacks:1,2 --question new-multiplicity --max-states 5000";
  const Json whole = search_json(base, 300);
  ASSERT_EQ(whole.at("strategy").at("rounds"), 2);
  const std::string dir = temp_path("strategy");
  const Json cut = search_json(base + " --checkpoint " + dir + " --checkpoint-every 0.05 --time-limit 0.3", 300);
  if (cut.at("stop") == "time-limit") {
    EXPECT_LE(cut.at("strategy").at("searches").get<int>(), whole.at("strategy").at("searches").get<int>());
  }
  const Json resumed = search_json("search --resume " + dir + " --time-limit 0", 300);
  EXPECT_EQ(comparable(resumed), comparable(whole));
}

TEST(ResumeCli, ALimitInTheAnalysisGivesALabelledReportAndNoCertificate) {
  // A search checkpointed once explored, resumed with a deadline already
  // passed (it counts the first run too): the end-component analysis is
  // stopped at once -- deterministically.
  const std::string dir = temp_path("analysis");
  search_json(kPeriodic3 + " --max-states 20000 --checkpoint " + dir);
  Json j = search_json("search --resume " + dir + " --time-limit 0.000001");
  EXPECT_EQ(j.at("stop"), "time-limit");
  EXPECT_EQ(j.at("stopped_in"), "analysis");
  EXPECT_EQ(j.at("analysed"), false);
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  // With less memory than the process holds: the analysis is refused.
  j = search_json("search --resume " + dir + " --memory-limit 1");
  EXPECT_EQ(j.at("stop"), "memory-limit");
  EXPECT_EQ(j.at("stopped_in"), "analysis");
  // The human report says where it stopped.
  RunResult r = run_ascat("search --resume " + dir + " --time-limit 0.000001 --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("NO COUNTEREXAMPLE (incomplete: the end-component analysis was stopped by time-limit)", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("stopped: time-limit (in the end-component analysis)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("end components: not analysed"), std::string::npos) << r.out;

  // A counterexample found while exploring (a good end component of the
  // partial graph) stays one, but its certificate is not written.
  const std::string case1 = temp_path("analysis-case1"), w = temp_path("analysis.json");
  search_json(kCase1 + " --checkpoint " + case1);
  j = search_json("search --resume " + case1 + " --time-limit 0.000001 --witness " + w);
  EXPECT_EQ(j.at("verdict"), "counterexample");
  EXPECT_EQ(j.at("stop"), "time-limit");
  EXPECT_FALSE(j.contains("witness"));
  EXPECT_FALSE(fs::exists(w));
  r = run_ascat("search --resume " + case1 + " --memory-limit 1 --quiet --witness " + w);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("COUNTEREXAMPLE\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("witness: not written (stopped: memory-limit"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(w));
}

TEST(ResumeCli, DamagedCheckpointsAreRefused) {
  const std::string dir = temp_path("damaged");
  search_json(kPeriodic3 + " --max-states 20000 --checkpoint " + dir);
  const std::string file = dir + "/search.ckpt";
  const std::string good = slurp(file);
  ASSERT_GT(good.size(), 1000u);
  std::string bad = good;
  bad[good.size() / 2] = static_cast<char>(bad[good.size() / 2] ^ 1);
  spill(file, bad);
  expect_refused("search --resume " + dir, "corrupted");
  spill(file, good.substr(0, good.size() - 100));
  expect_refused("search --resume " + dir, "truncated");
  spill(file, good.substr(0, 30));
  expect_refused("search --resume " + dir, "not an ascat checkpoint");
  // Another version: the format number, or the build that wrote it.
  bad = good;
  bad[8] = static_cast<char>(bad[8] + 1);
  spill(file, bad);
  expect_refused("search --resume " + dir, "format");
  bad = good;
  bad[16] = static_cast<char>(bad[16] ^ 0x55);
  spill(file, bad);
  expect_refused("search --resume " + dir, "another build");
  spill(file, good);
  EXPECT_EQ(run_ascat("search --resume " + dir + " --quiet").status, 0);
  expect_refused("search --resume " + temp_path("nowhere"), "no checkpoint");
}

TEST(ResumeCli, OptionsWithResumeAndCheckpoint) {
  const std::string dir = temp_path("options");
  search_json(kPeriodic3 + " --max-states 5000 --checkpoint " + dir);
  // The search's options come from the checkpoint.
  expect_refused("search --resume " + dir + " --robots 4", "--robots cannot be given with it");
  expect_refused("search --resume " + dir + " --max-states 9", "--max-states cannot be given with it");
  expect_refused("search --resume " + dir + " --checkpoint " + dir, "--checkpoint cannot be given with it");
  // A directory holding a checkpoint is not started over.
  expect_refused(kPeriodic3 + " --checkpoint " + dir, "already holds a checkpoint");
  expect_refused(kPeriodic3 + " --checkpoint " + temp_path("missing") + "/deeper", "cannot create the directory");
  expect_refused(kPeriodic3 + " --checkpoint-every 0", "--checkpoint-every");
  // Limits and outputs may be given.
  const Json j = search_json("search --resume " + dir + " --time-limit 100 --memory-limit 4000 --checkpoint-every 5");
  EXPECT_EQ(j.at("states"), 5000);
}

}  // namespace
