// The one-robot controller's look (executor/policy_look.cpp): every 2 s while the robot cleans,
// waits, or waits before its move's drive, it leaves the room she is believed to have come into.
// The seeds are PEIS-Home mornings (scenarios/peis-home/morning.yaml) with the hmm recognizer,
// the monitor, sensor noise 0 (unless said) and activity durations drawn from N(d, (0.4 d)^2),
// agenda A1 (unless said).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/loader/scenario_loader.h"
#include "executor/episode.h"

namespace cohabit::executor {
namespace {

struct Morning {
  EpisodeResult result;
  std::vector<sim::Event> events;  ///< the controller's and the robot's
};

Morning morning(std::uint64_t seed, ControllerKind controller = ControllerKind::human_aware, double noise = 0,
                const std::string& agenda = "A1") {
  planner::Diagnostics diags;
  auto bundle = app::load_scenario_bundle(std::string(COHABIT_SOURCE_DIR) + "/scenarios/peis-home/morning.yaml", diags);
  EXPECT_TRUE(bundle.has_value()) << diags.format();
  if (!bundle) return {};
  const Scenario scenario{bundle->scenario.name, *bundle->problem, bundle->plan, bundle->scenario.def,
                          bundle->scenario.until_minutes, bundle->scenario.clock_minutes};
  EpisodeOptions options;
  options.controller = controller;
  options.seed = seed;
  options.noise = noise;
  options.sigma = 0.4;
  options.true_agenda = agenda;
  Episode e(scenario, options);
  e.start();
  while (!e.finished()) e.step();
  Morning run{e.result(), {}};
  for (const sim::Event& ev : e.sim().log().events())
    if (ev.who == "controller" || ev.who == "robot") run.events.push_back(ev);
  return run;
}

/// The first event of `kind`, or nullptr.
const sim::Event* first(const Morning& r, const std::string& kind) {
  for (const sim::Event& e : r.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

// She sits down in the living room at 65:15 while the robot cleans it (until 68:00). The clean
// used to run to its end beside her, and the replanned move out then waited before it drove:
// 193 s of violation. Now the look cuts the clean the moment she is placed there, the robot
// leaves, and the plan from the room it reaches cleans the living room again later.
TEST(PolicyLook, ACleanWhereSheComesInIsCutAndTheRobotLeaves) {
  const Morning r = morning(8472196415647795960ULL);
  const sim::Event* cut = first(r, "controller-cut");
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->detail("action"), "robot-clean(livingroom)");
  EXPECT_EQ(cut->detail("human_room"), "livingroom");
  EXPECT_GT(std::stoll(cut->detail("left_ms")), 0);
  // The clean ends there, interrupted, and the escape drives off at the same instant.
  bool interrupted = false;
  bool drove = false;
  for (const sim::Event& e : r.events) {
    if (e.time != cut->time) continue;
    interrupted |= e.kind == "robot-command-end" && e.detail("command") == "clean" && e.detail("why") == "interrupted";
    drove |= e.kind == "robot-command-start" && e.detail("command") == "go-to";
  }
  EXPECT_TRUE(interrupted);
  EXPECT_TRUE(drove);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_EQ(r.result.success_degree, 1.0);  // the living room cleaned after all
  EXPECT_LE(r.result.constraint_violation_seconds, 20);  // the drive out, no more
}

// She walks into the hall where the robot waits before its drive to the living room. The robot
// used to wait there beside her until the drive could end on the planner's minute (66 s of
// violation); the living room is safe, so it drives now and waits there instead.
TEST(PolicyLook, AboutToDriveItTakesItsOwnMoveEarly) {
  const Morning r = morning(13136485273326839931ULL);
  const sim::Event* early = first(r, "controller-escape");
  ASSERT_NE(early, nullptr);
  EXPECT_EQ(early->detail("early"), "true");
  EXPECT_EQ(early->detail("from"), "hall");
  EXPECT_EQ(early->detail("to"), "livingroom");
  EXPECT_EQ(early->detail("human_room"), "hall");
  EXPECT_EQ(first(r, "controller-cut"), nullptr);  // the plan goes on: nothing was cut
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_EQ(r.result.success_degree, 1.0);
  EXPECT_LE(r.result.constraint_violation_seconds, 20);
}

// Noise 1: she comes out of the living room into the hall the robot is cleaning, and stands
// between it and the door it would leave by. The escape to the living room was blocked: it waited
// 10 s and left by the bathroom (before that look, it replanned every 3 s, robot cost 51). Now
// the drive goes around her (sim/sidestep.h) and reaches the living room.
TEST(PolicyLook, AnEscapeSheStandsInTheWayOfGoesAroundHer) {
  const Morning r = morning(17725432339062670609ULL, ControllerKind::human_aware, 1.0);
  const sim::Event* cut = first(r, "controller-cut");
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->detail("action"), "robot-clean(hall)");
  const sim::Event* escape = first(r, "controller-escape");
  ASSERT_NE(escape, nullptr);
  EXPECT_EQ(escape->detail("action"), "robot-move(livingroom)");
  const sim::Event* around = first(r, "robot-sidestep");
  ASSERT_NE(around, nullptr);
  EXPECT_GT(around->time, escape->time);
  EXPECT_EQ(first(r, "controller-escape-blocked"), nullptr);
  const sim::Event* arrived = nullptr;
  for (const sim::Event& e : r.events)
    if (e.kind == "robot-command-end" && e.time > around->time) {
      arrived = &e;
      break;
    }
  ASSERT_NE(arrived, nullptr);
  EXPECT_EQ(arrived->detail("ok"), "true");
  EXPECT_EQ(arrived->detail("room"), "livingroom");
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_LE(r.result.robot_cost, 25.0);
  EXPECT_LE(r.result.constraint_violation_seconds, 25);  // 28 s when it left by the bathroom
}

// Noise 2, agenda A2: the recognizer has her in the kitchen the robot waits in while she stands
// in the middle of the hall, the room it escapes to. A drive can go around her, not onto the
// spot she stands on: the escape is blocked. It used to replan at once, adopt a plan that
// escaped the same way and be blocked again, every 3 s. Now it gives her 10 s and leaves the
// other way.
TEST(PolicyLook, AnEscapeSheBlocksWaitsThenLeavesAnotherWay) {
  const Morning r = morning(60, ControllerKind::human_aware, 2.0, "A2");
  const sim::Event* cut = first(r, "controller-cut");
  ASSERT_NE(cut, nullptr);
  const sim::Event* blocked = first(r, "controller-escape-blocked");
  ASSERT_NE(blocked, nullptr);
  std::vector<std::string> escapes;
  std::size_t replans_while_blocked = 0;
  for (const sim::Event& e : r.events) {
    if (e.time < cut->time || e.time > blocked->time + 10'000) continue;
    if (e.kind == "controller-escape") escapes.push_back(e.detail("action"));
    replans_while_blocked += e.kind == "replan";
  }
  EXPECT_EQ(escapes, (std::vector<std::string>{"robot-move(hall)", "robot-move(livingroom)"}));
  EXPECT_EQ(replans_while_blocked, 0u);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
}

// Agenda A2, noise 0: she walks into the hall at 265:55 and stays 54 s while the robot waits at
// the dock, a spot in the hall. The dock's one move is into the hall she is in, so no escape was
// found and the robot sat beside her for 58 s. Now it drives through the hall to a room that
// keeps every constraint, in one go (`through`), and plans from there.
TEST(PolicyLook, FromTheDockItEscapesThroughHerRoom) {
  const Morning r = morning(1395872310677105682ULL, ControllerKind::human_aware, 0.0, "A2");
  const sim::Event* escape = nullptr;
  for (const sim::Event& e : r.events)
    if (e.kind == "controller-escape" && !e.detail("through").empty()) {
      escape = &e;
      break;
    }
  ASSERT_NE(escape, nullptr);
  EXPECT_EQ(escape->detail("through"), "hall");
  EXPECT_EQ(escape->detail("human_room"), "hall");
  EXPECT_NE(escape->detail("action"), "robot-move(hall)");
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_LE(r.result.constraint_violation_seconds, 15);  // 58 s when it stayed
}

// Agenda A2, noise 1: at 306:20 the recognizer has her in the hall (she is at lunch in the
// kitchen) while the robot waits at the dock for the end of the morning. It escapes through the
// hall; from the living room no plan is worth anything (her agenda cannot be completed before the
// horizon any more), so it used to wait there for a plan until the end, away from the dock: the
// run failed its back-at-dock goal. Now, once the dock is safe again, it drives back and waits
// out its action where the plan had it.
TEST(PolicyLook, AWaitItLeftForHerIsTakenUpAgainWhenNoPlanIsBetter) {
  const Morning r = morning(2699677478211242619ULL, ControllerKind::human_aware, 1.0, "A2");
  const sim::Event* escape = nullptr;
  const sim::Event* back = nullptr;
  for (const sim::Event& e : r.events) {
    if (e.kind == "controller-escape" && escape == nullptr) escape = &e;
    if (e.kind == "controller-escape-back") back = &e;
  }
  ASSERT_NE(escape, nullptr);
  ASSERT_NE(back, nullptr);
  EXPECT_GT(back->time, escape->time);
  EXPECT_EQ(back->detail("to"), "dock");
  EXPECT_EQ(back->detail("node"), escape->detail("node"));
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_DOUBLE_EQ(r.result.success_degree, 1.0);
}

// The first policy alone is not guarded: it does not look.
TEST(PolicyLook, TheFirstPolicyAloneDoesNotLook) {
  const Morning r = morning(8472196415647795960ULL, ControllerKind::no_monitor);
  EXPECT_EQ(first(r, "controller-cut"), nullptr);
  EXPECT_EQ(first(r, "controller-escape"), nullptr);
}

}  // namespace
}  // namespace cohabit::executor
