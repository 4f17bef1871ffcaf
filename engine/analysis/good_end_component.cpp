#include "engine/analysis/good_end_component.hpp"

#include "algorithms/distribution.hpp"

namespace ascat {

bool is_good_component(const GameGraph& g, const EndComponents& ec, std::size_t i) {
  bool collision = false;
  std::vector<bool> computes(g.robots, false);
  for (StateId s : ec.components[i]) {
    poll_stop();
    collision = collision || g.collision[s];
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (ec.action_kept[a] && g.actions[a].compute) computes[g.actions[a].robot] = true;
    }
  }
  if (!collision) return false;
  for (bool b : computes) if (!b) return false;
  return true;
}

std::optional<std::size_t> good_end_component(const GameGraph& g, const EndComponents& ec) {
  for (std::size_t i = 0; i < ec.components.size(); ++i) {
    if (is_good_component(g, ec, i)) return i;
  }
  return std::nullopt;
}

}  // namespace ascat
