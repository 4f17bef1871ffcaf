#include "cli/game_options.hpp"

#include "geometry/errors.hpp"
#include "geometry/text_io.hpp"

#include <csignal>
#include <sstream>

namespace ascat::cli {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

}  // namespace

SigintScope::SigintScope() : previous_((g_interrupted.store(false), std::signal(SIGINT, on_sigint))) {}
SigintScope::~SigintScope() { std::signal(SIGINT, previous_); }
const std::atomic<bool>* SigintScope::flag() { return &g_interrupted; }
void SigintScope::request_stop() { g_interrupted.store(true); }

void add_start_options(po::options_description& d) {
  d.add_options()
      ("start", po::value<std::string>()->default_value("together"), "together|line|stacks:a,b,...|random|FILE.json")
      ("seed", po::value<std::uint64_t>()->default_value(1), "seed for --start random");
}

void add_proposal_options(po::options_description& d) {
  d.add_options()
      ("proposals", po::value<std::string>()->default_value("extended"), "basic|extended")
      ("scales", po::value<std::string>()->default_value("none"), "extended: extra frame scales, e.g. 2,1/2")
      ("fractions", po::value<std::string>()->default_value("none"), "extended: extra stops at these fractions of the way, e.g. 1/2,1/3");
}

void add_exploration_options(po::options_description& d, const std::string& time_limit_help) {
  d.add_options()
      ("quotient", po::value<std::string>(), "similarity|direct-similarity|translation (default: similarity; translation when --min-move > 0)")
      ("arithmetic", po::value<std::string>()->default_value("integer-first"),
       "integer-first (successors in 64/128-bit integers where they suffice, GMP rationals otherwise) | exact (the reference generator in GMP rationals for every state; same results, slower: for cross-checks)")
      ("max-states", po::value<std::size_t>()->default_value(2000000), "states stored at most")
      ("max-depth", po::value<std::size_t>(), "breadth-first depth explored at most")
      ("max-coord-bits", po::value<std::size_t>()->default_value(128), "drop successors with larger canonical coordinates")
      ("time-limit", po::value<double>()->default_value(0), time_limit_help.c_str())
      ("memory-limit", po::value<std::size_t>()->default_value(0), "resident MiB of the process (0: 90 % of the memory available at the start)");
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

std::string join_rationals(const std::vector<Rational>& v) {
  if (v.empty()) return "none";
  std::string s;
  for (const Rational& q : v) s += (s.empty() ? "" : ",") + format_rational(q);
  return s;
}

ProposalOptions proposal_options(const po::variables_map& vm) {
  ProposalOptions po;
  po.set = parse_proposal_set(vm["proposals"].as<std::string>());
  po.scales = parse_rational_list("scales", vm["scales"].as<std::string>());
  po.fractions = parse_rational_list("fractions", vm["fractions"].as<std::string>());
  for (const Rational& q : po.scales) if (q <= 0) throw InputError("--scales must be positive");
  for (const Rational& q : po.fractions) {
    if (q <= 0 || q >= 1) throw InputError("--fractions must lie strictly between 0 and 1, not " + format_rational(q));
  }
  return po;
}

Quotient choose_quotient(const po::variables_map& vm, const Model& model) {
  const bool delta = sgn(model.min_move) > 0;
  const Quotient q = vm.count("quotient") ? parse_quotient(vm["quotient"].as<std::string>())
                     : delta              ? Quotient::translation
                                          : Quotient::similarity;
  if (delta && q != Quotient::translation) {
    // A loop that shrinks in a scale quotient is no execution once moves must
    // cover delta; translations keep lengths, so min-move stays meaningful.
    throw InputError("--min-move > 0 needs --quotient translation (a quotient by scalings would let loops shrink)");
  }
  return q;
}

ExplorationLimits exploration_limits(const po::variables_map& vm) {
  ExplorationLimits lim;
  lim.max_states = vm["max-states"].as<std::size_t>();
  if (lim.max_states < 1 || lim.max_states > 4000000000ULL) throw InputError("--max-states must be between 1 and 4e9");
  if (vm.count("max-depth")) lim.max_depth = vm["max-depth"].as<std::size_t>();
  lim.max_coord_bits = vm["max-coord-bits"].as<std::size_t>();
  lim.time_limit = vm["time-limit"].as<double>();
  if (lim.time_limit < 0) throw InputError("--time-limit must be >= 0");
  // MiB are shifted into bytes: a larger value would wrap to a tiny limit.
  lim.memory_limit_mb = unsigned_option(vm, "memory-limit", 0, std::uint64_t{1} << 40);
  return lim;
}

void check_exact(const Setup& s) {
  // One view of the model, a robot that shares its location: its sensors
  // only, since an algorithm (a plug-in's, a Python rule) may read which
  // ones the view has.
  View probe;
  probe.dimension = s.model.dimension;
  if (s.model.weak_local()) probe.others_here = true;
  if (s.model.sees()) probe.occupied = std::vector<Point>{Point{}};
  bool exact = true;
  try {
    exact = s.algorithm->alternatives(probe, s.expansion).front().exact;
  } catch (const AlgorithmFailure&) {
    // A user's rule that cannot answer here fails again where the search
    // meets this view, which then reports what it explored before.
  }
  if (!exact) {
    throw InputError("algorithm '" + s.algorithm->spec().name + "' with these parameters is not exact (simulation only)");
  }
}

std::string algorithm_text(const Algorithm& a) {
  const AlgorithmSpec spec = a.spec();
  std::ostringstream alg;
  alg << spec.name;
  for (const auto& [k, v] : spec.params) alg << " " << k << "=" << v;
  return alg.str();
}

}  // namespace ascat::cli
