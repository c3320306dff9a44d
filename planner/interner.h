// Stores each distinct value once and hands out small integer ids (Fast Downward's state
// registry idea): the search then compares, hashes and stores ids, never whole states or beliefs.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_set>
#include <vector>

namespace cohabit::planner {

/// Interns fixed-width rows of `T` (a state vector, an encoded belief, ...) into one flat array.
template <typename T>
class RowInterner {
 public:
  RowInterner() = default;
  RowInterner(const RowInterner&) = delete;  // the index's functors point at this object
  RowInterner& operator=(const RowInterner&) = delete;

  /// The id of `row`, adding it when new.
  std::int32_t intern(std::span<const T> row) {
    probe_ = row;
    auto it = index_.find(kProbe);
    if (it != index_.end()) return *it;
    const auto id = static_cast<std::int32_t>(offsets_.size());
    offsets_.push_back(static_cast<std::uint32_t>(data_.size()));
    sizes_.push_back(static_cast<std::uint32_t>(row.size()));
    data_.insert(data_.end(), row.begin(), row.end());
    index_.insert(id);
    return id;
  }
  /// The id of `row`, or -1.
  [[nodiscard]] std::int32_t find(std::span<const T> row) const {
    probe_ = row;
    auto it = index_.find(kProbe);
    return it == index_.end() ? -1 : *it;
  }
  [[nodiscard]] std::span<const T> get(std::int32_t id) const {
    return {data_.data() + offsets_[static_cast<std::size_t>(id)], sizes_[static_cast<std::size_t>(id)]};
  }
  [[nodiscard]] std::size_t size() const { return offsets_.size(); }
  [[nodiscard]] std::size_t bytes() const {
    return data_.capacity() * sizeof(T) + offsets_.capacity() * 8 + index_.size() * 24 + index_.bucket_count() * 8;
  }

 private:
  static constexpr std::int32_t kProbe = -1;
  std::span<const T> row_of(std::int32_t id) const { return id == kProbe ? probe_ : get(id); }

  struct Hash {
    const RowInterner* self;
    std::size_t operator()(std::int32_t id) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const T& v : self->row_of(id)) {
        std::uint64_t x = static_cast<std::uint64_t>(v);
        x ^= x >> 33;
        x *= 0xff51afd7ed558ccdull;
        x ^= x >> 33;
        h = (h ^ x) * 1099511628211ull;
      }
      return static_cast<std::size_t>(h);
    }
  };
  struct Eq {
    const RowInterner* self;
    bool operator()(std::int32_t a, std::int32_t b) const {
      auto ra = self->row_of(a);
      auto rb = self->row_of(b);
      return ra.size() == rb.size() && std::equal(ra.begin(), ra.end(), rb.begin());
    }
  };

  std::vector<T> data_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> sizes_;
  mutable std::span<const T> probe_;
  std::unordered_set<std::int32_t, Hash, Eq> index_{64, Hash{this}, Eq{this}};
};

}  // namespace cohabit::planner
