#include "engine/analysis/expected_cost.hpp"

#include "algorithms/distribution.hpp"
#include "engine/analysis/end_components.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ascat {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Why a region makes the value infinite, in the order the report prefers.
enum class Trap : std::uint8_t { none, fair, costly, closed };

std::string trap_text(Trap t) {
  switch (t) {
    case Trap::fair: return "a fair end component avoids APART";
    case Trap::costly: return "an end component that avoids APART has an action of positive cost";
    case Trap::closed: return "the scheduler can stay for ever away from APART (a region without APART it cannot leave)";
    case Trap::none: break;
  }
  return "";
}

/// The game with its zero-cost unfair end components collapsed, restricted
/// to the states reachable from the start without APART: node of each
/// state, and each node's exit actions (the actions of its states that
/// leave their end component).
struct Collapsed {
  std::vector<std::uint32_t> node;          ///< per state; kNone outside
  std::size_t nodes = 0;
  std::vector<std::uint64_t> exit_begin;    ///< per node; size nodes + 1
  std::vector<std::uint64_t> exits;         ///< action ids
  std::vector<double> exit_cost;            ///< parallel to exits
};

/// c(a) + sum over the targets of p * x[node], APART counting 0.
double q_value(const GameGraph& g, const Collapsed& cg, const std::vector<double>& probability,
               const std::vector<double>& x, std::uint64_t a, double cost) {
  double q = cost;
  for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
    const std::uint32_t v = cg.node[g.targets[t]];
    if (v != kNone) q += probability[g.target_probability[t]] * x[v];
  }
  return q;
}

/// x = the expected cost of the policy (one exit per node), by one sparse
/// LU solve of (I - P) x = c.  False when the matrix is singular (a policy
/// that never reaches APART, which the collapse excludes).
bool evaluate(const GameGraph& g, const Collapsed& cg, const std::vector<double>& probability,
              const std::vector<std::uint64_t>& policy, std::vector<double>& x) {
  const std::size_t m = cg.nodes;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd b(static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < m; ++i) {
    poll_stop();
    const std::uint64_t e = policy[i];
    const std::uint64_t a = cg.exits[e];
    b[static_cast<Eigen::Index>(i)] = cg.exit_cost[e];
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
    for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
      const std::uint32_t v = cg.node[g.targets[t]];
      if (v != kNone) entries.emplace_back(static_cast<int>(i), static_cast<int>(v), -probability[g.target_probability[t]]);
    }
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  A.setFromTriplets(entries.begin(), entries.end());  // duplicates add up
  entries = {};
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.analyzePattern(A);
  lu.factorize(A);
  if (lu.info() != Eigen::Success) return false;
  const Eigen::VectorXd sol = lu.solve(b);
  if (lu.info() != Eigen::Success) return false;
  for (std::size_t i = 0; i < m; ++i) x[i] = sol[static_cast<Eigen::Index>(i)];
  return true;
}

}  // namespace

