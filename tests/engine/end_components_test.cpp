// Maximal end components on hand-built game graphs.
#include "engine/end_components.hpp"

#include <gtest/gtest.h>

namespace ascat {
namespace {

/// Builds a GameGraph state by state.
struct Builder {
  GameGraph g;
  explicit Builder(std::size_t robots = 1) { g.robots = robots; }
  /// Adds a state whose actions have the given target lists.
  Builder& state(const std::vector<std::vector<StateId>>& actions, bool explored = true,
                 const std::vector<bool>& escapes = {}) {
    for (std::size_t i = 0; i < actions.size(); ++i) {
      ActionInfo a;
      a.compute = true;
      a.escape = i < escapes.size() && escapes[i];
      g.actions.push_back(a);
      for (StateId t : actions[i]) g.targets.push_back(t);
      g.target_begin.push_back(g.targets.size());
    }
    g.action_begin.push_back(g.actions.size());
    g.explored.push_back(explored);
    g.collision.push_back(false);
    return *this;
  }
  Builder& unexplored() { return state({}, false); }
};

using Components = std::vector<std::vector<StateId>>;

TEST(EndComponents, SelfLoop) {
  Builder b;
  b.state({{0}});
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components, (Components{{0}}));
  EXPECT_EQ(ec.action_kept, std::vector<bool>{true});
}

TEST(EndComponents, NoActionNoComponent) {
  Builder b;
  b.state({{1}}).state({});  // state 1 is a dead end
  const EndComponents ec = end_components(b.g);
  EXPECT_TRUE(ec.components.empty());
  EXPECT_EQ(ec.action_kept, std::vector<bool>{false});
}

TEST(EndComponents, ActionWithAnOutcomeLeavingTheSccIsRemoved) {
  // State 0: a0 -> {0, 1} (chance may leave), a1 -> {0}.  State 1: a2 -> {1}.
  Builder b;
  b.state({{0, 1}, {0}}).state({{1}});
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components, (Components{{0}, {1}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{false, true, true}));
}

TEST(EndComponents, ChanceInsideTheSccIsKept) {
  // State 0: a0 -> {0, 1}; state 1: a1 -> {0}.  One SCC, both actions stay.
  Builder b;
  b.state({{0, 1}}).state({{0}});
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components, (Components{{0, 1}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{true, true}));
}

TEST(EndComponents, EscapeActionsAreNeverKept) {
  // A self-loop that escapes (truncated mass) is no end component; a plain
  // self-loop in the same state is.
  Builder b;
  b.state({{0}}, true, {true});
  EXPECT_TRUE(end_components(b.g).components.empty());
  Builder c;
  c.state({{0}, {0}}, true, {true, false});
  const EndComponents ec = end_components(c.g);
  EXPECT_EQ(ec.components, (Components{{0}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{false, true}));
}

TEST(EndComponents, UnexploredTargetsLeave) {
  // 0 <-> 1, but 1's only action may reach the unexplored state 2.
  Builder b;
  b.state({{1}}).state({{0, 2}}).unexplored();
  const EndComponents ec = end_components(b.g);
  EXPECT_TRUE(ec.components.empty());
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{false, false}));
}

TEST(EndComponents, NestedSccIteration) {
  // One SCC {0,1,2,3} at first: 0 <-> 1 (a0, a1), 2 <-> 3 (a3, a4), a2: 1 -> 2,
  // a5: 3 -> {0, 4} with 4 unexplored.  a5 leaves, so 3 -> 0 disappears and
  // the SCC splits into {0,1} and {2,3}; then a2 crosses between them and is
  // removed too.
  Builder b;
  b.state({{1}})            // 0: a0
      .state({{0}, {2}})    // 1: a1, a2
      .state({{3}})         // 2: a3
      .state({{2}, {0, 4}}) // 3: a4, a5
      .unexplored();        // 4
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components, (Components{{0, 1}, {2, 3}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{true, true, false, true, true, false}));
}

TEST(EndComponents, CascadeOfRemovals) {
  // 0 -> 1 -> 2 -> {0, 3}; 1 has a self-loop; 3 has a self-loop.  The exit
  // of 2 removes its only action, so 2 dies, then 1 -> 2 goes, and 0 (whose
  // only action leads to 1, now another component) dies as well.
  Builder b;
  b.state({{1}})          // 0: a0
      .state({{2}, {1}})  // 1: a1, a2 (self-loop)
      .state({{0, 3}})    // 2: a3
      .state({{3}});      // 3: a4
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components, (Components{{1}, {3}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{false, false, true, false, true}));
}

TEST(EndComponents, ComponentsOrderedBySmallestState) {
  Builder b;
  b.state({{2}}).state({{1}}).state({{0}});  // {0,2} and {1}
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components, (Components{{0, 2}, {1}}));
}

}  // namespace
}  // namespace ascat
