// A small vacuum problem written against the three-rooms home (tests/sim/homes.h), shared by the
// executor tests, with the helpers that build the matching simulated home.
//
// The robot starts on the dock (in r2), the human in r3; r1 is dirty. The human has tea in r3,
// then either walks to r2 to read (20 minutes in A1, 24 in A3), comes back to r3 and naps, or
// (A2) naps long in r3. The moves are observable (`human-in = to`). Robot moves follow the home's doors (no r1 <-> r3 jump,
// the dock counts as r2), so the planner's timeline never sends the robot physically through the
// human's room. The optimal policy moves to r1, cleans it, and branches on whether the human was
// seen entering r2 during the clean: in A2 it docks at once, in A1/A3 it waits in r1 until the
// human is seen back in r3.
//
// Why A3: with A1 alone the planner knows when the human will leave r2 and starts the move to the
// dock two minutes early, so that it "arrives" as the human leaves. In the planner a move's effect
// happens at its end; the controller therefore waits first and drives last (without that the
// robot would be on the dock 20 s after the start, while the human still reads in r2). A3's
// uncertain reading time also makes the policy wait for the observation, a second path to test.
#pragma once

#include <string>
#include <vector>

#include "planner/problem.h"
#include "sim/home_sim.h"
#include "tests/sim/homes.h"

namespace cohabit::executor::test {

inline constexpr const char* kThreeRoomsVacuum = R"yaml(
problem: three-rooms-vacuum
types:
  room: {}
  location: {includes: [room]}
objects:
  room: [r1, r2, r3]
  location: [dock]
functions:
  robot-in: location
  human-in: location
  dirt(room): int 0..9
robot-actions:
  - action: "robot-move(to: location)"
    precondition: "not (robot-in = to) and not (robot-in = r1 and to = r3) and not (robot-in = r3 and to = r1)"
    duration: 2
    cost: 1
    effects: ["robot-in := to"]
  - action: "robot-clean(r: room)"
    precondition: "dirt(r) > 0 and robot-in = r"
    duration: 10
    cost: 2
    effects: ["dirt(r) := dirt(r) - 1"]
  - action: robot-wait
    duration: 2
    cost: 0
human-actions:
  - action: tea
    duration: 10
  - action: "go(to: room)"
    duration: 1
    effects: ["human-in := to"]
    observe: ["human-in = to"]
  - action: read
    duration: 20
  - action: read-long
    duration: 24
  - action: nap
    duration: 10
  - action: long-nap
    duration: 30
agendas:
  - {name: A1, probability: 0.4, actions: [tea, go(r2), read, go(r3), nap]}
  - {name: A2, probability: 0.4, actions: [tea, long-nap]}
  - {name: A3, probability: 0.2, actions: [tea, go(r2), read-long, go(r3), nap]}
initial-state:
  robot-in: dock
  human-in: r3
  dirt(r1): 1
  dirt(r2): 0
  dirt(r3): 0
constraints:
  - name: never-in-the-same-room
    formula: "forall r: (not((robot-in=r)and(human-in=r)))"
  - name: the-dock-is-in-r2
    formula: "not (robot-in = dock and human-in = r2)"
goals:
  - {name: r1-clean, formula: "dirt(r1) = 0", weight: 0.5}
  - {name: docked, formula: "robot-in = dock", weight: 0.5}
require-agendas: completed
)yaml";

/// Where each human action of kThreeRoomsVacuum happens in the home.
inline std::string place_of(const std::string& action) {
  if (action == "go(r2)" || action == "read" || action == "read-long") return "r2";
  return "r3";
}

/// The sim agenda of planner agenda `agenda`: same names, the planner's durations, observable
/// where the planner action observes something.
inline std::vector<sim::Activity> sim_agenda(const planner::Problem& p, const std::string& agenda,
                                             bool walk_within_duration = true) {
  std::vector<sim::Activity> out;
  for (const planner::Agenda& a : p.agendas) {
    if (a.name != agenda) continue;
    for (const std::int32_t i : a.actions) {
      const planner::Action& h = p.human_actions[static_cast<std::size_t>(i)];
      sim::Activity act;
      act.name = h.name;
      act.place = place_of(h.name);
      act.duration = static_cast<sim::SimTime>(h.duration) * 60'000;
      act.observable = !h.observations.empty();
      act.walk_within_duration = walk_within_duration;
      out.push_back(act);
    }
  }
  return out;
}

/// The three-rooms home with the human in r3, r1 dirty and `agenda` as the human's day.
inline sim::HomeSimDef three_rooms_def(std::vector<sim::Activity> agenda) {
  const sim::FloorPlan plan = sim::test::three_rooms();
  sim::HomeSimDef def;
  def.seed = 7;
  sim::WorldDef world = sim::default_world_def(plan);
  world.human.start = sim::interior_point(plan.rooms[2].outline);  // r3
  def.world = world;
  def.agenda = std::move(agenda);
  sim::HomeState state = sim::HomeState::for_plan(plan);
  state.dirt["r1"] = 1.0;
  def.initial_state = state;
  return def;
}

}  // namespace cohabit::executor::test
