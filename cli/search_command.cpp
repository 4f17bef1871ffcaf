// `ascat search`: the adversarial explorer.  Parses the options into a
// search request (engine/search/search.hpp), runs it, and reports its outcome as
// text or JSON; the questions (engine/search/question.hpp) and the strategy of
// active robots live in the engine.
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/game_options.hpp"
#include "engine/export/game_exports.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/file_io.hpp"
#include "engine/io/monitor.hpp"
#include "engine/io/start.hpp"
#include "engine/search/search.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ascat::cli {

namespace {

po::options_description search_options() {
  // The help names the registered questions: all of them, and those that
  // --active and --strategy apply to.
  std::string question_names, path_questions;
  for (const std::string& name : questions().names()) {
    question_names += (question_names.empty() ? "" : "|") + name;
    if (questions().find(name)->path_question()) path_questions += (path_questions.empty() ? "" : "/") + name;
  }
  const std::string active_help = path_questions + ": only these robots act, e.g. 0,2 (a path needs no fairness)";
  const std::string strategy_help =
      path_questions +
      ": fewest-robots (default: one search per set of active robots, fewest first) | all-robots (one search)";
  po::options_description d("ascat search");
  add_algorithm_options(d);
  add_model_options(d);
  add_start_options(d);
  d.add_options()("question", po::value<std::string>()->default_value("scatter"), question_names.c_str());
  add_proposal_options(d);
  d.add_options()
      ("active", po::value<std::string>(), active_help.c_str())
      ("strategy", po::value<std::string>(), strategy_help.c_str())
      ("symmetry", po::value<std::string>(),
       "none | robots: states modulo the robots' permutations too (default: robots where sound -- the scatter "
       "question without exports, at most 16 robots --, none otherwise)");
  add_exploration_options(
      d, "seconds (0: none), the analysis and the certificate included; with --resume, all the runs together");
  d.add_options()
      ("checkpoint", po::value<std::string>(), "save the search to DIR (created if missing) every --checkpoint-every seconds and when a limit stops it")
      ("checkpoint-every", po::value<double>()->default_value(60), "seconds between two checkpoints (at least 10 times the time one takes)")
      ("resume", po::value<std::string>(), "continue the search saved in DIR, with its options (only limits, --checkpoint-every and output options may be given)")
      ("witness", po::value<std::string>(), "write the certificate (ascat-witness/1) to FILE")
      ("dot", po::value<std::string>(), "draw the good end component (its states and kept actions) in Graphviz DOT into FILE")
      ("dot-all", "with --dot: draw the explored game instead (its first --dot-max states, breadth-first)")
      ("dot-max", po::value<std::size_t>(), "with --dot-all: the number of states drawn (default 200)")
      ("dot-configurations", "with --dot: label each state with its canonical configuration as well")
      ("export-prism", po::value<std::string>(), "write the explored game as an MDP in PRISM's explicit format: PREFIX.tra, .sta, .lab, .props (docs/interop.md)")
      ("export-drn", po::value<std::string>(), "write the explored game as an MDP in Storm's DRN format into FILE")
      ("threads", po::value<std::size_t>(), "threads of the exploration and the end-component analysis (default: all cores); the results do not depend on it")
      ("json", "print one JSON object instead of the report")
      ("quiet", "no progress line on stderr");
  return d;
}

// --- Checkpoints and resume.

/// Options that are not stored in a checkpoint: what to print and where,
/// and the checkpointing itself.  --resume accepts these and the limits.
bool run_option(const std::string& name) {
  return name == "json" || name == "quiet" || name == "witness" || name == "checkpoint" ||
         name == "checkpoint-every" || name == "resume" || name == "config" || name == "help" || name == "dot" ||
         name == "dot-all" || name == "dot-max" || name == "dot-configurations" || name == "export-prism" ||
         name == "export-drn" || name == "threads" || name == "rule-timeout";
}

/// The output options a resumed search may be given (besides the limits
/// and --checkpoint-every): where the results go, not what is searched.
bool output_option(const std::string& name) {
  return name == "json" || name == "quiet" || name == "witness" || name == "dot" || name == "dot-all" ||
         name == "dot-max" || name == "dot-configurations" || name == "export-prism" || name == "export-drn";
}

/// Options without a value.
bool flag_option(const std::string& name) {
  return name == "json" || name == "quiet" || name == "dot-all" || name == "dot-configurations";
}

bool limit_option(const std::string& name) { return name == "time-limit" || name == "memory-limit"; }

/// The value of option `name` as the command line spells it.
std::string option_text(const po::variable_value& v) {
  const boost::any& a = v.value();
  if (const auto* x = boost::any_cast<std::string>(&a)) return *x;
  if (const auto* x = boost::any_cast<std::size_t>(&a)) return std::to_string(*x);
  if (const auto* x = boost::any_cast<std::uint64_t>(&a)) return std::to_string(*x);
  if (const auto* x = boost::any_cast<int>(&a)) return std::to_string(*x);
  if (const auto* x = boost::any_cast<unsigned>(&a)) return std::to_string(*x);
  if (const auto* x = boost::any_cast<long long>(&a)) return std::to_string(*x);
  if (const auto* x = boost::any_cast<unsigned long long>(&a)) return std::to_string(*x);
  if (const auto* x = boost::any_cast<double>(&a)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", *x);  // round-trips
    return buf;
  }
  throw std::logic_error("search option of an unknown type");
}

/// The search's options as given (command line and --config file, not the
/// defaults), one "name=value" line each, in name order: what a checkpoint
/// stores, so that --resume needs neither the command line nor the file.
std::string stored_options(const po::variables_map& vm) {
  std::string text;
  for (const auto& [name, value] : vm) {
    if (run_option(name) || value.defaulted() || value.empty()) continue;
    // A repeated option (--param) is stored as one line per value.
    const auto* many = boost::any_cast<std::vector<std::string>>(&value.value());
    for (const std::string& v : many != nullptr ? *many : std::vector<std::string>{option_text(value)}) {
      if (v.find('\n') != std::string::npos) throw InputError("--" + name + ": a value with a line break cannot be checkpointed");
      text += name + "=" + v + "\n";
    }
  }
  return text;
}

/// --resume DIR: the options come from the checkpoint; the command line may
/// only change the limits, the checkpoint interval and the outputs.  `vm`
/// becomes the merged options; returns the checkpoint, read up to them.
std::shared_ptr<CheckpointReader> resume_options(const po::options_description& d, po::variables_map& vm) {
  const std::string dir = vm["resume"].as<std::string>();
  for (const auto& [name, value] : vm) {
    if (value.defaulted() || name == "resume" || limit_option(name) || output_option(name) ||
        name == "checkpoint-every" || name == "threads" || name == "rule-timeout") {
      continue;
    }
    throw InputError("--resume continues a search with the options stored in its checkpoint; --" + name +
                     " cannot be given with it (only --time-limit, --memory-limit, --checkpoint-every, --threads, "
                     "--rule-timeout, --witness, "
                     "--dot, --dot-all, --dot-max, --dot-configurations, --export-prism, --export-drn, --json and "
                     "--quiet)");
  }
  auto resume = std::make_shared<CheckpointReader>(dir);
  const std::string stored = resume->str();
  if (fnv1a(stored) != resume->options_hash()) resume->corrupted("its options do not match their hash");
  std::vector<std::string> merged;
  std::istringstream lines(stored);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) resume->corrupted("an option line");
    const std::string name = line.substr(0, eq);
    if (limit_option(name) && !vm[name].defaulted()) continue;  // the command line's wins
    merged.push_back("--" + name + "=" + line.substr(eq + 1));
  }
  for (const auto& [name, value] : vm) {
    if (value.defaulted() || name == "resume") continue;
    if (flag_option(name)) merged.push_back("--" + name);
    else merged.push_back("--" + name + "=" + option_text(value));
  }
  po::variables_map stored_vm;
  parse_command("search", d, merged, stored_vm);
  vm = stored_vm;
  return resume;
}

