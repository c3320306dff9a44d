// Test helper: what the policy evaluator (planner/evaluator.h) reported, as text for a failed
// expectation's message, and whether a report mentions something. Shared by every test that
// checks policies, fixed and of the models beyond the paper alike.
#pragma once

#include <algorithm>
#include <string>

#include "planner/evaluator.h"

namespace cohabit::planner::testing {

/// Every problem `c` reports, one per line, indented: `EXPECT_TRUE(c.ok) << check_report(c)`.
inline std::string check_report(const PolicyCheck& c) {
  std::string out;
  for (const auto& p : c.problems) out += "  " + p + "\n";
  return out;
}

/// Whether some problem `c` reports contains `needle`.
inline bool reported(const PolicyCheck& c, const std::string& needle) {
  return std::any_of(c.problems.begin(), c.problems.end(),
                     [&](const std::string& p) { return p.find(needle) != std::string::npos; });
}

}  // namespace cohabit::planner::testing
