#include "cli/common_options.hpp"

#include "engine/io/file_io.hpp"
#include "engine/io/start.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace ascat::cli {

namespace {

/// One option of the command line for the parameters of that name.
struct ParameterOption {
  std::string name;
  std::string help;  ///< "alg1: u sequence circle|alternating|...", one part per wording
};

/// The union of the parameters of `catalogue`: one option per name, in the
/// order of the first declaration.  Algorithms that declare a name with the
/// same help and values share one part of the help ("a, b: ..."); another
/// wording adds a part ("a: ...; b: ...").
std::vector<ParameterOption> parameter_options(const std::vector<AlgorithmEntry>& catalogue) {
  struct Wording {
    std::string algorithms, text;
  };
  std::vector<std::string> names;
  std::map<std::string, std::vector<Wording>> wordings;
  for (const AlgorithmEntry& e : catalogue) {
    for (const Parameter& p : e.parameters) {
      std::vector<Wording>& w = wordings[p.name];
      if (w.empty()) names.push_back(p.name);
      const std::string text = p.help + " " + shown_values(p);
      const auto same = std::find_if(w.begin(), w.end(), [&](const Wording& x) { return x.text == text; });
      if (same == w.end()) w.push_back({e.name, text});
      else same->algorithms += ", " + e.name;
    }
  }
  std::vector<ParameterOption> options;
  for (const std::string& name : names) {
    std::string help;
    for (const Wording& w : wordings[name]) help += (help.empty() ? "" : "; ") + w.algorithms + ": " + w.text;
    options.push_back({name, help});
  }
  return options;
}

/// The parameters given in `vm`: the options of the catalogue's parameters
/// and the NAME=VALUE pairs of --param.  Throws InputError for one that the
/// algorithm does not take, a --param without '=', or a parameter given
/// twice; an unknown algorithm fails in find_algorithm(), which lists the
/// known ones.
std::map<std::string, std::string> given_parameters(const po::variables_map& vm, const AlgorithmEntry& chosen) {
  // `as_option`: the parameter came as --NAME, and the message spells the
  // parameters that way; otherwise as --param NAME=VALUE.
  const auto check_taken = [&](const std::string& name, bool as_option) {
    if (std::any_of(chosen.parameters.begin(), chosen.parameters.end(), [&](const Parameter& p) { return p.name == name; })) {
      return;
    }
    std::string takes;
    for (const Parameter& p : chosen.parameters) takes += std::string(takes.empty() ? "" : ", ") + (as_option ? "--" : "") + p.name;
    throw InputError((as_option ? "--" + name : "--param " + excerpt(name) + "=...: '" + excerpt(name) + "'") +
                     " is not a parameter of algorithm '" + excerpt(chosen.name, 80) + "' (it takes " +
                     (takes.empty() ? "none" : takes) + "; see ascat algorithms)");
  };
  std::map<std::string, std::string> params;
  for (const ParameterOption& o : parameter_options(algorithm_catalogue())) {
    if (!vm.count(o.name)) continue;
    check_taken(o.name, true);
    params[o.name] = vm[o.name].as<std::string>();
  }
  if (vm.count("param")) {
    for (const std::string& pair : vm["param"].as<std::vector<std::string>>()) {
      const std::size_t eq = pair.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw InputError("--param must be NAME=VALUE, not '" + excerpt(pair) + "'");
      }
      const std::string name = pair.substr(0, eq);
      check_taken(name, false);
      if (!params.emplace(name, pair.substr(eq + 1)).second) {
        throw InputError("--param: parameter '" + excerpt(name) + "' is given twice");
      }
    }
  }
  return params;
}

}  // namespace

void add_algorithm_options(po::options_description& d) {
  d.add_options()
      ("algorithm", po::value<std::string>()->default_value("alg1"), "algorithm name (see `ascat algorithms`)");
  for (const ParameterOption& o : parameter_options(algorithm_catalogue())) {
    d.add_options()(o.name.c_str(), po::value<std::string>(), o.help.c_str());
  }
  d.add_options()
      ("param", po::value<std::vector<std::string>>()->composing(),
       "NAME=VALUE: a parameter of the algorithm, the only way to give those of a Python rule or a plug-in "
       "(repeatable)")
      ("rule-timeout", po::value<double>()->default_value(60),
       "seconds one answer of a Python rule may take (0: no limit); a slower one stops the run with exit status 2")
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
  if (vm.count("start")) {
    // Stacks and start files say how many robots there are; --robots then
    // only has to agree when it is given.  The count comes without building
    // the configuration, so that an oversized stack fails at once, blamed
    // on --start.
    const std::optional<int> n = start_robot_count(vm["start"].as<std::string>());
    if (n && vm["robots"].defaulted()) s.robots = *n;
  }
  if (s.robots < 1 || s.robots > kMaxRobots) {
    throw InputError("--robots must be between 1 and " + std::to_string(kMaxRobots) + ", not " +
                     std::to_string(s.robots));
  }
  spec.robots = s.robots;
  spec.call_timeout = vm["rule-timeout"].as<double>();
  const AlgorithmEntry entry = find_algorithm(spec.name);
  spec.params = given_parameters(vm, entry);
  s.algorithm = make_algorithm(entry, spec);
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
  s.expansion.max_outcomes = static_cast<std::size_t>(unsigned_option(vm, "max-outcomes", 1, kMaxOutcomes));
  return s;
}

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