/// --resume (then `vm` becomes the stored options, see resume_options()) or
/// --checkpoint, and --checkpoint-every.  The options text is left to fill.
CheckpointOptions checkpoint_options(const po::options_description& d, po::variables_map& vm) {
  CheckpointOptions c;
  if (vm.count("resume")) {
    c.directory = vm["resume"].as<std::string>();
    c.resume = resume_options(d, vm);
  } else if (vm.count("checkpoint")) {
    c.directory = vm["checkpoint"].as<std::string>();
    prepare_checkpoint_dir(c.directory, "--checkpoint");
    if (::access(checkpoint_file(c.directory).c_str(), F_OK) == 0) {
      throw InputError("--checkpoint '" + c.directory + "' already holds a checkpoint: continue it with --resume " +
                       c.directory + ", or remove it to start again");
    }
  }
  if (!c.directory.empty()) remove_stale_temporaries(c.directory);
  c.every = vm["checkpoint-every"].as<double>();
  if (!(c.every > 0)) throw InputError("--checkpoint-every must be a positive number of seconds");
  return c;
}

// --- From the options to the request.

/// The request and what the report needs besides it.
struct SearchCommand {
  Setup setup;  ///< owns the algorithm the request borrows
  SearchRequest request;
  std::string witness_file;  ///< --witness; empty: none
  ExportRequest exports;     ///< --dot, --export-prism, --export-drn
  bool json = false;
  bool resumed = false;
  bool max_depth_given = false;
};

