// What one frame of the simulated home shows, as plain data.
//
// The renderer never looks at the simulation itself: each frame the app (app/frames.cpp) copies
// what is to be drawn out of the HomeSim, the policy controller and (later) the recognizer into a
// Scene, and render::Renderer::draw_frame() turns the Scene into pixels. Data flows one way,
// app -> Scene -> pixels, so render/ depends on sim/ only for the floor plan and the geometry
// types, and a test can build any Scene it likes in a few lines of C++.
//
// Units are the simulation's: metres (x to the right, y up) and milliseconds.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/event_queue.h"
#include "sim/floor_plan.h"
#include "sim/geometry.h"

namespace cohabit::render {

/// One sensor of the home, as it should look now.
struct SensorView {
  std::string name;     ///< e.g. "pir-kitchen"; drawn as a small label
  std::string kind;     ///< "motion", "pressure", "contact" or "appliance" (decides the symbol)
  sim::Vec2 position;   ///< where it is mounted, metres
  bool lit = false;     ///< true while it fires
};

/// A robot.
struct RobotView {
  sim::Vec2 position;    ///< centre, metres
  double heading = 0.0;  ///< radians counter-clockwise from +x
  double radius = 0.17;  ///< disc radius, metres
  std::string action;    ///< what it is doing, e.g. "robot-clean(kitchen)"
  double battery = 1.0;  ///< charge, 0..1
  /// Shown as the robot's label when there are several robots; "" otherwise. (Initialized with
  /// {} so that the five-value brace initializations of a one-robot scene stay warning-free.)
  std::string name{};
};

/// The human.
struct HumanView {
  sim::Vec2 position;    ///< centre, metres
  double radius = 0.25;  ///< disc radius, metres
  std::string activity;  ///< the current activity's name, "" when idle
};

/// The side panel: what the robot believes and where it is in its policy.
struct PanelView {
  /// Recognized agendas with their probabilities, most likely first (empty: none recognized).
  std::vector<std::pair<std::string, double>> agendas;
  /// Shown instead of the agendas when there are none, e.g. "no recognizer".
  std::string recognizer_status = "no recognizer";
  /// The policy's current node, e.g. "node 12: robot-clean(kitchen)".
  std::string policy_node;
  /// Further lines of text shown at the bottom of the panel, in order.
  std::vector<std::string> extra_lines;
};

/// Everything one frame shows.
struct Scene {
  /// The home; must be set (and outlive the Scene) for the map to be drawn.
  const sim::FloorPlan* plan = nullptr;
  /// Shown in the header, e.g. the scenario's name.
  std::string title;
  /// The simulated clock, milliseconds since the start of the run.
  sim::SimTime clock_ms = 0;
  /// Dirt units per room name (rooms not listed are clean).
  std::map<std::string, double, std::less<>> dirt;
  /// Names of the items (appliances) switched on.
  std::set<std::string, std::less<>> appliances_on;
  /// The robot (the first one, with several robots).
  RobotView robot;
  /// The robots after the first, in order (several robots); empty in a one-robot home.
  std::vector<RobotView> more_robots;
  /// The human.
  HumanView human;
  /// The docking station, if the home has one.
  std::optional<sim::Vec2> dock;
  /// The home's sensors (empty: none drawn).
  std::vector<SensorView> sensors;
  /// The side panel.
  PanelView panel;
};

/// The number of robots `scene` shows: Scene::robot and Scene::more_robots.
[[nodiscard]] inline std::size_t robot_count(const Scene& scene) noexcept { return 1 + scene.more_robots.size(); }

/// Robot `k` of `scene` (0: Scene::robot, then Scene::more_robots in order; k < robot_count()).
[[nodiscard]] inline const RobotView& robot_view(const Scene& scene, std::size_t k) {
  return k == 0 ? scene.robot : scene.more_robots.at(k - 1);
}

/// What the map and the panel call robot `k`: its name, or "robot", "robot 2", ... when it has
/// none (as sim::to_string(Agent) does), so that an unnamed robot among several is still told apart.
[[nodiscard]] inline std::string robot_name(const Scene& scene, std::size_t k) {
  const RobotView& r = robot_view(scene, k);
  if (!r.name.empty()) return r.name;
  return k == 0 ? "robot" : "robot " + std::to_string(k + 1);
}

/// Robot `k`'s label on the map and its line in the panel: its action ("idle" when none), after
/// "name: " when there are several robots (or it is named), so each label says whose it is.
[[nodiscard]] inline std::string robot_caption(const Scene& scene, std::size_t k) {
  const RobotView& r = robot_view(scene, k);
  const std::string action = r.action.empty() ? "idle" : r.action;
  if (robot_count(scene) == 1 && r.name.empty()) return action;
  return robot_name(scene, k) + ": " + action;
}

}  // namespace cohabit::render
