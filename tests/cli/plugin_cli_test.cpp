// C++ plug-ins from the command line (docs/extending.md, "A C++ plug-in"):
// the example plug-in k-points (examples/plugin) searched with
// `--algorithm plugin:FILE --param k=...`, its certificate verified, and the
// refusals of bad plug-ins, malformed distributions and bad parameters (exit
// 2, one line naming the file or the parameter).
//
// Why the verdicts hold.  k-points moves a robot that is not alone to one of
// (1, 0), ..., (1, k-1) of its frame.  k = 1: the rule is deterministic, so
// the scheduler gives robots on one location the same frame and moves them
// together: they never part, a counterexample.  k = 2, two robots: the two
// points lie on two different rays from the robot, so when the second robot
// draws while sharing the first one's location, at most one of its rays holds
// the first one's path; with probability 1/2 at least it leaves along the
// other ray, after which the robots never meet again (a robot alone stays):
// they scatter with probability 1, and the complete search finds nothing.
// With three robots the third one lets the scheduler bring them together
// again, and the search finds a counterexample whose certificate verifies.
// k-points is also the built-in `table` with the same outcomes, whose search
// must explore the same game.
#include "tests/support/subprocess.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace ascat::testing;

const std::string kPlugin = ASCAT_K_POINTS;
const std::string kSearch = "search --algorithm plugin:" + kPlugin;

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

/// The value after "NAME: " on its own line of a text report ("" if none).
std::string field(const std::string& report, const std::string& name) {
  const std::size_t at = report.find("\n" + name + ": ");
  if (at == std::string::npos) return "";
  const std::size_t start = at + name.size() + 3;
  return report.substr(start, report.find('\n', start) - start);
}

/// Runs `args` and expects status 2, nothing on stdout and one line on
/// stderr containing `needle`.
void expect_bad(const std::string& args, const std::string& needle) {
  const RunResult r = run_ascat(args);
  EXPECT_EQ(r.status, 2) << show(args, r);
  EXPECT_EQ(lines(r.err), 1u) << show(args, r);
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "'\n" << show(args, r);
  EXPECT_TRUE(r.out.empty()) << show(args, r);
}

