// The permutations that the generator records with robot symmetry lift the
// quotient game onto the labelled one: following the robots from the start
// through the targets' permutations visits exactly the labelled game's
// states, each with exactly its actions (robot and labelled targets), on
// both arithmetic paths, which build the same quotient graph.
#include "engine/explore/next_state_generator.hpp"

#include "algorithms/algorithm.hpp"
#include "engine/explore/explorer.hpp"
#include "engine/io/start.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <set>
#include <vector>

namespace ascat {
namespace {

using Positions = std::vector<std::uint16_t>;
using LabelledAction = std::pair<int, std::vector<StateId>>;  // robot, sorted labelled targets

struct Games {
  std::unique_ptr<Algorithm> algorithm;
  std::unique_ptr<SuccessorGenerator> generator;
  Configuration start;
};

Games games(const std::string& name, const std::vector<std::pair<std::string, std::string>>& params, int robots,
            const std::string& start) {
  Games g;
  AlgorithmSpec spec{name, {}, robots};
  for (const auto& [k, v] : params) spec.params[k] = v;
  g.algorithm = make_algorithm(spec);
  const Model model = g.algorithm->requirements().defaults;
  g.generator = std::make_unique<SuccessorGenerator>(model, *g.algorithm, ProposalOptions{}, Expansion{});
  Rng rng(1);
  g.start = make_start(start, robots, model, rng);
  return g;
}

/// Checks the lift of `sym` against `labelled`; returns the labelled states visited.
std::set<StateId> check_lift(const Explorer& sym, const Explorer& labelled) {
  const GameGraph& q = sym.graph();
  const GameGraph& l = labelled.graph();
  const std::size_t n = q.robots;
  EXPECT_TRUE(q.robot_symmetry);
  EXPECT_EQ(q.target_permutation.size(), q.targets.size());
  auto labelled_id = [&](StateId s, const Positions& pos) {
    std::string e;
    encode_canonical(relabel(sym.state(s), pos), Quotient::similarity, e);
    const std::optional<StateId> id = labelled.store().find(e);
    EXPECT_TRUE(id.has_value()) << "a lifted state the labelled game does not have";
    return id.value_or(0);
  };
  std::map<std::pair<StateId, Positions>, StateId> seen;
  std::deque<std::pair<StateId, Positions>> work{{0, sym.start_position()}};
  seen.emplace(work.front(), labelled_id(0, sym.start_position()));
  EXPECT_EQ(seen.begin()->second, 0u);  // the start
  std::set<StateId> visited;
  Positions robot_at(n), next(n);
  std::size_t compared = 0;
  while (!work.empty()) {
    const auto [s, pos] = work.front();
    work.pop_front();
    const StateId ls = seen.at({s, pos});
    visited.insert(ls);
    if (!q.explored[s] || !l.explored[ls]) continue;
    for (std::size_t k = 0; k < n; ++k) robot_at[pos[k]] = static_cast<std::uint16_t>(k);
    std::set<LabelledAction> lifted, plain;
    for (auto a = q.first_action(s); a < q.end_action(s); ++a) {
      LabelledAction la{robot_at[q.actions[a].robot], {}};
      for (auto t = q.target_begin[a]; t < q.target_begin[a + 1]; ++t) {
        const std::uint16_t* p = q.permutation(t);
        for (std::size_t k = 0; k < n; ++k) next[k] = p[pos[k]];
        const std::pair<StateId, Positions> node{q.targets[t], next};
        auto it = seen.find(node);
        if (it == seen.end()) {
          it = seen.emplace(node, labelled_id(node.first, next)).first;
          work.push_back(node);
        }
        la.second.push_back(it->second);
      }
      std::sort(la.second.begin(), la.second.end());
      lifted.insert(la);
    }
    for (auto a = l.first_action(ls); a < l.end_action(ls); ++a) {
      LabelledAction la{l.actions[a].robot, {}};
      for (auto t = l.target_begin[a]; t < l.target_begin[a + 1]; ++t) la.second.push_back(l.targets[t]);
      std::sort(la.second.begin(), la.second.end());
      plain.insert(la);
    }
    EXPECT_EQ(lifted, plain) << "quotient state " << s << ", labelled state " << ls;
    ++compared;
  }
  EXPECT_GT(compared, 0u);
  return visited;
}

struct LiftCase {
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;
  int robots;
  std::string start;
  std::size_t max_depth;
};

TEST(NextStateGenerator, SymmetricGameLiftsOntoTheLabelledGame) {
  const std::vector<LiftCase> cases{
      {"alg1", {{"u", "alternating"}}, 2, "together", 1000},
      {"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, 2, "together", 1000},
      {"alg2", {}, 2, "together", 1000},
      {"table", {{"outcomes", "1/2:1,0;1/2:-1,0"}}, 2, "together", 6},
      {"alg1", {{"u", "periodic:1,0;-1/2,1;-1/2,-1"}}, 3, "together", 3},
      {"alg1", {{"u", "alternating"}}, 3, "stacks:2,1", 3},
      {"alg1", {{"u", "alternating"}}, 4, "stacks:2,2", 2},
  };
  for (const LiftCase& c : cases) {
    const Games g = games(c.name, c.params, c.robots, c.start);
    ExplorationLimits lim;
    lim.max_depth = c.max_depth;
    ProgressOptions prog;
    prog.show = false;
    Explorer labelled(*g.generator, Quotient::similarity, lim, prog, ArithmeticPath::integer_first,
                      RobotSymmetry::none);
    labelled.explore(g.start);
    Explorer sym(*g.generator, Quotient::similarity, lim, prog, ArithmeticPath::integer_first, RobotSymmetry::robots);
    sym.explore(g.start);
    SCOPED_TRACE(c.name + " " + std::to_string(c.robots) + " robots from " + c.start);
    EXPECT_LE(sym.stats().states, labelled.stats().states);
    const std::set<StateId> visited = check_lift(sym, labelled);
    if (labelled.stats().complete()) {
      EXPECT_TRUE(sym.stats().complete());
      EXPECT_EQ(visited.size(), labelled.stats().states);  // every labelled state is a lifted one
    }
    // The exact path builds the same quotient graph, permutations included.
    Explorer exact(*g.generator, Quotient::similarity, lim, prog, ArithmeticPath::exact_only, RobotSymmetry::robots);
    exact.explore(g.start);
    EXPECT_EQ(exact.graph().targets, sym.graph().targets);
    EXPECT_EQ(exact.graph().target_permutation, sym.graph().target_permutation);
    EXPECT_EQ(exact.graph().permutations, sym.graph().permutations);
    EXPECT_EQ(exact.graph().action_begin, sym.graph().action_begin);
    EXPECT_EQ(exact.start_position(), sym.start_position());
  }
}

}  // namespace
}  // namespace ascat
