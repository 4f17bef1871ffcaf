// Property tests of the overflow-checked integer helpers against GMP.  The
// integer path of the search is only sound if each helper either returns the
// exact value GMP computes or throws IntegerOverflow; the values are drawn
// around every boundary that matters (2^31, 2^32, 2^61, 2^63, 2^64, 2^127),
// negative and zero included, where a truncation or a sign slip would hide.
#include "geometry/integer_configuration.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace ascat {
namespace {

mpz_class to_mpz(u128 v) {
  mpz_class hi(static_cast<unsigned long>(static_cast<std::uint64_t>(v >> 64)));
  mpz_class lo(static_cast<unsigned long>(static_cast<std::uint64_t>(v)));
  return (hi << 64) + lo;
}

mpz_class to_mpz(i128 v) {
  const mpz_class m = to_mpz(abs128(v));
  return v < 0 ? mpz_class(-m) : m;
}

const mpz_class& i128_min() {
  static const mpz_class m = -(mpz_class(1) << 127);
  return m;
}
const mpz_class& i128_max() {
  static const mpz_class m = (mpz_class(1) << 127) - 1;
  return m;
}

/// Values of every magnitude that matters: exact powers of two and their
/// neighbours, random values with exactly that many bits, both signs, zero
/// and the extremes of the type.
class Magnitudes {
public:
  explicit Magnitudes(std::uint64_t seed) : rng_(seed) {}

  /// A non-negative value with `bits` significant bits (0 gives 0), at most 128.
  u128 with_bits(int bits) {
    if (bits <= 0) return 0;
    u128 v = (static_cast<u128>(rng_()) << 64) | rng_();
    if (bits < 128) v &= (static_cast<u128>(1) << bits) - 1;
    return v | (static_cast<u128>(1) << (bits - 1));
  }

  /// An unsigned value at one of the boundaries, or random near one.
  u128 unsigned_value() {
    static const int kBits[] = {0, 1, 2, 31, 32, 33, 60, 61, 62, 63, 64, 65, 96, 126, 127, 128};
    const int bits = kBits[rng_() % (sizeof kBits / sizeof kBits[0])];
    switch (rng_() % 4) {
      case 0: return bits == 0 ? 0 : static_cast<u128>(1) << (bits - 1);      // a power of two
      case 1: return bits == 0 ? 0 : (static_cast<u128>(1) << (bits - 1)) - 1;  // just below
      case 2: return bits == 0 ? 0 : (static_cast<u128>(1) << (bits - 1)) + 1;  // just above
      default: return with_bits(bits);
    }
  }

  /// A signed value: the magnitudes above (up to 127 bits), either sign,
  /// and sometimes the extremes.
  i128 signed_value() {
    if (rng_() % 32 == 0) {
      const i128 min = static_cast<i128>(static_cast<u128>(1) << 127);
      return rng_() % 2 ? min : ~min;
    }
    const i128 v = static_cast<i128>(unsigned_value() >> 1);
    return rng_() % 2 ? -v : v;
  }

  std::mt19937_64& rng() { return rng_; }

private:
  std::mt19937_64 rng_;
};

TEST(IntegerHelpers, Abs128IsExactForEveryValue) {
  Magnitudes m(1);
  for (int i = 0; i < 20000; ++i) {
    const i128 v = m.signed_value();
    mpz_class expected = abs(to_mpz(v));
    ASSERT_EQ(to_mpz(abs128(v)), expected);
  }
  EXPECT_EQ(to_mpz(abs128(static_cast<i128>(static_cast<u128>(1) << 127))), mpz_class(1) << 127);
}

TEST(IntegerHelpers, Gcd64AgreesWithGmp) {
  Magnitudes m(2);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t a = static_cast<std::uint64_t>(m.unsigned_value());
    const std::uint64_t f = static_cast<std::uint64_t>(m.with_bits(static_cast<int>(m.rng()() % 33)));
    // Multiples of a common factor, so that large gcds occur.
    const std::uint64_t b = i % 2 ? a * f : static_cast<std::uint64_t>(m.unsigned_value());
    const std::uint64_t c = i % 3 ? b : 0;
    mpz_class g;
    mpz_gcd(g.get_mpz_t(), to_mpz(static_cast<u128>(a)).get_mpz_t(), to_mpz(static_cast<u128>(c)).get_mpz_t());
    ASSERT_EQ(to_mpz(static_cast<u128>(gcd64(a, c))), g) << "gcd64 of " << to_mpz(static_cast<u128>(a)) << " and "
                                                         << to_mpz(static_cast<u128>(c));
  }
}

TEST(IntegerHelpers, Gcd128AgreesWithGmp) {
  Magnitudes m(3);
  for (int i = 0; i < 50000; ++i) {
    u128 a = m.unsigned_value(), b = m.unsigned_value();
    switch (i % 5) {
      case 0: b = 0; break;  // gcd(a, 0) = a, of any size
      case 1: {
        // A common factor of 64 bits or more: the gcd itself needs 128 bits.
        const u128 g = m.with_bits(64 + static_cast<int>(m.rng()() % 40));
        a = g * (1 + m.with_bits(static_cast<int>(m.rng()() % 20)));
        b = g * m.with_bits(static_cast<int>(m.rng()() % 20));
        break;
      }
      case 2: std::swap(a, b); break;
      default: break;
    }
    mpz_class g;
    mpz_gcd(g.get_mpz_t(), to_mpz(a).get_mpz_t(), to_mpz(b).get_mpz_t());
    ASSERT_EQ(to_mpz(gcd128(a, b)), g) << "gcd128 of " << to_mpz(a) << " and " << to_mpz(b);
  }
  // The cases of the bug this test was written for: a gcd at or above 2^64.
  const u128 big = (static_cast<u128>(1) << 100) + 3;
  EXPECT_EQ(to_mpz(gcd128(big, 0)), to_mpz(big));
  EXPECT_EQ(to_mpz(gcd128(0, big)), to_mpz(big));
  EXPECT_EQ(to_mpz(gcd128(static_cast<u128>(1) << 64, 0)), mpz_class(1) << 64);
  EXPECT_EQ(to_mpz(gcd128(big * 6, big * 4)), to_mpz(big * 2));
  EXPECT_EQ(to_mpz(gcd128(0, 0)), mpz_class(0));
}

