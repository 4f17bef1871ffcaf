#pragma once
/// \file table1.hpp
/// The sixteen cells of the paper's Table 1 (possibility and impossibility
/// of ASYNC scattering): rows vision x weak local multiplicity, columns
/// line/plane x rigid/flexible, each with the paper's entry and the theorem
/// it cites (docs/reproduction.md).

#include <string>
#include <vector>

namespace ascat {

/// The paper's entry of a cell.
enum class PaperEntry {
  ok,    ///< "OK": an algorithm solves scattering there
  ko,    ///< "KO": no algorithm does
  open,  ///< "?": unresolved
};
std::string to_string(PaperEntry e);  ///< "OK" | "KO" | "?"

/// One cell: the hypotheses on the robots and the scheduler, and what the
/// paper says about them.
struct Table1Cell {
  bool vision = false;
  bool weak_local = false;  ///< weak local multiplicity detection
  int dimension = 1;        ///< 1: the line, 2: the plane
  bool flexible = false;    ///< flexible moves (else rigid)
  PaperEntry paper = PaperEntry::open;
  /// The theorem the table cites, as the typeset paper numbers it
  /// ("Theorem 3"); empty for an open cell.
  std::string theorem;

  /// A file-name-safe name: "vision-weak-local-line-rigid",
  /// "blind-none-plane-flexible".
  std::string id() const;
  /// The row as the table prints it: "vision, weak-local".
  std::string row() const;
  /// The column as the table prints it: "line rigid".
  std::string column() const;
  /// The model options of `search` and `simulate` that fix the cell's
  /// hypotheses: --dimension, --vision, --multiplicity, --moves.
  std::vector<std::string> model_options() const;
};

/// The sixteen cells, row by row (vision yes/multiplicity yes first, as the
/// paper prints them), each row's columns in the order line rigid, plane
/// rigid, line flexible, plane flexible.
const std::vector<Table1Cell>& table1_cells();

}  // namespace ascat
