// The exact state encoding and the store of encodings.
#include "engine/explore/state_store.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <string>
#include <thread>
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
  for (int trial = 0; trial < 1500; ++trial) {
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

// The same agreement at every coordinate size the integer encoder accepts:
// parts near 2^31, 2^32, 2^40 and 2^60, and configurations that are a large
// multiple M of a small one around their first point, so that the gcd of
// the canonical numerators (about M^2) passes 2^64.  The reference is the
// GMP encoder, which shares nothing with the integer one.
TEST(EncodeCanonical, IntegerEncoderAgreesWithGmpAtEveryMagnitude) {
  std::mt19937_64 rng(2026);
  auto small = [&](int range) { return static_cast<std::int64_t>(rng() % (2 * range + 1)) - range; };
  auto near = [&](int bits) {
    const std::int64_t b = std::int64_t{1} << bits;
    const std::int64_t v = b - 8 + static_cast<std::int64_t>(rng() % 16);
    return rng() % 2 ? -v : v;
  };
  std::size_t within = 0, overflow = 0, large_gcd = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const std::size_t n = 2 + static_cast<std::size_t>(trial % 4);
    IntegerConfiguration ic;
    const int bits = std::vector<int>{8, 31, 32, 33, 40, 59, 60}[static_cast<std::size_t>(trial) % 7];
    const std::int64_t multiple = trial % 2 ? near(bits) : 1;
    const GaussianInteger base{near(bits) / 2, small(1000)};
    ic.den = trial % 3 == 0 ? 1 : std::abs(near(std::min(bits, 59))) | 1;
    ic.points.resize(2 * n);
    for (std::size_t i = 0; i < 2 * n; ++i) {
      if (i % 2 == 1 && rng() % 3 == 0) {
        ic.points[i] = ic.points[i - 1];  // an idle robot
        continue;
      }
      if (multiple != 1) {
        // base + M * (small offset): every difference, and so the canonical
        // numerators, carry the factor M (M^2 for the scale quotients).
        const std::int64_t ox = small(3), oy = small(3);
        ic.points[i] = {base.x + multiple / 4 * ox, base.y + multiple / 4 * oy};
      } else {
        ic.points[i] = {i == 0 ? base.x : near(bits) / 2, small(1) * near(bits) / 4};
      }
    }
    if (trial % 5 == 0) ic.points[1] = ic.points[0];
    if (trial % 17 == 0) {
      for (GaussianInteger& p : ic.points) p = ic.points[0];  // all at one point
    }
    const Configuration c = to_configuration(ic);
    for (Quotient quo : {Quotient::similarity, Quotient::direct_similarity, Quotient::translation}) {
      std::string reference;
      const std::size_t bits_exact = encode_canonical(c, quo, reference);
      for (const std::size_t limit : {std::size_t{128}, bits_exact, bits_exact - 1}) {
        std::string integer;
        const IntegerEncoding r = encode_canonical(ic, quo, limit, integer);
        if (r == IntegerEncoding::overflow) {
          ASSERT_TRUE(integer.empty()) << "trial " << trial;
          ++overflow;
          continue;
        }
        if (bits_exact <= limit) {
          ASSERT_EQ(r, IntegerEncoding::within) << "trial " << trial << " quotient " << to_string(quo);
          ASSERT_EQ(integer, reference) << "trial " << trial << " quotient " << to_string(quo);
          ASSERT_EQ(decode_configuration(integer, n), canonical_form(c, quo).configuration) << "trial " << trial;
          ++within;
          if (multiple != 1 && bits >= 33 && quo != Quotient::translation) ++large_gcd;
        } else {
          ASSERT_EQ(r, IntegerEncoding::too_large) << "trial " << trial;
          ASSERT_TRUE(integer.empty());
        }
      }
    }
  }
  // The test must really have exercised the integer encoder, including the
  // gcds of 64 bits and more, and its refusals.
  EXPECT_GT(within, 5000u);
  EXPECT_GT(large_gcd, 500u);
  EXPECT_GT(overflow, 100u);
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

TEST(StateStore, TruncateForgetsTheLastStates) {
  // Random encodings with many collisions in a small table (so that
  // deletion has to shift entries back), truncated at several points and
  // compared with a store that never held the removed states.
  std::mt19937_64 rng(11);
  std::vector<std::string> enc;
  for (int i = 0; i < 5000; ++i) enc.push_back(std::to_string(rng() % 100000) + "/" + std::to_string(i));
  for (const std::size_t keep : {std::size_t{1}, std::size_t{7}, std::size_t{511}, std::size_t{512}, std::size_t{513},
                                 std::size_t{3000}, std::size_t{5000}}) {
    StateStore st;
    for (const std::string& e : enc) st.insert(e);
    st.truncate(keep);
    ASSERT_EQ(st.size(), keep);
    for (std::size_t i = 0; i < enc.size(); ++i) {
      const auto id = st.find(enc[i]);
      if (i < keep) {
        ASSERT_TRUE(id.has_value()) << keep << " " << i;
        EXPECT_EQ(*id, i);
        EXPECT_EQ(st.encoding(static_cast<StateId>(i)), enc[i]);
      } else {
        ASSERT_FALSE(id.has_value()) << keep << " " << i;
      }
    }
    // Inserting again gives the same ids as the first time.
    for (std::size_t i = keep; i < enc.size(); ++i) EXPECT_EQ(st.insert(enc[i]).first, i);
  }
}

TEST(StateStore, InsertGrowthPredictsTheDoublings) {
  StateStore st;
  std::size_t predicted = 0, happened = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string e = "state " + std::to_string(i);
    const std::size_t before = st.capacity_bytes();
    const std::size_t growth = st.insert_growth(e.size());
    st.insert(e);
    const bool grew = st.capacity_bytes() > before;
    predicted += growth > 0;
    happened += grew;
    EXPECT_EQ(growth > 0, grew) << i;
    if (grew) {
      EXPECT_GE(growth, st.capacity_bytes() - before) << i;
    }
  }
  EXPECT_EQ(predicted, happened);
  EXPECT_GT(happened, 10u);
}

}  // namespace
}  // namespace ascat

