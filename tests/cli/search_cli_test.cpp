// Golden tests of `ascat search` (and of `ascat verify` on what search
// writes), run as a user runs them: verdicts, JSON fields, the human report,
// limits, determinism, bad input (exit 2, one stderr line, no file), certificates
// that verify and tampered ones that do not, and Ctrl-C.
//
// The binary is run with fork/exec and an argument vector (no shell), so the
// `;` of the periodic u sequences and outcome tables needs no quoting.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"

#include "geometry/segment.hpp"
#include "geometry/text_io.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

using namespace ascat::testing;

// ---------------------------------------------------------------------------
// Helpers


std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// Runs a search with --json --quiet and parses its one line of output.
Json search_json(const std::string& args, RunResult* raw = nullptr) {
  const RunResult r = run_ascat(args + " --json --quiet");
  if (raw) *raw = r;
  EXPECT_EQ(r.status, 0) << show(args + " --json --quiet", r);
  EXPECT_EQ(lines(r.out), 1u) << show(args, r);
  try {
    return Json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << show(args, r);
    return Json::object();
  }
}

/// `ascat verify FILE`.
RunResult verify(const std::string& file) { return run_ascat(std::vector<std::string>{"verify", file}); }

void expect_valid(const std::string& file, const std::string& what) {
  const RunResult v = verify(file);
  EXPECT_EQ(v.status, 0) << what << "\n" << show("verify " + file, v);
  EXPECT_EQ(v.out, "VALID\n") << what;
  EXPECT_TRUE(v.err.empty()) << what << ": " << v.err;
}

void expect_invalid(const Json& doc, const std::string& name, const std::string& what) {
  const std::string f = temp_path(name);
  spill(f, doc.dump(2) + "\n");
  const RunResult v = verify(f);
  EXPECT_EQ(v.status, 1) << what << "\n" << show("verify " + f, v);
  EXPECT_EQ(v.out.rfind("INVALID: ", 0), 0u) << what << "\n" << v.out << v.err;
}

std::string remove_seconds_line(const std::string& report) {
  std::istringstream in(report);
  std::string l, kept;
  while (std::getline(in, l)) {
    if (l.rfind("seconds: ", 0) == 0) continue;
    kept += l + "\n";
  }
  return kept;
}

const std::string kPeriodic3 = "periodic:1,0;-1/2,1;-1/2,-1";  // u around the origin
const std::string kCase1 = "search --algorithm alg1 --u alternating --robots 3";
const std::string kTable = "search --algorithm table --outcomes 1/2:0,0;1/2:1,0 --multiplicity none --start line --robots 2";

/// The certificate of case 1 (the paper's non-sufficiency example), written once.
const std::string& case1_witness() {
  static const std::string path = [] {
    const std::string w = temp_path("case1.json");
    const RunResult r = run_ascat(kCase1 + " --quiet --witness " + w);
    EXPECT_EQ(r.status, 0) << show(kCase1, r);
    return w;
  }();
  return path;
}

// ---------------------------------------------------------------------------
// 1-4: counterexamples and their certificates; complete refutations.

