#pragma once
/// \file game_options.hpp
/// The options that define an explored game, shared by `ascat search` and
/// `ascat analyze`: the start, the scheduler's proposals, the quotient, the
/// arithmetic and the exploration limits; and the Ctrl-C handling of a
/// command that explores.

#include "cli/common_options.hpp"
#include "engine/explore/explorer.hpp"

#include <atomic>
#include <string>
#include <vector>

namespace ascat::cli {

/// --start, --seed.
void add_start_options(po::options_description& d);
/// --proposals, --scales, --fractions.
void add_proposal_options(po::options_description& d);
/// --quotient, --arithmetic, --max-states, --max-depth, --max-coord-bits,
/// --time-limit (with this help), --memory-limit.
void add_exploration_options(po::options_description& d, const std::string& time_limit_help);

/// The comma-separated rationals of option `opt` ("none" or empty: none);
/// throws InputError naming the option.
std::vector<Rational> parse_rational_list(const std::string& opt, const std::string& text);
/// "none", or the rationals joined by commas.
std::string join_rationals(const std::vector<Rational>& v);

/// --proposals, --scales, --fractions; throws InputError naming the option.
ProposalOptions proposal_options(const po::variables_map& vm);
/// --quotient, defaulting to translation when --min-move > 0 (which needs it).
Quotient choose_quotient(const po::variables_map& vm, const Model& model);
/// The limits; throws InputError naming the option.
ExplorationLimits exploration_limits(const po::variables_map& vm);
/// Throws InputError when the algorithm with these parameters is not exact
/// (simulation only): the explorer needs exact distributions.
void check_exact(const Setup& s);
/// "name k=v ...": the algorithm and its parameters.
std::string algorithm_text(const Algorithm& a);

/// While it lives, Ctrl-C sets flag() instead of ending the process.
/// The flag is cleared when a scope starts and keeps its value after it
/// ends, so that the caller can read it then.
class SigintScope {
public:
  SigintScope();
  ~SigintScope();
  SigintScope(const SigintScope&) = delete;
  SigintScope& operator=(const SigintScope&) = delete;
  static const std::atomic<bool>* flag();
  /// Sets flag() as Ctrl-C would: for a run that must stop by itself (a
  /// sweep whose record cannot be written), with the same clean stop.
  static void request_stop();

private:
  void (*previous_)(int);
};

}  // namespace ascat::cli
