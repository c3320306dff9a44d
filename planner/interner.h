// Stores each distinct value once and hands out small integer ids (Fast Downward's state
// registry idea): the search then compares, hashes and stores ids, never whole states or beliefs.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace cohabit::planner {

/// Interns rows of `T` (a state vector, an encoded belief, ...) into one flat array, indexed by an
/// open-addressing hash table of ids (no allocation per row, one probe sequence per lookup).
template <typename T>
class RowInterner {
 public:
  RowInterner() { table_.assign(kInitialSlots, kEmpty); }

  /// The id of `row`, adding it when new.
  std::int32_t intern(std::span<const T> row) {
    const std::uint64_t h = hash(row);
    const std::size_t i = probe(row, h);
    if (table_[i] != kEmpty) return id_of(table_[i]);
    const auto id = static_cast<std::int32_t>(offsets_.size());
    offsets_.push_back(static_cast<std::uint32_t>(data_.size()));
    sizes_.push_back(static_cast<std::uint32_t>(row.size()));
    hashes_.push_back(h);
    data_.insert(data_.end(), row.begin(), row.end());
    table_[i] = entry(id, h);
    if (offsets_.size() * 2 > table_.size()) grow();
    return id;
  }

  /// Hashes and compares rows at `positions` only: for rows known to agree everywhere else (the
  /// state slots no action writes, which every reachable state inherits from the one initial
  /// state). Call before the first intern(). Ids are handed out as before, so the results of a
  /// search are unchanged; only the work per lookup shrinks.
  void restrict_key(std::vector<std::uint32_t> positions) { key_ = std::move(positions); }

  [[nodiscard]] std::span<const T> get(std::int32_t id) const {
    return {data_.data() + offsets_[static_cast<std::size_t>(id)], sizes_[static_cast<std::size_t>(id)]};
  }
  [[nodiscard]] std::size_t size() const { return offsets_.size(); }
  [[nodiscard]] std::size_t bytes() const {
    return data_.capacity() * sizeof(T) + offsets_.capacity() * 4 + sizes_.capacity() * 4 + hashes_.capacity() * 8 +
           table_.capacity() * 8;
  }

 private:
  // A table entry is an id with the upper half of its row's hash beside it, so that a probe
  // passing other rows rejects them without fetching their hashes or rows from memory (the
  // situation table of a large search is far bigger than the cache).
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static std::uint64_t entry(std::int32_t id, std::uint64_t h) {
    return (h & 0xFFFFFFFF00000000ull) | static_cast<std::uint32_t>(id);
  }
  static std::int32_t id_of(std::uint64_t e) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(e)); }
  static constexpr std::size_t kInitialSlots = 64;

  static void mix(std::uint64_t& h, T v) {
    const std::uint64_t x = static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= x;
    h *= 0xff51afd7ed558ccdull;
  }
  std::uint64_t hash(std::span<const T> row) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull ^ row.size();
    if (key_.empty())
      for (const T& v : row) mix(h, v);
    else
      for (const std::uint32_t k : key_) mix(h, row[k]);
    h ^= h >> 32;
    return h;
  }
  /// The table slot holding `row`, or the empty slot where it would go.
  std::size_t probe(std::span<const T> row, std::uint64_t h) const {
    std::size_t i = static_cast<std::size_t>(h) & (table_.size() - 1);
    const std::uint64_t tag = h & 0xFFFFFFFF00000000ull;
    while (table_[i] != kEmpty) {
      const std::uint64_t e = table_[i];
      if ((e & 0xFFFFFFFF00000000ull) == tag && equal(get(id_of(e)), row)) return i;
      i = (i + 1) & (table_.size() - 1);
    }
    return i;
  }
  bool equal(std::span<const T> a, std::span<const T> b) const {
    if (a.size() != b.size()) return false;
    if (key_.empty()) return std::equal(a.begin(), a.end(), b.begin());
    for (const std::uint32_t k : key_)
      if (a[k] != b[k]) return false;
    return true;
  }
  void grow() {
    std::vector<std::uint64_t> bigger(table_.size() * 2, kEmpty);
    for (std::size_t id = 0; id < offsets_.size(); ++id) {
      std::size_t i = static_cast<std::size_t>(hashes_[id]) & (bigger.size() - 1);
      while (bigger[i] != kEmpty) i = (i + 1) & (bigger.size() - 1);
      bigger[i] = entry(static_cast<std::int32_t>(id), hashes_[id]);
    }
    table_.swap(bigger);
  }

  std::vector<T> data_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> sizes_;
  std::vector<std::uint64_t> hashes_;
  std::vector<std::uint64_t> table_;
  std::vector<std::uint32_t> key_;  // positions hashed and compared; empty: all
};

}  // namespace cohabit::planner
