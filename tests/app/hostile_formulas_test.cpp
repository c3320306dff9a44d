// End-to-end tests of `cohabit check`, `plan` and `generate --domain` on problem files with
// hostile formulas (issue 14, items 1 and 2): nesting far past the limit is a located error with
// exit 2, flat chains of 50 000 terms work, overflowing arithmetic is a located error. Every one
// of these crashed (SIGSEGV) or gave a wrong answer before. The files are generated here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/run_cohabit.h"
#include "tests/planner/long_text.h"

namespace cohabit::app {
namespace {

using planner::test::chain;
using planner::test::repeat;
using testing::CliResult;
using testing::fresh_dir;
using testing::run_cohabit;

constexpr std::size_t kLong = 50000;
constexpr int kGoalLine = 14;        // the line of the goal's formula in problem()
constexpr int kConstraintLine = 15;  // the line of the constraint's formula

/// A vacuum problem whose one goal is `goal` and, when given, one constraint `constraint`.
std::string problem(const std::string& goal, const std::string& constraint = "", const std::string& duration = "2") {
  std::string text = "include: " + std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/domain.yaml\n" +
                     "problem: hostile\n"
                     "horizon: 60\n"
                     "objects:\n"
                     "  room: [kitchen, bedroom]\n"
                     "  location: [dock]\n"
                     "human-actions:\n"
                     "  - {action: read, duration: \"" + duration + "\"}\n" +
                     "agendas:\n"
                     "  - {name: a, probability: 1, actions: [read]}\n"
                     "initial-state: {robot-in: dock, human-in: bedroom, dirt(kitchen): 1}\n";
  if (!constraint.empty()) text += "goals: [{name: g, formula: \"dirt(kitchen) = 0\", weight: 1}]\nconstraints:\n";
  else text += "goals:\n";
  text += "  - name: x\n";
  text += "    formula: \"" + (constraint.empty() ? goal : constraint) + "\"\n";
  if (constraint.empty()) text += "    weight: 1\n";
  return text;
}

class HostileFormulas : public ::testing::Test {
 protected:
  void SetUp() override { std::filesystem::create_directories(dir_); }
  /// Writes `text` to `name` in a fresh folder and returns the path.
  std::string file(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  const std::string dir_ = fresh_dir("hostile", ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

/// Exit 2 and one located error line: `PATH:LINE:COL: error: MESSAGE`.
void expect_error(const CliResult& r, const std::string& path, int line, const std::string& message) {
  EXPECT_EQ(r.code, 2) << r.output.substr(0, 500);
  const std::string prefix = path + ":" + std::to_string(line) + ":";
  EXPECT_EQ(r.output.rfind(prefix, 0), 0u) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find(": error: " + message + "\n"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output.substr(0, 500);
}

TEST_F(HostileFormulas, NestingPastTheLimitIsALocatedErrorNotACrash) {
  const std::string kDeep = "syntax error: formula nested deeper than 1000 levels (the limit)";
  const std::string goals[] = {
      repeat("not ", kLong) + "dirt(kitchen) = 0",
      "dirt(kitchen) = " + repeat("- ", kLong) + "0",
      repeat("dirt(", 10000) + "kitchen" + repeat(")", 10000) + " = 0",
      repeat("(dirt(kitchen) = 0 and ", 10000) + "dirt(kitchen) = 0" + repeat(")", 10000),
      repeat("[dirt(kitchen) = 0 or ", 10000) + "dirt(kitchen) = 0" + repeat("]", 10000),
  };
  int i = 0;
  for (const std::string& g : goals) {
    const std::string path = file("goal" + std::to_string(i++) + ".yaml", problem(g));
    for (const char* command : {"check ", "plan "}) expect_error(run_cohabit(command + path), path, kGoalLine, kDeep);
  }
  const std::string constraints[] = {
      repeat("next ", kLong) + "robot-in != kitchen",
      repeat("always ", kLong) + "robot-in != kitchen",
      chain("robot-in != kitchen", " until ", kLong),
  };
  for (const std::string& c : constraints) {
    const std::string path = file("constraint" + std::to_string(i++) + ".yaml", problem("", c));
    for (const char* command : {"check ", "plan "})
      expect_error(run_cohabit(command + path), path, kConstraintLine, kDeep);
  }
}

TEST_F(HostileFormulas, FlatChainsOfFiftyThousandTermsWork) {
  const std::string goals[] = {
      "dirt(kitchen) = " + chain("0", " + ", kLong),
      "0 = " + chain("dirt(kitchen)", " - ", kLong) + " + " + chain("dirt(kitchen)", " + ", kLong - 1),
      chain("robot-in = kitchen", " implies ", kLong - 1) + " implies dirt(kitchen) = 0",
      chain("dirt(kitchen) = 0", " and ", kLong),
      chain("dirt(kitchen) = 0", " or ", kLong),
      repeat("(", 20000) + "dirt(kitchen) = 0" + repeat(")", 20000),
  };
  int i = 0;
  for (const std::string& g : goals) {
    const std::string path = file("flat" + std::to_string(i++) + ".yaml", problem(g));
    const CliResult check = run_cohabit("check " + path);
    EXPECT_EQ(check.code, 0) << check.output.substr(0, 500);
    const CliResult plan = run_cohabit("plan " + path);
    EXPECT_EQ(plan.code, 0) << plan.output.substr(0, 500);
    // The robot cleans the kitchen: every goal above holds then (the second is dirt - dirt = 0).
    EXPECT_NE(plan.output.find("\nvalue: 1.000000\n"), std::string::npos) << plan.output.substr(0, 500);
  }
}

TEST_F(HostileFormulas, GenerateRefusesADomainWithADeepConstraint) {
  std::ifstream in(std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/domain.yaml");
  std::string domain((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  domain += "  - name: deep\n    formula: \"" + repeat("not ", kLong) + "robot-in = dock\"\n";
  const std::string path = file("domain.yaml", domain);
  const CliResult r = run_cohabit("generate --setup vacuum-1 --seed 1 --limit 1 --quiet --out " + dir_ + "/out --domain " + path);
  EXPECT_EQ(r.code, 2) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find(path + ":"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("formula nested deeper than 1000 levels (the limit)"), std::string::npos) << r.output.substr(0, 500);
}

TEST_F(HostileFormulas, OverflowingArithmeticIsALocatedError) {
  // A 32-bit duration wrapped 4294967311 to 15 minutes; the goal was judged true (value 1.0);
  // the range printed as `int 0..-1` and was accepted.
  const std::string duration = file("duration.yaml", problem("dirt(kitchen) = 0", "", "1000000000+1000000000+1000000000+1000000000+294967311"));
  expect_error(run_cohabit("plan " + duration), duration, 8,
               "integer overflow: the sum up to here is 3000000000, outside -2147483648..2147483647, the planner's integers");
  const std::string goal = file("goal.yaml", problem("dirt(kitchen) + 1000000000 + 1000000000 + 1000000000 < 0"));
  for (const char* command : {"check ", "plan "})
    expect_error(run_cohabit(command + goal), goal, kGoalLine,
                 "integer overflow: the sum up to here can reach 3000000009 (from the ranges of what it reads), outside "
                 "-2147483648..2147483647, the planner's integers");
  const std::string range =
      file("range.yaml", problem("dirt(kitchen) = 0") + "functions:\n  big: int -9223372036854775808..9223372036854775807\n");
  expect_error(run_cohabit("check " + range), range, kGoalLine + 3,
               "range 'int -9223372036854775808..9223372036854775807' is too large: the bounds must be within "
               "-1000000000..1000000000");
}

}  // namespace
}  // namespace cohabit::app
