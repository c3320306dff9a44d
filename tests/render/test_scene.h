// A fixed Scene of the PEIS-Home for the render tests: every part of a frame present (dirt in
// one room, an appliance on, a lit and a quiet sensor, the robot, the human, the dock, agendas
// in the panel) at positions the tests know, so they can check pixels there.
#pragma once

#include <numbers>

#include "render/scene.h"
#include "tests/sim/homes.h"

namespace cohabit::render::test {

/// The floor plan every test scene points at.
inline const sim::FloorPlan& peis_plan() {
  static const sim::FloorPlan plan = sim::test::peis_home();
  return plan;
}

/// Where the scene's sensors are: a lit one in the kitchen, a quiet one in the bedroom.
inline constexpr sim::Vec2 kLitSensor{11.0, 4.0};
/// The quiet sensor.
inline constexpr sim::Vec2 kQuietSensor{0.8, 4.6};
/// A bare floor spot in the bedroom: no furniture, label, dirt or agent near it (the labels are
/// laid out around the furniture, render/map_layout.h: the room's name sits low on the left,
/// beside the bed, so the spot is right of it, below the bed and left of the wardrobe).
inline constexpr sim::Vec2 kBedroomFloor{2.6, 4.5};
/// Where the robot is (heading +x, so its heading line runs to the right of the centre).
inline constexpr sim::Vec2 kRobotAt{7.5, 2.5};
/// Where the human is.
inline constexpr sim::Vec2 kHumanAt{3.0, 2.0};

/// The fixed scene.
inline Scene fixed_scene() {
  Scene s;
  s.plan = &peis_plan();
  s.title = "peis-morning (render test)";
  s.clock_ms = (1 * 3600 + 23 * 60 + 45) * 1000;
  for (const sim::Room& r : s.plan->rooms) s.dirt[r.name] = 0.0;
  s.dirt["kitchen"] = 2.0;
  s.appliances_on.insert("tv");
  s.robot = {kRobotAt, 0.0, 0.17, "robot-move(kitchen)", 0.8};
  s.human = {kHumanAt, 0.25, "relax"};
  s.dock = s.plan->dock->position;
  s.sensors = {{"pir-kitchen", "motion", kLitSensor, true}, {"pir-bedroom", "motion", kQuietSensor, false},
               {"mat-bed", "pressure", {2.0, 6.8}, false}, {"tv-power", "appliance", {3.0, 3.7}, true}};
  s.panel.agendas = {{"A1", 0.7}, {"A2", 0.3}};
  s.panel.recognizer_status = "";
  s.panel.policy_node = "node 17: robot-move(kitchen)";
  s.panel.extra_lines = {"outcome: running"};
  return s;
}

}  // namespace cohabit::render::test
