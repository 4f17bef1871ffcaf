// The exploration on 1 and 2 threads (docs/performance.md, "Parallel
// search"): successors per second of a blind search (Algorithm 1 with u around
// the origin, 3 robots, the default extended proposals) and of a vision
// search (Algorithm 2, 3 robots), each of at least 10^6 stored states.  The
// scaling is the ratio of the two rates of one search; the outputs of both
// runs are the same (tests/engine/explore/parallel_expansion_test.cpp).
#include "algorithms/algorithm.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/start.hpp"

#include "bench/bench_search.hpp"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace {

using namespace ascat;

void explore_on_threads(benchmark::State& state, const AlgorithmSpec& spec) {
  const bench::BenchSearch b(spec, "together", spec.robots, static_cast<std::size_t>(state.range(0)));
  const auto threads = static_cast<std::size_t>(state.range(1));
  double successors = 0;
  for (auto _ : state) {
    Explorer ex(*b.gen, Quotient::similarity, b.lim, b.prog, ArithmeticPath::integer_first, ParallelOptions{threads});
    ex.explore(b.start);
    successors += static_cast<double>(ex.stats().transitions);
  }
  state.counters["successors/s"] = benchmark::Counter(successors, benchmark::Counter::kIsRate);
  state.counters["threads"] = static_cast<double>(threads);
}

void BM_ParallelBlindAlg1Periodic3(benchmark::State& state) {
  explore_on_threads(state, {"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, 3});
}
void BM_ParallelVisionAlg2(benchmark::State& state) { explore_on_threads(state, {"alg2", {}, 3}); }

// What a cache line written on one core costs to read on the other: two
// threads pass a counter back and forth through one atomic.  The parallel
// search shares its store between the cores (a worker looks up the states
// the committing thread has just stored), so its scaling follows this
// latency, which on a virtual machine depends on where the host runs the
// two virtual processors at the time (bench/parallel_scaling.py --control).
void BM_CoreToCoreRoundTrip(benchmark::State& state) {
  constexpr int kTrips = 200000;
  struct alignas(64) Line {
    std::atomic<int> value{0};
  };
  for (auto _ : state) {
    Line line;
    std::thread other([&] {
      for (int i = 0; i < kTrips; ++i) {
        while (line.value.load(std::memory_order_acquire) != 2 * i + 1) {
        }
        line.value.store(2 * i + 2, std::memory_order_release);
      }
    });
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kTrips; ++i) {
      line.value.store(2 * i + 1, std::memory_order_release);
      while (line.value.load(std::memory_order_acquire) != 2 * i + 2) {
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    other.join();
    state.counters["ns/round trip"] = std::chrono::duration<double, std::nano>(t1 - t0).count() / kTrips;
  }
}

BENCHMARK(BM_CoreToCoreRoundTrip)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_ParallelBlindAlg1Periodic3)
    ->Args({2000000, 1})
    ->Args({2000000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_ParallelVisionAlg2)
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
