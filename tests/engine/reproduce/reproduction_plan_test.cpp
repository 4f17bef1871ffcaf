#include "engine/reproduce/reproduction_plan.hpp"

#include "engine/reproduce/candidate_families.hpp"

#include <gtest/gtest.h>

#include <set>

namespace ascat {
namespace {

TEST(Table1, HasThePapersSixteenEntries) {
  const auto& cells = table1_cells();
  ASSERT_EQ(cells.size(), 16u);
  std::string entries;
  for (const Table1Cell& c : cells) entries += to_string(c.paper);
  // Row by row as the paper prints them: line rigid, plane rigid, line
  // flexible, plane flexible.
  EXPECT_EQ(entries, "OKOKOKOK" "KOOKKO?" "KO?KO?" "KOKOKOKO");
  std::set<std::string> ids;
  for (const Table1Cell& c : cells) ids.insert(c.id());
  EXPECT_EQ(ids.size(), 16u);
  EXPECT_EQ(cells[5].id(), "blind-weak-local-plane-rigid");
  EXPECT_EQ(cells[5].theorem, "Theorem 2");
}

TEST(ReproductionPlan, EveryCellGathersEvidenceAndNamesAreUnique) {
  for (Effort e : {Effort::quick, Effort::standard, Effort::thorough}) {
    const ReproductionPlan plan = plan_reproduction(e);
    ASSERT_EQ(plan.cells.size(), 16u);
    for (const CellPlan& c : plan.cells) {
      std::set<std::string> names;
      std::size_t jobs = 0;
      for (const EvidencePlan& ev : c.evidence) {
        for (const Job& job : ev.jobs) {
          ++jobs;
          std::vector<Job> attempts = {job};
          attempts.insert(attempts.end(), job.if_none.begin(), job.if_none.end());
          for (const Job& j : attempts) {
            EXPECT_TRUE(names.insert(j.name).second) << c.cell.id() << ": " << j.name;
            if (!j.witness.empty()) EXPECT_EQ(j.witness, "cells/" + c.cell.id() + "/" + j.name + ".json");
          }
        }
      }
      EXPECT_GT(jobs, 0u) << c.cell.id();
    }
  }
}

TEST(ReproductionPlan, KoCellsHaveAFamilyAndATheoremScheduler) {
  const ReproductionPlan plan = plan_reproduction(Effort::quick);
  for (const CellPlan& c : plan.cells) {
    if (c.cell.paper != PaperEntry::ko) continue;
    bool family = false, theorem = false;
    for (const EvidencePlan& ev : c.evidence) {
      family = family || (ev.kind == EvidenceKind::family && !ev.jobs.empty());
      theorem = theorem || (ev.kind == EvidenceKind::theorem_scheduler && !ev.jobs.empty());
    }
    EXPECT_TRUE(family) << c.cell.id();
    EXPECT_TRUE(theorem) << c.cell.id();
  }
}

TEST(ReproductionPlan, CommandsFixTheCellsHypotheses) {
  const ReproductionPlan plan = plan_reproduction(Effort::quick);
  for (const CellPlan& c : plan.cells) {
    for (const EvidencePlan& ev : c.evidence) {
      for (const Job& j : ev.jobs) {
        const std::string cmd = command_line(j.args);
        EXPECT_NE(cmd.find("--dimension " + std::to_string(c.cell.dimension)), std::string::npos) << cmd;
        EXPECT_NE(cmd.find(std::string("--moves ") + (c.cell.flexible ? "flexible" : "rigid")), std::string::npos);
        EXPECT_NE(cmd.find(std::string("--multiplicity ") + (c.cell.weak_local ? "weak-local" : "none")),
                  std::string::npos);
      }
    }
  }
}

TEST(CommandLine, QuotesForTheShell) {
  EXPECT_EQ(command_line({"search", "--outcomes", "1/2:0,0;1/2:1,0"}), "ascat search --outcomes '1/2:0,0;1/2:1,0'");
  EXPECT_EQ(command_line({"x", "it's", ""}), "ascat x 'it'\\''s' ''");
}

TEST(CandidateFamilies, BlindTablesCoverTheGrid) {
  EXPECT_EQ(blind_table_family(1, false, {}).size(), 34u);
  EXPECT_EQ(blind_table_family(2, false, {}).size(), 70u);
  const auto six = blind_table_family(1, false, {6});
  ASSERT_EQ(six.size(), 6u);
  EXPECT_EQ(six[0], blind_table_family(1, false, {})[0]);
  EXPECT_EQ(six[0], (std::vector<std::string>{"--algorithm", "table", "--outcomes", "1/2:-1,0;1/2:0,0"}));
  EXPECT_EQ(describe_member(six[0]), "table 1/2:-1,0;1/2:0,0");
  std::set<std::vector<std::string>> distinct(six.begin(), six.end());
  EXPECT_EQ(distinct.size(), 6u);
}

TEST(CandidateFamilies, NearestRules) {
  const auto all = nearest_family({});
  EXPECT_EQ(all.size(), 36u);
  EXPECT_EQ(describe_member(all[0]), "nearest fraction=1/4 toward=1/2 away=1/2 step=fraction");
}

}  // namespace
}  // namespace ascat
