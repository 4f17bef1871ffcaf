// Canonical successors generated per second and bytes per stored state, for
// Algorithm 1 with the alternating u, 5 robots, basic proposals, from all
// robots together (issue 3's benchmark).  A successor is counted when it has
// been generated, canonicalised, encoded and looked up in (or added to) the
// state store.
#include "algorithms/algorithm.hpp"
#include "engine/explorer.hpp"
#include "engine/start.hpp"

#include <benchmark/benchmark.h>

namespace {

void BM_ExploreAlg1Alternating5(benchmark::State& state) {
  using namespace ascat;
  auto alg = make_algorithm({"alg1", {{"u", "alternating"}}, 5});
  const Model model = alg->requirements().defaults;
  ProposalOptions po;
  po.set = ProposalSet::basic;
  SuccessorGenerator gen(model, *alg, po, Expansion{});
  ExplorationLimits lim;
  lim.max_states = static_cast<std::size_t>(state.range(0));
  ProgressOptions prog;
  prog.show = false;
  Rng rng(1);
  const Configuration start = make_start("together", 5, model, rng);
  double successors = 0, bytes_per_state = 0, states = 0;
  for (auto _ : state) {
    Explorer ex(gen, Quotient::similarity, lim, prog);
    ex.explore(start);
    successors += static_cast<double>(ex.stats().transitions);
    states = static_cast<double>(ex.stats().states);
    bytes_per_state = static_cast<double>(ex.store().memory_bytes()) / states;
  }
  state.counters["successors/s"] = benchmark::Counter(successors, benchmark::Counter::kIsRate);
  state.counters["bytes/state"] = bytes_per_state;
  state.counters["states"] = states;
}
BENCHMARK(BM_ExploreAlg1Alternating5)->Arg(20000)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