namespace ascat {
namespace {

// The permutation-aware encoders: the integer one must give the bytes and
// the permutation of the GMP reference, at every magnitude it accepts, and
// the same bytes for every relabelling of the robots.
TEST(EncodeCanonical, SymmetricIntegerEncoderAgreesWithGmp) {
  std::mt19937_64 rng(4242);
  auto small = [&](int range) { return static_cast<std::int64_t>(rng() % (2 * range + 1)) - range; };
  auto near = [&](int bits) {
    const std::int64_t b = std::int64_t{1} << bits;
    const std::int64_t v = b - 8 + static_cast<std::int64_t>(rng() % 16);
    return rng() % 2 ? -v : v;
  };
  std::size_t within = 0, overflow = 0, moved = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 5);
    const int bits = std::vector<int>{3, 8, 31, 40, 59, 60}[static_cast<std::size_t>(trial) % 6];
    IntegerConfiguration ic;
    ic.den = trial % 3 == 0 ? 1 : std::abs(near(std::min(bits, 30))) | 1;
    ic.points.resize(2 * n);
    for (std::size_t i = 0; i < 2 * n; ++i) {
      if (i % 2 == 1 && rng() % 3 == 0) {
        ic.points[i] = ic.points[i - 1];  // an idle robot
      } else if (bits <= 8) {
        ic.points[i] = {small(3), small(3)};  // many ties and equal robots
      } else {
        ic.points[i] = {near(bits) / 2 + small(5), small(2) * near(bits) / 4};
      }
    }
    if (trial % 7 == 0 && n > 1) { ic.points[2] = ic.points[0]; ic.points[3] = ic.points[1]; }  // equal robots
    if (trial % 23 == 0) {
      for (GaussianInteger& p : ic.points) p = ic.points[0];
    }
    // A relabelling of the same state.
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), rng);
    IntegerConfiguration other = ic;
    for (std::size_t k = 0; k < n; ++k) {
      other.points[2 * k] = ic.points[2 * order[k]];
      other.points[2 * k + 1] = ic.points[2 * order[k] + 1];
    }
    const Configuration c = to_configuration(ic);
    for (Quotient quo : {Quotient::similarity, Quotient::direct_similarity, Quotient::translation}) {
      std::string reference, relabelled;
      std::vector<std::uint16_t> position, other_position;
      encode_canonical(c, quo, RobotSymmetry::robots, reference, position);
      encode_canonical(to_configuration(other), quo, RobotSymmetry::robots, relabelled, other_position);
      ASSERT_EQ(relabelled, reference) << "trial " << trial << " " << to_string(quo);
      const SymmetricCanonical can = symmetric_canonical_form(c, quo);
      ASSERT_EQ(decode_configuration(reference, n), can.configuration) << "trial " << trial;
      ASSERT_EQ(position, can.position);
      std::string integer;
      std::vector<std::uint16_t> integer_position;
      const IntegerEncoding r = encode_canonical(ic, quo, RobotSymmetry::robots, 128, integer, integer_position);
      if (r == IntegerEncoding::overflow) {
        ASSERT_TRUE(integer.empty());
        ++overflow;
        continue;
      }
      ASSERT_EQ(r, IntegerEncoding::within) << "trial " << trial;
      ASSERT_EQ(integer, reference) << "trial " << trial << " " << to_string(quo);
      ASSERT_EQ(integer_position, position) << "trial " << trial << " " << to_string(quo);
      ++within;
      for (std::size_t k = 0; k < n; ++k) moved += position[k] != k;
    }
    // Without symmetry both are the labelled encoders, with the identity.
    std::string plain, plain_int;
    std::vector<std::uint16_t> id1, id2;
    encode_canonical(c, Quotient::similarity, RobotSymmetry::none, plain, id1);
    std::string labelled;
    encode_canonical(c, Quotient::similarity, labelled);
    ASSERT_EQ(plain, labelled);
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(id1[k], k);
    if (encode_canonical(ic, Quotient::similarity, RobotSymmetry::none, 128, plain_int, id2) == IntegerEncoding::within) {
      ASSERT_EQ(plain_int, labelled);
    }
  }
  EXPECT_GT(within, 3000u);
  EXPECT_GT(overflow, 10u);
  EXPECT_GT(moved, 500u);
}

