// Several robots in grounding (docs/planner.md D6): the objects of type `robot` become
// Problem::robots in declaration order, and every grounded robot action knows its acting robot
// (Action::robot, an index into Problem::robots), its first argument. Robot types may be
// subtypes: a type that `robot` includes is a robot's type too. One declared robot is the
// one-robot model; without a type `robot` (or with one that holds no objects) there is the one
// implicit robot and actions name none. (The command line's messages for every mistake are pinned
// in tests/app/robots_cli_test.cpp.)
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "planner/grounding.h"
#include "tests/planner/yaml_problem.h"

namespace cohabit::planner {
namespace {

using testing::problem_from_yaml;
using Indexes = std::vector<std::int32_t>;

/// Three rooms and the robots `robots` (of type `robot`), each starting in room c; `actions` is
/// the `robot-actions:` section's body, `extra` what follows the file.
std::string robots_file(const std::vector<std::string>& robots, const std::string& actions,
                        const std::string& extra = "") {
  std::string objects;
  std::string places;
  for (const std::string& r : robots) {
    objects += (objects.empty() ? "" : ", ") + r;
    places += ", robot-in(" + r + "): c";
  }
  return "problem: robots\n"
         "types:\n"
         "  room: {}\n"
         "  robot: {}\n"
         "objects:\n"
         "  room: [a, b, c]\n"
         "  robot: [" + objects + "]\n"
         "functions:\n"
         "  robot-in(robot): room\n"
         "  human-in: room\n"
         "robot-actions:\n" +
         actions +
         "human-actions:\n"
         "  - {action: stay, duration: 5}\n"
         "agendas:\n"
         "  - {name: A1, probability: 1, actions: [stay]}\n"
         "initial-state: {human-in: a" + places + "}\n"
         "goals: [{name: g, formula: \"human-in = a\", weight: 1}]\n" +
         extra;
}

/// A move and a wait for any robot.
const char* const kMoveAndWait =
    "  - {action: \"move(r: robot, to: room)\", duration: 2, effects: [\"robot-in(r) := to\"]}\n"
    "  - {action: \"wait(r: robot)\", duration: 1}\n";

ObjectId object(const Problem& p, const std::string& name) {
  for (std::size_t i = 0; i < p.objects.size(); ++i)
    if (p.objects[i] == name) return static_cast<ObjectId>(i);
  ADD_FAILURE() << "no object " << name;
  return -1;
}

std::vector<std::string> action_names(const Problem& p) {
  std::vector<std::string> out;
  for (const Action& a : p.robot_actions) out.push_back(a.name);
  return out;
}

Indexes action_robots(const Problem& p) {
  Indexes out;
  for (const Action& a : p.robot_actions) out.push_back(a.robot);
  return out;
}

TEST(RobotsGrounding, TheRobotsAreTheObjectsOfTypeRobotInDeclarationOrder) {
  // Not alphabetical: vac before table, as written.
  const auto p = problem_from_yaml(robots_file({"vac", "table"}, kMoveAndWait));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robots, (std::vector<ObjectId>{object(*p, "vac"), object(*p, "table")}));
  EXPECT_EQ(p->robot_count(), 2u);
  EXPECT_TRUE(p->several_robots());
  EXPECT_EQ(p->human_count(), 1u);  // robots are no humans
}

TEST(RobotsGrounding, EachGroundedActionKnowsItsRobot) {
  const auto p = problem_from_yaml(robots_file({"vac", "table"}, kMoveAndWait));
  ASSERT_TRUE(p);
  // Schemas in file order, the first parameter (the robot) varying slowest.
  EXPECT_EQ(action_names(*p), (std::vector<std::string>{"move(vac,a)", "move(vac,b)", "move(vac,c)", "move(table,a)",
                                                        "move(table,b)", "move(table,c)", "wait(vac)", "wait(table)"}));
  EXPECT_EQ(action_robots(*p), (Indexes{0, 0, 0, 1, 1, 1, 0, 1}));
  // The robot is an argument like any other: move(table, b) sets robot-in(table).
  const Action& move = p->robot_actions.at(4);
  const TermId target = move.outcomes.at(0).effects.at(0).target;
  ASSERT_EQ(p->pool.term(target).op, TermOp::Slot);
  EXPECT_EQ(p->slots[static_cast<std::size_t>(p->pool.term(target).a)].name, "robot-in(table)");
}

TEST(RobotsGrounding, AnActionWhosePreconditionIsFalseForARobotIsDroppedForItAlone) {
  // The table cannot clean: its instances ground to a false precondition and are left out; the
  // others keep their robot.
  const auto p = problem_from_yaml(robots_file(
      {"vac", "table"},
      "  - {action: \"clean(r: robot, x: room)\", precondition: \"r = vac\", duration: 10}\n"
      "  - {action: \"wait(r: robot)\", duration: 1}\n"));
  ASSERT_TRUE(p);
  EXPECT_EQ(action_names(*p),
            (std::vector<std::string>{"clean(vac,a)", "clean(vac,b)", "clean(vac,c)", "wait(vac)", "wait(table)"}));
  EXPECT_EQ(action_robots(*p), (Indexes{0, 0, 0, 0, 1}));
}

TEST(RobotsGrounding, OneDeclaredRobotIsTheOneRobotModel) {
  const auto p = problem_from_yaml(robots_file({"rob"}, kMoveAndWait));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robots, (std::vector<ObjectId>{object(*p, "rob")}));
  EXPECT_EQ(p->robot_count(), 1u);
  EXPECT_FALSE(p->several_robots());
  EXPECT_EQ(action_names(*p), (std::vector<std::string>{"move(rob,a)", "move(rob,b)", "move(rob,c)", "wait(rob)"}));
  EXPECT_EQ(action_robots(*p), (Indexes{0, 0, 0, 0}));
}