const Question& find_question(const std::string& name) {
  const Question* q = questions().find(name);
  if (!q) throw InputError("unknown --question '" + name + "' (expected " + questions().names_text() + ")");
  return *q;
}

/// --strategy and --active: which robots act, for path questions only.
void choose_robots(const po::variables_map& vm, int robots, SearchRequest& r) {
  const Question& q = *r.question;
  const std::string fairness = ": fairness needs all of them for --question " + q.name();
  if (vm.count("strategy")) {
    r.strategy = parse_strategy(vm["strategy"].as<std::string>());
    if (!q.path_question()) throw InputError("--strategy chooses the robots of a path search" + fairness);
    if (vm.count("active")) throw InputError("--strategy and --active are incompatible (--active fixes the robots that act)");
  } else if (q.path_question() && !vm.count("active")) {
    r.strategy = Strategy::fewest_robots;
  }
  if (!vm.count("active")) return;
  if (!q.path_question()) throw InputError("--active restricts the scheduler to some robots" + fairness);
  for (const Rational& a : parse_rational_list("active", vm["active"].as<std::string>())) {
    if (a.get_den() != 1 || a < 0 || a >= robots) {
      throw InputError("--active: '" + format_rational(a) + "' is not a robot index below " + std::to_string(robots));
    }
    r.proposals.active.push_back(static_cast<int>(a.get_num().get_si()));
  }
}

/// --symmetry: robots by default where it is sound, an InputError when it is
/// asked where it is not.
RobotSymmetry choose_symmetry(const po::variables_map& vm, int robots, const ExportRequest& exports,
                              const SearchRequest& r) {
  std::string unsound;
  if (!r.question->robot_symmetric()) {
    unsound = "--question " + r.question->name() + " names robots (its paths, --active and --strategy pick them)";
  } else if (exports.any()) {
    unsound = "the exports (--dot, --export-prism, --export-drn) describe the game of labelled robots";
  } else if (static_cast<std::size_t>(robots) > Explorer::kMaxSymmetricRobots) {
    unsound = "it supports at most " + std::to_string(Explorer::kMaxSymmetricRobots) + " robots";
  }
  if (!vm.count("symmetry")) return unsound.empty() ? RobotSymmetry::robots : RobotSymmetry::none;
  const RobotSymmetry s = parse_robot_symmetry(vm["symmetry"].as<std::string>());
  if (s == RobotSymmetry::robots && !unsound.empty()) throw InputError("--symmetry robots: " + unsound);
  return s;
}

