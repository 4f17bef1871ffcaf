#include "engine/state_store.hpp"

#include <cassert>
#include <cstring>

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
void put_integer(std::string& out, const mpz_class& z) {
  if (mpz_sizeinbase(z.get_mpz_t(), 2) <= 61) {
    const long v = z.get_si();
    const std::uint64_t zig = v < 0 ? (static_cast<std::uint64_t>(-(v + 1)) << 1) | 1 : static_cast<std::uint64_t>(v) << 1;
    put_varint(out, zig << 1);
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

StateStore::StateStore() : offsets_{0}, slots_(1024, 0) {}

std::pair<StateId, bool> StateStore::insert(std::string_view e) {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash_bytes(e) & mask;; i = (i + 1) & mask) {
    const StateId s = slots_[i];
    if (s == 0) {
      const auto id = static_cast<StateId>(size());
      arena_.insert(arena_.end(), e.begin(), e.end());
      offsets_.push_back(arena_.size());
      slots_[i] = id + 1;
      // Keep the load below 1/2 so that probes stay short.
      if (2 * size() > slots_.size()) grow();
      return {id, true};
    }
    if (encoding(s - 1) == e) return {s - 1, false};
  }
}

std::optional<StateId> StateStore::find(std::string_view e) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = hash_bytes(e) & mask;; i = (i + 1) & mask) {
    const StateId s = slots_[i];
    if (s == 0) return std::nullopt;
    if (encoding(s - 1) == e) return s - 1;
  }
}

void StateStore::grow() {
  std::vector<StateId> next(slots_.size() * 2, 0);
  const std::size_t mask = next.size() - 1;
  for (StateId id = 0; id < size(); ++id) {
    std::size_t i = hash_bytes(encoding(id)) & mask;
    while (next[i] != 0) i = (i + 1) & mask;
    next[i] = id + 1;
  }
  slots_.swap(next);
}

std::size_t StateStore::memory_bytes() const {
  return arena_.capacity() + offsets_.capacity() * sizeof(std::uint64_t) + slots_.capacity() * sizeof(StateId);
}

}  // namespace ascat