// Encodings of states, varied in length so that probes meet clusters.
std::vector<std::string> some_encodings(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(std::to_string(seed) + ":" + std::to_string(i) + std::string(rng() % 7, 'x'));
  }
  return v;
}

TEST(StateStore, AnInsertFromAHintGivesTheIdsOfAPlainInsert) {
  // A worker looks up encodings that are not stored (keeping hints), the
  // explorer then stores other states and then these, from the hints: the
  // ids and every later lookup are those of plain inserts in that order.
  // A hint that carries only the hash gives them too.
  const std::vector<std::string> first = some_encodings(3000, 1), later = some_encodings(3000, 2);
  for (const bool grow_between : {false, true}) {
    StateStore hinted, plain;
    for (std::size_t i = 0; i < 1000; ++i) {
      hinted.insert(first[i]);
      plain.insert(first[i]);
    }
    // Room for what follows, unless the table is to grow in between (the
    // hints are then stale and must be ignored).
    if (!grow_between) hinted.reserve(6000, 200000);
    std::vector<StateStore::Hint> hints(later.size());
    for (std::size_t i = 0; i < later.size(); ++i) {
      ASSERT_FALSE(hinted.find(StateStore::Key(later[i]), &hints[i]).has_value());
      if (i % 3 == 0) hints[i] = StateStore::Hint::of(StateStore::Key(later[i]));
    }
    for (std::size_t i = 1000; i < first.size(); ++i) {
      EXPECT_EQ(hinted.insert(first[i]), plain.insert(first[i])) << i;
    }
    for (std::size_t i = 0; i < later.size(); ++i) {
      EXPECT_EQ(hinted.insert(later[i], hints[i]), plain.insert(later[i])) << grow_between << " " << i;
    }
    // A second insert from the same hint finds the state.
    for (std::size_t i = 0; i < later.size(); i += 7) {
      EXPECT_EQ(hinted.insert(later[i], hints[i]), plain.insert(later[i])) << i;
    }
    for (const auto* set : {&first, &later}) {
      for (const std::string& e : *set) EXPECT_EQ(hinted.find(e), plain.find(e));
    }
    EXPECT_FALSE(hinted.find("absent").has_value());
  }
}

TEST(StateStore, AKeyHashesOnceForLookupsInSeveralStoresAndAFindHintsTheInsert) {
  // The explorer's own lookup: find() with a hint, then the insert from it,
  // gives the ids of plain inserts; one key serves two stores (a worker's
  // lookup in the explorer's store and then in its own).
  const std::vector<std::string> encodings = some_encodings(5000, 3);
  StateStore hinted, plain, other;
  for (std::size_t i = 0; i < encodings.size(); ++i) {
    const StateStore::Key key(encodings[i]);
    EXPECT_EQ(key.bytes, encodings[i]);
    StateStore::Hint hint;
    ASSERT_FALSE(hinted.find(key, &hint).has_value()) << i;
    EXPECT_EQ(hinted.insert(encodings[i], hint), plain.insert(encodings[i])) << i;
    EXPECT_EQ(hinted.find(key), std::optional<StateId>(static_cast<StateId>(i)));
    if (i % 2 == 0) {
      EXPECT_EQ(other.insert(key), std::make_pair(static_cast<StateId>(i / 2), true));
    }
    EXPECT_EQ(other.find(key).has_value(), i % 2 == 0) << i;
  }
  for (std::size_t i = 0; i < encodings.size(); ++i) {
    EXPECT_EQ(hinted.find(StateStore::Key(encodings[i])), plain.find(encodings[i]));
    EXPECT_EQ(other.insert(StateStore::Key(encodings[i])).second, i % 2 == 1);
  }
}