/// --dot, --dot-all, --dot-max, --dot-configurations, --export-prism and
/// --export-drn, checked; their files are registered in `outputs`.
ExportRequest export_request(const po::variables_map& vm, const Question& q, OutputFiles& outputs) {
  ExportRequest e;
  const bool dot = vm.count("dot") > 0;
  for (const char* name : {"dot-all", "dot-max", "dot-configurations"}) {
    if (vm.count(name) && !dot) throw InputError(std::string("--") + name + " shapes the --dot drawing: give --dot FILE");
  }
  if (vm.count("dot-max") && !vm.count("dot-all")) {
    throw InputError("--dot-max bounds the drawing of --dot-all (the good end component is drawn whole)");
  }
  if (dot) {
    e.dot_file = vm["dot"].as<std::string>();
    e.dot.whole_game = vm.count("dot-all") > 0;
    e.dot.configurations = vm.count("dot-configurations") > 0;
    if (vm.count("dot-max")) e.dot.max_states = vm["dot-max"].as<std::size_t>();
    if (e.dot.max_states == 0) throw InputError("--dot-max must be at least 1");
    if (q.path_question() && !e.dot.whole_game) {
      throw InputError("--dot draws the good end component of --question scatter; --question " + q.name() +
                       " has none: add --dot-all to draw the explored game");
    }
  }
  if (vm.count("export-prism")) {
    e.prism_prefix = vm["export-prism"].as<std::string>();
    if (e.prism_prefix.empty()) throw InputError("--export-prism needs a PREFIX (PREFIX.tra, .sta, .lab, .props)");
  }
  if (vm.count("export-drn")) e.drn_file = vm["export-drn"].as<std::string>();
  add_export_outputs(e, outputs);
  return e;
}

/// The one line that labels the drawing and the comments of the model
/// files: what was searched.
std::string export_title(const SearchCommand& c) {
  const SearchRequest& r = c.request;
  std::string t = "ascat search, " + algorithm_text(*r.algorithm) + ", " + describe(r.model) + ", " +
                  std::to_string(c.setup.robots) + " robots, start " + r.start_spec + ", question " + r.question->name();
  for (char& ch : t) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  return t;
}

/// Every check of the options, before any work.  `outputs` gets --witness,
/// checked now and written at the end with the run's other outputs
/// (engine/io/file_io.hpp), all or none.
SearchCommand make_command(const po::variables_map& vm, CheckpointOptions checkpoint, OutputFiles& outputs) {
  SearchCommand c;
  c.setup = resolve_setup(vm);
  const Setup& s = c.setup;
  SearchRequest& r = c.request;
  r.question = &find_question(vm["question"].as<std::string>());
  r.arithmetic = parse_arithmetic_path(vm["arithmetic"].as<std::string>());
  r.proposals = proposal_options(vm);
  choose_robots(vm, s.robots, r);
  r.quotient = choose_quotient(vm, s.model);
  r.limits = exploration_limits(vm);
  if (vm.count("witness") && r.question->path_question()) {
    throw InputError("--witness certifies the scatter question only (the other questions print their path)");
  }
  if (vm.count("witness")) {
    c.witness_file = vm["witness"].as<std::string>();
    outputs.add("--witness", c.witness_file);
  }
  c.exports = export_request(vm, *r.question, outputs);
  r.symmetry = choose_symmetry(vm, s.robots, c.exports, r);
  outputs.check();
  check_exact(s);
  Rng rng(vm["seed"].as<std::uint64_t>());
  r.start_spec = vm["start"].as<std::string>();
  r.start = make_start(r.start_spec, s.robots, s.model, rng);
  r.question->check_start(r.start);
  r.algorithm = s.algorithm.get();
  r.model = s.model;
  r.expansion = s.expansion;
  r.progress = vm.count("quiet") == 0;
  r.threads = vm.count("threads") ? unsigned_option(vm, "threads", 1, 1024) : hardware_threads();
  r.interrupt = SigintScope::flag();
  c.resumed = checkpoint.resume != nullptr;
  r.checkpoint = std::move(checkpoint);
  r.checkpoint.options = stored_options(vm);
  if (!vm.count("symmetry")) {
    // The default symmetry depends on output options (the exports), which a
    // resumed search may change: the checkpoint stores the one this search
    // uses, in name order with the others.
    const std::string line = "symmetry=" + to_string(r.symmetry) + "\n";
    std::string& text = r.checkpoint.options;
    std::size_t at = 0;
    while (at < text.size() && text.compare(at, text.find('=', at) - at, "symmetry") < 0) at = text.find('\n', at) + 1;
    text.insert(at, line);
  }
  c.json = vm.count("json") > 0;
  c.max_depth_given = vm.count("max-depth") > 0;
  return c;
}

