// Golden tests of bad command lines: each runs the binary as a user would,
// and checks exit status 2, exactly one line on stderr naming the option or
// the input at fault, and that no output file (nor a temporary one) was left
// behind.  Every search here stops before exploring, or is tiny.
//
// The binary is run with fork/exec and an argument vector (no shell), so
// arguments need no quoting.
#include <gtest/gtest.h>

#include "tests/support/subprocess.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

using namespace ascat::testing;

/// A fresh directory per test: `io/` receives the outputs and must stay
/// empty after a rejected command; the captured streams live beside it.
class BadInput : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) / ("ascat_bad_input_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "io");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  /// A path inside the output directory.
  std::string io(const std::string& name) const { return (root_ / "io" / name).string(); }
  /// A path outside it (inputs).
  std::string in(const std::string& name) const { return (root_ / name).string(); }

  std::vector<std::string> io_listing() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(root_ / "io")) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

  // The captured streams go to temp_dir(), outside io/.
  RunResult run(const std::vector<std::string>& args, const RunOptions& limits = {}) { return run_ascat(args, limits); }
  RunResult run(const std::string& args, const RunOptions& limits = {}) { return run_ascat(args, limits); }

  /// The promise for bad input: status 2, one stderr line containing
  /// `needle` (the option or input at fault), nothing on stdout, and no file
  /// in the output directory.
  void expect_bad(const std::vector<std::string>& args, const std::string& needle, RunOptions limits = {}) {
    std::string cmd;
    for (const std::string& a : args) cmd += " " + a;
    const RunResult r = run(args, limits);
    EXPECT_EQ(r.status, 2) << "ascat" << cmd << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << "ascat" << cmd << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "ascat" << cmd << "\nexpected '" << needle << "' in: " << r.err;
    EXPECT_TRUE(r.out.empty()) << "ascat" << cmd << "\nstdout: " << r.out;
    EXPECT_TRUE(io_listing().empty()) << "ascat" << cmd << " left " << io_listing().size() << " files";
    fs::remove_all(root_ / "io");
    fs::create_directories(root_ / "io");
  }
  void expect_bad(const std::string& args, const std::string& needle, RunOptions limits = {}) {
    expect_bad(words(args), needle, limits);
  }

  /// simulate with both outputs pointed at the output directory.
  std::string simulate(const std::string& args) const {
    return "simulate " + args + " --quiet --csv " + io("runs.csv") + " --trace " + io("trace.jsonl");
  }
  std::string search(const std::string& args) const {
    return "search --algorithm alg1 --u alternating " + args + " --quiet --witness " + io("w.json");
  }

  fs::path root_;
};

// ---------------------------------------------------------------------------
// Unsigned options: Boost reads "-3" into an unsigned type by wrapping it.

TEST_F(BadInput, NegativeUnsignedOptionsAreRejected) {
  for (const char* opt : {"--runs", "--max-steps", "--seed", "--max-outcomes"}) {
    expect_bad(simulate(std::string(opt) + "=-3"), std::string(opt) + " must be a non-negative integer, not '-3'");
  }
  for (const char* opt : {"--max-states", "--max-depth", "--max-coord-bits", "--memory-limit", "--seed",
                          "--max-outcomes"}) {
    expect_bad(search("--robots 3 " + std::string(opt) + "=-1"), std::string(opt) + " must be a non-negative integer");
  }
  // The separate-word spelling is refused too (Boost takes it for an option).
  expect_bad(simulate("--runs -3"), "-3");
  expect_bad(simulate("--runs=+3"), "--runs must be a non-negative integer, not '+3'");
  expect_bad(simulate("--runs=3x"), "--runs");
}

TEST_F(BadInput, HugeUnsignedOptionsAreRejected) {
  expect_bad(simulate("--runs=99999999999999999999999"), "--runs is too large");
  expect_bad(simulate("--max-outcomes=1000000"), "--max-outcomes must be between 1 and 10000, not 1000000");
  expect_bad(simulate("--max-outcomes=0"), "--max-outcomes must be between 1 and");
  // The seeds of the runs would wrap around past 2^64 - 1.
  expect_bad(simulate("--seed=18446744073709551615 --runs=2"), "--runs 2 from --seed 18446744073709551615");
  // MiB shifted into bytes would wrap to a tiny limit.
  expect_bad(search("--robots 3 --memory-limit=18446744073709551615"), "--memory-limit must be between 0 and");
  expect_bad(search("--robots 3 --max-states=99999999999"), "--max-states");
}

// ---------------------------------------------------------------------------
// Silently accepted input.

