#pragma once
/// \file reproduction_plan.hpp
/// What `ascat reproduce` runs: for every cell of Table 1, the evidence to
/// gather and the `ascat` commands that gather it; then the complexity
/// experiments.  A plan is data: the command layer runs its jobs (in
/// parallel, each an `ascat` process) and reproduction_report.hpp turns their
/// outputs into the table.  Every command is one a reader can run again.

#include "engine/reproduce/table1.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace ascat {

/// How hard to look: `quick` for the demo and the test suite (under a
/// minute on 2 cores), `standard` by default (minutes), `thorough` for a
/// night (larger bounds, families and run counts).
enum class Effort { quick, standard, thorough };
std::string to_string(Effort e);  ///< "quick" | "standard" | "thorough"

/// The bounds of an effort, as the plan uses them (printed in the report).
struct ReproductionBounds {
  std::vector<int> search_robots;     ///< robots of the searches of OK cells
  std::size_t max_states = 0;         ///< per search, beyond 2 robots
  std::size_t max_states_two = 0;     ///< per search of 2 robots (the game is often finite)
  std::vector<int> simulation_robots; ///< robots of the simulations of OK cells
  std::size_t runs = 0;               ///< per simulation
  std::size_t max_steps = 0;          ///< per simulated run of an OK cell
  std::size_t family_limit = 0;       ///< members per family (0: all)
  bool wide_grid = false;             ///< the blind families' wider destination grid
  std::size_t theorem_runs = 0;       ///< per theorem-scheduler simulation
  std::vector<std::size_t> horizons;  ///< steps of the theorem schedulers' runs
  std::size_t theorem_members = 0;    ///< family members each theorem scheduler plays against
  std::vector<int> complexity_robots; ///< n of the Algorithm 1 complexity runs
  std::vector<int> lower_bound_robots;///< n of the dissemination runs
};
ReproductionBounds reproduction_bounds(Effort e);

/// One `ascat` run.  Commands run in the output directory, so that the
/// paths they name are relative to it and the command a report prints is
/// the one to type there.
struct Job {
  std::string name;               ///< unique within its cell, file-name safe
  std::vector<std::string> args;  ///< the command line after `ascat`
  /// The certificate the command may write (relative path), to be re-checked
  /// by `ascat verify` in the same run; empty when it writes none.
  std::string witness;
  std::string algorithm;          ///< the algorithm it runs, in words (describe_member())
  /// Searches to run in turn when this one finds no counterexample, until
  /// one does (more robots: a candidate that two robots cannot defeat may
  /// fall to three, as in the first part of Theorem 9's proof).
  std::vector<Job> if_none;
};

/// The kinds of evidence a cell gathers (`kind` in table1.json).
enum class EvidenceKind {
  paper_algorithm,     ///< the paper's algorithm for the cell, searched: a certificate would refute the paper
  paper_simulation,    ///< the same algorithm, simulated under every simulation scheduler
  outside_hypotheses,  ///< the paper's algorithms run where their hypotheses fail: certificates expected
  family,              ///< generated candidates that satisfy the cell's hypotheses
  theorem_scheduler,   ///< the theorem's own scheduler against the paper's algorithms and the family
  open_search,         ///< the strongest searches against the candidates of an open cell
};
std::string to_string(EvidenceKind k);  ///< "search", "simulation", "outside-hypotheses", "family", "theorem-scheduler", "open-search"

struct EvidencePlan {
  EvidenceKind kind = EvidenceKind::paper_algorithm;
  std::string title;  ///< what it is, one line
  std::vector<Job> jobs;
};

struct CellPlan {
  Table1Cell cell;
  std::vector<EvidencePlan> evidence;
  std::vector<std::string> notes;  ///< what the plan could not run, and why
};

/// The complexity experiments (docs/reproduction.md, "Complexity").
struct ComplexityPlan {
  std::vector<Job> upper;  ///< Algorithm 1 simulated under each scheduler, for each n
  std::vector<Job> exact;  ///< `ascat analyze` of Algorithm 1 games small enough to finish
  std::vector<Job> lower;  ///< the dissemination schedule against Algorithm 2, for each n
};

struct ReproductionPlan {
  Effort effort = Effort::quick;
  ReproductionBounds bounds;
  std::vector<CellPlan> cells;  ///< in table1_cells() order
  ComplexityPlan complexity;
  /// The introduction's ASYNC example (dp09 from stacks of 2 and 3 creates
  /// a new multiplicity point): the path search of the new-multiplicity
  /// question, then the example's scheduler.
  std::vector<Job> introduction;
};

/// The plan of `effort`.  Deterministic: the same effort gives the same
/// commands (every simulation is seeded).  Cost: linear in its jobs.
ReproductionPlan plan_reproduction(Effort effort);

/// The command as a reader types it: "ascat search --algorithm table
/// --outcomes '1/2:0,0;1/2:1,0' ...", quoting for a POSIX shell.
std::string command_line(const std::vector<std::string>& args);

}  // namespace ascat
