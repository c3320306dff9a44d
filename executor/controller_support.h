// What the policy controllers share: the world read as a planner state at a node, the human
// observations gathered between two nodes, the observation an action emits in a mapped state, its
// text in the log, how long a drive should take, and the draw of an uncertain robot duration.
// PolicyController (one robot) and JointController (several, docs/planner.md D6) read the world
// and time their commands the same way; these keep them so.
//
// Data flow between two nodes: a human action's end (the simulated human's own event, or the
// recognizer's detection) becomes an observation in the world's mapped state, kept in
// HumanObservations with whether it ended before the node began; at the robot's end the
// controller appends its own observations and looks for the edge with seen(), then on_time().
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "executor/state_mapping.h"
#include "planner/policy.h"
#include "planner/problem.h"
#include "planner/search.h"
#include "planner/space.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// Planner minutes in simulated milliseconds.
inline constexpr sim::SimTime kMsPerMinute = 60'000;

/// The world read through `mapping` as a state of `search`'s problem; what the world cannot say
/// is taken from the first situation of node `node`'s belief (the problem's first initial state
/// before any node, node < 0).
[[nodiscard]] std::vector<planner::Value> mapped_state(const planner::Search& search, const planner::Policy& policy,
                                                       std::int32_t node, sim::HomeSim& sim,
                                                       const StateMapping& mapping);

/// The most probable situation of `node`'s belief (the first of the most probable): the one whose
/// state prices the node's action in a run's robot cost. The belief must not be empty.
[[nodiscard]] const planner::Situation& likely_situation(const planner::Space& space, const planner::PolicyNode& node);

/// Whether an activity end the recognizer dates at `end_minute` came before a node that began at
/// `node_start_ms`: then it belongs to an earlier node, which the planner already branched on.
[[nodiscard]] bool ended_before(double end_minute, sim::SimTime node_start_ms) noexcept;

/// The non-empty observations of the human actions that ended since the current node began, in
/// order, each with whether it was detected late (it ended before the node began).
class HumanObservations {
 public:
  /// Forgets them all: a node begins.
  void clear() noexcept;
  /// Human action `name` of `problem` ended: keeps its observation in `state()` at `t` unless it
  /// is empty. A name the problem does not know is logged (`controller-unknown-activity`) and
  /// ignored. `state` is only read for a known action.
  void ended(const planner::Problem& problem, sim::HomeSim& sim, const std::string& name, bool late,
             const std::function<std::vector<planner::Value>()>& state, planner::Time t);
  /// Every observation kept, then `own` (the robots' observations at their actions' end).
  [[nodiscard]] planner::ObservationSequence seen(const planner::ObservationSequence& own) const;
  /// As seen(), without the late ones: what the planner expects when they belong to an earlier node.
  [[nodiscard]] planner::ObservationSequence on_time(const planner::ObservationSequence& own) const;

 private:
  planner::ObservationSequence obs_;
  std::vector<bool> late_;  // per obs_ entry
};

/// The observation action `a` of `problem` emits in `state` at planner time `t`: its rules whose
/// `when` holds, as sorted distinct literals.
[[nodiscard]] planner::Observation observation_of(const planner::Problem& problem, const planner::Action& a,
                                                  const std::vector<planner::Value>& state, planner::Time t);

/// `[human-in = kitchen][]`: each observation of `seq` in brackets, its literals by slot name.
[[nodiscard]] std::string sequence_text(const planner::Problem& problem, const planner::ObservationSequence& seq);

/// `state` with the robot at `robot_place` (a room, an item or "dock", the mapping's dock object):
/// robot-in(v) of declared robot `robot` (an index into Problem::robots) when the problem has it,
/// else the one 0-ary robot-in; unchanged for a place the problem has no object for.
[[nodiscard]] std::vector<planner::Value> with_robot_at(const planner::Problem& problem, const StateMapping& mapping,
                                                        std::vector<planner::Value> state, std::optional<std::size_t> robot,
                                                        const std::string& robot_place);

/// Where `state` has the robot, in the planner's terms: its robot-in object's name ("dock" for
/// the mapping's dock object), read as with_robot_at() writes it; "" when the problem has no such
/// slot or value.
[[nodiscard]] std::string robot_place_in(const planner::Problem& problem, const StateMapping& mapping,
                                         const std::vector<planner::Value>& state, std::optional<std::size_t> robot);

/// Whether `state` (the world mapped) breaks one of `problem`'s constraints at planner time `t`,
/// each judged afresh from that one state, once the human stands at `human_place` (a room; false
/// when the problem cannot put her there) and, for a non-empty `robot_place` (a room, an item or
/// "dock"), the robot there (with_robot_at). What the guards of both controllers judge a place by.
[[nodiscard]] bool breaks_constraint(const planner::Problem& problem, const StateMapping& mapping,
                                     std::vector<planner::Value> state, planner::Time t,
                                     const std::string& human_place, std::optional<std::size_t> robot,
                                     const std::string& robot_place);

/// How long robot `robot` driving to `place` from where it is should take: the navigator's route
/// at its speed, plus one physics step per waypoint (the world rounds each leg up to whole
/// steps); 0 for an unknown place or no route. "dock" is the robot's own bay (sim::dock_bay).
[[nodiscard]] sim::SimTime estimated_drive_ms(sim::HomeSim& sim, sim::Agent robot, const std::string& place);

/// The minutes robot action `a` takes in this run: its one duration, or a point of its
/// distribution (D3) drawn from the run's "robot-durations" stream (a fixed duration draws nothing).
[[nodiscard]] planner::Time drawn_minutes(const planner::Action& a, planner::Time nominal, sim::HomeSim& sim);

}  // namespace cohabit::executor
