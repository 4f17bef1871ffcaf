// The seeded random source: platform-independent draws.
#include "schedulers/rng.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace ascat {
namespace {

TEST(Rng, UniformRange) {
  Rng rng(42);
  std::vector<int> hits(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const std::uint64_t x = rng.uniform(7);
    ASSERT_LT(x, 7u);
    ++hits[x];
  }
  for (int h : hits) {
    EXPECT_GT(h, 800);  // expected 1000 each
    EXPECT_LT(h, 1200);
  }
  for (int i = 0; i < 100; ++i) EXPECT_EQ(rng.uniform(1), 0u);
  // A range that is not a power of two near 2^64 still stays inside.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int i = 0; i < 100; ++i) EXPECT_LT(rng.uniform(big), big);
}

TEST(Rng, UnitInHalfOpenInterval) {
  Rng rng(7);
  const Rational two64 = power_of_two(64);
  Rational sum(0);
  for (int i = 0; i < 2000; ++i) {
    const Rational u = rng.unit();
    ASSERT_GE(u, 0);
    ASSERT_LT(u, 1);
    // A dyadic k / 2^64.
    const Rational k = u * two64;
    EXPECT_EQ(k.get_den(), 1);
    sum += u;
  }
  const double mean = Rational(sum / 2000).get_d();
  EXPECT_GT(mean, 0.45);
  EXPECT_LT(mean, 0.55);
}

TEST(Rng, UnitMatchesTheEngineBits) {
  Rng a(99), b(99);
  const std::uint64_t k = a.bits();
  mpz_class z;
  mpz_import(z.get_mpz_t(), 1, 1, sizeof(k), 0, 0, &k);
  Rational expected(z);
  expected /= power_of_two(64);
  EXPECT_EQ(b.unit(), expected);
}

TEST(Rng, Coin) {
  Rng rng(3);
  int heads = 0;
  for (int i = 0; i < 1000; ++i) heads += rng.coin();
  EXPECT_GT(heads, 400);
  EXPECT_LT(heads, 600);
}

TEST(Rng, DeterministicForASeed) {
  Rng a(2024), b(2024), c(2025);
  EXPECT_EQ(a.seed(), 2024u);
  std::vector<std::uint64_t> xa, xb, xc;
  for (int i = 0; i < 50; ++i) {
    xa.push_back(a.uniform(1000));
    xb.push_back(b.uniform(1000));
    xc.push_back(c.uniform(1000));
  }
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
  // mt19937_64 is specified bit for bit: its 10000th output for the
  // default seed 5489 is 9981545732273789042 (C++ standard).
  Rng d(5489);
  std::uint64_t last = 0;
  for (int i = 0; i < 10000; ++i) last = d.bits();
  EXPECT_EQ(last, 9981545732273789042ULL);
}

}  // namespace
}  // namespace ascat
