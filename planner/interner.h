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
    if (table_[i] != kEmpty) return table_[i];
    const auto id = static_cast<std::int32_t>(offsets_.size());
    offsets_.push_back(static_cast<std::uint32_t>(data_.size()));
    sizes_.push_back(static_cast<std::uint32_t>(row.size()));
    hashes_.push_back(h);
    data_.insert(data_.end(), row.begin(), row.end());
    table_[i] = id;
    if (offsets_.size() * 2 > table_.size()) grow();
    return id;
  }

  [[nodiscard]] std::span<const T> get(std::int32_t id) const {
    return {data_.data() + offsets_[static_cast<std::size_t>(id)], sizes_[static_cast<std::size_t>(id)]};
  }
  [[nodiscard]] std::size_t size() const { return offsets_.size(); }
  [[nodiscard]] std::size_t bytes() const {
    return data_.capacity() * sizeof(T) + offsets_.capacity() * 4 + sizes_.capacity() * 4 + hashes_.capacity() * 8 +
           table_.capacity() * 4;
  }

 private:
  static constexpr std::int32_t kEmpty = -1;
  static constexpr std::size_t kInitialSlots = 64;

  static std::uint64_t hash(std::span<const T> row) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull ^ row.size();
    for (const T& v : row) {
      std::uint64_t x = static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h ^= x;
      h *= 0xff51afd7ed558ccdull;
    }
    h ^= h >> 32;
    return h;
  }
  /// The table slot holding `row`, or the empty slot where it would go.
  std::size_t probe(std::span<const T> row, std::uint64_t h) const {
    std::size_t i = static_cast<std::size_t>(h) & (table_.size() - 1);
    while (table_[i] != kEmpty) {
      const std::int32_t id = table_[i];
      if (hashes_[static_cast<std::size_t>(id)] == h && equal(get(id), row)) return i;
      i = (i + 1) & (table_.size() - 1);
    }
    return i;
  }
  static bool equal(std::span<const T> a, std::span<const T> b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  }
  void grow() {
    std::vector<std::int32_t> bigger(table_.size() * 2, kEmpty);
    for (std::size_t id = 0; id < offsets_.size(); ++id) {
      std::size_t i = static_cast<std::size_t>(hashes_[id]) & (bigger.size() - 1);
      while (bigger[i] != kEmpty) i = (i + 1) & (bigger.size() - 1);
      bigger[i] = static_cast<std::int32_t>(id);
    }
    table_.swap(bigger);
  }

  std::vector<T> data_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> sizes_;
  std::vector<std::uint64_t> hashes_;
  std::vector<std::int32_t> table_;
};

}  // namespace cohabit::planner
