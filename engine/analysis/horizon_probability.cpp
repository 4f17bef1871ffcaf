#include "engine/analysis/horizon_probability.hpp"

#include "algorithms/distribution.hpp"

#include <cassert>
#include <cstdint>

namespace ascat {

HorizonProbability horizon_probability(const GameGraph& g, const std::vector<bool>& apart, std::size_t horizon) {
  assert(g.quantitative());
  assert(apart.size() == g.states());
  const std::size_t n = g.states();
  // V_H(initial) reads V_h only at the states within H - h steps of the
  // initial state: the states in breadth-first order with their distance,
  // so that step h runs over a prefix of that order.  A game much larger
  // than the horizon's ball (a search truncated at millions of states)
  // costs only its ball.
  admit_allocation(n * sizeof(StateId) + n / 8);
  std::vector<StateId> order{g.initial};
  std::vector<std::size_t> level_end;  // level_end[d]: end of distance d in `order`
  {
    std::vector<bool> seen(n, false);
    seen[g.initial] = true;
    std::size_t head = 0;
    while (head < order.size() && level_end.size() < horizon) {
      const std::size_t end = order.size();
      for (; head < end; ++head) {
        poll_stop();
        const StateId s = order[head];
        if (apart[s] || !g.explored[s]) continue;
        for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
          for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
            const StateId u = g.targets[t];
            if (!seen[u]) {
              seen[u] = true;
              order.push_back(u);
            }
          }
        }
      }
      level_end.push_back(end);
    }
    while (level_end.size() < horizon + 1) level_end.push_back(order.size());
  }
  // Four vectors of rationals over the ball only, indexed by the position
  // in `order` (a rational is two GMP integers with their limbs, some 100
  // bytes: per state of a large game that would be most of the memory).
  const std::size_t m = order.size();
  admit_allocation(m * (4 * 3 * sizeof(Rational)) + n * sizeof(std::uint32_t));
  std::vector<std::uint32_t> position(n, 0);
  for (std::size_t i = 0; i < m; ++i) position[order[i]] = static_cast<std::uint32_t>(i);
  std::vector<Rational> lower(m), upper(m), next_lower(m), next_upper(m);
  for (std::size_t i = 0; i < m; ++i) {
    // At horizon 0 every state's value is known, explored or not: whether
    // it is APART.
    lower[i] = upper[i] = apart[order[i]] ? 0 : 1;
  }
  HorizonProbability out;
  out.by_horizon.push_back({lower[0], upper[0]});
  Rational sum_lower, sum_upper, term;
  for (std::size_t h = 1; h <= horizon; ++h) {
    // The states within horizon - h steps.
    const std::size_t count = level_end[horizon - h];
    for (std::size_t i = 0; i < count; ++i) {
      poll_stop();
      const StateId s = order[i];
      if (apart[s]) {
        // APART is absorbing (a safe zone): the run is scattered for ever.
        next_lower[i] = next_upper[i] = 0;
        continue;
      }
      if (!g.explored[s]) {
        // Nothing is known of its actions: any value is possible.
        next_lower[i] = 0;
        next_upper[i] = 1;
        continue;
      }
      if (g.first_action(s) == g.end_action(s)) {
        next_lower[i] = lower[i];
        next_upper[i] = upper[i];
        continue;
      }
      // The scheduler maximises each end separately: the lower end is the
      // best the scheduler surely gets, the upper end the best it could
      // get, whatever the escaping mass does.
      bool first = true;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        sum_lower = 0;
        sum_upper = g.escape_mass(a);
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          const Rational& p = g.probability(t);
          const std::uint32_t u = position[g.targets[t]];
          if (sgn(lower[u]) != 0) {
            term = p * lower[u];
            sum_lower += term;
          }
          if (sgn(upper[u]) != 0) {
            term = p * upper[u];
            sum_upper += term;
          }
        }
        if (first || sum_lower > next_lower[i]) next_lower[i] = sum_lower;
        if (first || sum_upper > next_upper[i]) next_upper[i] = sum_upper;
        first = false;
      }
    }
    lower.swap(next_lower);
    upper.swap(next_upper);
    out.by_horizon.push_back({lower[0], upper[0]});
  }
  out.value = out.by_horizon.back();
  return out;
}

}  // namespace ascat
