// The trap-set search on random sequences (docs/conjecture.md, "Cost"):
// find_trap_set() at max_size K on N sequences of r distinct nonzero
// values with coordinates p/q, |p| <= 4, 1 <= q <= 3 (seed 1, the same
// sequences in every run; arguments r/K/N).  The time of an iteration is
// that of the N calls; the counters give the calls per second, the mean
// nodes per call, the slowest call and how the answers split.
#include "engine/conjecture/trap_set.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

namespace {

using namespace ascat;

std::vector<std::vector<Point>> random_sequences(std::size_t r, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const auto coordinate = [&g] {
    Rational q(static_cast<long>(g() % 9) - 4, static_cast<long>(1 + g() % 3));
    q.canonicalize();
    return q;
  };
  std::vector<std::vector<Point>> out;
  while (out.size() < count) {
    std::vector<Point> u;
    while (u.size() < r) {
      Rational x = coordinate();
      Point p(x, coordinate());
      if (!p.is_zero() && std::find(u.begin(), u.end(), p) == u.end()) u.push_back(p);
    }
    out.push_back(u);
  }
  return out;
}

void BM_TrapSetRandom(benchmark::State& state) {
  const auto r = static_cast<std::size_t>(state.range(0));
  TrapSetOptions options;
  options.max_size = static_cast<std::size_t>(state.range(1));
  const auto count = static_cast<std::size_t>(state.range(2));
  const std::vector<std::vector<Point>> sequences = random_sequences(r, count, 1);
  double nodes = 0, found = 0, none = 0, none_any = 0, slowest = 0, calls = 0;
  for (auto _ : state) {
    for (const std::vector<Point>& u : sequences) {
      const auto t0 = std::chrono::steady_clock::now();
      const TrapSetResult res = find_trap_set(u, options);
      slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      nodes += static_cast<double>(res.nodes);
      found += res.answer == TrapSetAnswer::found;
      none += res.answer == TrapSetAnswer::none_up_to_size;
      none_any += res.answer == TrapSetAnswer::none_any_size;
      calls += 1;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(calls));
  state.counters["nodes/call"] = nodes / calls;
  state.counters["slowest_s"] = slowest;
  const double per_run = calls / static_cast<double>(count);
  state.counters["found"] = found / per_run;
  state.counters["none_up_to_K"] = none / per_run;
  state.counters["none_any"] = none_any / per_run;
}

BENCHMARK(BM_TrapSetRandom)
    ->Args({2, 6, 200})->Args({3, 6, 200})->Args({4, 6, 200})->Args({5, 6, 200})->Args({2, 7, 20})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
