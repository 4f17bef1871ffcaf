#pragma once
/// \file conjecture_sweep.hpp
/// What the two ways of running a sweep share (`ascat conjecture`): on one
/// machine with child processes (cli/conjecture_command.cpp) and across
/// machines with MPI ranks (cli/conjecture_mpi.cpp).  Both journal every
/// finished sequence, show the same progress line and end with
/// finish_sweep(), so their outputs are the same.

#include "engine/conjecture/sweep_journal.hpp"

#include <array>
#include <chrono>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ascat::cli {

/// The records of a sweep's finished sequences, by id.
using SweepRecords = std::map<std::size_t, Json>;

/// The record a sweep keeps of a sequence's result: the result's record
/// with its id and source; the certificate only for a disagreement.
Json sweep_record(std::size_t id, const USequenceSpec& s, Json result);

/// Starts the sweep `fresh` in the journal's directory, or (none: --resume)
/// reads back the sweep there and its finished records into `done`.
/// Throws InputError as SweepJournal does.
SweepDefinition open_sweep(const SweepJournal& journal, const std::optional<SweepDefinition>& fresh, SweepRecords& done);

/// The ids of the sequences of `d` without a record in `done`, in order.
std::vector<std::size_t> pending_sequences(const SweepDefinition& d, const SweepRecords& done);

/// The progress line on stderr: done/total, rate, time left, classes.
class SweepProgress {
public:
  SweepProgress(const SweepDefinition& d, const SweepRecords& done_before, bool quiet);
  /// Counts a record that has just been finished.
  void add(const Json& record);
  /// Prints the line when a second has passed since the last one, or when
  /// `force`.  `running`: sequences being computed.
  void show(std::size_t running, bool force = false);

private:
  std::size_t total_, before_, done_ = 0;
  std::array<std::size_t, 4> classes_{};
  std::chrono::steady_clock::time_point start_;
  double last_ = -1;
  bool quiet_;
};

/// Writes the disagreements' files (each certificate read back and
/// re-checked as `ascat verify` does), then `results.jsonl`, `results.csv`
/// and `summary.md`, each atomically; prints what it wrote and the counts
/// per class on stdout.  A sweep with fewer records than sequences
/// (`interrupted`) is written as partial and returns kExitInterrupted;
/// otherwise returns 0.  Throws InputError for a write that fails.
int finish_sweep(const SweepJournal& journal, const SweepDefinition& d, const SweepRecords& records, bool interrupted);

/// Whether this process is one rank of an `mpirun` of several (Open MPI's
/// environment says so).
bool launched_by_mpirun();

/// The sweep under mpirun.  Rank 0 starts the journal (`fresh`: a new
/// sweep) or reads it back (none: --resume) and tells the others which
/// sequences are left; they are shared among the ranks (rank r takes every
/// P-th one); every rank journals its records and sends them to rank 0,
/// which calls finish_sweep().  An input error of rank 0 is every rank's.
/// Returns the exit status.  Throws InputError when this ascat was built
/// without MPI.
int run_sweep_mpi(const SweepJournal& journal, const std::optional<SweepDefinition>& fresh, bool quiet);

}  // namespace ascat::cli
