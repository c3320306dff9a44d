// Two open-addressing tables for the space's hottest lookups, each one flat array probed
// linearly (std::unordered_map chases a pointer per bucket and allocates a node per entry, which
// profiling showed to be the largest single cost of an expansion).
//
//   IdIndex: ids of values the caller stores itself (situations): a lookup hashes the value and
//     compares candidates through a callback, so the value is never copied into the index.
//   FlatMap64: 64-bit keys to 32-bit values (the step memo's index).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace cohabit::planner {

/// A hash table of small integer ids whose values live in the caller's own array.
class IdIndex {
 public:
  IdIndex() : table_(kInitialSlots, kEmpty) {}

  /// The id whose value hashes to `h` and satisfies `equal(id)`; when there is none, records
  /// `fresh` (the caller then stores the value as id `fresh`) and returns it.
  template <typename Equal>
  std::int32_t find_or_add(std::uint64_t h, std::int32_t fresh, Equal&& equal) {
    const std::uint64_t tag = h & kTagMask;
    std::size_t i = slot_of(tag);
    while (table_[i] != kEmpty) {
      const std::uint64_t e = table_[i];
      if ((e & kTagMask) == tag && equal(id_of(e))) return id_of(e);
      i = (i + 1) & (table_.size() - 1);
    }
    table_[i] = tag | static_cast<std::uint32_t>(fresh);
    if (++count_ * 2 > table_.size()) grow();
    return fresh;
  }

  [[nodiscard]] std::size_t bytes() const { return table_.capacity() * sizeof(std::uint64_t); }

 private:
  // An entry is the upper half of the value's hash beside its id: a probe passing other values
  // rejects most of them without touching the caller's array. The slot comes from the same upper
  // half, so growing needs no stored hashes.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::uint64_t kTagMask = 0xFFFFFFFF00000000ull;
  static constexpr std::size_t kInitialSlots = 64;
  static std::int32_t id_of(std::uint64_t e) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(e)); }
  [[nodiscard]] std::size_t slot_of(std::uint64_t tag) const {
    return static_cast<std::size_t>(tag >> 32) & (table_.size() - 1);
  }
  void grow() {
    std::vector<std::uint64_t> old(table_.size() * 2, kEmpty);
    old.swap(table_);
    for (const std::uint64_t e : old) {
      if (e == kEmpty) continue;
      std::size_t i = slot_of(e & kTagMask);
      while (table_[i] != kEmpty) i = (i + 1) & (table_.size() - 1);
      table_[i] = e;
    }
  }

  std::vector<std::uint64_t> table_;
  std::size_t count_ = 0;
};

/// A map from 64-bit keys (never ~0) to 32-bit values, one flat array probed linearly.
class FlatMap64 {
 public:
  FlatMap64() : table_(kInitialSlots) {}

  /// The value of `key`, adding `fresh` for it when it has none; .second says whether it was added.
  std::pair<std::uint32_t, bool> try_emplace(std::uint64_t key, std::uint32_t fresh) {
    std::size_t i = slot_of(key);
    while (table_[i].key != kEmpty) {
      if (table_[i].key == key) return {table_[i].value, false};
      i = (i + 1) & (table_.size() - 1);
    }
    table_[i] = {key, fresh};
    if (++count_ * 2 > table_.size()) grow();
    return {fresh, true};
  }
  [[nodiscard]] std::size_t bytes() const { return table_.capacity() * sizeof(Entry); }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::size_t kInitialSlots = 64;
  struct Entry {
    std::uint64_t key = kEmpty;
    std::uint32_t value = 0;
  };
  [[nodiscard]] std::size_t slot_of(std::uint64_t key) const {
    std::uint64_t h = key * 0x9E3779B97F4A7C15ull;
    h ^= h >> 32;
    return static_cast<std::size_t>(h) & (table_.size() - 1);
  }
  void grow() {
    std::vector<Entry> old(table_.size() * 2);
    old.swap(table_);
    for (const Entry& e : old) {
      if (e.key == kEmpty) continue;
      std::size_t i = slot_of(e.key);
      while (table_[i].key != kEmpty) i = (i + 1) & (table_.size() - 1);
      table_[i] = e;
    }
  }

  std::vector<Entry> table_;
  std::size_t count_ = 0;
};

}  // namespace cohabit::planner
