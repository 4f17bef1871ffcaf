// Strongly connected components over a compact adjacency: hand-built
// graphs, the scope (live vertices, kept actions), the numbering, the same
// partition as Boost.Graph on random graphs, no recursion on long paths, and
// a limit that stops the search.
#include "engine/analysis/strong_components.hpp"

#include "tests/support/stop_limits.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>
#include <gtest/gtest.h>

#include <map>
#include <random>

namespace ascat {
namespace {

/// A graph given vertex by vertex, each vertex by the target lists of its actions.
ActionGraph graph(const std::vector<std::vector<std::vector<std::uint32_t>>>& vertices) {
  ActionGraph g;
  for (const auto& actions : vertices) {
    for (const auto& targets : actions) {
      for (std::uint32_t w : targets) g.add_target(w);
      g.end_action();
    }
    g.end_vertex();
  }
  return g;
}

/// The partition that `component` numbers: the vertices of each class, in
/// the order of their smallest vertex.
std::vector<std::vector<std::uint32_t>> classes(const std::vector<std::uint32_t>& component,
                                                const std::vector<bool>& live) {
  std::map<std::uint32_t, std::size_t> index;
  std::vector<std::vector<std::uint32_t>> out;
  for (std::uint32_t v = 0; v < component.size(); ++v) {
    if (!live[v]) continue;
    const auto [it, fresh] = index.emplace(component[v], out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(v);
  }
  return out;
}

using Classes = std::vector<std::vector<std::uint32_t>>;

TEST(StrongComponents, CycleChainAndSelfLoop) {
  // 0 <-> 1 -> 2 (self-loop); 3 alone, without actions.
  const ActionGraph g = graph({{{1}}, {{0}, {2}}, {{2}}, {}});
  std::vector<std::uint32_t> comp(4);
  EXPECT_EQ(strong_components(g.view(), comp), 3u);
  EXPECT_EQ(classes(comp, std::vector<bool>(4, true)), (Classes{{0, 1}, {2}, {3}}));
  // A component comes before every component that reaches it.
  EXPECT_LT(comp[2], comp[0]);
}

TEST(StrongComponents, OneComponentThroughChance) {
  // Vertex 0's only action has the targets 0 and 1; 1 returns to 0.
  const ActionGraph g = graph({{{0, 1}}, {{0}}});
  std::vector<std::uint32_t> comp(2);
  EXPECT_EQ(strong_components(g.view(), comp), 1u);
}

TEST(StrongComponents, TheScopeHidesVerticesAndActions) {
  // 0 -> 1 -> 2 -> 0, and 0 -> 0 by a second action.
  const ActionGraph g = graph({{{1}, {0}}, {{2}}, {{0}}});
  StrongComponents scc(3);
  const std::uint32_t unset = 99;
  std::vector<std::uint32_t> comp(3, unset);
  const std::vector<bool> all(3, true), without_2{true, true, false};
  const std::vector<bool> first_action_dropped{false, true, true, true};
  EXPECT_EQ(scc.run(g.view(), SccScope{&all, nullptr}, comp), 1u);
  EXPECT_EQ(scc.run(g.view(), SccScope{&all, &first_action_dropped}, comp), 3u);
  // Without vertex 2 the cycle breaks: {0} (its self-loop) and {1}; 2 keeps its old entry.
  comp.assign(3, unset);
  EXPECT_EQ(scc.run(g.view(), SccScope{&without_2, nullptr}, comp), 2u);
  EXPECT_EQ(classes(comp, without_2), (Classes{{0}, {1}}));
  EXPECT_EQ(comp[2], unset);
}

/// The partition of the live vertices over the kept actions, by Boost.Graph.
Classes boost_classes(const ActionGraph& g, const std::vector<bool>& live, const std::vector<bool>& kept) {
  const std::size_t n = g.action_begin.size() - 1;
  boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS> bg(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!live[v]) continue;
    for (auto a = g.action_begin[v]; a < g.action_begin[v + 1]; ++a) {
      if (!kept[a]) continue;
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
        if (live[g.targets[t]]) boost::add_edge(v, g.targets[t], bg);
      }
    }
  }
  std::vector<int> comp(n);
  boost::strong_components(bg, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, bg)));
  return classes(std::vector<std::uint32_t>(comp.begin(), comp.end()), live);
}

TEST(StrongComponents, SamePartitionAsBoostOnRandomGraphs) {
  std::mt19937_64 rng(11);
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 1 + rng() % 60;
    std::vector<std::vector<std::vector<std::uint32_t>>> vertices(n);
    for (std::size_t v = 0; v < n; ++v) {
      vertices[v].resize(rng() % 4);
      // Mostly nearby vertices, so that there are cycles to find.
      for (auto& targets : vertices[v]) {
        for (std::size_t k = 1 + rng() % 3; k > 0; --k) targets.push_back(static_cast<std::uint32_t>((v + n + rng() % 7 - 3) % n));
      }
    }
    const ActionGraph g = graph(vertices);
    std::vector<bool> live(n), kept(g.target_begin.size() - 1);
    for (std::size_t v = 0; v < n; ++v) live[v] = rng() % 10 != 0;
    for (std::size_t a = 0; a < kept.size(); ++a) kept[a] = rng() % 8 != 0;
    StrongComponents scc(n);
    std::vector<std::uint32_t> comp(n);
    const std::uint32_t count = scc.run(g.view(), SccScope{&live, &kept}, comp);
    const Classes ours = classes(comp, live);
    ASSERT_EQ(ours, boost_classes(g, live, kept)) << "round " << round;
    ASSERT_EQ(count, ours.size()) << "round " << round;
  }
}

TEST(StrongComponents, ALongPathNeedsNoRecursion) {
  // A cycle through 200 000 vertices, and a path of as many.
  const std::uint32_t n = 200000;
  std::vector<std::vector<std::vector<std::uint32_t>>> cycle(n), path(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    cycle[v] = {{(v + 1) % n}};
    if (v + 1 < n) path[v] = {{v + 1}};
  }
  std::vector<std::uint32_t> comp(n);
  EXPECT_EQ(strong_components(graph(cycle).view(), comp), 1u);
  EXPECT_EQ(strong_components(graph(path).view(), comp), n);
}

TEST(StrongComponents, ALimitStopsTheSearch) {
  std::vector<std::vector<std::vector<std::uint32_t>>> cycle(1000);
  for (std::uint32_t v = 0; v < 1000; ++v) cycle[v] = {{(v + 1) % 1000}};
  const ActionGraph g = graph(cycle);
  std::vector<std::uint32_t> comp(1000);
  EXPECT_EQ(test::stopped_by(test::deadline_passed(), [&] { strong_components(g.view(), comp); }),
            StopReason::time_limit);
}

}  // namespace
}  // namespace ascat
