#include "algorithms/algorithm.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"

#include <iomanip>
#include <iostream>

namespace ascat::cli {

int run_algorithms(const std::vector<std::string>& args) {
  po::options_description d("ascat algorithms");
  po::variables_map vm;
  if (!parse_command("algorithms", d, args, vm)) return 0;
  std::cout << std::left << std::setw(9) << "name" << std::setw(34) << "sensors" << std::setw(26) << "dimension"
            << "parameters\n";
  for (const CatalogueEntry& e : algorithm_catalogue()) {
    std::cout << std::setw(9) << e.name << std::setw(34) << e.sensors << std::setw(26) << e.dimensions
              << e.parameters << "\n"
              << "         " << e.paper << "\n";
  }
  return 0;
}

}  // namespace ascat::cli
