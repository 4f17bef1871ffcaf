#include "geometry/exact.hpp"

#include <functional>

namespace ascat {

Rational power_of_two(long e) {
  Rational r(1);
  if (e >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  } else {
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  }
  return r;
}

namespace {
std::size_t hash_integer(const mpz_class& z) {
  // Hash the limbs directly: the value, not the allocation, decides.
  std::size_t h = static_cast<std::size_t>(mpz_sgn(z.get_mpz_t()) + 1);
  const std::size_t n = mpz_size(z.get_mpz_t());
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<std::size_t>(mpz_getlimbn(z.get_mpz_t(), static_cast<mp_size_t>(i))) +
         0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  }
  return h;
}
}  // namespace

std::size_t hash_value(const Rational& q) {
  std::size_t h = hash_integer(q.get_num());
  return h ^ (hash_integer(q.get_den()) * 0x100000001b3ULL + (h << 6) + (h >> 2));
}

}  // namespace ascat