std::uint64_t unsigned_option(const po::variables_map& vm, const std::string& name, std::uint64_t min,
                              std::uint64_t max) {
  const boost::any& a = vm[name].value();
  std::uint64_t x = 0;
  if (const auto* p = boost::any_cast<unsigned long>(&a)) x = *p;
  else if (const auto* q = boost::any_cast<unsigned long long>(&a)) x = *q;
  else if (const auto* r = boost::any_cast<unsigned>(&a)) x = *r;
  else throw std::logic_error("--" + name + " is not an unsigned option");
  if (x < min || x > max) {
    throw InputError("--" + name + " must be between " + std::to_string(min) + " and " + std::to_string(max) +
                     ", not " + std::to_string(x));
  }
  return x;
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

/// The largest value of the unsigned option type behind `semantic`, or 0
/// when the option is not of an unsigned integer type.
std::uint64_t unsigned_max(const po::value_semantic* semantic) {
  if (dynamic_cast<const po::typed_value<unsigned long>*>(semantic)) return std::numeric_limits<unsigned long>::max();
  if (dynamic_cast<const po::typed_value<unsigned long long>*>(semantic)) {
    return std::numeric_limits<unsigned long long>::max();
  }
  if (dynamic_cast<const po::typed_value<unsigned>*>(semantic)) return std::numeric_limits<unsigned>::max();
  return 0;
}

/// Checks the raw text of every unsigned and floating option before Boost
/// converts it.  Boost reads "-3" into an unsigned type by wrapping it to
/// 2^64 - 3, and reads "nan" and "inf" as doubles; both would run with a
/// value nobody asked for.  Every floating option is a duration in
/// seconds, so a negative one is as meaningless.
void check_numbers(const po::options_description& all, const po::parsed_options& parsed, const std::string& where) {
  for (const po::option& o : parsed.options) {
    if (o.string_key.empty()) continue;
    const po::option_description* desc = all.find_nothrow(o.string_key, false);
    if (desc == nullptr) continue;  // Boost reports the unknown option
    const po::value_semantic* semantic = desc->semantic().get();
    const std::string name = "--" + o.string_key;
    for (const std::string& t : o.value) {
      if (const std::uint64_t max = unsigned_max(semantic)) {
        if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) {
          throw InputError(name + " must be a non-negative integer, not '" + excerpt(t) + "'" + where);
        }
        errno = 0;
        const unsigned long long v = std::strtoull(t.c_str(), nullptr, 10);
        if (errno == ERANGE || v > max) {
          throw InputError(name + " is too large: '" + excerpt(t) + "' (at most " + std::to_string(max) + ")" + where);
        }
      } else if (dynamic_cast<const po::typed_value<double>*>(semantic)) {
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        if (t.empty() || end != t.c_str() + t.size()) continue;  // Boost reports the malformed number
        if (!std::isfinite(v)) throw InputError(name + " must be a finite number, not '" + excerpt(t) + "'" + where);
        if (v < 0) throw InputError(name + " must be >= 0, not '" + excerpt(t) + "'" + where);
      }
    }
  }
}

/// Gives each operand the name of its position, as Boost would with a
/// positional description, but names the first operand too many in the
/// message: Boost's own message ("too many positional options") does not
/// say which, and without a description Boost drops operands silently.
void name_operands(po::parsed_options& parsed, const std::string& command,
                   const po::positional_options_description* positional) {
  const unsigned max = positional == nullptr ? 0 : positional->max_total_count();
  unsigned position = 0;
  for (po::option& o : parsed.options) {
    if (o.position_key < 0 || !o.string_key.empty()) continue;
    if (position >= max) {
      const std::string token = o.original_tokens.empty() ? std::string() : o.original_tokens.front();
      throw InputError("unexpected argument '" + excerpt(token) + "' (ascat " + command +
                       (max == 0   ? " takes no operands"
                        : max == 1 ? " takes one operand"
                                   : " takes at most " + std::to_string(max) + " operands") +
                       "; see ascat " + command + " --help)");
    }
    o.string_key = positional->name_for_position(position++);
  }
}

