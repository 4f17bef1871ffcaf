#pragma once
/// \file common_options.hpp
/// Options shared by the subcommands: the algorithm, the model, the start
/// configuration, and the INI `--config` file.

#include "algorithms/algorithm.hpp"

#include <boost/program_options.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace ascat::cli {

namespace po = boost::program_options;

/// --algorithm, one option per parameter that an algorithm of the catalogue
/// declares (--u, --weights, --candidates, --outcomes, ...: one for a name
/// that several declare), --robots, --max-outcomes.
void add_algorithm_options(po::options_description& d);
/// --dimension, --vision, --multiplicity, --moves, --min-move.
void add_model_options(po::options_description& d);

/// The algorithm with its model: the algorithm's own setting, overridden by
/// the options given; throws InputError for a parameter option the chosen
/// algorithm does not take (naming the option and the algorithm), for the
/// errors of make_algorithm(), for fewer sensors than it needs or the wrong
/// dimension.
struct Setup {
  std::unique_ptr<Algorithm> algorithm;
  Model model;
  Expansion expansion;
  int robots = 0;
};
Setup resolve_setup(const po::variables_map& vm);

/// The most outcomes --max-outcomes may ask for: each one is a point with
/// exact coordinates in every compute of the run.
constexpr std::size_t kMaxOutcomes = 10000;

/// The value of the unsigned option `name` (without its dashes), which must
/// lie in [min, max]: throws InputError "--name must be between min and
/// max, not v".  parse_command() has already rejected signs and values that
/// do not fit the option's type.
std::uint64_t unsigned_option(const po::variables_map& vm, const std::string& name, std::uint64_t min,
                              std::uint64_t max);

/// Parses `args` (command line first, then the `--config` INI file, whose
/// values the command line overrides).  Throws InputError (one line, naming
/// the option or the input) for unknown options, malformed values, an
/// operand the command does not take, a value with a sign or out of range
/// for an unsigned option, a floating option (a duration in seconds) that is
/// negative, infinite or NaN, and a `--config` file that is not a regular
/// file of INI lines (`key = value`, `[section]`, `# comment`).  Returns
/// false when --help was asked (the help text is then printed).
bool parse_command(const std::string& command, const po::options_description& d,
                   const std::vector<std::string>& args, po::variables_map& vm);

/// The same with positional operands: `positional` maps positions to
/// options of `d` (e.g. `pos.add("file", 1)`); the help line shows them in
/// upper case ("usage: ascat verify [options] FILE").
bool parse_command(const std::string& command, const po::options_description& d,
                   const po::positional_options_description& positional,
                   const std::vector<std::string>& args, po::variables_map& vm);

/// A message as one line: an error is promised to be one line of stderr,
/// and a path or a value quoted in it may hold a newline.
std::string one_line(std::string s);

}  // namespace ascat::cli
