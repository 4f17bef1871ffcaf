#pragma once
/// \file sweep_item.hpp
/// One sequence of a conjecture sweep (docs/conjecture.md, "The sweep"):
/// the complete trap-set search, then the game search of Algorithm 1 with
/// that `u` (rigid moves, the plane, every robot starting together) for
/// n = 2, 3, ... robots until one finds a counterexample or n reaches the
/// bound; when none did and a trap set of K points was found, one more
/// search from the trap start (K + 1 robots on the set, two on its first
/// point); each certificate re-checked, and the class of the sequence.

#include "engine/conjecture/trap_set.hpp"
#include "engine/io/json_io.hpp"
#include "engine/search/search.hpp"
#include "schedulers/proposals.hpp"

#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace ascat {

/// The bounds of one sequence's searches.
struct SweepBounds {
  int robots = 4;                  ///< the game searches run n = 2 .. robots
  std::size_t max_states = 50000;   ///< states of each game search
  std::size_t max_size = 6;         ///< trap sets searched up to this size
  /// The scheduler's proposals in the game searches.  Basic by default: a
  /// subset of the extended ones, so every counterexample is one under
  /// both, and with fewer actions per state the state bound reaches
  /// deeper (docs/conjecture.md, "Which proposals").
  ProposalSet proposals = ProposalSet::basic;
};

/// How a sequence's two answers compare with the conjecture.
enum class SweepClass {
  both,                 ///< a trap set and a counterexample (agree)
  neither,              ///< neither was found (agree, within the bounds)
  trap_set_only,        ///< a trap set, but no counterexample within the bounds
  counterexample_only,  ///< a counterexample, but no trap set of at most max_size points
};
std::string to_string(SweepClass c);   ///< "both" | "neither" | "trap-set-only" | "counterexample-only"
SweepClass parse_sweep_class(const std::string& s);  ///< throws InputError

/// Where a game search of the sweep starts.
enum class SweepStart {
  together,  ///< every robot at one point (`--start together`)
  trap_set,  ///< one robot on each point of the trap set found, a second on its first point
};

/// One game search of the sweep.
struct SweepSearch {
  SweepStart start = SweepStart::together;
  int robots = 0;
  Verdict verdict = Verdict::none_incomplete;
  std::size_t states = 0;
  bool complete = false;
};

struct SweepItemResult {
  std::string spec;
  TrapSetResult trap;
  std::string trap_check;  ///< check_trap_set() of the set found: empty when it holds
  std::vector<SweepSearch> searches;
  std::optional<int> smallest_failing;  ///< robots of the first counterexample
  std::optional<Json> certificate;      ///< that counterexample's certificate
  std::string certificate_check;        ///< "VALID" or "INVALID: reason"
  SweepClass sweep_class = SweepClass::neither;
  bool interrupted = false;  ///< Ctrl-C stopped it: the result is not a sweep's record
};

/// The command that repeats one game search of the sweep (from the trap
/// start: `--start trap-start.json`, the file of trap_start_json()).
std::string sweep_search_command(const std::string& spec, const SweepSearch& s, const SweepBounds& bounds);

/// The trap start of a trap set: one idle robot on each point, in the
/// set's order, and a second one on the first point (which makes the
/// first compute a collision's).  Precondition: `points` is not empty.
Configuration trap_start(const std::vector<Point>& points);
/// The trap start as a `--start` file (an array of robots).
Json trap_start_json(const std::vector<Point>& points);

/// Runs one sequence.  Precondition: `spec` is periodic
/// (periodic_u_values() accepts it).  With `interrupt` set, stops within
/// about a second and returns with `interrupted`.  Throws std::logic_error
/// for an internal failure (a certificate that the checker refuses is
/// recorded, not thrown).  Cost: the trap-set search plus up to
/// robots - 1 searches of at most max_states states each.
SweepItemResult run_sweep_item(const std::string& spec, const SweepBounds& bounds,
                               const std::atomic<bool>* interrupt = nullptr);

/// The record of a sequence: what `ascat conjecture --u SPEC --json`
/// prints and what a sweep keeps per sequence, without times (so that
/// records are byte-identical across runs).  The certificate is included
/// only with `with_certificate`.
Json sweep_item_json(const SweepItemResult& r, const SweepBounds& bounds, bool with_certificate);

}  // namespace ascat
