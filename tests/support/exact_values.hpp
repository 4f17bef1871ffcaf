#pragma once
// Small constructors of exact values shared by the tests.
#include "geometry/point.hpp"

namespace ascat::test {

/// The reduced rational n/d.
inline Rational q(long n, long d = 1) {
  Rational r(n, d);
  r.canonicalize();
  return r;
}

/// The point (x, y) with integer coordinates.
inline Point pt(long x, long y) { return {q(x), q(y)}; }

/// The point (x, y) with rational coordinates.
inline Point pt(const Rational& x, const Rational& y) { return {x, y}; }

}  // namespace ascat::test
