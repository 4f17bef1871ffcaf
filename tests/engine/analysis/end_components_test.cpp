// Maximal end components on hand-built game graphs, and on random ones
// against the definition.  (The SCC search itself: strong_components_test.cpp.)
#include "engine/analysis/end_components.hpp"

#include "tests/support/explored_game.hpp"
#include "tests/support/stop_limits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
      g.target_begin.push_back(static_cast<GraphOffset>(g.targets.size()));
    }
    g.action_begin.push_back(static_cast<GraphOffset>(g.actions.size()));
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
  EXPECT_EQ(ec.components.vectors(), (Components{{0}}));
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
  EXPECT_EQ(ec.components.vectors(), (Components{{0}, {1}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{false, true, true}));
}

TEST(EndComponents, ChanceInsideTheSccIsKept) {
  // State 0: a0 -> {0, 1}; state 1: a1 -> {0}.  One SCC, both actions stay.
  Builder b;
  b.state({{0, 1}}).state({{0}});
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components.vectors(), (Components{{0, 1}}));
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
  EXPECT_EQ(ec.components.vectors(), (Components{{0}}));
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
  EXPECT_EQ(ec.components.vectors(), (Components{{0, 1}, {2, 3}}));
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
  EXPECT_EQ(ec.components.vectors(), (Components{{1}, {3}}));
  EXPECT_EQ(ec.action_kept, (std::vector<bool>{false, false, true, false, true}));
}

TEST(EndComponents, ComponentsOrderedBySmallestState) {
  Builder b;
  b.state({{2}}).state({{1}}).state({{0}});  // {0,2} and {1}
  const EndComponents ec = end_components(b.g);
  EXPECT_EQ(ec.components.vectors(), (Components{{0, 2}, {1}}));
}

/// Whether `from` reaches every state of `inside` over `edges` (pairs), and
/// is reached from each of them.
bool strongly_connected(const std::vector<std::pair<StateId, StateId>>& edges, const std::vector<bool>& inside,
                        StateId from) {
  for (bool forward : {true, false}) {
    std::vector<bool> seen(inside.size(), false);
    seen[from] = true;
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& [s, t] : edges) {
        const StateId a = forward ? s : t, b = forward ? t : s;
        if (seen[a] && !seen[b]) grew = seen[b] = true;
      }
    }
    for (StateId s = 0; s < inside.size(); ++s) {
      if (inside[s] && !seen[s]) return false;
    }
  }
  return true;
}

/// Maximal end components by their definition, over every set S of explored
/// states: with A the actions of S that do not escape and whose targets all
/// lie in S, (S, A) is an end component when every state of S has an action
/// in A and A connects S strongly; the maximal ones are those in no larger
/// one.  Exponential: for small graphs only.
EndComponents by_definition(const GameGraph& g) {
  const std::size_t n = g.states();
  std::vector<std::uint32_t> ecs;  // state sets, as bit masks
  for (std::uint32_t set = 1; set < (1u << n); ++set) {
    std::vector<bool> inside(n);
    std::vector<std::pair<StateId, StateId>> edges;
    bool every_state_acts = true;
    for (StateId s = 0; s < n; ++s) inside[s] = ((set >> s) & 1u) != 0;
    for (StateId s = 0; s < n && every_state_acts; ++s) {
      if (!inside[s]) continue;
      bool acts = false;
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        bool stays = g.explored[s] && !g.actions[a].escape;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) stays = stays && inside[g.targets[t]];
        if (!stays) continue;
        acts = true;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) edges.emplace_back(s, g.targets[t]);
      }
      every_state_acts = acts;
    }
    if (every_state_acts && strongly_connected(edges, inside, static_cast<StateId>(__builtin_ctz(set)))) ecs.push_back(set);
  }
  EndComponents ec;
  Components components;
  ec.action_kept.assign(g.actions.size(), false);
  for (std::uint32_t set : ecs) {
    const bool maximal = std::none_of(ecs.begin(), ecs.end(), [&](std::uint32_t o) { return o != set && (o & set) == set; });
    if (!maximal) continue;
    components.emplace_back();
    for (StateId s = 0; s < n; ++s) {
      if (!((set >> s) & 1u)) continue;
      components.back().push_back(s);
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        bool stays = !g.actions[a].escape;
        for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) stays = stays && ((set >> g.targets[t]) & 1u);
        ec.action_kept[a] = stays;
      }
    }
  }
  // Ordered by their smallest state, as end_components() orders them.
  std::sort(components.begin(), components.end());
  for (const auto& c : components) {
    ec.components.new_component();
    for (StateId s : c) ec.components.add(s);
  }
  return ec;
}

TEST(EndComponents, AsDefinedOnRandomGraphs) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 1 + rng() % 9;
    Builder b;
    for (std::size_t s = 0; s < n; ++s) {
      if (rng() % 10 == 0) {
        b.unexplored();
        continue;
      }
      std::vector<std::vector<StateId>> actions(rng() % 4);
      std::vector<bool> escapes;
      for (auto& targets : actions) {
        for (std::size_t k = 1 + rng() % 3; k > 0; --k) targets.push_back(static_cast<StateId>(rng() % n));
        escapes.push_back(rng() % 12 == 0);
      }
      b.state(actions, true, escapes);
    }
    const EndComponents ours = end_components(b.g), theirs = by_definition(b.g);
    ASSERT_EQ(ours.components.vectors(), theirs.components.vectors()) << "round " << round;
    ASSERT_EQ(ours.action_kept, theirs.action_kept) << "round " << round;
    for (std::size_t threads : {2, 4}) {
      const EndComponents parallel = end_components(b.g, EndComponentOptions{threads});
      ASSERT_EQ(parallel.components.vectors(), theirs.components.vectors()) << "round " << round << ", " << threads << " threads";
      ASSERT_EQ(parallel.action_kept, theirs.action_kept) << "round " << round << ", " << threads << " threads";
    }
  }
}

