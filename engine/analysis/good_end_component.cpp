#include "engine/analysis/good_end_component.hpp"

#include "algorithms/distribution.hpp"
#include "engine/analysis/symmetric_fairness.hpp"

namespace ascat {

bool is_good_component(const GameGraph& g, const EndComponents& ec, std::size_t i) {
  bool collision = false;
  for (StateId s : ec.components[i]) {
    poll_stop();
    collision = collision || g.collision[s];
  }
  // Fairness is about robots, not positions: with robot symmetry a robot
  // wanders between positions along the targets' permutations, which
  // symmetric_fairness() follows (without symmetry it is the plain test).
  return collision && symmetric_fairness(g, ec, i);
}

std::optional<std::size_t> good_end_component(const GameGraph& g, const EndComponents& ec) {
  for (std::size_t i = 0; i < ec.components.size(); ++i) {
    if (is_good_component(g, ec, i)) return i;
  }
  return std::nullopt;
}

}  // namespace ascat
