#include "cli/common_options.hpp"

#include "engine/start.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <cctype>
#include <fstream>
#include <limits>
#include <iostream>

namespace ascat::cli {

void add_algorithm_options(po::options_description& d) {
  d.add_options()
      ("algorithm", po::value<std::string>()->default_value("alg1"), "algorithm name (see `ascat algorithms`)")
      ("u", po::value<std::string>(), "alg1: u sequence circle|alternating|periodic:x,y;x,y;...")
      ("weights", po::value<std::string>(), "alg1: geometric (exact) | inverse-square (simulation only)")
      ("outcomes", po::value<std::string>(), "table: distribution \"p:x,y;p:x,y;...\"")
      ("candidates", po::value<std::string>(), "dp09: basic|pairs")
      ("robots", po::value<int>()->default_value(3), "number of robots")
      ("max-outcomes", po::value<std::size_t>()->default_value(32),
       "outcomes enumerated of an infinite distribution (the rest is residual mass)");
}

void add_model_options(po::options_description& d) {
  d.add_options()
      ("dimension", po::value<int>(), "1 (line) or 2 (plane); default: the algorithm's")
      ("vision", po::value<std::string>(), "yes|no; default: the algorithm's")
      ("multiplicity", po::value<std::string>(), "none|weak-local; default: the algorithm's")
      ("moves", po::value<std::string>(), "rigid|flexible; default: the algorithm's")
      ("min-move", po::value<std::string>(), "delta >= 0 as a rational p/q; default 0");
}

Setup resolve_setup(const po::variables_map& vm) {
  Setup s;
  AlgorithmSpec spec;
  spec.name = vm["algorithm"].as<std::string>();
  s.robots = vm["robots"].as<int>();
  if (vm["robots"].defaulted() && vm.count("start")) {
    // Stacks and start files say how many robots there are; --robots then
    // only has to agree when it is given.
    const std::string start = vm["start"].as<std::string>();
    if (start.rfind("stacks:", 0) == 0 || start.find(".json") != std::string::npos ||
        start.find('/') != std::string::npos) {
      Model any;
      any.dimension = 2;
      Rng unused(0);
      s.robots = static_cast<int>(make_start(start, 0, any, unused).size());
    }
  }
  if (s.robots < 1 || s.robots > 1000) throw InputError("--robots must be between 1 and 1000");
  spec.robots = s.robots;
  for (const char* p : {"u", "weights", "outcomes", "candidates"}) {
    if (vm.count(p)) spec.params[p] = vm[p].as<std::string>();
  }
  s.algorithm = make_algorithm(spec);
  s.model = s.algorithm->requirements().defaults;
  if (vm.count("dimension")) {
    const int dim = vm["dimension"].as<int>();
    if (dim != 1 && dim != 2) throw InputError("--dimension must be 1 or 2, not " + std::to_string(dim));
    s.model.dimension = dim;
  }
  if (vm.count("vision")) s.model.vision = parse_vision(vm["vision"].as<std::string>());
  if (vm.count("multiplicity")) s.model.multiplicity = parse_multiplicity(vm["multiplicity"].as<std::string>());
  if (vm.count("moves")) s.model.moves = parse_moves(vm["moves"].as<std::string>());
  if (vm.count("min-move")) {
    const std::string t = vm["min-move"].as<std::string>();
    try {
      s.model.min_move = parse_rational(t);
    } catch (const InputError& e) {
      throw InputError(std::string("--min-move: ") + e.what());
    }
    if (s.model.min_move < 0) throw InputError("--min-move must be >= 0, not " + t);
  }
  check_model(*s.algorithm, s.model);
  s.expansion.max_outcomes = vm["max-outcomes"].as<std::size_t>();
  if (s.expansion.max_outcomes < 1) throw InputError("--max-outcomes must be at least 1");
  return s;
}

namespace {

/// " FILE", " FILE..." for the help line.
std::string operands(const po::positional_options_description* positional) {
  std::string s;
  if (positional == nullptr) return s;
  const auto upper = [](std::string n) {
    for (char& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return n;
  };
  const unsigned n = positional->max_total_count();
  const bool unlimited = n == std::numeric_limits<unsigned>::max();
  const std::string tail = unlimited ? positional->name_for_position(n - 1) : std::string();
  for (unsigned i = 0; i < n && i < 64; ++i) {
    const std::string name = positional->name_for_position(i);
    if (unlimited && name == tail) return s + " " + upper(name) + "...";
    s += " " + upper(name);
  }
  return s;
}

bool parse_command_impl(const std::string& command, const po::options_description& d,
                        const po::positional_options_description* positional,
                        const std::vector<std::string>& args, po::variables_map& vm) {
  po::options_description all(d);
  all.add_options()("help,h", "this help")("config", po::value<std::string>(), "INI file of options");
  try {
    po::command_line_parser parser(args);
    parser.options(all);
    if (positional != nullptr) parser.positional(*positional);
    po::store(parser.run(), vm);
    if (vm.count("config")) {
      const std::string path = vm["config"].as<std::string>();
      std::ifstream in(path);
      if (!in) throw InputError("cannot read --config file '" + path + "'");
      po::store(po::parse_config_file(in, all), vm);
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string(e.what()));
  }
  if (vm.count("help")) {
    std::cout << "usage: ascat " << command << " [options]" << operands(positional) << "\n" << all << "\n";
    return false;
  }
  return true;
}

}  // namespace

bool parse_command(const std::string& command, const po::options_description& d,
                   const std::vector<std::string>& args, po::variables_map& vm) {
  return parse_command_impl(command, d, nullptr, args, vm);
}

bool parse_command(const std::string& command, const po::options_description& d,
                   const po::positional_options_description& positional,
                   const std::vector<std::string>& args, po::variables_map& vm) {
  return parse_command_impl(command, d, &positional, args, vm);
}

}  // namespace ascat::cli
