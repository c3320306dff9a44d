// Shared by the tests of the shipped problems beyond the paper (durations_examples_test.cpp,
// humans_examples_test.cpp): reading a problem of the source tree, and planning it with every
// check the fixed model gets (the independent evaluator, Monte Carlo within 4 standard errors).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "planner/evaluator.h"
#include "planner/montecarlo.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner::examples_testing {

/// The text of a file of the source tree.
inline std::string source_file(const std::string& path) {
  std::ifstream in(std::string(COHABIT_SOURCE_DIR) + "/" + path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// A shipped problem, grounded (nullptr when it does not load).
inline std::unique_ptr<Problem> shipped(const std::string& path) { return testing::problem_from_yaml(source_file(path)); }

/// What plan_and_check() planned.
struct Planned {
  nlohmann::json doc;  ///< the policy JSON
  std::uint64_t expanded = 0;
};

/// Plans `p` optimally and checks the policy every way the fixed model is checked: its value and
/// cost, the independent evaluator, Monte Carlo execution (seed `seed`, 4000 runs) within 4 SE.
inline Planned plan_and_check(const Problem& p, double value, double cost, std::uint64_t seed = 20261223) {
  Search search(p, {});
  EXPECT_EQ(search.solve(), SearchStatus::Optimal);
  const Policy policy = extract_policy(search);
  EXPECT_NEAR(policy.root().value, value, 1e-9);
  EXPECT_NEAR(policy.root().cost, cost, 1e-9);
  const PolicyCheck check = check_policy(policy, search);
  std::string all;
  for (const std::string& s : check.problems) all += s + "\n";
  EXPECT_TRUE(check.ok) << all;
  EXPECT_NEAR(check.value, value, 1e-9);
  Planned out{nlohmann::json::parse(policy_json(policy, search)), search.stats().expanded};
  const MonteCarloResult mc = simulate_policy(p, out.doc, seed, 4000);
  EXPECT_LE(std::abs(mc.mean_value - value), 4 * mc.value_stderr + 1e-12) << mc.mean_value << " +- " << mc.value_stderr;
  EXPECT_LE(std::abs(mc.mean_cost - cost), 4 * mc.cost_stderr + 1e-12) << mc.mean_cost << " +- " << mc.cost_stderr;
  return out;
}

}  // namespace cohabit::planner::examples_testing