// --- The report.

QuestionReport question_report(const SearchCommand& c, const SearchOutcome& o) {
  return QuestionReport{o.findings, o.stop, o.stopped_in, c.witness_file};
}

Json active_json(const std::vector<int>& active) {
  Json a = Json::array();
  for (int robot : active) a.push_back(robot);
  return a;
}

void print_json(const SearchCommand& c, const SearchOutcome& o, const ExportReport& exports, double seconds) {
  const SearchRequest& r = c.request;
  const ExplorationStats& st = o.stats;
  const QuestionReport qr = question_report(c, o);
  Json j;
  j["verdict"] = to_string(o.verdict);
  j["question"] = r.question->name();
  j["states"] = st.states;
  j["transitions"] = st.transitions;
  j["complete"] = o.complete;
  j["seconds"] = seconds;
  j["seconds_all_runs"] = o.seconds_before + seconds;
  j["threads"] = r.threads;
  j["expanded"] = st.expanded;
  j["actions"] = st.actions;
  j["unexplored"] = st.unexplored();
  j["unexplored_states"] = st.states - st.expanded;
  j["dropped_successors"] = st.dropped;
  j["truncated_computes"] = st.truncated_actions;
  j["stop"] = to_string(o.stop);
  if (!o.stopped_in.empty()) j["stopped_in"] = o.stopped_in;
  if (o.stop == StopReason::algorithm_failed) j["error"] = st.failure;
  r.question->report_json(qr, ReportPlace::analysis, j);
  j["end_components"] = o.findings.end_components;
  j["good_end_components"] = o.findings.good_end_components;
  j["peak_memory_bytes"] = o.peak_memory_bytes;
  // The default depends on the machine's free memory: named, not
  // printed, so that the report stays the same from run to run.
  if (o.default_memory) j["memory_limit"] = "default";
  else j["memory_limit"] = r.limits.memory_limit_mb;
  j["algorithm"] = algorithm_text(*r.algorithm);
  j["model"] = model_to_json(r.model, c.setup.robots);
  j["start"] = r.start_spec;
  j["proposals"] = to_string(r.proposals.set);
  j["quotient"] = to_string(r.quotient);
  j["symmetry"] = to_string(r.symmetry);
  if (r.question->path_question()) {
    j["strategy"] = Json{{"name", to_string(r.strategy)},
                         {"searches", o.strategy.searches},
                         {"rounds", o.strategy.rounds},
                         {"states_all_searches", o.strategy.states_all_searches},
                         {"seconds_all_searches", o.strategy.seconds_all_searches},
                         {"active", active_json(o.active)}};
  }
  j["arithmetic"] = Json{{"path", to_string(r.arithmetic)}, {"integer_states", o.integer_states},
                         {"exact_fallbacks", o.exact_fallbacks}};
  r.question->report_json(qr, ReportPlace::answer, j);
  if (!r.checkpoint.directory.empty()) {
    // How many were written depends on the machine's speed: the progress
    // output says, the report does not.
    j["checkpoint"] = Json{{"directory", r.checkpoint.directory}, {"resumed", c.resumed}};
  }
  if (c.exports.any()) j["exports"] = exports.to_json();
  std::cout << j.dump() << "\n";
}

