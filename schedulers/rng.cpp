#include "schedulers/rng.hpp"

#include <cassert>

namespace ascat {

std::uint64_t Rng::uniform(std::uint64_t n) {
  assert(n > 0);
  // Reject the top partial block so that every residue is equally likely.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do {
    x = engine_();
  } while (x >= limit);
  return x % n;
}

Rational Rng::unit() {
  const std::uint64_t k = engine_();
  mpz_class num;
  mpz_import(num.get_mpz_t(), 1, 1, sizeof(k), 0, 0, &k);
  Rational r(num);
  r *= power_of_two(-64);
  r.canonicalize();
  return r;
}

}  // namespace ascat
