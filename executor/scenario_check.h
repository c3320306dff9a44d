// Whether a scenario, its home and its planning problem tell the same story.
//
// Each file can be valid on its own and the three still contradict each other: an activity
// placed in one room while the planner's human action puts the human in another, dirt the
// simulated human leaves that the planner's effects do not add (or the other way round), an
// `appliance` that is a couch, a dock on a wall or behind a door the robot cannot pass, or an
// agenda that walks the human into a room from which the robot can never get away without
// breaking an interaction constraint. A run of such a bundle exits 0 with violations or fails
// its first move, so `cohabit check` and `cohabit run` refuse it first (docs/simulator.md,
// "Consistency of a scenario").
//
// check_scenario() reads the grounded problem with the planner's own semantics: the places and
// the dirt along every agenda from every initial state, each human action's outcomes applied as
// planner/reference.h applies them; the robot's way out with the belief space of planner/space.h
// (executor/scenario_reach.h). Every problem is reported at the scenario line that is at fault,
// taken from ScenarioSources (the loader keeps them).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "executor/scenario_reach.h"
#include "executor/scenario_setup.h"
#include "planner/problem.h"
#include "planner/spec.h"
#include "sim/floor_plan.h"

namespace cohabit::executor {

/// Where one activity of a scenario's `human: activities:` is written (line 0: not written).
struct ActivitySources {
  planner::SourceLoc key;        ///< the activity's name (the planner's human action)
  planner::SourceLoc place;      ///< its `place:`
  planner::SourceLoc dirt;       ///< its `dirt:`
  planner::SourceLoc appliance;  ///< its `appliance:`
};

/// Where the parts of a scenario are written; every location falls back to the file's start.
struct ScenarioSources {
  planner::SourceLoc file;        ///< the scenario file's start
  planner::SourceLoc home;        ///< `home:`
  planner::SourceLoc problem;     ///< `problem:`
  planner::SourceLoc agenda;      ///< `human: agenda:`
  planner::SourceLoc activities;  ///< `human: activities:`
  std::string home_file;          ///< the home file's path, for messages
  std::string problem_file;       ///< the problem file's path, for messages
  std::map<std::string, ActivitySources> per_activity;
};

/// The most distinct planner states followed per step of an agenda when an action has several
/// outcomes (past it the walk follows the first ones and says so in ScenarioCheck::notes).
inline constexpr std::size_t kMaxWalkStates = 4096;

/// What check_scenario() found besides the errors it reported.
struct ScenarioCheck {
  bool ok = true;                  ///< no error was reported
  std::vector<AgendaReach> reach;  ///< per agenda of the problem, the robot's way out
  std::vector<std::string> notes;  ///< what was checked less than fully, and why
};

/// Checks the scenario `def` against its grounded `problem` and its home `plan` (both valid on
/// their own), reporting each contradiction in `diags` at the line of `where` that is at fault.
/// `max_beliefs` bounds the search for the robot's way out, per agenda (scenario_reach.h).
ScenarioCheck check_scenario(const planner::Problem& problem, const sim::FloorPlan& plan, const ScenarioDef& def,
                             const ScenarioSources& where, planner::Diagnostics& diags,
                             std::size_t max_beliefs = kMaxReachBeliefs);

/// The item kinds a scenario's `appliance:` may name: what can be switched on (docs/simulator.md).
[[nodiscard]] bool is_appliance(sim::ItemKind kind) noexcept;

}  // namespace cohabit::executor
