// Canonical successors generated per second for the vision algorithms on
// the integer path (views, Voronoi cells and frames in checked integers,
// the algorithm asked once per distinct view) and on the exact GMP path,
// the reference (docs/performance.md, "Vision algorithms on the integer
// path"): Algorithm 2 with 3 robots from all robots together, and dp09
// from two stacks of 2 and 3 robots, each in its own default model with the
// default extended proposals.  A successor is counted as in
// explorer_bench.cpp: once per distinct action's outcome (the graph's
// transitions).
#include "algorithms/algorithm.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/start.hpp"

#include "bench/bench_search.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace ascat;

void explore_vision(benchmark::State& state, const AlgorithmSpec& spec, const std::string& start_spec, int robots,
                    ArithmeticPath path) {
  const bench::BenchSearch b(spec, start_spec, robots, static_cast<std::size_t>(state.range(0)));
  double successors = 0, states = 0, integer = 0;
  for (auto _ : state) {
    Explorer ex(*b.gen, Quotient::similarity, b.lim, b.prog, path);
    ex.explore(b.start);
    successors += static_cast<double>(ex.stats().transitions);
    states = static_cast<double>(ex.stats().states);
    integer = static_cast<double>(ex.integer_states()) / static_cast<double>(ex.stats().expanded);
  }
  state.counters["successors/s"] = benchmark::Counter(successors, benchmark::Counter::kIsRate);
  state.counters["states"] = states;
  state.counters["integer_share"] = integer;
}

void BM_VisionAlg2Together3(benchmark::State& state) {
  explore_vision(state, {"alg2", {}, 3}, "together", 3, ArithmeticPath::integer_first);
}
void BM_VisionAlg2Together3ExactPath(benchmark::State& state) {
  explore_vision(state, {"alg2", {}, 3}, "together", 3, ArithmeticPath::exact_only);
}
void BM_VisionDp09Stacks23(benchmark::State& state) {
  explore_vision(state, {"dp09", {{"candidates", "basic"}}, 5}, "stacks:2,3", 5, ArithmeticPath::integer_first);
}
void BM_VisionDp09Stacks23ExactPath(benchmark::State& state) {
  explore_vision(state, {"dp09", {{"candidates", "basic"}}, 5}, "stacks:2,3", 5, ArithmeticPath::exact_only);
}

BENCHMARK(BM_VisionAlg2Together3)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_VisionAlg2Together3ExactPath)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_VisionDp09Stacks23)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_VisionDp09Stacks23ExactPath)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