TEST_F(BadInput, BoostMessagesQuoteTheInputReadably) {
  // Boost.Program_options quotes the rejected text in full: a control
  // character of a --config value (found by fuzz_config) and a 5 000-byte
  // option name must reach stderr as one short printable line.
  spill(in("del.ini"), std::string("robots=99999999min-move\x7f" "2000\n"));
  const std::string long_option = "--" + std::string(5000, 'a');
  for (const std::string& cmd : {"search --config " + in("del.ini"), "search " + long_option}) {
    expect_bad(cmd, cmd.size() < 1000 ? "for option 'robots' is invalid" : "unrecognised option '--aaaa");
    const RunResult r = run(cmd);
    EXPECT_LT(r.err.size(), 600u) << r.err;
    EXPECT_EQ(std::count_if(r.err.begin(), r.err.end(), [](char c) { return c == '\x7f' || (c > 0 && c < 0x20 && c != '\n'); }), 0)
        << r.err;
  }
}

TEST_F(BadInput, BoostPlaceholdersInTheInputDoNotHang) {
  // Boost fills its message by replacing placeholders until none is left:
  // a value or a name holding one looped for ever (found by fuzz_config).
  expect_bad("search --robots=1%value%", "for option '--robots' is invalid");
  spill(in("value.ini"), "robots=9%value%\n");
  expect_bad("search --config " + in("value.ini"), "the argument ('9?value?') for option 'robots' is invalid");
  expect_bad("search --x%canonical_option%", "unrecognised option '--x?canonical_option?'");
  expect_bad("search --x%original_token%", "unrecognised option '--x?original_token?'");
}

TEST_F(BadInput, StrayOperandsAreRejected) {
  expect_bad(search("--robots 3 junk"), "unexpected argument 'junk' (ascat search takes no operands");
  expect_bad(simulate("junk"), "unexpected argument 'junk' (ascat simulate takes no operands");
  expect_bad("algorithms junk", "unexpected argument 'junk'");
  const std::string w = in("w.json");
  spill(w, "{}");
  expect_bad(std::vector<std::string>{"verify", w, "extra"}, "unexpected argument 'extra' (ascat verify takes one operand");
}

TEST_F(BadInput, ConfigMustBeARegularIniFile) {
  const std::string dir = in("conf.d");
  fs::create_directories(dir);
  expect_bad(simulate("--config " + dir), "--config file '" + dir + "': is a directory");
  // A start file given as --config: Boost reads its one bracketed line as
  // a section and would change nothing.
  const std::string array = in("start.json");
  spill(array, R"([{"l":"0,0","d":"0,0"},{"l":"1,0","d":"1,0"}])");
  expect_bad(simulate("--config " + array), "--config file '" + array + "': line 1");
  const std::string object = in("opts.json");
  spill(object, "{\n  \"robots\": 4\n}\n");
  expect_bad(simulate("--config " + object), "is not 'key = value', '[section]' or a comment");
  const std::string binary = in("bin.ini");
  spill(binary, "robots = 4\n\x7f" "ELF\x01\x02=\x03\n");
  expect_bad(simulate("--config " + binary), "line 2");
  // A FIFO without a writer: refused at once, without blocking.
  const std::string fifo = in("fifo.ini");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_bad(simulate("--config " + fifo), "--config file '" + fifo + "': is not a regular file");
  expect_bad(simulate("--config " + in("missing.ini")), "cannot be read: No such file or directory");
}

TEST_F(BadInput, ConfigValuesAreCheckedLikeTheCommandLine) {
  const std::string ini = in("opts.ini");
  spill(ini, "# comment\n\nruns = -3\n");
  expect_bad(simulate("--config " + ini), "--runs must be a non-negative integer, not '-3' (in --config file '" + ini);
  spill(ini, "robotz = 4\n");
  expect_bad(simulate("--config " + ini), "--config file '" + ini + "': ");
  // The positive control: comments, blank lines and spaces are INI.
  spill(ini, "# five runs\n\nruns = 5   # trailing comment\n  seed=2\n");
  const RunResult r = run("simulate --quiet --config " + ini);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("seeds: 2..6\n"), std::string::npos) << r.out;
}

TEST_F(BadInput, TimeLimitMustBeAFiniteNonNegativeNumber) {
  for (const char* v : {"nan", "inf", "-inf", "infinity", "1e999"}) {
    expect_bad(search("--robots 3 --time-limit=" + std::string(v)), "--time-limit must be a finite number, not '" +
                                                                        std::string(v) + "'");
  }
  expect_bad(search("--robots 3 --time-limit=-1"), "--time-limit must be >= 0, not '-1'");
  expect_bad(search("--robots 3 --time-limit=soon"), "--time-limit");
}

