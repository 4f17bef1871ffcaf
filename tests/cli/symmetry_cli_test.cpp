// `ascat search --symmetry none|robots` on the must-show cases of
// docs/explorer.md ("What the must-show cases give"; the 2M- and 20M-state
// rows left out): the verdicts agree, the quotient by the robots'
// permutations has no more states (unless the search stops at the
// counterexample it finds), and every certificate written from
// the quotient, lifted back to labelled robots, is VALID for `ascat verify`.
// Where the symmetry is unsound (path questions, --active, exports) an
// explicit --symmetry robots is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace ascat::testing;

const std::string kPeriodic3 = "periodic:1,0;-1/2,1;-1/2,-1";

struct Case {
  std::string name, args;
  std::string verdict;  // the table's verdict
};

const std::vector<Case> kCases{
    {"alternating-3", "--algorithm alg1 --u alternating --robots 3", "counterexample"},
    {"alternating-2", "--algorithm alg1 --u alternating --robots 2", "none-complete"},
    {"periodic-line-2", "--algorithm alg1 --u periodic:1,0;2,0 --robots 2", "counterexample"},
    {"table-line", "--algorithm table --outcomes 1/2:0,0;1/2:1,0 --multiplicity none --start line --robots 2",
     "counterexample"},
    {"periodic3-2", "--algorithm alg1 --u " + kPeriodic3 + " --robots 2", "none-complete"},
    {"periodic3-3", "--algorithm alg1 --u " + kPeriodic3 + " --robots 3 --max-states 200000", "none-incomplete"},
    {"alg2-2", "--algorithm alg2 --robots 2", "none-complete"},
    {"alg3-2", "--algorithm alg3 --robots 2", "none-complete"},
    {"alg2-3", "--algorithm alg2 --robots 3 --max-states 100000", "none-incomplete"},
};

Json run_json(const std::string& args) {
  const std::string cmd = "search " + args + " --json --quiet";
  const RunResult r = run_ascat(cmd);
  EXPECT_EQ(r.status, 0) << show(cmd, r);
  try {
    return Json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << show(cmd, r);
    return Json::object();
  }
}

TEST(SymmetryCli, MustShowCasesAgreeAndLiftedCertificatesVerify) {
  for (const Case& c : kCases) {
    const std::string w_none = temp_path("sym-none-" + c.name + ".json");
    const std::string w_sym = temp_path("sym-robots-" + c.name + ".json");
    const Json none = run_json(c.args + " --symmetry none --witness " + w_none);
    const Json sym = run_json(c.args + " --symmetry robots --witness " + w_sym);
    // The default for the scatter question is the symmetry.
    const Json dflt = run_json(c.args);
    EXPECT_EQ(none.value("symmetry", ""), "none") << c.name;
    EXPECT_EQ(sym.value("symmetry", ""), "robots") << c.name;
    EXPECT_EQ(dflt.value("symmetry", ""), "robots") << c.name;
    EXPECT_EQ(none.value("verdict", ""), c.verdict) << c.name;
    EXPECT_EQ(sym.value("verdict", ""), c.verdict) << c.name;
    EXPECT_EQ(dflt.value("states", 0), sym.value("states", 0)) << c.name;
    // A counterexample stops the search at the first probe that finds one
    // (after 1024, 2048, ... expanded states), which may come later in the
    // quotient's breadth-first order: only the other searches compare.
    if (c.verdict != "counterexample") EXPECT_LE(sym.value("states", 0), none.value("states", 0)) << c.name;
    if (c.verdict == "counterexample") {
      for (const std::string& w : {w_none, w_sym}) {
        ASSERT_TRUE(fs::exists(w)) << c.name << " " << w;
        const RunResult v = run_ascat(std::vector<std::string>{"verify", w});
        EXPECT_EQ(v.status, 0) << c.name << "\n" << show("verify " + w, v);
        EXPECT_EQ(v.out, "VALID\n") << c.name << " " << w;
      }
      const Json doc = Json::parse(slurp(w_sym));
      EXPECT_EQ(doc.at("format"), "ascat-witness/1");
      EXPECT_EQ(doc.at("stats").value("robot_symmetry", false), true) << c.name;
    } else {
      EXPECT_FALSE(fs::exists(w_none)) << c.name;
      EXPECT_FALSE(fs::exists(w_sym)) << c.name;
    }
  }
}

TEST(SymmetryCli, CompleteGamesShrink) {
  // 2 robots: the quotient by the swap holds fewer states, never more than
  // half as many again (an orbit has at most 2 labelled states).
  for (const std::string args : {"--algorithm alg1 --u alternating --robots 2", "--algorithm alg2 --robots 2"}) {
    const Json none = run_json(args + " --symmetry none");
    const Json sym = run_json(args + " --symmetry robots");
    EXPECT_LT(sym.value("states", 0), none.value("states", 0)) << args;
    EXPECT_GE(2 * sym.value("states", 0), none.value("states", 0)) << args;
  }
}

TEST(SymmetryCli, SymmetryIsRefusedWhereItIsUnsound) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--algorithm dp09 --start stacks:2,3 --question new-multiplicity --active 0,2", "new-multiplicity"},
      {"--algorithm dp09 --start stacks:2,3 --question new-multiplicity", "new-multiplicity"},
      {"--u " + kPeriodic3 + " --start line --robots 3 --question safe-zone", "safe-zone"},
      {"--u alternating --robots 2 --export-drn " + temp_path("sym.drn"), "exports"},
  };
  for (const auto& [args, word] : cases) {
    const std::string cmd = "search " + args + " --symmetry robots --quiet";
    const RunResult r = run_ascat(cmd);
    EXPECT_EQ(r.status, 2) << show(cmd, r);
    EXPECT_EQ(r.err.rfind("ascat search: error: --symmetry robots: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(word), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const RunResult bad = run_ascat("search --u alternating --robots 2 --symmetry labels --quiet");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--symmetry"), std::string::npos) << bad.err;
}

TEST(SymmetryCli, ReportSaysWhetherSymmetryWasUsed) {
  const RunResult sym = run_ascat("search --u alternating --robots 2 --quiet");
  ASSERT_EQ(sym.status, 0) << sym.err;
  EXPECT_NE(sym.out.find("\nsymmetry: robots (states modulo the robots' permutations too)\n"), std::string::npos)
      << sym.out;
  const RunResult none = run_ascat("search --u alternating --robots 2 --symmetry none --quiet");
  EXPECT_NE(none.out.find("\nsymmetry: none\n"), std::string::npos) << none.out;
  // Path questions never use it.
  const RunResult path = run_ascat("search --u " + kPeriodic3 + " --start line --robots 2 --question safe-zone --quiet");
  EXPECT_NE(path.out.find("\nsymmetry: none\n"), std::string::npos) << path.out;
}

}  // namespace
