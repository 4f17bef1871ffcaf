// sqrt_lower_bound: s*s <= q, s >= (16/17) sqrt(q), exact on perfect squares.
#include "geometry/rational_sqrt.hpp"

#include <gtest/gtest.h>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;


TEST(SqrtLowerBound, PerfectSquaresAreExact) {
  EXPECT_EQ(sqrt_lower_bound(q(0)), 0);
  EXPECT_EQ(sqrt_lower_bound(q(1)), 1);
  EXPECT_EQ(sqrt_lower_bound(q(4)), 2);
  EXPECT_EQ(sqrt_lower_bound(q(9, 4)), q(3, 2));
  EXPECT_EQ(sqrt_lower_bound(q(1, 9)), q(1, 3));
  EXPECT_EQ(sqrt_lower_bound(q(25, 16)), q(5, 4));
}

TEST(SqrtLowerBound, HandComputed) {
  // q = 2: isqrt(floor(2*4^m)) = 1, 2, 5, 11, 22 for m = 0..4; 22 >= 16 at m = 4.
  EXPECT_EQ(sqrt_lower_bound(q(2)), q(22, 16));
  // q = 1/2: isqrt(floor(4^m / 2)) = 0, 1, 2, 5, 11, 22: m = 5, 22/32.
  EXPECT_EQ(sqrt_lower_bound(q(1, 2)), q(11, 16));
  // q = 1000: isqrt(1000) = 31 >= 16 at once.
  EXPECT_EQ(sqrt_lower_bound(q(1000)), q(31));
  // q = 3: 1, 3, 6, 13, 27 -> 27/16.
  EXPECT_EQ(sqrt_lower_bound(q(3)), q(27, 16));
}

TEST(SqrtLowerBound, Bounds) {
  for (long n = 1; n <= 60; ++n) {
    for (long d : {1L, 2L, 3L, 7L, 10L, 1000L}) {
      const Rational x = q(n, d);
      const Rational s = sqrt_lower_bound(x);
      EXPECT_GE(s, 0);
      EXPECT_LE(s * s, x) << n << "/" << d;
      // s >= 16/17 sqrt(x)  <=>  289 s^2 >= 256 x.
      EXPECT_GE(289 * s * s, 256 * x) << n << "/" << d;
      // Deterministic.
      EXPECT_EQ(sqrt_lower_bound(x), s);
    }
  }
}

TEST(SqrtLowerBound, TinyAndHuge) {
  const Rational tiny = q(1, 1000000007);
  const Rational s = sqrt_lower_bound(tiny);
  EXPECT_GT(s, 0);
  EXPECT_LE(s * s, tiny);
  EXPECT_GE(289 * s * s, 256 * tiny);
  const Rational huge(mpz_class("100000000000000000000000000000000000001"));
  const Rational t = sqrt_lower_bound(huge);
  EXPECT_LE(t * t, huge);
  EXPECT_GE(289 * t * t, 256 * huge);
}

}  // namespace
}  // namespace ascat
