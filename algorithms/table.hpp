#pragma once
/// \file table.hpp
/// A blind algorithm given by a finite distribution (`--outcomes
/// "1/2:0,0;1/2:1,0"`).  With weak local multiplicity in the model a robot
/// alone stays; without, it always draws from the table (the robots of
/// Theorem 10).

#include "algorithms/algorithm.hpp"

namespace ascat {

/// The catalogue entry of table.  Parameter `outcomes` (no default):
/// `p:x,y;p:x,y;...` with positive probabilities summing to 1; equal
/// destinations are merged.  Sensors: blind, no multiplicity needed.
/// Dimensions: 2, and 1 when every destination is real.  The factory throws
/// InputError for a malformed table, naming --outcomes.
AlgorithmEntry table_entry();

}  // namespace ascat
