// The state of the home that is not geometry.
//
// Positions live in the physics world (sim/world.h); everything else the
// human and the robot change, and the planner's state variables will later be
// read from, lives here: how dirty each room is, the robot's battery, where
// the drink is, which appliances are on, what the human is doing and whether
// the human wants a drink.
//
// HomeState is a plain struct; the helpers below only keep its values in
// range (dirt never negative, battery in [0, 1]) and give names to the drink's
// whereabouts. The processes (sim/human.h, sim/robot.h) are its only writers.
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sim/floor_plan.h"

namespace cohabit::sim {

/// Where the (one) drink is.
enum class DrinkAt {
  fridge,    ///< still in the fridge
  robot,     ///< carried by the robot
  delivered  ///< handed to the human
};

/// "fridge", "robot" or "delivered".
[[nodiscard]] constexpr std::string_view to_string(DrinkAt at) noexcept {
  switch (at) {
    case DrinkAt::fridge: return "fridge";
    case DrinkAt::robot: return "robot";
    case DrinkAt::delivered: return "delivered";
  }
  return "?";
}

/// Everything about the home besides positions.
struct HomeState {
  /// Dirt per room name, in units (one clean removes one unit).
  std::map<std::string, double, std::less<>> dirt;
  /// The (first) robot's charge, 0 (empty) .. 1 (full).
  double battery = 1.0;
  /// The charge of each robot after the first, in order (a home with several robots; empty with
  /// one). Use battery_of() for any robot.
  std::vector<double> more_batteries;
  /// Where the drink is.
  DrinkAt drink = DrinkAt::fridge;
  /// Which robot carries it while drink == DrinkAt::robot (0: the first).
  std::size_t drink_carrier = 0;
  /// Names of the items (appliances) currently switched on.
  std::set<std::string, std::less<>> appliances_on;
  /// The activity the human is performing, or "" (walking, idle, done).
  std::string human_activity;
  /// True from a drink request until the drink is delivered.
  bool human_wants_drink = false;

  /// A clean home for `plan`: every room at dirt 0, full battery, the drink
  /// in the fridge, nothing on, the human idle.
  [[nodiscard]] static HomeState for_plan(const FloorPlan& plan) {
    HomeState s;
    for (const Room& r : plan.rooms) s.dirt[r.name] = 0.0;
    return s;
  }

  /// Dirt in `room` (0 for a room never mentioned).
  [[nodiscard]] double dirt_in(std::string_view room) const {
    const auto it = dirt.find(room);
    return it == dirt.end() ? 0.0 : it->second;
  }

  /// Adds `amount` of dirt to `room` (negative amounts remove dirt); the
  /// result is never below 0. Returns the new amount.
  double add_dirt(std::string_view room, double amount) {
    auto it = dirt.find(room);
    if (it == dirt.end()) it = dirt.emplace(std::string(room), 0.0).first;
    it->second = std::max(0.0, it->second + amount);
    return it->second;
  }

  /// Total dirt in the home.
  [[nodiscard]] double total_dirt() const noexcept {
    double sum = 0.0;
    for (const auto& [room, d] : dirt) sum += d;
    return sum;
  }

  /// Changes the battery by `delta`, clamped to [0, 1]. Returns the new level.
  double change_battery(double delta) noexcept {
    battery = std::clamp(battery + delta, 0.0, 1.0);
    return battery;
  }

  /// True if the battery is empty.
  [[nodiscard]] bool battery_empty() const noexcept { return battery <= 0.0; }

  /// Robot `k`'s charge (k = 0: `battery`); throws std::out_of_range for a robot not here.
  [[nodiscard]] double battery_of(std::size_t k) const { return k == 0 ? battery : more_batteries.at(k - 1); }

  /// Changes robot `k`'s battery by `delta`, clamped to [0, 1]. Returns the new level.
  double change_battery_of(std::size_t k, double delta) {
    double& b = k == 0 ? battery : more_batteries.at(k - 1);
    b = std::clamp(b + delta, 0.0, 1.0);
    return b;
  }

  /// True if appliance `item` is on.
  [[nodiscard]] bool appliance_on(std::string_view item) const {
    return appliances_on.find(item) != appliances_on.end();
  }

  /// Switches appliance `item` on or off.
  void set_appliance(std::string_view item, bool on) {
    if (on) {
      appliances_on.emplace(item);
    } else if (const auto it = appliances_on.find(item); it != appliances_on.end()) {
      appliances_on.erase(it);
    }
  }
};

}  // namespace cohabit::sim
