#include "engine/explore/state_store.hpp"

#include <new>

#include "engine/io/checkpoint.hpp"
#include "geometry/errors.hpp"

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
/// The common tail of the integer encoders: the values vx, vy over the
/// denominator n (in stored order, index 0 the origin) reduced by their
/// gcd, checked against the small range and appended.
bool emit_reduced(i128* vx, i128* vy, std::size_t m, i128 n, std::string& out, std::size_t max_bits, bool& within,
                  std::size_t* exact_bits) {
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
  return emit_reduced(vx, vy, m, n, out, max_bits, within, exact_bits);
}

/// The unsigned 256-bit product of a and b, as (hi, lo).
void mul_wide(u128 a, u128 b, u128& hi, u128& lo) {
  const u128 mask = (static_cast<u128>(1) << 64) - 1;
  const u128 a0 = a & mask, a1 = a >> 64, b0 = b & mask, b1 = b >> 64;
  const u128 p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const u128 mid = (p00 >> 64) + (p01 & mask) + (p10 & mask);
  lo = (p00 & mask) | (mid << 64);
  hi = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
}

/// The sign of a/n - b/m, for n, m > 0 below 2^126 and |a|, |b| below 2^127.
int compare_fractions(i128 a, i128 n, i128 b, i128 m) {
  if (n == m) return a < b ? -1 : (a > b ? 1 : 0);
  const int sa = (a > 0) - (a < 0), sb = (b > 0) - (b < 0);
  if (sa != sb) return sa < sb ? -1 : 1;
  if (sa == 0) return 0;
  u128 h1, l1, h2, l2;
  mul_wide(abs128(a), static_cast<u128>(m), h1, l1);
  mul_wide(abs128(b), static_cast<u128>(n), h2, l2);
  const int mag = h1 != h2 ? (h1 < h2 ? -1 : 1) : (l1 != l2 ? (l1 < l2 ? -1 : 1) : 0);
  return sa > 0 ? mag : -mag;
}

