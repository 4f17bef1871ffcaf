// `ascat conjecture`: one sequence with --u; a sweep whose outputs do not
// depend on --jobs, on mpirun, or on an interruption followed by --resume;
// and the errors a user can make, each one line with exit status 2.
#include "../support/subprocess.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <sstream>
#include <filesystem>
#include <thread>

namespace ascat {
namespace {

using testing::run_ascat;
using testing::RunResult;
using testing::show;
using testing::slurp;
using testing::spill;
using testing::temp_path;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// A small family with every class the bounds below can give: the paper's
/// example and a square (both), values around the origin (neither), values
/// on a line in opposite directions (a counterexample without any trap set).
const char* kFamily =
    "# a small family\n"
    "alternating\n"
    "periodic:1,0;1,1\n"
    "\n"
    "periodic:1,0;0,1;-1,-1\n"
    "periodic:1,0;-1,0\n"
    "periodic:2,1;-1,3;1/2,1\n"
    "periodic:1,0;0,2\n";

std::vector<std::string> sweep_args(const std::string& family, const std::string& out) {
  return {"conjecture", "--family", family, "--robots", "3", "--max-states", "3000", "--out", out, "--quiet"};
}

std::string family_file() {
  const std::string f = temp_path("family.txt");
  spill(f, kFamily);
  return f;
}

/// Every output of a sweep directory but the journal, by relative path.
std::map<std::string, std::string> outputs(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel.rfind("items/", 0) != 0) files[rel] = slurp(e.path().string());
  }
  return files;
}

void expect_same_outputs(const std::string& a, const std::string& b) {
  const auto fa = outputs(a), fb = outputs(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, text] : fa) {
    ASSERT_TRUE(fb.count(name)) << name;
    EXPECT_EQ(text, fb.at(name)) << name;
  }
}

#if ASCAT_MPI_BUILT
/// Open MPI keeps allocations until the process ends, which a sanitized
/// build's leak checker would report as leaks of the ranks.
constexpr const char* kMpiEnvironment = "ASAN_OPTIONS=detect_leaks=0";

/// The children of process `pid` (the ranks mpirun started).
std::vector<pid_t> children(pid_t pid) {
  std::vector<pid_t> c;
  for (const auto& t : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    std::istringstream in(slurp(t.path().string() + "/children"));
    for (pid_t p; in >> p;) c.push_back(p);
  }
  return c;
}
#endif

TEST(ConjectureCli, OneSequencePrintsItsRecord) {
  const RunResult r = run_ascat({"conjecture", "--u", "alternating", "--robots", "3", "--max-states", "3000", "--json"});
  ASSERT_EQ(r.status, 0) << show("conjecture --u alternating --json", r);
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["class"], "both");
  EXPECT_EQ(j["smallest_failing_robots"], 3);
  EXPECT_EQ(j["trap_set"]["found"], true);
  EXPECT_EQ(j["trap_set"]["points"].size(), 4u);
  EXPECT_EQ(j["trap_set"]["check"], "VALID");
  EXPECT_EQ(j["certificate_check"], "VALID");
  ASSERT_EQ(j["searches"].size(), 2u);
  EXPECT_EQ(j["searches"][0]["verdict"], "none-complete");
  EXPECT_EQ(j["searches"][1]["verdict"], "counterexample");
  EXPECT_EQ(j["certificate"]["format"], "ascat-witness/1");
}

