#pragma once
/// \file sample_outcome.hpp
/// Draws one outcome of an algorithm's distribution, exactly.

#include "algorithms/algorithm.hpp"
#include "schedulers/rng.hpp"

#include <functional>

namespace ascat {

/// Draws u uniform on [0, 1) (a 64-bit dyadic) and returns the first outcome
/// whose cumulative probability exceeds u.  When u falls in the residual
/// mass of a truncated distribution, the distribution is enumerated again
/// with twice as many outcomes (`again(k)` returns the distribution with k
/// outcomes), up to 2^20 outcomes, after which the last outcome is taken.
/// Precondition: the distribution has at least one outcome.
Outcome sample_outcome(const Distribution& d, const std::function<Distribution(std::size_t)>& again,
                       std::size_t listed, Rng& rng);

}  // namespace ascat
