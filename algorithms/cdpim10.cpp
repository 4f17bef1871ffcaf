#include "algorithms/cdpim10.hpp"

#include "algorithms/voronoi_choices.hpp"
#include "geometry/errors.hpp"

#include <algorithm>
#include <string>

namespace ascat {

namespace {

class Cdpim10 final : public Algorithm {
public:
  explicit Cdpim10(int n) : n_(n) {}

  AlgorithmSpec spec() const override { return {"cdpim10", {}, n_}; }

  Requirements requirements() const override { return voronoi_requirements(); }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // A robot whose bit says it is alone stays; without the bit it cannot
    // know and draws, as in the original SSYNC algorithm.
    if (view.others_here.has_value() && !*view.others_here) return {stay()};
    const Rational s = voronoi_radius(view);
    const std::size_t count = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
    // Why strictly inside the Voronoi cell V = {x : |x| < |x - q|, q in O}:
    // |s u(k)| = s |u(k)| <= s <= m/3 (s^2 <= m^2/9 by sqrt_lower_bound), and
    // for q in O, |x - q| >= |q| - |x| >= m - m/3 > m/3 >= |x|.
    const Rational p(1, static_cast<unsigned long>(count));
    const Rational coins(coins_for_uniform(count));
    Distribution d;
    for (std::size_t k = 0; k < count; ++k) add_merged(d, {p, s * voronoi_direction(k, view.dimension), coins});
    return {d};
  }

private:
  // s <= m/3 with m the distance to the nearest other occupied location;
  // 1 (the frame's unit) when there is none, since the cell is then the
  // whole space.

  int n_;
};

/// The factory: n comes with the spec, not as a parameter.
std::unique_ptr<Algorithm> build_cdpim10(const AlgorithmSpec& spec) {
  if (spec.robots < 1) {
    throw InputError("algorithm 'cdpim10' knows the number of robots n: give n (robots >= 1)");
  }
  // n^2 outcomes are listed one by one; beyond this the lists are too long
  // for any exact search anyway.
  if (spec.robots > 1024) {
    throw InputError("algorithm 'cdpim10' supports at most 1024 robots (n^2 outcomes), got " +
                     std::to_string(spec.robots));
  }
  return std::make_unique<Cdpim10>(spec.robots);
}

}  // namespace

AlgorithmEntry cdpim10_entry() {
  return {"cdpim10", "Clement et al. SSYNC: uniform among n^2 points of the Voronoi cell (knows n)",
          "vision (+ weak-local if present)", "2, 1", {}, build_cdpim10};
}

std::unique_ptr<Algorithm> make_cdpim10(const AlgorithmSpec& spec) { return make_algorithm(cdpim10_entry(), spec); }

}  // namespace ascat
