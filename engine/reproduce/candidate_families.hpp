#pragma once
/// \file candidate_families.hpp
/// Generated families of candidate algorithms that satisfy the hypotheses of
/// an impossibility cell of Table 1: the impossibility theorems speak of
/// every algorithm, so `ascat reproduce` shows them against many
/// (docs/reproduction.md, "Candidate families").  A member is the option
/// list that selects it on the command line of `search` and `simulate`.

#include <cstddef>
#include <string>
#include <vector>

namespace ascat {

/// How many members to take from a family: every member, or an evenly
/// spread, deterministic subset of at most `limit` (always the first).
struct FamilySize {
  std::size_t limit = 0;  ///< 0: all
};

/// Blind robots: every `table` distribution with 2 or 3 outcomes over a grid
/// of destinations, with probabilities 1/2-1/2 and 1/3-2/3 (both orders) for
/// two outcomes, 1/3 each and 1/2-1/4-1/4 (each outcome taking the 1/2) for
/// three.  Grid on the line: x in {-1, 0, 1, 2} (`wide`: also -2 and 3);
/// in the plane: (0,0), (1,0), (0,1), (-1,0), (1,1) (`wide`: also (0,-1),
/// (2,1)).  Members in the order: outcome count, destination subset
/// (lexicographic in grid order), probability assignment.  Each member is
/// {"--algorithm", "table", "--outcomes", "p:x,y;..."}.  Cost: linear in
/// the family (34 members on the line, 70 in the plane, before `size`).
std::vector<std::vector<std::string>> blind_table_family(int dimension, bool wide, FamilySize size);

/// Vision without multiplicity detection: the `nearest` rules, "move a
/// fraction f of the way to (probability p) or away from (probability q)
/// the nearest robot, else stay", for f in {1/4, 1/3, 1/2, 2/3, 1} and
/// (p, q) in {(1/2, 1/2), (1/3, 1/3), (1/4, 3/4), (3/4, 1/4), (1, 0), (0, 1)},
/// and the same with a step of one unit of the robot's frame instead of the
/// fraction (f ignored, one member per (p, q)).  Each member is
/// {"--algorithm", "nearest", "--fraction", f, "--toward", p, "--away", q,
/// "--step", "fraction"|"unit"}.  Cost: linear in the family (36 members).
std::vector<std::vector<std::string>> nearest_family(FamilySize size);

/// The member as one readable word list: "table 1/2:-1,0;1/2:1,0",
/// "nearest fraction=1/3 toward=1/2 away=1/2 step=fraction".
std::string describe_member(const std::vector<std::string>& member);

}  // namespace ascat
