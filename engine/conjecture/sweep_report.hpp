#pragma once
/// \file sweep_report.hpp
/// The outputs of a conjecture sweep, built from its definition and the
/// records of its sequences (sweep_item_json() plus "id" and "source"):
/// the files of the disagreements, `results.jsonl`, `results.csv` and
/// `summary.md` (docs/conjecture.md, "Outputs").  Pure functions of their
/// inputs: the same records give byte-identical outputs, whatever the
/// number of jobs or ranks that computed them.

#include "engine/conjecture/sweep_journal.hpp"

#include <map>
#include <string>
#include <vector>

namespace ascat {

/// One output file, relative to the sweep's directory.
struct SweepFile {
  std::string name;
  std::string text;
};

/// The saved evidence of the disagreements (classes trap-set-only and
/// counterexample-only): `disagreements/NNNNNN/trap-set.json`, with a trap
/// set its `trap-start.json`, and with a counterexample
/// `disagreements/NNNNNN/certificate.json`.
std::vector<SweepFile> disagreement_files(const std::map<std::size_t, Json>& records);

/// What `ascat verify` said of each saved certificate, by sequence id.
using SavedChecks = std::map<std::size_t, std::string>;

/// `results.jsonl`, `results.csv` and `summary.md`.  `records` may hold
/// fewer sequences than `d` (an interrupted sweep): the reports then say
/// so on their first line.  Cost: linear in the records.
std::vector<SweepFile> sweep_reports(const SweepDefinition& d, const std::map<std::size_t, Json>& records,
                                     const SavedChecks& checks);

}  // namespace ascat
