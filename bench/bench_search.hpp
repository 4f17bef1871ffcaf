#pragma once
// The set-up the search benchmarks share: an algorithm, its own model, the
// default proposals, a quiet progress, a --max-states limit and a start.
#include "algorithms/algorithm.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/start.hpp"

#include <memory>
#include <string>

namespace ascat::bench {

struct BenchSearch {
  std::unique_ptr<Algorithm> alg;
  Model model;
  std::unique_ptr<SuccessorGenerator> gen;
  ExplorationLimits lim;
  ProgressOptions prog;
  Configuration start;

  BenchSearch(const AlgorithmSpec& spec, const std::string& start_spec, int robots, std::size_t max_states)
      : alg(make_algorithm(spec)), model(alg->requirements().defaults) {
    gen = std::make_unique<SuccessorGenerator>(model, *alg, ProposalOptions{}, Expansion{});
    lim.max_states = max_states;
    prog.show = false;
    Rng rng(1);
    start = make_start(start_spec, robots, model, rng);
  }
};

}  // namespace ascat::bench
