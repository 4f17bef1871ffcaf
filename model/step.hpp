#pragma once
/// \file step.hpp
/// The two atomic steps of the ASYNC model (docs/model.md):
/// the scheduler proposes them, the model rules (model_rules.hpp) check
/// and apply them.

#include "geometry/similarity.hpp"

#include <variant>

namespace ascat {

/// Whether a move keeps the destination or interrupts the robot there.
enum class Interrupt { no, yes };

/// Look-Compute(k, frame): robot k (idle) looks in `frame` and computes.
struct LookCompute {
  int robot = 0;
  Frame frame;
};

/// Move(k, to, interrupt): robot k (moving) goes to `to` on ]l, d].
struct MoveStep {
  int robot = 0;
  Point to;
  Interrupt interrupt = Interrupt::no;
};

using Step = std::variant<LookCompute, MoveStep>;

inline int robot_of(const Step& s) {
  return std::visit([](const auto& x) { return x.robot; }, s);
}

}  // namespace ascat
