#pragma once
/// \file expected_cost.hpp
/// The maximal expected total cost until APART over the fair schedulers
/// (every robot computes infinitely often, docs/model.md section 6): the
/// qualitative part (finite or infinite) exactly, by graph algorithms, the
/// finite value in double with Eigen (docs/analysis.md, "Expected costs").

#include "engine/analysis/game_graph.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ascat {

enum class CostStatus {
  finite,         ///< `value` approximates the exact maximum (double)
  infinite,       ///< exact: some fair scheduler makes the expected cost infinite
  not_available,  ///< the explored game does not decide it (`reason` says why)
};

struct ExpectedCost {
  CostStatus status = CostStatus::not_available;
  double value = 0;    ///< at the initial state, when finite (a double approximation)
  std::string reason;  ///< why, when infinite or not available
  std::size_t solved_states = 0;       ///< states of the collapsed game solved numerically
  std::size_t policy_iterations = 0;   ///< linear solves (Eigen::SparseLU)
};

/// The supremum, over the fair schedulers, of the expected sum of the
/// actions' costs until the first APART state, from g.initial.  A run that
/// never reaches APART costs infinitely much (the convention of expected
/// reachability rewards).  The argument:
///  - an end component among the non-APART states in which every robot
///    computes lets a fair scheduler stay for ever with positive
///    probability, and one with an action of positive cost lets it stay as
///    long as it likes before leaving (then play fairly): from any state
///    that reaches such a component (existentially, along explored edges)
///    the value is infinite.  So is it from a state that cannot leave a
///    region without APART (an explored state without actions, a closed
///    end component);
///  - otherwise every fair scheduler reaches APART with probability 1 (the
///    actions taken infinitely often form an end component, which would be
///    fair), every scheduler that reaches APART with probability 1 is made
///    fair by a fair tail in APART, which costs nothing more, and the
///    remaining end components cost nothing inside: collapsing each into
///    one state leaves a game with no end component outside APART, whose
///    maximal expected cost is the unique solution of the Bellman
///    equations, solved by value iteration (a start) and policy iteration
///    (a sparse LU solve per policy).
/// Infinite is reported whenever the explored edges prove it, even when the
/// game is incomplete; a finite value only when every state reachable from
/// g.initial without APART is explored and no action there escapes,
/// otherwise the status is not_available.
/// The cost of action a is cost_values[cost[a]]: indexes into a table of
/// distinct values, as the graph keeps its coins (g.coin_ids(), g.values),
/// so that millions of actions need no rational each.
/// Preconditions: g.quantitative(); apart.size() == g.states();
/// cost.size() == g.actions.size(); every index below cost_values.size(),
/// every value >= 0.
/// Cost: end_components() once, O(states + transitions) graph passes, then
/// value iteration (at most 1000 sweeps) and a few sparse LU factorisations
/// of the collapsed game; memory admitted through the installed StopSignal,
/// which the loops poll.
/// `threads`: of the end-component analysis (EndComponentOptions::threads).
ExpectedCost expected_cost(const GameGraph& g, const std::vector<bool>& apart, const std::vector<std::uint32_t>& cost,
                           const std::vector<Rational>& cost_values, std::size_t threads = 1);

}  // namespace ascat
