#pragma once
/// \file canonical_form.hpp
/// Exact canonical forms of configurations modulo a group of similarities
/// (docs/explorer.md, "States and the canonical form").  Robots stay labelled.

#include "geometry/configuration.hpp"
#include "geometry/similarity.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ascat {

/// Which maps identify two configurations.
enum class Quotient {
  similarity,         ///< translations, rotations, scalings and reflections (default)
  direct_similarity,  ///< the same without reflections
  translation,        ///< translations only
};
Quotient parse_quotient(const std::string& s);  ///< throws InputError
std::string to_string(Quotient q);

/// A canonical configuration and the map that produced it:
/// `map.apply` sends every point of the input onto the canonical one.
struct Canonical {
  Configuration configuration;
  Similarity map;
};

/// The default canonical form, fixed so that state counts and certificates
/// can be compared: list the points l0, d0, l1, d1, ...; x0 = l0; x1 = the
/// first point different from x0.  Without x1, translate x0 to the origin.
/// Otherwise take the direct and the mirrored similarity sending x0 to 0 and
/// x1 to 1 and keep the image that is lexicographically smaller as the
/// sequence lx0, ly0, dx0, dy0, lx1, ... (the direct one on ties).
/// `direct_similarity` keeps only the direct map, `translation` only
/// translates x0 to the origin.  Cost: O(n) exact operations.
Canonical canonical_form(const Configuration& c, Quotient q = Quotient::similarity);

/// A representative modulo the quotient's similarities AND the permutations
/// of the robots: `configuration` = the robots of `map(c)` reordered so that
/// robot k of `c` is at index `position[k]`.
struct SymmetricCanonical {
  Configuration configuration;
  Similarity map;
  std::vector<std::uint16_t> position;
};

/// The permutation-aware canonical form (docs/explorer.md, "Robot
/// symmetry"): the lexicographically smallest configuration (order lx0, ly0,
/// dx0, dy0, lx1, ...) among the candidates below; it depends only on the
/// class of `c` under the quotient and the robot permutations.  Candidates,
/// in this order: for each anchor robot a = 0, 1, ...; for each point p of
/// `c` different from l_a, first occurrences in the order l0, d0, l1, ...;
/// the direct and then (for `similarity`) the mirrored similarity sending
/// l_a to 0 and p to 1 (only the translation of l_a to 0 for `translation`
/// or when every point is l_a).  Each candidate lists robot a first, then
/// the others' images sorted lexicographically (equal images in label
/// order).  The first smallest candidate is kept, so `position` is a
/// deterministic function of `c` (robots with equal (l, d) give several
/// permutations of the same configuration; this picks one).
/// Cost: O(n^3 log n) exact operations.
SymmetricCanonical symmetric_canonical_form(const Configuration& c, Quotient q = Quotient::similarity);

/// The configuration whose robot k is robot position[k] of `c` (the inverse
/// relabelling of a SymmetricCanonical: relabel(s.configuration,
/// s.position) is image(c, s.map)).  Precondition: `position` is a
/// permutation of 0..c.size()-1.  Cost: O(n).
Configuration relabel(const Configuration& c, const std::vector<std::uint16_t>& position);

/// The image of every location and destination of `c` under `s`, robot by
/// robot (what a certificate's maps do to a configuration).  Cost: O(n).
Configuration image(const Configuration& c, const Similarity& s);

}  // namespace ascat
