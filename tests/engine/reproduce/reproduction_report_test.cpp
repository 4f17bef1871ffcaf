#include "engine/reproduce/reproduction_report.hpp"

#include <gtest/gtest.h>

namespace ascat {
namespace {

/// A cell of the given entry whose evidence is one group of `kind` with one
/// job per output.
CellPlan plan_of(PaperEntry entry, EvidenceKind kind, std::size_t jobs) {
  CellPlan p;
  p.cell.paper = entry;
  p.cell.theorem = entry == PaperEntry::open ? "" : "Theorem 8";
  EvidencePlan e;
  e.kind = kind;
  e.title = "test";
  for (std::size_t i = 0; i < jobs; ++i) {
    Job j;
    j.name = "job-" + std::to_string(i);
    j.algorithm = "table " + std::to_string(i);
    j.witness = "cells/x/job-" + std::to_string(i) + ".json";
    j.args = {"search", "--algorithm", "table", "--robots", "3", "--start", "together", "--max-states", "100"};
    e.jobs.push_back(j);
  }
  p.evidence.push_back(e);
  return p;
}

JobOutcome search_output(const std::string& verdict, bool verified = true) {
  JobOutcome o;
  o.ran = true;
  o.out = R"({"verdict":")" + verdict + R"(","complete":false,"states":12,"unexplored":3,"truncated_computes":0})";
  if (verdict == "counterexample") {
    o.verified_run = true;
    o.verify_status = verified ? 0 : 1;
    o.verify_out = verified ? "VALID\n" : "INVALID: step 3\n";
  }
  return o;
}

JobOutcome simulation_output(int scattered, int runs) {
  JobOutcome o;
  o.ran = true;
  o.out = R"({"runs":)" + std::to_string(runs) + R"(,"max_steps":100,"scattered":)" + std::to_string(scattered) +
          R"(,"mean_rounds":1.5,"mean_coins":2.0,"mean_steps":7.0})";
  return o;
}

TEST(CellReport, AnOkCellIsOkWhenNothingRefutesIt) {
  CellPlan p = plan_of(PaperEntry::ok, EvidenceKind::paper_algorithm, 1);
  EvidencePlan sims = plan_of(PaperEntry::ok, EvidenceKind::paper_simulation, 1).evidence[0];
  sims.jobs[0].args = {"simulate", "--scheduler", "fsync", "--robots", "3"};
  p.evidence.push_back(sims);
  const Json c = cell_report(p, {{search_output("none-incomplete")}, {simulation_output(20, 20)}});
  EXPECT_EQ(c["paper"], "OK");
  EXPECT_EQ(c["tool"], "OK");
  EXPECT_EQ(c["evidence"][0]["kind"], "search");
  EXPECT_EQ(c["evidence"][0]["max_states"], 100);
  EXPECT_EQ(c["evidence"][1]["kind"], "simulation");
}

TEST(CellReport, AnOkCellWithAnUnscatteredRunIsOpen) {
  CellPlan p = plan_of(PaperEntry::ok, EvidenceKind::paper_algorithm, 1);
  EvidencePlan sims = plan_of(PaperEntry::ok, EvidenceKind::paper_simulation, 1).evidence[0];
  sims.jobs[0].args = {"simulate", "--scheduler", "fsync", "--robots", "3"};
  p.evidence.push_back(sims);
  EXPECT_EQ(cell_report(p, {{search_output("none-incomplete")}, {simulation_output(19, 20)}})["tool"], "open");
}

TEST(CellReport, ACertificateAgainstThePapersAlgorithmMakesAnOkCellKo) {
  const CellPlan p = plan_of(PaperEntry::ok, EvidenceKind::paper_algorithm, 1);
  const Json c = cell_report(p, {{search_output("counterexample")}});
  EXPECT_EQ(c["tool"], "KO");
  EXPECT_EQ(c["evidence"][0]["kind"], "certificate");
  EXPECT_EQ(c["evidence"][0]["certificate"]["file"], "cells/x/job-0.json");
  EXPECT_TRUE(c["evidence"][0]["certificate"]["verified"].get<bool>());
}

TEST(CellReport, AKoCellNeedsEveryCandidateDefeated) {
  const CellPlan p = plan_of(PaperEntry::ko, EvidenceKind::family, 2);
  const Json all = cell_report(p, {{search_output("counterexample"), search_output("counterexample")}});
  EXPECT_EQ(all["tool"], "KO");
  EXPECT_EQ(all["evidence"][0]["defeated"], 2);
  EXPECT_EQ(all["evidence"][0]["verified"], 2);
  // Two certificates and the log are the cell's files.
  EXPECT_EQ(all["files"].size(), 3u);
  const Json one = cell_report(p, {{search_output("counterexample"), search_output("none-complete")}});
  EXPECT_EQ(one["tool"], "open");
  EXPECT_EQ(one["evidence"][0]["defeated"], 1);
}

TEST(CellReport, AMemberIsReportedByItsLastAttempt) {
  CellPlan p = plan_of(PaperEntry::ko, EvidenceKind::family, 1);
  Job three = p.evidence[0].jobs[0];
  three.name = "job-0-3";
  three.witness = "cells/x/job-0-3.json";
  three.args[4] = "3";
  p.evidence[0].jobs[0].if_none.push_back(three);
  JobOutcome o = search_output("counterexample");
  o.attempt = 1;
  const Json c = cell_report(p, {{o}});
  EXPECT_EQ(c["tool"], "KO");
  const Json& m = c["evidence"][0]["members"][0];
  EXPECT_EQ(m["robots"], 3);
  EXPECT_EQ(m["certificate"]["file"], "cells/x/job-0-3.json");
}

TEST(CellReport, ACertificateThatDoesNotVerifyIsAnError) {
  const CellPlan p = plan_of(PaperEntry::ko, EvidenceKind::family, 1);
  const Json c = cell_report(p, {{search_output("counterexample", false)}});
  EXPECT_EQ(c["tool"], "open");
  EXPECT_EQ(c["evidence"][0]["errors"], 1);
  EXPECT_EQ(c["evidence"][0]["members"][0]["kind"], "error");
}

TEST(CellReport, ATheoremFigureDefeatsTheCandidateItRanAgainst) {
  CellPlan p = plan_of(PaperEntry::ko, EvidenceKind::family, 1);
  EvidencePlan t;
  t.kind = EvidenceKind::theorem_scheduler;
  Job j;
  j.algorithm = "table 0";  // the family member above
  j.args = {"simulate", "--scheduler", "overshoot-routine", "--robots", "3"};
  t.jobs.push_back(j);
  p.evidence.push_back(t);
  JobOutcome sim;
  sim.ran = true;
  sim.out = R"({"runs":100,"max_steps":500,"not_scattered":55,"not_scattered_fraction":{"value":0.55,"ci95":[0.45,0.64]},"figures":{}})";
  const Json c = cell_report(p, {{search_output("none-incomplete")}, {sim}});
  EXPECT_EQ(c["tool"], "KO");
  EXPECT_TRUE(c["evidence"][1]["supports"].get<bool>());
  sim.out = R"({"runs":100,"max_steps":500,"not_scattered":0,"not_scattered_fraction":{"value":0,"ci95":[0,0.04]},"figures":{}})";
  EXPECT_EQ(cell_report(p, {{search_output("none-incomplete")}, {sim}})["tool"], "open");
  // A scheduler that plays on after APART is judged by met_again alone.
  sim.out = R"({"runs":100,"max_steps":500,"not_scattered":90,"not_scattered_fraction":{"value":0.9,"ci95":[0.8,0.95]},)"
            R"("figures":{"met_again":{"total":4,"mean":0.04,"min":0,"max":1}}})";
  EXPECT_EQ(cell_report(p, {{search_output("none-incomplete")}, {sim}})["tool"], "open");
  sim.out = R"({"runs":100,"max_steps":500,"not_scattered":0,"not_scattered_fraction":{"value":0,"ci95":[0,0.04]},)"
            R"("figures":{"met_again":{"total":100,"mean":1,"min":1,"max":1}}})";
  EXPECT_EQ(cell_report(p, {{search_output("none-incomplete")}, {sim}})["tool"], "KO");
}

TEST(CellReport, AnOpenCellStaysOpenWithACertificate) {
  const CellPlan p = plan_of(PaperEntry::open, EvidenceKind::open_search, 1);
  const Json c = cell_report(p, {{search_output("counterexample")}});
  EXPECT_EQ(c["paper"], "?");
  EXPECT_EQ(c["tool"], "open");
  EXPECT_EQ(c["evidence"][0]["verified"], 1);
}

TEST(CellReport, AFailedOrMissingJobIsAnError) {
  const CellPlan p = plan_of(PaperEntry::ok, EvidenceKind::paper_algorithm, 1);
  JobOutcome failed;
  failed.ran = true;
  failed.status = 2;
  failed.err = "progress\nascat search: error: --robots must be between 1 and 1000, not 0\n";
  const Json c = cell_report(p, {{failed}});
  EXPECT_EQ(c["tool"], "open");
  EXPECT_EQ(c["evidence"][0]["kind"], "error");
  EXPECT_EQ(c["evidence"][0]["message"], "ascat search: error: --robots must be between 1 and 1000, not 0");
  EXPECT_TRUE(job_failed(JobOutcome{}));
}

TEST(Table1Markdown, PrintsTheSixteenCells) {
  Json table;
  table["effort"] = "quick";
  table["cells"] = Json::array();
  for (const Table1Cell& cell : table1_cells()) {
    CellPlan p;
    p.cell = cell;
    table["cells"].push_back(cell_report(p, {}));
  }
  const std::string md = table1_markdown(table);
  EXPECT_NE(md.find("| yes | yes | OK (Theorem 3) → **open** | OK (Theorem 2) → **open** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| no | no | KO (Theorem 10) → **open** |"), std::string::npos);
  EXPECT_NE(md.find("| yes | no | KO (Theorem 9) → **open** | ? → **open** |"), std::string::npos);
}

}  // namespace
}  // namespace ascat