TEST(RobotsGrounding, WithoutATypeRobotThereIsTheImplicitRobot) {
  // The paper's model: no robot objects, actions with no robot parameter, all of the one robot.
  const auto p = problem_from_yaml(
      "problem: implicit\n"
      "types: {room: {}}\n"
      "objects: {room: [a, b]}\n"
      "functions: {robot-in: room}\n"
      "robot-actions:\n"
      "  - {action: \"move(to: room)\", duration: 2, effects: [\"robot-in := to\"]}\n"
      "  - {action: wait, duration: 1}\n"
      "initial-state: {robot-in: a}\n"
      "goals: [{name: g, formula: \"robot-in = b\", weight: 1}]\n");
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->robots.empty());
  EXPECT_EQ(p->robot_count(), 1u);
  EXPECT_FALSE(p->several_robots());
  EXPECT_EQ(action_names(*p), (std::vector<std::string>{"move(a)", "move(b)", "wait"}));
  EXPECT_EQ(action_robots(*p), (Indexes{0, 0, 0}));
}

TEST(RobotsGrounding, ATypeRobotWithoutObjectsDeclaresNoRobot) {
  // `robot: {}` with no objects is the implicit robot too: actions need no robot parameter.
  const auto p = problem_from_yaml(
      "problem: empty\n"
      "types: {room: {}, robot: {}}\n"
      "objects: {room: [a, b]}\n"
      "functions: {robot-in: room}\n"
      "robot-actions:\n"
      "  - {action: wait, duration: 1}\n"
      "initial-state: {robot-in: a}\n"
      "goals: [{name: g, formula: \"robot-in = a\", weight: 1}]\n");
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->robots.empty());
  EXPECT_EQ(p->robot_count(), 1u);
  EXPECT_EQ(action_names(*p), (std::vector<std::string>{"wait"}));
}