TEST(ConjectureCli, TheRecordsCommandsRepeatTheSearches) {
  // The commands a record names give the record's verdicts and states, from
  // `together` and from the trap start (the set's points, the first twice).
  for (const char* u : {"periodic:1,0;0,2", "periodic:1,0;0,1;1,1"}) {
    const RunResult r = run_ascat({"conjecture", "--u", u, "--robots", "3", "--max-states", "20000", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json record = Json::parse(r.out);
    Json start = Json::array();
    const Json& points = record["trap_set"]["points"];
    for (std::size_t k = 0; k <= points.size() && !points.empty(); ++k) {
      const Json& p = points[k == 0 ? 0 : k - 1];
      start.push_back({{"l", p}, {"d", p}});
    }
    spill(temp_path("trap-start.json"), start.dump());
    bool trap_start = false;
    for (const Json& s : record["searches"]) {
      trap_start = trap_start || s["start"] == "trap-set";
      const std::string from = s["start"] == "together" ? "together" : temp_path("trap-start.json");
      const RunResult g = run_ascat({"search", "--algorithm", "alg1", "--u", u, "--robots",
                                     std::to_string(s["robots"].get<int>()), "--start", from, "--proposals", "basic",
                                     "--max-states", "20000", "--symmetry", "none", "--json", "--quiet"});
      ASSERT_EQ(g.status, 0) << g.err;
      const Json j = Json::parse(g.out);
      EXPECT_EQ(j["verdict"], s["verdict"]) << u << " " << s.dump();
      EXPECT_EQ(j["states"], s["states"]) << u << " " << s.dump();
    }
    EXPECT_EQ(trap_start, std::string(u) == "periodic:1,0;0,1;1,1") << r.out;
  }
}

TEST(ConjectureCli, ASweepDoesNotDependOnTheJobs) {
  const std::string f = family_file(), one = temp_path("one"), two = temp_path("two");
  auto a = sweep_args(f, one);
  a.insert(a.end(), {"--jobs", "1"});
  const RunResult r1 = run_ascat(a);
  ASSERT_EQ(r1.status, 0) << r1.err;
  auto b = sweep_args(f, two);
  b.insert(b.end(), {"--jobs", "2"});
  const RunResult r2 = run_ascat(b);
  ASSERT_EQ(r2.status, 0) << r2.err;
  expect_same_outputs(one, two);
  // What the sweep found, and where its evidence is.
  const std::string summary = slurp(one + "/summary.md");
  EXPECT_NE(summary.find("| counterexample-only |"), std::string::npos) << summary;
  EXPECT_EQ(testing::lines(slurp(one + "/results.jsonl")), 6u);
  EXPECT_EQ(testing::lines(slurp(one + "/results.csv")), 7u);
  // The figure next to results.csv, which `ascat plot` redraws from it.
  const std::string svg = slurp(one + "/results.svg");
  EXPECT_NE(svg.find("smallest failing number of robots"), std::string::npos);
  const RunResult p = run_ascat({"plot", one + "/results.csv", "--out", temp_path("results-again.svg")});
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(slurp(temp_path("results-again.svg")), svg);
  bool disagreement = false;
  std::istringstream lines(slurp(one + "/results.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    const Json j = Json::parse(line);
    if (j["class"] != "counterexample-only") continue;
    disagreement = true;
    ASSERT_EQ(j["files"].size(), 2u);
    const std::string cert = one + "/" + j["files"][1].get<std::string>();
    const RunResult v = run_ascat({"verify", cert});
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    EXPECT_NE(summary.find(j["files"][1].get<std::string>()), std::string::npos);
  }
  EXPECT_TRUE(disagreement);
}

TEST(ConjectureCli, MpirunGivesTheOutputsOfOneJob) {
#if !ASCAT_MPI_BUILT
  GTEST_SKIP() << "this build has no MPI (-DASCAT_MPI=OFF): the mpirun sweep is not built";
#else
  const std::string f = family_file(), one = temp_path("one"), mpi = temp_path("mpi");
  auto a = sweep_args(f, one);
  a.insert(a.end(), {"--jobs", "1"});
  ASSERT_EQ(run_ascat(a).status, 0);
  // mpirun runs the binary itself: a small shell script is the simplest
  // way to run it from here with the test's file descriptors.
  std::string cmd = std::string(kMpiEnvironment) + " mpirun --allow-run-as-root --oversubscribe -np 2 " + ASCAT_BINARY;
  for (const std::string& s : sweep_args(f, mpi)) cmd += " '" + s + "'";
  cmd += " > " + temp_path("mpi.out") + " 2> " + temp_path("mpi.err");
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(status, 0) << cmd << "\n" << slurp(temp_path("mpi.out")) << slurp(temp_path("mpi.err"));
  expect_same_outputs(one, mpi);
#endif
}

/// Starts a sweep, waits until `records` sequences are journalled, and
/// stops it with `signal`; returns the exit status.
int interrupt_after(const std::vector<std::string>& args, const std::string& dir, std::size_t records, int signal) {
  const pid_t pid = testing::spawn(args, temp_path("int.out"), temp_path("int.err"));
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::size_t n = 0;
    if (fs::exists(dir + "/items")) {
      for (const auto& e : fs::directory_iterator(dir + "/items")) n += e.path().extension() == ".json";
    }
    if (n >= records) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, signal);
  return testing::wait_for(pid, 60);
}

TEST(ConjectureCli, ResumeAfterCtrlCGivesTheSameOutputs) {
  const std::string f = family_file(), whole = temp_path("whole"), cut = temp_path("cut");
  ASSERT_EQ(run_ascat(sweep_args(f, whole)).status, 0);
  auto a = sweep_args(f, cut);
  a.insert(a.end(), {"--jobs", "1"});
  const int status = interrupt_after(a, cut, 2, SIGINT);
  if (status == 130) {
    EXPECT_NE(slurp(cut + "/summary.md").find("**Partial:"), std::string::npos);
  } else {
    EXPECT_EQ(status, 0);  // it finished before the signal came
  }
  const RunResult r = run_ascat({"conjecture", "--out", cut, "--resume", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_same_outputs(whole, cut);
}

TEST(ConjectureCli, ResumeAfterAKillGivesTheSameOutputs) {
  const std::string f = family_file(), whole = temp_path("whole"), cut = temp_path("killed");
  ASSERT_EQ(run_ascat(sweep_args(f, whole)).status, 0);
  auto a = sweep_args(f, cut);
  a.insert(a.end(), {"--jobs", "2"});
  interrupt_after(a, cut, 3, SIGKILL);
  // The journal holds whole records only (and perhaps the temporary of a
  // record being written when the kill came).
  for (const auto& e : fs::directory_iterator(cut + "/items")) {
    if (e.path().filename().string().find(".ascat-tmp-") != std::string::npos) continue;
    EXPECT_EQ(e.path().extension(), ".json") << e.path();
    EXPECT_NO_THROW(Json::parse(slurp(e.path().string()))) << e.path();
  }
  // A kill while a file was being written leaves its temporary, which the
  // resume removes (planted here, since the kill rarely lands in a write).
  spill(cut + "/.summary.md.ascat-tmp-0123456789abcdef", "partial");
  spill(cut + "/items/.000005.json.ascat-tmp-0123456789abcdef", "partial");
  const RunResult r = run_ascat({"conjecture", "--out", cut, "--resume", "--quiet", "--jobs", "2"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_same_outputs(whole, cut);
}

TEST(ConjectureCli, AWriteThatFailsStopsTheSweepAndResumeRepairsIt) {
  // A record that cannot be written (here a directory sits at its name, as
  // a full disk would refuse it) stops the sweep; what is journalled stays.
  const std::string f = family_file(), whole = temp_path("whole"), cut = temp_path("blocked");
  ASSERT_EQ(run_ascat(sweep_args(f, whole)).status, 0);
  fs::create_directories(cut + "/items/000003.json");
  auto a = sweep_args(f, cut);
  a.insert(a.end(), {"--jobs", "1"});
  const RunResult r = run_ascat(a);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("000003.json"), std::string::npos) << r.err;
  EXPECT_NE(slurp(cut + "/summary.md").find("**Partial:"), std::string::npos);
  fs::remove(cut + "/items/000003.json");
  const RunResult again = run_ascat({"conjecture", "--out", cut, "--resume", "--quiet"});
  ASSERT_EQ(again.status, 0) << again.out << again.err;
  expect_same_outputs(whole, cut);
}


TEST(ConjectureCli, ResumeAfterAKilledRankGivesTheSameOutputs) {
#if !ASCAT_MPI_BUILT
  GTEST_SKIP() << "this build has no MPI (-DASCAT_MPI=OFF): the mpirun sweep is not built";
#else
  const std::string f = family_file(), whole = temp_path("whole"), cut = temp_path("rank");
  ASSERT_EQ(run_ascat(sweep_args(f, whole)).status, 0);
  std::vector<std::string> argv = {"/usr/bin/mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", ASCAT_BINARY};
  for (const std::string& s : sweep_args(f, cut)) argv.push_back(s);
  std::vector<char*> cargv;
  for (std::string& s : argv) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::putenv(const_cast<char*>(kMpiEnvironment));
    const int o = ::open(temp_path("rank.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(o, 2);
    ::execv(cargv[0], cargv.data());
    ::_exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<pid_t> ranks;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    ranks = children(pid);
    std::size_t n = 0;
    if (fs::exists(cut + "/items")) {
      for (const auto& e : fs::directory_iterator(cut + "/items")) n += e.path().extension() == ".json";
    }
    if (n >= 1 && ranks.size() == 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(ranks.size(), 2u) << slurp(temp_path("rank.out"));
  ::kill(ranks[1], SIGKILL);
  testing::wait_for(pid, 60);  // mpirun ends the job when a rank dies
  const RunResult r = run_ascat({"conjecture", "--out", cut, "--resume", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  expect_same_outputs(whole, cut);
#endif
}

void expect_input_error(const std::vector<std::string>& args, const std::string& needle) {
  const RunResult r = run_ascat(args);
  std::string cmd;
  for (const std::string& a : args) cmd += a + " ";
  EXPECT_EQ(r.status, 2) << show(cmd, r);
  EXPECT_EQ(testing::lines(r.err), 1u) << show(cmd, r);
  EXPECT_NE(r.err.find(needle), std::string::npos) << show(cmd, r);
  EXPECT_EQ(r.out, "");
}

TEST(ConjectureCli, BadInputIsOneLineAndExitTwo) {
  const std::string bad = temp_path("bad.txt");
  spill(bad, "alternating\n# fine\nperiodic:1,0;0,x\n");
  const std::string out = temp_path("bad-out");
  expect_input_error({"conjecture", "--family", bad, "--out", out}, "line 3");
  EXPECT_FALSE(fs::exists(out + "/sweep.json"));
  expect_input_error({"conjecture", "--u", "circle"}, "not periodic");
  expect_input_error({"conjecture", "--u", "periodic:1,0;zz"}, "zz");
  expect_input_error({"conjecture", "--generate", "random:x"}, "random:x");
  expect_input_error({"conjecture", "--generate", "triangles"}, "triangles");
  expect_input_error({"conjecture"}, "--family");
  expect_input_error({"conjecture", "--u", "alternating", "--jobs", "2"}, "--jobs");
  expect_input_error({"conjecture", "--out", temp_path("nothing"), "--resume"}, "no sweep");
  expect_input_error({"conjecture", "--out", out, "--resume", "--robots", "3"}, "--robots");
  expect_input_error({"conjecture", "--u", "alternating", "--robots", "1"}, "--robots");
  expect_input_error({"conjecture", "--u", "alternating", "--max-size", "0"}, "--max-size");
  // A directory that holds a sweep is continued, never overwritten.
  const std::string f = family_file(), done = temp_path("done");
  ASSERT_EQ(run_ascat({"conjecture", "--u", "alternating", "--json"}).status, 0);
  auto a = sweep_args(f, done);
  ASSERT_EQ(run_ascat(a).status, 0);
  expect_input_error(a, "--resume");
}

}  // namespace
}  // namespace ascat
