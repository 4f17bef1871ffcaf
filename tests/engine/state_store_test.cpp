// The exact state encoding and the store of encodings.
#include "engine/state_store.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>
#include "tests/support/exact_values.hpp"

namespace ascat {
namespace {
using test::q;
using test::pt;


Rational big(const char* num, const char* den = "1") {
  Rational r{mpz_class(num), mpz_class(den)};
  r.canonicalize();
  return r;
}

std::string encode(const Configuration& c) {
  std::string s;
  encode_configuration(c, s);
  return s;
}

void expect_round_trip(const Configuration& c) {
  const std::string e = encode(c);
  EXPECT_EQ(decode_configuration(e, c.size()), c);
}

TEST(Encoding, RoundTripSmall) {
  expect_round_trip({{pt(0, 0), pt(0, 0)}});
  expect_round_trip({{pt(0, 0), pt(1, 0)}, {pt(0, 0), pt(0, 0)}, {Point(q(1, 2), q(-1, 3)), pt(-7, 5)}});
  expect_round_trip({{pt(0, 0), Point(q(-5, 6), q(7, 10))}, {Point(q(1, 9), q(0)), Point(q(1, 9), q(0))}});
}

TEST(Encoding, RoundTripBigAndNegative) {
  // Values around the 61-bit switch between varints and magnitudes, and far beyond.
  const mpz_class two61 = mpz_class(1) << 61, two62 = mpz_class(1) << 62, two100 = mpz_class(1) << 100;
  const std::vector<mpz_class> values = {two61 - 1, two61, two61 + 1, two62, two62 + 1, two100, two100 * 3 + 7};
  for (const mpz_class& z : values) {
    const Rational a(z), b(-z);
    expect_round_trip({{pt(0, 0), Point(a, b)}, {Point(b, a), Point(a, a)}});
    Rational c(z, two62 + 3);  // a big denominator
    c.canonicalize();
    expect_round_trip({{pt(0, 0), Point(c, -c)}, {Point(q(1, 3), c), pt(-1, -1)}});
  }
  expect_round_trip({{pt(0, 0), Point(big("-123456789012345678901234567890123"), big("1", "98765432109876543210987"))},
                     {pt(-3, 4), Point(big("-1"), big("5", "340282366920938463463374607431768211456"))}});
}

TEST(Encoding, RobotZeroLocationIsImplicit) {
  // Only l0 = origin is skipped: one robot idle at the origin encodes as the
  // denominator 1 and the two zeros of d0.
  EXPECT_EQ(encode({{pt(0, 0), pt(0, 0)}}).size(), 3u);
  EXPECT_EQ(decode_configuration(encode({{pt(0, 0), pt(0, 0)}, {pt(2, 0), pt(2, 0)}}), 2)[1].l, pt(2, 0));
}

TEST(Encoding, EqualValuesEqualEncodings) {
  const Configuration a = {{pt(0, 0), Point(q(2, 4), q(0))}, {pt(1, 0), pt(1, 0)}};
  const Configuration b = {{pt(0, 0), Point(q(1, 2), q(0))}, {pt(1, 0), pt(1, 0)}};
  EXPECT_EQ(encode(a), encode(b));
  const Configuration c = {{pt(0, 0), Point(q(1, 2), q(0))}, {pt(1, 0), pt(1, 1)}};
  EXPECT_NE(encode(a), encode(c));
  // Appends.
  std::string s = "xy";
  encode_configuration(a, s);
  EXPECT_EQ(s, "xy" + encode(a));
}

TEST(Encoding, CoordinateBits) {
  EXPECT_EQ(coordinate_bits({{pt(0, 0), pt(0, 0)}}), 1u);
  EXPECT_EQ(coordinate_bits({{pt(0, 0), pt(255, 0)}}), 8u);
  EXPECT_EQ(coordinate_bits({{pt(0, 0), Point(q(1, 1024), q(0))}}), 11u);
  EXPECT_EQ(coordinate_bits({{pt(0, 0), Point(Rational(mpz_class(1) << 70), q(0))}}), 71u);
}

TEST(StateStore, InsertAndFind) {
  StateStore st;
  EXPECT_EQ(st.size(), 0u);
  const std::string a = encode({{pt(0, 0), pt(1, 0)}}), b = encode({{pt(0, 0), pt(0, 1)}});
  EXPECT_FALSE(st.find(a).has_value());
  EXPECT_EQ(st.insert(a), std::make_pair(StateId{0}, true));
  EXPECT_EQ(st.insert(b), std::make_pair(StateId{1}, true));
  EXPECT_EQ(st.insert(a), std::make_pair(StateId{0}, false));
  EXPECT_EQ(st.insert(std::string(a)), std::make_pair(StateId{0}, false));
  EXPECT_EQ(st.find(b), std::optional<StateId>(1));
  EXPECT_EQ(st.encoding(0), a);
  EXPECT_EQ(st.encoding(1), b);
  EXPECT_EQ(st.size(), 2u);
  EXPECT_GT(st.memory_bytes(), 0u);
  // The empty encoding is a value like any other.
  EXPECT_EQ(st.insert("").first, 2u);
  EXPECT_EQ(st.find(""), std::optional<StateId>(2));
}

TEST(StateStore, HundredThousandInserts) {
  StateStore st;
  constexpr long N = 100000;
  auto config = [](long i) {
    return Configuration{{pt(0, 0), Point(q(i, 7), q(-i))}, {pt(i % 13, 1), pt(i % 13, 1)}};
  };
  for (long i = 0; i < N; ++i) {
    const auto [id, fresh] = st.insert(encode(config(i)));
    ASSERT_TRUE(fresh) << i;
    ASSERT_EQ(id, static_cast<StateId>(i));
  }
  EXPECT_EQ(st.size(), static_cast<std::size_t>(N));
  for (long i = 0; i < N; i += 997) {
    const std::string e = encode(config(i));
    EXPECT_EQ(st.find(e), std::optional<StateId>(static_cast<StateId>(i)));
    EXPECT_EQ(st.insert(e), std::make_pair(static_cast<StateId>(i), false));
    EXPECT_EQ(decode_configuration(st.encoding(static_cast<StateId>(i)), 2), config(i));
  }
  EXPECT_FALSE(st.find(encode(config(N))).has_value());
  EXPECT_EQ(st.size(), static_cast<std::size_t>(N));
}

// The integer fast path must write exactly the bytes of the exact path
// (canonical_form + encode_configuration), or one state would get two ids.
// Random configurations with small and with huge coordinates (the latter
// take the exact fallback), in every quotient.
TEST(EncodeCanonical, FastPathAgreesWithExactPath) {
  std::uint64_t seed = 12345;
  auto next = [&]() {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<long>((seed >> 33) % 41) - 20;
  };
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 5);
    Configuration c(n);
    for (Robot& r : c) {
      const long dl = 1 + (next() + 20) % 7, dd = 1 + (next() + 20) % 5;
      r.l = Point(q(next(), dl), q(next(), dl));
      r.d = (trial % 3 == 0) ? r.l : Point(q(next(), dd), q(next(), 1));
    }
    if (trial % 7 == 0) c[0].d = c[0].l;  // x1 further down the list
    if (trial % 11 == 0) {
      for (Robot& r : c) r = c[0];  // all at one point
    }
    if (trial % 13 == 0) c.back().d = Point(Rational(mpz_class("123456789012345678901234567")), q(1, 3));
    for (Quotient quo : {Quotient::similarity, Quotient::direct_similarity, Quotient::translation}) {
      std::string fast;
      const std::size_t bits = encode_canonical(c, quo, fast);
      const Canonical can = canonical_form(c, quo);
      std::string exact;
      encode_configuration(can.configuration, exact);
      ASSERT_EQ(fast, exact) << "trial " << trial << " quotient " << to_string(quo);
      ASSERT_EQ(bits, coordinate_bits(can.configuration)) << "trial " << trial;
      // The integer form the search uses, over a denominator with a common
      // factor (as successors built from a patch have), writes the same
      // bytes, and says too_large exactly when the coordinate bits exceed
      // the limit.
      if (auto ic = to_integer_configuration(c)) {
        const std::int64_t f = 1 + trial % 4;
        ic->den *= f;
        for (GaussianInteger& p : ic->points) {
          p.x *= f;
          p.y *= f;
        }
        for (const std::size_t limit : {std::size_t{128}, bits, bits - 1}) {
          std::string integer;
          const IntegerEncoding r = encode_canonical(*ic, quo, limit, integer);
          if (bits <= limit) {
            ASSERT_EQ(r, IntegerEncoding::within) << "trial " << trial;
            ASSERT_EQ(integer, exact) << "trial " << trial;
          } else {
            ASSERT_EQ(r, IntegerEncoding::too_large) << "trial " << trial;
            ASSERT_TRUE(integer.empty());
          }
        }
      }
    }
  }
}

TEST(DecodeIntegerConfiguration, InvertsTheEncoding) {
  const Configuration c{{pt(0, 0), Point(q(1, 2), q(-3, 4))}, {pt(2, 1), pt(2, 1)}};
  std::string bytes;
  encode_configuration(c, bytes);
  IntegerConfiguration ic;
  ASSERT_TRUE(decode_integer_configuration(bytes, 2, ic));
  EXPECT_EQ(to_configuration(ic), c);
  bytes.clear();
  encode_configuration({{pt(0, 0), Point(Rational(mpz_class(1) << 80), q(0))}}, bytes);
  EXPECT_FALSE(decode_integer_configuration(bytes, 1, ic));  // the large form
}

}  // namespace
}  // namespace ascat
