#include "engine/search/robot_subsets.hpp"

#include <algorithm>
#include <cassert>

namespace ascat {

std::vector<std::vector<int>> fewest_robots_first(const Configuration& start) {
  const std::size_t n = start.size();
  assert(n >= 1 && n <= 20);
  // The previous robot with the same start state, if any: a subset may hold
  // a robot only together with that one, which keeps the first ones of each
  // class.
  std::vector<int> previous(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i; j-- > 0;) {
      if (start[j].l == start[i].l && start[j].d == start[i].d) {
        previous[i] = static_cast<int>(j);
        break;
      }
    }
  }
  std::vector<std::uint32_t> masks;
  for (std::uint32_t mask = 1; mask < (std::uint32_t{1} << n); ++mask) {
    bool first_ones = true;
    for (std::size_t i = 0; i < n && first_ones; ++i) {
      if ((mask >> i & 1) && previous[i] >= 0 && !(mask >> previous[i] & 1)) first_ones = false;
    }
    if (first_ones) masks.push_back(mask);
  }
  std::vector<std::vector<int>> out;
  for (const std::uint32_t mask : masks) {
    std::vector<int> s;
    for (std::size_t i = 0; i < n; ++i) if (mask >> i & 1) s.push_back(static_cast<int>(i));
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const std::vector<int>& a, const std::vector<int>& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  return out;
}

}  // namespace ascat
