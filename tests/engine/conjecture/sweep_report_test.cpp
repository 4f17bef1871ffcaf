// The outputs of a sweep from its records: counts per class, the table of
// disagreements with their files, the distribution of the smallest failing
// number of robots, CSV quoting, and the partial label.
#include "engine/conjecture/sweep_report.hpp"

#include <gtest/gtest.h>

namespace ascat {
namespace {

Json record(std::size_t id, const std::string& u, const std::string& cls, bool trap, Json failing,
            const std::string& proof = "search") {
  Json searches = Json::array();
  const int last = failing.is_null() ? 3 : failing.get<int>();
  for (int n = 2; n <= last; ++n) {
    const bool cx = !failing.is_null() && n == last;
    searches.push_back({{"robots", n}, {"verdict", cx ? "counterexample" : "none-incomplete"}, {"states", 100 * n},
                        {"complete", cx}, {"command", "ascat search ..."}});
  }
  Json t = {{"found", trap}, {"max_size", 6}, {"points", trap ? Json::array({"0,0", "1,0", "1,1", "0,1"}) : Json::array()},
            {"frames", Json::array()}, {"sizes_searched", {3, 4}}, {"proof", proof}};
  Json r = {{"id", id}, {"source", "file:" + std::to_string(id + 1)}, {"u", u}, {"values", 2}, {"class", cls},
            {"smallest_failing_robots", failing}, {"trap_set", t}, {"searches", searches}};
  if (!failing.is_null()) {
    r["certificate_check"] = "VALID";
    if (cls == "counterexample-only") r["certificate"] = Json{{"format", "ascat-witness/1"}};
  }
  return r;
}

SweepDefinition definition(std::size_t n) {
  SweepDefinition d;
  for (std::size_t i = 0; i < n; ++i) d.sequences.push_back({"periodic:1,0;0," + std::to_string(i + 1), "file"});
  d.bounds.robots = 3;
  d.inputs = "--family f.txt";
  return d;
}

std::map<std::size_t, Json> records() {
  return {{0, record(0, "periodic:1,0;0,1", "both", true, 3)},
          {1, record(1, "periodic:1,0;0,2", "neither", false, nullptr)},
          {2, record(2, "periodic:1,0;-1,0", "counterexample-only", false, 3, "half-plane")},
          {3, record(3, "periodic:1,0;0,4", "trap-set-only", true, nullptr)}};
}

std::string file(const std::vector<SweepFile>& files, const std::string& name) {
  for (const SweepFile& f : files) {
    if (f.name == name) return f.text;
  }
  return "(missing " + name + ")";
}

TEST(SweepReport, TheSummaryCountsAndLinksTheDisagreements) {
  const auto files = sweep_reports(definition(4), records(), {{2, "VALID"}});
  const std::string s = file(files, "summary.md");
  EXPECT_EQ(s.find("Partial"), std::string::npos);
  EXPECT_NE(s.find("| both | a trap set and a counterexample: agrees with the conjecture | 1 |"), std::string::npos) << s;
  EXPECT_NE(s.find("| trap-set-only |"), std::string::npos);
  EXPECT_NE(s.find("[certificate](disagreements/000002/certificate.json)"), std::string::npos) << s;
  EXPECT_NE(s.find("[trap set](disagreements/000003/trap-set.json)"), std::string::npos) << s;
  EXPECT_NE(s.find("| none of any size | 3 |"), std::string::npos) << s;
  EXPECT_NE(s.find("1 counterexample-only sequences have no trap set of any size"), std::string::npos) << s;
  // values 2: 4 sequences, 2 with a trap set, n = 2: 0, n = 3: 2, trap start: 0, none: 2.
  EXPECT_NE(s.find("| 2 | 4 | 2 | 0 | 2 | 0 | 2 |"), std::string::npos) << s;
  EXPECT_EQ(s.find("| 0 | `"), std::string::npos);  // the sequence of class both is no disagreement
}

TEST(SweepReport, ACounterexampleFromTheTrapStartHasItsColumn) {
  auto rs = records();
  Json r = record(4, "periodic:1,0;0,1;1,1", "both", true, 5);
  Json searches = Json::array();
  for (int n = 2; n <= 3; ++n) {
    searches.push_back({{"start", "together"}, {"robots", n}, {"verdict", "none-incomplete"}, {"states", 10},
                        {"complete", false}, {"command", "..."}});
  }
  searches.push_back({{"start", "trap-set"}, {"robots", 5}, {"verdict", "counterexample"}, {"states", 10},
                      {"complete", false}, {"command", "..."}});
  r["searches"] = searches;
  rs[4] = r;
  const std::string s = file(sweep_reports(definition(5), rs, {}), "summary.md");
  // values 2: 5 sequences, 3 with a trap set, n = 2: 0, n = 3: 2, trap start: 1, none: 2.
  EXPECT_NE(s.find("| 2 | 5 | 3 | 0 | 2 | 1 | 2 |"), std::string::npos) << s;
  EXPECT_NE(s.find("with 1 at n = 5"), std::string::npos) << s;
  const std::string csv = file(sweep_reports(definition(5), rs, {}), "results.csv");
  EXPECT_NE(csv.find("5@trap-set:counterexample:10"), std::string::npos) << csv;
}

TEST(SweepReport, ResultsAreOneLinePerSequenceWithoutCertificates) {
  const auto files = sweep_reports(definition(4), records(), {});
  const std::string jsonl = file(files, "results.jsonl"), csv = file(files, "results.csv");
  std::istringstream in(jsonl);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    const Json j = Json::parse(line);
    EXPECT_FALSE(j.contains("certificate"));
    EXPECT_EQ(j.contains("files"), j["class"] == "counterexample-only" || j["class"] == "trap-set-only");
  }
  EXPECT_EQ(n, 4u);
  EXPECT_NE(csv.find("2,file:3,\"periodic:1,0;-1,0\",2,counterexample-only,none of any size,,3,"
                     "\"2:none-incomplete:200;3:counterexample:300\",no,VALID\n"),
            std::string::npos)
      << csv;
  EXPECT_EQ(csv.substr(0, 3), "id,");
}

TEST(SweepReport, DisagreementsKeepTheirEvidence) {
  const auto files = disagreement_files(records());
  ASSERT_EQ(files.size(), 4u);  // 2: trap set + certificate; 3: trap set + its start
  EXPECT_EQ(files[0].name, "disagreements/000002/trap-set.json");
  EXPECT_EQ(files[1].name, "disagreements/000002/certificate.json");
  EXPECT_EQ(files[2].name, "disagreements/000003/trap-set.json");
  EXPECT_EQ(files[3].name, "disagreements/000003/trap-start.json");
  EXPECT_EQ(Json::parse(files[3].text).size(), 5u);  // 4 points, the first twice
  EXPECT_EQ(Json::parse(files[1].text)["format"], "ascat-witness/1");
  EXPECT_EQ(Json::parse(files[0].text)["u"], "periodic:1,0;-1,0");
}

TEST(SweepReport, AnInterruptedSweepSaysSoAndReportsAreDeterministic) {
  auto part = records();
  part.erase(3);
  const auto a = sweep_reports(definition(4), part, {}), b = sweep_reports(definition(4), part, {});
  EXPECT_NE(file(a, "summary.md").find("**Partial: 3 of 4 sequences are done**"), std::string::npos);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].text, b[i].text) << a[i].name;
}

}  // namespace
}  // namespace ascat
