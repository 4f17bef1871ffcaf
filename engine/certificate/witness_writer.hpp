#pragma once
/// \file witness_writer.hpp
/// Writes the certificate (`ascat-witness/1`, docs/certificates.md) of a good end
/// component: a small closed, strongly connected sub-component with a shared
/// location and a compute of every robot, and a shortest positive-
/// probability prefix into it from the start.  It builds a Certificate
/// (engine/certificate/certificate.hpp) and writes it with certificate_to_json().

#include "engine/analysis/end_components.hpp"
#include "engine/certificate/certificate.hpp"
#include "engine/explore/explorer.hpp"

#include <optional>

namespace ascat {

struct Witness {
  Json document;                   ///< certificate_to_json() of the certificate built
  std::size_t states = 0;          ///< listed states
  std::size_t actions = 0;         ///< listed actions
  std::size_t prefix_steps = 0;
  /// Squared scale of one cycle through a collision state (product of the
  /// maps' |a|^2 along it); 1 for a loop that neither shrinks nor grows.
  Rational loop_scale2{1};
  bool scale_consistent = true;    ///< every cycle has scale 1 (needed when min-move > 0)
  bool minimised = false;          ///< a one-action-per-state sub-component was found
};

/// Builds the certificate of good component `component`.  `stats` goes into
/// the free-form `stats` object.  Precondition: is_good_component() holds.
/// Polls the installed StopSignal (algorithms/distribution.hpp) and admits
/// its large allocations through it: a limit reached throws out of it, and
/// no certificate exists then.
Witness make_witness(const Explorer& explorer, const EndComponents& ec, std::size_t component,
                     const Configuration& start, const Model& model, const Algorithm& algorithm,
                     const Json& stats);

}  // namespace ascat
