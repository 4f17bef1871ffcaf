#pragma once
/// \file theorem_runs.hpp
/// Plays seeded runs of a theorem scheduler against an algorithm, as
/// `ascat simulate` does (run r uses seed seed + r), for the scheduler tests.

#include "engine/io/start.hpp"
#include "engine/simulate/simulator.hpp"

#include <functional>
#include <string>
#include <vector>

namespace ascat::test {

struct TheoremRuns {
  std::string scheduler;
  AlgorithmSpec algorithm;
  std::function<void(Model&)> model = [](Model&) {};  ///< changes to the algorithm's own model
  std::string start = "together";
  int robots = 3;
  std::size_t runs = 20, max_steps = 1000;
  std::uint64_t seed = 1;
};

/// The model of `t`: the algorithm's defaults, changed by t.model.
inline Model model_of(const TheoremRuns& t, const Algorithm& a) {
  Model m = a.requirements().defaults;
  t.model(m);
  return m;
}

/// The runs' results.  The scheduler's check() runs on every start first.
inline std::vector<RunResult> play_runs(const TheoremRuns& t) {
  const auto a = make_algorithm(t.algorithm);
  const Model m = model_of(t, *a);
  check_model(*a, m);
  SchedulerOptions o;
  o.algorithm = a.get();
  std::vector<RunResult> out;
  for (std::size_t r = 0; r < t.runs; ++r) {
    Rng rng(t.seed + r);
    const Configuration start = make_start(t.start, t.robots, m, rng);
    auto s = make_scheduler(t.scheduler, o);
    s->check(start, m);
    SimulationOptions so;
    so.max_steps = t.max_steps;
    out.push_back(simulate(start, m, *a, *s, rng, so));
  }
  return out;
}

/// The value of figure `name` in `r` (fails the test when absent).
inline double figure(const RunResult& r, const std::string& name) {
  for (const auto& [n, v] : r.figures) if (n == name) return v;
  ADD_FAILURE() << "no figure " << name;
  return -1;
}

}  // namespace ascat::test
