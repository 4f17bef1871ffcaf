#include "algorithms/algorithm.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "engine/io/json_io.hpp"

#include <iomanip>
#include <iostream>

namespace ascat::cli {

namespace {

/// "--u circle|... (default circle)  --outcomes ... (required)", or "none":
/// the parameter column, from the declarations.
std::string parameters_column(const AlgorithmEntry& e) {
  std::string s;
  for (const Parameter& p : e.parameters) {
    s += (s.empty() ? "--" : "  --") + p.name + " " + shown_values(p) +
         (p.default_value ? " (default " + *p.default_value + ")" : " (required)");
  }
  return s.empty() ? "none" : s;
}

}  // namespace

int run_algorithms(const std::vector<std::string>& args) {
  po::options_description d("ascat algorithms");
  d.add_options()("json", "print one JSON object: the algorithms with their parameters, and the other sources");
  po::variables_map vm;
  if (!parse_command("algorithms", d, args, vm)) return 0;
  if (vm.count("json")) {
    Json j;
    j["algorithms"] = Json::array();
    for (const AlgorithmEntry& e : algorithm_catalogue()) {
      Json a{{"name", e.name}, {"paper", e.paper}, {"sensors", e.sensors}, {"dimensions", e.dimensions}};
      a["parameters"] = Json::array();
      for (const Parameter& p : e.parameters) {
        Json q{{"name", p.name}, {"values", shown_values(p)}, {"help", p.help}};
        q["default"] = p.default_value ? Json(*p.default_value) : Json();
        a["parameters"].push_back(q);
      }
      j["algorithms"].push_back(a);
    }
    j["sources"] = Json::array();
    for (const AlgorithmSource& s : algorithm_sources()) j["sources"].push_back({{"prefix", s.prefix}, {"usage", s.usage}});
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << std::left << std::setw(9) << "name" << std::setw(34) << "sensors" << std::setw(26) << "dimension"
            << "parameters\n";
  for (const AlgorithmEntry& e : algorithm_catalogue()) {
    std::cout << std::setw(9) << e.name << std::setw(34) << e.sensors << std::setw(26) << e.dimensions
              << parameters_column(e) << "\n"
              << "         " << e.paper << "\n";
  }
  const std::vector<AlgorithmSource> sources = algorithm_sources();
  if (!sources.empty()) {
    std::cout << "\nand algorithms from files (parameters as --param NAME=VALUE; docs/extending.md):";
    for (const AlgorithmSource& s : sources) std::cout << "  " << s.usage;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace ascat::cli
