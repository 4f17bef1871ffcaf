#pragma once
/// \file state_store.hpp
/// The state store of the explorer: canonical configurations kept as compact
/// exact byte strings in one arena, with ids handed out in insertion order
/// (Storm's split: the store knows nothing of the model).

#include "engine/analysis/game_graph.hpp"
#include "engine/explore/id_table.hpp"
#include "geometry/canonical_form.hpp"
#include "geometry/configuration.hpp"
#include "geometry/integer_configuration.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ascat {

class CheckpointWriter;
class CheckpointReader;

/// Appends the exact encoding of `c` to `out`: the common denominator D of
/// all coordinates, then the integers D*x of dx0, dy0, lx1, ly1, ... (l0 is
/// the origin in every canonical form and is skipped), each as a zigzag
/// varint, or a length-prefixed magnitude when it does not fit in 62 bits.  Precondition: c[0].l is the origin.  Cost: O(n) gcd/lcm.
void encode_configuration(const Configuration& c, std::string& out);

/// The encoding of canonical_form(c, q).configuration, byte for byte, and
/// its coordinate_bits(), computed in GMP rationals only: the reference that
/// the integer encoder below is tested against.  Appends to `out`.
/// Cost: O(n) rational operations.
std::size_t encode_canonical(const Configuration& c, Quotient q, std::string& out);

enum class IntegerEncoding {
  within,     ///< appended; coordinate_bits() <= max_bits
  too_large,  ///< coordinate_bits() > max_bits; nothing appended
  overflow,   ///< a value left the 64/128-bit ranges; nothing appended (use the exact path)
};

/// The same encoding as encode_canonical(to_configuration(c), q, out), when
/// it can be computed in 64/128-bit integers and its coordinate bits are at
/// most `max_bits`.  No allocation beyond `out`'s growth.  Precondition:
/// c.points.size() <= 64 (more gives `overflow`).  Cost: O(n) gcds.
IntegerEncoding encode_canonical(const IntegerConfiguration& c, Quotient q, std::size_t max_bits, std::string& out);

/// Whether the states are also taken modulo permutations of the robots
/// (docs/explorer.md, "Robot symmetry").  Sound only for questions that
/// never name robots: the search decides where it applies.
enum class RobotSymmetry {
  none,    ///< labelled robots: the canonical form of geometry/canonical_form.hpp
  robots,  ///< the permutation-aware form symmetric_canonical_form()
};
RobotSymmetry parse_robot_symmetry(const std::string& s);  ///< "none" | "robots"; throws InputError
std::string to_string(RobotSymmetry s);

/// encode_canonical(c, q, out) for `none`; for `robots` the encoding of
/// symmetric_canonical_form(c, q).configuration, in GMP rationals only (the
/// reference).  `position[k]` receives the index of robot k in the encoded
/// state (the identity for `none`).  Returns coordinate_bits() of it.
/// Cost: O(n) rational operations (`none`), O(n^3 log n) (`robots`).
std::size_t encode_canonical(const Configuration& c, Quotient q, RobotSymmetry sym, std::string& out,
                             std::vector<std::uint16_t>& position);

/// The same bytes and permutation as the reference above, in 64/128-bit
/// integers (with 256-bit comparisons), as encode_canonical(c, q, max_bits,
/// out) does for `none`.  Precondition: c.points.size() <= 64.
/// Cost: O(n^3) integer operations (`robots`), no allocation beyond `out`
/// and `position`.
IntegerEncoding encode_canonical(const IntegerConfiguration& c, Quotient q, RobotSymmetry sym, std::size_t max_bits,
                                 std::string& out, std::vector<std::uint16_t>& position);

/// Inverse of encode_configuration for `n` robots as integers over the
/// stored denominator, into `out` (whose buffer is reused); false when a
/// value is stored in the large form.
bool decode_integer_configuration(std::string_view bytes, std::size_t n, IntegerConfiguration& out);

/// Inverse of encode_configuration for `n` robots.
Configuration decode_configuration(std::string_view bytes, std::size_t n);

/// Whether two robots of the stored encoding `bytes` (`n` robots) share a
/// location, read from the integers when the encoding has them (it nearly
/// always has) and from GMP rationals otherwise; `scratch` is reused.
bool encoded_collision(std::string_view bytes, std::size_t n, IntegerConfiguration& scratch);

/// Largest bit length of a numerator or denominator among the coordinates.
std::size_t coordinate_bits(const Configuration& c);

class StateStore {
public:
  StateStore();
  /// The id of `encoding`, inserted (with the next id) when new; `second` is
  /// true when it was inserted.  Amortised O(length).
  std::pair<StateId, bool> insert(std::string_view encoding);
  /// The id of `encoding` when stored.
  std::optional<StateId> find(std::string_view encoding) const;
  /// Brings the hash slot of `encoding` into the cache, for an insert() or
  /// find() of it soon after (the explorer's commit of a parallel batch).
  void prefetch(std::string_view encoding) const;
  std::string_view encoding(StateId id) const {
    return {reinterpret_cast<const char*>(arena_.data()) + offsets_[id], offsets_[id + 1] - offsets_[id]};
  }
  std::size_t size() const { return offsets_.size() - 1; }
  /// Bytes held by the store (arena, offsets, hash table), for reports.
  std::size_t memory_bytes() const;

  /// Bytes that insert() of an encoding of `length` bytes would allocate
  /// (the doublings of the arena, the offsets, the hash table), 0 when it
  /// allocates nothing; for memory limits checked before the allocation.
  /// Cost: O(1).
  std::size_t insert_growth(std::size_t length) const;
  /// Removes the states with ids >= n (the last ones inserted), as if they
  /// had never been inserted; allocates nothing.  Precondition: n >= 1 and
  /// n <= size().  Cost: O(removed states) probes.
  void truncate(std::size_t n);
  /// Writes the arena and the offsets (the hash table is rebuilt by load()).
  void save(CheckpointWriter& out) const;
  /// Replaces the store by what save() wrote; false when that is not a
  /// store (offsets out of order, an encoding stored twice).  Cost: O(size).
  bool load(CheckpointReader& in);

private:
  std::uint64_t hash_of(StateId id) const;
  std::vector<std::uint8_t> arena_;
  std::vector<std::uint64_t> offsets_;
  IdTable slots_;  ///< the ids, hashed by their encodings
};

}  // namespace ascat
