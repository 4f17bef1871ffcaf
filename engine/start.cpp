#include "engine/start.hpp"

#include "engine/json_io.hpp"
#include "engine/model_rules.hpp"
#include "geometry/errors.hpp"

namespace ascat {

namespace {
void need_robots(int robots, const std::string& spec) {
  if (robots < 1) throw InputError("--start " + spec + " needs --robots >= 1");
}
Robot idle_at(long x, long y) { return {Point(Rational(x), Rational(y)), Point(Rational(x), Rational(y))}; }
}  // namespace

Configuration make_start(const std::string& spec, int robots, const Model& model, Rng& rng) {
  Configuration c;
  if (spec == "together") {
    need_robots(robots, spec);
    c.assign(static_cast<std::size_t>(robots), idle_at(0, 0));
  } else if (spec == "line") {
    need_robots(robots, spec);
    for (int i = 0; i < robots; ++i) c.push_back(idle_at(i, 0));
  } else if (spec.rfind("stacks:", 0) == 0) {
    const std::string sizes = spec.substr(7);
    std::size_t start = 0;
    long j = 0;
    while (true) {
      const std::size_t comma = sizes.find(',', start);
      const std::string item = sizes.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      // The length test comes before std::stoul, which throws on overflow.
      if (item.empty() || item.size() > 6 || item.find_first_not_of("0123456789") != std::string::npos ||
          std::stoul(item) == 0) {
        throw InputError("malformed stack size '" + item + "' in --start " + spec);
      }
      for (unsigned long i = 0; i < std::stoul(item); ++i) c.push_back(idle_at(j, 0));
      ++j;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (robots > 0 && static_cast<int>(c.size()) != robots) {
      throw InputError("--start " + spec + " has " + std::to_string(c.size()) + " robots, but --robots is " +
                       std::to_string(robots));
    }
  } else if (spec == "random") {
    need_robots(robots, spec);
    const std::uint64_t g = static_cast<std::uint64_t>(std::max(1, robots / 2)) + 1;
    for (int i = 0; i < robots; ++i) {
      const long x = static_cast<long>(rng.uniform(g));
      const long y = model.dimension == 1 ? 0 : static_cast<long>(rng.uniform(g));
      c.push_back(idle_at(x, y));
    }
  } else if (spec.find(".json") != std::string::npos || spec.find('/') != std::string::npos) {
    c = read_configuration_file(spec);
    if (robots > 0 && static_cast<int>(c.size()) != robots) {
      throw InputError("start file '" + spec + "' has " + std::to_string(c.size()) + " robots, but --robots is " +
                       std::to_string(robots));
    }
  } else {
    throw InputError("unknown --start '" + spec + "' (expected together, line, stacks:a,b,..., random or a .json file)");
  }
  if (const auto e = check_configuration(c, model)) throw InputError("--start " + spec + ": " + *e);
  return c;
}

}  // namespace ascat
