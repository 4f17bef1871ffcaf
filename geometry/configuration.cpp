#include "geometry/configuration.hpp"

#include <algorithm>

namespace ascat {

std::vector<Point> occupied_locations(const Configuration& c) {
  std::vector<Point> v;
  v.reserve(c.size());
  for (const Robot& r : c) v.push_back(r.l);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

int robots_at(const Configuration& c, const Point& p) {
  return static_cast<int>(std::count_if(c.begin(), c.end(), [&](const Robot& r) { return r.l == p; }));
}

int max_multiplicity(const Configuration& c) {
  std::vector<Point> v;
  v.reserve(c.size());
  for (const Robot& r : c) v.push_back(r.l);
  std::sort(v.begin(), v.end());
  int best = v.empty() ? 0 : 1, run = 1;
  for (std::size_t i = 1; i < v.size(); ++i) {
    run = v[i] == v[i - 1] ? run + 1 : 1;
    best = std::max(best, run);
  }
  return best;
}

bool has_collision(const Configuration& c) { return max_multiplicity(c) > 1; }

bool is_apart(const Configuration& c) {
  return std::all_of(c.begin(), c.end(), [](const Robot& r) { return r.idle(); }) && !has_collision(c);
}

bool on_the_line(const Configuration& c) {
  return std::all_of(c.begin(), c.end(), [](const Robot& r) { return r.l.is_real() && r.d.is_real(); });
}

}  // namespace ascat
