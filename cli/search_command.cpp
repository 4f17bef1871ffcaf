// `ascat search`: the adversarial explorer.  Builds the game between the
// scheduler's proposals and the robots' coins over exact canonical states,
// then answers the question asked with graph algorithms only.
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "engine/checkpoint.hpp"
#include "engine/concrete_path.hpp"
#include "engine/end_components.hpp"
#include "engine/explorer.hpp"
#include "engine/file_io.hpp"
#include "engine/good_end_component.hpp"
#include "engine/robot_subsets.hpp"
#include "engine/start.hpp"
#include "engine/witness_writer.hpp"
#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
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

// --- Checkpoints and resume.

/// Options that are not stored in a checkpoint: what to print and where,
/// and the checkpointing itself.  --resume accepts these and the limits.
bool run_option(const std::string& name) {
  return name == "json" || name == "quiet" || name == "witness" || name == "checkpoint" ||
         name == "checkpoint-every" || name == "resume" || name == "config" || name == "help";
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
    const std::string v = option_text(value);
    if (v.find('\n') != std::string::npos) throw InputError("--" + name + ": a value with a line break cannot be checkpointed");
    text += name + "=" + v + "\n";
  }
  return text;
}

/// Where the strategy's searches are, between two states of one of them.
struct RunState {
  bool explored = false;  ///< every search has ended; the analysis is left
  std::size_t round_index = 0, position = 0;
  std::vector<std::vector<int>> pending, deeper;
  std::size_t rounds = 0, searches = 0;
  std::size_t states_finished = 0;  ///< states of the searches that ended
  double seconds_before = 0;        ///< of the runs before this one
  std::vector<int> active;          ///< of the current (or last) search, as pending lists it
  std::size_t budget = 0;           ///< its --max-states
};

constexpr std::uint64_t kRunSection = 0x52554e5354415445ULL;  // "RUNSTATE"

void save_sets(CheckpointWriter& out, const std::vector<std::vector<int>>& sets) {
  out.u64(sets.size());
  for (const std::vector<int>& v : sets) {
    out.u64(v.size());
    for (int r : v) out.u64(static_cast<std::uint64_t>(r));
  }
}

std::vector<int> load_set(CheckpointReader& in, int robots) {
  const std::uint64_t k = in.u64();
  if (k > static_cast<std::uint64_t>(robots)) in.corrupted("a set of robots");
  std::vector<int> v;
  for (std::uint64_t j = 0; j < k; ++j) {
    const std::uint64_t r = in.u64();
    if (r >= static_cast<std::uint64_t>(robots)) in.corrupted("a robot");
    v.push_back(static_cast<int>(r));
  }
  return v;
}

std::vector<std::vector<int>> load_sets(CheckpointReader& in, int robots) {
  const std::uint64_t n = in.u64();
  if (n > (std::uint64_t{1} << 21)) in.corrupted("sets of robots");
  std::vector<std::vector<int>> sets;
  for (std::uint64_t i = 0; i < n; ++i) sets.push_back(load_set(in, robots));
  return sets;
}

void save_run(CheckpointWriter& out, const RunState& rs, double seconds_now) {
  out.u64(kRunSection);
  out.u64(rs.explored);
  out.u64(rs.round_index);
  out.u64(rs.position);
  save_sets(out, rs.pending);
  save_sets(out, rs.deeper);
  out.u64(rs.rounds);
  out.u64(rs.searches);
  out.u64(rs.states_finished);
  out.f64(rs.seconds_before + seconds_now);
  out.u64(rs.active.size());
  for (int r : rs.active) out.u64(static_cast<std::uint64_t>(r));
  out.u64(rs.budget);
}

RunState load_run(CheckpointReader& in, int robots) {
  RunState rs;
  if (in.u64() != kRunSection) in.corrupted("no search state where one was expected");
  rs.explored = in.u64() != 0;
  rs.round_index = in.u64();
  rs.position = in.u64();
  rs.pending = load_sets(in, robots);
  rs.deeper = load_sets(in, robots);
  rs.rounds = in.u64();
  rs.searches = in.u64();
  rs.states_finished = in.u64();
  rs.seconds_before = in.f64();
  rs.active = load_set(in, robots);
  rs.budget = in.u64();
  if (!(rs.seconds_before >= 0) || (!rs.explored && rs.position >= rs.pending.size())) in.corrupted("search state");
  return rs;
}

}  // namespace

