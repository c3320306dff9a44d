// Grounding within a budget (issue 14, item 3): the memory, time and cancel budgets of a
// Termination stop grounding with a BudgetStop naming what was being grounded and where; the
// step limit refuses what grounds without growing, at its place; quantified variables the body
// never names are not expanded; the search counts its stack in its memory.
#include <gtest/gtest.h>

#include <malloc.h>

#include <atomic>
#include <memory>
#include <string>

#include "app/loader/yaml_loader.h"
#include "planner/grounding.h"
#include "planner/grounding_budget.h"
#include "planner/search.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

const std::string kVacuum = std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/domain.yaml";

/// `n` locations l0 l1 ... and a robot action of signature `signature` on line 7.
std::string moves(int n, const std::string& signature, const std::string& functions = "robot-in: location") {
  std::string objects;
  for (int i = 0; i < n; ++i) objects += (i ? ", l" : "l") + std::to_string(i);
  return "problem: moves\n"
         "types: {location: {}}\n"
         "objects: {location: [" + objects + "]}\n"
         "functions: {" + functions + "}\n"
         "initial-state: {robot-in: l0}\n"
         "robot-actions:\n"
         "  - action: \"" + signature + "\"\n"
         "    duration: 1\n"
         "goals: [{name: g, weight: 1, formula: \"robot-in = l1\"}]\n";
}

/// A vacuum problem with the goals `goals` (a YAML list's items) and `extra` sections.
std::string vacuum(const std::string& goals, const std::string& extra = "") {
  return "include: " + kVacuum + "\n"
         "problem: q\n"
         "horizon: 20\n"
         "objects: {room: [kitchen, hall], location: [dock]}\n"
         "initial-state: {robot-in: dock, human-in: hall, dirt(kitchen): 1}\n"
         "goals: [" + goals + "]\n" + extra;
}

struct Grounded {
  std::unique_ptr<Problem> problem;
  Diagnostics diags;
};

Grounded ground_text(const std::string& yaml, const Termination& budget = {}) {
  Grounded g;
  auto spec = app::load_problem_file(testing::write_temp_yaml(yaml), g.diags);
  EXPECT_TRUE(spec.has_value()) << g.diags.format();
  if (spec) g.problem = ground(*spec, g.diags, budget);
  return g;
}

TEST(GroundingBudget, TheMemoryBudgetStopsGroundingNamingWhatAndWhere) {
  Termination budget;
  budget.max_bytes = std::size_t{1} << 20;  // 300 x 300 instances take about 30 MB
  Grounded g = ground_text(moves(300, "move(a: location, b: location)"), budget);
  EXPECT_EQ(g.problem, nullptr);
  EXPECT_TRUE(g.diags.items().empty()) << g.diags.format();
  ASSERT_TRUE(g.diags.budget_stop().has_value());
  const BudgetStop& stop = *g.diags.budget_stop();
  EXPECT_EQ(stop.reason, StopReason::bytes);
  EXPECT_EQ(stop.budget, "the memory budget (1.0 MiB)");
  EXPECT_EQ(stop.what, "grounding robot action 'move'");
  EXPECT_EQ(stop.loc.line, 7);
  EXPECT_FALSE(g.diags.ok());
  EXPECT_NE(g.diags.format().find(":7:14: budget ran out: the memory budget (1.0 MiB) while grounding robot action 'move'"),
            std::string::npos)
      << g.diags.format();
  // Within a budget large enough, the same problem grounds: every tuple is an action.
  budget.max_bytes = std::size_t{1} << 30;
  Grounded whole = ground_text(moves(300, "move(a: location, b: location)"), budget);
  ASSERT_NE(whole.problem, nullptr) << whole.diags.format();
  EXPECT_EQ(whole.problem->robot_actions.size(), 300u * 300u);
}

TEST(GroundingBudget, ACancelFlagStopsGrounding) {
  std::atomic<bool> cancel{true};
  Termination budget;
  budget.cancel = &cancel;
  Grounded g = ground_text(moves(100, "move(a: location, b: location)"), budget);
  EXPECT_EQ(g.problem, nullptr);
  ASSERT_TRUE(g.diags.budget_stop().has_value());
  EXPECT_EQ(g.diags.budget_stop()->reason, StopReason::cancelled);
}

TEST(GroundingBudget, MoreTuplesThanTheStepLimitAreRefusedAtTheSignature) {
  Grounded g = ground_text(moves(1000, "move(a: location, b: location, c: location)"));
  EXPECT_EQ(g.problem, nullptr);
  ASSERT_EQ(g.diags.items().size(), 1u) << g.diags.format();
  EXPECT_EQ(g.diags.items()[0].loc.line, 7);
  EXPECT_EQ(g.diags.items()[0].message,
            "robot action 'move' has 1000000000 instances, one per tuple of its parameters' objects: more than the "
            "10000000 steps a grounding may take (the limit)");
  Grounded slots = ground_text(moves(100000, "wait", "robot-in: location, 'near(location, location)': bool"));
  ASSERT_FALSE(slots.diags.items().empty());
  EXPECT_NE(slots.diags.format().find("state variable 'near' has 10000000000 instances"), std::string::npos)
      << slots.diags.format();
}

