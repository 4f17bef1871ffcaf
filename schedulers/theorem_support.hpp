#pragma once
/// \file theorem_support.hpp
/// What the schedulers of the paper's adversaries share: reading the
/// algorithm's exact distribution as a black box, coincidence frames, and the
/// error for an unmet hypothesis.

#include "algorithms/algorithm.hpp"
#include "geometry/configuration.hpp"
#include "model/model.hpp"

#include <string>

namespace ascat {

/// Throws InputError "--scheduler NAME needs WHAT" (exit 2 on the command line).
[[noreturn]] void unmet_hypothesis(const std::string& scheduler, const std::string& what);

/// The first alternative of robot `k`'s distribution in `c` under `frame`
/// (view_of), in local coordinates.  Blind algorithms have one alternative.
/// Cost: that of the algorithm.
Distribution distribution_of(const Algorithm& a, const Configuration& c, const Model& m, int k, const Frame& frame,
                             const Expansion& e);

/// The frame of a robot at `p` that sends the local point `u` onto the
/// global point `t`: z = (t - p) / u, direct.  Preconditions: u != 0, t != p.
Frame coincidence_frame(const Point& p, const Point& t, const Point& u);

/// The index of the outcome with u != 0 of largest probability (the first
/// of equals), or -1 when every listed outcome stays.
int most_likely_move(const Distribution& d);

/// The probability of the outcomes with u != 0, plus the residual mass.
Rational moving_mass(const Distribution& d);

/// 2^-k, exactly.
Rational inverse_power_of_two(std::size_t k);

/// Index of the first moving robot, or -1.
int first_moving_robot(const Configuration& c);

}  // namespace ascat
