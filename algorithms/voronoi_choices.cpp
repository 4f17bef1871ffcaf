#include "algorithms/voronoi_choices.hpp"

#include "algorithms/u_sequence.hpp"
#include "geometry/rational_sqrt.hpp"

namespace ascat {

Requirements voronoi_requirements() {
  Requirements r;
  r.dimensions = {1, 2};
  r.vision = Vision::locations;
  r.multiplicity = Multiplicity::none;
  r.defaults = Model{2, Vision::locations, Multiplicity::none, Moves::rigid, Rational(0)};
  return r;
}

std::optional<Rational> nearest_squared_distance(const View& view) {
  std::optional<Rational> m2;
  for (const Point& q : view.occupied.value()) {
    if (q.is_zero()) continue;
    if (!m2 || norm2(q) < *m2) m2 = norm2(q);
  }
  return m2;
}

Rational voronoi_radius(const View& view) {
  const auto m2 = nearest_squared_distance(view);
  return m2 ? sqrt_lower_bound(*m2 / 9) : Rational(1);
}

Point voronoi_direction(std::size_t k, int dimension) {
  if (dimension == 1) {
    const Rational x(1, static_cast<unsigned long>(k / 2 + 1));
    return k % 2 == 0 ? Point(x, Rational(0)) : Point(Rational(-x), Rational(0));
  }
  static const auto circle = make_u_sequence("circle");
  return circle->at(k);
}

}  // namespace ascat
