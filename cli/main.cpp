// The `ascat` command: subcommands over Boost.Program_options.  Exit status 0
// on success, 1 for a negative verdict where a command defines one (verify)
// or an internal failure, 2 for bad input, 130 for a run stopped by Ctrl-C
// (the shell's 128 + SIGINT; the command prints its partial report first).
#include "cli/commands.hpp"
#include "cli/common_options.hpp"

#include "geometry/errors.hpp"
#include "model/model_rules.hpp"
#include "python/python_rule.hpp"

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
      {"analyze", {ascat::cli::run_analyze, "quantitative answers on the explored game: probabilities, expected coins and rounds"}},
      {"reproduce", {ascat::cli::run_reproduce, "reproduce the paper's Table 1, its theorems' schedulers and complexity results"}},
      {"trapset", {ascat::cli::run_trapset, "the complete search for a trap set of a periodic u sequence (the conjecture of Section 4)"}},
      {"conjecture", {ascat::cli::run_conjecture, "test the conjecture on u sequences: trap sets and game searches, one or a sweep"}},
      {"plot", {ascat::cli::run_plot, "redraw the SVG figure of a CSV file of reproduce or of a conjecture sweep (gnuplot)"}},
      {"render", {ascat::cli::run_render, "play a certificate, a path or a trace: an HTML player page, SVG figures"}},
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
  // Rules written in Python run in an interpreter of this process, started
  // on the first `python:` name.
  ascat::python::register_python_source(ascat::python::Interpreter::embedded);
  try {
    return it->second.first(args);
  } catch (const ascat::InputError& e) {
    std::cerr << "ascat " << name << ": error: " << ascat::cli::one_line(e.what()) << "\n";
    return 2;
  } catch (const ascat::Interrupted&) {
    // A computation that cannot print a partial report (one that polls the
    // flag outside the explorer) still ends with the shell's convention.
    std::cerr << "ascat " << name << ": interrupted\n";
    return ascat::cli::kExitInterrupted;
  } catch (const std::exception& e) {
    std::cerr << "ascat " << name << ": internal error: " << ascat::cli::one_line(e.what()) << "\n";
    return 1;
  }
}
