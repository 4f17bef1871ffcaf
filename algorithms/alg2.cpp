#include "algorithms/alg2.hpp"

namespace ascat {

namespace {

class Alg2 final : public Algorithm {
public:
  AlgorithmSpec spec() const override { return {"alg2", {}, 0}; }

  Requirements requirements() const override {
    Requirements r;
    r.dimensions = {1};
    r.vision = Vision::locations;
    r.multiplicity = Multiplicity::weak_local;
    r.defaults = Model{1, Vision::locations, Multiplicity::weak_local, Moves::flexible, Rational(0)};
    return r;
  }

  // With another location in sight the step is a third of a seen distance,
  // in both directions with probability 1/2: any frame (a non-zero real z)
  // gives the same two global destinations.  Alone in sight, the unit step
  // scales with the frame.
  bool frame_invariant(const View& view) const override {
    if (!view.others_here.value_or(true)) return true;
    return view.occupied.value().size() > 1;
  }

  // A robot alone stays, at any size; with another location in sight the
  // step u/3 is a third of a seen distance, so it grows with the view.  The
  // unit step of a robot that sees nobody else does not (but that view,
  // the origin alone, has one size only).
  bool scales_with_view(const View& view) const override { return frame_invariant(view); }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // Lines 1-2: a robot with no other robot at its position does nothing.
    // The bit is always there in a model check_model() accepted; reading a
    // missing bit as "not alone" keeps the robot active rather than frozen.
    if (!view.others_here.value_or(true)) return {stay()};
    const std::vector<Point>& occupied = view.occupied.value();

    // Lines 4-6: every robot is on the robot's own location.  The unit
    // distance is the one of the robot's frame, i.e. the point 1 of the view.
    Rational step(1);
    if (occupied.size() > 1) {
      // Lines 8-10: u is the distance to the nearest other occupied
      // location.  On the line a distance is |x|, a rational, so u/3 is
      // exact and no rationalisation is needed.
      bool first = true;
      Rational u(0);
      for (const Point& q : occupied) {
        if (q.is_zero()) continue;
        const Rational d = abs_value(q.x);
        if (first || d < u) u = d;
        first = false;
      }
      step = u / 3;
    }
    // rbit() = 0: right (the positive direction of the frame); 1: left.
    Distribution d;
    add_merged(d, {Rational(1, 2), Point(step, Rational(0)), Rational(1)});
    add_merged(d, {Rational(1, 2), Point(Rational(-step), Rational(0)), Rational(1)});
    return {d};
  }
};

}  // namespace

AlgorithmEntry alg2_entry() {
  return {"alg2", "Algorithm 2 (Section 5.1): flexible scattering on the line, steps u/3",
          "vision + weak-local", "1", {},
          [](const AlgorithmSpec&) -> std::unique_ptr<Algorithm> { return std::make_unique<Alg2>(); }};
}

std::unique_ptr<Algorithm> make_alg2(const AlgorithmSpec& spec) { return make_algorithm(alg2_entry(), spec); }

}  // namespace ascat
