// A robot: executes one command at a time.
//
// Commands (each ends with a callback (ok, why) and the log events
// robot-command-start / robot-command-end, who = the robot's name, "robot" in a one-robot home;
// a home with several robots has one Robot per body, each with its own battery,
// HomeState::battery_of()):
//
//   go_to(place)          drive to a room's interior point, an item, or "dock"
//   clean(room)           must be in `room`; takes clean_duration and removes
//                         dirt_per_clean units of dirt from it (never below 0)
//   wait(duration)        do nothing for `duration`
//   dock_and_charge(d)    drive to the dock, then charge for `d`
//   get_drink()           must be within fridge_reach of an item of kind
//                         fridge, with the drink in it; the robot then carries it
//   deliver()             must be in the human's room carrying the drink; the
//                         drink is delivered and the human's request satisfied
//
// Driving goes through the World along a Navigator route at the robot's
// speed and drains drain_per_metre of battery per metre actually moved
// (drained after every physics step); cleaning drains drain_per_clean_minute
// per simulated minute; charging adds charge_per_minute (battery capped at 1).
//
// Failures, reported as ok = false with a reason: "busy" (a command is
// running; it is not affected and no start/end is logged, only
// robot-command-rejected), an unknown place or room, "no route", "blocked"
// (the World reports reached == false: a wall, another robot or the human in the way; stopped
// by her standing ahead, a drive first goes around her once if the room leaves space, logging
// robot-sidestep, sim/sidestep.h),
// a precondition not met ("not in room r2", "not at the fridge", "no drink
// in the fridge", "not carrying the drink", "not in the human's room"),
// "battery empty" (at the start of a command, or when the battery runs
// out while driving or cleaning: the robot stops where it is; a clean cut
// short removes a proportional share of a unit), and "wheels stalled" (an
// injected fault, sim/faults.h: a drive under way stops where it is, a new one
// fails at once; a clean under way pauses until the wheels turn again).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "sim/event_queue.h"
#include "sim/motion.h"

namespace cohabit::sim {

/// Durations and energy figures of the robot.
struct RobotDef {
  SimTime clean_duration = 10 * 60 * 1000;  ///< one clean, milliseconds
  double dirt_per_clean = 1.0;              ///< dirt units one clean removes
  double drain_per_metre = 0.005;           ///< battery fraction per metre driven
  double drain_per_clean_minute = 0.005;    ///< battery fraction per minute of cleaning
  double charge_per_minute = 0.02;          ///< battery fraction per minute on the dock
  SimTime get_drink_duration = 20 * 1000;   ///< taking the drink out of the fridge
  SimTime deliver_duration = 10 * 1000;     ///< handing it over
  double fridge_reach = 1.0;                ///< metres from the fridge's position
};

/// Completion callback of a command.
using CommandDone = std::function<void(bool ok, std::string why)>;

/// The robot process.
class Robot {
 public:
  /// A robot acting on the world and state of `ctx`: the body `agent` (the first robot by
  /// default), logging as `name`.
  explicit Robot(SimContext ctx, RobotDef def = {}, Agent agent = Agent::robot, std::string name = "robot");

  /// Drives to `place` (room, item or "dock").
  void go_to(const std::string& place, CommandDone done = {});

  /// Cleans `room` once (the robot must be in it).
  void clean(const std::string& room, CommandDone done = {});
  /// Cleans `room` once in `length` ms instead of clean_duration (a floor that takes longer this
  /// time): the same dirt removed, the battery drained per minute as always.
  void clean(const std::string& room, SimTime length, CommandDone done);

  /// Waits `duration` ms (fails for a negative duration).
  void wait(SimTime duration, CommandDone done = {});
  /// Ends a running wait now, as failed with why "interrupted" (its done is called): what a
  /// controller does to leave a room before a pause is over. False, and nothing done, when the
  /// command running is not a wait.
  bool interrupt_wait();
  /// Ends a running clean now, as failed with why "interrupted" (its done is called): what a
  /// controller does to leave a room she comes into. The clean removes no dirt (it did not
  /// finish; cleaning again for the time it had left removes the unit); the battery is drained
  /// for the minutes it ran. Returns the ms it had left, or -1, and nothing done, when the
  /// command running is not a clean.
  SimTime interrupt_clean();

