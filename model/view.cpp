#include "model/view.hpp"

#include <algorithm>

namespace ascat {

View view_of(const Configuration& c, const Model& m, int k, const Frame& frame) {
  View v;
  v.dimension = m.dimension;
  const Point& p = c[static_cast<std::size_t>(k)].l;
  if (m.weak_local()) {
    // A robot that is merely passing through and paused exactly here counts:
    // the sensor looks at locations, not at idleness.
    bool other = false;
    for (std::size_t i = 0; i < c.size() && !other; ++i) {
      other = static_cast<int>(i) != k && c[i].l == p;
    }
    v.others_here = other;
  }
  if (m.sees()) {
    std::vector<Point> occ;
    occ.reserve(c.size());
    for (const Robot& r : c) occ.push_back(to_local(frame, p, r.l));
    std::sort(occ.begin(), occ.end());
    occ.erase(std::unique(occ.begin(), occ.end()), occ.end());
    v.occupied = std::move(occ);
  }
  return v;
}

}  // namespace ascat