// README: Algorithm 1 with the alternating u sequence, 3 robots, is the
// paper's non-sufficiency example: the scheduler wins, and the certificate it
// writes is VALID.
TEST(SearchCli, Alg1AlternatingThreeRobotsIsACounterexample) {
  const std::string w = temp_path("alt3.json");
  const std::string cmd = kCase1 + " --quiet --witness " + w;
  const RunResult r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  EXPECT_EQ(first_line(r.out), "COUNTEREXAMPLE") << r.out;
  EXPECT_NE(r.out.find("\nwitness: " + w + ": "), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  ASSERT_TRUE(fs::exists(w));
  const Json doc = Json::parse(slurp(w));
  EXPECT_EQ(doc.at("format"), "ascat-witness/1");
  EXPECT_EQ(doc.at("algorithm").at("name"), "alg1");
  EXPECT_EQ(doc.at("algorithm").at("params").at("u"), "alternating");
  EXPECT_EQ(doc.at("model").at("robots"), 3);
  expect_valid(w, cmd);
  const Json j = search_json(kCase1);
  EXPECT_EQ(j.at("verdict"), "counterexample");
  ASSERT_TRUE(j.contains("witness")) << j.dump();
  EXPECT_GE(j.at("witness").at("states").get<long>(), 1);
}

// README: with 2 robots the same algorithm is refuted completely.
TEST(SearchCli, Alg1AlternatingTwoRobotsNoneComplete) {
  const Json j = search_json("search --algorithm alg1 --u alternating --robots 2");
  EXPECT_EQ(j.at("verdict"), "none-complete");
  EXPECT_EQ(j.at("complete"), true);
  EXPECT_EQ(j.at("unexplored"), 0);
  EXPECT_EQ(j.at("good_end_components"), 0);
  // No counterexample, no certificate file.
  const std::string w = temp_path("alt2.json");
  const RunResult r = run_ascat("search --algorithm alg1 --u alternating --robots 2 --quiet --witness " + w);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(first_line(r.out), "NO COUNTEREXAMPLE (complete)");
  EXPECT_FALSE(fs::exists(w));
  EXPECT_EQ(r.out.find("\nwitness: "), std::string::npos) << r.out;
}

// A periodic u sequence along one direction loses with 2 robots.
TEST(SearchCli, PeriodicOneDirectionTwoRobotsCounterexample) {
  const std::string w = temp_path("per2.json");
  const std::string cmd = "search --algorithm alg1 --u periodic:1,0;2,0 --robots 2";
  const Json j = search_json(cmd);
  EXPECT_EQ(j.at("verdict"), "counterexample");
  const RunResult r = run_ascat(cmd + " --quiet --witness " + w);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  EXPECT_EQ(first_line(r.out), "COUNTEREXAMPLE");
  ASSERT_TRUE(fs::exists(w));
  expect_valid(w, cmd);
}

// Theorem 10: a table algorithm {1/2: stay, 1/2: local 1} without
// multiplicity detection, from two robots on a line, does not scatter.
TEST(SearchCli, TableAlgorithmTheorem7Counterexample) {
  const std::string w = temp_path("table.json");
  const Json j = search_json(kTable);
  EXPECT_EQ(j.at("verdict"), "counterexample");
  EXPECT_EQ(j.at("start"), "line");
  EXPECT_EQ(j.at("model").at("multiplicity"), "none");
  const RunResult r = run_ascat(kTable + " --quiet --witness " + w);
  ASSERT_EQ(r.status, 0) << show(kTable, r);
  EXPECT_EQ(first_line(r.out), "COUNTEREXAMPLE");
  ASSERT_TRUE(fs::exists(w));
  expect_valid(w, kTable);
}

// ---------------------------------------------------------------------------
// 5-6: algorithms that scatter: complete with 2 robots, bounded evidence with 3.

TEST(SearchCli, PeriodicAroundOriginNoCounterexample) {
  const std::string two = "search --algorithm alg1 --u " + kPeriodic3 + " --robots 2";
  const Json j = search_json(two);
  EXPECT_EQ(j.at("verdict"), "none-complete");
  EXPECT_EQ(j.at("complete"), true);
  // 3 robots: bounded; the human report says it is bounded evidence.
  const std::string three = "search --algorithm alg1 --u " + kPeriodic3 + " --robots 3 --max-states 20000 --quiet";
  const RunResult r = run_ascat(three);
  ASSERT_EQ(r.status, 0) << show(three, r);
  EXPECT_NE(first_line(r.out), "COUNTEREXAMPLE") << r.out;
  EXPECT_EQ(first_line(r.out).rfind("NO COUNTEREXAMPLE (incomplete: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("bounded evidence"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("limits: max-states 20000,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nstates: 20000 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nstopped: max-states;"), std::string::npos) << r.out;
}

TEST(SearchCli, Alg2AndAlg3NoCounterexample) {
  for (const std::string alg : {"alg2", "alg3"}) {
    const Json two = search_json("search --algorithm " + alg + " --robots 2");
    EXPECT_EQ(two.at("verdict"), "none-complete") << alg;
    EXPECT_EQ(two.at("complete"), true) << alg;
    EXPECT_EQ(two.at("model").at("moves"), "flexible") << alg;
    const Json three = search_json("search --algorithm " + alg + " --robots 3 --max-states 20000");
    EXPECT_NE(three.at("verdict"), "counterexample") << alg;
    EXPECT_EQ(three.at("verdict"), "none-incomplete") << alg;
    EXPECT_LE(three.at("states").get<long>(), 20000) << alg;
  }
}

// ---------------------------------------------------------------------------
// 7-8: the JSON object and the human report.

TEST(SearchCli, JsonFieldsHaveTheirTypes) {
  for (const std::string& cmd : {kCase1, std::string("search --algorithm alg1 --u alternating --robots 2"),
                                "search --algorithm alg1 --u " + kPeriodic3 + " --robots 3 --max-states 50"}) {
    const Json j = search_json(cmd);
    ASSERT_TRUE(j.is_object()) << cmd;
    for (const char* k : {"verdict", "states", "transitions", "complete", "seconds"}) {
      EXPECT_TRUE(j.contains(k)) << cmd << ": no " << k << " in " << j.dump();
    }
    EXPECT_TRUE(j.at("verdict").is_string()) << cmd;
    const std::string v = j.at("verdict");
    EXPECT_TRUE(v == "counterexample" || v == "none-complete" || v == "none-incomplete") << v;
    EXPECT_TRUE(j.at("states").is_number_unsigned()) << cmd;
    EXPECT_TRUE(j.at("transitions").is_number_unsigned()) << cmd;
    EXPECT_TRUE(j.at("complete").is_boolean()) << cmd;
    EXPECT_TRUE(j.at("seconds").is_number()) << cmd;
    EXPECT_GE(j.at("states").get<std::size_t>(), 1u) << cmd;
    EXPECT_GE(j.at("seconds").get<double>(), 0.0) << cmd;
    // Verdict and completeness agree.
    if (v == "none-complete") {
      EXPECT_TRUE(j.at("complete").get<bool>()) << cmd;
    }
    if (v == "none-incomplete") {
      EXPECT_FALSE(j.at("complete").get<bool>()) << cmd;
    }
  }
}

TEST(SearchCli, HumanReportShape) {
  const std::regex head(R"(^(COUNTEREXAMPLE|NO COUNTEREXAMPLE \(complete\)|NO COUNTEREXAMPLE \(incomplete: \d+ unexplored\))\n)");
  struct Case {
    std::string cmd, verdict;
  };
  for (const Case& c : {Case{kCase1, "counterexample"},
                        Case{"search --algorithm alg1 --u alternating --robots 2", "none-complete"},
                        Case{"search --algorithm alg1 --u " + kPeriodic3 + " --robots 3 --max-states 50", "none-incomplete"}}) {
    const RunResult r = run_ascat(c.cmd + " --quiet");
    ASSERT_EQ(r.status, 0) << show(c.cmd, r);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, head)) << r.out;
    const std::string first = m[1];
    if (c.verdict == "counterexample") {
      EXPECT_EQ(first, "COUNTEREXAMPLE");
    }
    if (c.verdict == "none-complete") {
      EXPECT_EQ(first, "NO COUNTEREXAMPLE (complete)");
    }
    if (c.verdict == "none-incomplete") {
      EXPECT_EQ(first.rfind("NO COUNTEREXAMPLE (incomplete: ", 0), 0u) << first;
    }
    for (const char* re : {
             R"(\nmodel: plane, vision no, multiplicity weak-local, rigid moves, min-move 0\n)",
             R"(\nalgorithm: alg1 u=\S+\n)",
             R"(\nproposals: extended \(scales none, fractions none\), quotient: similarity\n)",
             R"(\nlimits: max-states \d+, max-depth none, max-coord-bits 128, max-outcomes 32, time-limit none, memory-limit default \(90 % of the memory available\)\n)",
             R"(\nstates: \d+ \(expanded \d+\), actions: \d+, transitions: \d+\n)",
             R"(\nend components: \d+ \(good: \d+\)\n)",
             R"(\nseconds: \d+\.\d\d on \d+ threads?, peak memory: \d+ MiB, store: [0-9.]+ bytes/state\n)",
         }) {
      EXPECT_TRUE(std::regex_search(r.out, std::regex(re))) << c.cmd << "\nmissing " << re << " in\n" << r.out;
    }
    // The report's counts are the JSON ones (the search is deterministic).
    const Json j = search_json(c.cmd);
    EXPECT_EQ(j.at("verdict"), c.verdict) << c.cmd;
    EXPECT_NE(r.out.find("\nstates: " + std::to_string(j.at("states").get<std::size_t>()) + " (expanded "),
              std::string::npos)
        << r.out << j.dump();
    EXPECT_NE(r.out.find(", transitions: " + std::to_string(j.at("transitions").get<std::size_t>()) + "\n"),
              std::string::npos)
        << r.out << j.dump();
    if (c.verdict != "counterexample") {
      EXPECT_NE(r.out.find("bounded evidence"), std::string::npos) << r.out;
    }
  }
}

// ---------------------------------------------------------------------------
// 9: limits give partial results, exit 0.

TEST(SearchCli, LimitsGivePartialResults) {
  const std::string base = "search --algorithm alg1 --u " + kPeriodic3 + " --robots 3";
  Json j = search_json(base + " --max-states 50");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("stop"), "max-states");
  EXPECT_LE(j.at("states").get<std::size_t>(), 50u);

  j = search_json(base + " --max-depth 2");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("stop"), "max-depth");

  RunResult raw;
  j = search_json(base + " --max-states 2000000 --time-limit 0.001", &raw);
  EXPECT_LT(raw.seconds, 10.0);
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("stop"), "time-limit");
  EXPECT_GE(j.at("states").get<std::size_t>(), 1u);
}