/// A vacuum and a table, each of its own subtype of `robot`; the objects declared `first` type
/// first. Each robot type has its own actions, and a wait is written once for any robot.
std::string subtypes(bool table_first) {
  const std::string vacuum = "  vacuum: [vac]\n";
  const std::string table = "  table: [tab]\n";
  return "problem: subtypes\n"
         "types:\n"
         "  room: {}\n"
         "  vacuum: {}\n"
         "  table: {}\n"
         "  robot: {includes: [vacuum, table]}\n"
         "objects:\n"
         "  room: [a, b]\n" +
         (table_first ? table + vacuum : vacuum + table) +
         "functions:\n"
         "  robot-in(robot): room\n"
         "  dirt(room): int 0..1\n"
         "robot-actions:\n"
         "  - {action: \"clean(v: vacuum, x: room)\", duration: 10, effects: [\"dirt(x) := 0\"]}\n"
         "  - {action: \"carry(t: table, to: room)\", duration: 2, effects: [\"robot-in(t) := to\"]}\n"
         "  - {action: \"wait(r: robot)\", duration: 1}\n"
         "initial-state: {robot-in(vac): a, robot-in(tab): b}\n"
         "goals: [{name: g, formula: \"dirt(a) = 0\", weight: 1}]\n";
}

TEST(RobotsGrounding, ASubtypeOfRobotIsARobotsType) {
  const auto p = problem_from_yaml(subtypes(false));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robots, (std::vector<ObjectId>{object(*p, "vac"), object(*p, "tab")}));
  EXPECT_EQ(action_names(*p),
            (std::vector<std::string>{"clean(vac,a)", "clean(vac,b)", "carry(tab,a)", "carry(tab,b)", "wait(vac)",
                                      "wait(tab)"}));
  EXPECT_EQ(action_robots(*p), (Indexes{0, 0, 1, 1, 0, 1}));
}

TEST(RobotsGrounding, RobotsOfSeveralTypesAreInObjectDeclarationOrder) {
  // The order of `robot`'s objects is the order the objects are declared in, whatever the order
  // of the types in `types:` and `includes:`.
  const auto p = problem_from_yaml(subtypes(true));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->robots, (std::vector<ObjectId>{object(*p, "tab"), object(*p, "vac")}));
  EXPECT_EQ(action_names(*p),
            (std::vector<std::string>{"clean(vac,a)", "clean(vac,b)", "carry(tab,a)", "carry(tab,b)", "wait(tab)",
                                      "wait(vac)"}));
  EXPECT_EQ(action_robots(*p), (Indexes{1, 1, 0, 0, 0, 1}));
}

TEST(RobotsGrounding, FormulasQuantifyOverRobots) {
  const auto p = problem_from_yaml(robots_file(
      {"vac", "table"}, kMoveAndWait,
      "constraints:\n"
      "  - {name: apart, formula: \"forall r in robot: robot-in(r) != human-in\"}\n"));
  ASSERT_TRUE(p);
  const std::string c = p->formula_text(p->constraint);
  EXPECT_NE(c.find("robot-in(vac)"), std::string::npos) << c;
  EXPECT_NE(c.find("robot-in(table)"), std::string::npos) << c;
}

TEST(RobotsGrounding, TheShippedExamplesGroundTheirRobots) {
  const auto three = problem_from_yaml(
      "include: " + testing::source_path("scenarios/three-rooms/two-robots.yaml") + "\n");
  ASSERT_TRUE(three);
  EXPECT_EQ(three->robots, (std::vector<ObjectId>{object(*three, "v1"), object(*three, "v2")}));
  const auto peis = problem_from_yaml(
      "include: " + testing::source_path("scenarios/peis-home/two-residents-two-robots.yaml") + "\n");
  ASSERT_TRUE(peis);
  EXPECT_EQ(peis->robots, (std::vector<ObjectId>{object(*peis, "vac"), object(*peis, "table")}));
  EXPECT_EQ(peis->human_count(), 2u);
  for (const Action& a : peis->robot_actions) {
    // vacuum-* actions are the vacuum's, table-* the table's; robot-wait is each robot's own.
    const std::string robot = peis->objects[static_cast<std::size_t>(peis->robots.at(static_cast<std::size_t>(a.robot)))];
    if (a.name.rfind("vacuum-", 0) == 0) {
      EXPECT_EQ(robot, "vac") << a.name;
    }
    if (a.name.rfind("table-", 0) == 0) {
      EXPECT_EQ(robot, "table") << a.name;
    }
    EXPECT_NE(a.name.find("(" + robot), std::string::npos) << a.name;
  }
}

}  // namespace
}  // namespace cohabit::planner
