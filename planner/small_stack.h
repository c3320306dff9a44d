// A stack for the explicit-stack walks over formulas and terms (planner/formula*.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "planner/types.h"

namespace cohabit::planner {

/// A frame of the formula rewrites (progress, negate): the formula, how many of its operands
/// are done, and where the results it keeps for its operands start on the results stack.
struct RewriteFrame {
  FormulaId f;
  std::int32_t stage;
  std::uint32_t base;
};

/// Keeps its first N elements in place and the rest on the heap: the walks are shallow almost
/// always and then must not allocate, but no formula may be too deep for them.
template <typename T, std::size_t N>
class SmallStack {
  static_assert(std::is_trivially_copyable_v<T>, "SmallStack holds plain frames and values");

 public:
  SmallStack() {}  // NOLINT: the inline elements are written before they are read
  SmallStack(const SmallStack&) = delete;
  SmallStack& operator=(const SmallStack&) = delete;

  void push(const T& v) {
    if (size_ < N) inline_[size_] = v;
    else spill_.push_back(v);
    ++size_;
  }
  /// The top element; invalidated by the next push.
  T& top() { return size_ <= N ? inline_[size_ - 1] : spill_.back(); }
  void pop() {
    if (size_ > N) spill_.pop_back();
    --size_;
  }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] std::size_t size() const { return size_; }
  /// Element i from the bottom.
  [[nodiscard]] const T& operator[](std::size_t i) const { return i < N ? inline_[i] : spill_[i - N]; }
  /// The elements from index `base` up, bottom first, as one vector.
  [[nodiscard]] std::vector<T> above(std::size_t base) const {
    std::vector<T> out;
    out.reserve(size_ - base);
    for (std::size_t i = base; i < size_; ++i) out.push_back((*this)[i]);
    return out;
  }
  /// Pops down to `n` elements.
  void truncate(std::size_t n) {
    while (size_ > n) pop();
  }

 private:
  T inline_[N];
  std::vector<T> spill_;
  std::size_t size_ = 0;
};

}  // namespace cohabit::planner
