// Executes a planner policy on a simulated home, node by node.
//
// At a policy node the controller issues the node's robot action as a robot command
// (executor/command_binding.h) and pads it with a wait so that the action takes exactly the
// planner's duration (minutes x 60 000 ms; with a distribution, D3, a point drawn from it on the
// run's "robot-durations" stream, which is what the robot's action takes in this run); a command that takes longer is logged as
// `controller-late` with its overrun. A move waits first and drives last (the drive estimated
// along the navigator's route at the robot's speed): the planner changes robot-in when a move
// ends, so the robot must not be elsewhere before then. Meanwhile every human activity that ends and is
// `observable` contributes the observation of the planner human action of the same name: its
// ObservationRules evaluated in the planner state mapped from the world at that moment
// (executor/state_mapping.h). When the action's time is up the controller adds the robot
// action's own observation (in the mapped state then), forms the observation sequence exactly as
// the planner does (the non-empty human observations in order, then the robot's, possibly empty)
// and follows the node's edge whose Space::observations() equals it (and, when the node's edges
// differ in when the action ends, whose end is the drawn one).
//
// Ties: the decision at the end of an action is taken in a zero-delay event after the command's
// end, so a human activity ending at the same millisecond counts as during the action, like the
// planner's "human first" rule.
//
// A terminal node ends the run (success or failure); no matching edge ends it with
// `unexpected-observation`, unless a replanner (executor/monitor.h) gives a new plan or
// declines (then the most probable edge is followed); a guarded controller with no replanner
// keeps away from her until the horizon first (controller-keep-away-start), since ending where
// it stands may be in the room she comes into. A drive blocked by the human is retried
// after 10 s, up to three times per node (logged `controller-retry`); a failed command asks the
// replanner, and ends the run with `command-failed` when there is none or it has no plan, unless
// the robot stands where the human is believed to be: then it retreats to the nearest room that
// keeps the interaction constraints (`controller-retreat`, with the reason) and the run ends
// `retreated`. Log events (who = "controller"): policy-node (with `terminal` and `plan`, the
// number of replans before it), policy-edge (with `branch`: the node had several edges),
// controller-late, controller-retry, controller-command-failed, unexpected-observation,
// late-observation, replan, controller-hold (a guarded move waits: the human is believed where it
// goes), human-elsewhere (the human is believed where the plan does not allow for),
// controller-wait-for-plan (the policy can only fail: waiting for the recognizer to narrow),
// controller-retreat (with `reason`), controller-retreat-failed, controller-retreat-done (she left
// its room first), controller-keep-away-start, controller-keep-away, controller-keep-away-back,
// controller-cut and controller-escape (with `early` for its own move, `through` for the room
// it passes when no move of its own leaves hers; see look()), controller-escape-blocked,
// controller-escape-back (back to a wait it left, no plan being better), controller-end. The log says enough to draw the run without the
// policies themselves.
//
// The controller owns the Human's activity-end callback while it exists.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "executor/command_binding.h"
#include "executor/controller_support.h"
#include "executor/plan_following.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "sim/home_sim.h"

namespace cohabit::executor {

/// One policy node entered. Plans are numbered by adoption: 0 is the first plan (the
/// controller's constructor's), k the k-th replan adopted. Only the first plan and the current one
/// stay alive (see first_search(), search()): a replanner may free the plans in between.
struct Visit {
  std::size_t plan = 0;    ///< which plan the node belongs to
  std::int32_t node = 0;   ///< its id in that plan's policy
};

/// Runs one policy on one HomeSim.
class PolicyController : public PlanFollowingController {
 public:
  /// Binds every robot action of the search's problem (throws BindError before anything runs)
  /// and takes over `sim`'s activity-end callback. `search`, `policy` and `sim` must outlive it.
  PolicyController(const planner::Search& search, const planner::Policy& policy, sim::HomeSim& sim,
                   ControllerOptions options = {});

  /// The node being followed and the command carrying it out.
  [[nodiscard]] ControllerView view() const override;
  /// The nodes entered with the plan each belongs to (they differ after a replan; see
  /// nodes_visited()).
  [[nodiscard]] const std::vector<Visit>& visits() const noexcept { return visits_; }
  /// The number of the plan followed now (0 before any replan is adopted; see Visit).
  [[nodiscard]] std::size_t plan_number() const noexcept { return replans_; }
  /// The first plan, which outlives the controller (its constructor's arguments).
  [[nodiscard]] const planner::Search& first_search() const noexcept { return *first_.search; }
  [[nodiscard]] const planner::Policy& first_policy() const noexcept { return *first_.policy; }

