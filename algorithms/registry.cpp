// The catalogue of algorithms: one line per algorithm, with the factory
// that builds it.  `ascat algorithms` prints this table.
#include "algorithms/algorithm.hpp"

#include "algorithms/alg1.hpp"
#include "algorithms/table.hpp"
#include "algorithms/alg2.hpp"
#include "algorithms/alg3.hpp"
#include "algorithms/dp09.hpp"
#include "algorithms/cdpim10.hpp"
#include "algorithms/bt17.hpp"
// ALGORITHM HEADERS

#include "geometry/errors.hpp"

#include <functional>

namespace ascat {

namespace {

struct Registered {
  CatalogueEntry entry;
  std::function<std::unique_ptr<Algorithm>(const AlgorithmSpec&)> make;
};

const std::vector<Registered>& registry() {
  static const std::vector<Registered> r = {
      {{"alg1", "Algorithm 1 (Section 4): blind rigid scattering with u(i)",
        "blind + weak-local", "2 (1 with real u)",
        "--u circle|alternating|periodic:x,y;...  --weights geometric|inverse-square"},
       make_alg1},
      {{"alg2", "Algorithm 2 (Section 5.1): flexible scattering on the line, steps u/3",
        "vision + weak-local", "1", "none"},
       make_alg2},
      {{"alg3", "Algorithm 3 (Section 5.2): flexible scattering in the plane, rationalised",
        "vision + weak-local", "2", "none"},
       make_alg3},
      {{"dp09", "Dieudonne-Petit SSYNC: coin, then a scheduler-chosen point of the Voronoi cell",
        "vision (+ weak-local if present)", "2, 1", "--candidates basic|pairs"},
       make_dp09},
      {{"cdpim10", "Clement et al. SSYNC: uniform among n^2 points of the Voronoi cell (knows n)",
        "vision (+ weak-local if present)", "2, 1", "none (uses the number of robots n)"},
       make_cdpim10},
      {{"bt17", "Bramas-Tixeuil SSYNC: uniform among f = (occupied locations + 1) points of the Voronoi cell",
        "vision (+ weak-local if present)", "2, 1", "none"},
       make_bt17},
      // ALGORITHM ENTRIES
      {{"table", "blind robot given by a finite distribution (Theorem 7)", "blind (+ weak-local if present)",
        "2 (1 with real outcomes)", "--outcomes \"p:x,y;p:x,y;...\""},
       make_table},
  };
  return r;
}

}  // namespace

std::unique_ptr<Algorithm> make_algorithm(const AlgorithmSpec& spec) {
  for (const Registered& r : registry()) {
    if (r.entry.name == spec.name) return r.make(spec);
  }
  std::string names;
  for (const Registered& r : registry()) names += (names.empty() ? "" : ", ") + r.entry.name;
  throw InputError("unknown algorithm '" + excerpt(spec.name) + "' (known: " + names + ")");
}

const std::vector<CatalogueEntry>& algorithm_catalogue() {
  static const std::vector<CatalogueEntry> c = [] {
    std::vector<CatalogueEntry> v;
    for (const Registered& r : registry()) v.push_back(r.entry);
    return v;
  }();
  return c;
}

}  // namespace ascat