TEST(StateStore, AReserveKeepsTheArenaAndTheTableInPlace) {
  const std::vector<std::string> enc = some_encodings(5000, 3);
  StateStore st;
  for (std::size_t i = 0; i < 100; ++i) st.insert(enc[i]);
  std::size_t bytes = 0;
  for (std::size_t i = 100; i < enc.size(); ++i) bytes += enc[i].size();
  EXPECT_GT(st.reserve_growth(enc.size() - 100, bytes), 0u);
  st.reserve(enc.size() - 100, bytes);
  EXPECT_EQ(st.reserve_growth(enc.size() - 100, bytes), 0u);
  const std::size_t capacity = st.capacity_bytes();
  const char* arena = st.encoding(0).data();
  for (std::size_t i = 100; i < enc.size(); ++i) {
    EXPECT_EQ(st.insert_growth(enc[i].size()), 0u) << i;
    st.insert(enc[i]);
  }
  EXPECT_EQ(st.capacity_bytes(), capacity);
  EXPECT_EQ(st.encoding(0).data(), arena);
  EXPECT_EQ(st.memory_bytes() <= st.capacity_bytes(), true);
}

TEST(StateStore, ReadersOfStoredStatesReadOnWhileTheOwnerGrowsTheTableAndInserts) {
  // The explorer's pattern for a batch: helper threads read the states
  // they expand (stored before they started) while the owner grows the
  // table and stores new states within a reserve_space().  The readers see
  // those states whole; the owner's ids are those of plain inserts.
  const std::vector<std::string> enc = some_encodings(20000, 4);
  StateStore st, reference;
  for (std::size_t i = 0; i < 3000; ++i) {
    st.insert(enc[i]);
    reference.insert(enc[i]);
  }
  std::size_t bytes = 0;
  for (std::size_t i = 3000; i < enc.size(); ++i) bytes += enc[i].size();
  ASSERT_TRUE(st.reserve_space(enc.size() - 3000, bytes));
  ASSERT_TRUE(st.table_grows(enc.size() - 3000));
  StateStore::Hint stale;
  ASSERT_FALSE(st.find(StateStore::Key(enc[3000]), &stale).has_value());
  const char* arena = st.encoding(0).data();
  std::atomic<bool> done{false};
  std::atomic<std::size_t> wrong{0};
  std::thread reader([&] {
    while (!done.load()) {
      for (std::size_t i = 0; i < 3000; i += 11) {
        if (st.encoding_shared(static_cast<StateId>(i)) != enc[i]) wrong.fetch_add(1);
      }
    }
  });
  st.reserve_table(enc.size() - 3000);
  EXPECT_FALSE(st.table_grows(enc.size() - 3000));
  // The hint was taken before the growth: stale, and ignored.
  EXPECT_EQ(st.insert(enc[3000], stale), reference.insert(enc[3000]));
  for (std::size_t i = 3001; i < enc.size(); ++i) {
    EXPECT_EQ(st.insert_growth(enc[i].size()), 0u) << i;
    EXPECT_EQ(st.insert(enc[i]), reference.insert(enc[i])) << i;
  }
  done.store(true);
  reader.join();
  EXPECT_EQ(wrong.load(), 0u);
  EXPECT_EQ(st.encoding(0).data(), arena);
  for (std::size_t i = 0; i < enc.size(); ++i) EXPECT_EQ(st.find(enc[i]), std::optional<StateId>(i)) << i;
}

TEST(StateStore, ClearEmptiesAndKeepsWorking) {
  StateStore st;
  const std::vector<std::string> enc = some_encodings(3000, 6);
  for (const std::string& e : enc) st.insert(e);
  st.clear();
  EXPECT_EQ(st.size(), 0u);
  EXPECT_FALSE(st.find(enc[0]).has_value());
  for (std::size_t i = 0; i < 100; ++i) EXPECT_EQ(st.insert(enc[i]), std::make_pair(static_cast<StateId>(i), true));
  EXPECT_EQ(st.encoding(5), enc[5]);
}

}  // namespace
}  // namespace ascat
