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
  StateStore(const StateStore& o);
  StateStore(StateStore&& o) noexcept;
  StateStore& operator=(StateStore o) noexcept;
  ~StateStore() = default;
  /// An encoding with its hash: several lookups of one encoding, in one
  /// store or in several, hash it once.  Cost of the constructor: O(length).
  struct Key {
    explicit Key(std::string_view encoding);
    std::string_view bytes;
    std::uint64_t hash;
  };
  /// Where a lookup that found nothing ended, for an insert() of the same
  /// encoding later: that insert then probes on from there instead of
  /// comparing again with every state before it.  Valid while the table
  /// neither grows nor loses a state.
  struct Hint {
    std::uint64_t slot = 0;
    std::uint64_t generation = ~std::uint64_t{0};  ///< of the table it was taken in
    /// The encoding's hash, when a lookup left the hint: an insert from a
    /// stale hint starts from it instead of hashing again.
    std::uint64_t hash = 0;
    bool hashed = false;
    /// A hint that carries only the hash of `key`: an insert from it probes
    /// from the home slot, without hashing again.
    static Hint of(const Key& key) {
      Hint h;
      h.hash = key.hash;
      h.hashed = true;
      return h;
    }
  };
  /// The id of `encoding`, inserted (with the next id) when new; `second` is
  /// true when it was inserted.  Amortised O(length).
  std::pair<StateId, bool> insert(std::string_view encoding) { return insert(Key(encoding)); }
  std::pair<StateId, bool> insert(const Key& key);
  /// The id of `encoding` when stored.  When nothing is found, `hint` (if
  /// given) says where the probe ended.
  std::optional<StateId> find(std::string_view encoding) const { return find(Key(encoding)); }
  std::optional<StateId> find(const Key& key, Hint* hint = nullptr) const;
  /// insert() of an encoding that a find() with `hint` did not find:
  /// the same result, with the compares of the part of the probe that the
  /// hint covers skipped (all of them, when no state was stored in between
  /// at the end of that probe).  A stale hint is ignored.
  std::pair<StateId, bool> insert(std::string_view encoding, const Hint& hint);
  /// prefetch() for an insert() with `hint`.
  void prefetch(std::string_view encoding, const Hint& hint) const;
  /// Removes every state and keeps the memory (the workers' stores of new
  /// encodings, reused from batch to batch).
  void clear();
  /// Makes room for `states` more states of `bytes` bytes in all: until
  /// they are inserted, insert() neither moves the arena nor the offsets
  /// nor grows the hash table.  Throws std::bad_alloc when the memory is
  /// refused.  Cost: O(size()) when the table grows.
  void reserve(std::size_t states, std::size_t bytes);
  /// Whether `states` more states would make the hash table grow.
  bool table_grows(std::size_t states) const;
  /// Grows the hash table now for `states` more states, so that their
  /// inserts do not; the arena and the offsets do not move, so that
  /// encoding_shared() may run meanwhile on other threads.  Throws
  /// std::bad_alloc, the store unchanged, when the memory is refused.
  /// Cost: O(size()) when the table grows (every state rehashed).
  void reserve_table(std::size_t states);
  /// Gives the arena and the offsets room for `states` more states of
  /// `bytes` bytes in all (the table untouched), at least doubling what
  /// they have; for a caller that knows how far the store will grow, and
  /// before the lookups of a batch.  The part not written is address space
  /// only.  False when the memory is refused (the store is then as good as
  /// before, perhaps with more capacity).
  bool reserve_space(std::size_t states, std::size_t bytes);
  /// Whether the arena and the offsets have room for `states` more states
  /// of `bytes` bytes without growing.
  bool has_space(std::size_t states, std::size_t bytes) const {
    return arena_.size() + bytes <= arena_.capacity() && offsets_.size() + states <= offsets_.capacity();
  }
  /// The bytes that reserve(states, bytes) would allocate.  Cost: O(1).
  std::size_t reserve_growth(std::size_t states, std::size_t bytes) const;
  /// The bytes of all encodings stored.
  std::size_t encoding_bytes() const { return arena_.size(); }
  /// Brings the hash slot of `encoding` into the cache, for an insert() or
  /// find() of it soon after (the explorer's commit of a parallel batch).
  void prefetch(std::string_view encoding) const;
  std::string_view encoding(StateId id) const {
    return {reinterpret_cast<const char*>(arena_.data()) + offsets_[id], offsets_[id + 1] - offsets_[id]};
  }
  /// encoding() for a thread other than the one inserting, while it
  /// inserts within a reserve_space(), for a state stored before that
  /// thread was started (or otherwise synchronised with the inserts).
  /// Reads through a view that insert() writes only when the arena or the
  /// offsets move, which they do not then.
  std::string_view encoding_shared(StateId id) const {
    const std::uint64_t* offsets = view_.offsets;
    return {reinterpret_cast<const char*>(view_.arena) + offsets[id], offsets[id + 1] - offsets[id]};
  }
  std::size_t size() const { return offsets_.size() - 1; }
  /// Bytes held by the store, for reports: the arena and the offsets
  /// written (their reserved rest is address space only) and the table.
  std::size_t memory_bytes() const;
  /// Bytes allocated: the capacities of the arena, the offsets and the
  /// table (what insert_growth() predicts the changes of).
  std::size_t capacity_bytes() const;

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
  /// The table size that keeps `states` states at load at most 1/2.
  std::size_t slots_for(std::size_t states) const;
  /// Where the probe for a key of hash `hash` starts: the hint's slot when it is current.
  std::size_t start_slot(std::uint64_t hash, const Hint& hint) const;
  std::pair<StateId, bool> insert_at(std::string_view e, std::size_t slot, std::uint64_t hash);
  /// Brings view_ up to date; writes it only where it changed.
  void sync_view();
  void swap(StateStore& o) noexcept;
  std::vector<std::uint8_t> arena_;
  /// Incremented whenever a state may move or vanish in the table (it
  /// grows, states are removed): a Hint of another generation is stale.
  std::uint64_t generation_ = 0;
  std::vector<std::uint64_t> offsets_;
  IdTable slots_{64, IdTags::from_hash};  ///< the ids, hashed by their encodings, with bits of the hash
  /// What encoding_shared() reads, on a cache line of its own.  The
  /// headers of the vectors above share lines with the ends that every
  /// insert() writes, so a reader on another core that read the data
  /// pointers there missed its cache at each state while the owner
  /// inserted (docs/performance.md, "Parallel search").  The pointers
  /// change only when a buffer moves, which never happens within a
  /// reserve_space().
  struct alignas(64) ReaderView {
    const std::uint8_t* arena = nullptr;
    const std::uint64_t* offsets = nullptr;
  };
  ReaderView view_;
};

}  // namespace ascat
