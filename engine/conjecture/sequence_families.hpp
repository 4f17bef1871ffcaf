#pragma once
/// \file sequence_families.hpp
/// The u sequences a conjecture sweep runs on (docs/conjecture.md, "The
/// sweep"): a family file, a seeded random generator and the structured
/// family.  Every sequence is periodic, spelled as Algorithm 1's `--u`
/// option spells it (`alternating` or `periodic:x,y;x,y;...`).

#include "geometry/point.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ascat {

/// One sequence of a sweep and where it came from.
struct USequenceSpec {
  std::string spec;    ///< the `--u` spelling
  std::string source;  ///< "file:LINE", "structured:KIND" or "random"
};

/// The distinct values u(0), ..., u(r-1) of a periodic `--u` spelling, in
/// the order of their first occurrence (zero kept: it is a value the
/// algorithm can choose).  Throws InputError for a malformed or
/// non-periodic spelling (`circle`), naming it.
std::vector<Point> periodic_u_values(const std::string& spec);

/// The periodic spelling of `values` (`periodic:x,y;...`, certificate
/// spellings).  Precondition: `values` is not empty.
std::string periodic_u_spelling(const std::vector<Point>& values);

/// One spec per line of the file `path`; blank lines and lines starting
/// with `#` are skipped, and spaces around a spec are ignored.  Throws
/// InputError "--family 'PATH': line N: ..." for an unreadable file, an
/// empty family or a line that is not a periodic spec.  Cost: linear.
std::vector<USequenceSpec> read_u_family(const std::string& path);

/// `count` sequences of 2 to 5 distinct non-zero values whose coordinates
/// are n/d with |n| <= 4 and d in {1, 2, 3}, drawn from `seed` (the same
/// seed gives the same sequences on every machine).
std::vector<USequenceSpec> random_u_family(std::size_t count, std::uint64_t seed);

/// The structured family: the paper's example, collinear values (one
/// direction and opposite ones), right angles of several lengths, equal
/// lengths at several angles (rational points of circles), squares and
/// parts of squares (the regular polygons with rational vertices), sets
/// around the origin and sets in a half-plane, each labelled by its kind.
/// Deterministic; a few hundred sequences.
std::vector<USequenceSpec> structured_u_family();

}  // namespace ascat
