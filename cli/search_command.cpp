// `ascat search`: the adversarial explorer.  Builds the game between the
// scheduler's proposals and the robots' coins over exact canonical states,
// then answers the question asked with graph algorithms only.
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "engine/concrete_path.hpp"
#include "engine/end_components.hpp"
#include "engine/explorer.hpp"
#include "engine/good_end_component.hpp"
#include "engine/robot_subsets.hpp"
#include "engine/start.hpp"
#include "engine/witness_writer.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ascat::cli {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

enum class Question { scatter, safe_zone, new_multiplicity };

Question parse_question(const std::string& s) {
  if (s == "scatter") return Question::scatter;
  if (s == "safe-zone") return Question::safe_zone;
  if (s == "new-multiplicity") return Question::new_multiplicity;
  throw InputError("unknown --question '" + s + "' (expected scatter, safe-zone or new-multiplicity)");
}

const char* question_text(Question q) {
  switch (q) {
    case Question::scatter:
      return "can the scheduler keep two robots sharing a location infinitely often, fairly, with positive probability?";
    case Question::safe_zone: return "can the APART start configuration reach a shared location?";
    case Question::new_multiplicity:
      return "can two robots that start at different locations come to share one (a new multiplicity point)?";
  }
  return "";
}

std::vector<Rational> parse_rational_list(const std::string& opt, const std::string& text) {
  std::vector<Rational> v;
  if (text.empty() || text == "none") return v;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    try {
      v.push_back(parse_rational(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    } catch (const InputError& e) {
      throw InputError("--" + opt + ": " + e.what());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return v;
}

/// Which robots the scheduler activates in a path search.
enum class Strategy {
  all_robots,     ///< one search with every robot (or the --active ones)
  fewest_robots,  ///< one search per set of robots, fewest first (robot_subsets.hpp)
};

Strategy parse_strategy(const std::string& s) {
  if (s == "all-robots") return Strategy::all_robots;
  if (s == "fewest-robots") return Strategy::fewest_robots;
  throw InputError("unknown --strategy '" + s + "' (expected fewest-robots or all-robots)");
}

std::string join(const std::vector<Rational>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const Rational& q : v) s += (s.empty() ? "" : ",") + format_rational(q);
  return s;
}

}  // namespace

int run_search(const std::vector<std::string>& args) {
  po::options_description d("ascat search");
  add_algorithm_options(d);
  add_model_options(d);
  d.add_options()
      ("start", po::value<std::string>()->default_value("together"), "together|line|stacks:a,b,...|random|FILE.json")
      ("seed", po::value<std::uint64_t>()->default_value(1), "seed for --start random")
      ("question", po::value<std::string>()->default_value("scatter"), "scatter|safe-zone|new-multiplicity")
      ("proposals", po::value<std::string>()->default_value("extended"), "basic|extended")
      ("scales", po::value<std::string>()->default_value("none"), "extended: extra frame scales, e.g. 2,1/2")
      ("fractions", po::value<std::string>()->default_value("none"), "extended: extra stops at these fractions of the way, e.g. 1/2,1/3")
      ("active", po::value<std::string>(), "safe-zone/new-multiplicity: only these robots act, e.g. 0,2 (a path needs no fairness)")
      ("strategy", po::value<std::string>(),
       "safe-zone/new-multiplicity: fewest-robots (default: one search per set of active robots, fewest first) | all-robots (one search)")
      ("quotient", po::value<std::string>(), "similarity|direct-similarity|translation (default: similarity; translation when --min-move > 0)")
      ("arithmetic", po::value<std::string>()->default_value("integer-first"),
       "integer-first (successors in 64/128-bit integers where they suffice, GMP rationals otherwise) | exact (the reference generator in GMP rationals for every state; same results, slower: for cross-checks)")
      ("max-states", po::value<std::size_t>()->default_value(2000000), "states stored at most")
      ("max-depth", po::value<std::size_t>(), "breadth-first depth explored at most")
      ("max-coord-bits", po::value<std::size_t>()->default_value(128), "drop successors with larger canonical coordinates")
      ("time-limit", po::value<double>()->default_value(0), "seconds (0: none)")
      ("memory-limit", po::value<std::size_t>()->default_value(0), "resident MiB (0: none)")
      ("witness", po::value<std::string>(), "write the certificate (WITNESS.md) to FILE")
      ("json", "print one JSON object instead of the report")
      ("quiet", "no progress line on stderr");
  po::variables_map vm;
  if (!parse_command("search", d, args, vm)) return 0;

  Setup s = resolve_setup(vm);
  const Question question = parse_question(vm["question"].as<std::string>());
  const ArithmeticPath arithmetic = parse_arithmetic_path(vm["arithmetic"].as<std::string>());
  ProposalOptions po;
  po.set = parse_proposal_set(vm["proposals"].as<std::string>());
  po.scales = parse_rational_list("scales", vm["scales"].as<std::string>());
  po.fractions = parse_rational_list("fractions", vm["fractions"].as<std::string>());
  for (const Rational& q : po.scales) if (q <= 0) throw InputError("--scales must be positive");
  for (const Rational& q : po.fractions) {
    if (q <= 0 || q >= 1) throw InputError("--fractions must lie strictly between 0 and 1, not " + format_rational(q));
  }
  Strategy strategy = Strategy::all_robots;
  if (vm.count("strategy")) {
    strategy = parse_strategy(vm["strategy"].as<std::string>());
    if (question == Question::scatter) {
      throw InputError("--strategy chooses the robots of a path search: fairness needs all of them for --question scatter");
    }
    if (vm.count("active")) throw InputError("--strategy and --active are incompatible (--active fixes the robots that act)");
  } else if (question != Question::scatter && !vm.count("active")) {
    strategy = Strategy::fewest_robots;
  }
  if (vm.count("active")) {
    if (question == Question::scatter) {
      throw InputError("--active restricts the scheduler to some robots: fairness needs all of them for --question scatter");
    }
    for (const Rational& r : parse_rational_list("active", vm["active"].as<std::string>())) {
      if (r.get_den() != 1 || r < 0 || r >= s.robots) {
        throw InputError("--active: '" + format_rational(r) + "' is not a robot index below " + std::to_string(s.robots));
      }
      po.active.push_back(static_cast<int>(r.get_num().get_si()));
    }
  }
  const bool delta = sgn(s.model.min_move) > 0;
  Quotient quotient = delta ? Quotient::translation : Quotient::similarity;
  if (vm.count("quotient")) quotient = parse_quotient(vm["quotient"].as<std::string>());
  if (delta && quotient != Quotient::translation) {
    // A loop that shrinks in a scale quotient is no execution once moves must
    // cover delta; translations keep lengths, so min-move stays meaningful.
    throw InputError("--min-move > 0 needs --quotient translation (a quotient by scalings would let loops shrink)");
  }
  ExplorationLimits lim;
  lim.max_states = vm["max-states"].as<std::size_t>();
  if (lim.max_states < 1 || lim.max_states > 4000000000ULL) throw InputError("--max-states must be between 1 and 4e9");
  if (vm.count("max-depth")) lim.max_depth = vm["max-depth"].as<std::size_t>();
  lim.max_coord_bits = vm["max-coord-bits"].as<std::size_t>();
  lim.time_limit = vm["time-limit"].as<double>();
  if (lim.time_limit < 0) throw InputError("--time-limit must be >= 0");
  lim.memory_limit_mb = vm["memory-limit"].as<std::size_t>();
  if (vm.count("witness") && question != Question::scatter) {
    throw InputError("--witness certifies the scatter question only (the other questions print their path)");
  }
  if (!s.algorithm->alternatives(View{s.model.dimension, true, std::vector<Point>{Point{}}}, s.expansion).front().exact) {
    throw InputError("algorithm '" + s.algorithm->spec().name + "' with these parameters is not exact (simulation only)");
  }
  Rng rng(vm["seed"].as<std::uint64_t>());
  const std::string start_spec = vm["start"].as<std::string>();
  const Configuration start = make_start(start_spec, s.robots, s.model, rng);
  if (question == Question::safe_zone && !is_apart(start)) {
    throw InputError("--question safe-zone needs an APART start (all robots idle at distinct locations), e.g. --start line");
  }
  const bool json = vm.count("json") > 0;

  ProgressOptions prog;
  prog.show = vm.count("quiet") == 0;
  prog.interrupt = &g_interrupted;
  g_interrupted.store(false);
  std::optional<std::pair<StateId, std::size_t>> goal_hit;
  std::function<bool(const Configuration&, const ExpandedAction&)> goal;
  if (question == Question::safe_zone) {
    goal = [&](const Configuration& c, const ExpandedAction& a) {
      for (const GeneratedOutcome& o : a.action.outcomes) if (has_collision(successor(c, a.action, o))) return true;
      return false;
    };
  } else if (question == Question::new_multiplicity) {
    // Robots are labelled, so "started apart" is a property of the labels:
    // the question needs no history in the state.
    goal = [&](const Configuration& c, const ExpandedAction& a) {
      // Only the acting robot changes, so a meeting new in the successor
      // involves it (an older one would have stopped the search when it
      // was made: every stored state but the start is made by an expanded
      // action, and the start has none, its robots being grouped by it).
      const std::size_t k = static_cast<std::size_t>(robot_of(a.action.step));
      for (const GeneratedOutcome& o : a.action.outcomes) {
        for (std::size_t i = 0; i < c.size(); ++i) {
          if (i != k && start[i].l != start[k].l && c[i].l == o.robot.l) return true;
        }
      }
      return false;
    };
  }
  // For the scatter question, look for a good end component now and then
  // while exploring: one found in the partial graph is one of the game.
  std::function<bool(const GameGraph&)> checkpoint;
  if (question == Question::scatter) {
    checkpoint = [](const GameGraph& partial) { return good_end_component(partial, end_components(partial)).has_value(); };
  }
  // A path needs no fairness, so a path in which only some robots act is
  // an execution of them all.  The fewest-robots strategy tries small sets
  // of active robots first (their games are far smaller) and ends with all
  // of them, the only search whose completeness says there is no path.  It
  // deepens all its searches together, in rounds of 4096, 16384, ... states
  // up to --max-states, so that a small set with an endless game and no
  // path does not hold the others back by exhausting the limit first.
  std::vector<std::vector<int>> pending{po.active};
  std::vector<std::size_t> budgets{lim.max_states};
  if (strategy == Strategy::fewest_robots) {
    pending = fewest_robots_first(start);
    budgets.clear();
    for (std::size_t b = 4096; b < lim.max_states; b *= 4) budgets.push_back(b);
    budgets.push_back(lim.max_states);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<SuccessorGenerator> generator;
  std::unique_ptr<Explorer> explorer;  // the last search, which the report describes
  std::size_t searches = 0, rounds = 0, states_all_searches = 0;
  bool stopped = false;
  auto previous = std::signal(SIGINT, on_sigint);
  for (const std::size_t budget : budgets) {
    if (stopped || pending.empty()) break;
    ++rounds;
    std::vector<std::vector<int>> deeper;
    for (const std::vector<int>& active : pending) {
      ProposalOptions pa = po;
      pa.active = active.size() == static_cast<std::size_t>(s.robots) ? std::vector<int>{} : active;
      ExplorationLimits la = lim;
      la.max_states = budget;
      if (lim.time_limit > 0) {
        // One deadline for all the searches; a search started after it
        // stops before its first state, so that the report shows it
        // incomplete.
        const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        la.time_limit = std::max(lim.time_limit - spent, 1e-9);
      }
      if (prog.show && strategy == Strategy::fewest_robots) {
        std::cerr << "[ascat] round " << rounds << " (up to " << budget << " states): robots";
        for (int r : active) std::cerr << " " << r;
        std::cerr << "\n";
      }
      explorer.reset();
      generator = std::make_unique<SuccessorGenerator>(s.model, *s.algorithm, pa, s.expansion);
      explorer = std::make_unique<Explorer>(*generator, quotient, la, prog, arithmetic);
      explorer->explore(start, goal, checkpoint);
      ++searches;
      states_all_searches += explorer->stats().states;
      po.active = pa.active;
      const StopReason stop = explorer->stats().stop;
      if (stop == StopReason::goal || stop == StopReason::time_limit || stop == StopReason::interrupted ||
          stop == StopReason::memory_limit) {
        stopped = true;
        break;
      }
      if (stop == StopReason::max_states && budget < lim.max_states) deeper.push_back(active);
    }
    pending.swap(deeper);
  }
  std::signal(SIGINT, previous);
  const double seconds_all_searches = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Explorer& ex = *explorer;
  const ExplorationStats& st = ex.stats();
  // Only a complete search with every robot active shows that nothing is
  // reachable.
  const bool complete = st.complete() && po.active.empty();
  const GameGraph& g = ex.graph();

  std::string verdict;
  std::optional<Witness> witness;
  std::size_t components = 0, good = 0;
  Json path_steps;
  if (question == Question::scatter) {
    const EndComponents ec = end_components(g);
    components = ec.components.size();
    for (std::size_t i = 0; i < components; ++i) good += is_good_component(g, ec, i);
    if (const auto c = good_end_component(g, ec)) {
      Json wstats{{"states", st.states}, {"transitions", st.transitions}, {"complete", st.complete()}};
      witness = make_witness(ex, ec, *c, start, s.model, *s.algorithm, wstats);
      if (delta && !witness->scale_consistent) {
        // Cannot happen with the translation quotient; never report a
        // shrinking loop as a counterexample for delta > 0.
        throw std::logic_error("a certificate with a shrinking loop under min-move > 0");
      }
      verdict = "counterexample";
    }
  } else if (st.stop == StopReason::goal) {
    // The goal action is the last one expanded: find it again and replay the
    // path to it.
    const StateId last = static_cast<StateId>(st.expanded - 1);
    const std::vector<ExpandedAction> acts = ex.expand_stored(last);
    for (std::size_t j = 0; j < acts.size(); ++j) {
      if (goal(ex.state(last), acts[j])) { goal_hit = {last, j}; break; }
    }
    const ConcretePath cp = concrete_path(ex, s.model, start, goal_hit->first, goal_hit->second);
    path_steps = cp.steps;
    verdict = "counterexample";
  }
  if (verdict.empty()) verdict = complete ? "none-complete" : "none-incomplete";

  if (witness && vm.count("witness")) {
    write_file_atomically(vm["witness"].as<std::string>(), witness->document.dump(2) + "\n");
  }

  AlgorithmSpec spec = s.algorithm->spec();
  std::ostringstream alg;
  alg << spec.name;
  for (const auto& [k, v] : spec.params) alg << " " << k << "=" << v;
  const bool infinite = s.algorithm->infinite();
  const double per_state = st.states ? static_cast<double>(st.store_bytes) / static_cast<double>(st.states) : 0.0;

  if (json) {
    Json j;
    j["verdict"] = verdict;
    j["question"] = vm["question"].as<std::string>();
    j["states"] = st.states;
    j["transitions"] = st.transitions;
    j["complete"] = complete;
    j["seconds"] = st.seconds;
    j["expanded"] = st.expanded;
    j["actions"] = st.actions;
    j["unexplored"] = st.unexplored();
    j["unexplored_states"] = st.states - st.expanded;
    j["dropped_successors"] = st.dropped;
    j["truncated_computes"] = st.truncated_actions;
    j["stop"] = to_string(st.stop);
    j["end_components"] = components;
    j["good_end_components"] = good;
    j["peak_memory_bytes"] = st.peak_rss_bytes;
    j["algorithm"] = alg.str();
    j["model"] = model_to_json(s.model, s.robots);
    j["start"] = start_spec;
    j["proposals"] = to_string(po.set);
    j["quotient"] = to_string(quotient);
    if (question != Question::scatter) {
      Json active = Json::array();
      for (int r : po.active) active.push_back(r);
      j["strategy"] = Json{{"name", strategy == Strategy::fewest_robots ? "fewest-robots" : "all-robots"},
                           {"searches", searches},
                           {"rounds", rounds},
                           {"states_all_searches", states_all_searches},
                           {"seconds_all_searches", seconds_all_searches},
                           {"active", active}};
    }
    j["arithmetic"] = Json{{"path", to_string(arithmetic)}, {"integer_states", ex.integer_states()},
                           {"exact_fallbacks", ex.exact_fallbacks()}};
    if (witness) {
      j["witness"] = Json{{"states", witness->states}, {"actions", witness->actions},
                          {"prefix_steps", witness->prefix_steps}, {"minimised", witness->minimised},
                          {"loop_scale_squared", to_json(witness->loop_scale2)}};
    }
    if (!path_steps.is_null()) j["path"] = path_steps;
    std::cout << j.dump() << "\n";
    return 0;
  }

  if (verdict == "counterexample") std::cout << "COUNTEREXAMPLE\n";
  else if (verdict == "none-complete") std::cout << "NO COUNTEREXAMPLE (complete)\n";
  else if (st.complete()) std::cout << "NO COUNTEREXAMPLE (incomplete: the search with every robot active did not run)\n";
  else std::cout << "NO COUNTEREXAMPLE (incomplete: " << st.unexplored() << " unexplored)\n";
  std::cout << "question: " << question_text(question) << "\n"
            << "algorithm: " << alg.str() << "\n"
            << "model: " << describe(s.model) << "\n"
            << "robots: " << s.robots << ", start: " << start_spec << "\n"
            << "proposals: " << to_string(po.set);
  if (po.set == ProposalSet::extended) std::cout << " (scales " << join(po.scales) << ", fractions " << join(po.fractions) << ")";
  if (!po.active.empty()) {
    std::cout << ", active robots:";
    for (int r : po.active) std::cout << " " << r;
  }
  std::cout << ", quotient: " << to_string(quotient) << "\n";
  if (question != Question::scatter) {
    std::cout << "strategy: " << (strategy == Strategy::fewest_robots ? "fewest robots first" : "all robots") << ", "
              << searches << (searches == 1 ? " search" : " searches") << " in " << rounds
              << (rounds == 1 ? " round" : " rounds") << " (" << states_all_searches << " states, "
              << std::fixed << std::setprecision(2) << seconds_all_searches
              << " s in all); the figures below are the last search's\n";
  }
  std::cout
            << "limits: max-states " << lim.max_states << ", max-depth "
            << (vm.count("max-depth") ? std::to_string(lim.max_depth) : std::string("none")) << ", max-coord-bits "
            << lim.max_coord_bits << ", max-outcomes " << s.expansion.max_outcomes << ", time-limit "
            << (lim.time_limit > 0 ? (std::ostringstream() << lim.time_limit << " s").str() : std::string("none")) << ", memory-limit "
            << (lim.memory_limit_mb ? std::to_string(lim.memory_limit_mb) + " MiB" : std::string("none")) << "\n"
            << "states: " << st.states << " (expanded " << st.expanded << "), actions: " << st.actions
            << ", transitions: " << st.transitions << "\n";
  if (question == Question::scatter) {
    std::cout << "end components: " << components << " (good: " << good << ")\n";
  }
  std::cout << "stopped: " << to_string(st.stop) << "; unexplored: " << st.unexplored() << " ("
            << st.states - st.expanded << " states not expanded, " << st.dropped << " successors dropped, "
            << st.truncated_actions << " truncated computes)\n"
            << std::fixed << std::setprecision(2) << "seconds: " << st.seconds << ", peak memory: "
            << (st.peak_rss_bytes >> 20) << " MiB, store: " << std::setprecision(1) << per_state << " bytes/state\n"
            << "arithmetic: " << to_string(arithmetic) << " (" << ex.integer_states() << " of " << st.expanded
            << " expanded states on the integer path, " << ex.exact_fallbacks() << " successors computed exactly)\n";
  if (witness) {
    std::cout << "witness: " << (vm.count("witness") ? vm["witness"].as<std::string>() : std::string("(not written)"))
              << ": " << witness->states << " states, " << witness->actions << " actions, prefix "
              << witness->prefix_steps << " steps, " << (witness->minimised ? "minimised" : "whole end component")
              << ", loop scale^2 " << format_rational(witness->loop_scale2) << "\n";
  }
  if (!path_steps.is_null()) {
    std::cout << "path (" << path_steps.size() << " steps, concrete coordinates):\n";
    for (const Json& step : path_steps) std::cout << "  " << step.dump() << "\n";
  }
  if (infinite) {
    std::cout << "note: the algorithm's distributions are infinite; each compute lists its first " << s.expansion.max_outcomes
              << " outcomes and the residual mass counts as an escape (never inside an end component)\n";
  }
  if (verdict != "counterexample") {
    std::cout << "note: bounded evidence only: no counterexample among these proposals and limits; this is not a proof\n";
  }
  return 0;
}

}  // namespace ascat::cli
