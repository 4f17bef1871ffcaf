#include "algorithms/alg3.hpp"

#include "geometry/convex_hull.hpp"
#include "geometry/rational_sqrt.hpp"

#include <cassert>

namespace ascat {

namespace {

// The rotation that stands for pi/10.  An angle whose cosine and sine are
// both rational is needed so that destinations stay rational; the
// Pythagorean rotation ((1 - t^2) + 2ti)/(1 + t^2) with t = 3/19 turns by
// 2 atan(3/19) ~ 17.94 degrees, 0.06 degree short of pi/10.  The proof of
// Section 5.2 only uses that the four directions are theta +- a and
// -theta +- a for one fixed small angle a > 0, which the rational angle keeps.
Point rotation() {
  const Rational t(3, 19);
  const Rational d = 1 + t * t;
  return {(1 - t * t) / d, 2 * t / d};  // = (176 + 57i)/185
}

// The convex hull P of the occupied locations, its centre G and the gauge
// ("homothety ratio") of P about G.
//
// The homothety of P with centre G and ratio lambda is G + lambda (P - G);
// its boundary passes through r exactly when lambda is the gauge of r - G
// with respect to P - G.  For a convex polygon with vertices v_e (CCW) and
// unnormalised outward edge normals n_e, P - G = {x : <n_e, x> <= <n_e,
// v_e - G> for all e}, so the gauge is max_e <n_e, r - G> / <n_e, v_e - G>:
// a rational.  The denominators are positive because G is strictly inside P.
//
// A collinear configuration has a segment [a, b] as hull; its homotheties
// are the segments G + lambda [a - G, b - G] and the gauge is the 1-D one,
// |<r - G, h>| / |h|^2 with h = b - G.  That is the same formula with the two
// "edges" being the endpoints a and b and the normals -h and h, so both
// cases share the code below.
class Hull {
public:
  explicit Hull(const std::vector<Point>& occupied) {
    const std::vector<Point> v = convex_hull(occupied);
    assert(v.size() >= 2);
    // Decision: G is the mean of the hull's vertices.  The paper says "the
    // barycenter of P" without fixing which one; the area centroid is also
    // rational, but the vertex mean is simpler, is defined for a degenerate
    // (segment) hull, and is strictly inside any non-degenerate convex
    // polygon, which is all the algorithm needs.  Both are invariant under
    // similarities, so the choice does not add frame dependence.
    Point sum;
    for (const Point& p : v) sum += p;
    g_ = Rational(1, static_cast<unsigned long>(v.size())) * sum;
    if (v.size() == 2) {
      const Point h = v[1] - g_;
      add_edge(h, v[1]);
      add_edge(-h, v[0]);
    } else {
      for (std::size_t e = 0; e < v.size(); ++e) {
        const Point d = v[(e + 1) % v.size()] - v[e];
        // Rotating a CCW edge by -90 degrees points out of the polygon.
        add_edge(Point(d.y, Rational(-d.x)), v[e]);
      }
    }
  }

  const Point& center() const { return g_; }

  // The gauge lambda_r >= 0 of r (0 at G, 1 on the boundary of P).
  Rational gauge(const Point& r) const {
    Rational best(0);
    for (std::size_t e = 0; e < normals_.size(); ++e) {
      const Rational s = dot(normals_[e], r - g_) / support_[e];
      if (s > best) best = s;
    }
    return best;
  }

  // m^2, m being the smallest distance from G to an edge line of P (to an
  // endpoint for a segment).  For nested homothetic copies of P about G with
  // ratios l < l', the distance between their boundaries is (l' - l) m: the
  // inner copy reaches l h_e towards the line of edge e, whose copy lies at
  // l' h_e, h_e = dist(G, line e), and the nearest pair realises the
  // smallest h_e.  The distance from G to the copy of ratio l is l m.
  const Rational& inradius2() const { return m2_; }

private:
  void add_edge(const Point& n, const Point& vertex) {
    const Rational s = dot(n, vertex - g_);
    assert(sgn(s) > 0);
    // dist(G, line)^2 = <n, v - G>^2 / |n|^2: rational.
    const Rational h2 = s * s / norm2(n);
    if (normals_.empty() || h2 < m2_) m2_ = h2;
    normals_.push_back(n);
    support_.push_back(s);
  }

  Point g_;
  std::vector<Point> normals_;
  std::vector<Rational> support_;
  Rational m2_{0};
};

class Alg3 final : public Algorithm {
public:
  AlgorithmSpec spec() const override { return {"alg3", {}, 0}; }

  Requirements requirements() const override {
    Requirements r;
    r.dimensions = {2};
    r.vision = Vision::locations;
    r.multiplicity = Multiplicity::weak_local;
    r.defaults = Model{2, Vision::locations, Multiplicity::weak_local, Moves::flexible, Rational(0)};
    return r;
  }

