#include "engine/io/start.hpp"

#include "engine/io/file_io.hpp"
#include "engine/io/json_io.hpp"
#include "geometry/errors.hpp"
#include "model/model_rules.hpp"

#include <algorithm>
#include <vector>

namespace ascat {

namespace {

void need_robots(int robots, const std::string& spec) {
  if (robots < 1) throw InputError("--start " + spec + " needs --robots >= 1");
}

Robot idle_at(long x, long y) { return {Point(Rational(x), Rational(y)), Point(Rational(x), Rational(y))}; }

bool is_stacks(const std::string& spec) { return spec.rfind("stacks:", 0) == 0; }

bool is_file(const std::string& spec) {
  return spec.find(".json") != std::string::npos || spec.find('/') != std::string::npos;
}

/// The sizes of `stacks:a,b,...`, checked before anything is built: a spec
/// such as stacks:999999,999999 would otherwise allocate gigabytes before
/// its robot count could be compared with anything.
std::vector<unsigned long> stack_sizes(const std::string& spec) {
  const std::string sizes = spec.substr(7);
  std::vector<unsigned long> v;
  unsigned long total = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = sizes.find(',', start);
    const std::string item = sizes.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // The length test comes before std::stoul, which throws on overflow.
    if (item.empty() || item.size() > 6 || item.find_first_not_of("0123456789") != std::string::npos ||
        std::stoul(item) == 0) {
      throw InputError("malformed stack size '" + excerpt(item) + "' in --start " + excerpt(spec));
    }
    total += std::stoul(item);
    if (total > static_cast<unsigned long>(kMaxRobots)) {
      throw InputError("--start " + excerpt(spec) + " has more than " + std::to_string(kMaxRobots) + " robots");
    }
    v.push_back(std::stoul(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return v;
}

/// Reads a start file.  read_input_file() comes first so that a directory,
/// a FIFO or a device is reported as such, under the option's name, and a
/// FIFO without a writer cannot block the run.
Configuration read_start_file(const std::string& spec) {
  read_input_file(spec, "--start file");
  Configuration c = read_configuration_file(spec);
  if (c.size() > static_cast<std::size_t>(kMaxRobots)) {
    throw InputError("--start file '" + spec + "' has " + std::to_string(c.size()) + " robots, more than " +
                     std::to_string(kMaxRobots));
  }
  return c;
}

}  // namespace

std::optional<int> start_robot_count(const std::string& spec) {
  if (is_stacks(spec)) {
    unsigned long total = 0;
    for (const unsigned long n : stack_sizes(spec)) total += n;
    return static_cast<int>(total);
  }
  if (spec == "together" || spec == "line" || spec == "random") return std::nullopt;
  if (is_file(spec)) return static_cast<int>(read_start_file(spec).size());
  return std::nullopt;  // make_start() reports the unknown spelling
}

Configuration make_start(const std::string& spec, int robots, const Model& model, Rng& rng) {
  Configuration c;
  if (robots > kMaxRobots) {
    throw InputError("--robots must be between 1 and " + std::to_string(kMaxRobots) + ", not " +
                     std::to_string(robots));
  }
  if (spec == "together") {
    need_robots(robots, spec);
    c.assign(static_cast<std::size_t>(robots), idle_at(0, 0));
  } else if (spec == "line") {
    need_robots(robots, spec);
    for (int i = 0; i < robots; ++i) c.push_back(idle_at(i, 0));
  } else if (is_stacks(spec)) {
    const std::vector<unsigned long> sizes = stack_sizes(spec);
    unsigned long total = 0;
    for (const unsigned long n : sizes) total += n;
    if (robots > 0 && total != static_cast<unsigned long>(robots)) {
      throw InputError("--start " + excerpt(spec) + " has " + std::to_string(total) + " robots, but --robots is " +
                       std::to_string(robots));
    }
    for (std::size_t j = 0; j < sizes.size(); ++j) {
      for (unsigned long i = 0; i < sizes[j]; ++i) c.push_back(idle_at(static_cast<long>(j), 0));
    }
  } else if (spec == "random") {
    need_robots(robots, spec);
    const std::uint64_t g = static_cast<std::uint64_t>(std::max(1, robots / 2)) + 1;
    for (int i = 0; i < robots; ++i) {
      const long x = static_cast<long>(rng.uniform(g));
      const long y = model.dimension == 1 ? 0 : static_cast<long>(rng.uniform(g));
      c.push_back(idle_at(x, y));
    }
  } else if (is_file(spec)) {
    c = read_start_file(spec);
    if (robots > 0 && static_cast<int>(c.size()) != robots) {
      throw InputError("--start file '" + spec + "' has " + std::to_string(c.size()) +
                       " robots, but --robots is " + std::to_string(robots));
    }
  } else {
    throw InputError("unknown --start '" + excerpt(spec) +
                     "' (expected together, line, stacks:a,b,..., random or a .json file)");
  }
  if (const auto e = check_configuration(c, model)) {
    // A path is shown whole, so that the user can find the file; a long
    // stacks: list is cut.
    throw InputError("--start " + (is_file(spec) ? spec : excerpt(spec)) + ": " + *e);
  }
  return c;
}

}  // namespace ascat