TEST(PluginCli, AlgorithmsListIsUnaffected) {
  const RunResult r = run_ascat("algorithms");
  ASSERT_EQ(r.status, 0) << show("algorithms", r);
  EXPECT_NE(r.out.find("\nalg1 "), std::string::npos) << r.out;
  // The catalogue lists no plug-in; its last line names the sources of
  // algorithms from files, the plug-ins' among them.
  const std::string catalogue = r.out.substr(0, r.out.find("\nand algorithms from files"));
  EXPECT_EQ(catalogue.find("plugin"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("k-points"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plugin:FILE"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(PluginCli, TwoPointsThreeRobotsIsACounterexampleAndItsCertificateVerifies) {
  const std::string w = temp_path("k2.json");
  const std::string cmd = kSearch + " --robots 3 --quiet --witness " + w;  // k = 2, the default
  const RunResult r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  EXPECT_EQ(first_line(r.out), "COUNTEREXAMPLE") << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // The certificate names the plug-in as spelt, with its parameters.
  const std::string doc = slurp(w);
  EXPECT_NE(doc.find("\"name\": \"plugin:" + kPlugin + "\""), std::string::npos) << doc;
  EXPECT_NE(doc.find("\"k\": \"2\""), std::string::npos) << doc;
  const RunResult v = run_ascat("verify " + w);
  EXPECT_EQ(v.status, 0) << show("verify " + w, v);
  EXPECT_EQ(first_line(v.out), "VALID") << v.out;
}

TEST(PluginCli, TwoPointsScatterTwoRobots) {
  const std::string cmd = kSearch + " --robots 2 --quiet";
  const RunResult r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  EXPECT_EQ(first_line(r.out), "NO COUNTEREXAMPLE (complete)") << r.out;
}

TEST(PluginCli, OnePointIsACounterexample) {
  const std::string cmd = kSearch + " --param k=1 --robots 3 --quiet";
  const RunResult r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  EXPECT_EQ(first_line(r.out), "COUNTEREXAMPLE") << r.out;
}

TEST(PluginCli, TheSameGameAsTheTable) {
  const std::string plugin = kSearch + " --robots 3 --quiet";
  const std::string table = "search --algorithm table --outcomes 1/2:1,0;1/2:1,1 --robots 3 --quiet";
  const RunResult p = run_ascat(plugin), t = run_ascat(table);
  ASSERT_EQ(p.status, 0) << show(plugin, p);
  ASSERT_EQ(t.status, 0) << show(table, t);
  EXPECT_EQ(first_line(p.out), first_line(t.out));
  ASSERT_NE(field(t.out, "states"), "") << t.out;
  EXPECT_EQ(field(p.out, "states"), field(t.out, "states")) << p.out << t.out;
}

TEST(PluginCli, BadPluginsAreRefused) {
  const std::string missing = temp_path("missing.so");
  expect_bad("search --algorithm plugin:" + missing + " --robots 2", "plugin:" + missing + ": cannot open");
  const std::string text = temp_path("text.so");
  std::ofstream(text) << "not a shared library\n";
  expect_bad("search --algorithm plugin:" + text + " --robots 2", "plugin:" + text + ": cannot open: ");
  expect_bad(std::string("search --algorithm plugin:") + ASCAT_NOT_A_PLUGIN + " --robots 2", "not an ascat plug-in");
  expect_bad(std::string("search --algorithm plugin:") + ASCAT_OTHER_VERSION + " --robots 2",
             "built against interface version " + std::to_string(ASCAT_PLUGIN_VERSION + 1) + ", this ascat has " +
                 std::to_string(ASCAT_PLUGIN_VERSION) + ": rebuild it against this ascat's headers");
  expect_bad(std::string("search --algorithm plugin:") + ASCAT_OTHER_ABI + " --robots 2", "built with ABI 'c++ abi 0'");
  // Another version that needs a function this ascat lacks: the version,
  // not the missing symbol, says what to do.
  expect_bad(std::string("search --algorithm plugin:") + ASCAT_MISSING_SYMBOL + " --robots 2",
             "built against interface version " + std::to_string(ASCAT_PLUGIN_VERSION + 1));
  // Every command resolves the name alike.
  expect_bad(std::string("simulate --algorithm plugin:") + ASCAT_OTHER_VERSION, "rebuild it against this ascat's headers");
}

TEST(PluginCli, AMalformedDistributionStopsTheSearch) {
  // The loader checks what a plug-in answers: the run stops with exit
  // status 2 and the message names the plug-in, the view and the fault.
  const std::string file = ASCAT_HALF_MASS;
  for (const std::string command : {"search", "simulate"}) {
    const std::string cmd = command + " --algorithm plugin:" + file + " --robots 2";
    const RunResult r = run_ascat(cmd);
    EXPECT_EQ(r.status, 2) << show(cmd, r);
    const std::size_t at = r.err.find("plugin:" + file + ": for the view (dimension 2, others here: yes");
    ASSERT_NE(at, std::string::npos) << show(cmd, r);
    EXPECT_NE(r.err.find("): alternative 1: probabilities and residual sum to 1/2, not 1", at), std::string::npos)
        << show(cmd, r);
  }
}

TEST(PluginCli, BadParametersAreRefused) {
  expect_bad(kSearch + " --param j=2 --robots 2", "'j' is not a parameter of algorithm 'plugin:");
  expect_bad(kSearch + " --param k=0 --robots 2", "k must be an integer from 1 to 64");
  // Its parameter is not an option of the command line.
  expect_bad(kSearch + " --k 2 --robots 2", "--k");
}

}  // namespace
