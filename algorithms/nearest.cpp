#include "algorithms/nearest.hpp"

#include "geometry/errors.hpp"
#include "geometry/rational_sqrt.hpp"
#include "geometry/text_io.hpp"

namespace ascat {

namespace {

/// How long a step is.
enum class StepRule {
  fraction,  ///< f times the distance to the nearest other location: scale-free
  unit,      ///< one unit of the robot's frame: an absolute distance
};

struct NearestOptions {
  Rational fraction{1, 3};  ///< f > 0
  Rational toward{1, 2};    ///< p in [0, 1]
  Rational away{1, 2};      ///< a in [0, 1], p + a <= 1
  StepRule step = StepRule::fraction;
};

class Nearest final : public Algorithm {
public:
  explicit Nearest(NearestOptions o) : o_(std::move(o)) {}

  AlgorithmSpec spec() const override {
    return {"nearest",
            {{"fraction", format_rational(o_.fraction)},
             {"toward", format_rational(o_.toward)},
             {"away", format_rational(o_.away)},
             {"step", o_.step == StepRule::unit ? "unit" : "fraction"}},
            0};
  }

  // The robot side of the line impossibility without multiplicity
  // detection: its own model is that cell; the bit, when a model has it, is
  // used as the other vision algorithms use it.
  Requirements requirements() const override {
    Requirements r;
    r.dimensions = {1, 2};
    r.vision = Vision::locations;
    r.multiplicity = Multiplicity::none;
    r.defaults = Model{1, Vision::locations, Multiplicity::none, Moves::rigid, Rational(0)};
    return r;
  }

  // A robot that stays is the same in every frame.  Otherwise the fraction
  // rule commutes with every similarity about the robot (f q and -f q are
  // carried along with q) as long as "the nearest" does not depend on the
  // frame: on the line a tie is split symmetrically, which a mirror maps to
  // itself, but in the plane the lexicographic tie-break turns with the
  // frame.  The unit step, and the unit move of a robot that sees nobody
  // else, scale with the frame.
  bool frame_invariant(const View& view) const override {
    if (view.others_here.has_value() && !*view.others_here) return true;
    if (o_.toward + o_.away == 0) return true;
    if (o_.step == StepRule::unit) return false;
    const std::vector<Point> n = nearest(view);
    if (n.empty()) return false;
    return view.dimension == 1 || n.size() == 1;
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // A robot whose bit says it is alone stays; without the bit it cannot
    // know and draws (docs/algorithms.md, "Alone").
    if (view.others_here.has_value() && !*view.others_here) return {stay()};
    const Rational move = o_.toward + o_.away;
    Distribution d;
    std::vector<Point> n = nearest(view);
    // On the line a tie has one location each side, and both are used; in
    // the plane any number can tie, and the lexicographically smallest (the
    // first) decides, a deterministic rule that frame_invariant() accounts
    // for.
    if (view.dimension != 1 && n.size() > 1) n.resize(1);
    if (n.empty()) {
      // Everybody is on the robot's location: there is no distance to take
      // a fraction of and no direction to go toward, so the moving mass goes
      // one unit of the frame either way along its x axis, as alg2 does.
      if (move > 0) {
        add_merged(d, {move / 2, Point(Rational(1), Rational(0)), Rational(0)});
        add_merged(d, {move / 2, Point(Rational(-1), Rational(0)), Rational(0)});
      }
    } else {
      // Each nearest location gets its share of the moving mass (one share
      // in the plane, where the tie is broken; one or two on the line).
      const Rational share = Rational(1) / static_cast<unsigned long>(n.size());
      for (const Point& q : n) {
        const Point to = step_toward(q);
        if (o_.toward > 0) add_merged(d, {o_.toward * share, to, Rational(0)});
        if (o_.away > 0) add_merged(d, {o_.away * share, -to, Rational(0)});
      }
    }
    if (move < 1) add_merged(d, {Rational(1) - move, Point{}, Rational(0)});
    // The project's convention: ceil(log2 k) coins for k outcomes, whatever
    // their probabilities (as table does).
    const Rational coins(coins_for_uniform(d.outcomes.size()));
    for (Outcome& o : d.outcomes) o.coins = coins;
    return {d};
  }

private:
  // Every nearest other occupied location (least |q|^2: squared distances
  // decide, so that the comparison is exact), in the view's lexicographic
  // order.
  static std::vector<Point> nearest(const View& view) {
    std::vector<Point> n;
    Rational best(0);
    for (const Point& q : view.occupied.value()) {
      if (q.is_zero()) continue;
      const Rational d2 = norm2(q);
      if (n.empty() || d2 < best) {
        n.assign(1, q);
        best = d2;
      } else if (d2 == best) {
        n.push_back(q);
      }
    }
    return n;
  }

  // The step toward q (q is not the origin).
  Point step_toward(const Point& q) const {
    if (o_.step == StepRule::fraction) return o_.fraction * q;
    // A unit vector along q has irrational coordinates in general: the
    // rounded-down scale keeps the step at most one unit, and is exact when
    // |q| is rational (always on the line).
    return sqrt_lower_bound(Rational(1) / norm2(q)) * q;
  }

  NearestOptions o_;
};

Rational parse_option(const AlgorithmSpec& spec, const std::string& name) {
  const std::string& text = spec.params.at(name);
  try {
    return parse_rational(text);
  } catch (const InputError& e) {
    // The number parser names the text but not the option it came from.
    throw InputError("--" + name + ": " + e.what());
  }
}

Rational parse_probability(const AlgorithmSpec& spec, const std::string& name) {
  const Rational p = parse_option(spec, name);
  if (p < 0 || p > 1) {
    throw InputError("--" + name + " must be a probability in [0, 1], not '" + excerpt(spec.params.at(name)) + "'");
  }
  return p;
}

std::unique_ptr<Algorithm> build_nearest(const AlgorithmSpec& spec) {
  NearestOptions o;
  o.fraction = parse_option(spec, "fraction");
  if (o.fraction <= 0) throw InputError("--fraction must be positive, not '" + excerpt(spec.params.at("fraction")) + "'");
  o.toward = parse_probability(spec, "toward");
  o.away = parse_probability(spec, "away");
  if (o.toward + o.away > 1) {
    throw InputError("--toward " + format_rational(o.toward) + " and --away " + format_rational(o.away) + " sum to " +
                     format_rational(o.toward + o.away) + ", more than 1");
  }
  // make_algorithm() has checked the value against the choices.
  o.step = spec.params.at("step") == "unit" ? StepRule::unit : StepRule::fraction;
  return std::make_unique<Nearest>(std::move(o));
}

}  // namespace

AlgorithmEntry nearest_entry() {
  return {"nearest", "candidate family: toward / away from the nearest other location, or stay",
          "vision (+ weak-local if present)", "1, 2",
          {{"fraction", "p/q > 0", {}, "1/3", "step as a fraction of the nearest distance"},
           {"toward", "p/q in [0,1]", {}, "1/2", "probability of stepping toward the nearest location"},
           {"away", "p/q in [0,1]", {}, "1/2", "probability of stepping away from it (toward + away <= 1)"},
           {"step", "", {"fraction", "unit"}, "fraction", "step length"}},
          build_nearest};
}

std::unique_ptr<Algorithm> make_nearest(const AlgorithmSpec& spec) { return make_algorithm(nearest_entry(), spec); }

}  // namespace ascat
