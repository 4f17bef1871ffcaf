#include "geometry/integer_configuration.hpp"

namespace ascat {

std::uint64_t gcd64(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  if (b == 0) return a;
  const int shift = __builtin_ctzll(a | b);
  a >>= __builtin_ctzll(a);
  do {
    b >>= __builtin_ctzll(b);
    if (a > b) std::swap(a, b);
    b -= a;
  } while (b != 0);
  return a << shift;
}

u128 gcd128(u128 a, u128 b) {
  // Euclid's algorithm while an operand needs more than 64 bits, then the
  // binary algorithm.  When b reaches 0 first, a is the gcd and may itself
  // need all 128 bits: it must be returned whole, not narrowed to 64 bits.
  constexpr u128 k64 = static_cast<u128>(1) << 64;
  while (b != 0 && (a >= k64 || b >= k64)) {
    const u128 t = a % b;
    a = b;
    b = t;
  }
  if (b == 0) return a;
  return gcd64(static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b));
}

std::optional<IntegerConfiguration> to_integer_configuration(const Configuration& c) {
  auto fits = [](const mpz_class& z) { return mpz_fits_slong_p(z.get_mpz_t()) != 0; };
  IntegerConfiguration out;
  i128 den = 1;
  for (const Robot& r : c) {
    for (const Point* p : {&r.l, &r.d}) {
      for (const Rational* v : {&p->x, &p->y}) {
        if (!fits(v->get_den())) return std::nullopt;
        const std::uint64_t d = static_cast<std::uint64_t>(v->get_den().get_si());
        den = den / static_cast<i128>(gcd64(static_cast<std::uint64_t>(den), d)) * static_cast<i128>(d);
        if (den >= kIntegerLimit) return std::nullopt;
      }
    }
  }
  out.den = static_cast<std::int64_t>(den);
  out.points.reserve(2 * c.size());
  auto scaled = [&](const Rational& v, std::int64_t& part) {
    if (!fits(v.get_num())) return false;
    const i128 s = static_cast<i128>(v.get_num().get_si()) * (den / v.get_den().get_si());
    if (s >= kIntegerLimit || s <= -kIntegerLimit) return false;
    part = static_cast<std::int64_t>(s);
    return true;
  };
  for (const Robot& r : c) {
    for (const Point* p : {&r.l, &r.d}) {
      GaussianInteger g;
      if (!scaled(p->x, g.x) || !scaled(p->y, g.y)) return std::nullopt;
      out.points.push_back(g);
    }
  }
  return out;
}

Configuration to_configuration(const IntegerConfiguration& c) {
  Configuration out(c.robots());
  const mpz_class den(static_cast<long>(c.den));
  auto value = [&](std::int64_t v) {
    Rational q(mpz_class(static_cast<long>(v)), den);
    q.canonicalize();
    return q;
  };
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].l = Point(value(c.points[2 * i].x), value(c.points[2 * i].y));
    out[i].d = Point(value(c.points[2 * i + 1].x), value(c.points[2 * i + 1].y));
  }
  return out;
}

}  // namespace ascat