// ---------------------------------------------------------------------------
// 10: same command, same bytes.

TEST(SearchCli, DeterministicWitnessAndReport) {
  const std::string w = temp_path("det.json"), first = temp_path("det_first.json");
  const std::string cmd = kCase1 + " --quiet --witness " + w;
  const RunResult a = run_ascat(cmd);
  ASSERT_EQ(a.status, 0) << show(cmd, a);
  fs::rename(w, first);
  const RunResult b = run_ascat(cmd);
  ASSERT_EQ(b.status, 0) << show(cmd, b);
  const std::string wa = slurp(first), wb = slurp(w);
  EXPECT_FALSE(wa.empty());
  EXPECT_EQ(wa, wb) << "witness files differ";
  EXPECT_EQ(remove_seconds_line(a.out), remove_seconds_line(b.out));
  EXPECT_NE(a.out.find("\nseconds: "), std::string::npos);
}

TEST(SearchCli, IntegerAndExactArithmeticGiveTheSameCertificate) {
  // The integer path is an optimisation: the certificate and every count
  // in the report must be the exact path's, byte for byte.
  for (const std::string& base : {kCase1, kTable}) {
    const std::string wi = temp_path("arith_int.json"), we = temp_path("arith_exact.json");
    const RunResult a = run_ascat(base + " --quiet --arithmetic integer-first --witness " + wi);
    const RunResult b = run_ascat(base + " --quiet --arithmetic exact --witness " + we);
    ASSERT_EQ(a.status, 0) << show(base, a);
    ASSERT_EQ(b.status, 0) << show(base, b);
    EXPECT_EQ(slurp(wi), slurp(we)) << base;
    auto counts = [](const std::string& report) {
      std::string kept;
      for (const std::string& l : {std::string("states: "), std::string("end components: "), std::string("stopped: ")}) {
        const auto at = report.find("\n" + l);
        if (at != std::string::npos) kept += report.substr(at, report.find('\n', at + 1) - at);
      }
      return kept;
    };
    EXPECT_FALSE(counts(a.out).empty());
    EXPECT_EQ(counts(a.out), counts(b.out)) << base;
    EXPECT_NE(a.out.find("arithmetic: integer-first ("), std::string::npos) << a.out;
    EXPECT_EQ(a.out.find("(0 of"), std::string::npos) << "the integer path did not run:\n" << a.out;
  }
}