bool is_ini_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') return false;
  }
  return true;
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// Boost's INI reader takes any line in brackets for a section, so a JSON
/// array (a start file or a certificate given as --config by mistake) would
/// be read as one empty section and silently change nothing.  Every line
/// must therefore be blank, a comment, `[section]` or `key = value` with a
/// plain option name.
void check_ini(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string s = trim(line.substr(0, line.find('#')));
    bool ok = s.empty();
    if (!ok && s.front() == '[') {
      ok = s.size() >= 2 && s.back() == ']' && is_ini_name(trim(s.substr(1, s.size() - 2)));
    } else if (!ok) {
      const std::size_t eq = s.find('=');
      ok = eq != std::string::npos && is_ini_name(trim(s.substr(0, eq)));
    }
    for (const char c : line) ok = ok && (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\r');
    if (!ok) {
      throw InputError("--config file '" + path + "': line " + std::to_string(n) + " '" + excerpt(line) +
                       "' is not 'key = value', '[section]' or a comment");
    }
  }
}

/// The placeholders' values of a Boost message (a protected member, read
/// through a pointer to member named in a derived class).
struct BoostSubstitutions : po::error_with_option_name {
  static const std::map<std::string, std::string>& of(const po::error_with_option_name& e) {
    return e.*(&BoostSubstitutions::m_substitutions);
  }
};

/// Boost's text for `e`.  Boost fills its message template by replacing
/// each placeholder (%value%, %option%, ...) until none is left, so a value
/// that itself holds a placeholder (`--robots=1%value%`) would loop for
/// ever: the message is built from a copy whose values have each '%'
/// replaced by '?'.
std::string boost_text(const po::error& e) {
  const auto* named = dynamic_cast<const po::error_with_option_name*>(&e);
  if (!named) return e.what();
  po::error_with_option_name copy(*named);
  for (const auto& [key, value] : BoostSubstitutions::of(*named)) {
    std::string v = value;
    std::replace(v.begin(), v.end(), '%', '?');
    copy.set_substitute(key, v);
  }
  return copy.what();
}

/// Boost's message for a rejected option, safe to print on one line: it
/// quotes the user's text ('...') in full, control characters included, so
/// each quoted part is cut to an excerpt and the whole to a readable length.
std::string boost_message(const po::error& e) {
  const std::string m = boost_text(e);
  std::string out;
  std::size_t begin = 0;
  for (bool quoted = false;; quoted = !quoted) {
    const std::size_t end = m.find('\'', begin);
    const std::string_view part(m.data() + begin, (end == std::string::npos ? m.size() : end) - begin);
    out += excerpt(part, quoted ? 40 : 200);
    if (end == std::string::npos) break;
    out += '\'';
    begin = end + 1;
  }
  return excerpt(out, 400);
}

bool parse_command_impl(const std::string& command, const po::options_description& d,
                        const po::positional_options_description* positional,
                        const std::vector<std::string>& args, po::variables_map& vm) {
  po::options_description all(d);
  all.add_options()("help,h", "this help")("config", po::value<std::string>(), "INI file of options");
  try {
    po::command_line_parser parser(args);
    parser.options(all);
    po::parsed_options cmdline = parser.run();
    name_operands(cmdline, command, positional);
    check_numbers(all, cmdline, "");
    po::store(cmdline, vm);
  } catch (const po::error& e) {
    throw InputError(boost_message(e));
  }
  if (vm.count("config")) {
    const std::string path = vm["config"].as<std::string>();
    const std::string where = " (in --config file '" + path + "')";
    // Read whole through read_input_file(), so that a directory or a FIFO is
    // refused (an ifstream opens a directory and reads nothing, and blocks
    // on a FIFO without a writer), then parsed from memory.
    const std::string text = read_input_file(path, "--config file");
    check_ini(text, path);
    std::istringstream in(text);
    try {
      const po::parsed_options file = po::parse_config_file(in, all);
      check_numbers(all, file, where);
      po::store(file, vm);
    } catch (const po::error& e) {
      throw InputError("--config file '" + path + "': " + boost_message(e));
    }
  }
  try {
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(boost_message(e));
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
