#pragma once
/// \file certificate_check.hpp
/// The independent checker of `ascat-witness/1` certificates
/// (docs/certificates.md, "Checking a certificate").  It uses
/// only the model rules (model/model_rules.hpp) and the algorithms, never
/// the explorer: everything a certificate claims is recomputed from scratch
/// with exact rationals.  It reads nothing: `ascat verify` reads the
/// document with certificate_from_json() (engine/certificate/certificate.hpp).

#include "engine/certificate/certificate.hpp"

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ascat {

struct CheckOptions {
  /// How far an infinite distribution is expanded to find a prefix step's
  /// outcome (point 7 of the format).  The checker expands in rounds (64, 512,
  /// then this bound) and stops as soon as the outcome is found.
  std::size_t max_prefix_outcomes = 4096;
  /// When set, the checker polls this flag (a relaxed load between two
  /// steps of exact arithmetic, so at least several times a second on any
  /// certificate) and throws Interrupted (geometry/errors.hpp) once it is
  /// true.  `ascat verify` sets it from its SIGINT handler.  The memory of
  /// an interrupted check is not freed (a caller that goes on leaks it):
  /// freeing a large certificate takes longer than stopping.
  const std::atomic<bool>* interrupt = nullptr;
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

/// Re-checks a well-formed certificate from scratch: all seven points of the
/// format (docs/certificates.md) plus the scale rule for min_move > 0.
/// Throws InputError for an unknown algorithm or parameter (make_algorithm()),
/// which is a malformed document like those certificate_from_json() refuses;
/// returns valid = false with a precise reason for a well-formed certificate
/// that proves nothing.  Reasons quote certificate values only cut short
/// (excerpt()).  Costs O(N log N) exact comparisons for a certificate with N
/// listed outcomes, plus the algorithm's distributions.
CheckResult check_certificate(const Certificate& certificate, const CheckOptions& options = {});

}  // namespace ascat