TEST(SearchCli, ThreadsChangeNeitherTheReportNorTheCertificate) {
  // The report apart from its time-and-memory line, and the certificate
  // byte for byte, for 1, 2 and 4 threads: a counterexample, a blind search
  // cut by --max-states and a vision search.
  const std::vector<std::string> cases = {kCase1, "search --u " + kPeriodic3 + " --robots 3 --max-states 60000",
                                          "search --algorithm alg2 --robots 3 --max-states 20000"};
  for (const std::string& base : cases) {
    std::string report, witness;
    for (const std::string threads : {"1", "2", "4"}) {
      const std::string w = temp_path("threads.json");  // the report names it
      const std::string cmd = base + " --quiet --threads " + threads + (base == kCase1 ? " --witness " + w : "");
      const RunResult r = run_ascat(cmd);
      ASSERT_EQ(r.status, 0) << show(cmd, r);
      EXPECT_NE(r.out.find(" on " + threads + (threads == "1" ? " thread," : " threads,")), std::string::npos) << r.out;
      if (threads == "1") {
        report = remove_seconds_line(r.out);
        if (base == kCase1) witness = slurp(w);
        continue;
      }
      EXPECT_EQ(remove_seconds_line(r.out), report) << cmd;
      if (base == kCase1) EXPECT_EQ(slurp(w), witness) << cmd;
    }
  }
}

