#include "geometry/point.hpp"

#include "geometry/text_io.hpp"

#include <cassert>

namespace ascat {

Point operator/(const Point& a, const Point& b) {
  assert(!b.is_zero());
  // a / b = a * conj(b) / |b|^2.
  const Rational n = norm2(b);
  return {(a.x * b.x + a.y * b.y) / n, (a.y * b.x - a.x * b.y) / n};
}

std::size_t hash_value(const Point& p) {
  const std::size_t h = hash_value(p.x);
  return h ^ (hash_value(p.y) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}

std::ostream& operator<<(std::ostream& os, const Point& p) { return os << format_point(p); }

}  // namespace ascat
