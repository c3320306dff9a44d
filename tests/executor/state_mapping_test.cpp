#include "executor/state_mapping.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "executor/command_binding.h"
#include "executor/controller_support.h"
#include "tests/executor/three_rooms_problem.h"
#include "tests/planner/yaml_problem.h"
#include "tests/sim/homes.h"

namespace cohabit::executor {
namespace {

using planner::testing::problem_from_yaml;

constexpr const char* kDrinkProblem = R"yaml(
problem: drinks
types:
  room: {}
  location: {includes: [room]}
objects:
  room: [r1, r2]
  location: [dock]
functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..3
  human-wants-drink: bool
  robot-has-drink: bool
robot-actions:
  - action: robot-wait
    duration: 1
initial-state:
  robot-in: r1
  human-in: r2
  dirt(r1): 2
  dirt(r2): 2
  human-wants-drink: false
  robot-has-drink: true
goals:
  - {name: g, formula: "dirt(r1) = 0", weight: 1}
)yaml";

planner::Value slot_value(const planner::Problem& p, const std::vector<planner::Value>& s, const std::string& name) {
  for (std::size_t i = 0; i < p.slots.size(); ++i)
    if (p.slots[i].name == name) return s[i];
  ADD_FAILURE() << "no slot " << name;
  return -1;
}

TEST(StateMapping, ReadsRoomsDockDirtAndDrink) {
  auto p = problem_from_yaml(kDrinkProblem);
  ASSERT_TRUE(p);
  sim::HomeSimDef def;  // default world: human in r1, robot on the dock (in r2)
  sim::HomeState st = sim::HomeState::for_plan(sim::test::three_rooms());
  st.dirt["r1"] = 1.4;  // rounds to 1
  st.dirt["r2"] = 7.0;  // clamps to the range's 3
  st.dirt["r3"] = 5.0;  // r3 is no object: ignored
  st.human_wants_drink = true;
  def.initial_state = st;
  sim::HomeSim sim(sim::test::three_rooms(), def);
  const auto s = planner_state(*p, sim, StateMapping{}, p->initial_states.front().values);
  EXPECT_EQ(p->objects[static_cast<std::size_t>(slot_value(*p, s, "robot-in"))], "dock");
  EXPECT_EQ(p->objects[static_cast<std::size_t>(slot_value(*p, s, "human-in"))], "r1");
  EXPECT_EQ(slot_value(*p, s, "dirt(r1)"), 1);
  EXPECT_EQ(slot_value(*p, s, "dirt(r2)"), 3);
  EXPECT_EQ(slot_value(*p, s, "human-wants-drink"), 1);
  EXPECT_EQ(slot_value(*p, s, "robot-has-drink"), 0);  // the drink is still in the fridge
}

TEST(StateMapping, RobotOffTheDockIsInItsRoom) {
  auto p = problem_from_yaml(test::kThreeRoomsVacuum);
  ASSERT_TRUE(p);
  sim::HomeSim sim(sim::test::three_rooms(), test::three_rooms_def({}));
  sim.start();
  bool done = false;
  sim.robot().go_to("r1", [&](bool ok, const std::string&) { done = ok; });
  sim.run_until(5 * 60'000);
  ASSERT_TRUE(done);
  const auto s = planner_state(*p, sim, StateMapping{}, p->initial_states.front().values);
  EXPECT_EQ(p->objects[static_cast<std::size_t>(slot_value(*p, s, "robot-in"))], "r1");
  EXPECT_EQ(p->objects[static_cast<std::size_t>(slot_value(*p, s, "human-in"))], "r3");
  EXPECT_EQ(slot_value(*p, s, "dirt(r1)"), 1);
}

TEST(StateMapping, MissingVariablesAreSkippedAndDefaultsKept) {
  auto p = problem_from_yaml(test::kThreeRoomsVacuum);
  ASSERT_TRUE(p);
  sim::HomeSim sim(sim::test::three_rooms(), test::three_rooms_def({}));
  StateMapping m;
  m.dirt = "no-such-function";  // dirt is then not read: the defaults stay
  std::vector<planner::Value> defaults = p->initial_states.front().values;
  const auto s = planner_state(*p, sim, m, defaults);
  EXPECT_EQ(slot_value(*p, s, "dirt(r3)"), 0);
  EXPECT_EQ(slot_value(*p, s, "dirt(r1)"), 1);
  EXPECT_THROW((void)planner_state(*p, sim, m, {}), std::invalid_argument);
}

TEST(CommandBinding, DefaultRules) {
  auto p = problem_from_yaml(test::kThreeRoomsVacuum);
  ASSERT_TRUE(p);
  const CommandBinding binding;
  const auto all = binding.bind_all(*p);
  ASSERT_EQ(all.size(), p->robot_actions.size());
  bool saw_dock = false;
  bool saw_clean = false;
  for (const RobotCommand& c : all) {
    if (c.action_name == "robot-move(dock)") {
      saw_dock = true;
      EXPECT_EQ(c.kind, CommandKind::go_to);
      EXPECT_EQ(c.argument, "dock");
      EXPECT_EQ(c.nominal, 2);
    }
    if (c.action_name == "robot-move(r3)") {
      EXPECT_EQ(c.argument, "r3");
    }
    if (c.action_name == "robot-clean(r1)") {
      saw_clean = true;
      EXPECT_EQ(c.kind, CommandKind::clean);
      EXPECT_EQ(c.argument, "r1");
    }
    if (c.action_name == "robot-wait") {
      EXPECT_EQ(c.kind, CommandKind::wait);
    }
  }
  EXPECT_TRUE(saw_dock);
  EXPECT_TRUE(saw_clean);
}

TEST(CommandBinding, ADeclaredRobotIsTheActorNotTheTarget) {
  // With one declared robot (D6) every robot action names it first: `robot-move(rob,r1)` still
  // drives to r1, as `robot-move(r1)` does without the type robot.
  std::string text = test::kThreeRoomsVacuum;
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("types:\n", "types:\n  robot: {}\n");
  replace("objects:\n", "objects:\n  robot: [rob]\n");
  replace("\"robot-move(to: location)\"", "\"robot-move(b: robot, to: location)\"");
  replace("\"robot-clean(r: room)\"", "\"robot-clean(b: robot, r: room)\"");
  replace("action: robot-wait", "action: \"robot-wait(b: robot)\"");
  auto p = problem_from_yaml(text);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->robots.size(), 1u);
  bool saw_move = false, saw_clean = false;
  for (const RobotCommand& c : CommandBinding{}.bind_all(*p)) {
    if (c.action_name == "robot-move(rob,r1)") {
      saw_move = true;
      EXPECT_EQ(c.kind, CommandKind::go_to);
      EXPECT_EQ(c.argument, "r1");
    }
    if (c.action_name == "robot-move(rob,dock)") {
      EXPECT_EQ(c.argument, "dock");
    }
    if (c.action_name == "robot-clean(rob,r1)") {
      saw_clean = true;
      EXPECT_EQ(c.argument, "r1");
    }
  }
  EXPECT_TRUE(saw_move);
  EXPECT_TRUE(saw_clean);
}

TEST(CommandBinding, ParsesNames) {
  const ActionName n = parse_action_name("robot-carry(box, r2)");
  EXPECT_EQ(n.schema, "robot-carry");
  ASSERT_EQ(n.args.size(), 2u);
  EXPECT_EQ(n.args[1], "r2");
  EXPECT_TRUE(parse_action_name("robot-stay").args.empty());
}

TEST(CommandBinding, UnknownActionIsAnErrorNamingIt) {
  std::string yaml = test::kThreeRoomsVacuum;
  yaml.replace(yaml.find("action: robot-wait"), 18, "action: robot-dance");
  auto p = problem_from_yaml(yaml);
  ASSERT_TRUE(p);
  try {
    (void)CommandBinding{}.bind_all(*p);
    ADD_FAILURE() << "no BindError";
  } catch (const BindError& e) {
    EXPECT_NE(std::string(e.what()).find("robot-dance"), std::string::npos) << e.what();
  }
  // An override binds it.
  const CommandBinding with({{"robot-dance", {CommandKind::wait, 0}}});
  const auto all = with.bind_all(*p);
  EXPECT_EQ(all.back().kind, CommandKind::wait);
  // An override can also pick another parameter, and a missing one is an error.
  const CommandBinding bad({{"robot-clean", {CommandKind::clean, 1}}});
  EXPECT_THROW((void)bad.bind_all(*p), BindError);
}

TEST(ControllerSupport, WithOneDeclaredRobotItsPlaceIsItsRobotInSlot) {
  // One declared robot whose robot-in takes it as a parameter (D6): the one-robot controller's
  // guards judge a move by putting robot 0 at the move's end (with_robot_at); without the robot
  // the 0-ary robot-in the mapping looks for does not exist, and the state would stay as it is.
  std::string text = test::kThreeRoomsVacuum;
  auto replace_all = [&](const std::string& from, const std::string& to) {
    std::size_t at = 0;
    bool found = false;
    while ((at = text.find(from, at)) != std::string::npos) {
      text.replace(at, from.size(), to);
      at += to.size();
      found = true;
    }
    ASSERT_TRUE(found) << from;
  };
  replace_all("types:\n", "types:\n  robot: {}\n");
  replace_all("objects:\n", "objects:\n  robot: [rob]\n");
  replace_all("robot-in: location", "robot-in(robot): location");
  replace_all("robot-in", "robot-in(b)");
  replace_all("robot-in(b)(robot): location", "robot-in(robot): location");
  replace_all("\"robot-move(to: location)\"", "\"robot-move(b: robot, to: location)\"");
  replace_all("\"robot-clean(r: room)\"", "\"robot-clean(b: robot, r: room)\"");
  replace_all("action: robot-wait", "action: \"robot-wait(b: robot)\"");
  replace_all("  robot-in(b): dock\n", "  robot-in(rob): dock\n");
  replace_all("(robot-in(b)=r)", "(robot-in(rob)=r)");
  replace_all("robot-in(b) = dock and", "robot-in(rob) = dock and");
  replace_all("formula: \"robot-in(b) = dock\"", "formula: \"robot-in(rob) = dock\"");
  auto p = problem_from_yaml(text);
  ASSERT_TRUE(p) << text;
  ASSERT_EQ(p->robots.size(), 1u);
  const StateMapping m;
  const std::vector<planner::Value> start = p->initial_states.front().values;
  const std::vector<planner::Value> moved = with_robot_at(*p, m, start, 0, "r3");
  EXPECT_NE(moved, start);
  EXPECT_EQ(with_robot_at(*p, m, start, std::nullopt, "r3"), start);
  // Her in r3: the robot at r3 breaks never-in-the-same-room, at the dock it does not.
  EXPECT_TRUE(breaks_constraint(*p, m, start, 0, "r3", 0, "r3"));
  EXPECT_FALSE(breaks_constraint(*p, m, start, 0, "r3", 0, "dock"));
  EXPECT_FALSE(breaks_constraint(*p, m, start, 0, "r3", std::nullopt, "r3"));  // the slip the controller avoids
}

}  // namespace
}  // namespace cohabit::executor
