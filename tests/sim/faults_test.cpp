// Injected faults in the simulated home (sim/faults.h): each kind does what it says to the home's
// processes, logs its start and end, is validated, and a home without faults schedules nothing.
#include "sim/faults.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/home_sim.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr SimTime kMinute = 60'000;

/// The three-room home: the robot on its dock in r2, the human reading in r3 for an hour.
HomeSimDef three_rooms_def(std::vector<FaultDef> faults) {
  HomeSimDef def;
  def.agenda = {{"read", "r3", 60 * kMinute, 0.0, false, "", true}};
  def.sensors = {make_sensor(SensorKind::motion, "r1"), make_sensor(SensorKind::contact, "d12")};
  def.faults = std::move(faults);
  return def;
}

FaultDef fault(FaultKind kind, std::string target, SimTime at, SimTime duration) {
  FaultDef f;
  f.kind = kind;
  f.target = std::move(target);
  f.at_ms = at;
  f.duration_ms = duration;
  return f;
}

TEST(Faults, ABlockedDoorLeavesNoRouteUntilItOpens) {
  HomeSim sim(test::three_rooms(), three_rooms_def({fault(FaultKind::block_door, "d12", kMinute, 5 * kMinute)}));
  sim.start();
  std::vector<std::string> why;
  sim.run_until(2 * kMinute);
  sim.robot().go_to("r1", [&](bool, std::string w) { why.push_back(w); });
  sim.run_until(7 * kMinute);
  sim.robot().go_to("r1", [&](bool ok, std::string w) { why.push_back(ok ? "ok" : w); });
  sim.run_until(10 * kMinute);
  EXPECT_EQ(why, (std::vector<std::string>{"no route", "ok"}));
  ASSERT_EQ(sim.log().of_kind("fault-start").size(), 1u);
  EXPECT_EQ(sim.log().of_kind("fault-start")[0].time, kMinute);
  EXPECT_EQ(sim.log().of_kind("fault-start")[0].detail("door"), "d12");
  ASSERT_EQ(sim.log().of_kind("fault-end").size(), 1u);
  EXPECT_EQ(sim.log().of_kind("fault-end")[0].time, 6 * kMinute);
  EXPECT_EQ(sim.faults().records()[0].ended_ms, 6 * kMinute);
}

