#pragma once
/// \file exact.hpp
/// The exact field of ascat: `CGAL::Exact_rational`, which must be GMP's
/// `mpq_class` (CGAL_USE_GMPXX, set by linking CGAL::CGAL).  Every decision
/// of the engine is taken over this type.

#include <CGAL/Exact_rational.h>
#include <gmpxx.h>

#include <cstddef>
#include <type_traits>

namespace ascat {

using Rational = CGAL::Exact_rational;
static_assert(std::is_same_v<Rational, mpq_class>,
              "CGAL::Exact_rational must be mpq_class: link CGAL::CGAL (CGAL_USE_GMPXX)");

using Integer = mpz_class;

/// Sign of a rational: -1, 0 or 1.  Cost: O(1).
inline int sign(const Rational& q) { return sgn(q); }

/// Absolute value.
inline Rational abs_value(const Rational& q) { return q < 0 ? Rational(-q) : q; }

/// 2^e as an exact rational (e may be negative).
Rational power_of_two(long e);

/// Hash of a rational, stable across runs (depends only on the value).
std::size_t hash_value(const Rational& q);

}  // namespace ascat