std::string verdict_line(const SearchOutcome& o) {
  if (o.verdict == Verdict::counterexample) return "COUNTEREXAMPLE";
  if (o.verdict == Verdict::none_complete) return "NO COUNTEREXAMPLE (complete)";
  if (o.stopped_in == "analysis") {
    return "NO COUNTEREXAMPLE (incomplete: the end-component analysis was stopped by " + to_string(o.stop) + ")";
  }
  if (o.stats.complete()) return "NO COUNTEREXAMPLE (incomplete: the search with every robot active did not run)";
  return "NO COUNTEREXAMPLE (incomplete: " + std::to_string(o.stats.unexplored()) + " unexplored)";
}

/// The report's lines up to the limits: what was asked and how.
void print_setting(const SearchCommand& c, const SearchOutcome& o, std::ostream& out) {
  const SearchRequest& r = c.request;
  const ProposalOptions& po = r.proposals;
  out << verdict_line(o) << "\n"
      << "question: " << r.question->description() << "\n"
      << "algorithm: " << algorithm_text(*r.algorithm) << "\n"
      << "model: " << describe(r.model) << "\n"
      << "robots: " << c.setup.robots << ", start: " << r.start_spec << "\n"
      << "proposals: " << to_string(po.set);
  if (po.set == ProposalSet::extended) out << " (scales " << join_rationals(po.scales) << ", fractions " << join_rationals(po.fractions) << ")";
  if (!o.active.empty()) {
    out << ", active robots:";
    for (int robot : o.active) out << " " << robot;
  }
  out << ", quotient: " << to_string(r.quotient) << "\n";
  if (r.question->path_question()) {
    const StrategyCounters& sc = o.strategy;
    out << "strategy: " << (r.strategy == Strategy::fewest_robots ? "fewest robots first" : "all robots") << ", "
        << sc.searches << (sc.searches == 1 ? " search" : " searches") << " in " << sc.rounds
        << (sc.rounds == 1 ? " round" : " rounds") << " (" << sc.states_all_searches << " states, " << std::fixed
        << std::setprecision(2) << sc.seconds_all_searches << " s in all); the figures below are the last search's\n";
  }
  const ExplorationLimits& lim = r.limits;
  out << "limits: max-states " << lim.max_states << ", max-depth "
      << (c.max_depth_given ? std::to_string(lim.max_depth) : std::string("none")) << ", max-coord-bits "
      << lim.max_coord_bits << ", max-outcomes " << r.expansion.max_outcomes << ", time-limit "
      << (lim.time_limit > 0 ? (std::ostringstream() << lim.time_limit << " s").str() : std::string("none"))
      << ", memory-limit "
      << (o.default_memory ? std::string("default (90 % of the memory available)")
                           : std::to_string(lim.memory_limit_mb) + " MiB")
      << "\n";
}