  // Gauges and the ratio u^2 / |GA|^2 do not change when the view is
  // scaled, so sigma does not, and the destinations sigma R^(+-1) v grow
  // with GA = v.  Not so for the unit moves of a robot that sees nobody
  // else, nor for a robot on G, whose axis is the frame's e_x.
  bool scales_with_view(const View& view) const override {
    if (!view.others_here.value_or(true)) return true;
    const std::vector<Point>& occupied = view.occupied.value();
    return occupied.size() > 1 && !Hull(occupied).center().is_zero();
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // Lines 1-2: a robot with no other robot on its position does nothing.
    // A missing bit (impossible in a model check_model() accepted) is read
    // as "not alone".
    if (!view.others_here.value_or(true)) return {stay()};
    const std::vector<Point>& occupied = view.occupied.value();
    const Rational quarter(1, 4);
    const Rational two(2);
    Distribution d;

    if (occupied.size() == 1) {
      // Lines 4-6: every robot is here.  One unit of the robot's frame to
      // the East (r1 r2 = 00), North (01), West (10), South (11).
      add_merged(d, {quarter, Point(Rational(1), Rational(0)), two});
      add_merged(d, {quarter, Point(Rational(0), Rational(1)), two});
      add_merged(d, {quarter, Point(Rational(-1), Rational(0)), two});
      add_merged(d, {quarter, Point(Rational(0), Rational(-1)), two});
      return {d};
    }

    // Lines 8-11: A is the origin of the view, P the hull, G its centre,
    // lambda_r the ratio of the homothety H_r through r.
    const Hull hull(occupied);
    const Point& g = hull.center();
    const Rational own = hull.gauge(Point{});

    // Line 12: u = the smallest distance between H_i and another robot's
    // homothety H_j (lambda_j != lambda_i; equal ratios are the same
    // polygon) or G, i.e. m times the smallest of lambda_i and the
    // |lambda_i - lambda_j|.  m is irrational in general, so we keep
    // ratio = u / m (rational) and u^2 = ratio^2 m^2 (rational).
    //
    // Deviation, robot standing on G: lambda_i = 0 and the paper's u would be
    // the distance from H_i = {G} to G, i.e. 0, so the robot would never
    // move and a stack on G would never break.  We drop G from the minimum
    // for that robot: u is the distance from G to the nearest other
    // homothety, m min_j lambda_j (every other location has lambda_j > 0,
    // since only one occupied location is G).
    const bool at_center = g.is_zero();
    Rational ratio = own;  // the distance to G, in units of m
    bool have = !at_center;
    for (const Point& q : occupied) {
      if (q.is_zero()) continue;
      const Rational l = hull.gauge(q);
      if (l == own) continue;
      const Rational gap = abs_value(l - own);
      if (!have || gap < ratio) ratio = gap;
      have = true;
    }
    assert(have && sgn(ratio) > 0);
    const Rational u2 = ratio * ratio * hull.inradius2();

    // Line 13: theta = angle(e_x, GA), with GA = A - G = -g.  We never need
    // theta itself: the unit vector along theta is v / |v|, along -theta it
    // is conj(v) / |v|, and turning by +-a is multiplying by R or conj(R).
    // Deviation, robot standing on G: GA = 0 and theta is undefined; we take
    // theta = 0, the frame's e_x, so the scheduler's frame picks the axis.
    const Point v = at_center ? Point(1) : Point(-g);

    // Line 14: move by u/3.  |R w| = |w|, so the destination sigma R w has
    // length sigma |v|; sigma = sqrt_lower_bound(u^2 / (9 |v|^2)) gives
    // sigma^2 |v|^2 <= u^2 / 9, i.e. a step of at most u/3 (and at least
    // 16/17 of it).  The proof needs the step to stay strictly below the
    // distance to the nearest other homothety (property S), which a shorter
    // step keeps.
    const Rational sigma = sqrt_lower_bound(u2 / (9 * norm2(v)));
    const Point r = rotation();
    const Point rc = conj(r);
    const Point vc = conj(v);
    // r1 r2 = 00: theta + a, 01: theta - a, 10: -theta + a, 11: -theta - a.
    // When v is real (or R v, conj(R) v is), two directions coincide and
    // add_merged sums their probabilities.
    add_merged(d, {quarter, sigma * (r * v), two});
    add_merged(d, {quarter, sigma * (rc * v), two});
    add_merged(d, {quarter, sigma * (r * vc), two});
    add_merged(d, {quarter, sigma * (rc * vc), two});
    return {d};
  }
};

}  // namespace

AlgorithmEntry alg3_entry() {
  return {"alg3", "Algorithm 3 (Section 5.2): flexible scattering in the plane, rationalised",
          "vision + weak-local", "2", {},
          [](const AlgorithmSpec&) -> std::unique_ptr<Algorithm> { return std::make_unique<Alg3>(); }};
}

std::unique_ptr<Algorithm> make_alg3(const AlgorithmSpec& spec) { return make_algorithm(alg3_entry(), spec); }

}  // namespace ascat
