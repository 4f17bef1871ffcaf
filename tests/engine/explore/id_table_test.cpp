#include "engine/explore/id_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace {

using ascat::IdTable;
using ascat::IdTags;

// Keys with given hashes: key i is i, its hash hashes[i].  The low bits of
// some hashes are made equal on purpose, so that probes pass other keys.
struct Keys {
  std::vector<std::uint64_t> hashes;
  explicit Keys(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    for (std::size_t i = 0; i < n; ++i) hashes.push_back(i % 3 == 0 && i > 0 ? (rng() & ~0xffffULL) | (hashes[i - 1] & 0xffff) : rng());
  }
};

// Inserts keys 0 .. n-1 as a store does (id = insertion order, doubling at
// load 1/2) and counts the calls of eq.
struct Table {
  IdTable table;
  const Keys& keys;
  std::size_t eq_calls = 0;
  Table(IdTags tags, const Keys& k) : table(64, tags), keys(k) {}
  std::size_t probe(std::uint64_t key) {
    return table.probe(keys.hashes[key], [&](std::uint32_t id) {
      ++eq_calls;
      return id == key;
    });
  }
  bool insert(std::uint32_t key, std::uint32_t count) {
    const std::size_t slot = probe(key);
    if (table.at(slot) != IdTable::kEmpty) return false;
    table.set(slot, key, keys.hashes[key]);
    if (2 * (count + 1) > table.slots()) table.grow(count + 1, [&](std::uint32_t id) { return keys.hashes[id]; });
    return true;
  }
};

TEST(IdTable, TagsGiveTheSameIdsAndSpareTheComparesWithOtherKeys) {
  const Keys keys(40000, 7);
  Table plain(IdTags::none, keys), tagged(IdTags::from_hash, keys);
  for (std::uint32_t i = 0; i < 20000; ++i) {
    ASSERT_TRUE(plain.insert(i, i));
    ASSERT_TRUE(tagged.insert(i, i));
  }
  EXPECT_EQ(tagged.table.slots(), plain.table.slots());
  EXPECT_LT(tagged.table.id_mask(), IdTable::kEmpty);
  plain.eq_calls = tagged.eq_calls = 0;
  // Present keys: found, with exactly one compare each when tagged (the
  // key's own), more without.
  for (std::uint32_t i = 0; i < 20000; ++i) {
    EXPECT_EQ(tagged.table.at(tagged.probe(i)), i);
    EXPECT_EQ(plain.table.at(plain.probe(i)), i);
  }
  EXPECT_GT(plain.eq_calls, 20000u);
  EXPECT_LT(tagged.eq_calls, 20000u + 20000u / 16);
  // Absent keys: not found; tagged, nearly no compare at all.
  plain.eq_calls = tagged.eq_calls = 0;
  for (std::uint32_t i = 20000; i < 40000; ++i) {
    EXPECT_EQ(tagged.table.at(tagged.probe(i)), IdTable::kEmpty);
    EXPECT_EQ(plain.table.at(plain.probe(i)), IdTable::kEmpty);
  }
  EXPECT_GT(plain.eq_calls, 10000u);
  EXPECT_LT(tagged.eq_calls, plain.eq_calls / 16);
}

TEST(IdTable, ATaggedProbeFromASlotAndAnEraseSeeTheIdsWithoutTheirTags) {
  const Keys keys(3000, 11);
  Table t(IdTags::from_hash, keys);
  for (std::uint32_t i = 0; i < 3000; ++i) ASSERT_TRUE(t.insert(i, i));
  for (std::uint32_t i = 0; i < 3000; i += 5) {
    // From the home slot (a probe_at() given a hint of the same table
    // starts later, where this one passes).
    const std::size_t slot = t.table.probe_at(keys.hashes[i], [&](std::uint32_t other) { return other == i; },
                                              static_cast<std::size_t>(keys.hashes[i]));
    EXPECT_EQ(t.table.at(slot), i);
    EXPECT_EQ(slot, t.probe(i));
  }
  // Erasing the last ones leaves the table of the first ones.
  for (std::uint32_t i = 3000; i-- > 2000;) t.table.erase(i, [&](std::uint32_t id) { return keys.hashes[id]; });
  for (std::uint32_t i = 0; i < 3000; ++i) {
    EXPECT_EQ(t.table.at(t.probe(i)), i < 2000 ? i : IdTable::kEmpty) << i;
  }
  // And they go back in.
  for (std::uint32_t i = 2000; i < 3000; ++i) ASSERT_TRUE(t.insert(i, i));
  for (std::uint32_t i = 0; i < 3000; ++i) EXPECT_EQ(t.table.at(t.probe(i)), i);
}

TEST(IdTable, AnUntaggedTableTakesAnyIdButTheEmptyOne) {
  // The successor generator's memos store indexes into their key pools,
  // which exceed the number of entries: no bit of theirs is a tag.
  IdTable t(64);
  EXPECT_EQ(t.id_mask(), IdTable::kEmpty);
  const std::uint32_t big = 0xfffffff0u;
  const std::size_t slot = t.probe(12345, [](std::uint32_t) { return false; });
  t.set(slot, big, 12345);
  EXPECT_EQ(t.at(t.probe(12345, [&](std::uint32_t id) { return id == big; })), big);
}

}  // namespace
