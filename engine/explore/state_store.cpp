#include "engine/explore/state_store.hpp"

#include "engine/io/checkpoint.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

namespace ascat {

namespace {

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

std::uint64_t get_varint(std::string_view b, std::size_t& pos) {
  std::uint64_t v = 0;
  for (int shift = 0;; shift += 7) {
    const auto c = static_cast<std::uint8_t>(b[pos++]);
    v |= static_cast<std::uint64_t>(c & 0x7f) << shift;
    if (!(c & 0x80)) return v;
  }
}

// Small integers (|z| < 2^61) are stored as varint(zigzag(z) << 1); larger
// ones as varint((bytes << 1) | 1), a sign byte and the magnitude.  The
// encoding of a value is unique, which the store relies on.
/// Precondition: |v| < 2^61.
void put_small(std::string& out, long v) {
  const std::uint64_t zig = v < 0 ? (static_cast<std::uint64_t>(-(v + 1)) << 1) | 1 : static_cast<std::uint64_t>(v) << 1;
  put_varint(out, zig << 1);
}

void put_integer(std::string& out, const mpz_class& z) {
  if (mpz_sizeinbase(z.get_mpz_t(), 2) <= 61) {
    put_small(out, z.get_si());
    return;
  }
  const std::size_t n = (mpz_sizeinbase(z.get_mpz_t(), 2) + 7) / 8;
  std::string mag(n, '\0');
  std::size_t written = 0;
  mpz_export(mag.data(), &written, 1, 1, 1, 0, z.get_mpz_t());
  assert(written == n);
  put_varint(out, (static_cast<std::uint64_t>(n) << 1) | 1);
  out.push_back(sgn(z) < 0 ? 1 : 0);
  out += mag;
}

mpz_class get_integer(std::string_view b, std::size_t& pos) {
  const std::uint64_t h = get_varint(b, pos);
  if (!(h & 1)) {
    const std::uint64_t zig = h >> 1;
    const long v = (zig & 1) ? -static_cast<long>(zig >> 1) - 1 : static_cast<long>(zig >> 1);
    return mpz_class(v);
  }
  const std::size_t n = h >> 1;
  const bool neg = b[pos++] != 0;
  mpz_class z;
  mpz_import(z.get_mpz_t(), n, 1, 1, 1, 0, b.data() + pos);
  pos += n;
  return neg ? mpz_class(-z) : z;
}

std::uint64_t hash_bytes(std::string_view s) {
  // FNV-1a, then a final mix: deterministic across runs and machines.
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : s) h = (h ^ static_cast<std::uint8_t>(c)) * 1099511628211ULL;
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ULL;
  return h ^ (h >> 32);
}

}  // namespace

void encode_configuration(const Configuration& c, std::string& out) {
  assert(c.front().l.is_zero());
  mpz_class den(1);
  for (const Robot& r : c) {
    for (const Point* p : {&r.l, &r.d}) {
      mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), p->x.get_den_mpz_t());
      mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), p->y.get_den_mpz_t());
    }
  }
  put_integer(out, den);
  mpz_class v;
  auto put = [&](const Rational& q) {
    v = q.get_num() * (den / q.get_den());
    put_integer(out, v);
  };
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i > 0) { put(c[i].l.x); put(c[i].l.y); }
    put(c[i].d.x);
    put(c[i].d.y);
  }
}

Configuration decode_configuration(std::string_view b, std::size_t n) {
  std::size_t pos = 0;
  const mpz_class den = get_integer(b, pos);
  auto get = [&]() {
    Rational q(get_integer(b, pos), den);
    q.canonicalize();
    return q;
  };
  Configuration c(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) { c[i].l.x = get(); c[i].l.y = get(); }
    c[i].d.x = get();
    c[i].d.y = get();
  }
  return c;
}

std::size_t coordinate_bits(const Configuration& c) {
  std::size_t bits = 0;
  for (const Robot& r : c) {
    for (const Point* p : {&r.l, &r.d}) {
      for (const Rational* q : {&p->x, &p->y}) {
        bits = std::max(bits, mpz_sizeinbase(q->get_num_mpz_t(), 2));
        bits = std::max(bits, mpz_sizeinbase(q->get_den_mpz_t(), 2));
      }
    }
  }
  return bits;
}

