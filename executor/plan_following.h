// What both policy controllers share: following a plan on a simulated home, and being read by
// the monitor that replans it.
//
// Data flow: a controller is built on a first plan (a search and its policy) and binds every
// robot action to a command (executor/command_binding.h). start() starts the simulation and
// enters the root; from then on the derived controller enters nodes and issues commands, while
// this base gathers the human's observations between two nodes (the simulated human's activity
// ends, or the recognizer's detections, into HumanObservations), prices each entered node
// (node_cost()), and switches plans when a replanner (executor/monitor.h, through PlanFollower)
// gives one (adopt(): the new plan's root is entered at once). PolicyController (one robot) and
// JointController (several, docs/planner.md D6) differ in how they enter a node and decide;
// everything here they do alike.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "executor/command_binding.h"
#include "executor/controller_support.h"
#include "executor/robot_controller.h"
#include "executor/state_mapping.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// How the controller reads the world and drives the robot.
struct ControllerOptions {
  StateMapping mapping;     ///< world -> planner state
  CommandBinding binding;   ///< planner action -> robot command
  /// Where activity ends come from. false (the oracle): the simulated human's own activity-end
  /// events, exact and on time. true: only what report_activity_end() is told (the recognizer's
  /// completion detections), so they can be late, missing or wrong.
  bool recognized_activity_ends = false;
  /// false: blind to observations (a conformant or human-unaware policy): at the end of an action
  /// the node's most probable edge is followed, whatever was seen, and nothing is unexpected.
  bool observe = true;
  /// Keep the constraints when the human's timing drifts from the plan's (needs a human place,
  /// set_human_place()): never drive into a room where the human is believed to be (hold, ask
  /// the replanner, drive once it is safe), and ask the replanner when the human is believed
  /// somewhere the current belief does not allow for.
  bool guard = false;
};

/// Why the controller asks its replanner.
enum class ReplanReason {
  decision,                ///< an action ended; the next node is about to be chosen
  unexpected_observation,  ///< the observations match no edge of the node
  command_failed,          ///< the robot could not carry out the node's action (e.g. blocked)
  human_in_the_way,        ///< the next step would take the robot where the human is believed to be
  human_elsewhere,         ///< the human is believed in a room the current belief does not allow for
  no_plan                  ///< the policy can only fail; the robot waits for a better one
};

/// "decision", "unexpected-observation", "command-failed", "human-in-the-way", "human-elsewhere",
/// "no-plan".
[[nodiscard]] std::string_view to_string(ReplanReason reason) noexcept;

/// Logs a plan switched to (`replan`, who = "controller": the reason, its nodes, its value), as
/// both policy controllers do.
void log_replan(sim::HomeSim& sim, ReplanReason why, const planner::Policy& policy);

/// A policy to follow from now on; its search (and so its problem) must outlive the controller.
struct PlanToFollow {
  const planner::Search* search = nullptr;
  const planner::Policy* policy = nullptr;
};

/// Asked at every decision point and at an unexpected observation: a plan to switch to (its root
/// is entered at once), or nullopt to go on with the current one (at an unexpected observation:
/// along the node's most probable edge, logged with `forced`).
using Replanner = std::function<std::optional<PlanToFollow>(ReplanReason)>;

/// What a monitor (executor/monitor.h) reads of the controller it replans for: the plan
/// followed, where in it the run is, and the world as a planner state. PolicyController (one
/// robot) and JointController (several, some of them perhaps busy when it replans) are both.
class PlanFollower {
 public:
  virtual ~PlanFollower() = default;
  /// The search and policy being followed now.
  [[nodiscard]] virtual const planner::Search& search() const = 0;
  [[nodiscard]] virtual const planner::Policy& policy() const = 0;
  /// How it reads the world and drives the robots.
  [[nodiscard]] virtual const ControllerOptions& options() const = 0;
  /// The current node (-1 before start()).
  [[nodiscard]] virtual std::int32_t node() const = 0;
  /// The node a decision now leads to (the current node when none is being taken).
  [[nodiscard]] virtual std::int32_t deciding_node() const = 0;
  /// Planner time now.
  [[nodiscard]] virtual planner::Time planner_now() const = 0;
  /// The planner state the world is in now (mapped over the current belief's first state).
  [[nodiscard]] virtual std::vector<planner::Value> mapped_state() = 0;
  /// The robots busy now with an action of the plan's problem that a plan made now must let
  /// finish (Problem::under_way, D6): none with one robot, whose plans start it idle.
  [[nodiscard]] virtual std::vector<planner::RobotUnderWay> under_way() const { return {}; }
};

/// How a run that could not go on ended gracefully: a robot left the human's room.
struct Retreat {
  std::string from;    ///< the room it left (where the human was believed to be)
  std::string to;      ///< the room it went to
  std::string reason;  ///< why: the command that failed and why no plan went on
  bool reached = false;  ///< the drive there ended where it should
  std::string robot;   ///< which robot, with several (empty with one)
};

/// The plan followed, the human's observations gathered and the replanner asked, for a
/// controller that follows a planner policy on a HomeSim. Not used alone: a derived controller
/// enters nodes (enter()) and decides.
class PlanFollowingController : public RobotController, public ActivityEndListener, public PlanFollower {
 public:
  PlanFollowingController(const PlanFollowingController&) = delete;
  PlanFollowingController& operator=(const PlanFollowingController&) = delete;

  /// Starts the simulation (HomeSim::start()) and enters the root node (an empty policy ends the
  /// run `failure`). Call once; later calls do nothing.
  void start() override;
  /// start() if needed, then runs the simulation in `step_ms` slices until the run has
  /// finished or the clock reaches `limit`.
  void run(sim::SimTime limit, sim::SimTime step_ms = 1000);