TEST(GroundingBudget, AQuantifierWhoseInstancesPassTheLimitIsAnErrorAtTheQuantifier) {
  std::string vars, body;
  for (int i = 0; i < 30; ++i) {
    vars += (i ? ", x" : "x") + std::to_string(i);
    body += (i ? " or dirt(x" : "dirt(x") + std::to_string(i) + ") = 0";
  }
  Grounded g = ground_text(vacuum("{name: g, weight: 1, formula: \"forall " + vars + " in room: (" + body + ")\"}"));
  EXPECT_EQ(g.problem, nullptr);
  ASSERT_EQ(g.diags.items().size(), 1u) << g.diags.format();
  EXPECT_EQ(g.diags.items()[0].loc.line, 6);
  EXPECT_NE(g.diags.items()[0].message.find("grounding takes more than 10000000 steps"), std::string::npos);
}

TEST(GroundingBudget, AQuantifiedIntegerOverTooManyValuesIsRefusedAtItsVariable) {
  Grounded g = ground_text(vacuum("{name: g, weight: 1, formula: \"exists v: big = v\"}",
                                  "functions: {big: int -1000000000..1000000000}\n"));
  EXPECT_EQ(g.problem, nullptr);
  ASSERT_EQ(g.diags.items().size(), 1u) << g.diags.format();
  EXPECT_EQ(g.diags.items()[0].message,
            "'v' ranges over 2000000001 values (-1000000000..1000000000), more than the 10000000 steps a grounding "
            "may take (the limit)");
}

TEST(GroundingBudget, VariablesTheBodyNeverNamesAreNotExpanded) {
  std::string nested;
  for (int i = 0; i < 900; ++i) nested += "forall a" + std::to_string(i) + " in room: ";
  std::string flat = "forall ";
  for (int i = 0; i < 10000; ++i) flat += (i ? ", x" : "x") + std::to_string(i);
  Grounded g = ground_text(vacuum("{name: plain, weight: 0.25, formula: \"dirt(kitchen) = 0\"}, "
                                  "{name: nested, weight: 0.25, formula: \"" + nested + "dirt(kitchen) = 0\"}, "
                                  "{name: flat, weight: 0.25, formula: \"" + flat + " in room: dirt(kitchen) = 0\"}, "
                                  "{name: used, weight: 0.25, formula: \"forall r, s in room: dirt(r) = 0\"}",
                                  "types: {nothing: {}}\n"));
  ASSERT_NE(g.problem, nullptr) << g.diags.format();
  const auto& goals = g.problem->goals;
  ASSERT_EQ(goals.size(), 4u);
  // The same formula as the plain goal: 2^900 and 2^10000 instances of it, once.
  EXPECT_EQ(goals[1].formula, goals[0].formula);
  EXPECT_EQ(goals[2].formula, goals[0].formula);
  EXPECT_EQ(g.problem->formula_text(goals[3].formula), "dirt(kitchen) = 0 and dirt(hall) = 0");

  // Over no values at all, forall is true and exists false, whether the body names the variable.
  Grounded empty = ground_text(vacuum("{name: a, weight: 0.5, formula: \"forall x in nothing: dirt(kitchen) = 0\"}, "
                                      "{name: e, weight: 0.5, formula: \"exists x in nothing: dirt(kitchen) = 0\"}",
                                      "types: {nothing: {}}\n"));
  ASSERT_NE(empty.problem, nullptr) << empty.diags.format();
  EXPECT_EQ(empty.problem->goals[0].formula, FormulaPool::kTrue);
  EXPECT_EQ(empty.problem->goals[1].formula, FormulaPool::kFalse);
}

TEST(GroundingBudget, TheSearchCountsItsStack) {
  // The vacuum example with a horizon of 10^9 minutes: the robot may wait 5 * 10^8 times, and
  // the depth-first search goes that deep before any agenda ends (tests/data/hostile/). Its
  // stack counts, so a small budget stops it at that budget (it once took 5.9 GB beyond 4 GiB).
  Diagnostics diags;
  const std::unique_ptr<Problem> p =
      app::load_grounded_problem(std::string(COHABIT_SOURCE_DIR) + "/tests/data/hostile/horizon-1e9.yaml", diags);
  ASSERT_NE(p, nullptr) << diags.format();
  Search search(*p, SearchOptions{});
  Termination budget;
  budget.max_bytes = std::size_t{64} << 20;
  const std::size_t before = ::mallinfo2().uordblks;
  EXPECT_EQ(search.solve(budget), SearchStatus::Budget);
  // The heap the search holds is about what it counted (measured: 56 MB held, 61 MB counted);
  // without its stack it held 87 MB of a 64 MiB budget.
  const std::size_t held = ::mallinfo2().uordblks - before;
  EXPECT_LE(held, budget.max_bytes + budget.max_bytes / 4);
  EXPECT_EQ(search.stats().stop_reason, StopReason::bytes);
  EXPECT_GT(search.stats().peak_bytes, budget.max_bytes / 2);
  EXPECT_LE(search.stats().peak_bytes, budget.max_bytes + (std::size_t{1} << 20));
}

}  // namespace
}  // namespace cohabit::planner
