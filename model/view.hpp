#pragma once
/// \file view.hpp
/// What a robot sees in one Look, expressed in its own frame: the robot at
/// the origin, with the unit, orientation and handedness the scheduler chose.

#include "geometry/configuration.hpp"
#include "geometry/similarity.hpp"
#include "model/model.hpp"

#include <optional>
#include <vector>

namespace ascat {

struct View {
  int dimension = 2;
  /// Weak local multiplicity bit ("another robot is at my location"),
  /// present exactly when the model has weak local multiplicity.
  std::optional<bool> others_here;
  /// Occupied locations in local coordinates, sorted and duplicate-free,
  /// the origin included; present exactly when the model has vision.
  std::optional<std::vector<Point>> occupied;
};

/// The view of robot `k` of `c` in `frame`: occupied locations in local
/// coordinates (with vision) and the weak local bit (with that sensor).
/// Precondition: 0 <= k < n.  Cost: O(n log n).
View view_of(const Configuration& c, const Model& m, int k, const Frame& frame);

}  // namespace ascat
