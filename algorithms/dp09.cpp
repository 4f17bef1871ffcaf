#include "algorithms/dp09.hpp"

#include "algorithms/voronoi_choices.hpp"
#include "geometry/rational_sqrt.hpp"

#include <algorithm>

namespace ascat {

namespace {

class Dp09 final : public Algorithm {
public:
  explicit Dp09(bool pairs) : pairs_(pairs) {}

  AlgorithmSpec spec() const override {
    AlgorithmSpec s{"dp09", {}, 0};
    if (pairs_) s.params["candidates"] = "pairs";
    return s;
  }

  Requirements requirements() const override { return voronoi_requirements(); }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // With the bit, a robot that knows it is alone stays (this is what every
    // algorithm of the paper does, and what makes the scattered
    // configurations a safe zone).  Without it the robot cannot know, and
    // the original algorithm tosses at every activation.
    if (view.others_here.has_value() && !*view.others_here) return {stay()};
    std::vector<Distribution> result;
    for (const Point& c : candidates(view)) result.push_back(coin(c));
    return result;
  }

  // With another location in sight the candidates are built from the view
  // alone (directions of other robots, quarter turns, lengths relative to
  // the nearest one), so they turn, scale and mirror with the frame; the
  // suggestions are global points.  Alone in sight, the unit points depend
  // on the frame.
  bool frame_invariant(const View& view) const override {
    if (view.others_here.has_value() && !*view.others_here) return true;
    return view.occupied.value().size() > 1;
  }

  bool takes_suggestions() const override { return true; }

  // The candidates are built from lengths relative to the nearest other
  // location (lambda m^2 / |q|^2 and, for pairs, sqrt_lower_bound(m^2 /
  // (9 |q + q'|^2)) are ratios, unchanged by a scaling), so they grow with
  // the view; a positive scaling keeps Point's order of the sorted list.
  // Alone in sight the unit points do not.
  bool scales_with_view(const View& view) const override { return frame_invariant(view); }

  // suggested_alternatives() below is exactly the documented rule.
  SuggestionRule suggestion_rule() const override { return SuggestionRule::voronoi_coin; }

  std::vector<Distribution> suggested_alternatives(const View& view,
                                                   const std::vector<Point>& points) const override {
    if (view.others_here.has_value() && !*view.others_here) return {};
    // Any point of the open Voronoi cell is a legal choice of the original
    // algorithm: accept a suggestion c != 0 when |c|^2 < |c - q|^2 for every
    // other occupied location q (and c real on the line).
    std::vector<Point> inside;
    for (const Point& c : points) {
      if (c.is_zero() || (view.dimension == 1 && !c.is_real())) continue;
      bool ok = true;
      for (const Point& q : view.occupied.value()) {
        if (!q.is_zero() && !(norm2(c) < dist2(c, q))) { ok = false; break; }
      }
      if (ok) inside.push_back(c);
    }
    std::sort(inside.begin(), inside.end());
    inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
    std::vector<Distribution> result;
    for (const Point& c : inside) result.push_back(coin(c));
    return result;
  }

private:
  static Distribution coin(const Point& c) {
    Distribution d;
    add_merged(d, {Rational(1, 2), Point{}, Rational(1)});
    add_merged(d, {Rational(1, 2), c, Rational(1)});
    return d;
  }

  std::vector<Point> candidates(const View& view) const {
    const std::vector<Point>& occupied = view.occupied.value();
    std::vector<Point> others;
    for (const Point& q : occupied) {
      if (!q.is_zero()) others.push_back(q);
    }
    // The quarter turns; on the line only the real ones, so that every
    // candidate stays on the line.
    std::vector<Point> turns = {Point(1), Point(-1)};
    if (view.dimension != 1) {
      turns.emplace_back(Rational(0), Rational(1));
      turns.emplace_back(Rational(0), Rational(-1));
    }

    std::vector<Point> c;
    if (others.empty()) {
      // The whole Voronoi cell is the plane (or the line): one unit of the
      // robot's frame in each axis direction.
      c = turns;
    } else {
      Rational m2 = norm2(others.front());
      for (const Point& q : others) m2 = std::min(m2, norm2(q));
      // Why these points are strictly inside the Voronoi cell
      //   V = {x : |x| < |x - q| for every q in O}:
      // c = (lambda m^2 / |q|^2) w q with lambda in {1/3, 2/5} has
      // |c| = lambda m^2 / |q| <= lambda m because |q| >= m.  For any q' in
      // O, |c - q'| >= |q'| - |c| >= m - 2m/5 = 3m/5 > 2m/5 >= |c|, so c is
      // in V (and c != 0).  Two lengths rather than one let robots from two
      // locations reach points near their common bisector, which the
      // introduction's ASYNC example needs.  The pair candidates have
      // |c|^2 = s^2 |q + q'|^2 <= m^2 / 9 by the choice of s, so the same
      // argument applies.
      for (const Point& q : others) {
        for (const Rational& lambda : {Rational(1, 3), Rational(2, 5)}) {
          const Rational f = lambda * m2 / norm2(q);
          for (const Point& w : turns) c.push_back(f * (w * q));
        }
      }
      if (pairs_) {
        for (std::size_t a = 0; a < others.size(); ++a) {
          for (std::size_t b = a + 1; b < others.size(); ++b) {
            const Point sum = others[a] + others[b];
            if (sum.is_zero()) continue;  // no direction: skip
            const Rational s = sqrt_lower_bound(m2 / (9 * norm2(sum)));
            c.push_back(s * sum);
          }
        }
      }
    }
    // Different (q, w) can give the same point (q' a quarter turn of q with
    // the same norm): deduplicate, and sort for a deterministic order.
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return c;
  }

  bool pairs_;
};

}  // namespace

AlgorithmEntry dp09_entry() {
  return {"dp09", "Dieudonne-Petit SSYNC: coin, then a scheduler-chosen point of the Voronoi cell",
          "vision (+ weak-local if present)", "2, 1",
          {{"candidates", "", {"basic", "pairs"}, "basic", "candidates"}},
          [](const AlgorithmSpec& spec) -> std::unique_ptr<Algorithm> {
            // make_algorithm() has checked the value against the choices.
            return std::make_unique<Dp09>(spec.params.at("candidates") == "pairs");
          }};
}

std::unique_ptr<Algorithm> make_dp09(const AlgorithmSpec& spec) { return make_algorithm(dp09_entry(), spec); }

}  // namespace ascat
