#include "engine/search/game_analysis.hpp"

#include "engine/analysis/round_product.hpp"
#include "engine/io/monitor.hpp"
#include "geometry/errors.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <new>

namespace ascat {

Measure parse_measure(const std::string& s) {
  if (s == "probability") return Measure::probability;
  if (s == "coins") return Measure::coins;
  if (s == "rounds") return Measure::rounds;
  if (s == "all") return Measure::all;
  throw InputError("unknown --measure '" + excerpt(s) + "' (expected probability, coins, rounds or all)");
}

std::string to_string(Measure m) {
  switch (m) {
    case Measure::probability: return "probability";
    case Measure::coins: return "coins";
    case Measure::rounds: return "rounds";
    case Measure::all: break;
  }
  return "all";
}

namespace {

/// Per state: APART, and which robots are idle (bit k: robot k), read from
/// the integers of the encoding when it has them, as the explorer reads
/// collisions.
struct StateFacts {
  std::vector<bool> apart;
  std::vector<std::uint32_t> idle;
};

StateFacts state_facts(const Explorer& ex) {
  const std::size_t n = ex.graph().states(), robots = ex.graph().robots;
  StateFacts f;
  admit_allocation(n * sizeof(std::uint32_t) + n / 8);
  f.apart.assign(n, false);
  f.idle.assign(n, 0);
  IntegerConfiguration ic;
  for (StateId s = 0; s < n; ++s) {
    poll_stop();
    std::uint32_t idle = 0;
    bool distinct = true, all_idle = true;
    if (decode_integer_configuration(ex.store().encoding(s), robots, ic)) {
      for (std::size_t i = 0; i < robots; ++i) {
        const bool still = ic.points[2 * i] == ic.points[2 * i + 1];
        all_idle = all_idle && still;
        if (still && i < 32) idle |= 1u << i;
        for (std::size_t j = i + 1; j < robots && distinct; ++j) distinct = !(ic.points[2 * i] == ic.points[2 * j]);
      }
      f.apart[s] = distinct && all_idle;
    } else {
      const Configuration c = ex.state(s);
      for (std::size_t i = 0; i < robots && i < 32; ++i) if (c[i].idle()) idle |= 1u << i;
      f.apart[s] = is_apart(c);
    }
    f.idle[s] = idle;
  }
  return f;
}

bool apart_is_safe(const GameGraph& g, const std::vector<bool>& apart) {
  for (StateId s = 0; s < g.states(); ++s) {
    if (!apart[s]) continue;
    for (auto a = g.first_action(s); a < g.end_action(s); ++a) {
      for (auto t = g.target_begin[a]; t < g.target_begin[a + 1]; ++t) if (!apart[g.targets[t]]) return false;
    }
  }
  return true;
}

bool wants(Measure asked, Measure m) { return asked == Measure::all || asked == m; }

}  // namespace

AnalysisOutcome run_analysis(const AnalysisRequest& r) {
  MonitorOptions mo;
  if (r.limits.time_limit > 0) {
    // The deadline counts from the start of the command.
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
    mo.time_limit = std::max(r.limits.time_limit - setup, 1e-9);
  }
  mo.memory_limit_bytes = r.limits.memory_limit_mb << 20;
  mo.interrupt = r.interrupt;
  Monitor monitor(mo);
  if (r.progress && monitor.default_memory()) {
    std::cerr << "[ascat] memory limit: " << (monitor.memory_limit() >> 20) << " MiB (90 % of the memory available)\n";
  }
  const SuccessorGenerator generator(r.model, *r.algorithm, r.proposals, r.expansion);
  ProgressOptions prog;
  prog.show = r.progress;
  prog.interrupt = r.interrupt;
  prog.monitor = &monitor;
  Explorer ex(generator, r.quotient, r.limits, prog, r.arithmetic);
  ex.explore(r.start);

  AnalysisOutcome out;
  out.stats = ex.stats();
  out.complete = out.stats.complete();
  out.stop = out.stats.stop;
  const bool limited = out.stop == StopReason::time_limit || out.stop == StopReason::interrupted ||
                       out.stop == StopReason::memory_limit || out.stop == StopReason::algorithm_failed;
  if (limited) out.stopped_in = "search";
  // After a deadline, Ctrl-C or a failed algorithm nothing more runs; after
  // the memory limit the analyses run in the room the explorer kept free.
  if (out.stop != StopReason::time_limit && out.stop != StopReason::interrupted &&
      out.stop != StopReason::algorithm_failed) {
    const StopScope scope(&monitor);
    std::string phase = "analysis";
    try {
      const GameGraph& g = ex.graph();
      const StateFacts facts = state_facts(ex);
      out.apart_safe = apart_is_safe(g, facts.apart);
      if (wants(r.measure, Measure::probability)) {
        phase = "probability";
        out.probability = horizon_probability(g, facts.apart, r.horizon);
      }
      if (wants(r.measure, Measure::coins)) {
        phase = "coins";
        out.coins = expected_cost(g, facts.apart, g.coin_ids(), g.values, r.threads);
      }
      if (wants(r.measure, Measure::rounds)) {
        phase = "rounds";
        if (g.robots > kRoundProductMaxRobots) {
          ExpectedCost none;
          none.reason = "more than " + std::to_string(kRoundProductMaxRobots) + " robots";
          out.rounds = none;
        } else {
          // A round needs a Look-Compute of every robot, so an end component
          // where one robot never computes ends no round: the product can
          // only be infinite through a fair end component (or a region
          // without exit), which the game itself shows.  The game with no
          // costs decides that, and whether the game is complete enough;
          // the product, up to 3^robots times larger, is built only when a
          // finite value is to be computed.
          const ExpectedCost qualitative =
              expected_cost(g, facts.apart, std::vector<std::uint32_t>(g.actions.size(), 0), {Rational(0)}, r.threads);
          if (qualitative.status != CostStatus::finite) {
            out.rounds = qualitative;
          } else {
            const RoundProduct p = round_product(g, facts.apart, facts.idle);
            out.round_states = p.graph.states();
            out.rounds = expected_cost(p.graph, p.apart, p.rounds, p.round_values, r.threads);
          }
        }
      }
    } catch (const LimitReached& e) {
      out.stop = e.reason();
      out.stopped_in = phase;
    } catch (const std::bad_alloc&) {
      out.stop = StopReason::memory_limit;
      out.stopped_in = phase;
    }
  }
  out.peak_memory_bytes = peak_resident_bytes();
  out.default_memory = monitor.default_memory();
  return out;
}

}  // namespace ascat
