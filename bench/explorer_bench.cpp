// Canonical successors generated per second and bytes per stored state, for
// Algorithm 1 with the alternating u, 5 robots, from all robots together
// (the explorer benchmark of docs/performance.md: basic proposals).  A successor is counted when it
// has been generated, canonicalised, encoded and looked up in (or added to)
// the state store, once per distinct action (the graph's transitions).  The
// variants show the default extended proposals and the exact GMP path, the
// reference the integer path is tested against.
#include "algorithms/algorithm.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/start.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace ascat;

void explore_alg1_alternating5(benchmark::State& state, ProposalSet set, ArithmeticPath path) {
  auto alg = make_algorithm({"alg1", {{"u", "alternating"}}, 5});
  const Model model = alg->requirements().defaults;
  ProposalOptions po;
  po.set = set;
  SuccessorGenerator gen(model, *alg, po, Expansion{});
  ExplorationLimits lim;
  lim.max_states = static_cast<std::size_t>(state.range(0));
  ProgressOptions prog;
  prog.show = false;
  Rng rng(1);
  const Configuration start = make_start("together", 5, model, rng);
  double successors = 0, bytes_per_state = 0, states = 0;
  for (auto _ : state) {
    Explorer ex(gen, Quotient::similarity, lim, prog, path);
    ex.explore(start);
    successors += static_cast<double>(ex.stats().transitions);
    states = static_cast<double>(ex.stats().states);
    bytes_per_state = static_cast<double>(ex.store().memory_bytes()) / states;
  }
  state.counters["successors/s"] = benchmark::Counter(successors, benchmark::Counter::kIsRate);
  state.counters["bytes/state"] = bytes_per_state;
  state.counters["states"] = states;
}

void BM_ExploreAlg1Alternating5(benchmark::State& state) {
  explore_alg1_alternating5(state, ProposalSet::basic, ArithmeticPath::integer_first);
}
void BM_ExploreAlg1Alternating5Extended(benchmark::State& state) {
  explore_alg1_alternating5(state, ProposalSet::extended, ArithmeticPath::integer_first);
}
void BM_ExploreAlg1Alternating5ExactPath(benchmark::State& state) {
  explore_alg1_alternating5(state, ProposalSet::basic, ArithmeticPath::exact_only);
}

BENCHMARK(BM_ExploreAlg1Alternating5)->Arg(20000)->Arg(200000)->Arg(2000000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ExploreAlg1Alternating5Extended)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ExploreAlg1Alternating5ExactPath)->Arg(20000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