// ---------------------------------------------------------------------------
// 11: bad input exits 2 with one line on stderr and writes no file.

TEST(SearchCli, BadInputExitsTwoWithOneLineAndNoWitness) {
  const std::string w = temp_path("bad.json");
  struct Case {
    std::string args;
    bool add_witness;  // append --witness W (not when it would mask the error)
  };
  const std::vector<Case> cases = {
      {"--question nope", true},
      {"--proposals nope", true},
      {"--min-move 1/10 --quotient similarity", true},
      {"--question safe-zone", false},  // the default start `together` is not APART
      {"--question safe-zone --start together --witness " + w, false},
      {"--witness " + w + " --question safe-zone", false},
      {"--witness " + w + " --question safe-zone --start line", false},
      {"--scales 0", true},
      {"--fractions 1/x", true},
      {"--algorithm alg1 --weights inverse-square", true},
      {"--max-states 0", true},
      {"--arithmetic fast", true},
      {"--threads 0", true},
      {"--threads many", true},
  };
  for (const Case& c : cases) {
    std::remove(w.c_str());
    // A time limit keeps an accepted bad input from running long.
    const std::string cmd = "search " + c.args + (c.add_witness ? " --witness " + w : "") + " --time-limit 5";
    const RunResult r = run_ascat(cmd, RunOptions{30});
    EXPECT_EQ(r.status, 2) << show(cmd, r);
    EXPECT_EQ(lines(r.err), 1u) << show(cmd, r);
    EXPECT_NE(r.err.find("error"), std::string::npos) << show(cmd, r);
    EXPECT_TRUE(r.out.empty()) << show(cmd, r);
    EXPECT_FALSE(fs::exists(w)) << cmd;
  }
  // The messages name what is wrong.
  EXPECT_NE(run_ascat("search --question nope").err.find("nope"), std::string::npos);
  EXPECT_NE(run_ascat("search --fractions 1/x").err.find("1/x"), std::string::npos);
  EXPECT_NE(run_ascat("search --question safe-zone").err.find("APART"), std::string::npos);
  EXPECT_NE(run_ascat("search --min-move 1/10 --quotient similarity").err.find("translation"), std::string::npos);
  EXPECT_NE(run_ascat("search --threads 0").err.find("--threads"), std::string::npos);
}

// ---------------------------------------------------------------------------
// 12: min-move > 0 switches to the translation quotient; a certificate found
// there satisfies the checker's delta scale rule.

TEST(SearchCli, MinMoveWithTableAlgorithm) {
  const std::string w = temp_path("delta.json");
  const std::string cmd = kTable + " --min-move 1/10";
  const Json j = search_json(cmd);
  EXPECT_EQ(j.at("quotient"), "translation");
  EXPECT_EQ(j.at("model").at("min_move"), "1/10");
  const std::string verdict = j.at("verdict");
  std::cout << "[ info ] " << cmd << ": verdict " << verdict << "\n";
  // Seen when this test was written: counterexample.
  EXPECT_EQ(verdict, "counterexample");
  if (verdict == "counterexample") {
    const RunResult r = run_ascat(cmd + " --quiet --witness " + w);
    ASSERT_EQ(r.status, 0) << show(cmd, r);
    ASSERT_TRUE(fs::exists(w));
    EXPECT_EQ(Json::parse(slurp(w)).at("model").at("min_move"), "1/10");
    expect_valid(w, cmd);
  }
}

// ---------------------------------------------------------------------------
// 13: the safe-zone question.

