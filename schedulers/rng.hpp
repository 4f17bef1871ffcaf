#pragma once
/// \file rng.hpp
/// A seeded random source with platform-independent draws: std::mt19937_64
/// is specified bit for bit, but the standard distributions are not, so we
/// derive every draw ourselves.  Same seed, same run, on every machine.

#include "geometry/exact.hpp"

#include <cstdint>
#include <random>

namespace ascat {

class Rng {
public:
  explicit Rng(std::uint64_t seed) : engine_(seed), seed_(seed) {}

  std::uint64_t seed() const { return seed_; }
  std::uint64_t bits() { return engine_(); }
  /// Uniform on {0, ..., n-1}, by rejection.  Precondition: n > 0.
  std::uint64_t uniform(std::uint64_t n);
  bool coin() { return (engine_() >> 63) != 0; }
  /// A dyadic rational uniform on [0, 1): k / 2^64.
  Rational unit();

private:
  std::mt19937_64 engine_;
  std::uint64_t seed_;
};

}  // namespace ascat
