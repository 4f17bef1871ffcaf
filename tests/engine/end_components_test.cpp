// Maximal end components on hand-built game graphs.
#include "engine/end_components.hpp"

#include "engine/monitor.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <gtest/gtest.h>

#include <random>
#include <thread>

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

/// The fixpoint with Boost.Graph's strong_components, as the analysis was
/// first written: the reference the Tarjan search is compared with.
EndComponents reference(const GameGraph& g) {
  const std::size_t n = g.states();
  EndComponents ec;
  ec.action_kept.assign(g.actions.size(), false);
  for (std::size_t a = 0; a < g.actions.size(); ++a) ec.action_kept[a] = !g.actions[a].escape;
  std::vector<bool> alive(n, false);
  for (StateId s = 0; s < n; ++s) alive[s] = g.explored[s];
  std::vector<int> comp(n, -1);
  for (bool changed = true; changed;) {
    changed = false;
    for (StateId s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      bool any = false;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) any = any || ec.action_kept[a];
      if (!any) alive[s] = false;
    }
    using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
    Graph bg(n);
    for (StateId s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) continue;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
          if (alive[g.targets[t]]) boost::add_edge(s, g.targets[t], bg);
        }
      }
    }
    boost::strong_components(bg, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, bg)));
    for (StateId s = 0; s < n; ++s) {
      if (!alive[s]) continue;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) continue;
        bool inside = true;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1] && inside; ++t) {
          inside = alive[g.targets[t]] && comp[g.targets[t]] == comp[s];
        }
        if (!inside) {
          ec.action_kept[a] = false;
          changed = true;
        }
      }
    }
    for (StateId s = 0; s < n; ++s) {
      if (alive[s]) continue;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (ec.action_kept[a]) { ec.action_kept[a] = false; changed = true; }
      }
    }
  }
  std::vector<int> index(n, -1);
  for (StateId s = 0; s < n; ++s) {
    if (!alive[s]) continue;
    int& i = index[static_cast<std::size_t>(comp[s])];
    if (i < 0) {
      i = static_cast<int>(ec.components.size());
      ec.components.emplace_back();
    }
    ec.components[static_cast<std::size_t>(i)].push_back(s);
  }
  return ec;
}

TEST(EndComponents, SameAsBoostOnRandomGraphs) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 1 + rng() % 60;
    Builder b;
    for (std::size_t s = 0; s < n; ++s) {
      if (rng() % 10 == 0) {
        b.unexplored();
        continue;
      }
      std::vector<std::vector<StateId>> actions(rng() % 4);
      std::vector<bool> escapes;
      for (auto& targets : actions) {
        const std::size_t k = 1 + rng() % 3;
        // Mostly nearby states, so that there are cycles to find.
        for (std::size_t i = 0; i < k; ++i) targets.push_back(static_cast<StateId>((s + n + rng() % 7 - 3) % n));
        escapes.push_back(rng() % 12 == 0);
      }
      b.state(actions, true, escapes);
    }
    const EndComponents ours = end_components(b.g), theirs = reference(b.g);
    ASSERT_EQ(ours.components, theirs.components) << "round " << round;
    ASSERT_EQ(ours.action_kept, theirs.action_kept) << "round " << round;
  }
}

TEST(EndComponents, ALongPathNeedsNoRecursion) {
  // A cycle through 200 000 states: the search is iterative.
  Builder b;
  const StateId n = 200000;
  for (StateId s = 0; s < n; ++s) b.state({{(s + 1) % n}});
  const EndComponents ec = end_components(b.g);
  ASSERT_EQ(ec.components.size(), 1u);
  EXPECT_EQ(ec.components[0].size(), n);
}

TEST(EndComponents, ALimitStopsTheAnalysis) {
  Builder b;
  for (StateId s = 0; s < 1000; ++s) b.state({{(s + 1) % 1000}});
  {
    // A deadline already passed: the first poll throws.
    MonitorOptions mo;
    mo.time_limit = 1e-9;
    Monitor m(mo);
    while (!m.raised.load()) std::this_thread::yield();  // the watchdog's first look
    const StopScope scope(&m);
    try {
      end_components(b.g);
      ADD_FAILURE() << "not stopped";
    } catch (const LimitReached& e) {
      EXPECT_EQ(e.reason(), StopReason::time_limit);
    }
  }
  {
    // Less memory than the process already holds: the first admission throws.
    MonitorOptions mo;
    mo.memory_limit_bytes = 1;
    Monitor m(mo);
    const StopScope scope(&m);
    try {
      end_components(b.g);
      ADD_FAILURE() << "not stopped";
    } catch (const LimitReached& e) {
      EXPECT_EQ(e.reason(), StopReason::memory_limit);
    }
  }
  // Without a monitor nothing stops it.
  EXPECT_EQ(end_components(b.g).components.size(), 1u);
}

}  // namespace
}  // namespace ascat