void print_text(const SearchCommand& c, const SearchOutcome& o, const ExportReport& exports, double seconds) {
  const SearchRequest& r = c.request;
  const ExplorationStats& st = o.stats;
  const QuestionReport qr = question_report(c, o);
  std::ostream& out = std::cout;
  print_setting(c, o, out);
  out << "states: " << st.states << " (expanded " << st.expanded << "), actions: " << st.actions
      << ", transitions: " << st.transitions << "\n";
  r.question->report_text(qr, ReportPlace::analysis, out);
  out << "stopped: " << to_string(o.stop);
  if (o.stopped_in == "analysis") out << " (in the end-component analysis)";
  else if (o.stopped_in == "certificate") out << " (in the certificate writer)";
  else if (o.stopped_in == "path") out << " (while replaying the path)";
  const double per_state = st.states ? static_cast<double>(st.store_bytes) / static_cast<double>(st.states) : 0.0;
  out << "; unexplored: " << st.unexplored() << " (" << st.states - st.expanded << " states not expanded, " << st.dropped
      << " successors dropped, " << st.truncated_actions << " truncated computes)\n"
      << std::fixed << std::setprecision(2) << "seconds: " << seconds;
  if (c.resumed) out << " (" << o.seconds_before + seconds << " with the runs before the resume)";
  // The thread count shares the line of what depends on it: time and memory.
  out << " on " << r.threads << (r.threads == 1 ? " thread" : " threads");
  out << ", peak memory: " << (o.peak_memory_bytes >> 20) << " MiB, store: " << std::setprecision(1) << per_state
      << " bytes/state\n"
      << "arithmetic: " << to_string(r.arithmetic) << " (" << o.integer_states << " of " << st.expanded
      << " expanded states on the integer path, " << o.exact_fallbacks << " successors computed exactly)\n"
      << "symmetry: "
      << (r.symmetry == RobotSymmetry::robots ? "robots (states modulo the robots' permutations too)" : "none") << "\n";
  r.question->report_text(qr, ReportPlace::answer, out);
  if (!r.checkpoint.directory.empty()) {
    out << "checkpoint: " << r.checkpoint.directory << (c.resumed ? " (resumed from it)" : "") << "\n";
  }
  r.question->report_text(qr, ReportPlace::details, out);
  exports.print_text(out);
  if (r.algorithm->infinite()) {
    out << "note: the algorithm's distributions are infinite; each compute lists its first " << r.expansion.max_outcomes
        << " outcomes and the residual mass counts as an escape (never inside an end component)\n";
  }
  if (o.verdict != Verdict::counterexample) {
    out << "note: bounded evidence only: no counterexample among these proposals and limits; this is not a proof\n";
  }
}

}  // namespace

int run_search(const std::vector<std::string>& args) {
  // The reported seconds count the whole command: parsing the options and
  // building the algorithm (a long --u), the start, the search, the end
  // components and the certificate.
  const auto t_command = std::chrono::steady_clock::now();
  const po::options_description d = search_options();
  po::variables_map vm;
  if (!parse_command("search", d, args, vm)) return 0;
  CheckpointOptions checkpoint = checkpoint_options(d, vm);
  OutputFiles outputs;
  SearchCommand c = make_command(vm, std::move(checkpoint), outputs);
  c.request.started = t_command;
  SearchOutcome o;
  ExportReport exports;
  {
    // The report keeps its copy of the request; the run takes the
    // checkpoint being resumed, and closes it once read.
    SearchRequest run = c.request;
    c.request.checkpoint.resume.reset();
    if (c.exports.any()) {
      // The exports read the last search's graph before the run frees it;
      // they are staged with the certificate and written with it.
      run.inspect = [&c, &exports, &outputs, title = export_title(c)](const Explorer& ex, const Findings& f) {
        exports = stage_exports(ex, EndComponentStatus{f.analysed, f.end_components, f.good_end_components}, c.exports,
                                title, outputs);
      };
    }
    const SigintScope sigint;
    o = run_search_request(std::move(run));
  }
  if (o.findings.witness && outputs.has("--witness")) outputs.stage("--witness", o.findings.witness->document.dump(2) + "\n");
  outputs.commit();
  // The peak of the whole run, the analysis, the certificate and the files
  // written included: read now, just before the report.
  o.peak_memory_bytes = std::max(o.peak_memory_bytes, peak_resident_bytes());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_command).count();
  if (c.json) print_json(c, o, exports, seconds);
  else print_text(c, o, exports, seconds);
  // A failed algorithm is bad input (the user's rule), reported after the
  // partial report as every error is: one line on stderr, exit status 2.
  if (o.stop == StopReason::algorithm_failed) {
    std::cerr << "ascat search: error: " << one_line(o.stats.failure) << "\n";
    return 2;
  }
  // Ctrl-C still prints the partial report, then exits as the shell expects
  // of an interrupted command.
  return o.stop == StopReason::interrupted ? kExitInterrupted : 0;
}

}  // namespace ascat::cli
