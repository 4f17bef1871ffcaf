#pragma once
/// \file id_table.hpp
/// One open-addressing hash table of 32-bit ids for every lookup of the
/// explorer: the state store, and the per-state memos of the successor
/// generator (equal patches, equal actions).  The table holds ids (and, for
/// the store, high bits of each key's hash in the bits an id does not need:
/// IdTags); the keys live in the caller's arena or pool, and the caller's
/// hash and equality say what an id stands for.  Linear probing over a
/// power-of-two number of slots; the caller keeps the load at most 1/2
/// (grow()).

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ascat {

/// Whether a table keeps bits of each key's hash beside its id.
enum class IdTags {
  none,       ///< the ids are any 32-bit values but kEmpty
  from_hash,  ///< the caller's ids are below slots()/2 + 1, as a count of entries at load 1/2 is
};

class IdTable {
public:
  static constexpr std::uint32_t kEmpty = ~0u;

  /// `slots` must be a power of two.  With IdTags::from_hash, a slot keeps
  /// the bits of its 32-bit word that the id does not need (above
  /// log2(slots)) for the high bits of the key's hash: a probe compares
  /// those first and calls `eq` only for the slots whose bits agree, so
  /// that most of the other keys are never read.  The ids must then stay
  /// below slots()/2 + 1 (true of a store that numbers its entries in
  /// order and keeps the load at most 1/2).
  explicit IdTable(std::size_t slots = 64, IdTags tags = IdTags::none) : tags_(tags), slots_(slots, kEmpty) {
    assert((slots & (slots - 1)) == 0);
    set_id_mask();
  }

  /// Empties the table, with room for `ids` ids at load 1/2 and at least
  /// `min_slots` slots.  Keeps the memory it has when that suffices.
  void reset(std::size_t ids, std::size_t min_slots = 64) {
    std::size_t n = min_slots;
    while (n < 2 * ids) n *= 2;
    slots_.assign(n, kEmpty);
    set_id_mask();
  }

  /// The slot at which the probe for `hash` ends: the slot of the first id
  /// for which `eq(id)` holds, or the empty slot that shows there is none.
  /// `Eq`: bool(std::uint32_t id).  Cost: O(probe length) calls of `eq`
  /// (with tags, about one per 2^(32 - log2(slots)) other keys passed).
  template <class Eq>
  std::size_t probe(std::uint64_t hash, Eq eq) const {
    return probe_at(hash, eq, hash & (slots_.size() - 1));
  }
  /// probe() from `slot` on rather than from the home slot of `hash`: for a
  /// key whose probe is known to have passed the slots before `slot`
  /// without meeting it (ids are never moved while none is erased and the
  /// table does not grow).
  template <class Eq>
  std::size_t probe_at(std::uint64_t hash, Eq eq, std::size_t slot) const {
    const std::size_t mask = slots_.size() - 1;
    const std::uint32_t tag = tag_of(hash, id_mask_);
    for (std::size_t i = slot & mask;; i = (i + 1) & mask) {
      const std::uint32_t e = slots_[i];
      if (e == kEmpty || (((e ^ tag) & ~id_mask_) == 0 && eq(e & id_mask_))) return i;
    }
  }

  /// The bits of a slot that hold its id (all of them without tags).
  std::uint32_t id_mask() const { return id_mask_; }

  /// Asks the processor to bring the slot of `hash` into the cache (a probe
  /// soon after then does not wait for memory).  Cost: O(1), no effect on
  /// the contents.
  void prefetch(std::uint64_t hash) const { __builtin_prefetch(&slots_[hash & (slots_.size() - 1)]); }
  /// The same for a slot about to be written: the line is asked for in the
  /// state a write needs (the explorer's commit of a parallel batch stores
  /// a state where the probe of the hint it was given ends).
  void prefetch_slot(std::size_t slot) const { __builtin_prefetch(&slots_[slot & (slots_.size() - 1)], 1); }

  /// The id at `slot` (kEmpty when empty).
  std::uint32_t at(std::size_t slot) const {
    const std::uint32_t e = slots_[slot];
    return e == kEmpty ? kEmpty : e & id_mask_;
  }
  /// Puts `id`, of a key of hash `hash`, into the empty slot that probe()
  /// returned.
  void set(std::size_t slot, std::uint32_t id, std::uint64_t hash) {
    assert(slots_[slot] == kEmpty && (id & ~id_mask_) == 0 && id != id_mask_);
    slots_[slot] = id | tag_of(hash, id_mask_);
  }

  /// Doubles the table (or makes it `slots` slots, a larger power of two)
  /// and re-inserts the ids 0 .. count-1; `hash_of(id)` gives an id's
  /// hash.  Builds the new table beside the old one: when its allocation
  /// throws, the table is as it was.  Cost: O(count + slots).
  template <class HashOf>
  void grow(std::uint32_t count, HashOf hash_of, std::size_t slots = 0) {
    assert(slots == 0 || (slots > slots_.size() && (slots & (slots - 1)) == 0));
    std::vector<std::uint32_t> grown(slots != 0 ? slots : 2 * slots_.size(), kEmpty);
    slots_.swap(grown);
    set_id_mask();
    const std::size_t mask = slots_.size() - 1;
    for (std::uint32_t id = 0; id < count; ++id) {
      const std::uint64_t hash = hash_of(id);
      std::size_t i = hash & mask;
      while (slots_[i] != kEmpty) i = (i + 1) & mask;
      slots_[i] = id | tag_of(hash, id_mask_);
    }
  }

  /// Removes `id` by backward-shift deletion: the table is then exactly
  /// what it would be had `id` never been inserted (with the same later
  /// insertions undone first).  Precondition: `id` is in the table.
  /// Cost: O(cluster length) calls of `hash_of`.
  template <class HashOf>
  void erase(std::uint32_t id, HashOf hash_of) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = hash_of(id) & mask;
    while (at(i) != id) i = (i + 1) & mask;
    for (std::size_t j = i;;) {
      slots_[i] = kEmpty;
      std::size_t k;
      do {
        j = (j + 1) & mask;
        if (slots_[j] == kEmpty) return;
        k = hash_of(at(j)) & mask;
        // The entry at j may fill the hole at i unless its home k lies
        // cyclically in ]i, j].
      } while (i <= j ? (i < k && k <= j) : (i < k || k <= j));
      slots_[i] = slots_[j];
      i = j;
    }
  }

  std::size_t slots() const { return slots_.size(); }
  /// Bytes held, for reports and memory predictions.
  std::size_t bytes() const { return slots_.capacity() * sizeof(std::uint32_t); }
  /// Frees the memory (a state that a limit stopped may have grown it).
  void release() {
    std::vector<std::uint32_t>{kEmpty}.swap(slots_);
    set_id_mask();
  }

private:
  /// The hash's bits kept beside an id: the high ones, which the slot
  /// index (the low ones) does not use.
  static std::uint32_t tag_of(std::uint64_t hash, std::uint32_t id_mask) {
    return static_cast<std::uint32_t>(hash >> 32) & ~id_mask;
  }
  void set_id_mask() {
    // ids up to slots/2 need log2(slots) bits; the id_mask itself (all ones
    // there) is never an id, so no slot word equals kEmpty.
    id_mask_ = tags_ == IdTags::none || slots_.size() > (std::size_t{1} << 31) ? kEmpty
                                                                               : static_cast<std::uint32_t>(slots_.size() - 1);
  }
  IdTags tags_ = IdTags::none;
  std::uint32_t id_mask_ = kEmpty;
  std::vector<std::uint32_t> slots_;
};

}  // namespace ascat
