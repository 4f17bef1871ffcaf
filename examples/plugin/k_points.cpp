// An ascat plug-in (docs/extending.md, "A C++ plug-in"): the algorithm
// `k-points`.  A blind robot that knows it is not alone (weak local
// multiplicity) moves to one of the k points (1, 0), (1, 1), ..., (1, k-1)
// of its frame, each with probability 1/k; a robot alone stays.  The points
// lie in k different directions from the robot, so that two robots leaving
// one location along different rays never meet again.
//
// Build it against ascat's headers (CMakeLists.txt beside this file) and
// search it with
//   ascat search --algorithm plugin:./k_points.so --param k=2 --robots 3
//
// Parameter `k` (default 2): an integer from 1 to 64.  Sensors: blind +
// weak-local.  Dimension: 2.  Default model: the plane, blind, weak-local,
// rigid, min-move 0.  Outcomes: k, 1/k each, ceil(log2 k) coins.  Cost of
// one Compute: O(k).
#include "algorithms/plugin.hpp"

#include "geometry/errors.hpp"

#include <cstdlib>
#include <memory>
#include <string>

namespace {

using namespace ascat;

class KPoints final : public Algorithm {
public:
  explicit KPoints(int k) : k_(k) {
    // The distribution does not depend on the view: built once, then only
    // read, so that several search threads may share the algorithm.
    for (int i = 0; i < k; ++i) {
      add_merged(moves_, {Rational(1, k), Point(Rational(1), Rational(i)),
                          Rational(coins_for_uniform(static_cast<std::size_t>(k)))});
    }
  }

  // The name is the loader's (`plugin:FILE`); the parameters rebuild it.
  AlgorithmSpec spec() const override { return {"k-points", {{"k", std::to_string(k_)}}, 0}; }

  Requirements requirements() const override {
    return {{2}, Vision::blind, Multiplicity::weak_local,
            Model{2, Vision::blind, Multiplicity::weak_local, Moves::rigid, Rational(0)}};
  }

  std::vector<Distribution> alternatives(const View& view, const Expansion&) const override {
    // check_model() has seen that the model has the bit.
    if (!view.others_here.value_or(true)) return {stay()};
    return {moves_};
  }

private:
  int k_;
  Distribution moves_;
};

// The entry, as a built-in algorithm's (algorithms/alg1.cpp); in the
// anonymous namespace like the class, so that no symbol of the plug-in can
// meet one of ascat's.
AlgorithmEntry k_points_entry() {
  return {"k-points", "example plug-in: not alone, move to one of the points (1, 0), ..., (1, k-1)",
          "blind + weak-local", "2",
          {{"k", "1..64", {}, "2", "number of points"}},
          [](const AlgorithmSpec& spec) -> std::unique_ptr<Algorithm> {
            const std::string& text = spec.params.at("k");
            char* end = nullptr;
            const long k = std::strtol(text.c_str(), &end, 10);
            if (text.empty() || *end != '\0' || k < 1 || k > 64) {
              throw InputError("--param k=" + excerpt(text) + ": k must be an integer from 1 to 64");
            }
            return std::make_unique<KPoints>(static_cast<int>(k));
          }};
}

}  // namespace

ASCAT_PLUGIN(k_points_entry)
