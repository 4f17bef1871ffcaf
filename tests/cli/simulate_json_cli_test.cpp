// `ascat simulate --json` and the theorem schedulers from the command line:
// the report's fields, and a hypothesis error (exit 2, one line).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"

namespace ascat {
namespace {
using testing::run_ascat;
using testing::show;

TEST(SimulateJson, HasExactlyTheDocumentedFields) {
  const std::string cmd =
      "simulate --algorithm table --outcomes 1/2:0,0;1/2:1,0 --multiplicity none --scheduler aim-at-robot "
      "--start line --robots 3 --runs 4 --seed 5 --max-steps 200 --json";
  const auto r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  const auto j = nlohmann::ordered_json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> expected = {
      "format", "algorithm", "model", "scheduler", "frames", "start", "robots", "seed", "runs", "max_steps",
      "scattered", "not_scattered", "not_scattered_fraction", "mean_steps", "mean_rounds", "mean_coins",
      "coins_total", "rounds_total", "steps_total", "exact", "collision_steps_total", "collisions_entered_total",
      "figures"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["format"], "ascat-simulate/1");
  EXPECT_EQ(j["algorithm"], "table outcomes=1/2:0,0;1/2:1,0");
  EXPECT_EQ(j["model"]["dimension"], 2);
  EXPECT_EQ(j["model"]["multiplicity"], "none");
  EXPECT_EQ(j["scheduler"], "aim-at-robot");
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["steps_total"], 800);  // aim-at-robot runs past APART
  EXPECT_EQ(j["scattered"].get<int>() + j["not_scattered"].get<int>(), 4);
  const auto& f = j["not_scattered_fraction"];
  EXPECT_TRUE(f["value"].is_number_float());
  ASSERT_EQ(f["ci95"].size(), 2u);
  EXPECT_LE(f["ci95"][0].get<double>(), f["value"].get<double>());
  EXPECT_GE(f["ci95"][1].get<double>(), f["value"].get<double>());
  EXPECT_TRUE(j["coins_total"].is_string());
  EXPECT_GE(j["collisions_entered_total"].get<int>(), 4);
  EXPECT_EQ(j["figures"]["met_again"]["total"], 4);
  for (const char* k : {"total", "mean", "min", "max"}) EXPECT_TRUE(j["figures"]["hits"].contains(k));
}

TEST(SimulateJson, SchedulersWithoutFiguresHaveAnEmptyObject) {
  const std::string cmd = "simulate --robots 3 --runs 2 --json";
  const auto r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  const auto j = nlohmann::ordered_json::parse(r.out);
  EXPECT_TRUE(j["figures"].is_object());
  EXPECT_TRUE(j["figures"].empty());
  EXPECT_EQ(j["scheduler"], "async-random");
  EXPECT_EQ(j["algorithm"], "alg1 u=circle");
}

TEST(SimulateJson, FiguresAreCsvColumns) {
  const std::string csv = testing::temp_path("figures.csv");
  const std::string cmd = "simulate --algorithm alg1 --u periodic:1,0 --dimension 1 --scheduler overshoot-routine "
                          "--start stacks:1,2 --runs 2 --max-steps 50 --quiet --csv " + csv;
  const auto r = run_ascat(cmd);
  ASSERT_EQ(r.status, 0) << show(cmd, r);
  const std::string text = testing::slurp(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')), "run,seed,scattered,steps,computes,rounds,coins,routine_level,aborted,unscattered");
  EXPECT_NE(r.out.find("routine_level: total "), std::string::npos) << r.out;
}

TEST(SimulateJson, AnUnmetHypothesisIsExit2OnOneLine) {
  const std::string cmd = "simulate --algorithm alg1 --scheduler aim-at-robot --robots 3";
  const auto r = run_ascat(cmd);
  EXPECT_EQ(r.status, 2) << show(cmd, r);
  EXPECT_EQ(testing::lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("--scheduler aim-at-robot needs blind robots without multiplicity detection"),
            std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "nothing printed before the error";
}

}  // namespace
}  // namespace ascat