TEST(SearchCli, SafeZoneQuestion) {
  // Theorem 10: APART is not safe for the table algorithm.
  const std::string table = kTable + " --question safe-zone";
  Json j = search_json(table);
  EXPECT_EQ(j.at("verdict"), "counterexample");
  EXPECT_EQ(j.at("question"), "safe-zone");
  ASSERT_TRUE(j.contains("path")) << j.dump();
  EXPECT_GE(j.at("path").size(), 1u);
  const RunResult r = run_ascat(table + " --quiet");
  ASSERT_EQ(r.status, 0) << show(table, r);
  EXPECT_EQ(first_line(r.out), "COUNTEREXAMPLE");
  EXPECT_NE(r.out.find("\npath ("), std::string::npos) << r.out;
  // APART is a safe zone for Algorithm 1.
  j = search_json("search --algorithm alg1 --u alternating --start line --robots 3 --question safe-zone");
  EXPECT_EQ(j.at("verdict"), "none-complete");
  EXPECT_EQ(j.at("complete"), true);
}

// The introduction's ASYNC example for dp09: from two stacks of 2 and 3
// robots, two robots of different stacks come to share a location.  Only
// robots 0 (first stack) and 2 (second stack) act: a path needs no fairness,
// and the other robots stay visible where they are.
TEST(SearchCli, Dp09NewMultiplicityFromStacksOfTwoAndThree) {
  const std::string cmd =
      "search --algorithm dp09 --start stacks:2,3 --question new-multiplicity --active 0,2";
  const Json j = search_json(cmd);
  EXPECT_EQ(j.at("verdict"), "counterexample");
  ASSERT_TRUE(j.contains("path")) << j.dump();
  // Replay the path: the last step makes robots of both stacks meet.
  const Json& path = j.at("path");
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path.back().at("kind"), "move");
  // --active is refused for the fairness question.
  const RunResult bad = run_ascat("search --algorithm dp09 --start stacks:2,3 --active 0,2");
  EXPECT_EQ(bad.status, 2) << show("--active with scatter", bad);
}

// Without --active, path questions try sets of active robots fewest first:
// with one robot of the first stack and two of the second, the first pair
// of different stacks finds the meeting.
TEST(SearchCli, PathQuestionsTryTheFewestRobotsFirst) {
  const std::string cmd = "search --algorithm dp09 --start stacks:1,2 --question new-multiplicity";
  Json j = search_json(cmd);
  EXPECT_EQ(j.at("verdict"), "counterexample") << j.dump();
  EXPECT_EQ(j.at("strategy").at("name"), "fewest-robots");
  EXPECT_EQ(j.at("strategy").at("active"), Json::array({0, 1}));
  EXPECT_GT(j.at("strategy").at("searches"), 1);
  // A search that finds nothing is complete only when the one with every
  // robot active is: all 7 sets of the line's 3 robots run, the last
  // with all of them.
  j = search_json("search --algorithm alg1 --u alternating --start line --robots 3 --question safe-zone");
  EXPECT_EQ(j.at("verdict"), "none-complete");
  EXPECT_EQ(j.at("strategy").at("searches"), 7);
  EXPECT_EQ(j.at("strategy").at("active"), Json::array());
  // A deadline before the search with every robot: incomplete, whatever
  // the smaller searches found.
  j = search_json("search --algorithm dp09 --start stacks:2,3 --question new-multiplicity --time-limit 0.5");
  EXPECT_EQ(j.at("verdict"), "none-incomplete");
  EXPECT_EQ(j.at("complete"), false);
  // --strategy all-robots is the single search of every robot.
  j = search_json(cmd + " --strategy all-robots --max-states 3000");
  EXPECT_EQ(j.at("strategy").at("searches"), 1);
  EXPECT_EQ(j.at("strategy").at("active"), Json::array());
  // Refused: for the fairness question, and together with --active.
  EXPECT_EQ(run_ascat("search --algorithm dp09 --strategy fewest-robots").status, 2);
  EXPECT_EQ(run_ascat(cmd + " --strategy fewest-robots --active 0,1").status, 2);
  EXPECT_EQ(run_ascat(cmd + " --strategy nope").status, 2);
}

// ---------------------------------------------------------------------------
// 14: verify rejects tampered certificates.

