// Simulated atomic steps per second for alg1 (circle u) with 10 robots under
// the async-random scheduler.  The run starts with all robots together and
// stops at APART; every step is checked against the model rules.
#include "algorithms/algorithm.hpp"
#include "engine/io/start.hpp"
#include "engine/simulate/simulator.hpp"

#include <benchmark/benchmark.h>

namespace {

void BM_SimulateAlg1(benchmark::State& state) {
  using namespace ascat;
  auto alg = make_algorithm({"alg1", {}, 10});
  const Model model = alg->requirements().defaults;
  SimulationOptions opt;
  std::uint64_t seed = 1;
  std::size_t steps = 0;
  for (auto _ : state) {
    Rng rng(seed++);
    const Configuration start = make_start("together", 10, model, rng);
    auto sched = make_scheduler("async-random", {});
    const RunResult r = simulate(start, model, *alg, *sched, rng, opt);
    steps += r.steps;
    benchmark::DoNotOptimize(r.scattered);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateAlg1)->Unit(benchmark::kMillisecond);

}  // namespace
// BENCHMARKS

BENCHMARK_MAIN();
