#include "algorithms/distribution.hpp"

namespace ascat {

Rational Distribution::total() const {
  Rational s(0);
  for (const Outcome& o : outcomes) s += o.probability;
  return s;
}

void add_merged(Distribution& d, const Outcome& o) {
  for (Outcome& e : d.outcomes) {
    if (e.destination == o.destination) {
      const Rational p = e.probability + o.probability;
      // E[coins | merged] is the mixture of the two conditional expectations.
      e.coins = (e.coins * e.probability + o.coins * o.probability) / p;
      e.probability = p;
      return;
    }
  }
  d.outcomes.push_back(o);
}

long coins_for_uniform(std::size_t k) {
  long b = 0;
  while ((std::size_t{1} << b) < k) ++b;
  return b;
}

Distribution stay() {
  Distribution d;
  d.outcomes.push_back({Rational(1), Point{}, Rational(0)});
  return d;
}

}  // namespace ascat