TEST_F(BadInput, OneFileForTwoOptionsIsRejected) {
  const std::string f = io("same.out");
  expect_bad("simulate --quiet --csv " + f + " --trace " + f, "--csv and --trace name the same file '" + f + "'");
  expect_bad("simulate --quiet --csv " + f + " --trace " + (root_ / "io" / "." / "same.out").string(),
             "name the same file");
}

// ---------------------------------------------------------------------------
// Output paths are checked before the work; all outputs or none.

TEST_F(BadInput, SimulateChecksEveryOutputBeforeTheRuns) {
  // The report would be printed and runs.csv written before the trace
  // failed; now nothing is printed and nothing is written.
  expect_bad("simulate --quiet --runs 3 --csv " + io("runs.csv") + " --trace /nonexistent-ascat/t.jsonl",
             "cannot write --trace file '/nonexistent-ascat/t.jsonl': No such file or directory");
  expect_bad("simulate --quiet --trace " + io("t.jsonl") + " --csv " + (root_ / "io").string(),
             "cannot write --csv file '" + (root_ / "io").string() + "': is a directory");
  const std::string fifo = in("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_bad("simulate --quiet --csv " + io("runs.csv") + " --trace " + fifo, "--trace file '" + fifo +
                                                                                   "': is not a regular file");
  // The positive control: both written, and nothing else.
  const RunResult r = run("simulate --quiet --runs 3 --csv " + io("runs.csv") + " --trace " + io("t.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(io_listing(), (std::vector<std::string>{"runs.csv", "t.jsonl"}));
}

TEST_F(BadInput, SearchChecksTheCertificatePathBeforeSearching) {
  expect_bad("search --algorithm alg1 --u alternating --robots 3 --quiet --witness /nonexistent-ascat/w.json",
             "cannot write --witness file '/nonexistent-ascat/w.json': No such file or directory");
  expect_bad("search --algorithm alg1 --u alternating --robots 3 --quiet --witness " + (root_ / "io").string(),
             "is a directory");
  // The positive control: the same search writes its certificate.
  const RunResult r = run(search("--robots 3"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("COUNTEREXAMPLE\n", 0), 0u) << r.out;
  EXPECT_EQ(io_listing(), std::vector<std::string>{"w.json"});
}

// ---------------------------------------------------------------------------
// Messages name the option at fault.

TEST_F(BadInput, OutcomesErrorsNameTheOption) {
  for (const char* bad : {"1/2:0,0;1/2", "x:0,0", "1/2:0;1/2:1,0", "1/2:0,0;1/2:1,y", "0:0,0;1:1,0", "1/2:0,0"}) {
    expect_bad(std::vector<std::string>{"search", "--algorithm", "table", "--outcomes", bad, "--multiplicity",
                                        "none", "--start", "line", "--robots", "2", "--quiet"},
               "ascat search: error: --outcomes: ");
  }
}

TEST_F(BadInput, ParameterTheAlgorithmDoesNotTakeIsRejected) {
  expect_bad("search --algorithm alg2 --u alternating --robots 3 --quiet --witness " + io("w.json"),
             "--u is not a parameter of algorithm 'alg2' (it takes none");
  expect_bad(simulate("--algorithm dp09 --outcomes 1:0,0"),
             "--outcomes is not a parameter of algorithm 'dp09' (it takes --candidates");
}

TEST_F(BadInput, OversizedStackIsBlamedOnStartBeforeAnyRobotIsBuilt) {
  // Ten stacks of 999999 robots would take gigabytes if they were built
  // before being counted.  Under a 1 GiB address space such a build ends in
  // an out-of-memory failure (exit 1), not exit 2; sanitizer builds reserve
  // more address space than that, so they run without the limit.
  RunOptions limits;
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  limits.address_space = std::size_t{1} << 30;
#endif
  std::string stacks = "stacks:999999";
  for (int i = 0; i < 9; ++i) stacks += ",999999";
  for (const std::string& cmd : {simulate("--start " + stacks), simulate("--robots 5 --start " + stacks),
                                 search("--start " + stacks)}) {
    expect_bad(cmd, "--start " + stacks.substr(0, 20), limits);
    const RunResult r = run(cmd, limits);
    EXPECT_NE(r.err.find("more than 1000 robots"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("--robots"), std::string::npos) << r.err;
  }
}

TEST_F(BadInput, StartFileMustBeARegularFile) {
  const std::string dir = in("starts/");
  fs::create_directories(dir);
  expect_bad(simulate("--start " + dir), "--start file '" + dir + "': is a directory");
  const std::string fifo = in("start.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_bad(simulate("--start " + fifo), "--start file '" + fifo + "': is not a regular file");
  expect_bad(search("--start " + fifo), "is not a regular file");
}

}  // namespace
