// The reactive controller: what commercial robot vacuums do, with no planner and no model of the
// human.
//
// Every second it looks at the robot's own perception: the dirt in each room (as the state
// mapping reads it) and the home's motion sensors as they report (noisy, late: a PIR sees a
// resting human on few samples). When the robot is idle it decides, in this order:
//   1. past the end (the problem's horizon): drive to the dock and stop;
//      below a quarter of battery: drive to the dock and charge to 95 %;
//   2. in a dirty room of its round whose motion sensor is quiet: clean it;
//   3. the first dirty room of its round (a fixed order: the problem's clean actions') whose
//      sensor is quiet: drive there;
//   4. nothing to do, or only rooms where someone is reported: charge a minute on the dock, or,
//      while someone is reported in the dock's room, in the first quiet room of the round.
// A room whose sensor turns on while the robot drives there or cleans it is left when the
// command ends (sim::Robot commands cannot be cut short). It uses the same command binding as
// the policy controller, so the cost it reports is the planner's: each room entered costs the
// move action into it (the dock counting as part of its room), each clean the clean action,
// evaluated in the state it was taken in.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "executor/command_binding.h"
#include "executor/robot_controller.h"
#include "executor/state_mapping.h"
#include "planner/problem.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// Rule-based vacuum robot; see the overview above.
class ReactiveController : public RobotController {
 public:
  /// Binds the problem's actions (throws BindError for one the robot cannot perform). `problem`
  /// and `sim` must outlive it.
  ReactiveController(const planner::Problem& problem, sim::HomeSim& sim, StateMapping mapping = {},
                     CommandBinding binding = {});
  ReactiveController(const ReactiveController&) = delete;
  ReactiveController& operator=(const ReactiveController&) = delete;

  void start() override;
  [[nodiscard]] bool finished() const override { return outcome_ != RunOutcome::running; }
  [[nodiscard]] RunOutcome outcome() const override { return outcome_; }
  [[nodiscard]] ControllerView view() const override;
  [[nodiscard]] double robot_cost() const override { return cost_; }
  [[nodiscard]] std::size_t decisions() const override { return decisions_; }

  /// The rooms of the round, in order.
  [[nodiscard]] const std::vector<std::string>& round() const noexcept { return round_; }
  /// Is someone reported in `room` (by any of its motion sensors) now?
  [[nodiscard]] bool occupied(const std::string& room) const;

 private:
  void tick();
  void decide();
  void issue(const std::string& what, const std::string& room);
  void done(bool ok, const std::string& why);
  void charge(const RobotCommand* command);
  [[nodiscard]] double dirt(const std::string& room) const;
  [[nodiscard]] std::string robot_room() const;

  const planner::Problem& problem_;
  sim::HomeSim& sim_;
  StateMapping mapping_;
  std::vector<std::string> round_;                   // rooms with a clean action, in order
  std::map<std::string, RobotCommand> clean_;        // room -> its clean action
  std::map<std::string, RobotCommand> move_;         // room (or "dock") -> the move into it
  std::map<std::string, std::vector<int>> sensors_;  // room -> its motion sensors
  sim::SimTime end_ms_ = 0;                          // when to head home
  RunOutcome outcome_ = RunOutcome::running;
  bool started_ = false;
  bool busy_ = false;
  bool homing_ = false;
  bool charging_ = false;  // the battery ran low: to the dock until nearly full
  std::string doing_;     // the command under way, for the frames
  std::string last_room_;  // the room it was in at the last tick (the dock as its room)
  std::string target_;     // where the last command went
  double cost_ = 0;
  std::size_t decisions_ = 0;
};

}  // namespace cohabit::executor
