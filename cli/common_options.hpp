#pragma once
/// \file common_options.hpp
/// Options shared by the subcommands: the algorithm, the model, the start
/// configuration, and the INI `--config` file.

#include "algorithms/algorithm.hpp"

#include <boost/program_options.hpp>

#include <memory>
#include <string>

namespace ascat::cli {

namespace po = boost::program_options;

/// --algorithm, --u, --weights, --outcomes, --robots, --max-outcomes.
void add_algorithm_options(po::options_description& d);
/// --dimension, --vision, --multiplicity, --moves, --min-move.
void add_model_options(po::options_description& d);

/// The algorithm with its model: the algorithm's own setting, overridden by
/// the options given; throws InputError for fewer sensors than it needs or
/// the wrong dimension.
struct Setup {
  std::unique_ptr<Algorithm> algorithm;
  Model model;
  Expansion expansion;
  int robots = 0;
};
Setup resolve_setup(const po::variables_map& vm);

/// Parses `args` (command line first, then the `--config` INI file, whose
/// values the command line overrides).  Throws InputError for unknown
/// options and malformed values.  Returns false when --help was asked (the
/// help text is then printed).
bool parse_command(const std::string& command, const po::options_description& d,
                   const std::vector<std::string>& args, po::variables_map& vm);

/// The same with positional operands: `positional` maps positions to
/// options of `d` (e.g. `pos.add("file", 1)`); the help line shows them in
/// upper case ("usage: ascat verify [options] FILE").
bool parse_command(const std::string& command, const po::options_description& d,
                   const po::positional_options_description& positional,
                   const std::vector<std::string>& args, po::variables_map& vm);

}  // namespace ascat::cli
