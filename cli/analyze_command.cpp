// `ascat analyze`: quantitative answers on the explored game.  Parses the
// options that define the game (shared with `ascat search`,
// cli/game_options.hpp) and the analyses' own, runs them
// (engine/search/game_analysis.hpp) and reports as text or JSON
// (docs/analysis.md).
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/game_options.hpp"
#include "engine/io/json_io.hpp"
#include "engine/io/monitor.hpp"
#include "engine/io/start.hpp"
#include "engine/search/game_analysis.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ascat::cli {

namespace {

/// The largest --horizon: the exact values' sizes grow with it.
constexpr std::uint64_t kMaxHorizon = 100000;

po::options_description analyze_options() {
  po::options_description d("ascat analyze");
  add_algorithm_options(d);
  add_model_options(d);
  add_start_options(d);
  add_proposal_options(d);
  add_exploration_options(d, "seconds (0: none), the analyses included");
  d.add_options()
      ("horizon", po::value<std::size_t>()->default_value(20), "atomic steps of the probability of not being scattered")
      ("measure", po::value<std::string>()->default_value("all"), "probability|coins|rounds|all")
      ("json", "print one JSON object instead of the report")
      ("quiet", "no progress line on stderr");
  return d;
}

struct AnalyzeCommand {
  Setup setup;  ///< owns the algorithm the request borrows
  AnalysisRequest request;
  std::string start_spec;
  bool json = false;
  bool max_depth_given = false;
};

/// Every check of the options, before any work.
AnalyzeCommand make_command(const po::variables_map& vm) {
  AnalyzeCommand c;
  c.setup = resolve_setup(vm);
  const Setup& s = c.setup;
  AnalysisRequest& r = c.request;
  r.horizon = unsigned_option(vm, "horizon", 0, kMaxHorizon);
  r.measure = parse_measure(vm["measure"].as<std::string>());
  r.arithmetic = parse_arithmetic_path(vm["arithmetic"].as<std::string>());
  r.proposals = proposal_options(vm);
  r.quotient = choose_quotient(vm, s.model);
  r.limits = exploration_limits(vm);
  check_exact(s);
  Rng rng(vm["seed"].as<std::uint64_t>());
  c.start_spec = vm["start"].as<std::string>();
  r.start = make_start(c.start_spec, s.robots, s.model, rng);
  r.algorithm = s.algorithm.get();
  r.model = s.model;
  r.expansion = s.expansion;
  r.progress = vm.count("quiet") == 0;
  r.interrupt = SigintScope::flag();
  c.json = vm.count("json") > 0;
  c.max_depth_given = vm.count("max-depth") > 0;
  return c;
}

// --- The report.

std::string decimal(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string probability_text(const ProbabilityBounds& b) {
  if (b.exact()) return "= " + format_rational(b.lower) + " (exact, ~" + decimal(b.lower.get_d()) + ")";
  return "in [" + format_rational(b.lower) + ", " + format_rational(b.upper) + "] (exact bounds, ~[" +
         decimal(b.lower.get_d()) + ", " + decimal(b.upper.get_d()) + "])";
}

/// Why an analysis has no result: the limit that stopped the run before it.
std::string not_run(const AnalysisOutcome& o) {
  return "not computed (stopped by " + to_string(o.stop) + (o.stopped_in.empty() ? "" : " in the " + o.stopped_in) + ")";
}

std::string cost_text(const std::optional<ExpectedCost>& c, const AnalysisOutcome& o) {
  if (!c) return not_run(o);
  switch (c->status) {
    case CostStatus::finite: return decimal(c->value) + " (double, Eigen)";
    case CostStatus::infinite: return "infinite (" + c->reason + ")";
    case CostStatus::not_available: break;
  }
  return "not available (" + c->reason + ")";
}

Json bounds_json(const ProbabilityBounds& b) {
  return Json{{"lower", format_rational(b.lower)}, {"upper", format_rational(b.upper)}};
}

Json cost_json(const std::optional<ExpectedCost>& c, const AnalysisOutcome& o) {
  Json j;
  if (!c) {
    j = Json{{"value", nullptr}, {"infinite", false}, {"available", false}, {"reason", not_run(o)}};
    return j;
  }
  j["value"] = c->status == CostStatus::finite ? Json(c->value) : Json(nullptr);
  j["infinite"] = c->status == CostStatus::infinite;
  j["available"] = c->status != CostStatus::not_available;
  j["reason"] = c->reason;
  return j;
}

bool wants(Measure asked, Measure m) { return asked == Measure::all || asked == m; }

void print_json(const AnalyzeCommand& c, const AnalysisOutcome& o) {
  const AnalysisRequest& r = c.request;
  Json j;
  j["states"] = o.stats.states;
  j["expanded"] = o.stats.expanded;
  j["actions"] = o.stats.actions;
  j["transitions"] = o.stats.transitions;
  j["complete"] = o.complete;
  j["stop"] = to_string(o.stop);
  if (!o.stopped_in.empty()) j["stopped_in"] = o.stopped_in;
  j["apart_safe"] = o.apart_safe;
  j["horizon"] = r.horizon;
  if (wants(r.measure, Measure::probability)) {
    if (o.probability) {
      Json p = bounds_json(o.probability->value);
      p["exact"] = o.probability->value.exact();
      Json by = Json::array();
      for (std::size_t h = 0; h < o.probability->by_horizon.size(); ++h) {
        Json e{{"h", h}};
        e["lower"] = format_rational(o.probability->by_horizon[h].lower);
        e["upper"] = format_rational(o.probability->by_horizon[h].upper);
        by.push_back(e);
      }
      p["by_horizon"] = by;
      j["probability"] = p;
    } else {
      j["probability"] = nullptr;
    }
  }
  if (wants(r.measure, Measure::coins)) j["coins"] = cost_json(o.coins, o);
  if (wants(r.measure, Measure::rounds)) {
    j["rounds"] = cost_json(o.rounds, o);
    if (o.rounds) j["rounds"]["product_states"] = o.round_states;
  }
  j["algorithm"] = algorithm_text(*r.algorithm);
  j["model"] = model_to_json(r.model, c.setup.robots);
  j["start"] = c.start_spec;
  j["proposals"] = to_string(r.proposals.set);
  j["quotient"] = to_string(r.quotient);
  std::cout << j.dump() << "\n";
}

void print_text(const AnalyzeCommand& c, const AnalysisOutcome& o, double seconds) {
  const AnalysisRequest& r = c.request;
  const ExplorationStats& st = o.stats;
  const ProposalOptions& po = r.proposals;
  std::ostream& out = std::cout;
  out << "algorithm: " << algorithm_text(*r.algorithm) << "\n"
      << "model: " << describe(r.model) << "\n"
      << "robots: " << c.setup.robots << ", start: " << c.start_spec << "\n"
      << "proposals: " << to_string(po.set);
  if (po.set == ProposalSet::extended) {
    out << " (scales " << join_rationals(po.scales) << ", fractions " << join_rationals(po.fractions) << ")";
  }
  out << ", quotient: " << to_string(r.quotient) << "\n";
  const ExplorationLimits& lim = r.limits;
  out << "limits: max-states " << lim.max_states << ", max-depth "
      << (c.max_depth_given ? std::to_string(lim.max_depth) : std::string("none")) << ", max-coord-bits "
      << lim.max_coord_bits << ", max-outcomes " << r.expansion.max_outcomes << "\n";
  out << "game: " << st.states << " states (expanded " << st.expanded << "), " << st.actions << " actions, "
      << st.transitions << " transitions; ";
  if (o.complete) {
    out << "complete\n";
  } else {
    out << "incomplete: " << st.unexplored() << " unexplored (" << st.states - st.expanded << " states not expanded, "
        << st.dropped << " successors dropped, " << st.truncated_actions
        << " truncated computes): bounded evidence\n";
  }
  if (wants(r.measure, Measure::probability)) {
    out << "P[not scattered after " << r.horizon << " steps] "
        << (o.probability ? probability_text(o.probability->value) : not_run(o)) << "\n";
  }
  if (wants(r.measure, Measure::coins)) out << "max expected coins until APART: " << cost_text(o.coins, o) << "\n";
  if (wants(r.measure, Measure::rounds)) {
    out << "max expected rounds until APART: " << cost_text(o.rounds, o);
    if (o.rounds && o.round_states > 0) out << " [round product: " << o.round_states << " states]";
    out << "\n";
  }
  out << "stopped: " << to_string(o.stop);
  if (!o.stopped_in.empty()) out << " (in the " << o.stopped_in << ")";
  out << std::fixed << std::setprecision(2) << "; seconds: " << seconds << ", peak memory: " << (o.peak_memory_bytes >> 20)
      << " MiB\n";
  if (!o.apart_safe) {
    out << "note: APART is not a safe zone here (an action leaves it); the values count a run as scattered once it "
           "reaches APART\n";
  }
  if (r.algorithm->infinite()) {
    out << "note: the algorithm's distributions are infinite; each compute lists its first " << r.expansion.max_outcomes
        << " outcomes and the residual mass escapes (0 in the lower bound, 1 in the upper)\n";
  }
  if (!o.complete) out << "note: bounded evidence: the explored game is truncated by the limits above\n";
}

}  // namespace

int run_analyze(const std::vector<std::string>& args) {
  const auto t_command = std::chrono::steady_clock::now();
  const po::options_description d = analyze_options();
  po::variables_map vm;
  if (!parse_command("analyze", d, args, vm)) return 0;
  AnalyzeCommand c = make_command(vm);
  c.request.started = t_command;
  AnalysisOutcome o;
  {
    const SigintScope sigint;
    o = run_analysis(c.request);
  }
  // The peak of the whole run, read just before the report.
  o.peak_memory_bytes = std::max(o.peak_memory_bytes, peak_resident_bytes());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_command).count();
  if (c.json) print_json(c, o);
  else print_text(c, o, seconds);
  return o.stop == StopReason::interrupted ? kExitInterrupted : 0;
}

}  // namespace ascat::cli
