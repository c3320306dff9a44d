// Test helper: long and deeply nested formula text, generated at test time (issue 14's hostile
// inputs are megabytes; the tests build them rather than commit them).
#pragma once

#include <cstddef>
#include <string>

namespace cohabit::planner::test {

/// `s` written `n` times.
inline std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

/// `operand SEP operand SEP ... operand`: a flat chain of `n` operands.
inline std::string chain(const std::string& operand, const std::string& sep, std::size_t n) {
  return operand + repeat(sep + operand, n - 1);
}

}  // namespace cohabit::planner::test
