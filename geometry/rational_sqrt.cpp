#include "geometry/rational_sqrt.hpp"

#include <cassert>

namespace ascat {

Rational sqrt_lower_bound(const Rational& q) {
  assert(q >= 0);
  if (sgn(q) == 0) return Rational(0);
  // A perfect square keeps its exact root: algorithms whose prescribed
  // length happens to be rational then move by exactly that length.
  if (mpz_perfect_square_p(q.get_num().get_mpz_t()) && mpz_perfect_square_p(q.get_den().get_mpz_t())) {
    mpz_class n, d;
    mpz_sqrt(n.get_mpz_t(), q.get_num().get_mpz_t());
    mpz_sqrt(d.get_mpz_t(), q.get_den().get_mpz_t());
    return Rational(n, d);
  }
  for (long m = 0;; ++m) {
    const Rational scaled = q * power_of_two(2 * m);
    mpz_class fl = scaled.get_num() / scaled.get_den();
    mpz_class root;
    mpz_sqrt(root.get_mpz_t(), fl.get_mpz_t());
    if (root >= 16) {
      Rational s(root);
      s *= power_of_two(-m);
      s.canonicalize();
      return s;
    }
  }
}

}  // namespace ascat
