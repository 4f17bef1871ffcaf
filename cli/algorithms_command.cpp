#include "algorithms/algorithm.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"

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
  po::variables_map vm;
  if (!parse_command("algorithms", d, args, vm)) return 0;
  std::cout << std::left << std::setw(9) << "name" << std::setw(34) << "sensors" << std::setw(26) << "dimension"
            << "parameters\n";
  for (const AlgorithmEntry& e : algorithm_catalogue()) {
    std::cout << std::setw(9) << e.name << std::setw(34) << e.sensors << std::setw(26) << e.dimensions
              << parameters_column(e) << "\n"
              << "         " << e.paper << "\n";
  }
  return 0;
}

}  // namespace ascat::cli
