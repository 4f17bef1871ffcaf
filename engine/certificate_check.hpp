#pragma once
/// \file certificate_check.hpp
/// The independent checker of `ascat-witness/1` certificates (WITNESS.md,
/// DESIGN.md §4, docs/certificates.md "Checking a certificate").  It uses
/// only the model rules (engine/model_rules.hpp) and the algorithms, never
/// the explorer: everything a certificate claims is recomputed from scratch
/// with exact rationals.

#include "engine/json_io.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ascat {

struct CheckOptions {
  /// How far an infinite distribution is expanded to find a prefix step's
  /// outcome (WITNESS.md point 7).  The checker expands in rounds (64, 512,
  /// then this bound) and stops as soon as the outcome is found.
  std::size_t max_prefix_outcomes = 4096;
};

struct CheckResult {
  bool valid = false;
  /// Empty when valid; otherwise names the failing state / action / outcome
  /// or prefix step, e.g. "state 2, action 0 (compute, robot 1): outcomes
  /// differ from the algorithm's distribution ...".
  std::string reason;
  /// Informational findings (loop scale, sizes).  Filled for valid
  /// certificates; may be partial for invalid ones.
  std::vector<std::string> notes;
  /// The squared scale factor of the loops through the first listed
  /// collision state c: 1 when every loop keeps the concrete size (the
  /// product of |M.a|^2 over the maps of every closed walk is 1); otherwise
  /// the product over one closed walk through c whose product is not 1.
  /// > 1: the concrete configuration shrinks at every turn (valid only with
  /// min_move = 0); < 1: it grows.  With min_move > 0 a valid certificate
  /// always has 1 (the scale rule).  Unset when the check stopped earlier.
  std::optional<Rational> loop_scale2;
  std::size_t states = 0;   ///< listed states
  std::size_t actions = 0;  ///< listed actions
};

/// Re-checks a certificate from scratch: all seven points of WITNESS.md
/// plus the scale rule for min_move > 0.  Throws InputError naming the
/// field for a malformed document (missing or mistyped field, bad rational
/// or point, wrong "format", unknown algorithm or parameter, robot count
/// different from model.robots); returns valid = false with a precise
/// reason for a well-formed certificate that proves nothing.
CheckResult check_certificate(const Json& doc, const CheckOptions& options = {});

}  // namespace ascat