/// A random graph of `n` states made of many small clusters with edges
/// between them, so that the first decomposition leaves many SCCs to refine.
Builder clustered(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Builder b(2);
  for (std::size_t s = 0; s < n; ++s) {
    if (rng() % 50 == 0) {
      b.unexplored();
      continue;
    }
    const std::size_t base = s - s % 8;
    std::vector<std::vector<StateId>> actions(1 + rng() % 3);
    std::vector<bool> escapes;
    for (auto& targets : actions) {
      for (std::size_t k = 1 + rng() % 3; k > 0; --k) {
        const std::size_t local = base + rng() % 8;
        targets.push_back(static_cast<StateId>(rng() % 20 == 0 || local >= n ? rng() % n : local));
      }
      escapes.push_back(rng() % 30 == 0);
    }
    b.state(actions, true, escapes);
  }
  return b;
}

TEST(EndComponents, TheSameOnEveryNumberOfThreads) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Builder b = clustered(200 + 97 * seed, seed);
    const EndComponents one = end_components(b.g);
    EXPECT_FALSE(one.components.empty()) << "seed " << seed;
    for (std::size_t threads : {1, 2, 4}) {
      const EndComponents many = end_components(b.g, EndComponentOptions{threads});
      ASSERT_EQ(many.components, one.components) << "seed " << seed << ", " << threads << " threads";
      ASSERT_EQ(many.action_kept, one.action_kept) << "seed " << seed << ", " << threads << " threads";
    }
    std::vector<bool> inside(b.g.states());
    for (std::size_t s = 0; s < inside.size(); ++s) inside[s] = s % 5 != 0;
    const EndComponents within = end_components(b.g, inside);
    for (std::size_t threads : {2, 4}) {
      const EndComponents many = end_components(b.g, inside, EndComponentOptions{threads});
      ASSERT_EQ(many.components, within.components) << "seed " << seed << ", " << threads << " threads";
      ASSERT_EQ(many.action_kept, within.action_kept) << "seed " << seed << ", " << threads << " threads";
    }
  }
}

TEST(EndComponents, TheSameOnEveryNumberOfThreadsOnExploredGames) {
  // Stopped by --max-states (many SCCs, some end components) and whole.
  const std::vector<testing::GameSpec> games = {
      {"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, "together", 3, 30000},
      {"alg1", {{"u", "alternating"}}, "together", 3, 30000},
      {"alg1", {{"u", "periodic:1,0;2,0"}}, "together", 2, 2'000'000},
  };
  for (const testing::GameSpec& spec : games) {
    testing::with_game(spec, [&](const Explorer& ex, const Findings&) {
      const GameGraph& g = ex.graph();
      const EndComponents one = end_components(g);
      for (std::size_t threads : {2, 4}) {
        const EndComponents many = end_components(g, EndComponentOptions{threads});
        EXPECT_EQ(many.components, one.components) << spec.params.at("u") << ", " << threads << " threads";
        EXPECT_EQ(many.action_kept, one.action_kept) << spec.params.at("u") << ", " << threads << " threads";
      }
      std::vector<bool> inside(g.states());
      for (StateId s = 0; s < g.states(); ++s) inside[s] = !g.collision[s] || s % 3 != 0;
      const EndComponents within = end_components(g, inside);
      const EndComponents many = end_components(g, inside, EndComponentOptions{4});
      EXPECT_EQ(many.components, within.components) << spec.params.at("u");
      EXPECT_EQ(many.action_kept, within.action_kept) << spec.params.at("u");
    });
  }
}

/// A signal that stops every thread but the one that made it.
struct StopsOtherThreads : StopSignal {
  std::thread::id owner = std::this_thread::get_id();
  StopsOtherThreads() { raised = true; }
  void check() override {
    if (std::this_thread::get_id() != owner) throw LimitReached(StopReason::interrupted);
  }
  void admit(std::size_t) override {}
};

TEST(EndComponents, ALimitInAWorkerReachesTheCaller) {
  const Builder b = clustered(5000, 3);
  StopsOtherThreads signal;
  const StopScope scope(&signal);
  EXPECT_FALSE(end_components(b.g).components.empty());
  for (std::size_t threads : {2, 4}) {
    try {
      end_components(b.g, EndComponentOptions{threads});
      ADD_FAILURE() << "no stop with " << threads << " threads";
    } catch (const LimitReached& e) {
      EXPECT_EQ(e.reason(), StopReason::interrupted);
    }
  }
}

TEST(EndComponents, ALimitStopsEveryNumberOfThreads) {
  const Builder b = clustered(5000, 3);
  for (std::size_t threads : {1, 2, 4}) {
    const auto analyse = [&] { end_components(b.g, EndComponentOptions{threads}); };
    EXPECT_EQ(test::stopped_by(test::deadline_passed(), analyse), StopReason::time_limit) << threads;
    EXPECT_EQ(test::stopped_by(test::no_memory(), analyse), StopReason::memory_limit) << threads;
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
  const auto analyse = [&] { end_components(b.g); };
  EXPECT_EQ(test::stopped_by(test::deadline_passed(), analyse), StopReason::time_limit);
  EXPECT_EQ(test::stopped_by(test::no_memory(), analyse), StopReason::memory_limit);
  // Without a monitor nothing stops it.
  EXPECT_EQ(end_components(b.g).components.size(), 1u);
}

}  // namespace
}  // namespace ascat
