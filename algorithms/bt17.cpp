#include "algorithms/bt17.hpp"

#include "geometry/errors.hpp"
#include "geometry/rational_sqrt.hpp"

namespace ascat {

namespace {

// The j-th direction: a rational point of the unit circle in the plane, a
// point of [-1, 1] \ {0} on the line.  Pairwise distinct for distinct j and
// never the origin, so the f destinations are distinct.
Point direction(std::size_t j, int dimension) {
  if (dimension == 1) {
    const Rational x(1, static_cast<unsigned long>(j / 2 + 1));
    return j % 2 == 0 ? Point(x, Rational(0)) : Point(Rational(-x), Rational(0));
  }
  const Rational t(1, static_cast<unsigned long>(j + 1));
  const Rational d = 1 + t * t;
  return {(1 - t * t) / d, 2 * t / d};
}

long ceil_log2(std::size_t k) {
  long b = 0;
  while ((std::size_t{1} << b) < k) ++b;
  return b;
}

class Bt17 final : public Algorithm {
public:
  AlgorithmSpec spec() const override { return {"bt17", {}, 0}; }

  Requirements requirements() const override {
    Requirements r;
    r.dimensions = {1, 2};
    r.vision = Vision::locations;
    r.multiplicity = Multiplicity::none;
    r.defaults = Model{2, Vision::locations, Multiplicity::none, Moves::rigid, Rational(0)};
    return r;
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // A robot whose bit says it is alone stays; without the bit it cannot
    // know and draws, as in the original SSYNC algorithm.
    if (view.others_here.has_value() && !*view.others_here) return {stay()};
    const std::vector<Point>& occupied = view.occupied.value();
    // f grows with what the robot sees, never with n, which it does not know.
    const std::size_t f = occupied.size() + 1;

    bool any = false;
    Rational m2(0);
    for (const Point& q : occupied) {
      if (q.is_zero()) continue;
      if (!any || norm2(q) < m2) m2 = norm2(q);
      any = true;
    }
    // Why strictly inside the Voronoi cell V = {x : |x| < |x - q|, q in O}:
    // s^2 <= m^2/9 makes |s u(j)| <= m/3, and for q in O, |x - q| >= |q| -
    // |x| >= 2m/3 > |x|.  With O empty the cell is the whole space and the
    // frame's unit is as good a scale as any.
    const Rational s = any ? sqrt_lower_bound(m2 / 9) : Rational(1);

    const Rational p(1, static_cast<unsigned long>(f));
    const Rational coins(ceil_log2(f));
    Distribution d;
    add_merged(d, {p, Point{}, coins});
    for (std::size_t j = 0; j + 1 < f; ++j) add_merged(d, {p, s * direction(j, view.dimension), coins});
    return {d};
  }
};

}  // namespace

std::unique_ptr<Algorithm> make_bt17(const AlgorithmSpec& spec) {
  if (!spec.params.empty()) {
    throw InputError("algorithm 'bt17' has no parameter '" + spec.params.begin()->first + "'");
  }
  return std::make_unique<Bt17>();
}

}  // namespace ascat