  /// True once the run has ended.
  [[nodiscard]] bool finished() const noexcept override { return outcome_ != RunOutcome::running; }
  /// How it ended.
  [[nodiscard]] RunOutcome outcome() const noexcept override { return outcome_; }
  /// Each entered node's action cost, in the state the planner expected at the node (the most
  /// likely situation of its belief), summed over robots.
  [[nodiscard]] double robot_cost() const override { return robot_cost_; }
  /// Policy nodes entered.
  [[nodiscard]] std::size_t decisions() const override { return visited_.size(); }
  /// The policy node ids entered, in order (the root first), of whichever policy was followed then.
  [[nodiscard]] const std::vector<std::int32_t>& nodes_visited() const noexcept { return visited_; }
  /// The observation sequence seen at the end of every action, in order.
  [[nodiscard]] const std::vector<planner::ObservationSequence>& observed() const noexcept { return observed_; }
  /// How many times the controller switched to a new plan.
  [[nodiscard]] std::size_t replans() const noexcept { return replans_; }
  /// The retreat after a failed command, if the run gave its plan up so.
  [[nodiscard]] const std::optional<Retreat>& retreat() const noexcept { return retreat_; }

  /// The search and policy being followed now.
  [[nodiscard]] const planner::Search& search() const noexcept override { return *search_; }
  [[nodiscard]] const planner::Policy& policy() const noexcept override { return *policy_; }
  /// How it reads the world and drives the robots.
  [[nodiscard]] const ControllerOptions& options() const noexcept override { return options_; }
  /// The current node (-1 before start()).
  [[nodiscard]] std::int32_t node() const noexcept override { return node_; }
  /// The planner state the world is in now (mapped over the current belief's first state).
  [[nodiscard]] std::vector<planner::Value> mapped_state() override;

  /// Where the robot believes the human is (a room name, "" when unknown): the recognizer's
  /// place tracking, or the truth for an oracle. Read by ControllerOptions::guard.
  void set_human_place(std::function<std::string()> place) { human_place_ = std::move(place); }
  /// Sets the monitor asked for plans (executor/monitor.h; when, the derived controller says).
  void set_replanner(Replanner replanner) { replanner_ = std::move(replanner); }

  /// The recognizer detected that the human finished planner human action `action` (only
  /// listened to with ControllerOptions::recognized_activity_ends); `end_minute` dates it, and one
  /// before the current node began is kept as late (HumanObservations).
  void report_activity_end(const std::string& action, double end_minute) override;

 protected:
  /// Binds every robot action of the search's problem (throws BindError before anything runs)
  /// and takes over `sim`'s activity-end callback. `search`, `policy` and `sim` must outlive it.
  PlanFollowingController(const planner::Search& search, const planner::Policy& policy, sim::HomeSim& sim,
                          ControllerOptions options);
  ~PlanFollowingController() override = default;

  /// Enters node `id` of the policy followed now.
  virtual void enter(std::int32_t id) = 0;
  /// After start() entered the root (the run not over): what the derived controller starts then.
  virtual void started() {}
  /// In adopt(), before the new plan's root is entered: what the derived controller forgets of
  /// the old plan.
  virtual void adopting() {}

  /// Switches to `plan` (`replan` logged with `why`) and enters its root; an empty policy ends
  /// the run `failure`.
  void adopt(const PlanToFollow& plan, ReplanReason why);
  /// Ends the run (`controller-end` with the outcome and the node).
  void end(RunOutcome outcome);
  /// The cost of `node`'s action, its robots' actions summed, in the state the planner expected
  /// there (its belief's most likely situation); 0 at a terminal node.
  [[nodiscard]] double node_cost(const planner::PolicyNode& node) const;
  /// Is the human believed (set_human_place()) in a room that no situation of node `at` (of
  /// the current policy) or of its successors has? Logs `human-elsewhere` when so.
  [[nodiscard]] bool human_elsewhere(std::int32_t at);
  /// How likely the plan has her in `room` a step or two on: over the nodes one edge on, and
  /// over those two edges on, the probability of reaching each times that of human-in = `room`
  /// in its belief, summed; the larger of the two (0 for a room the problem does not name).
  [[nodiscard]] double expected_her_in(const std::string& room) const;
  /// An escape's room is not likelier than this to be hers next (expected_her_in()).
  static constexpr double kMaxExpected = 0.5;
  /// The room place `place` (a room, an item or "dock") lies in; empty for an unknown one.
  [[nodiscard]] std::string room_of(const std::string& place) const;
  /// Adds the observation of human action `name` ending now to those since the node began.
  void human_action_ended(const std::string& name, bool late);

  const planner::Search* search_;  // the plan followed now; a replan swaps the three
  const planner::Problem* problem_;
  const planner::Policy* policy_;
  sim::HomeSim& sim_;
  ControllerOptions options_;
  std::vector<RobotCommand> commands_;  // per robot action
  RunOutcome outcome_ = RunOutcome::running;
  bool started_ = false;
  std::optional<Retreat> retreat_;
  std::int32_t node_ = -1;
  sim::SimTime node_start_ = 0;  // when the current node was entered
  HumanObservations human_obs_;  // the human's, since the current node began
  std::vector<std::int32_t> visited_;
  std::vector<planner::ObservationSequence> observed_;
  double robot_cost_ = 0;  // accumulated on entering each node: superseded plans may be gone
  std::function<std::string()> human_place_;
  Replanner replanner_;
  std::size_t replans_ = 0;

 private:
  /// The simulated human's own activity end (ignored with recognized activity ends).
  void activity_end(const sim::Activity& activity);
};

}  // namespace cohabit::executor
