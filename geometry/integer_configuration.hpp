#pragma once
/// \file integer_configuration.hpp
/// The integer fast path of exact geometry: a configuration as Gaussian
/// integers over one common denominator, and overflow-checked 128-bit
/// arithmetic.  Nothing here rounds: an operation whose exact result does
/// not fit throws IntegerOverflow, and the caller takes the GMP path.

#include "geometry/configuration.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace ascat {

using i128 = __int128;
using u128 = unsigned __int128;

/// Thrown by the checked operations below when an exact result leaves its
/// range.  Not a user error: it only sends a computation to the GMP path.
struct IntegerOverflow {};

/// Bound on the parts of the integers of an IntegerConfiguration and of its
/// denominator: |v| < 2^61, so that a product of two differences of such
/// values (< 2^124) and sums of two of them fit in 128 bits.
constexpr std::int64_t kIntegerLimit = std::int64_t{1} << 61;

struct GaussianInteger {
  std::int64_t x = 0;
  std::int64_t y = 0;
  friend bool operator==(const GaussianInteger& a, const GaussianInteger& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const GaussianInteger& a, const GaussianInteger& b) { return !(a == b); }
};

/// Robot i's l is points[2i] / den and its d is points[2i+1] / den.
/// Invariants: den > 0; every |part| and den below kIntegerLimit.  The
/// representation need not be reduced (a common factor of den and every
/// part is allowed).
struct IntegerConfiguration {
  std::int64_t den = 1;
  std::vector<GaussianInteger> points;
  std::size_t robots() const { return points.size() / 2; }
};

/// `c` over the least common denominator of its coordinates, when every
/// value fits below kIntegerLimit.  Cost: O(n) gcds, no GMP allocation.
std::optional<IntegerConfiguration> to_integer_configuration(const Configuration& c);

/// The exact configuration `c` represents.
Configuration to_configuration(const IntegerConfiguration& c);

namespace checked {

inline i128 mul(i128 a, i128 b) {
  i128 r;
  if (__builtin_mul_overflow(a, b, &r)) throw IntegerOverflow{};
  return r;
}
inline i128 add(i128 a, i128 b) {
  i128 r;
  if (__builtin_add_overflow(a, b, &r)) throw IntegerOverflow{};
  return r;
}
inline i128 sub(i128 a, i128 b) {
  i128 r;
  if (__builtin_sub_overflow(a, b, &r)) throw IntegerOverflow{};
  return r;
}
/// `v` as a part of an IntegerConfiguration (|v| < kIntegerLimit).
inline std::int64_t narrow(i128 v) {
  if (v >= kIntegerLimit || v <= -kIntegerLimit) throw IntegerOverflow{};
  return static_cast<std::int64_t>(v);
}

}  // namespace checked

/// |v| as an unsigned value; exact for every i128, the most negative included
/// (negating it in i128 would overflow, so the negation is done unsigned).
inline u128 abs128(i128 v) { return v < 0 ? u128{0} - static_cast<u128>(v) : static_cast<u128>(v); }

/// Greatest common divisor of the whole values; gcd(a, 0) = a, gcd(0, 0) = 0.
/// Binary (Stein) algorithm on 64 bits, Euclid's on 128 bits until both
/// operands fit in 64.  Cost: O(log) divisions.
std::uint64_t gcd64(std::uint64_t a, std::uint64_t b);
u128 gcd128(u128 a, u128 b);

}  // namespace ascat
