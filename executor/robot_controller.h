// The robot's brain, whichever it is: the interface an episode drives and the frames read.
//
// An episode (executor/episode.h) builds one controller of a ControllerKind, calls start() once
// and then only runs the simulation: every controller acts through the robot's command callbacks
// and the events it schedules on the home's queue, never through the episode's loop. The frames
// ask view() what to show; the summary asks robot_cost() and decisions().
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohabit::executor {

/// How a run ended (or that it has not).
enum class RunOutcome { running, success, failure, unexpected_observation, command_failed, retreated };

/// "running", "success", "failure", "unexpected-observation", "command-failed", "retreated".
[[nodiscard]] std::string_view to_string(RunOutcome outcome) noexcept;

/// The robot brains an episode can compare (docs/executor.md, "Controllers").
enum class ControllerKind {
  human_aware,    ///< the policy over the recognizer's agendas, branching on observations, monitored
  no_monitor,     ///< the first such policy to the end, never replanned
  conformant,     ///< the same planner, but its policies may not branch on observations
  human_unaware,  ///< planned as if no human existed, executed blindly
  reactive,       ///< no planner: clean dirty rooms in a fixed order, avoid rooms with motion
  oracle          ///< the planner told the true agenda and its true durations
};

/// "human-aware", "no-monitor", "conformant", "human-unaware", "reactive", "oracle".
[[nodiscard]] std::string_view to_string(ControllerKind kind) noexcept;
/// The kind of a name written as to_string() writes it.
[[nodiscard]] std::optional<ControllerKind> controller_from_string(std::string_view name) noexcept;
/// Every kind, in the order above.
[[nodiscard]] const std::vector<ControllerKind>& all_controllers();

/// What the frames' side panel says about the controller.
struct ControllerView {
  std::string node;    ///< "node 12: robot-clean(kitchen) (plan 2)"; "" when it has no policy
  std::string action;  ///< what the robot is about now (the outcome once finished)
  std::size_t decisions = 0;  ///< policy nodes entered, or commands chosen
};

/// A robot brain driven by an episode.
class RobotController {
 public:
  virtual ~RobotController() = default;
  /// Starts the simulation (HomeSim::start()) and makes the first decision. Call once.
  virtual void start() = 0;
  /// True once the run has ended.
  [[nodiscard]] virtual bool finished() const = 0;
  /// How it ended.
  [[nodiscard]] virtual RunOutcome outcome() const = 0;
  /// For the frames.
  [[nodiscard]] virtual ControllerView view() const = 0;
  /// The planner's cost of what the robot did: each action taken, in the state it was taken in
  /// (or planned for).
  [[nodiscard]] virtual double robot_cost() const = 0;
  /// Policy nodes entered, or commands chosen.
  [[nodiscard]] virtual std::size_t decisions() const = 0;
};

/// A controller that branches on the human's activities and hears of their ends from the
/// recognizer (executor/recognition_run.h) rather than from the simulated human.
class ActivityEndListener {
 public:
  virtual ~ActivityEndListener() = default;
  /// The recognizer detected that the human finished planner human action `action`, which it
  /// places at planner minute `end_minute`.
  virtual void report_activity_end(const std::string& action, double end_minute) = 0;
  /// The recognizer has taken in the planner minute that ends now (after its completions).
  virtual void recognizer_minute_done() = 0;
};

}  // namespace cohabit::executor
