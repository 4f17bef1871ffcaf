#pragma once
/// \file good_end_component.hpp
/// The scheduler's winning test (docs/explorer.md): it wins with positive
/// probability iff a reachable end component holds a state with a shared
/// location and a Look-Compute of every robot.

#include "engine/analysis/end_components.hpp"

#include <optional>

namespace ascat {

/// True when component `i` has a collision state and every robot computes
/// in it: a kept compute action of every robot, or with robot symmetry
/// every robot computing in its lift (symmetric_fairness()).  Cost: O(size of the component); polls the installed
/// StopSignal.
bool is_good_component(const GameGraph& g, const EndComponents& ec, std::size_t i);

/// The first good component (components are ordered by their smallest
/// state id, i.e. breadth-first from the start), or nothing.  Every explored
/// state is reachable from the start with positive probability, so a good
/// component is a winning region for the scheduler.
std::optional<std::size_t> good_end_component(const GameGraph& g, const EndComponents& ec);

}  // namespace ascat
