#pragma once
/// \file u_sequence.hpp
/// The sequences u(i) of Algorithm 1 (paper, Section 4).

#include "geometry/point.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ascat {

/// A computable sequence of rational points u(0), u(1), ...
class USequence {
public:
  virtual ~USequence() = default;
  virtual Point at(std::size_t i) const = 0;
  /// The period r when the sequence is u(i) = values[i mod r]; nothing for
  /// a non-periodic sequence.
  virtual std::optional<std::size_t> period() const = 0;
  /// The command-line spelling that rebuilds it.
  virtual std::string spelling() const = 0;
};

/// `circle`: u(i) = ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)) with t = 1/(i + 1),
/// pairwise distinct rational points of the unit circle.
/// `alternating`: (1,0), (0,1), (1,0), ...
/// `periodic:x,y;x,y;...`: the finite list repeated.
/// Throws InputError naming a malformed spelling.
std::unique_ptr<USequence> make_u_sequence(const std::string& spelling);

}  // namespace ascat
