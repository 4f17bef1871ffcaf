// The `ascat` command: subcommands over Boost.Program_options.  Exit status 0
// on success, 1 for a negative verdict where a command defines one (verify)
// or an internal failure, 2 for bad input.
#include "cli/commands.hpp"

#include "engine/model_rules.hpp"
#include "geometry/errors.hpp"

#include <iostream>
#include <map>

namespace {

using Command = int (*)(const std::vector<std::string>&);

const std::map<std::string, std::pair<Command, const char*>>& commands() {
  static const std::map<std::string, std::pair<Command, const char*>> c = {
      {"algorithms", {ascat::cli::run_algorithms, "list the algorithms, their sensors and parameters"}},
      {"simulate", {ascat::cli::run_simulate, "run an algorithm under a simulation scheduler"}},
      {"search", {ascat::cli::run_search, "explore the game between scheduler and coins; find counterexamples"}},
      {"verify", {ascat::cli::run_verify, "re-check a certificate (ascat-witness/1) from scratch"}},
      // COMMAND TABLE
  };
  return c;
}

void usage(std::ostream& os) {
  os << "usage: ascat <command> [options]   (ascat <command> --help)\n\ncommands:\n";
  for (const auto& [name, c] : commands()) os << "  " << name << std::string(12 - name.size(), ' ') << c.second << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return 0;
  }
  const auto it = commands().find(name);
  if (it == commands().end()) {
    std::cerr << "ascat: error: unknown command '" << name << "' (see ascat --help)\n";
    return 2;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    return it->second.first(args);
  } catch (const ascat::InputError& e) {
    std::cerr << "ascat " << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ascat " << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}
