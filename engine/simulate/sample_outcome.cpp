#include "engine/simulate/sample_outcome.hpp"

#include <cassert>
#include <functional>

namespace ascat {

Outcome sample_outcome(const Distribution& first, const std::function<Distribution(std::size_t)>& again,
                       std::size_t listed, Rng& rng) {
  assert(!first.outcomes.empty());
  const Rational u = rng.unit();
  Distribution d = first;
  while (true) {
    Rational cum(0);
    for (const Outcome& o : d.outcomes) {
      // Up to 2^20 outcomes, each a rational of up to 2^20 bits: the
      // installed StopSignal is polled here too.
      poll_stop();
      cum += o.probability;
      if (u < cum) return o;
    }
    // u lies in the residual mass: enumerate further.  The same u is kept,
    // so the draw stays the one a full enumeration would give.
    if (sgn(d.residual) == 0 || listed >= (std::size_t{1} << 20)) return d.outcomes.back();
    listed *= 2;
    d = again(listed);
  }
}

}  // namespace ascat