/// `op` either returns the exact `expected` (when it lies in the i128
/// range) or throws IntegerOverflow (when it does not).
template <class Op>
void expect_exact_or_overflow(Op op, const mpz_class& expected, const char* what, i128 a, i128 b) {
  const bool fits = expected >= i128_min() && expected <= i128_max();
  try {
    const i128 r = op();
    ASSERT_TRUE(fits) << what << "(" << to_mpz(a) << ", " << to_mpz(b) << ") did not throw";
    ASSERT_EQ(to_mpz(r), expected) << what << "(" << to_mpz(a) << ", " << to_mpz(b) << ")";
  } catch (const IntegerOverflow&) {
    ASSERT_FALSE(fits) << what << "(" << to_mpz(a) << ", " << to_mpz(b) << ") threw but fits";
  }
}

TEST(IntegerHelpers, CheckedArithmeticIsExactOrThrows) {
  Magnitudes m(4);
  for (int i = 0; i < 50000; ++i) {
    const i128 a = m.signed_value(), b = m.signed_value();
    const mpz_class A = to_mpz(a), B = to_mpz(b);
    expect_exact_or_overflow([&] { return checked::mul(a, b); }, A * B, "mul", a, b);
    expect_exact_or_overflow([&] { return checked::add(a, b); }, A + B, "add", a, b);
    expect_exact_or_overflow([&] { return checked::sub(a, b); }, A - B, "sub", a, b);
  }
}

TEST(IntegerHelpers, NarrowKeepsExactlyTheValuesBelowTheLimit) {
  Magnitudes m(5);
  const mpz_class limit(static_cast<long>(kIntegerLimit));
  for (int i = 0; i < 20000; ++i) {
    const i128 v = m.signed_value();
    const mpz_class V = to_mpz(v);
    const bool fits = abs(V) < limit;
    try {
      const std::int64_t r = checked::narrow(v);
      ASSERT_TRUE(fits) << V;
      ASSERT_EQ(mpz_class(static_cast<long>(r)), V);
    } catch (const IntegerOverflow&) {
      ASSERT_FALSE(fits) << V;
    }
  }
  EXPECT_THROW(checked::narrow(kIntegerLimit), IntegerOverflow);
  EXPECT_THROW(checked::narrow(-kIntegerLimit), IntegerOverflow);
  EXPECT_EQ(checked::narrow(kIntegerLimit - 1), kIntegerLimit - 1);
  EXPECT_EQ(checked::narrow(-(kIntegerLimit - 1)), -(kIntegerLimit - 1));
}

/// A rational whose numerator and denominator have about `bits` bits.
Rational rational_of_bits(Magnitudes& m, int num_bits, int den_bits) {
  const mpz_class n = to_mpz(m.with_bits(num_bits));
  const mpz_class d = to_mpz(m.with_bits(std::max(1, den_bits)));
  Rational r(m.rng()() % 2 ? mpz_class(-n) : n, d);
  r.canonicalize();
  return r;
}

TEST(IntegerConfiguration, ConvertsExactlyOrRefuses) {
  // Whenever the conversion succeeds it represents the configuration
  // exactly within the documented bounds; it refuses exactly when the least
  // common denominator or a scaled numerator reaches kIntegerLimit.
  Magnitudes m(6);
  static const int kBits[] = {0, 1, 20, 30, 31, 32, 33, 40, 59, 60, 61, 62, 63, 64, 65, 80};
  const mpz_class limit(static_cast<long>(kIntegerLimit));
  for (int trial = 0; trial < 4000; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 4);
    Configuration c(n);
    for (Robot& r : c) {
      auto value = [&] {
        const int nb = kBits[m.rng()() % (sizeof kBits / sizeof kBits[0])];
        const int db = trial % 3 == 0 ? 1 : kBits[m.rng()() % 8];
        return rational_of_bits(m, nb, db);
      };
      r.l = Point(value(), value());
      r.d = trial % 2 ? r.l : Point(value(), value());
    }
    mpz_class lcm(1);
    for (const Robot& r : c) {
      for (const Point* p : {&r.l, &r.d}) {
        for (const Rational* v : {&p->x, &p->y}) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), v->get_den_mpz_t());
      }
    }
    bool representable = lcm < limit;
    for (const Robot& r : c) {
      for (const Point* p : {&r.l, &r.d}) {
        for (const Rational* v : {&p->x, &p->y}) {
          if (representable && abs(mpz_class(v->get_num() * (lcm / v->get_den()))) >= limit) representable = false;
        }
      }
    }
    const std::optional<IntegerConfiguration> ic = to_integer_configuration(c);
    ASSERT_EQ(ic.has_value(), representable) << "trial " << trial;
    if (!ic) continue;
    ASSERT_EQ(mpz_class(static_cast<long>(ic->den)), lcm) << "trial " << trial;
    ASSERT_EQ(to_configuration(*ic), c) << "trial " << trial;
  }
}

}  // namespace
}  // namespace ascat