int run_search(const std::vector<std::string>& args) {
  // The reported seconds count the whole command: parsing the options and
  // building the algorithm (a long --u), the start, the search, the end
  // components and the certificate.
  const auto t_command = std::chrono::steady_clock::now();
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
      ("time-limit", po::value<double>()->default_value(0), "seconds (0: none), the analysis and the certificate included; with --resume, all the runs together")
      ("memory-limit", po::value<std::size_t>()->default_value(0), "resident MiB of the process (0: 90 % of the memory available at the start)")
      ("checkpoint", po::value<std::string>(), "save the search to DIR (created if missing) every --checkpoint-every seconds and when a limit stops it")
      ("checkpoint-every", po::value<double>()->default_value(60), "seconds between two checkpoints (at least 10 times the time one takes)")
      ("resume", po::value<std::string>(), "continue the search saved in DIR, with its options (only limits, --checkpoint-every and output options may be given)")
      ("witness", po::value<std::string>(), "write the certificate (ascat-witness/1) to FILE")
      ("json", "print one JSON object instead of the report")
      ("quiet", "no progress line on stderr");
  po::variables_map vm;
  if (!parse_command("search", d, args, vm)) return 0;

  // --resume: the options come from the checkpoint; the command line may
  // only change the limits, the checkpoint interval and the outputs.
  std::unique_ptr<CheckpointReader> resume;
  std::string checkpoint_dir;
  const bool resumed = vm.count("resume") > 0;
  if (resumed) {
    checkpoint_dir = vm["resume"].as<std::string>();
    for (const auto& [name, value] : vm) {
      if (value.defaulted() || name == "resume" || limit_option(name) || name == "json" || name == "quiet" ||
          name == "witness" || name == "checkpoint-every") {
        continue;
      }
      throw InputError("--resume continues a search with the options stored in its checkpoint; --" + name +
                       " cannot be given with it (only --time-limit, --memory-limit, --checkpoint-every, --witness, "
                       "--json and --quiet)");
    }
    resume = std::make_unique<CheckpointReader>(checkpoint_dir);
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
      if (name == "json" || name == "quiet") merged.push_back("--" + name);
      else merged.push_back("--" + name + "=" + option_text(value));
    }
    po::variables_map stored_vm;
    parse_command("search", d, merged, stored_vm);
    vm = stored_vm;
  } else if (vm.count("checkpoint")) {
    checkpoint_dir = vm["checkpoint"].as<std::string>();
    prepare_checkpoint_dir(checkpoint_dir, "--checkpoint");
    if (::access(checkpoint_file(checkpoint_dir).c_str(), F_OK) == 0) {
      throw InputError("--checkpoint '" + checkpoint_dir + "' already holds a checkpoint: continue it with --resume " +
                       checkpoint_dir + ", or remove it to start again");
    }
  }
  if (!checkpoint_dir.empty()) remove_stale_temporaries(checkpoint_dir);
  const double checkpoint_every = vm["checkpoint-every"].as<double>();
  if (!(checkpoint_every > 0)) throw InputError("--checkpoint-every must be a positive number of seconds");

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
  // MiB are shifted into bytes: a larger value would wrap to a tiny limit.
  lim.memory_limit_mb = unsigned_option(vm, "memory-limit", 0, std::uint64_t{1} << 40);
  if (vm.count("witness") && question != Question::scatter) {
    throw InputError("--witness certifies the scatter question only (the other questions print their path)");
  }
  // The certificate's path is checked before the search, so that a typo
  // fails at once rather than after it; the file is written at the end
  // with the run's other outputs (engine/file_io.hpp), all or none.
  OutputFiles outputs;
  if (vm.count("witness")) outputs.add("--witness", vm["witness"].as<std::string>());
  outputs.check();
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
  Explorer::Probe probe;
  if (question == Question::scatter) {
    probe = [](const GameGraph& partial) { return good_end_component(partial, end_components(partial)).has_value(); };
  }
  // A path needs no fairness, so a path in which only some robots act is
  // an execution of them all.  The fewest-robots strategy tries small sets
  // of active robots first (their games are far smaller) and ends with all
  // of them, the only search whose completeness says there is no path.  It
  // deepens all its searches together, in rounds of 4096, 16384, ... states
  // up to --max-states, so that a small set with an endless game and no
  // path does not hold the others back by exhausting the limit first.
  std::vector<std::size_t> budgets{lim.max_states};
  if (strategy == Strategy::fewest_robots) {
    budgets.clear();
    for (std::size_t b = 4096; b < lim.max_states; b *= 4) budgets.push_back(b);
    budgets.push_back(lim.max_states);
  }
  RunState rs;
  if (resume) {
    // The start the options give now must be the one searched (a --start
    // file may have changed since).
    if (resume->str(std::size_t{1} << 26) != to_json(start).dump()) {
      throw InputError("--resume '" + checkpoint_dir + "': the start configuration is not the one checkpointed (--start " +
                       start_spec + " changed)");
    }
    rs = load_run(*resume, s.robots);
    if ((!rs.explored && rs.round_index >= budgets.size()) || rs.budget > lim.max_states || rs.budget == 0) {
      resume->corrupted("search state");
    }
  } else {
    rs.pending = strategy == Strategy::fewest_robots ? fewest_robots_first(start) : std::vector<std::vector<int>>{po.active};
  }
  // One monitor for all the searches and the analysis after them: one
  // deadline (over all the runs of a resumed search), Ctrl-C, the memory
  // limit of the whole process.
  MonitorOptions mo;
  if (lim.time_limit > 0) {
    // The deadline counts from the start of the command (the set-up may
    // enumerate a long distribution) and over the runs before a resume.
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_command).count();
    mo.time_limit = std::max(lim.time_limit - rs.seconds_before - setup, 1e-9);
  }
  mo.memory_limit_bytes = lim.memory_limit_mb << 20;
  mo.interrupt = &g_interrupted;
  if (!checkpoint_dir.empty()) mo.checkpoint_every = checkpoint_every;
  Monitor monitor(mo);
  prog.monitor = &monitor;
  if (prog.show && monitor.default_memory()) {
    std::cerr << "[ascat] memory limit: " << (monitor.memory_limit() >> 20) << " MiB (90 % of the memory available)\n";
  }

  std::unique_ptr<SuccessorGenerator> generator;
  std::unique_ptr<Explorer> explorer;  // the last search, which the report describes
  const std::uint64_t options_hash = fnv1a(stored_options(vm));
  // Writes the whole run -- options, strategy, the current search -- into
  // the checkpoint directory, atomically.  A failure (a full disk) is
  // reported and the search goes on: the previous checkpoint is intact.
  auto save_checkpoint = [&](const Explorer& ex) {
    const auto w0 = std::chrono::steady_clock::now();
    try {
      CheckpointWriter out(checkpoint_dir, options_hash);
      out.str(stored_options(vm));
      out.str(to_json(start).dump());
      save_run(out, rs, monitor.elapsed());
      ex.save(out);
      out.commit();
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      if (prog.show) {
        std::fprintf(stderr, "[ascat] checkpoint: %s (%.1f MiB in %.2f s)\n", checkpoint_file(checkpoint_dir).c_str(),
                     static_cast<double>(out.bytes()) / (1 << 20), took);
      }
      // Checkpoints never take more than a tenth of the time.
      monitor.checkpoint_written(std::max(checkpoint_every, 10 * took));
    } catch (const std::exception& e) {
      std::cerr << "[ascat] warning: checkpoint not written: " << e.what() << "\n";
      monitor.checkpoint_written();
    }
  };
  auto make_search = [&](const std::vector<int>& active, std::size_t budget) {
    ProposalOptions pa = po;
    pa.active = active.size() == static_cast<std::size_t>(s.robots) ? std::vector<int>{} : active;
    ExplorationLimits la = lim;
    la.max_states = budget;
    explorer.reset();
    generator = std::make_unique<SuccessorGenerator>(s.model, *s.algorithm, pa, s.expansion);
    explorer = std::make_unique<Explorer>(*generator, quotient, la, prog, arithmetic);
    if (!checkpoint_dir.empty()) explorer->set_checkpoint_hook(save_checkpoint);
    rs.active = active;
    rs.budget = budget;
  };
  bool resumed_search = false, resumed_explored = false;
  if (resume) {
    try {
      // The start, the strategy and the search are rebuilt exactly as they
      // were; the checkpoint's start must be the one the options give (a
      // --start file may have changed).
      make_search(rs.active, rs.budget);
      explorer->restore(*resume, start);
    } catch (const LimitReached&) {
      throw InputError("--resume '" + checkpoint_dir + "': the checkpoint does not fit in the memory limit");
    }
    resume->finish();
    resume.reset();
    resumed_search = !rs.explored;
    resumed_explored = rs.explored;
  }
  std::optional<StopReason> limit_stop;  // time, memory or Ctrl-C, in the searches
  auto previous = std::signal(SIGINT, on_sigint);
  while (!rs.explored && rs.round_index < budgets.size() && !rs.pending.empty()) {
    const std::size_t budget = budgets[rs.round_index];
    if (rs.position == 0 && !resumed_search) ++rs.rounds;
    bool answered = false;
    for (; rs.position < rs.pending.size(); ++rs.position) {
      const std::vector<int>& active = rs.pending[rs.position];
      if (resumed_search) {
        resumed_search = false;
        explorer->resume(goal, probe);
      } else {
        if (prog.show && strategy == Strategy::fewest_robots) {
          std::cerr << "[ascat] round " << rs.rounds << " (up to " << budget << " states): robots";
          for (int r : active) std::cerr << " " << r;
          std::cerr << "\n";
        }
        make_search(active, budget);
        ++rs.searches;
        explorer->explore(start, goal, probe);
      }
      const StopReason stop = explorer->stats().stop;
      if (stop == StopReason::time_limit || stop == StopReason::interrupted || stop == StopReason::memory_limit) {
        // Between two states of this search: what a resume continues.
        limit_stop = stop;
        break;
      }
      rs.states_finished += explorer->stats().states;
      if (stop == StopReason::goal) {
        answered = true;
        break;
      }
      if (stop == StopReason::max_states && budget < lim.max_states) rs.deeper.push_back(active);
    }
    if (limit_stop || answered) break;
    rs.pending.swap(rs.deeper);
    rs.deeper.clear();
    rs.position = 0;
    ++rs.round_index;
  }
  if (!checkpoint_dir.empty()) {
    // The last checkpoint: of a search stopped by a limit, continued by a
    // resume with larger limits; or of the whole exploration, so that only
    // the analysis is redone.
    if (!limit_stop) rs.explored = true;
    if (!resumed_explored) save_checkpoint(*explorer);
  } else if (!limit_stop) {
    rs.explored = true;
  }
  const std::size_t states_all_searches = rs.states_finished + (limit_stop ? explorer->stats().states : 0);
  const std::size_t searches = rs.searches, rounds = rs.rounds;
  po.active = generator->proposals().active;
  const Explorer& ex = *explorer;
  const ExplorationStats& st = ex.stats();
  const GameGraph& g = ex.graph();

  // The analysis and the certificate run under the same monitor: a limit
  // reached there gives a labelled partial report and no certificate.  After
  // a deadline or Ctrl-C in the search they do not run at all.
  std::string verdict;
  std::optional<Witness> witness;
  std::size_t components = 0, good = 0;
  Json path_steps;
  std::optional<StopReason> analysis_stop;
  std::string stopped_in;  // where a limit stopped the run: "search", "analysis", "certificate", "path"
  bool analysed = false;
  if (limit_stop) stopped_in = "search";
  if (limit_stop == StopReason::time_limit || limit_stop == StopReason::interrupted) {
    analysis_stop = limit_stop;
    if (st.stop == StopReason::goal) verdict = "counterexample";
  } else {
    const StopScope scope(&monitor);
    std::string phase = question == Question::scatter ? "analysis" : "path";
    try {
      if (question == Question::scatter) {
        const EndComponents ec = end_components(g);
        components = ec.components.size();
        for (std::size_t i = 0; i < components; ++i) good += is_good_component(g, ec, i);
        analysed = true;
        if (const auto c = good_end_component(g, ec)) {
          verdict = "counterexample";
          phase = "certificate";
          Json wstats{{"states", st.states}, {"transitions", st.transitions}, {"complete", st.complete()}};
          witness = make_witness(ex, ec, *c, start, s.model, *s.algorithm, wstats);
          if (delta && !witness->scale_consistent) {
            // Cannot happen with the translation quotient; never report a
            // shrinking loop as a counterexample for delta > 0.
            throw std::logic_error("a certificate with a shrinking loop under min-move > 0");
          }
        }
      } else if (st.stop == StopReason::goal) {
        // The goal action is the last one expanded: find it again and
        // replay the path to it.
        verdict = "counterexample";
        const StateId last = static_cast<StateId>(st.expanded - 1);
        const std::vector<ExpandedAction> acts = ex.expand_stored(last);
        for (std::size_t j = 0; j < acts.size(); ++j) {
          if (goal(ex.state(last), acts[j])) { goal_hit = {last, j}; break; }
        }
        const ConcretePath cp = concrete_path(ex, s.model, start, goal_hit->first, goal_hit->second);
        path_steps = cp.steps;
      }
    } catch (const LimitReached& e) {
      analysis_stop = e.reason();
      stopped_in = phase;
    } catch (const std::bad_alloc&) {
      analysis_stop = StopReason::memory_limit;
      stopped_in = phase;
    }
    if (analysis_stop) {
      witness.reset();
      path_steps = Json();
      if (question == Question::scatter && st.stop == StopReason::goal) verdict = "counterexample";
    }
  }
  if (!analysis_stop && limit_stop) analysis_stop = limit_stop;
  std::signal(SIGINT, previous);
  const double seconds_all_searches = rs.seconds_before + monitor.elapsed();
  // Only a complete search with every robot active, wholly analysed, shows
  // that nothing is reachable.
  const bool complete = st.complete() && po.active.empty() && !analysis_stop;
  if (verdict.empty()) verdict = complete ? "none-complete" : "none-incomplete";
  const StopReason stop_reason = analysis_stop ? *analysis_stop : st.stop;
  const std::size_t peak_memory = peak_resident_bytes();

  if (witness && outputs.has("--witness")) outputs.stage("--witness", witness->document.dump(2) + "\n");
  outputs.commit();
  // Ctrl-C still prints the partial report, then exits as the shell expects
  // of an interrupted command.
  const int exit_status = stop_reason == StopReason::interrupted ? kExitInterrupted : 0;

  AlgorithmSpec spec = s.algorithm->spec();
  std::ostringstream alg;
  alg << spec.name;
  for (const auto& [k, v] : spec.params) alg << " " << k << "=" << v;
  const bool infinite = s.algorithm->infinite();
  const double per_state = st.states ? static_cast<double>(st.store_bytes) / static_cast<double>(st.states) : 0.0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_command).count();

  if (json) {
    Json j;
    j["verdict"] = verdict;
    j["question"] = vm["question"].as<std::string>();
    j["states"] = st.states;
    j["transitions"] = st.transitions;
    j["complete"] = complete;
    j["seconds"] = seconds;
    j["seconds_all_runs"] = rs.seconds_before + seconds;
    j["expanded"] = st.expanded;
    j["actions"] = st.actions;
    j["unexplored"] = st.unexplored();
    j["unexplored_states"] = st.states - st.expanded;
    j["dropped_successors"] = st.dropped;
    j["truncated_computes"] = st.truncated_actions;
    j["stop"] = to_string(stop_reason);
    if (!stopped_in.empty()) j["stopped_in"] = stopped_in;
    if (question == Question::scatter) j["analysed"] = analysed;
    j["end_components"] = components;
    j["good_end_components"] = good;
    j["peak_memory_bytes"] = peak_memory;
    // The default depends on the machine's free memory: named, not
    // printed, so that the report stays the same from run to run.
    if (monitor.default_memory()) j["memory_limit"] = "default";
    else j["memory_limit"] = lim.memory_limit_mb;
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
    if (!checkpoint_dir.empty()) {
      // How many were written depends on the machine's speed: the progress
      // output says, the report does not.
      j["checkpoint"] = Json{{"directory", checkpoint_dir}, {"resumed", resumed}};
    }
    std::cout << j.dump() << "\n";
    return exit_status;
  }

  if (verdict == "counterexample") std::cout << "COUNTEREXAMPLE\n";
  else if (verdict == "none-complete") std::cout << "NO COUNTEREXAMPLE (complete)\n";
  else if (analysis_stop && stopped_in == "analysis") {
    std::cout << "NO COUNTEREXAMPLE (incomplete: the end-component analysis was stopped by " << to_string(*analysis_stop) << ")\n";
  } else if (st.complete()) std::cout << "NO COUNTEREXAMPLE (incomplete: the search with every robot active did not run)\n";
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
            << (monitor.default_memory() ? std::string("default (90 % of the memory available)")
                                         : std::to_string(lim.memory_limit_mb) + " MiB")
            << "\n"
            << "states: " << st.states << " (expanded " << st.expanded << "), actions: " << st.actions
            << ", transitions: " << st.transitions << "\n";
  if (question == Question::scatter && analysed) {
    std::cout << "end components: " << components << " (good: " << good << ")\n";
  } else if (question == Question::scatter) {
    std::cout << "end components: not analysed (stopped: " << to_string(stop_reason)
              << (stopped_in == "search" ? " during the search" : " during the analysis") << ")\n";
  }
  std::cout << "stopped: " << to_string(stop_reason);
  if (stopped_in == "analysis") std::cout << " (in the end-component analysis)";
  else if (stopped_in == "certificate") std::cout << " (in the certificate writer)";
  else if (stopped_in == "path") std::cout << " (while replaying the path)";
  std::cout << "; unexplored: " << st.unexplored() << " ("
            << st.states - st.expanded << " states not expanded, " << st.dropped << " successors dropped, "
            << st.truncated_actions << " truncated computes)\n"
            << std::fixed << std::setprecision(2) << "seconds: " << seconds;
  if (resumed) std::cout << " (" << rs.seconds_before + seconds << " with the runs before the resume)";
  std::cout << ", peak memory: "
            << (peak_memory >> 20) << " MiB, store: " << std::setprecision(1) << per_state << " bytes/state\n"
            << "arithmetic: " << to_string(arithmetic) << " (" << ex.integer_states() << " of " << st.expanded
            << " expanded states on the integer path, " << ex.exact_fallbacks() << " successors computed exactly)\n";
  if (witness) {
    std::cout << "witness: " << (vm.count("witness") ? vm["witness"].as<std::string>() : std::string("(not written)"))
              << ": " << witness->states << " states, " << witness->actions << " actions, prefix "
              << witness->prefix_steps << " steps, " << (witness->minimised ? "minimised" : "whole end component")
              << ", loop scale^2 " << format_rational(witness->loop_scale2) << "\n";
  }
  if (verdict == "counterexample" && !witness && question == Question::scatter) {
    std::cout << "witness: not written (stopped: " << to_string(stop_reason) << " before the certificate was complete)\n";
  }
  if (verdict == "counterexample" && path_steps.is_null() && question != Question::scatter) {
    std::cout << "path: not replayed (stopped: " << to_string(stop_reason) << ")\n";
  }
  if (!checkpoint_dir.empty()) {
    std::cout << "checkpoint: " << checkpoint_dir << (resumed ? " (resumed from it)" : "") << "\n";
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
  return exit_status;
}

}  // namespace ascat::cli