  /// Drives to the dock and charges for `duration` ms.
  void dock_and_charge(SimTime duration, CommandDone done = {});

  /// Takes the drink from the fridge (the robot must be at the fridge).
  void get_drink(CommandDone done = {});

  /// Hands the drink to the human (same room, drink carried).
  void deliver(CommandDone done = {});

  /// Stalls the wheels (an injected fault) or frees them again.
  void set_wheels_stalled(bool stalled);
  /// True while the wheels are stalled.
  [[nodiscard]] bool wheels_stalled() const noexcept { return stalled_; }

  /// True while a command runs.
  [[nodiscard]] bool busy() const noexcept { return busy_; }

  /// Name of the running command ("" when idle).
  [[nodiscard]] const std::string& command() const noexcept { return command_; }

  /// Metres driven under commands so far.
  [[nodiscard]] double driven_m() const noexcept { return driven_m_; }

  /// Commands finished with ok / not ok.
  [[nodiscard]] int succeeded() const noexcept { return succeeded_; }
  /// Commands finished with ok == false (rejections as "busy" included).
  [[nodiscard]] int failed() const noexcept { return failed_; }

  /// The robot's parameters.
  [[nodiscard]] const RobotDef& def() const noexcept { return def_; }
  /// Its body.
  [[nodiscard]] Agent agent() const noexcept { return agent_; }
  /// Its name in the log.
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// Parks at `bay` when it goes to "dock" or docks (its own bay with several robots,
  /// sim::dock_bay(); default the dock's position).
  void set_dock_bay(Vec2 bay) { bay_ = bay; }
  /// Its battery, 0..1.
  [[nodiscard]] double battery() const { return ctx_.state.battery_of(agent_.number); }
  /// True if its battery is empty.
  [[nodiscard]] bool battery_empty() const { return battery() <= 0.0; }

 private:
  /// Starts command `name`; false (and done(false, "busy")) if one runs.
  bool begin(const std::string& name, const std::string& arg, CommandDone& done);

  /// Ends the running command.
  void finish(bool ok, std::string why);

  /// Drives to `goal`, then runs `then`; fails the command on the way.
  void drive_to(Vec2 goal, std::function<void()> then);
  /// Drives along `waypoints` to `goal`, then runs `then`. Stopped by the human standing in its
  /// way, it tries once (while `may_sidestep`) to go around her (sim/sidestep.h,
  /// `robot-sidestep`) before it fails "blocked".
  void drive_along(std::vector<Vec2> waypoints, Vec2 goal, std::function<void()> then, bool may_sidestep);

  /// Drains the battery for the distance moved since the last call.
  void drain_driving();

  /// Schedules the end of the clean under way `after` ms from now.
  void schedule_clean_end(SimTime after);

  /// Finishes the command `after` ms from now.
  void finish_in(SimTime after, bool ok, std::string why = {});

  SimContext ctx_;
  RobotDef def_;
  Agent agent_;
  std::string name_;
  std::optional<Vec2> bay_;  // where it docks; unset: the dock's position
  bool busy_ = false;
  std::string command_;
  CommandDone done_;
  double mark_ = 0.0;  // distance_travelled at the last drain
  double driven_m_ = 0.0;
  int succeeded_ = 0;
  int failed_ = 0;
  bool stalled_ = false;
  bool driving_ = false;             // a drive_to() is under way
  std::function<void()> clean_end_;  // the end of the clean under way
  EventHandle clean_event_;          // when it is due (invalid while paused)
  EventHandle wait_event_;           // the end of the wait under way
  SimTime clean_due_ms_ = 0;         // when it ends, while it runs
  SimTime clean_left_ms_ = 0;        // paused: how much of it is left
  SimTime clean_length_ms_ = 0;      // how long the clean under way runs in all
};

}  // namespace cohabit::sim
