#include "algorithms/bt17.hpp"

#include "algorithms/voronoi_choices.hpp"

namespace ascat {

namespace {

class Bt17 final : public Algorithm {
public:
  AlgorithmSpec spec() const override { return {"bt17", {}, 0}; }

  Requirements requirements() const override { return voronoi_requirements(); }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // A robot whose bit says it is alone stays; without the bit it cannot
    // know and draws, as in the original SSYNC algorithm.
    if (view.others_here.has_value() && !*view.others_here) return {stay()};
    const std::vector<Point>& occupied = view.occupied.value();
    // f grows with what the robot sees, never with n, which it does not know.
    const std::size_t f = occupied.size() + 1;

    // Strictly inside the Voronoi cell: see voronoi_radius().  With nobody
    // else in sight the cell is the whole space and the frame's unit is as
    // good a scale as any.
    const Rational s = voronoi_radius(view);

    const Rational p(1, static_cast<unsigned long>(f));
    const Rational coins(coins_for_uniform(f));
    Distribution d;
    add_merged(d, {p, Point{}, coins});
    for (std::size_t j = 0; j + 1 < f; ++j) add_merged(d, {p, s * voronoi_direction(j, view.dimension), coins});
    return {d};
  }
};

}  // namespace

AlgorithmEntry bt17_entry() {
  return {"bt17", "Bramas-Tixeuil SSYNC: uniform among f = (occupied locations + 1) points of the Voronoi cell",
          "vision (+ weak-local if present)", "2, 1", {},
          [](const AlgorithmSpec&) -> std::unique_ptr<Algorithm> { return std::make_unique<Bt17>(); }};
}

std::unique_ptr<Algorithm> make_bt17(const AlgorithmSpec& spec) { return make_algorithm(bt17_entry(), spec); }

}  // namespace ascat
