// The `expect:` section of scenario files: what it reads into (selectors, bounds, operators), and
// every class of mistake at its line:col: not a list, a case that is no map or has no bound, an
// unknown figure with a suggestion, a figure that takes no bound, a bad or missing operator value,
// an operator a word does not take, an unknown word or controller, selectors out of range, too
// many runs. And telling scenario files from homes and problems.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/loader/scenario_expect.h"
#include "app/loader/scenario_loader.h"

namespace cohabit::app {
namespace {

using executor::CompareOp;
using Errors = std::vector<std::string>;

/// A scenario whose expect: section starts at line 7 (its first case's keys at column 5).
std::string scenario(const std::string& expect) {
  return "scenario: s\n"
         "home: home.yaml\n"
         "problem: problem.yaml\n"
         "human:\n"
         "  agenda: A1\n"
         "  activities: {sleep: {place: bed}}\n"
         "expect:\n" +
         expect;
}

Errors errors_of(const std::string& expect) {
  planner::Diagnostics diags;
  EXPECT_FALSE(load_scenario_text("s.yaml", scenario(expect), diags).has_value());
  Errors out;
  for (const planner::Diagnostic& d : diags.items())
    out.push_back(d.loc.file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": " + d.message);
  return out;
}

std::vector<executor::ExpectCase> cases_of(const std::string& expect) {
  planner::Diagnostics diags;
  const auto file = load_scenario_text("s.yaml", scenario(expect), diags);
  EXPECT_TRUE(file.has_value()) << diags.format();
  return file ? file->expect : std::vector<executor::ExpectCase>{};
}

TEST(ExpectLoader, ReadsSelectorsAndBoundsWithEveryOperator) {
  const auto cases = cases_of(
      "  - agenda: [A1, A2]\n"
      "    seed: [1, 2]\n"
      "    noise: 0.5\n"
      "    sigma: [0, 0.2]\n"
      "    controller: reactive\n"
      "    success-degree: \">= 0.999\"\n"
      "    shared-room-minutes: \"== 0\"\n"
      "    replans: '> 0'\n"
      "    contacts: \"<= 2\"\n"
      "    battery: \"< 1.5\"\n"
      "    robot-cost: \"!= 7\"\n"
      "    outcome: success\n"
      "    branch-taken: \"!= nothing-observed\"\n"
      "  - goals-achieved: 5\n");
  ASSERT_EQ(cases.size(), 2u);
  const executor::ExpectCase& c = cases[0];
  EXPECT_EQ(c.agendas, (std::vector<std::string>{"A1", "A2"}));
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(c.noises, (std::vector<double>{0.5}));
  EXPECT_EQ(c.sigmas, (std::vector<double>{0, 0.2}));
  ASSERT_EQ(c.controllers.size(), 1u);
  EXPECT_EQ(c.controllers[0], executor::ControllerKind::reactive);
  EXPECT_EQ(c.line, 8);
  EXPECT_EQ(c.col, 5);
  ASSERT_EQ(c.bounds.size(), 8u);
  const std::vector<std::pair<std::string, CompareOp>> want = {
      {"success-degree", CompareOp::ge}, {"shared-room-minutes", CompareOp::eq}, {"replans", CompareOp::gt},
      {"contacts", CompareOp::le},       {"battery", CompareOp::lt},             {"robot-cost", CompareOp::ne},
      {"outcome", CompareOp::eq},        {"branch-taken", CompareOp::ne}};
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(c.bounds[i].figure, want[i].first);
    EXPECT_EQ(c.bounds[i].op, want[i].second) << want[i].first;
  }
  EXPECT_DOUBLE_EQ(c.bounds[0].number, 0.999);
  EXPECT_EQ(c.bounds[0].text, "0.999");
  EXPECT_EQ(c.bounds[0].line, 13);
  EXPECT_EQ(c.bounds[0].col, 22);  // inside the quotes
  EXPECT_EQ(c.bounds[6].text, "success");
  EXPECT_EQ(c.bounds[7].text, "nothing-observed");
  // A bare value means ==.
  ASSERT_EQ(cases[1].bounds.size(), 1u);
  EXPECT_EQ(cases[1].bounds[0].op, CompareOp::eq);
  EXPECT_DOUBLE_EQ(cases[1].bounds[0].number, 5);
  EXPECT_TRUE(cases[1].agendas.empty());
  EXPECT_TRUE(cases[1].seeds.empty());
}

TEST(ExpectLoader, NotAListOfCases) {
  EXPECT_EQ(errors_of("  success-degree: 1\n"),
            Errors{"s.yaml:8:3: expected a list of cases for 'expect', each a map of bounds (e.g. - {success-degree: "
                   "\">= 0.999\"}), got a map"});
  EXPECT_EQ(errors_of("  []\n"), Errors{"s.yaml:8:3: expected a list of cases for 'expect', each a map of bounds (e.g. - "
                                        "{success-degree: \">= 0.999\"}), got an empty list"});
  EXPECT_EQ(errors_of("  - 3\n"), Errors{"s.yaml:8:5: expected a map for 'an expect case', got '3'"});
  EXPECT_EQ(errors_of("  - {agenda: A1, seed: 2}\n"),
            Errors{"s.yaml:8:5: an expect case with no bound (e.g. success-degree: \">= 0.999\")"});
}

TEST(ExpectLoader, UnknownFiguresAreNamedWithASuggestion) {
  EXPECT_EQ(errors_of("  - sucess-degree: \">= 1\"\n"),
            Errors{"s.yaml:8:5: unknown figure 'sucess-degree' in an expect case (did you mean 'success-degree'?) "
                   "(docs/simulator.md, \"Expectations\", lists the figures)"});
  EXPECT_EQ(errors_of("  - planning-seconds: \"< 5\"\n"),
            Errors{"s.yaml:8:5: 'planning-seconds' takes no bound: wall-clock time differs from run to run"});
  EXPECT_EQ(errors_of("  - replans: 1\n    replans: 2\n"),
            Errors{"s.yaml:9:5: duplicate key 'replans' in an expect case"});
}

TEST(ExpectLoader, BadOperatorsAndValuesAreLocatedInsideTheBound) {
  EXPECT_EQ(errors_of("  - replans: \"=> 1\"\n"),
            Errors{"s.yaml:8:15: unknown operator in '=> 1' for 'replans' (expected >=, <=, ==, !=, > or <)"});
  EXPECT_EQ(errors_of("  - replans: \">= many\"\n"),
            Errors{"s.yaml:8:18: expected a number after '>=' for 'replans' (e.g. \">= 0.999\"), got 'many'"});
  EXPECT_EQ(errors_of("  - success-degree: \">=\"\n"),
            Errors{"s.yaml:8:24: expected a number after '>=' for 'success-degree' (e.g. \">= 0.999\"), got ''"});
  EXPECT_EQ(errors_of("  - contacts: lots\n"),
            Errors{"s.yaml:8:15: expected a number for 'contacts' (e.g. \">= 0.999\"), got 'lots'"});
  EXPECT_EQ(errors_of("  - battery: \">= nan\"\n"),
            Errors{"s.yaml:8:18: expected a number after '>=' for 'battery' (e.g. \">= 0.999\"), got 'nan'"});
  EXPECT_EQ(errors_of("  - replans: [1, 2]\n"), Errors{"s.yaml:8:14: expected a string for 'replans', got a sequence"});
}

TEST(ExpectLoader, WordsTakeEqualityAndTheirOwnWordsOnly) {
  EXPECT_EQ(errors_of("  - outcome: \">= success\"\n"),
            Errors{"s.yaml:8:15: 'outcome' is a word, not a number: it takes '==' or '!=' (or the word alone), not '>='"});
  EXPECT_EQ(errors_of("  - outcome: sucess\n"),
            Errors{"s.yaml:8:14: 'outcome' is never 'sucess' (did you mean 'success'?) (it is one of success, failure, "
                   "unexpected-observation, command-failed, retreated, running)"});
  EXPECT_EQ(errors_of("  - branch-taken: \"== two words\"\n"),
            Errors{"s.yaml:8:23: expected one word after '==' for 'branch-taken', got 'two words'"});
}

TEST(ExpectLoader, SelectorsAreChecked) {
  EXPECT_EQ(errors_of("  - {controller: human-awar, replans: 1}\n"),
            Errors{"s.yaml:8:18: unknown controller 'human-awar' (did you mean 'human-aware'?) (expected human-aware, "
                   "no-monitor, conformant, human-unaware, reactive, oracle)"});
  EXPECT_EQ(errors_of("  - {seed: -1, replans: 1}\n"),
            Errors{"s.yaml:8:12: expected a whole number from 0 to 18446744073709551615 for 'seed' (decimal digits "
                   "only), got '-1'"});
  EXPECT_EQ(errors_of("  - {noise: 200, replans: 1}\n"), Errors{"s.yaml:8:13: 'noise' must be a number from 0 to 100, got 200"});
  EXPECT_EQ(errors_of("  - {sigma: [], replans: 1}\n"),
            Errors{"s.yaml:8:13: expected at least one value for 'sigma', got an empty list"});
}

TEST(ExpectLoader, TooManyRunsAreRefused) {
  std::string seeds;
  for (int i = 0; i < 1000; ++i) seeds += (i ? ", " : "") + std::to_string(i);
  EXPECT_EQ(errors_of("  - {seed: [" + seeds + "], noise: [0, 1], sigma: [0, 1, 2, 3, 4, 5], replans: 1}\n"),
            Errors{"s.yaml:8:5: the expect cases select more than 10000 runs together (every combination of a case's "
                   "agendas, seeds, noise levels, spreads and controllers is one run)"});
}

TEST(ExpectLoader, ScenarioFilesAreToldFromHomesAndProblems) {
  const std::string root = COHABIT_SOURCE_DIR;
  planner::Diagnostics diags;
  EXPECT_EQ(is_scenario_file(root + "/scenarios/peis-home/test-run.yaml", diags), std::optional<bool>(true));
  EXPECT_EQ(is_scenario_file(root + "/scenarios/peis-home/test-run-problem.yaml", diags), std::optional<bool>(false));
  EXPECT_EQ(is_scenario_file(root + "/scenarios/homes/peis-home.yaml", diags), std::optional<bool>(false));
  EXPECT_EQ(is_scenario_file(root + "/scenarios/vacuum/domain.yaml", diags), std::optional<bool>(false));
  EXPECT_TRUE(diags.ok());
  EXPECT_EQ(is_scenario_file(root + "/no/such/file.yaml", diags), std::nullopt);
  EXPECT_FALSE(diags.ok());
}

}  // namespace
}  // namespace cohabit::app
