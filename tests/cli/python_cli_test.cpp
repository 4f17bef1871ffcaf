// Rules written in Python through the ascat binary's embedded interpreter
// (which the sanitized builds check too; the module's own tests are
// examples/python's, under pytest): the same game as the built-in twin, a
// bad rule's one-line error after a partial report and without a
// certificate, and a certificate that verifies until its file changes.
#include "tests/support/subprocess.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ascat::testing {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(ASCAT_SOURCE_DIR) + "/examples/python/";

nlohmann::json json_of(const RunResult& r) { return nlohmann::json::parse(r.out); }

TEST(PythonCli, ABlindRuleSearchesTheGameOfItsBuiltInTwin) {
  const std::vector<std::string> common = {"--robots", "3", "--max-states", "1500", "--symmetry", "none", "--quiet",
                                           "--json", "--threads", "2"};
  std::vector<std::string> python = {"search", "--algorithm", "python:" + kExamples + "periodic_rule.py:PeriodicU",
                                     "--param", "u=1,0;-1/2,1;-1/2,-1"};
  std::vector<std::string> built_in = {"search", "--algorithm", "alg1", "--u", "periodic:1,0;-1/2,1;-1/2,-1"};
  python.insert(python.end(), common.begin(), common.end());
  built_in.insert(built_in.end(), common.begin(), common.end());
  const RunResult a = run_ascat(python), b = run_ascat(built_in);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const nlohmann::json ja = json_of(a), jb = json_of(b);
  for (const char* k : {"verdict", "states", "transitions", "expanded", "actions", "end_components"}) {
    EXPECT_EQ(ja[k], jb[k]) << k;
  }
}

std::string write_rule(const std::string& name, const std::string& body) {
  const std::string path = temp_path(name);
  std::ofstream(path) << "from fractions import Fraction\n"
                         "class Rule:\n"
                         "    dimension = 2\n"
                         "    vision = False\n"
                         "    multiplicity = True\n"
                         "    def distribution(self, view):\n"
                         "        if not view.others_here:\n"
                         "            return [(Fraction(1), (0, 0))]\n"
                      << body;
  return path;
}

TEST(PythonCli, ABadRuleStopsWithOneLineAfterThePartialReport) {
  const std::string rule = write_rule("bad_rule.py", "        return [(Fraction(1, 2), (0, 0)), (0.5, (1, 0))]\n");
  const std::string witness = temp_path("bad_rule_witness.json");
  fs::remove(witness);
  const RunResult r = run_ascat({"search", "--algorithm", "python:" + rule + ":Rule", "--robots", "2", "--quiet",
                                 "--witness", witness});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("on view (dimension 2, others here: yes): outcome 1's probability 0.5 is a float"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("stopped: algorithm-failed"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(witness));
  const RunResult raised = run_ascat({"search", "--algorithm", "python:" + write_rule("raising_rule.py",
                                                                                      "        return 1 / 0\n") +
                                                                 ":Rule",
                                      "--robots", "2", "--quiet", "--json"});
  EXPECT_EQ(raised.status, 2);
  EXPECT_NE(raised.err.find("raised ZeroDivisionError: division by zero"), std::string::npos) << raised.err;
  EXPECT_EQ(json_of(raised)["stop"], "algorithm-failed");
}

TEST(PythonCli, ACertificateVerifiesUntilItsFileChanges) {
  const std::string rule = write_rule("stay_rule.py", "        return [(Fraction(1), (0, 0))]\n");
  const std::string witness = temp_path("stay_rule_witness.json");
  const RunResult r = run_ascat({"search", "--algorithm", "python:" + rule + ":Rule", "--robots", "2", "--quiet",
                                 "--witness", witness});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("COUNTEREXAMPLE"), std::string::npos) << r.out;
  RunResult v = run_ascat({"verify", witness});
  EXPECT_EQ(v.status, 0) << v.out << v.err;
  EXPECT_EQ(v.out.rfind("VALID", 0), 0u) << v.out;
  std::ofstream(rule, std::ios::app) << "# edited\n";
  v = run_ascat({"verify", witness});
  EXPECT_EQ(v.status, 2) << v.out << v.err;
  EXPECT_NE(v.err.find("has changed"), std::string::npos) << v.err;
  EXPECT_EQ(lines(v.err), 1u) << v.err;
}

TEST(PythonCli, ParametersOfARuleComeWithParam) {
  const std::string rule = "python:" + kExamples + "periodic_rule.py:PeriodicU";
  // A catalogue parameter's option works when the rule declares that name
  // (u), and is refused otherwise (weights).
  RunResult r = run_ascat({"search", "--algorithm", rule, "--weights", "geometric", "--robots", "2", "--quiet"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--weights is not a parameter of algorithm"), std::string::npos) << r.err;
  r = run_ascat({"search", "--algorithm", rule, "--u", "1,0;0,1", "--robots", "2", "--max-states", "50", "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  r = run_ascat({"search", "--algorithm", rule, "--param", "k=1", "--robots", "2", "--quiet"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'k' is not a parameter"), std::string::npos) << r.err;
  r = run_ascat({"search", "--algorithm", rule, "--param", "u", "--robots", "2", "--quiet"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--param must be NAME=VALUE"), std::string::npos) << r.err;
  r = run_ascat({"search", "--algorithm", rule, "--param", "u=1,0;1,0", "--robots", "2", "--quiet"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("ValueError: the values of u must be distinct"), std::string::npos) << r.err;
  r = run_ascat({"search", "--algorithm", "python:" + kExamples + "no_such_rule.py:X", "--quiet"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
}

TEST(PythonCli, ARuleSearchResumesFromItsCheckpointWithItsParameters) {
  // --param is stored in the checkpoint, one line per pair, and the rule is
  // rebuilt from it (with the file's digest) when the search resumes.
  const std::string dir = temp_path("python-rule-checkpoint");
  fs::remove_all(dir);
  const std::vector<std::string> search = {"search", "--algorithm", "python:" + kExamples + "periodic_rule.py:PeriodicU",
                                           "--param", "u=1,0;-1/2,1;-1/2,-1", "--robots", "3", "--max-states", "20000",
                                           "--json", "--quiet", "--threads", "1"};
  const RunResult whole = run_ascat(search);
  ASSERT_EQ(whole.status, 0) << whole.err;
  std::vector<std::string> cut = search;
  for (const char* a : {"--checkpoint", "", "--time-limit", "0.05"}) cut.push_back(a);
  cut[cut.size() - 3] = dir;
  const RunResult first = run_ascat(cut);
  ASSERT_EQ(first.status, 0) << first.err;
  ASSERT_TRUE(fs::exists(dir + "/search.ckpt"));
  const RunResult resumed = run_ascat({"search", "--resume", dir, "--time-limit", "0", "--json", "--quiet"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const nlohmann::json a = json_of(whole), b = json_of(resumed);
  for (const char* k : {"verdict", "states", "transitions", "expanded", "end_components"}) EXPECT_EQ(a[k], b[k]) << k;
}

}  // namespace
}  // namespace ascat::testing
