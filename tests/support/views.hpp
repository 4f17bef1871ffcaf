#pragma once
// A vision robot's view built by hand, shared by the algorithm tests.
#include "model/view.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace ascat::test {

/// The view of a robot at the origin that sees `others` (local
/// coordinates), with the weak local bit `bit` when given.
inline View make_view(std::vector<Point> others, std::optional<bool> bit, int dimension = 2) {
  others.push_back(Point{});
  std::sort(others.begin(), others.end());
  others.erase(std::unique(others.begin(), others.end()), others.end());
  View v;
  v.dimension = dimension;
  v.others_here = bit;
  v.occupied = others;
  return v;
}

}  // namespace ascat::test