TEST(Faults, ADoorClosedUnderWayStopsTheDrive) {
  HomeSim sim(test::three_rooms(), three_rooms_def({fault(FaultKind::block_door, "d12", 5'000, kMinute)}));
  sim.start();
  std::string why = "none";
  sim.robot().go_to("r1", [&](bool ok, std::string w) { why = ok ? "ok" : w; });  // through d12, ~12 s
  sim.run_until(kMinute);
  EXPECT_EQ(why, "blocked");
  EXPECT_EQ(room_name_at(sim.plan(), sim.world().position(Agent::robot)), "r2");
}

TEST(Faults, StalledWheelsFailDrivesAndPauseACleanUntilTheyTurn) {
  HomeSimDef def = three_rooms_def({fault(FaultKind::stall_wheels, "", 5'000, 2 * kMinute)});
  def.initial_state = HomeState::for_plan(test::three_rooms());
  def.initial_state->dirt["r2"] = 1.0;
  HomeSim sim(test::three_rooms(), def);
  sim.start();
  std::vector<std::string> why;
  sim.robot().go_to("r1", [&](bool ok, std::string w) { why.push_back(ok ? "ok" : w); });
  sim.run_until(10'000);
  sim.robot().go_to("r1", [&](bool ok, std::string w) { why.push_back(ok ? "ok" : w); });
  sim.run_until(20'000);
  EXPECT_EQ(why, (std::vector<std::string>{"wheels stalled", "wheels stalled"}));
  // A clean begun while stalled takes its ten minutes from when the wheels turn again (2:05).
  SimTime cleaned = -1;
  sim.robot().clean("r2", [&](bool ok, std::string) { cleaned = ok ? sim.now() : -2; });
  sim.run_until(20 * kMinute);
  EXPECT_EQ(cleaned, 5'000 + 2 * kMinute + 10 * kMinute);
}

TEST(Faults, ADeadSensorReportsNothingUntilItComesBack) {
  // The human starts in r1 and walks through it to r3: its PIR sees her, unless it is dead.
  const auto pir_r1_reports = [](std::vector<FaultDef> faults) {
    HomeSim sim(test::three_rooms(), three_rooms_def(std::move(faults)));
    sim.start();
    sim.run_until(9 * kMinute);
    std::size_t n = 0;
    for (const SensorReading& r : sim.sensors().readings()) n += sim.sensors().defs()[static_cast<std::size_t>(r.sensor)].name == "pir-r1";
    EXPECT_EQ(sim.sensors().dead(0), !sim.faults().defs().empty());
    return n;
  };
  EXPECT_GT(pir_r1_reports({}), 0u);
  EXPECT_EQ(pir_r1_reports({fault(FaultKind::kill_sensor, "pir-r1", 0, 10 * kMinute)}), 0u);
  HomeSim sim(test::three_rooms(), three_rooms_def({fault(FaultKind::kill_sensor, "pir-r1", 0, 10 * kMinute)}));
  sim.start();
  sim.run_until(11 * kMinute);
  EXPECT_FALSE(sim.sensors().dead(0));
  ASSERT_EQ(sim.log().of_kind("fault-end").size(), 1u);
  EXPECT_EQ(sim.log().of_kind("fault-end")[0].time, 10 * kMinute);
}

TEST(Faults, TheHumanLingersInTheCurrentActivity) {
  HomeSim sim(test::three_rooms(), three_rooms_def({fault(FaultKind::human_lingers, "", 10 * kMinute, 30 * kMinute)}));
  sim.start();
  sim.run_until(3 * 60 * kMinute);
  const std::vector<Event> ends = sim.log().of_kind("activity-end");
  ASSERT_EQ(ends.size(), 1u);
  const std::vector<Event> over = sim.log().of_kind("fault-end");
  ASSERT_EQ(over.size(), 1u);
  EXPECT_EQ(over[0].time, ends[0].time);
  EXPECT_GT(ends[0].time, 90 * kMinute);  // an hour's read, begun after a walk, 30 min longer
  EXPECT_EQ(sim.log().of_kind("fault-start")[0].detail("activity"), "read");
}

TEST(Faults, ValidationNamesTheDoorSensorAndTimes) {
  const std::vector<PlanError> errors = validate_faults(
      test::three_rooms(), {make_sensor(SensorKind::motion, "r1")},
      {fault(FaultKind::block_door, "d99", 0, kMinute), fault(FaultKind::kill_sensor, "pir-r9", 0, 0),
       fault(FaultKind::stall_wheels, "", -1, 0)});
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].message, "block-door: the home has no door 'd99'");
  EXPECT_EQ(errors[1].message, "kill-sensor: the home has no sensor 'pir-r9'");
  EXPECT_EQ(errors[2].message, "stall-wheels: the start must be from 0 to a week, got -1 ms");
  EXPECT_EQ(errors[3].message, "stall-wheels: the duration must be from 1 ms to a week, got 0 ms");
}

TEST(Faults, WithoutFaultsNothingIsScheduled) {
  // One fault is one pending event until it starts; none is none.
  HomeSim without(test::three_rooms(), three_rooms_def({}));
  HomeSim later(test::three_rooms(), three_rooms_def({fault(FaultKind::stall_wheels, "", 600 * kMinute, kMinute)}));
  without.start();
  later.start();
  EXPECT_EQ(later.queue().pending(), without.queue().pending() + 1);
  without.run_until(2 * 60 * kMinute);
  later.run_until(2 * 60 * kMinute);
  EXPECT_EQ(without.log().to_jsonl(), later.log().to_jsonl());
  EXPECT_TRUE(later.log().of_kind("fault-start").empty());
}

}  // namespace
}  // namespace cohabit::sim