  /// The node a decision now leads to: the target of the edge the last observations match while
  /// the replanner is asked at the end of an action, else the current node.
  [[nodiscard]] std::int32_t deciding_node() const noexcept override { return deciding_ >= 0 ? deciding_ : node_; }
  /// Planner time now.
  [[nodiscard]] planner::Time planner_now() const override;

  /// The recognizer has taken in the planner minute that ends now (after its completions were
  /// reported). A decision due at this same instant waits for it: the slice ending at minute m
  /// is computed once everything that happened up to m has, after the robot's action that also
  /// ends at m, so deciding first would branch without the last minute of evidence (the end of
  /// an activity at m - 1 is then seen one action late, as an unexpected observation). A
  /// detection too late for the action it belongs to may arrive while the next one runs: if the
  /// sequence seen at the end of an action matches no edge, the controller retries without the
  /// detections that came from earlier actions' time (logged as `late-observation`) before
  /// giving up.
  void recognizer_minute_done() override;

  /// The observation action `a` emits in `state` at planner time `t`: its rules whose `when`
  /// holds, as sorted distinct literals.
  [[nodiscard]] planner::Observation observe(const planner::Action& a, const std::vector<planner::Value>& state,
                                             planner::Time t) const;

 private:
  /// How long driving to `place` from where the robot is should take.
  [[nodiscard]] sim::SimTime estimated_drive_ms(const std::string& place) const;
  void enter(std::int32_t node) override;
  void command_done(bool ok, const std::string& why);
  /// At a failing terminal node: wait a minute where it is safe, ask for a plan, again.
  void wait_for_plan(std::int32_t id);
  /// Issues node `id`'s command again (after a failed one and a wait).
  void retry_command(std::int32_t id);
  /// Drives to node `id`'s destination, holding while it is unsafe (ControllerOptions::guard).
  void drive_when_safe(std::int32_t id);
  /// Would the robot break a constraint with the human where she is believed to be, standing
  /// here (move == nullptr) or at the end of `move`?
  [[nodiscard]] bool unsafe_here(const RobotCommand* move);
  /// Asks the replanner for a plan around the human and adopts it; false if none was taken.
  bool replan_for_human(std::int32_t id);
  /// The robot stands where the human is believed to be and no plan takes it out: drives to
  /// the first place (robot action order) whose move is admissible and safe, other than `avoid`
  /// if there is one (else through her room, EscapeMove) (`controller-escape`), then asks for a plan; false when there is none (or
  /// no replanner). A drive she blocks (`controller-escape-blocked`) waits 10 s,
  /// then escapes another way if she is still there, else asks for the plan.
  bool escape(std::int32_t id, const RobotCommand* avoid = nullptr, bool come_back = false);
  /// A way out of her room: the move whose place the robot drives to and, when no admissible
  /// move leaves her room (the dock is a spot in the hall), the admissible one into her room
  /// that `move` is admissible after, the two driven in one go.
  struct EscapeMove {
    const RobotCommand* move = nullptr;     ///< nullptr: no way out
    const RobotCommand* through = nullptr;  ///< nullptr: `move` is admissible from here
  };
  /// The way escape() would take (no move: none, or no replanner).
  [[nodiscard]] EscapeMove escape_move(const RobotCommand* avoid = nullptr);
  /// escape() by `way` (found by escape_move(); its move is one of commands_). With
  /// `come_back` (the robot was waiting, or padding to its action's end, where the plan put it),
  /// an escape after which no plan is adopted returns there once it is safe (come_back()).
  void escape_by(std::int32_t id, const EscapeMove& way, bool come_back = false);
  /// Escaped from node `id` and no plan adopted since: drives back to the place it left once
  /// that is safe again (`controller-escape-back`) and takes up its action where it was, padding
  /// to the action's end; false (nothing done) while that place is unsafe or nothing to return to.
  bool come_back(std::int32_t id);
  /// The robot's place in the planner's terms now: a room, an item or "dock".
  [[nodiscard]] std::string planned_place();
  /// unsafe_here() for the robot at `place` (a room, an item or "dock"; empty: where it is).
  [[nodiscard]] bool unsafe_at(const std::string& place);
  /// The robot as breaks_constraint() and with_robot_at() name it: declared robot 0 when the
  /// problem declares one (its robot-in may take it as a parameter), else the implicit robot.
  [[nodiscard]] std::optional<std::size_t> the_robot() const {
    return problem_->robots.empty() ? std::nullopt : std::optional<std::size_t>{0};
  }
  /// Is robot action `a` a move admissible in `state` at `t` whose end keeps every constraint
  /// with her where she is believed to be (unsafe_here())?
  [[nodiscard]] bool safe_move(std::size_t a, const std::vector<planner::Value>& state, planner::Time t);
  /// Escaped: a plan from here (human-in-the-way), else wait_for_plan().
  void replan_after_escape(std::int32_t id);
  void started() override;
  /// Every kLookMs while guarded, following a plan: a robot pausing (before its move's drive,
  /// padding to its action's end, in a wait action) or cleaning where a constraint breaks with
  /// her where she is believed to be (she came in) leaves. About to drive, it takes its own move
  /// early when the move's end keeps every constraint and the plan does not have her likely to
  /// come there next (`controller-escape` with `early`), and pads there; else, with a replanner
  /// and a way out, its command is cut (`controller-cut`; a clean cut short removes no dirt, so
  /// the plan from the new room cleans again) and it escapes (escape()).
  void look();
  void action_end();
  /// Schedules action_end(), after the recognizer's slice when one ends at this instant.
  void decide();
  /// The run cannot go on after `action` failed (`why`): retreats from the human's room when the
  /// robot stands where she is believed to be and a safe room is in reach, else ends
  /// `command-failed`. A retreat blocked by her is tried again after 10 s (`attempt` counts),
  /// up to three times, from wherever she is then.
  void give_up(const std::string& action, const std::string& why, int attempt = 1);
  /// The admissible move to the nearest other room (by route length) that keeps every
  /// constraint with the human where she is believed to be; nullptr when there is none.
  [[nodiscard]] const RobotCommand* nearest_safe_move();
  /// After a retreat, or stranded (stranded_): every 10 s until the horizon, leave the room if
  /// she is believed in it (stranded: and go back to the plan's last place once that is safe
  /// again); then the run ends `retreated` (stranded: `unexpected-observation`).
  void keep_away();
  /// Logs `policy-edge` for edge `index` of `node`, taken after `seen`.
  void log_edge(const planner::PolicyNode& node, std::size_t index, const planner::ObservationSequence& seen);
  [[nodiscard]] std::string sequence_text(const planner::ObservationSequence& seq) const;

