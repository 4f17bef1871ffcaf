// A program that uses ascat as a library: it builds alg1 from the
// catalogue, asks the scattering question of two robots on one location
// with the search of `ascat search`, and prints the verdict and the size of
// the game.  The install test compares the line with the installed binary's
// report of `ascat search --algorithm alg1 --u alternating --robots 2
// --symmetry none` (labelled robots, as SearchRequest has them by default).
// Given a plug-in's path, it also loads the plug-in, as a program that
// ascat_plugin_host() made a host, and prints its outcomes for a robot that
// is not alone.
#include "algorithms/algorithm.hpp"
#include "engine/search/search.hpp"
#include "geometry/text_io.hpp"

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace ascat;
  const auto algorithm = make_algorithm({"alg1", {{"u", "alternating"}, {"weights", "geometric"}}, 2});
  SearchRequest r;
  r.question = questions().find("scatter");
  r.algorithm = algorithm.get();
  r.model = algorithm->requirements().defaults;
  check_model(*algorithm, r.model);
  r.start = Configuration(2, Robot{Point(0), Point(0)});
  r.start_spec = "together";
  r.progress = false;
  const SearchOutcome o = run_search_request(r);
  std::cout << "verdict " << to_string(o.verdict) << ", states " << o.stats.states << "\n";
  if (argc > 1) {
    const auto plugin = make_algorithm({std::string("plugin:") + argv[1], {}, 2});
    View together;
    together.others_here = true;
    std::cout << plugin->spec().name << ":";
    for (const Outcome& out : plugin->distribution(together).outcomes) {
      std::cout << " " << format_rational(out.probability) << " at " << format_point(out.destination);
    }
    std::cout << "\n";
  }
  return 0;
}
