// Memory of a large search (the "Memory" section of docs/performance.md):
// Algorithm 1 with the periodic u of the 20 M-state search of docs/performance.md,
// 3 robots from all robots together, up to 2 000 000 states, then the
// end-component analysis of the whole graph, as `ascat search` runs them.
// Counters: bytes per stored state of the graph's arrays (their sizes, not
// capacities: what the search wrote), of the store, and the resident peak
// of the process per state.  The peak is the process's: it means something
// only when this benchmark runs alone in its process
// (--benchmark_filter=BM_MemorySearch).  The end-component analysis of the
// same graph on 1 and 2 threads gives its time (equal results: tested in
// tests/engine/analysis/end_components_test.cpp).
#include "algorithms/algorithm.hpp"
#include "engine/analysis/end_components.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/monitor.hpp"
#include "engine/io/start.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace ascat;

constexpr const char* kPeriodic = "periodic:1,0;-1/2,1;-1/2,-1";

template <class V>
double bytes(const V& v) {
  return static_cast<double>(v.size() * sizeof(typename V::value_type));
}

double graph_bytes(const GameGraph& g) {
  return bytes(g.action_begin) + bytes(g.actions) + bytes(g.target_begin) + bytes(g.targets) +
         bytes(g.target_probability) + bytes(g.action_values) +
         static_cast<double>(g.explored.size() + g.collision.size()) / 8;
}

/// The explorer of the benchmark's game, explored (owns its generator).
struct Explored {
  std::unique_ptr<Algorithm> alg = make_algorithm({"alg1", {{"u", kPeriodic}}, 3});
  Model model = alg->requirements().defaults;
  SuccessorGenerator gen{model, *alg, ProposalOptions{}, Expansion{}};
  std::unique_ptr<Explorer> ex;

  explicit Explored(std::size_t max_states) {
    ExplorationLimits lim;
    lim.max_states = max_states;
    ProgressOptions prog;
    prog.show = false;
    Rng rng(1);
    const Configuration start = make_start("together", 3, model, rng);
    ex = std::make_unique<Explorer>(gen, Quotient::similarity, lim, prog);
    ex->explore(start);
  }
};

void BM_MemorySearch(benchmark::State& state) {
  const std::size_t before = resident_bytes();
  double states = 0, graph = 0, store = 0, components = 0;
  for (auto _ : state) {
    Explored e(static_cast<std::size_t>(state.range(0)));
    const EndComponents ec = end_components(e.ex->graph());
    states = static_cast<double>(e.ex->stats().states);
    graph = graph_bytes(e.ex->graph());
    store = static_cast<double>(e.ex->store().memory_bytes());
    components = static_cast<double>(ec.components.size());
  }
  state.counters["states"] = states;
  state.counters["end_components"] = components;
  state.counters["graph_bytes/state"] = graph / states;
  state.counters["store_bytes/state"] = store / states;
  state.counters["peak_bytes/state"] = static_cast<double>(peak_resident_bytes() - before) / states;
}

void BM_EndComponents(benchmark::State& state) {
  static const Explored e(2'000'000);
  const EndComponentOptions o{static_cast<std::size_t>(state.range(0))};
  double components = 0;
  for (auto _ : state) {
    const EndComponents ec = end_components(e.ex->graph(), o);
    components = static_cast<double>(ec.components.size());
    benchmark::DoNotOptimize(ec.action_kept.size());
  }
  state.counters["threads"] = static_cast<double>(o.threads);
  state.counters["end_components"] = components;
  state.counters["states/s"] =
      benchmark::Counter(static_cast<double>(e.ex->stats().states) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK(BM_MemorySearch)->Arg(2'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_EndComponents)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2)->UseRealTime();

}  // namespace