namespace {

constexpr i128 kSmall = static_cast<i128>(1) << 61;

std::size_t bit_length(u128 v) {
  std::size_t b = 0;
  while (v != 0) { ++b; v >>= 1; }
  return b;
}

/// The integer path of encode_canonical: false when a value leaves the
/// ranges below, in which case nothing has been appended.  The canonical
/// map w -> (w - x0)/(x1 - x0) sends a point X/D to (X - X0) conj(Delta) / N
/// with Delta = X1 - X0 and N = |Delta|^2 (D cancels), and the mirrored map
/// to the conjugate; the translation sends X to (X - X0) / D.  All of that is
/// exact in 128 bits (inputs below 2^61, so |products| < 2^125).  Dividing
/// numerators and N by their gcd gives exactly the common denominator and
/// numerators that encode_configuration writes for the reduced rationals.
/// `within` says whether coordinate_bits() <= max_bits; `exact_bits`, when
/// given, receives coordinate_bits() itself (which costs a gcd per value, so
/// the search asks only for the comparison, decided from an upper bound
/// whenever it can).
bool encode_integers(const GaussianInteger* pts, std::size_t m, std::int64_t den, Quotient q, std::string& out,
                     std::size_t max_bits, bool& within, std::size_t* exact_bits) {
  if (m > 64) return false;
  std::size_t first = m;
  for (std::size_t i = 1; i < m; ++i) {
    if (pts[i] != pts[0]) { first = i; break; }
  }
  i128 vx[64], vy[64];
  i128 n;
  if (first == m || q == Quotient::translation) {
    for (std::size_t i = 0; i < m; ++i) {
      vx[i] = static_cast<i128>(pts[i].x) - pts[0].x;
      vy[i] = static_cast<i128>(pts[i].y) - pts[0].y;
    }
    n = den;
  } else {
    const i128 dx = static_cast<i128>(pts[first].x) - pts[0].x, dy = static_cast<i128>(pts[first].y) - pts[0].y;
    n = dx * dx + dy * dy;
    bool seen_im = false, mirror = false;
    for (std::size_t i = 0; i < m; ++i) {
      const i128 wx = static_cast<i128>(pts[i].x) - pts[0].x, wy = static_cast<i128>(pts[i].y) - pts[0].y;
      // (wx + i wy)(dx - i dy)
      vx[i] = wx * dx + wy * dy;
      vy[i] = wy * dx - wx * dy;
      // The mirrored image is the conjugate: it is smaller exactly when the
      // first non-zero imaginary part (in the order lx0, ly0, dx0, ...) is
      // positive.  Ties keep the direct image.
      if (!seen_im && vy[i] != 0) { seen_im = true; mirror = vy[i] > 0; }
    }
    if (q == Quotient::similarity && mirror) {
      for (std::size_t i = 0; i < m; ++i) vy[i] = -vy[i];
    }
  }
  u128 g = static_cast<u128>(n);
  for (std::size_t i = 0; i < m && g != 1; ++i) g = gcd128(gcd128(g, abs128(vx[i])), abs128(vy[i]));
  const i128 gi = static_cast<i128>(g);
  const i128 nd = n / gi;
  if (nd >= kSmall) return false;
  u128 largest = static_cast<u128>(nd);
  for (std::size_t i = 0; i < m; ++i) {
    if (gi != 1) {  // 128-bit divisions are dear; the gcd is often 1
      vx[i] /= gi;
      vy[i] /= gi;
    }
    if (abs128(vx[i]) >= static_cast<u128>(kSmall) || abs128(vy[i]) >= static_cast<u128>(kSmall)) return false;
    largest = std::max({largest, abs128(vx[i]), abs128(vy[i])});
  }
  // coordinate_bits() reduces each coordinate alone, so the common-
  // denominator values bound it from above.
  const std::size_t bound = std::max<std::size_t>(1, bit_length(largest));
  if (exact_bits != nullptr || bound > max_bits) {
    std::size_t bits = 1;
    for (std::size_t i = 0; i < m; ++i) {
      for (const i128 v : {vx[i], vy[i]}) {
        const u128 gv = gcd128(abs128(v), static_cast<u128>(nd));
        bits = std::max({bits, bit_length(abs128(v) / gv), bit_length(static_cast<u128>(nd) / gv)});
      }
    }
    if (exact_bits != nullptr) *exact_bits = bits;
    within = bits <= max_bits;
  } else {
    within = true;
  }
  put_small(out, static_cast<long>(nd));
  for (std::size_t i = 1; i < m; ++i) {
    // l0 (index 0) is the origin and is skipped, as in encode_configuration.
    put_small(out, static_cast<long>(vx[i]));
    put_small(out, static_cast<long>(vy[i]));
  }
  return true;
}

}  // namespace

std::size_t encode_canonical(const Configuration& c, Quotient q, std::string& out) {
  // The reference encoding: GMP rationals only.  It must not share the
  // integer encoder below, since the tests check that encoder against it.
  const Canonical can = canonical_form(c, q);
  encode_configuration(can.configuration, out);
  return coordinate_bits(can.configuration);
}

IntegerEncoding encode_canonical(const IntegerConfiguration& c, Quotient q, std::size_t max_bits, std::string& out) {
  bool within = false;
  const std::size_t size = out.size();
  if (!encode_integers(c.points.data(), c.points.size(), c.den, q, out, max_bits, within, nullptr)) {
    return IntegerEncoding::overflow;
  }
  if (within) return IntegerEncoding::within;
  out.resize(size);
  return IntegerEncoding::too_large;
}

