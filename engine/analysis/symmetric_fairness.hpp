#pragma once
/// \file symmetric_fairness.hpp
/// Fairness of an end component of the game taken modulo the robots'
/// permutations (docs/explorer.md, "Robot symmetry").  A quotient state is
/// a class of labelled states, and a robot moves from position to position
/// along the recorded permutations: "every position computes somewhere"
/// is not "every robot computes" (nor the other way round).

#include "engine/analysis/end_components.hpp"

#include <cstddef>

namespace ascat {

/// True when every robot computes in the lift of end component `i` of `g`
/// (g.robot_symmetry): for each robot k, some node reachable from (r0, k)
/// in the graph Q x {0..n-1} -- node (r, j) = "robot k sits at position j of
/// state r", edges along the kept actions' targets, position j going to
/// permutation(t)[j] -- is a state r with a kept compute action of
/// position j.  r0 is the component's first state; the part reachable from
/// (r0, k) is strongly connected, and the answer does not depend on r0.
/// Without robot symmetry it is the plain test: every robot has a kept
/// compute action in the component.
/// Cost: O(n x (states + transitions) of the component) time, O(n x states)
/// memory, admitted through the installed StopSignal, which it polls.
bool symmetric_fairness(const GameGraph& g, const EndComponents& ec, std::size_t i);

}  // namespace ascat
