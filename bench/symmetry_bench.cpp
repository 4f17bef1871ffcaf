// The same blind search with and without robot symmetry (docs/performance.md,
// "Robot symmetry"): Algorithm 1 with the periodic u around the origin, 3
// robots from all robots together, and the alternating u from a stack of 2
// and one robot, default (extended) proposals, integer path, up to a fixed
// number of states.  Successors/s counts (action, outcome) pairs expanded:
// with symmetry each one pays the permutation-aware canonical form, and the
// game it covers is up to n! times larger.
#include "algorithms/algorithm.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/start.hpp"

#include "bench/bench_search.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace ascat;

void explore(benchmark::State& state, const std::string& u, const std::string& start_spec, RobotSymmetry sym) {
  const bench::BenchSearch b({"alg1", {{"u", u}}, 3}, start_spec, 3, static_cast<std::size_t>(state.range(0)));
  double successors = 0, states = 0, expanded = 0;
  for (auto _ : state) {
    Explorer ex(*b.gen, Quotient::similarity, b.lim, b.prog, ArithmeticPath::integer_first, sym);
    ex.explore(b.start);
    successors += static_cast<double>(ex.stats().transitions);
    states = static_cast<double>(ex.stats().states);
    expanded = static_cast<double>(ex.stats().expanded);
  }
  state.counters["successors/s"] = benchmark::Counter(successors, benchmark::Counter::kIsRate);
  state.counters["states"] = states;
  state.counters["expanded"] = expanded;
}

const std::string kPeriodic3 = "periodic:1,0;-1/2,1;-1/2,-1";

void BM_PeriodicThreeTogetherNoSymmetry(benchmark::State& s) { explore(s, kPeriodic3, "together", RobotSymmetry::none); }
void BM_PeriodicThreeTogetherSymmetry(benchmark::State& s) { explore(s, kPeriodic3, "together", RobotSymmetry::robots); }
void BM_AlternatingStacksNoSymmetry(benchmark::State& s) { explore(s, "alternating", "stacks:2,1", RobotSymmetry::none); }
void BM_AlternatingStacksSymmetry(benchmark::State& s) { explore(s, "alternating", "stacks:2,1", RobotSymmetry::robots); }

BENCHMARK(BM_PeriodicThreeTogetherNoSymmetry)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PeriodicThreeTogetherSymmetry)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AlternatingStacksNoSymmetry)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AlternatingStacksSymmetry)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
