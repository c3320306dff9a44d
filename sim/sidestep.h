// A way around a body standing in the robot's way.
//
// The Navigator (sim/navigation.h) routes through the home's rooms and doors and knows nothing
// of the human: a robot whose route runs into her where she stands (she walked to the middle of
// the room it waits in, the point its route out starts from) pushes against her until the World
// reports it stalled. sidestep_route() is what a robot's local planner does then: it backs off
// from her if it is closer than the clearance, moves to one side of her, passes her at the
// clearance and takes the Navigator's route on from there. Both sides are tried; a side is kept
// when every leg of the detour stays inside the robot's room, clear of the walls by the robot's
// radius and a margin, and keeps the clearance from her up to the first waypoint of the route on
// (which must not lead straight back through her). The shorter kept side wins, the left (counter-
// clockwise of the way on) on a tie. Deterministic, with no state: the same arguments, the same
// route.
#pragma once

#include <optional>
#include <vector>

#include "sim/floor_plan.h"
#include "sim/geometry.h"
#include "sim/navigation.h"

namespace cohabit::sim {

/// A body in the way: where it stands and its radius.
struct Obstacle {
  Vec2 at;
  double radius = 0.25;
};

/// Gap (metres) kept between the robot's disc and the obstacle's while it passes.
inline constexpr double kSidestepGap = 0.15;

/// Waypoints from `from` (included) around `obstacle` and on to `goal` (included) for a disc of
/// `radius`, or nullopt when the obstacle is not ahead on the Navigator's route (within its
/// clearance plus 0.3 m of the robot, and in front of it along the first leg), when it stands on
/// the goal itself (closer to it than the two radii), or when neither side has room.
[[nodiscard]] std::optional<std::vector<Vec2>> sidestep_route(const FloorPlan& plan, const Navigator& nav, Vec2 from,
                                                             double radius, Vec2 goal, const Obstacle& obstacle);

}  // namespace cohabit::sim