  std::int32_t deciding_ = -1;   // see deciding_node()
  bool decision_waits_ = false;  // an action ended at a minute's end: decide after its slice
  planner::Time node_rt_ = 0;
  /// How long the current node's robot action lasts, minutes: its one duration, or the point
  /// drawn from its distribution (D3) from the "robot-durations" stream when it has several.
  planner::Time drawn_ = 0;
  /// Whether `edge` leaves the current node at the end the robot's action had (always, with a
  /// fixed duration: every edge of a node then ends at the same minute).
  [[nodiscard]] bool ends_now(const planner::PolicyEdge& edge) const;
  int retries_ = 0;                   // drives retried in this node after being blocked
  static constexpr int kMaxDriveRetries = 3;
  static constexpr sim::SimTime kHoldMs = 60'000;  // a hold before looking again
  static constexpr int kMaxStuckWaits = 5;          // waits after a failed command before giving up
  int stuck_waits_ = 0;
  bool holding_replan_ = false;
  sim::SimTime last_human_replan_ms_ = -1;
  static constexpr sim::SimTime kRetryWaitMs = 10'000;
  std::vector<Visit> visits_;
  PlanToFollow first_;
  /// An unexpected observation left the guarded robot nothing to follow (no monitor, no
  /// edge): it keeps away from her (keep_away()) and the run ends `unexpected-observation`.
  bool stranded_ = false;
  /// Stranded: the plan's last move (where it stood for the rest of the run), and whether
  /// keeping away has taken it from there; it drives back once that is safe.
  const RobotCommand* stranded_place_ = nullptr;
  bool away_from_place_ = false;
  sim::SimTime last_failed_replan_ms_ = -1;  // a command-failed replan once per moment
  /// What the robot's command is now, for look(): the parts it may cut short for her.
  /// Where an escape left from (escape_by() with come_back): node, plan and place.
  struct Away {
    std::int32_t node = -1;
    std::size_t plan = 0;
    std::string back_to;
  };
  std::optional<Away> away_;
  enum class Pause { none, before_drive, padding, waiting, cleaning };
  Pause pause_ = Pause::none;
  bool cutting_ = false;  // look() interrupts the command: its callback stands aside
  static constexpr sim::SimTime kLookMs = 2'000;
};

}  // namespace cohabit::executor
