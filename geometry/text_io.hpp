#pragma once
/// \file text_io.hpp
/// Text spelling of exact values, exactly as the certificate format fixes it (docs/certificates.md): a rational
/// is "p/q" or "p" (q > 0, reduced or not), a point is "x,y".

#include "geometry/point.hpp"

#include <string>
#include <string_view>

namespace ascat {

/// Parses "p", "p/q", "-p/q" (optional leading sign on p only, q > 0).
/// Throws InputError naming `text` (cut by excerpt(), geometry/errors.hpp)
/// when it is malformed.  The result is canonicalised (reduced).
Rational parse_rational(std::string_view text);

/// Parses "x,y" with two rationals.  Throws InputError naming `text` (cut
/// by excerpt()).
Point parse_point(std::string_view text);

/// "p/q" in lowest terms, or "p" when the denominator is 1.
std::string format_rational(const Rational& q);

/// "x,y", each coordinate as format_rational.
std::string format_point(const Point& p);

/// Decimal rendering for humans (never used for a decision).
double to_double(const Rational& q);

}  // namespace ascat
