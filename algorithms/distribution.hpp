#pragma once
/// \file distribution.hpp
/// Exact outcome distributions of an algorithm's Compute.

#include "geometry/point.hpp"

#include <vector>

namespace ascat {

/// One outcome: with `probability`, the destination `destination` (in the
/// robot's local frame).  `coins` is the expected number of coins tossed
/// given this outcome (informational).
struct Outcome {
  Rational probability;
  Point destination;
  Rational coins{0};
};

/// The outcomes enumerated so far plus the probability mass not enumerated
/// (`residual`, non-zero only for truncated infinite distributions).
/// Invariants: probabilities positive, destinations distinct, sum of
/// probabilities + residual == 1.  `exact` is false only for the
/// simulation-only variants whose probabilities are rational
/// approximations of irrational ones.
struct Distribution {
  std::vector<Outcome> outcomes;
  Rational residual{0};
  bool exact = true;

  /// Sum of the listed probabilities.
  Rational total() const;
};

/// Adds `o` to `d`, merging with an outcome of the same destination
/// (probabilities add; coins become the probability-weighted mean).
void add_merged(Distribution& d, const Outcome& o);

/// ceil(log2 k): the fair coins that index a uniform choice among k
/// outcomes (the informational coin count of such a choice).
long coins_for_uniform(std::size_t k);

/// The one-outcome distribution "stay": destination = origin, no coin.
Distribution stay();

}  // namespace ascat