ExpectedCost expected_cost(const GameGraph& g, const std::vector<bool>& apart, const std::vector<std::uint32_t>& cost,
                           const std::vector<Rational>& cost_values, std::size_t threads) {
  assert(g.quantitative());
  assert(apart.size() == g.states());
  assert(cost.size() == g.actions.size());
  const std::size_t n = g.states();
  ExpectedCost out;
  if (apart[g.initial]) {
    out.status = CostStatus::finite;
    return out;
  }
  // The maximal end components that avoid APART, and which of them trap a
  // fair scheduler (exactly: the costs are compared with 0 in rationals).
  std::vector<bool> inside(n);
  for (StateId s = 0; s < n; ++s) inside[s] = !apart[s];
  const EndComponents ec = end_components(g, inside, EndComponentOptions{threads});
  admit_allocation(n * (sizeof(std::uint32_t) + 1));
  std::vector<std::uint32_t> comp(n, kNone);
  std::vector<Trap> trap(n, Trap::none);
  std::vector<bool> computes(g.robots);
  for (std::size_t i = 0; i < ec.components.size(); ++i) {
    computes.assign(g.robots, false);
    bool costly = false, exit = false;
    for (StateId s : ec.components[i]) {
      poll_stop();
      comp[s] = static_cast<std::uint32_t>(i);
      for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
        if (!ec.action_kept[a]) {
          exit = true;
          continue;
        }
        if (g.actions[a].compute) computes[g.actions[a].robot] = true;
        if (sgn(cost_values[cost[a]]) > 0) costly = true;
      }
    }
    const bool fair = std::all_of(computes.begin(), computes.end(), [](bool b) { return b; });
    const Trap t = fair ? Trap::fair : costly ? Trap::costly : !exit ? Trap::closed : Trap::none;
    for (StateId s : ec.components[i]) trap[s] = t;
  }
  for (StateId s = 0; s < n; ++s) {
    // A state where nothing can happen is a region without APART that the
    // scheduler cannot leave.
    if (!apart[s] && g.explored[s] && g.first_action(s) == g.end_action(s)) trap[s] = Trap::closed;
  }

  // The states reachable from the start without passing APART, breadth
  // first: a trap among them makes the value infinite (existential
  // reachability suffices: the scheduler steers there with positive
  // probability); an unexplored state or an escaping action among them
  // leaves the value undecided.
  Collapsed cg;
  cg.node.assign(n, kNone);
  std::vector<bool> seen(n, false);
  std::vector<StateId> reached;
  seen[g.initial] = true;
  reached.push_back(g.initial);
  Trap found = Trap::none;
  bool incomplete = false;
  for (std::size_t head = 0; head < reached.size(); ++head) {
    poll_stop();
    const StateId s = reached[head];
    if (apart[s]) continue;
    if (!g.explored[s]) {
      incomplete = true;
      continue;
    }
    if (trap[s] != Trap::none && (found == Trap::none || trap[s] < found)) found = trap[s];
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (g.actions[a].escape) incomplete = true;
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) {
        const StateId u = g.targets[t];
        if (!seen[u]) {
          seen[u] = true;
          reached.push_back(u);
        }
      }
    }
  }
  if (found != Trap::none) {
    out.status = CostStatus::infinite;
    out.reason = trap_text(found);
    return out;
  }
  if (incomplete) {
    out.status = CostStatus::not_available;
    out.reason = "the explored game is incomplete";
    return out;
  }

  // Collapse: one node per remaining end component (zero-cost and unfair)
  // and per other state, numbered in breadth-first order.
  std::vector<std::uint32_t> comp_node(ec.components.size(), kNone);
  std::sort(reached.begin(), reached.end());
  for (StateId s : reached) {
    if (apart[s]) continue;
    if (comp[s] == kNone) {
      cg.node[s] = static_cast<std::uint32_t>(cg.nodes++);
    } else {
      if (comp_node[comp[s]] == kNone) comp_node[comp[s]] = static_cast<std::uint32_t>(cg.nodes++);
      cg.node[s] = comp_node[comp[s]];
    }
  }
  // The exit actions of each node: inside an end component only the actions
  // that leave it (the ones that stay cost nothing and change nothing once
  // the component is one state).
  std::vector<std::uint64_t> count(cg.nodes + 1, 0);
  auto is_exit = [&](StateId s, std::uint64_t a) { return comp[s] == kNone || !ec.action_kept[a]; };
  for (StateId s : reached) {
    if (apart[s]) continue;
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) count[cg.node[s] + 1] += is_exit(s, a);
  }
  for (std::size_t i = 0; i < cg.nodes; ++i) count[i + 1] += count[i];
  cg.exit_begin = count;
  admit_allocation(count.back() * (sizeof(std::uint64_t) + sizeof(double)));
  cg.exits.resize(count.back());
  cg.exit_cost.resize(count.back());
  for (StateId s : reached) {
    if (apart[s]) continue;
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      if (!is_exit(s, a)) continue;
      const std::uint64_t at = count[cg.node[s]]++;
      cg.exits[at] = a;
      cg.exit_cost[at] = cost_values[cost[a]].get_d();
    }
  }
  std::vector<double> probability(g.values.size());
  for (std::size_t i = 0; i < g.values.size(); ++i) probability[i] = g.values[i].get_d();

  // Value iteration from 0 (increasing towards the maximum), in place: a
  // start for policy iteration, which then makes the policy optimal.
  const std::size_t m = cg.nodes;
  out.solved_states = m;
  std::vector<double> x(m, 0.0);
  for (int sweep = 0; sweep < 1000; ++sweep) {
    double change = 0;
    for (std::size_t i = 0; i < m; ++i) {
      poll_stop();
      double best = 0;
      for (auto e = cg.exit_begin[i]; e < cg.exit_begin[i + 1]; ++e) {
        best = std::max(best, q_value(g, cg, probability, x, cg.exits[e], cg.exit_cost[e]));
      }
      change = std::max(change, std::abs(best - x[i]) / std::max(1.0, std::abs(best)));
      x[i] = best;
    }
    if (change < 1e-12) break;
  }
  std::vector<std::uint64_t> policy(m);
  auto improve = [&](bool initial) {
    bool changed = false;
    for (std::size_t i = 0; i < m; ++i) {
      poll_stop();
      std::uint64_t best_e = initial ? cg.exit_begin[i] : policy[i];
      double best = q_value(g, cg, probability, x, cg.exits[best_e], cg.exit_cost[best_e]);
      for (auto e = cg.exit_begin[i]; e < cg.exit_begin[i + 1]; ++e) {
        const double q = q_value(g, cg, probability, x, cg.exits[e], cg.exit_cost[e]);
        // A switch needs a clear gain, so that rounding cannot cycle.
        if (q > best + 1e-9 * std::max(1.0, std::abs(best))) {
          best = q;
          best_e = e;
        }
      }
      changed = changed || best_e != policy[i];
      policy[i] = best_e;
    }
    return changed;
  };
  improve(true);
  for (;;) {
    ++out.policy_iterations;
    if (!evaluate(g, cg, probability, policy, x)) {
      // Cannot happen once the end components are collapsed; reported
      // rather than asserted, as it depends on floating point.
      out.status = CostStatus::not_available;
      out.reason = "the sparse solve failed";
      return out;
    }
    if (out.policy_iterations >= 100 || !improve(false)) break;
  }
  out.status = CostStatus::finite;
  out.value = x[cg.node[g.initial]];
  return out;
}

}  // namespace ascat
