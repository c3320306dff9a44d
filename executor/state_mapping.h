// The one mapping from the simulated home to the planner's state variables.
//
// The planner reasons over a flat vector of state-variable values (planner/problem.h); the
// simulator keeps positions in its World and everything else in a HomeState (sim/home_state.h).
// planner_state() reads the simulator and writes the planner's variables, by name:
//
//   robot-in              the object named like the room the robot is in, or the dock object
//                         when the robot stands within `dock_radius_m` of the dock position
//   robot-in(v)           the same per declared robot v (several robots, D6: the k-th object of
//                         type robot is the k-th robot body; each docks at its own bay,
//                         sim::dock_bay)
//   human-in              the object named like the room the human is in
//   dirt(r)               round(dirt in room r), clamped to the variable's range, for every
//                         room of the home whose name is an object of the parameter's type
//   human-wants-drink     HomeState::human_wants_drink
//   robot-has-drink       the drink is carried by the robot
//   robot-has-drink(v)    the drink is carried by robot v (several robots)
//
// Everything else keeps its value from `defaults` (e.g. the problem's first initial state).
// Variables the problem lacks are skipped, and so is a value the variable cannot take (a room
// that is not an object of the variable's type, a robot between rooms): the default stays.
#pragma once

#include <string>
#include <vector>

#include "planner/problem.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// The names of the planner functions the simulator's state is written to.
struct StateMapping {
  std::string robot_in = "robot-in";            ///< location of the robot (0-ary, object)
  std::string human_in = "human-in";            ///< location of the human (0-ary, object)
  std::string dirt = "dirt";                    ///< dirt(room), int
  std::string wants_drink = "human-wants-drink";  ///< 0-ary bool
  std::string has_drink = "robot-has-drink";    ///< 0-ary bool
  std::string dock_object = "dock";             ///< the planner object standing for the dock
  double dock_radius_m = 0.5;                   ///< closer than this to the dock: robot-in = dock
};

/// The planner state the simulated world is in now: `defaults` with the mapped variables
/// overwritten (see the header comment). `defaults` must have one value per problem slot.
[[nodiscard]] std::vector<planner::Value> planner_state(const planner::Problem& problem, sim::HomeSim& sim,
                                                        const StateMapping& mapping,
                                                        const std::vector<planner::Value>& defaults);

/// The index of the function named `name` with `arity` parameters, or -1.
[[nodiscard]] int find_function(const planner::Problem& problem, const std::string& name, std::size_t arity);

/// Sets 0-ary object function `fn` to the object named `name` in `state`; does nothing (and
/// returns false) for fn < 0, an unknown name or one outside the function's range.
bool set_object(const planner::Problem& problem, int fn, const std::string& name, std::vector<planner::Value>& state);

/// The id of the object named `name`, or -1.
[[nodiscard]] planner::ObjectId find_object(const planner::Problem& problem, const std::string& name);

}  // namespace cohabit::executor
