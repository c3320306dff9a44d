// What the policy controllers share: the observation an action emits in a mapped state, its
// text in the log, how long a drive should take, and the draw of an uncertain robot duration.
// PolicyController (one robot) and JointController (several, docs/planner.md D6) read the world
// and time their commands the same way; these keep them so.
#pragma once

#include <string>
#include <vector>

#include "planner/problem.h"
#include "planner/space.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// The observation action `a` of `problem` emits in `state` at planner time `t`: its rules whose
/// `when` holds, as sorted distinct literals.
[[nodiscard]] planner::Observation observation_of(const planner::Problem& problem, const planner::Action& a,
                                                  const std::vector<planner::Value>& state, planner::Time t);

/// `[human-in = kitchen][]`: each observation of `seq` in brackets, its literals by slot name.
[[nodiscard]] std::string sequence_text(const planner::Problem& problem, const planner::ObservationSequence& seq);

/// How long robot `robot` driving to `place` from where it is should take: the navigator's route
/// at its speed, plus one physics step per waypoint (the world rounds each leg up to whole
/// steps); 0 for an unknown place or no route. "dock" is the robot's own bay (sim::dock_bay).
[[nodiscard]] sim::SimTime estimated_drive_ms(sim::HomeSim& sim, sim::Agent robot, const std::string& place);

/// The minutes robot action `a` takes in this run: its one duration, or a point of its
/// distribution (D3) drawn from the run's "robot-durations" stream (a fixed duration draws nothing).
[[nodiscard]] planner::Time drawn_minutes(const planner::Action& a, planner::Time nominal, sim::HomeSim& sim);

}  // namespace cohabit::executor
