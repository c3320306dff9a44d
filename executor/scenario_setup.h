// From a planning problem, a home and the human's true agenda to a ready-to-run HomeSimDef.
//
// The planner's problem says what the robot believes; the scenario says what really happens.
// make_home_sim_def() builds the simulated human's day from the true agenda (one activity per
// planner human action: its name, the planner's duration in milliseconds, observable when the
// planner action observes anything, and where it happens and what it leaves behind from the
// scenario's per-action table), and the start of the world from the problem's first initial
// state through the inverse of executor/state_mapping.h (robot on the dock or in its room, the
// human in hers, dirt per room). The scenario's sensors and noise knob go into the HomeSimDef as
// they are; `noise` may be overridden (cohabit run --noise) before make_home_sim_def().
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "executor/given_model.h"
#include "executor/state_mapping.h"
#include "planner/problem.h"
#include "recognition/rules.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// How one planner human action is lived out in the home.
struct ActivityPlace {
  std::string place;  ///< a room or item name
  double dirt = 0;    ///< dirt units left in the room where it happens
  bool drink_request = false;  ///< the human asks for a drink when it starts
  std::string appliance;       ///< item switched on while it lasts ("" : none)
};

/// The most training mornings per agenda (each is a whole simulated morning) and the most layer-1
/// rules a scenario's recognizer may have (docs/recognition.md, "On the simulator").
inline constexpr int kMaxTrainingDays = 100;
inline constexpr std::size_t kMaxRules = 1000;

/// How the robot learns what the human does (docs/recognition.md, "On the simulator").
struct RecognizerConfig {
  /// oracle: the simulated human's own activity ends (exact); hmm: the layered recognizer on the
  /// sensors decides when activities end.
  enum class Kind { oracle, hmm };
  Kind kind = Kind::oracle;
  std::vector<recognition::Rule> rules;  ///< layer 1
  int training_days = 4;                 ///< labelled simulated mornings per agenda for the HMM
  double training_sigma = 0.15;          ///< relative spread of the training days' durations
  double completion_threshold = 0.9;     ///< P(step over) that counts as "the activity ended"
  bool monitor = true;                   ///< with hmm: replan when the recognized agendas change
  /// Layer-2 parameters written in the scenario; each part given replaces the learned one, and
  /// nothing is trained when all is given (executor/given_model.h).
  GivenActivityModel model;
};

/// "oracle" or "hmm".
[[nodiscard]] std::string_view to_string(RecognizerConfig::Kind kind) noexcept;

/// What a scenario adds to a problem and a home.
struct ScenarioDef {
  std::string true_agenda;                      ///< one of the problem's agendas
  std::map<std::string, ActivityPlace> places;  ///< per planner human action name
  std::uint64_t seed = 1;
  /// The seed of the recognizer's training days (unset: `seed`). An episode keeps the
  /// scenario's here when a run seed overrides `seed`, so that runs share their training.
  std::optional<std::uint64_t> training_seed;
  sim::DurationModel durations;
  StateMapping mapping;
  double noise = 0.0;                   ///< sensor noise knob (0: perfect sensors); overridable
  std::vector<sim::SensorDef> sensors;  ///< the home's sensors (docs/simulator.md, "Sensors")
  RecognizerConfig recognizer;          ///< where the robot's knowledge of the human comes from
  std::vector<sim::FaultDef> faults;    ///< injected faults (docs/simulator.md, "Faults")
};

/// A scenario that does not fit its problem or home; `what` names the offending item.
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Where each robot starts in `plan` (one entry per robot of the problem, the implicit one
/// included; nullopt: the problem has no robot-in for it, the default start): the inverse of the
/// state mapping on the first initial state, each robot on the dock in its own bay
/// (sim::dock_bay). Throws ScenarioError for a room the home lacks, a dock's room too small for
/// a robot's bay, or two robots starting at one place.
[[nodiscard]] std::vector<std::optional<sim::Vec2>> robot_starts(const planner::Problem& problem,
                                                                 const sim::FloorPlan& plan, const StateMapping& mapping);

/// The HomeSimDef of a scenario. Throws ScenarioError for an unknown agenda, a human action with
/// no place, a place the home does not have, a noise knob that is negative or not finite, or a
/// sensor sim::validate_sensors() or a fault sim::validate_faults() rejects (the first problem;
/// check them beforehand to report each at its line).
sim::HomeSimDef make_home_sim_def(const planner::Problem& problem, const sim::FloorPlan& plan,
                                  const ScenarioDef& scenario);

}  // namespace cohabit::executor