/// The integer path of the permutation-aware canonical form: the same
/// candidates in the same order as symmetric_canonical_form()
/// (geometry/canonical_form.hpp), each an exact map onto Gaussian integers
/// over its own denominator, compared across candidates by exact cross
/// multiplication (256-bit products), then encoded as encode_integers()
/// encodes.  `position[k]` receives the index of robot k in the result.
bool encode_integers_symmetric(const GaussianInteger* pts, std::size_t m, std::int64_t den, Quotient q,
                               std::string& out, std::size_t max_bits, bool& within, std::size_t* exact_bits,
                               std::uint16_t* position) {
  if (m > 64) return false;
  const std::size_t n = m / 2;
  i128 bx[64], by[64], bn = 1;  // the best candidate so far, in listed order
  std::uint16_t border[32];
  bool have = false;
  i128 cx[64], cy[64];  // the current candidate's images, by point index
  std::uint16_t order[32];
  // kind 0: translation; 1: direct; 2: mirrored.
  auto consider = [&](std::size_t a, i128 dx, i128 dy, i128 nn, int kind) {
    const i128 x0 = pts[2 * a].x, y0 = pts[2 * a].y;
    auto image = [&](std::size_t i) {
      const i128 wx = static_cast<i128>(pts[i].x) - x0, wy = static_cast<i128>(pts[i].y) - y0;
      if (kind == 0) {
        cx[i] = wx;
        cy[i] = wy;
      } else {
        cx[i] = wx * dx + wy * dy;
        cy[i] = kind == 1 ? wy * dx - wx * dy : wx * dy - wy * dx;
      }
    };
    // The anchor's destination comes first in the order after l0 = 0: most
    // candidates are decided by it alone.
    image(2 * a + 1);
    bool smaller = !have;
    if (have) {
      int c = compare_fractions(cx[2 * a + 1], nn, bx[1], bn);
      if (c == 0) c = compare_fractions(cy[2 * a + 1], nn, by[1], bn);
      if (c > 0) return;
      smaller = c < 0;
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (i != 2 * a + 1) image(i);
    }
    // The other robots sorted by their images (all over nn), stably: an
    // insertion sort in label order, as std::stable_sort orders them.
    order[0] = static_cast<std::uint16_t>(a);
    std::size_t k = 1;  // order[1, k) is sorted
    for (std::size_t r = 0; r < n; ++r) {
      if (r == a) continue;
      auto less = [&](std::size_t u, std::size_t v) {
        for (std::size_t t = 0; t < 2; ++t) {
          if (cx[2 * u + t] != cx[2 * v + t]) return cx[2 * u + t] < cx[2 * v + t];
          if (cy[2 * u + t] != cy[2 * v + t]) return cy[2 * u + t] < cy[2 * v + t];
        }
        return false;
      };
      std::size_t j = k++;
      while (j > 1 && less(r, order[j - 1])) {
        order[j] = order[j - 1];
        --j;
      }
      order[j] = static_cast<std::uint16_t>(r);
    }
    if (!smaller) {
      // Equal destinations of the anchor: compare the rest in listed order.
      int c = 0;
      for (std::size_t i = 1; i < n && c == 0; ++i) {
        const std::size_t r = order[i];
        for (std::size_t t = 0; t < 2 && c == 0; ++t) {
          c = compare_fractions(cx[2 * r + t], nn, bx[2 * i + t], bn);
          if (c == 0) c = compare_fractions(cy[2 * r + t], nn, by[2 * i + t], bn);
        }
      }
      if (c >= 0) return;
    }
    have = true;
    bn = nn;
    border[0] = static_cast<std::uint16_t>(a);
    bx[0] = cx[2 * a];
    by[0] = cy[2 * a];
    bx[1] = cx[2 * a + 1];
    by[1] = cy[2 * a + 1];
    for (std::size_t i = 1; i < n; ++i) {
      border[i] = order[i];
      for (std::size_t t = 0; t < 2; ++t) {
        bx[2 * i + t] = cx[2 * order[i] + t];
        by[2 * i + t] = cy[2 * order[i] + t];
      }
    }
  };
  for (std::size_t a = 0; a < n; ++a) {
    const GaussianInteger x0 = pts[2 * a];
    bool any = false;
    if (q != Quotient::translation) {
      for (std::size_t i = 0; i < m; ++i) {
        if (pts[i] == x0) continue;
        bool seen = false;
        for (std::size_t j = 0; j < i && !seen; ++j) seen = pts[j] == pts[i];
        if (seen) continue;
        any = true;
        const i128 dx = static_cast<i128>(pts[i].x) - x0.x, dy = static_cast<i128>(pts[i].y) - x0.y;
        const i128 nn = dx * dx + dy * dy;
        consider(a, dx, dy, nn, 1);
        if (q == Quotient::similarity) consider(a, dx, dy, nn, 2);
      }
    }
    if (!any) consider(a, 0, 0, den, 0);
  }
  for (std::size_t i = 0; i < n; ++i) position[border[i]] = static_cast<std::uint16_t>(i);
  return emit_reduced(bx, by, m, bn, out, max_bits, within, exact_bits);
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

RobotSymmetry parse_robot_symmetry(const std::string& s) {
  if (s == "none") return RobotSymmetry::none;
  if (s == "robots") return RobotSymmetry::robots;
  throw InputError("unknown --symmetry '" + excerpt(s) + "' (expected none or robots)");
}

std::string to_string(RobotSymmetry s) { return s == RobotSymmetry::robots ? "robots" : "none"; }

std::size_t encode_canonical(const Configuration& c, Quotient q, RobotSymmetry sym, std::string& out,
                             std::vector<std::uint16_t>& position) {
  if (sym == RobotSymmetry::none) {
    position.resize(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) position[k] = static_cast<std::uint16_t>(k);
    return encode_canonical(c, q, out);
  }
  // The reference: GMP rationals only, independent of the integer encoder.
  SymmetricCanonical can = symmetric_canonical_form(c, q);
  encode_configuration(can.configuration, out);
  position = std::move(can.position);
  return coordinate_bits(can.configuration);
}

IntegerEncoding encode_canonical(const IntegerConfiguration& c, Quotient q, RobotSymmetry sym, std::size_t max_bits,
                                 std::string& out, std::vector<std::uint16_t>& position) {
  const std::size_t n = c.points.size() / 2;
  position.resize(n);
  if (sym == RobotSymmetry::none) {
    for (std::size_t k = 0; k < n; ++k) position[k] = static_cast<std::uint16_t>(k);
    return encode_canonical(c, q, max_bits, out);
  }
  bool within = false;
  const std::size_t size = out.size();
  if (!encode_integers_symmetric(c.points.data(), c.points.size(), c.den, q, out, max_bits, within, nullptr,
                                 position.data())) {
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

StateStore::StateStore() : offsets_{0}, slots_(1024, IdTags::from_hash) { sync_view(); }

StateStore::StateStore(const StateStore& o)
    : arena_(o.arena_), generation_(o.generation_), offsets_(o.offsets_), slots_(o.slots_) {
  sync_view();
}

StateStore::StateStore(StateStore&& o) noexcept : StateStore() { swap(o); }

StateStore& StateStore::operator=(StateStore o) noexcept {
  swap(o);
  return *this;
}

void StateStore::swap(StateStore& o) noexcept {
  arena_.swap(o.arena_);
  std::swap(generation_, o.generation_);
  offsets_.swap(o.offsets_);
  std::swap(slots_, o.slots_);
  sync_view();
  o.sync_view();
}

void StateStore::sync_view() {
  // Compared first: an unchanged line stays shared in the readers' caches.
  if (view_.arena != arena_.data()) view_.arena = arena_.data();
  if (view_.offsets != offsets_.data()) view_.offsets = offsets_.data();
}

std::uint64_t StateStore::hash_of(StateId id) const { return hash_bytes(encoding(id)); }

StateStore::Key::Key(std::string_view e) : bytes(e), hash(hash_bytes(e)) {}

std::pair<StateId, bool> StateStore::insert(const Key& k) {
  return insert_at(k.bytes, slots_.probe(k.hash, [&](StateId id) { return encoding(id) == k.bytes; }), k.hash);
}

std::size_t StateStore::start_slot(std::uint64_t hash, const Hint& hint) const {
  return hint.generation == generation_ ? hint.slot : hash;
}

std::pair<StateId, bool> StateStore::insert(std::string_view e, const Hint& hint) {
  // The slots from the home slot to the hint's were occupied by other
  // states when the hint was taken, and still are: the table has neither
  // grown nor lost a state since (the generation says so).  Any state
  // stored since lies at or after the hint's slot, so probing on from
  // there finds `e` if it is stored, or the slot it goes to.
  const std::uint64_t hash = hint.hashed ? hint.hash : hash_bytes(e);
  return insert_at(e, slots_.probe_at(hash, [&](StateId id) { return encoding(id) == e; }, start_slot(hash, hint)), hash);
}

std::pair<StateId, bool> StateStore::insert_at(std::string_view e, std::size_t slot, std::uint64_t hash) {
  if (slots_.at(slot) != IdTable::kEmpty) return {slots_.at(slot), false};
  const auto id = static_cast<StateId>(size());
  try {
    // As bytes of the arena's own type, so that the copy is one memmove
    // (from chars it is a loop of conversions).
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(e.data());
    arena_.insert(arena_.end(), bytes, bytes + e.size());
    offsets_.push_back(arena_.size());
  } catch (...) {
    // The arena may have moved before the offsets failed to grow.
    sync_view();
    throw;
  }
  slots_.set(slot, id, hash);
  // Keep the load below 1/2 so that probes stay short.
  if (2 * size() > slots_.slots()) {
    slots_.grow(static_cast<StateId>(size()), [this](StateId id) { return hash_of(id); });
    ++generation_;
  }
  sync_view();
  return {id, true};
}

void StateStore::prefetch(std::string_view e) const { slots_.prefetch(hash_bytes(e)); }

void StateStore::prefetch(std::string_view e, const Hint& hint) const {
  if (hint.generation == generation_) {
    slots_.prefetch_slot(hint.slot);
  } else {
    slots_.prefetch_slot(hint.hashed ? hint.hash : hash_bytes(e));
  }
}

std::optional<StateId> StateStore::find(const Key& k, Hint* hint) const {
  const std::size_t slot = slots_.probe(k.hash, [&](StateId id) { return encoding(id) == k.bytes; });
  if (slots_.at(slot) != IdTable::kEmpty) return slots_.at(slot);
  if (hint != nullptr) *hint = Hint{slot, generation_, k.hash, true};
  return std::nullopt;
}

void StateStore::clear() {
  arena_.clear();
  offsets_.assign(1, 0);
  slots_.reset(0, slots_.slots());
  ++generation_;
  sync_view();
}

std::size_t StateStore::slots_for(std::size_t states) const {
  std::size_t n = slots_.slots();
  while (2 * states > n) n *= 2;
  return n;
}

void StateStore::reserve(std::size_t states, std::size_t bytes) {
  if (!reserve_space(states, bytes)) throw std::bad_alloc();
  reserve_table(states);
}

bool StateStore::table_grows(std::size_t states) const { return slots_for(size() + states) > slots_.slots(); }

void StateStore::reserve_table(std::size_t states) {
  if (!table_grows(states)) return;
  // IdTable::grow() builds the new table beside the old one, so a refused
  // allocation leaves the store as it was.
  slots_.grow(static_cast<StateId>(size()), [this](StateId id) { return hash_of(id); }, slots_for(size() + states));
  ++generation_;
}

bool StateStore::reserve_space(std::size_t states, std::size_t bytes) {
  // At least doubling, so that a reserve before every batch still costs
  // amortised O(1) per state.
  try {
    if (arena_.size() + bytes > arena_.capacity()) arena_.reserve(std::max(2 * arena_.capacity(), arena_.size() + bytes));
    if (offsets_.size() + states > offsets_.capacity()) {
      offsets_.reserve(std::max(2 * offsets_.capacity(), offsets_.size() + states));
    }
  } catch (const std::bad_alloc&) {
    sync_view();
    return false;
  }
  sync_view();
  return true;
}

std::size_t StateStore::reserve_growth(std::size_t states, std::size_t bytes) const {
  std::size_t grow = 0;
  if (arena_.size() + bytes > arena_.capacity()) grow += std::max(2 * arena_.capacity(), arena_.size() + bytes);
  if (offsets_.size() + states > offsets_.capacity()) {
    grow += std::max(2 * offsets_.capacity(), offsets_.size() + states) * sizeof(std::uint64_t);
  }
  const std::size_t slots = slots_for(size() + states);
  if (slots > slots_.slots()) grow += slots * sizeof(StateId);
  return grow;
}

std::size_t StateStore::memory_bytes() const {
  return arena_.size() + offsets_.size() * sizeof(std::uint64_t) + slots_.bytes();
}

std::size_t StateStore::capacity_bytes() const {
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
  ++generation_;
  arena_.resize(offsets_[n]);
  offsets_.resize(n + 1);
  sync_view();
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
  ++generation_;
  // Before the checks below, which may return with the store as it is now.
  sync_view();
  for (StateId id = 0; id < size(); ++id) {
    const std::string_view e = encoding(id);
    const std::uint64_t hash = hash_bytes(e);
    const std::size_t slot = slots_.probe(hash, [&](StateId other) { return encoding(other) == e; });
    if (slots_.at(slot) != IdTable::kEmpty) return false;
    slots_.set(slot, id, hash);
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
