#pragma once
/// \file rational_sqrt.hpp
/// Rational lower bounds of square roots, for the rationalised algorithms
/// (docs/algorithms.md, "Decisions and deviations"): a length that must not exceed an
/// irrational one is chosen by comparing squares.

#include "geometry/exact.hpp"

namespace ascat {

/// A rational `s` with `0 <= s`, `s*s <= q` and `s >= (16/17) sqrt(q)`:
/// `isqrt(floor(q 4^m)) / 2^m` for the least `m >= 0` whose integer root
/// is at least 16 (or exact when `q` is a perfect square of a rational).
/// Deterministic; depends only on the value of `q`.  Precondition: q >= 0.
Rational sqrt_lower_bound(const Rational& q);

}  // namespace ascat
