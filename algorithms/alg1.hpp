#pragma once
/// \file alg1.hpp
/// Algorithm 1 of the paper (blind rigid ASYNC scattering in the plane).
/// A robot alone stays; otherwise it draws i with P(i) = 2^-(i+1) (the
/// while loop of the paper) and moves to u(i) in its own frame.

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of Algorithm 1.  Parameters: `u` (default `circle`,
/// see make_u_sequence), `weights` (`geometric`, default and exact; or
/// `inverse-square`, the 6/(pi^2 i^2) variant of Section 6, for simulation
/// only: its probabilities are rational approximations and the
/// distribution is marked inexact).  Sensors: blind + weak local
/// multiplicity.  Dimensions: 2, and 1 when every u value is real.  The
/// factory throws InputError for a malformed u.
AlgorithmEntry alg1_entry();

}  // namespace ascat
