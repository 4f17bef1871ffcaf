// The catalogue of algorithms: the built-in ones of algorithms.def, then
// those registered at run time.  `ascat algorithms` prints it; the command line
// offers the union of its parameters.
#include "algorithms/algorithm.hpp"
#include "algorithms/plugin_source.hpp"

#include "geometry/errors.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>
#include <stdexcept>

namespace ascat {

// Each built-in algorithm's file defines its entry; the list names it once.
#define ASCAT_ALGORITHM(name) AlgorithmEntry name##_entry();
#include "algorithms/algorithms.def"
#undef ASCAT_ALGORITHM

namespace {

/// The built-in algorithms, in the order `ascat algorithms` lists them.
std::vector<AlgorithmEntry> built_in() {
  return {
#define ASCAT_ALGORITHM(name) name##_entry(),
#include "algorithms/algorithms.def"
#undef ASCAT_ALGORITHM
  };
}

/// A parameter name must be usable as an option (`--name`) and as an INI
/// key.
bool valid_parameter_name(const std::string& s) {
  if (s.empty() || !std::islower(static_cast<unsigned char>(s.front()))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-';
  });
}

/// Throws std::invalid_argument when `e` cannot join `catalogue`.
void check_entry(const AlgorithmEntry& e, const std::vector<AlgorithmEntry>& catalogue) {
  const std::string who = "algorithm entry '" + e.name + "': ";
  if (e.name.empty()) throw std::invalid_argument("algorithm entry without a name");
  for (const AlgorithmEntry& other : catalogue) {
    if (other.name == e.name) throw std::invalid_argument(who + "the name is taken");
  }
  if (!e.make) throw std::invalid_argument(who + "no factory");
  for (std::size_t i = 0; i < e.parameters.size(); ++i) {
    const Parameter& p = e.parameters[i];
    if (!valid_parameter_name(p.name)) throw std::invalid_argument(who + "malformed parameter name '" + p.name + "'");
    if (p.help.empty() || shown_values(p).empty()) {
      throw std::invalid_argument(who + "parameter '" + p.name + "' without help or values");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (e.parameters[j].name == p.name) throw std::invalid_argument(who + "parameter '" + p.name + "' twice");
    }
    if (p.default_value && !p.choices.empty() &&
        std::find(p.choices.begin(), p.choices.end(), *p.default_value) == p.choices.end()) {
      throw std::invalid_argument(who + "the default of '" + p.name + "' is not one of its choices");
    }
  }
}

/// A source's prefix: what comes before the first ':' of a name.
bool valid_prefix(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
}

/// The catalogue and the lock that guards it.  The built-in entries pass
/// the same checks as registered ones, so that a slip in a declaration
/// fails on the first use of the catalogue, in every test.
struct Catalogue {
  std::mutex lock;
  std::vector<AlgorithmEntry> entries;
  std::map<std::string, AlgorithmSource> sources;  // by prefix

  Catalogue() {
    for (AlgorithmEntry& e : built_in()) {
      check_entry(e, entries);
      entries.push_back(std::move(e));
    }
    sources.emplace("plugin", plugin_source());
  }
};

Catalogue& catalogue() {
  static Catalogue c;
  return c;
}

}  // namespace

void register_algorithm(AlgorithmEntry entry) {
  Catalogue& c = catalogue();
  const std::lock_guard<std::mutex> guard(c.lock);
  check_entry(entry, c.entries);
  c.entries.push_back(std::move(entry));
}

void check_algorithm_entry(const AlgorithmEntry& entry) { check_entry(entry, {}); }

std::vector<AlgorithmEntry> algorithm_catalogue() {
  Catalogue& c = catalogue();
  const std::lock_guard<std::mutex> guard(c.lock);
  return c.entries;
}

void register_algorithm_source(AlgorithmSource source) {
  if (!valid_prefix(source.prefix)) throw std::invalid_argument("algorithm source with a malformed prefix '" + source.prefix + "'");
  if (!source.resolve) throw std::invalid_argument("algorithm source '" + source.prefix + "' without a resolver");
  Catalogue& c = catalogue();
  const std::lock_guard<std::mutex> guard(c.lock);
  // A catalogue name never holds ':', but a source must not shadow one that
  // a future entry could spell like its prefix either.
  for (const AlgorithmEntry& e : c.entries) {
    if (e.name == source.prefix) throw std::invalid_argument("algorithm source '" + source.prefix + "' shadows an algorithm");
  }
  c.sources[source.prefix] = std::move(source);
}

std::vector<AlgorithmSource> algorithm_sources() {
  Catalogue& c = catalogue();
  const std::lock_guard<std::mutex> guard(c.lock);
  std::vector<AlgorithmSource> out;
  for (const auto& [prefix, s] : c.sources) out.push_back(s);
  return out;
}

AlgorithmEntry find_algorithm(const std::string& name) {
  // Lookups run on copies, outside the lock: a source may take its time (it
  // loads a file) and may itself look at the catalogue.
  const std::vector<AlgorithmEntry> entries = algorithm_catalogue();
  for (const AlgorithmEntry& e : entries) {
    if (e.name == name) return e;
  }
  const std::vector<AlgorithmSource> sources = algorithm_sources();
  const std::size_t colon = name.find(':');
  if (colon != std::string::npos) {
    for (const AlgorithmSource& s : sources) {
      if (s.prefix == name.substr(0, colon)) {
        AlgorithmEntry e = s.resolve(name.substr(colon + 1));
        e.name = name;
        return e;
      }
    }
  }
  std::string names;
  for (const AlgorithmEntry& e : entries) names += (names.empty() ? "" : ", ") + e.name;
  for (const AlgorithmSource& s : sources) names += ", " + s.usage;
  throw InputError("unknown algorithm '" + excerpt(name) + "' (known: " + names + ")");
}

std::unique_ptr<Algorithm> make_algorithm(const AlgorithmSpec& spec) {
  // The factory runs on a copy, outside the lock: it may take its time (a
  // long --u) and may itself look at the catalogue.
  return make_algorithm(find_algorithm(spec.name), spec);
}

}  // namespace ascat
