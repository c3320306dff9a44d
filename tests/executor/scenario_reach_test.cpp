// executor::agenda_reach(): whether a robot told the agenda can keep clear of the human, by the
// planner's semantics; and executor::check_scenario() on the shipped bundles.
#include "executor/scenario_reach.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "executor/scenario_check.h"
#include "planner/grounding.h"

namespace cohabit::executor {
namespace {

/// The three-room corridor r1 - r2 - r3 (no r1 <-> r3 move); the robot starts in `robot`, the human
/// in r3 and walks the rooms of `agenda`; both moves and waits last 2 minutes, a human step 1.
std::unique_ptr<planner::Problem> corridor(const std::string& robot, const std::string& agenda) {
  const std::string text =
      "problem: corridor\n"
      "types:\n  room: {}\n  location: {includes: [room]}\n"
      "objects:\n  room: [r1, r2, r3]\n  location: [dock]\n"
      "functions:\n  robot-in: location\n  human-in: location\n"
      "robot-actions:\n"
      "  - action: \"robot-move(to: room)\"\n"
      "    precondition: \"not (robot-in = to) and not (robot-in = r1 and to = r3) and not (robot-in = r3 and to = r1)\"\n"
      "    duration: 2\n    cost: 1\n    effects: [\"robot-in := to\"]\n"
      "  - {action: robot-wait, duration: 2, cost: 0}\n"
      "human-actions:\n"
      "  - {action: \"go(to: room)\", duration: 1, effects: [\"human-in := to\"]}\n"
      "  - {action: read, duration: 20}\n"
      "agendas:\n  - {name: A, probability: 1, actions: " + agenda + "}\n"
      "initial-state:\n  robot-in: " + robot + "\n  human-in: r3\n"
      "constraints:\n  - {name: apart, formula: \"forall r: (not((robot-in=r)and(human-in=r)))\"}\n"
      "goals:\n  - {name: g, formula: \"robot-in = r1\", weight: 1}\n";
  planner::Diagnostics diags;
  auto spec = app::load_problem_text("corridor.yaml", text, diags);
  EXPECT_TRUE(spec.has_value()) << diags.format();
  if (!spec) return nullptr;
  auto problem = planner::ground(*spec, diags);
  EXPECT_TRUE(diags.ok()) << diags.format();
  return problem;
}

TEST(AgendaReach, ARobotOutOfTheHumansWayIsSafe) {
  // The human reads in r2 while the robot stays in r1: standing still is enough.
  const auto p = corridor("r1", "[go(r2), read]");
  const AgendaReach r = agenda_reach(*p, 0);
  EXPECT_EQ(r.verdict, AgendaReach::Verdict::safe);
  EXPECT_EQ(r.agenda, "A");
  EXPECT_EQ(r.actions, 2u);
}

TEST(AgendaReach, ARobotThatMustMoveAwayFirstIsSafe) {
  // The human comes to r2 after reading in r3; the robot in r2 has time to go to r1 first.
  const auto p = corridor("r2", "[read, go(r2), read]");
  EXPECT_EQ(agenda_reach(*p, 0).verdict, AgendaReach::Verdict::safe);
}

TEST(AgendaReach, ARobotInTheDeadEndTheHumanWalksIntoIsCorneredAfterHerFirstStep) {
  // r1 is a dead end: the human reaches r2 at minute 1 and r1 at minute 2, before any robot
  // action could get the robot out.
  const auto p = corridor("r1", "[go(r2), go(r1), read]");
  const AgendaReach r = agenda_reach(*p, 0);
  EXPECT_EQ(r.verdict, AgendaReach::Verdict::cornered);
  EXPECT_EQ(r.survived, 1u);  // go(r2) is survivable, go(r1) is not
  EXPECT_GT(r.beliefs, 0u);
}

TEST(AgendaReach, AnExhaustedBudgetIsUndecidedNotCornered) {
  const auto p = corridor("r2", "[read, go(r2), read]");
  EXPECT_EQ(agenda_reach(*p, 0, 1).verdict, AgendaReach::Verdict::undecided);
}

TEST(ScenarioCheck, TheShippedBundlesAreConsistentAndEveryAgendaSafe) {
  for (const char* relative : {"scenarios/three-rooms/afternoon.yaml", "scenarios/peis-home/morning.yaml",
                               "scenarios/peis-home/test-run.yaml"}) {
    planner::Diagnostics diags;
    auto bundle = app::load_scenario_bundle(std::string(COHABIT_SOURCE_DIR) + "/" + relative, diags);
    ASSERT_TRUE(bundle.has_value()) << diags.format();
    const ScenarioCheck check = check_scenario(*bundle->problem, bundle->plan, bundle->scenario.def,
                                               app::scenario_sources(bundle->scenario), diags);
    EXPECT_TRUE(check.ok) << relative << "\n" << diags.format();
    ASSERT_EQ(check.reach.size(), bundle->problem->agendas.size());
    for (const AgendaReach& r : check.reach) EXPECT_EQ(r.verdict, AgendaReach::Verdict::safe) << relative << " " << r.agenda;
  }
}

}  // namespace
}  // namespace cohabit::executor
