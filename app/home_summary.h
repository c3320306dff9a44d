// The summary `cohabit check` prints for a home file: rooms, doors, furniture, the dock, the walls
// derived from the room outlines, and the robot's travel distances and times between rooms.
#pragma once

#include <string>

#include "sim/floor_plan.h"

namespace cohabit::app {

/// Robot speed used for the travel-time table, m/s (sim/world.h's default robot speed).
inline constexpr double kSummaryRobotSpeed = 0.3;

/// A readable description of a validated floor plan.
std::string describe_home(const sim::FloorPlan& plan);

}  // namespace cohabit::app