TEST(SearchCli, VerifyRejectsTamperedWitness) {
  const std::string& w = case1_witness();
  ASSERT_TRUE(fs::exists(w));
  const Json doc = Json::parse(slurp(w));
  expect_valid(w, "untouched");

  // (a) one outcome probability.
  {
    Json d = doc;
    bool done = false;
    for (Json& s : d.at("strategy")) {
      for (Json& a : s.at("actions")) {
        if (done || a.at("kind") != "compute") continue;
        Json& p = a.at("outcomes").at(0).at("probability");
        p = ascat::format_rational(ascat::parse_rational(p.get<std::string>()) / 2);
        done = true;
      }
    }
    ASSERT_TRUE(done);
    expect_invalid(d, "t_prob.json", "halved probability");
  }
  // (b) one next.map.b.
  {
    Json d = doc;
    bool done = false;
    for (Json& s : d.at("strategy")) {
      for (Json& a : s.at("actions")) {
        if (done) continue;
        Json& b = a.at("kind") == "move" ? a.at("next").at("map").at("b")
                                         : a.at("outcomes").at(0).at("next").at("map").at("b");
        b = ascat::format_point(ascat::parse_point(b.get<std::string>()) + ascat::Point(ascat::Rational(1), ascat::Rational(0)));
        done = true;
      }
    }
    ASSERT_TRUE(done);
    expect_invalid(d, "t_map.json", "shifted next.map.b");
  }
  // (c) one move's `to` off its segment ]l, d].
  {
    Json d = doc;
    bool done = false;
    for (Json& s : d.at("strategy")) {
      const Json* state = nullptr;
      for (const Json& st : d.at("states")) if (st.at("id") == s.at("state")) state = &st;
      ASSERT_NE(state, nullptr);
      for (Json& a : s.at("actions")) {
        if (done || a.at("kind") != "move") continue;
        const Json& robot = state->at("robots").at(a.at("robot").get<std::size_t>());
        const ascat::Point l = ascat::parse_point(robot.at("l").get<std::string>());
        const ascat::Point dd = ascat::parse_point(robot.at("d").get<std::string>());
        ASSERT_NE(l, dd);
        // Half way, then a quarter turn off the line through l and d.
        const ascat::Point off = l + (dd - l) * ascat::Point(ascat::Rational(1, 2), ascat::Rational(1, 2));
        ASSERT_FALSE(ascat::on_segment(off, l, dd));
        a.at("to") = ascat::format_point(off);
        done = true;
      }
    }
    if (done) expect_invalid(d, "t_move.json", "move off its segment");
    else std::cout << "[ info ] the case-1 witness has no move action\n";
  }
  // (d) no compute action of robot 2 (fairness, perhaps closure too).
  {
    Json d = doc;
    std::size_t removed = 0;
    for (Json& s : d.at("strategy")) {
      Json kept = Json::array();
      for (const Json& a : s.at("actions")) {
        if (a.at("kind") == "compute" && a.at("robot") == 2) ++removed;
        else kept.push_back(a);
      }
      s.at("actions") = kept;
    }
    ASSERT_GT(removed, 0u);
    expect_invalid(d, "t_fair.json", "no compute of robot 2");
  }
  // A truncated file is malformed input.
  {
    const std::string text = slurp(w), f = temp_path("t_trunc.json");
    spill(f, text.substr(0, text.size() / 2));
    const RunResult v = verify(f);
    EXPECT_EQ(v.status, 2) << show("verify " + f, v);
    EXPECT_TRUE(v.out.empty()) << v.out;
    EXPECT_FALSE(v.err.empty());
  }
}

// ---------------------------------------------------------------------------
// 15: Ctrl-C stops a long search with a partial report, exit 130 (128 + SIGINT).

TEST(SearchCli, InterruptGivesPartialReport) {
  const std::string out = temp_path("int.out"), err = temp_path("int.err");
  const std::vector<std::string> args =
      words("search --algorithm alg1 --u " + kPeriodic3 + " --robots 4 --max-states 10000000 --quiet");
  const pid_t pid = spawn(args, out, err);
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const auto t0 = Clock::now();
  const int status = wait_for(pid, 10);
  const double after = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string report = slurp(out);
  EXPECT_EQ(status, 130) << report << slurp(err);
  EXPECT_LT(after, 5.0);
  EXPECT_EQ(report.rfind("NO COUNTEREXAMPLE (incomplete", 0), 0u) << report;
  EXPECT_NE(report.find("interrupted"), std::string::npos) << report;
  EXPECT_NE(report.find("bounded evidence"), std::string::npos) << report;
}

}  // namespace
