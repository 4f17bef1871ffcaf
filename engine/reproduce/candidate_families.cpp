#include "engine/reproduce/candidate_families.hpp"

#include <utility>

namespace ascat {

namespace {

/// An evenly spread subset of `all`: index i * size / limit for i < limit,
/// so the first member is always kept and the choice depends only on the
/// family and the limit (the same subset on every run).
std::vector<std::vector<std::string>> thin(std::vector<std::vector<std::string>> all, FamilySize size) {
  if (size.limit == 0 || all.size() <= size.limit) return all;
  std::vector<std::vector<std::string>> kept;
  for (std::size_t i = 0; i < size.limit; ++i) kept.push_back(std::move(all[i * all.size() / size.limit]));
  return kept;
}

std::vector<std::string> table_member(const std::vector<std::pair<std::string, std::string>>& outcomes) {
  std::string spec;
  for (const auto& [p, x] : outcomes) spec += (spec.empty() ? "" : ";") + p + ":" + x;
  return {"--algorithm", "table", "--outcomes", spec};
}

}  // namespace

std::vector<std::vector<std::string>> blind_table_family(int dimension, bool wide, FamilySize size) {
  std::vector<std::string> grid;
  if (dimension == 1) {
    grid = {"-1,0", "0,0", "1,0", "2,0"};
    if (wide) grid.insert(grid.end(), {"-2,0", "3,0"});
  } else {
    grid = {"0,0", "1,0", "0,1", "-1,0", "1,1"};
    if (wide) grid.insert(grid.end(), {"0,-1", "2,1"});
  }
  const std::size_t g = grid.size();
  std::vector<std::vector<std::string>> all;
  // Two outcomes: the even split, then 1/3-2/3 in both orders.
  for (std::size_t a = 0; a < g; ++a) {
    for (std::size_t b = a + 1; b < g; ++b) {
      all.push_back(table_member({{"1/2", grid[a]}, {"1/2", grid[b]}}));
      all.push_back(table_member({{"1/3", grid[a]}, {"2/3", grid[b]}}));
      all.push_back(table_member({{"2/3", grid[a]}, {"1/3", grid[b]}}));
    }
  }
  // Three outcomes: uniform, then each outcome in turn taking one half.
  for (std::size_t a = 0; a < g; ++a) {
    for (std::size_t b = a + 1; b < g; ++b) {
      for (std::size_t c = b + 1; c < g; ++c) {
        all.push_back(table_member({{"1/3", grid[a]}, {"1/3", grid[b]}, {"1/3", grid[c]}}));
        all.push_back(table_member({{"1/2", grid[a]}, {"1/4", grid[b]}, {"1/4", grid[c]}}));
        all.push_back(table_member({{"1/4", grid[a]}, {"1/2", grid[b]}, {"1/4", grid[c]}}));
        all.push_back(table_member({{"1/4", grid[a]}, {"1/4", grid[b]}, {"1/2", grid[c]}}));
      }
    }
  }
  return thin(std::move(all), size);
}

std::vector<std::vector<std::string>> nearest_family(FamilySize size) {
  const char* fractions[] = {"1/4", "1/3", "1/2", "2/3", "1"};
  const std::pair<const char*, const char*> masses[] = {{"1/2", "1/2"}, {"1/3", "1/3"}, {"1/4", "3/4"},
                                                        {"3/4", "1/4"}, {"1", "0"},     {"0", "1"}};
  std::vector<std::vector<std::string>> all;
  for (const char* f : fractions) {
    for (const auto& [p, q] : masses) {
      all.push_back({"--algorithm", "nearest", "--fraction", f, "--toward", p, "--away", q, "--step", "fraction"});
    }
  }
  for (const auto& [p, q] : masses) {
    all.push_back({"--algorithm", "nearest", "--fraction", "1", "--toward", p, "--away", q, "--step", "unit"});
  }
  return thin(std::move(all), size);
}

std::string describe_member(const std::vector<std::string>& member) {
  // "--algorithm NAME" first, then "key=value" for every other option, but
  // a table reads best as its outcome list alone.
  std::string out;
  for (std::size_t i = 0; i + 1 < member.size(); i += 2) {
    const std::string key = member[i].rfind("--", 0) == 0 ? member[i].substr(2) : member[i];
    if (key == "algorithm") out += member[i + 1];
    else if (key == "outcomes") out += " " + member[i + 1];
    else out += " " + key + "=" + member[i + 1];
  }
  return out;
}

}  // namespace ascat
