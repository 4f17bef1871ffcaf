// The catalogue of algorithms: one line per algorithm, with the factory
// that builds it.  `ascat algorithms` prints this table.
#include "algorithms/algorithm.hpp"

#include "algorithms/alg1.hpp"
#include "algorithms/table.hpp"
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
  throw InputError("unknown algorithm '" + spec.name + "' (known: " + names + ")");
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
