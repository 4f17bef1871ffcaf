#include "schedulers/theorem_support.hpp"

#include "geometry/errors.hpp"
#include "model/view.hpp"

namespace ascat {

void unmet_hypothesis(const std::string& scheduler, const std::string& what) {
  throw InputError("--scheduler " + scheduler + " needs " + what);
}

Distribution distribution_of(const Algorithm& a, const Configuration& c, const Model& m, int k, const Frame& frame,
                             const Expansion& e) {
  return a.alternatives(view_of(c, m, k, frame), e).front();
}

Frame coincidence_frame(const Point& p, const Point& t, const Point& u) {
  Frame f;
  f.z = (t - p) / u;
  return f;
}

int most_likely_move(const Distribution& d) {
  int best = -1;
  for (std::size_t i = 0; i < d.outcomes.size(); ++i) {
    const Outcome& o = d.outcomes[i];
    if (o.destination.is_zero()) continue;
    if (best < 0 || o.probability > d.outcomes[static_cast<std::size_t>(best)].probability) best = static_cast<int>(i);
  }
  return best;
}

Rational moving_mass(const Distribution& d) {
  Rational s = d.residual;
  for (const Outcome& o : d.outcomes) if (!o.destination.is_zero()) s += o.probability;
  return s;
}

Rational inverse_power_of_two(std::size_t k) {
  Rational r(1);
  mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  return r;
}

int first_moving_robot(const Configuration& c) {
  for (std::size_t i = 0; i < c.size(); ++i) if (!c[i].idle()) return static_cast<int>(i);
  return -1;
}

}  // namespace ascat
