#pragma once
// Game graphs with probabilities, escapes and coins, built by hand for the
// tests of the quantitative analyses.
#include "engine/analysis/game_graph.hpp"
#include "geometry/text_io.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ascat::testing {

/// One action of a hand-built state.
struct HandAction {
  std::vector<std::pair<StateId, std::string>> outcomes;  ///< (target, probability "p/q")
  int robot = 0;
  bool compute = true;
  std::string escape = "0";  ///< mass that leaves the explored game
  std::string coins = "0";   ///< expected coins (the cost of expected_cost tests)
};

/// Builds a quantitative GameGraph state by state (ids in call order).
struct QuantitativeBuilder {
  GameGraph g;
  std::map<Rational, std::uint32_t> ids{{Rational(0), 0}};
  explicit QuantitativeBuilder(std::size_t robots = 1) { g.robots = robots; }

  std::uint32_t id(const std::string& text) {
    const Rational v = parse_rational(text);
    const auto [it, added] = ids.emplace(v, static_cast<std::uint32_t>(g.values.size()));
    if (added) g.values.push_back(v);
    return it->second;
  }
  QuantitativeBuilder& state(const std::vector<HandAction>& actions, bool explored = true) {
    for (const HandAction& a : actions) {
      ActionInfo info;
      info.robot = static_cast<std::uint16_t>(a.robot);
      info.compute = a.compute;
      info.escape = parse_rational(a.escape) > 0;
      g.actions.push_back(info);
      for (const auto& [t, p] : a.outcomes) {
        g.targets.push_back(t);
        g.target_probability.push_back(id(p));
      }
      g.target_begin.push_back(g.targets.size());
      g.add_action_values(id(a.escape), id(a.coins));
    }
    g.action_begin.push_back(g.actions.size());
    g.explored.push_back(explored);
    g.collision.push_back(false);
    return *this;
  }
  QuantitativeBuilder& unexplored() { return state({}, false); }
};

}  // namespace ascat::testing
