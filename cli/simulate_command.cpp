// `ascat simulate`: runs an algorithm under a simulation scheduler, over
// several seeds, and reports each run and a summary.
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "engine/file_io.hpp"
#include "engine/simulator.hpp"
#include "engine/start.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace ascat::cli {

int run_simulate(const std::vector<std::string>& args) {
  po::options_description d("ascat simulate");
  add_algorithm_options(d);
  add_model_options(d);
  d.add_options()
      ("scheduler", po::value<std::string>()->default_value("async-random"), "fsync|ssync|async-random|round-robin")
      ("frames", po::value<std::string>()->default_value("random"), "frame family: identity|rotations|random")
      ("start", po::value<std::string>()->default_value("together"), "together|line|stacks:a,b,...|random|FILE.json")
      ("runs", po::value<std::size_t>()->default_value(1), "number of runs (seeds seed, seed+1, ...)")
      ("seed", po::value<std::uint64_t>()->default_value(1), "seed of the first run")
      ("max-steps", po::value<std::size_t>()->default_value(100000), "atomic steps per run at most")
      ("csv", po::value<std::string>(), "write one CSV line per run to FILE")
      ("trace", po::value<std::string>(), "write the first run's steps as JSON lines to FILE")
      ("quiet", "print the summary only");
  po::variables_map vm;
  if (!parse_command("simulate", d, args, vm)) return 0;

  Setup s = resolve_setup(vm);
  SchedulerOptions so;
  so.frames = parse_frame_family(vm["frames"].as<std::string>());
  const std::string sched = vm["scheduler"].as<std::string>();
  make_scheduler(sched, so);  // validates the name before any output
  const std::size_t runs = vm["runs"].as<std::size_t>();
  if (runs < 1) throw InputError("--runs must be at least 1");
  const std::uint64_t seed0 = vm["seed"].as<std::uint64_t>();
  if (runs - 1 > std::numeric_limits<std::uint64_t>::max() - seed0) {
    // The seeds seed0 .. seed0 + runs - 1 would wrap around to 0.
    throw InputError("--runs " + std::to_string(runs) + " from --seed " + std::to_string(seed0) +
                     " goes past the largest seed " + std::to_string(std::numeric_limits<std::uint64_t>::max()));
  }
  SimulationOptions opt;
  opt.max_steps = vm["max-steps"].as<std::size_t>();
  opt.expansion = s.expansion;
  const std::string start_spec = vm["start"].as<std::string>();
  {
    Rng probe(seed0);
    make_start(start_spec, s.robots, s.model, probe);  // validates before any output
  }
  const bool quiet = vm.count("quiet") > 0;
  // Every output path is checked before the first run and before the
  // report, so that a bad --trace path fails at once instead of after the
  // work, and the outputs are written together at the end: all or none.
  OutputFiles outputs;
  if (vm.count("csv")) outputs.add("--csv", vm["csv"].as<std::string>());
  if (vm.count("trace")) outputs.add("--trace", vm["trace"].as<std::string>());
  outputs.check();

  std::ostringstream csv, trace;
  csv << "run,seed,scattered,steps,computes,rounds,coins\n";
  AlgorithmSpec spec = s.algorithm->spec();
  std::ostringstream alg;
  alg << spec.name;
  for (const auto& [k, v] : spec.params) alg << " " << k << "=" << v;
  std::cout << "algorithm: " << alg.str() << "\nmodel: " << describe(s.model) << "\nscheduler: " << sched
            << " (frames " << to_string(so.frames) << ")\nstart: " << start_spec << ", " << s.robots
            << " robots\nseeds: " << seed0 << ".." << seed0 + runs - 1 << "\n";
  if (!quiet) std::cout << "run seed scattered steps computes rounds coins\n";

  std::size_t scattered = 0, steps = 0, rounds = 0;
  Rational coins(0);
  bool exact = true;
  for (std::size_t r = 0; r < runs; ++r) {
    Rng rng(seed0 + r);
    const Configuration start = make_start(start_spec, s.robots, s.model, rng);
    auto scheduler = make_scheduler(sched, so);
    TraceSink sink;
    if (r == 0 && vm.count("trace")) sink = [&](const Json& j) { trace << j.dump() << "\n"; };
    const RunResult res = simulate(start, s.model, *s.algorithm, *scheduler, rng, opt, sink);
    scattered += res.scattered;
    steps += res.steps;
    rounds += res.rounds;
    coins += res.coins;
    exact = exact && res.exact;
    std::ostringstream line;
    line << (r + 1) << "," << res.seed << "," << (res.scattered ? "yes" : "no") << "," << res.steps << ","
         << res.computes << "," << res.rounds << "," << format_rational(res.coins);
    csv << line.str() << "\n";
    if (!quiet) {
      std::string l = line.str();
      for (char& c : l) if (c == ',') c = ' ';
      std::cout << l << "\n";
    }
  }
  const double n = static_cast<double>(runs);
  std::cout << "scattered: " << scattered << "/" << runs << " runs"
            << (scattered < runs ? " (the others hit --max-steps " + std::to_string(opt.max_steps) + ")" : "")
            << "\n"
            << std::fixed << std::setprecision(2) << "mean steps: " << static_cast<double>(steps) / n
            << ", mean rounds: " << static_cast<double>(rounds) / n
            << ", mean coins: " << to_double(coins) / n << "\n";
  if (!exact) {
    std::cout << "note: the distribution is a rational approximation (inverse-square weights): not exact\n";
  }
  if (outputs.has("--csv")) outputs.stage("--csv", csv.str());
  if (outputs.has("--trace")) outputs.stage("--trace", trace.str());
  outputs.commit();
  return 0;
}

}  // namespace ascat::cli
