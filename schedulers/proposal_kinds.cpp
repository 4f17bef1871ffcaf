#include "schedulers/proposal_kinds.hpp"

#include <algorithm>

namespace ascat {

std::vector<Point> coincidence_destinations(const std::vector<Distribution>& alternatives) {
  std::vector<Point> us;
  for (const Distribution& d : alternatives) {
    for (const Outcome& o : d.outcomes) {
      if (!o.destination.is_zero()) us.push_back(o.destination);
    }
  }
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end()), us.end());
  return us;
}

Frame frame_factor(const FrameLayout& layout, const FrameKind& k, const std::vector<Point>& destinations,
                   const std::vector<Rational>& scales) {
  static const Point kTurn[kFrameTurns] = {{Rational(1), Rational(0)}, {Rational(0), Rational(1)},
                                           {Rational(-1), Rational(0)}, {Rational(0), Rational(-1)}};
  Point w(Rational(1), Rational(0));
  bool mirrored = false;
  if (k.base > 0) {
    // For a blind robot (and any view a frame does not change) the frame z
    // sends the local outcome u to p + z u, so z = (t - p)/u puts it on t;
    // the mirrored frame sends u to p + z conj(u).
    const Point& u = destinations[(k.base - 1) / layout.hands()];
    mirrored = (k.base - 1) % layout.hands() == 1;
    w = Point(Rational(1), Rational(0)) / (mirrored ? conj(u) : u);
  }
  if (k.flip == 1) mirrored = !mirrored;
  w = w * kTurn[k.turn];
  if (k.scale > 0) w = scales[k.scale - 1] * w;
  return {w, mirrored ? Handedness::mirrored : Handedness::direct};
}

}  // namespace ascat