bool decode_integer_configuration(std::string_view b, std::size_t n, IntegerConfiguration& c) {
  std::size_t pos = 0;
  auto get = [&](std::int64_t& v) {
    const std::uint64_t h = get_varint(b, pos);
    if (h & 1) return false;  // a large magnitude
    const std::uint64_t zig = h >> 1;
    v = (zig & 1) ? -static_cast<std::int64_t>(zig >> 1) - 1 : static_cast<std::int64_t>(zig >> 1);
    return true;
  };
  if (!get(c.den)) return false;
  c.points.assign(2 * n, GaussianInteger{});
  for (std::size_t i = 1; i < 2 * n; ++i) {
    if (!get(c.points[i].x) || !get(c.points[i].y)) return false;
  }
  return true;
}

StateStore::StateStore() : offsets_{0}, slots_(1024) {}

std::uint64_t StateStore::hash_of(StateId id) const { return hash_bytes(encoding(id)); }

std::pair<StateId, bool> StateStore::insert(std::string_view e) {
  const std::size_t slot = slots_.probe(hash_bytes(e), [&](StateId id) { return encoding(id) == e; });
  if (slots_.at(slot) != IdTable::kEmpty) return {slots_.at(slot), false};
  const auto id = static_cast<StateId>(size());
  arena_.insert(arena_.end(), e.begin(), e.end());
  offsets_.push_back(arena_.size());
  slots_.set(slot, id);
  // Keep the load below 1/2 so that probes stay short.
  if (2 * size() > slots_.slots()) slots_.grow(static_cast<StateId>(size()), [this](StateId id) { return hash_of(id); });
  return {id, true};
}

void StateStore::prefetch(std::string_view e) const { slots_.prefetch(hash_bytes(e)); }

std::optional<StateId> StateStore::find(std::string_view e) const {
  const std::size_t slot = slots_.probe(hash_bytes(e), [&](StateId id) { return encoding(id) == e; });
  if (slots_.at(slot) == IdTable::kEmpty) return std::nullopt;
  return slots_.at(slot);
}

std::size_t StateStore::memory_bytes() const {
  return arena_.capacity() + offsets_.capacity() * sizeof(std::uint64_t) + slots_.bytes();
}

std::size_t StateStore::insert_growth(std::size_t length) const {
  std::size_t bytes = 0;
  if (arena_.size() + length > arena_.capacity()) bytes += std::max(2 * arena_.size(), arena_.size() + length);
  if (offsets_.size() == offsets_.capacity()) bytes += 2 * offsets_.capacity() * sizeof(std::uint64_t);
  if (2 * (size() + 1) > slots_.slots()) bytes += 2 * slots_.slots() * sizeof(StateId);
  return bytes;
}

void StateStore::truncate(std::size_t n) {
  assert(n >= 1 && n <= size());
  // Last inserted first: the table is then exactly what it was before
  // these insertions (when it did not grow).
  for (std::size_t id = size(); id-- > n;) slots_.erase(static_cast<StateId>(id), [this](StateId i) { return hash_of(i); });
  arena_.resize(offsets_[n]);
  offsets_.resize(n + 1);
}

void StateStore::save(CheckpointWriter& out) const {
  out.raw_vector(offsets_);
  out.raw_vector(arena_);
}

bool StateStore::load(CheckpointReader& in) {
  std::vector<std::uint64_t> offsets = in.raw_vector<std::uint64_t>(std::size_t{1} << 32);
  std::vector<std::uint8_t> arena = in.raw_vector<std::uint8_t>(std::numeric_limits<std::size_t>::max());
  if (offsets.empty() || offsets.front() != 0 || offsets.back() != arena.size()) return false;
  for (std::size_t i = 1; i < offsets.size(); ++i) {
    if (offsets[i] < offsets[i - 1]) return false;
  }
  arena_ = std::move(arena);
  offsets_ = std::move(offsets);
  // The table size an uninterrupted run would have: doubled from 1024
  // while the load exceeds 1/2.
  slots_.reset(size(), 1024);
  for (StateId id = 0; id < size(); ++id) {
    const std::string_view e = encoding(id);
    const std::size_t slot = slots_.probe(hash_bytes(e), [&](StateId other) { return encoding(other) == e; });
    if (slots_.at(slot) != IdTable::kEmpty) return false;
    slots_.set(slot, id);
  }
  return true;
}

bool encoded_collision(std::string_view bytes, std::size_t n, IntegerConfiguration& scratch) {
  // Collisions are read from the integers without building GMP rationals.
  if (!decode_integer_configuration(bytes, n, scratch)) return has_collision(decode_configuration(bytes, n));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (scratch.points[2 * i] == scratch.points[2 * j]) return true;
    }
  }
  return false;
}

}  // namespace ascat
