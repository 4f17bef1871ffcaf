#include "algorithms/distribution.hpp"

namespace ascat {

Rational Distribution::total() const {
  Rational s(0);
  for (const Outcome& o : outcomes) s += o.probability;
  return s;
}

namespace detail {
thread_local StopSignal* current_stop_signal = nullptr;
}

void add_merged(Distribution& d, const Outcome& o) {
  // Infinite distributions are enumerated by calls of this function, up to
  // --max-outcomes of them (which may be huge): this is where such an
  // enumeration learns that it must stop, and where its memory is admitted.
  poll_stop();
  if (d.outcomes.size() == d.outcomes.capacity() && d.outcomes.size() >= 4096) {
    admit_allocation(2 * d.outcomes.capacity() * sizeof(Outcome));
  }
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
