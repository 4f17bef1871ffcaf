#pragma once
/// \file point.hpp
/// Exact points of the plane, read as complex rationals `x + iy`.  The line
/// is the real axis (`y = 0`).

#include "geometry/exact.hpp"

#include <cstddef>
#include <ostream>

namespace ascat {

/// A point (or vector) with exact rational coordinates, with the field
/// operations of Q(i).  Division by zero is a precondition violation.
struct Point {
  Rational x{0};
  Rational y{0};

  Point() = default;
  Point(Rational x_, Rational y_) : x(std::move(x_)), y(std::move(y_)) {}
  explicit Point(long x_) : x(x_), y(0) {}
  // mpq_class's move constructor is not noexcept (it re-initialises the
  // source), so containers of points would copy on reallocation.  Swapping
  // with freshly initialised values cannot throw in GMP >= 6.2 (mpq_init no
  // longer allocates), which makes a noexcept move honest.
  Point(const Point&) = default;
  Point& operator=(const Point&) = default;
  Point(Point&& o) noexcept { x.swap(o.x); y.swap(o.y); }
  Point& operator=(Point&& o) noexcept {
    x.swap(o.x);
    y.swap(o.y);
    return *this;
  }

  bool is_zero() const { return sgn(x) == 0 && sgn(y) == 0; }
  bool is_real() const { return sgn(y) == 0; }

  friend bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Point& a, const Point& b) { return !(a == b); }
  /// Lexicographic order (x first, then y): a total order for sets and
  /// canonical forms, not a geometric one.
  friend bool operator<(const Point& a, const Point& b) {
    const int c = cmp(a.x, b.x);
    return c < 0 || (c == 0 && a.y < b.y);
  }
  friend Point operator+(const Point& a, const Point& b) { return {a.x + b.x, a.y + b.y}; }
  friend Point operator-(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y}; }
  friend Point operator-(const Point& a) { return {-a.x, -a.y}; }
  friend Point operator*(const Point& a, const Point& b) {
    return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x};
  }
  friend Point operator*(const Rational& s, const Point& a) { return {s * a.x, s * a.y}; }
  /// Complex division; precondition: `b` is not zero.
  friend Point operator/(const Point& a, const Point& b);
  Point& operator+=(const Point& o) { x += o.x; y += o.y; return *this; }
  Point& operator-=(const Point& o) { x -= o.x; y -= o.y; return *this; }
};

/// Complex conjugate: the mirror image in the real axis.
inline Point conj(const Point& p) { return {p.x, -p.y}; }
/// Squared Euclidean norm |p|^2 (exact; the norm itself is irrational in general).
inline Rational norm2(const Point& p) { return p.x * p.x + p.y * p.y; }
/// Squared distance.
inline Rational dist2(const Point& a, const Point& b) { return norm2(a - b); }
/// Scalar product <a, b>.
inline Rational dot(const Point& a, const Point& b) { return a.x * b.x + a.y * b.y; }
/// Cross product a.x b.y - a.y b.x (twice the signed area of (0, a, b)).
inline Rational cross(const Point& a, const Point& b) { return a.x * b.y - a.y * b.x; }

std::size_t hash_value(const Point& p);

struct PointHash {
  std::size_t operator()(const Point& p) const { return hash_value(p); }
};

/// Prints the certificate spelling "x,y".
std::ostream& operator<<(std::ostream& os, const Point& p);

}  // namespace ascat
